//! `sail scenario` and the loading of scenarios by name or file, with `--set` overrides.

use anyhow::{bail, Context, Result};
use clap::Subcommand;
use sail_dynamics::{paths, Scenario, PRESET_NAMES};

/// `sail scenario` subcommands.
#[derive(Subcommand, Debug)]
pub enum ScenarioCommand {
    /// List the preset scenarios.
    List,
    /// Print a preset (or a scenario file) as complete TOML with the unit and meaning of
    /// every field; its paths are the ones `--set` and study files use.
    Show {
        /// A preset name or a scenario TOML file.
        name: String,
    },
}

/// Runs `sail scenario`.
pub fn run(command: &ScenarioCommand) -> Result<()> {
    match command {
        ScenarioCommand::List => {
            for name in PRESET_NAMES {
                let s = Scenario::preset(name).expect("listed presets exist");
                println!("{name:24} {}", s.description);
            }
        }
        ScenarioCommand::Show { name } => {
            print!("{}", sail_dynamics::fields::commented_toml(&load(name)?))
        }
    }
    Ok(())
}

/// A preset by name, or a scenario from a TOML file (validated).
pub fn load(name_or_file: &str) -> Result<Scenario> {
    if let Some(s) = Scenario::preset(name_or_file) {
        return Ok(s);
    }
    let path = std::path::Path::new(name_or_file);
    if !path.exists() {
        bail!(
            "{name_or_file:?} is neither a preset ({}) nor an existing scenario file",
            PRESET_NAMES.join(", ")
        );
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {name_or_file}"))?;
    let scenario = Scenario::from_toml_str(&text)
        .map_err(|e| anyhow::anyhow!("{name_or_file}: {}", e.to_string().trim_end()))?;
    sail_dynamics::validate(&scenario).map_err(|e| anyhow::anyhow!("{name_or_file}: {e}"))?;
    Ok(scenario)
}

/// Applies `PATH=VALUE` overrides in order, then `days` (`--days`) if given, then validates
/// the result once (so that fields that must agree, such as the three optical shares, can
/// be set one at a time). `--days` sets its typed field directly: the round trip of a
/// whole scenario through TOML that a path takes costs a one-hour run 0.2 ms.
pub fn apply_overrides(
    scenario: &mut Scenario,
    overrides: &[String],
    days: Option<f64>,
) -> Result<()> {
    let mut updated = scenario.clone();
    let mut paths_set = Vec::new();
    for item in overrides {
        let Some((path, value)) = item.split_once('=') else {
            bail!("--set {item:?}: expected PATH=VALUE, e.g. --set spacecraft.mass_kg=5");
        };
        let path = path.trim();
        // Type errors name the flag they came from.
        paths::set_unchecked(&mut updated, path, paths::parse_value(value))
            .map_err(|e| anyhow::anyhow!("--set {item}: {e}"))?;
        paths_set.push(path);
    }
    if let Some(days) = days {
        updated.duration_days = days;
    }
    sail_dynamics::validate(&updated).map_err(|e| {
        let touches = |path: &str| path.starts_with(&e.path) || e.path.starts_with(path);
        if days.is_some() && touches("duration_days") {
            return anyhow::anyhow!("--days: {e}");
        }
        match paths_set.iter().position(|path| touches(path)) {
            Some(k) => anyhow::anyhow!("--set {}: {e}", overrides[k]),
            None => anyhow::anyhow!("the overrides together give {e}"),
        }
    })?;
    *scenario = updated;
    Ok(())
}
