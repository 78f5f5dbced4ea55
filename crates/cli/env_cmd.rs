//! `sail env`: a probe of the environment models.

use anyhow::{anyhow, bail, Context, Result};
use clap::Args;
use nalgebra::{Matrix3, Vector3};
use sail_env::{evaluate, Epoch, Geodetic, Position, Query, Sample, SpaceWeather};
use serde::Deserialize;
use serde_json::{json, Value};
use std::io::{BufRead, Write};

/// Arguments of `sail env`.
#[derive(Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "\
Examples:
  sail env --utc 2024-07-11T02:00:00Z --geodetic 10,20,700000
  sail env --utc 2024-07-11T02:00:00Z --gcrf 7078140,0,0 --f107 150 --f107a 150 --ap 4
  sail env --batch points.jsonl      (one JSON object per line, keys: utc, gcrf_m | itrf_m |
                                      geodetic {lat_deg, lon_deg, alt_m}, space_weather
                                      {f107, f107a, ap}, gravity_degree; '-' reads stdin)

Without --f107/--f107a/--ap the historical record for the date is used (the previous
day's observed F10.7, the 81-day centred F10.7A and the day's Ap)."
)]
pub struct EnvArgs {
    /// UTC time, RFC 3339 (e.g. 2024-07-11T02:00:00Z).
    #[arg(long, required_unless_present = "batch")]
    utc: Option<String>,
    /// Position in GCRF, metres: X,Y,Z.
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        group = "position"
    )]
    gcrf: Option<String>,
    /// Position in ITRF (Earth-fixed), metres: X,Y,Z.
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        group = "position"
    )]
    itrf: Option<String>,
    /// WGS-84 geodetic position: latitude (deg), longitude (deg), altitude (m).
    #[arg(
        long,
        value_name = "LAT,LON,ALT",
        allow_hyphen_values = true,
        group = "position"
    )]
    geodetic: Option<String>,
    /// Previous day's observed F10.7 (sfu); give with --f107a and --ap.
    #[arg(long, requires_all = ["f107a", "ap"])]
    f107: Option<f64>,
    /// 81-day centred F10.7 average (sfu).
    #[arg(long, requires_all = ["f107", "ap"])]
    f107a: Option<f64>,
    /// Daily Ap index.
    #[arg(long, requires_all = ["f107", "f107a"])]
    ap: Option<f64>,
    /// EGM2008 degree and order, 2..=70.
    #[arg(long, default_value_t = sail_env::gravity::DEFAULT_GRAVITY_DEGREE)]
    degree: usize,
    /// Read queries from a JSON-lines file ('-' for stdin) and write one JSON object per line.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["utc", "gcrf", "itrf", "geodetic", "f107", "f107a", "ap"])]
    batch: Option<String>,
}

/// Runs `sail env`.
pub fn run(args: &EnvArgs) -> Result<()> {
    match &args.batch {
        Some(path) => run_batch(path),
        None => {
            let query = single_query(args)?;
            let sample = evaluate(&query)?;
            println!("{}", serde_json::to_string_pretty(&sample_json(&sample))?);
            Ok(())
        }
    }
}

fn single_query(args: &EnvArgs) -> Result<Query> {
    let utc = args
        .utc
        .as_deref()
        .ok_or_else(|| anyhow!("--utc is required"))?;
    let epoch = Epoch::from_utc_str(utc)?;
    let position = match (&args.gcrf, &args.itrf, &args.geodetic) {
        (Some(text), _, _) => Position::Gcrf(triple("--gcrf", text)?.into()),
        (_, Some(text), _) => Position::Itrf(triple("--itrf", text)?.into()),
        (_, _, Some(text)) => {
            let [lat, lon, alt] = triple("--geodetic", text)?;
            Position::Geodetic(geodetic(lat, lon, alt)?)
        }
        _ => bail!(
            "give the position with one of --gcrf X,Y,Z, --itrf X,Y,Z or --geodetic LAT,LON,ALT"
        ),
    };
    let space_weather = match (args.f107, args.f107a, args.ap) {
        (Some(f107), Some(f107a), Some(ap)) => Some(SpaceWeather::new(f107, f107a, ap)?),
        _ => None,
    };
    Ok(Query {
        epoch,
        position,
        space_weather,
        gravity_degree: args.degree,
    })
}

fn triple(flag: &str, text: &str) -> Result<[f64; 3]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let numbers: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
    match numbers {
        Some(n) if n.len() == 3 && n.iter().all(|v| v.is_finite()) => Ok([n[0], n[1], n[2]]),
        _ => bail!("{flag} {text:?}: expected three comma-separated finite numbers"),
    }
}

fn geodetic(lat_deg: f64, lon_deg: f64, alt_m: f64) -> Result<Geodetic> {
    if !(-90.0..=90.0).contains(&lat_deg) {
        bail!("geodetic latitude {lat_deg} is outside [-90, 90] degrees");
    }
    if !(-360.0..=360.0).contains(&lon_deg) {
        bail!("geodetic longitude {lon_deg} is outside [-360, 360] degrees");
    }
    Ok(Geodetic::from_degrees(lat_deg, lon_deg, alt_m))
}

/// One line of a batch file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BatchLine {
    utc: String,
    gcrf_m: Option<[f64; 3]>,
    itrf_m: Option<[f64; 3]>,
    geodetic: Option<BatchGeodetic>,
    space_weather: Option<BatchSpaceWeather>,
    gravity_degree: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BatchGeodetic {
    lat_deg: f64,
    lon_deg: f64,
    alt_m: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BatchSpaceWeather {
    f107: f64,
    f107a: f64,
    ap: f64,
}

impl BatchLine {
    fn query(&self) -> Result<Query> {
        let position = match (&self.gcrf_m, &self.itrf_m, &self.geodetic) {
            (Some(r), None, None) => Position::Gcrf(Vector3::from(*r)),
            (None, Some(r), None) => Position::Itrf(Vector3::from(*r)),
            (None, None, Some(g)) => Position::Geodetic(geodetic(g.lat_deg, g.lon_deg, g.alt_m)?),
            _ => bail!("give exactly one of gcrf_m, itrf_m or geodetic"),
        };
        Ok(Query {
            epoch: Epoch::from_utc_str(&self.utc)?,
            position,
            space_weather: match &self.space_weather {
                Some(sw) => Some(SpaceWeather::new(sw.f107, sw.f107a, sw.ap)?),
                None => None,
            },
            gravity_degree: self
                .gravity_degree
                .unwrap_or(sail_env::gravity::DEFAULT_GRAVITY_DEGREE),
        })
    }
}

fn run_batch(path: &str) -> Result<()> {
    let reader: Box<dyn BufRead> = if path == "-" {
        Box::new(std::io::stdin().lock())
    } else {
        let file = std::fs::File::open(path).with_context(|| format!("cannot open {path}"))?;
        Box::new(std::io::BufReader::new(file))
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for (index, line) in reader.lines().enumerate() {
        let number = index + 1;
        let line = line.with_context(|| format!("{path}:{number}: cannot read"))?;
        if line.trim().is_empty() {
            continue;
        }
        let sample = serde_json::from_str::<BatchLine>(&line)
            .map_err(anyhow::Error::from)
            .and_then(|b| b.query())
            .and_then(|q| Ok(evaluate(&q)?));
        match sample {
            Ok(sample) => writeln!(out, "{}", serde_json::to_string(&sample_json(&sample))?)?,
            Err(error) => {
                out.flush()?;
                bail!("{path}:{number}: {error:#}");
            }
        }
    }
    out.flush()?;
    Ok(())
}

fn vector(v: &Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

fn matrix_rows(m: &Matrix3<f64>) -> Value {
    json!((0..3)
        .map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
        .collect::<Vec<_>>())
}

fn sample_json(s: &Sample) -> Value {
    json!({
        "utc": s.epoch.utc_string(),
        "r_gcrf_m": vector(&s.r_gcrf_m),
        "r_itrf_m": vector(&s.r_itrf_m),
        "geodetic": {
            "lat_deg": s.geodetic.latitude_deg(),
            "lon_deg": s.geodetic.longitude_deg(),
            "alt_m": s.geodetic.altitude_m,
        },
        "gcrf_to_itrf": matrix_rows(&s.gcrf_to_itrf),
        "gravity_gcrf_m_s2": vector(&s.gravity_gcrf_m_s2),
        "third_body_gcrf_m_s2": vector(&s.third_body_gcrf_m_s2),
        "sun_gcrf_m": vector(&s.sun_gcrf_m),
        "moon_gcrf_m": vector(&s.moon_gcrf_m),
        "shadow_fraction": s.shadow.total(),
        "density_kg_m3": s.density_kg_m3,
        "space_weather": {
            "f107": s.space_weather.f107,
            "f107a": s.space_weather.f107a,
            "ap": s.space_weather.ap,
        },
        "b_ned_t": vector(&s.b_ned_t),
        "b_gcrf_t": vector(&s.b_gcrf_t),
    })
}
