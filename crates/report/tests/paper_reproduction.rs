//! The paper-reproduction report end to end: the `paper-reproduction` study shortened to
//! half a day, run into a temporary folder; the report from it into another (its sections,
//! its figures, the "at a glance" numbers against the runs table, the same bytes twice);
//! and a folder of another study refused.

use sail_report::folder::StudyData;
use sail_study::runner::{run_study, Progress, RunOptions};
use sail_study::{locate, Overrides, Study};
use std::path::{Path, PathBuf};

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];

fn scratch(tag: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let dir =
        std::env::temp_dir().join(format!("sail-report-{tag}-{}-{nanos}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs a shipped study for `days` days into `dir`.
fn run(name: &str, days: f64, dir: &Path) {
    let source = locate(name).unwrap();
    let overrides = Overrides {
        days: Some(days),
        runs: None,
    };
    let study = Study::load(&source, &overrides).unwrap();
    let opts = RunOptions {
        out_dir: dir.to_path_buf(),
        threads: Some(2),
        shard: None,
        resume: false,
        force: false,
    };
    run_study(&study, &opts, &Progress::default()).unwrap();
}

const HEADINGS: [&str; 17] = [
    "# Reproducing Boughton & Yang, section 4",
    "## At a glance",
    "## Model A",
    "## Model B",
    "## Sensitivity cases",
    "### Timestep (4.4.1)",
    "### Residual dipole (4.4.2)",
    "### Centre of pressure (4.4.3)",
    "### RCD reflectivity (4.4.4)",
    "### True Sun pointing",
    "### Atmosphere drivers",
    "## The physically complete model beside the paper's",
    "### Side by side",
    "### Momentum budget",
    "### What the RCD strategy must do under the full physics",
    "## Notes on the figures",
    "## Runs",
];

/// The cells of the "at a glance" row of `quantity`.
fn glance_cells(markdown: &str, quantity: &str) -> Vec<String> {
    let glance = &markdown[markdown.find("## At a glance").unwrap()..];
    let line = glance
        .lines()
        .find(|l| l.starts_with(&format!("| {quantity} |")))
        .unwrap_or_else(|| panic!("no glance row {quantity:?}"));
    line.trim_matches('|')
        .split(" | ")
        .map(|c| c.trim().to_string())
        .collect()
}

/// Our value in the "at a glance" row of `quantity`: its leading number (`None` for
/// `none`).
fn glance_ours(markdown: &str, quantity: &str) -> Option<f64> {
    let cells = glance_cells(markdown, quantity);
    let first = cells[2].split_whitespace().next().unwrap();
    (first != "none").then(|| {
        first
            .parse()
            .unwrap_or_else(|e| panic!("{quantity}: {first:?}: {e}"))
    })
}

/// A metric of a case in the runs table.
fn metric(data: &StudyData, case: &str, name: &str) -> Option<f64> {
    let row = data
        .texts("case")
        .iter()
        .position(|c| c.as_deref() == Some(case))
        .unwrap();
    data.numbers(name)[row]
}

fn assert_close(what: &str, shown: Option<f64>, exact: Option<f64>, tolerance: f64) {
    match (shown, exact) {
        (Some(s), Some(e)) => assert!(
            (s - e).abs() <= tolerance * e.abs().max(1e-300),
            "{what}: the report shows {s}, the runs table holds {e}"
        ),
        (None, None) => {}
        _ => panic!("{what}: the report shows {shown:?}, the runs table holds {exact:?}"),
    }
}

/// The targets of the Markdown's image links.
fn image_links(markdown: &str) -> Vec<String> {
    markdown
        .lines()
        .filter(|l| l.starts_with("!["))
        .filter_map(|l| {
            let start = l.rfind("](")? + 2;
            Some(l[start..l.rfind(')')?].to_string())
        })
        .collect()
}

fn check_glance_numbers(markdown: &str, results: &Path) {
    let data = StudyData::load(results).unwrap();
    assert_close(
        "Model A ‖e‖",
        glance_ours(markdown, "Model A: max ‖e‖, settled"),
        metric(
            &data,
            "paper-model-a",
            "pointing_error_settled_max_total_rad",
        ),
        5e-3,
    );
    assert_close(
        "Model A X saturation",
        glance_ours(markdown, "Model A: X wheel saturation"),
        metric(&data, "paper-model-a", "saturation_time_x_h"),
        1e-4,
    );
    assert_close(
        "Model B offloads",
        glance_ours(markdown, "Model B: offloads"),
        metric(&data, "paper-model-b", "offload_count"),
        0.0,
    );
    let share = glance_ours(markdown, "Model B: Sun-mode share").map(|p| p / 100.0);
    let exact = metric(&data, "paper-model-b", "sun_mode_fraction").unwrap();
    assert!(
        (share.unwrap() - exact).abs() <= 5e-5,
        "Sun share {share:?} against {exact}"
    );
    let rcd = ["rcd_torque_max_x_nm", "rcd_torque_max_y_nm"]
        .map(|m| metric(&data, "paper-model-b", m).unwrap())
        .into_iter()
        .fold(0.0, f64::max);
    assert_close(
        "Model B RCD torque",
        glance_ours(markdown, "Model B: RCD torque max"),
        Some(rcd),
        5e-3,
    );
}

fn check_figures(markdown: &str, out: &Path, figures: &[PathBuf]) {
    let links = image_links(markdown);
    assert_eq!(links.len(), figures.len(), "{links:?} against {figures:?}");
    assert!(links.len() >= 19, "{links:?}");
    for (link, figure) in links.iter().zip(figures) {
        assert!(link.starts_with("paper-reproduction/"), "{link}");
        assert_eq!(
            &out.join(link),
            figure,
            "the links follow the figures' order"
        );
        let bytes = std::fs::read(figure).unwrap_or_else(|e| panic!("{link}: {e}"));
        assert!(bytes.len() > 1000, "{link} is nearly empty");
        assert_eq!(bytes[..8], PNG_SIGNATURE, "{link} is not a PNG");
    }
}

/// Every Markdown document the report names is a file of this repository, named from its
/// root (nothing outside it, such as the authors' reference notes), and the model it
/// cites is the project's own `docs/model.md`.
fn assert_cites_only_the_repository(markdown: &str) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path_char = |c: char| c.is_ascii_alphanumeric() || "._/-".contains(c);
    let cited: Vec<&str> = markdown
        .split(|c: char| !path_char(c))
        .filter(|word| word.ends_with(".md"))
        .collect();
    assert!(
        cited.contains(&"docs/model.md"),
        "the report does not cite docs/model.md"
    );
    for path in cited {
        assert!(
            !path.starts_with('/') && !path.starts_with("..") && root.join(path).is_file(),
            "the report cites {path}, which is not a file of the repository"
        );
    }
}

#[test]
fn the_report_reads_a_shortened_study_and_writes_every_section_and_figure() {
    let results = scratch("paper-results");
    run("paper-reproduction", 0.5, &results);
    let out = scratch("paper-report");
    let written = sail_report::paper_reproduction(&results, &out).unwrap();
    assert_eq!(written.markdown, out.join("paper-reproduction.md"));
    assert_eq!(written.runs, 25);
    let markdown = std::fs::read_to_string(&written.markdown).unwrap();
    for heading in HEADINGS {
        assert!(
            markdown.lines().any(|l| l == heading),
            "no heading {heading:?}"
        );
    }
    for quoted in ["3.85e-3", "11.86 %", "7.40e-6", "5.50e-6", "4.70e-6"] {
        assert!(markdown.contains(quoted), "the paper's {quoted} is missing");
    }
    assert_cites_only_the_repository(&markdown);
    assert!(markdown.contains("`sail run paper-model-b --set controller.control_period_s="));
    check_figures(&markdown, &out, &written.figures);
    check_glance_numbers(&markdown, &results);

    // Reports only read: the same folder gives the same file.
    let again = scratch("paper-report-again");
    sail_report::paper_reproduction(&results, &again).unwrap();
    let second = std::fs::read_to_string(again.join("paper-reproduction.md")).unwrap();
    assert_eq!(second, markdown);
    for dir in [results, out, again] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

#[test]
fn a_folder_of_another_study_is_refused_with_its_name() {
    let results = scratch("other-study");
    run("paper-model-a", 0.05, &results);
    let out = scratch("other-report");
    let error = sail_report::paper_reproduction(&results, &out)
        .expect_err("a paper-model-a folder is refused")
        .to_string();
    assert!(error.contains("`paper-model-a`"), "{error}");
    assert!(
        error.contains("sail study run paper-reproduction"),
        "{error}"
    );
    assert!(!out.join("paper-reproduction.md").exists());
    for dir in [results, out] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}
