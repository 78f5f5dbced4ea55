//! The text of the paper-reproduction report: the paper's numbers (§4) beside ours, and
//! where they differ, why, with the evidence computed from the runs.

use super::{
    column, paper, timestep_ids, CaseResult, Figures, Kind, Results, AXIS_NAMES, COP, DIPOLE,
    FIGURE_DIR, FIXED_SPACE_WEATHER, ON_OPTICS,
};
use crate::observers::{Range, Slew, WheelTrace, HELD_AFTER_SWITCH_S, SETTLE_AFTER_SWITCH_S};
use nalgebra::Vector3;
use sail_dynamics::forces::rcd_force;
use sail_dynamics::{RunReport, Scenario};
use std::fmt::Write as _;

// ---------------------------------------------------------------------------------
// Numbers as text.

fn sci(v: f64) -> String {
    format!("{v:.2e}")
}

fn sci_opt(v: Option<f64>) -> String {
    v.map_or("—".into(), sci)
}

fn hours(v: Option<f64>) -> String {
    v.map_or("none".into(), |h| format!("{h:.2} h"))
}

fn h_min(h: f64) -> String {
    let minutes = (h * 60.0).round() as i64;
    format!("{} h {:02} min", minutes / 60, minutes % 60)
}

fn minutes(s: Option<f64>) -> String {
    s.map_or("—".into(), |s| format!("{:.1} min", s / 60.0))
}

fn pct(v: f64) -> String {
    format!("{:.2} %", 100.0 * v)
}

fn days(v: Option<f64>) -> String {
    v.map_or("never (the drift takes it down)".into(), |d| {
        format!("{d:.1} d")
    })
}

fn deg(rad: f64) -> String {
    format!("{:.1}°", rad.to_degrees())
}

fn deg_range(r: Range) -> String {
    r.0.map_or("—".into(), |(lo, hi)| {
        format!("{} – {}", deg(lo), deg(hi))
    })
}

fn triplet(v: [f64; 3]) -> String {
    format!("{} / {} / {}", sci(v[0]), sci(v[1]), sci(v[2]))
}

fn wheel_triplet(r: &CaseResult) -> String {
    let w = r.stats.wheel_max_before_saturation_rad_s;
    format!("{:.0} / {:.0} / {:.0} rad/s", w[0], w[1], w[2])
}

fn status(r: &RunReport) -> String {
    match &r.message {
        None => format!("{} ({:.2} d)", r.status, r.days),
        Some(m) => format!("**{}** at {:.2} d: {m}", r.status, r.days),
    }
}

/// The status, short: the failure's first clause only.
fn status_short(r: &RunReport) -> String {
    match &r.message {
        None => r.status.to_string(),
        Some(m) => {
            let first = m.split(':').next().unwrap_or(m);
            format!("**{}** at {:.2} d ({first})", r.status, r.days)
        }
    }
}

// ---------------------------------------------------------------------------------
// Numbers from the runs.

/// Closed offload windows, h.
fn windows_h(r: &RunReport) -> Vec<f64> {
    r.offloads
        .iter()
        .filter_map(|o| o.end_h.map(|e| e - o.start_h))
        .collect()
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn window_range(r: &RunReport) -> String {
    let w = windows_h(r);
    if w.is_empty() {
        return "—".into();
    }
    let lo = w.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let open = r.offloads.iter().any(|o| o.end_h.is_none());
    format!(
        "{} – {}{}",
        h_min(lo),
        h_min(hi),
        if open { " (+1 open at the end)" } else { "" }
    )
}

fn max3(v: [f64; 3]) -> f64 {
    v.into_iter().fold(0.0, f64::max)
}

fn rcd_max(r: &RunReport) -> f64 {
    r.rcd_torque_max_nm.x.max(r.rcd_torque_max_nm.y)
}

fn first_offload_h(r: &CaseResult) -> Option<f64> {
    r.report.offloads.first().map(|o| o.start_h)
}

/// The pair torque of Eq. 32 (MODEL.md convention 11) of RCD2/RCD4 at Sun angle φ, N m.
fn rcd_pair_torque_nm(s: &Scenario, phi_rad: f64) -> f64 {
    let Some(device) = s.rcd.devices.get(1) else {
        return 0.0;
    };
    let sun = Vector3::new(0.0, phi_rad.sin(), phi_rad.cos());
    let pressure_area = s.sail.solar_flux_w_m2 / s.sail.speed_of_light_m_s * device.area_m2;
    let on = rcd_force(&sun, &s.rcd.on_optics, pressure_area, false);
    let off = rcd_force(&sun, &s.rcd.off_optics, pressure_area, false);
    Vector3::from(device.centre_m).cross(&(on - off)).norm()
}

/// The Sun angle at which the pair torque equals `torque_nm`, within the RCD gate.
fn sun_angle_for_rcd_torque(s: &Scenario, torque_nm: f64) -> Option<f64> {
    let (mut lo, mut hi) = (0.0, s.rcd.sun_angle_gate_rad);
    let f = |phi: f64| rcd_pair_torque_nm(s, phi) - torque_nm;
    if f(lo) < 0.0 || f(hi) > 0.0 {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Largest |Δω| over the three wheels between two traces at their common sample times up
/// to `until_h` (all of them if `None`), rad/s.
fn max_wheel_difference(a: &WheelTrace, b: &WheelTrace, until_h: Option<f64>) -> Option<f64> {
    let mut worst: Option<f64> = None;
    let mut j = 0;
    for (i, &t) in a.t_h.iter().enumerate() {
        if until_h.is_some_and(|u| t > u) {
            break;
        }
        while j < b.t_h.len() && b.t_h[j] < t - 1e-6 {
            j += 1;
        }
        if j < b.t_h.len() && (b.t_h[j] - t).abs() < 1e-6 {
            for axis in 0..3 {
                let d = (a.wheel_rad_s[axis][i] - b.wheel_rad_s[axis][j]).abs();
                worst = Some(worst.map_or(d, |w| w.max(d)));
            }
        }
    }
    worst
}

/// Least-squares slope of ω_z before the first saturation (the whole run if none),
/// rad/s per day, from the 30 s trace.
fn z_drift_before_saturation(r: &CaseResult) -> Option<f64> {
    let t = &r.report.saturation_time_h;
    let until_h = [t.x, t.y, t.z]
        .into_iter()
        .flatten()
        .fold(f64::INFINITY, f64::min);
    let (mut n, mut st, mut sw, mut stt, mut stw) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (t_h, w) in r.trace.t_h.iter().zip(&r.trace.wheel_rad_s[2]) {
        if *t_h >= until_h {
            break;
        }
        let d = t_h / 24.0;
        n += 1.0;
        st += d;
        sw += w;
        stt += d * d;
        stw += d * w;
    }
    let denominator = n * stt - st * st;
    (n > 1.0 && denominator > 0.0).then(|| (n * stw - st * sw) / denominator)
}

/// Change of the mean orbit radius from the first to the last revolution, km.
fn radius_change_km(r: &CaseResult) -> Option<f64> {
    const REVOLUTION_H: f64 = 1.65;
    r.trace
        .mean_radius_first_last_m(REVOLUTION_H)
        .map(|(first, last)| (last - first) / 1e3)
}

/// F10.7 and F10.7A of the historical record over a run: (min, max) of each.
fn historical_drivers(s: &Scenario) -> Option<((f64, f64), (f64, f64))> {
    let epoch = sail_env::Epoch::from_utc_str(&s.epoch_utc).ok()?;
    let mut f107 = Range::default();
    let mut f107a = Range::default();
    let whole_days = s.duration_days.ceil() as usize;
    for day in 0..=whole_days {
        let w =
            sail_env::SpaceWeather::historical(&epoch.plus_seconds(day as f64 * 86_400.0)).ok()?;
        f107.add(w.f107);
        f107a.add(w.f107a);
    }
    Some((f107.0?, f107a.0?))
}

/// The slews of a run as `(into Sun, back to Earth)` pairs, by the start of the window.
fn slews_of_window(r: &CaseResult, start_h: f64, end_h: Option<f64>) -> Vec<&Slew> {
    r.stats
        .slews
        .iter()
        .filter(|w| {
            let t = w.start_s / 3600.0;
            (t - start_h).abs() < 1e-6 || end_h.is_some_and(|e| (t - e).abs() < 1e-6)
        })
        .collect()
}

fn window_rows(r: &CaseResult) -> String {
    let mut s = String::new();
    for (k, o) in r.report.offloads.iter().enumerate() {
        let ends = o.end_h.map_or("(open)".into(), |e| format!("{e:.2} h"));
        let length = o.end_h.map_or("—".into(), |e| h_min(e - o.start_h));
        let slews = slews_of_window(r, o.start_h, o.end_h);
        let text = |f: fn(&Slew) -> Option<f64>| {
            slews
                .iter()
                .map(|w| minutes(f(w)))
                .collect::<Vec<_>>()
                .join(" / ")
        };
        let z_error = slews
            .iter()
            .map(|w| deg(w.max_error_rad[2]))
            .collect::<Vec<_>>()
            .join(" / ");
        writeln!(
            s,
            "| {} | {:.2} h | {ends} | {length} | {} | {} | {z_error} |",
            k + 1,
            o.start_h,
            text(|w| w.rotation_s),
            text(|w| w.per_axis_s),
        )
        .unwrap();
    }
    s
}

// ---------------------------------------------------------------------------------
// The report.

/// The whole markdown file.
pub(super) fn write(all: &Results, fig: &Figures) -> String {
    let mut md = String::new();
    write_header(&mut md, all);
    write_glance(&mut md, all);
    write_model_a(&mut md, all, fig);
    write_model_b(&mut md, all, fig);
    writeln!(
        md,
        "## Sensitivity cases\n\nSection 4.4, on the `paper` preset, as MODEL.md (\"The paper's \
         sensitivity cases (4.4), as we read them\") reads them, and two cases of our own that \
         test explanations above.\n"
    )
    .unwrap();
    write_timestep(&mut md, all, fig);
    write_dipole(&mut md, all);
    write_cop(&mut md, all);
    write_optics(&mut md, all, fig);
    write_sun_target(&mut md, all);
    write_space_weather(&mut md, all);
    write_notes(&mut md, all);
    write_run_list(&mut md, all);
    md
}

fn write_header(md: &mut String, all: &Results) {
    writeln!(
        md,
        "# Reproducing Boughton & Yang, section 4\n\n\
         Generated by `sail report paper` (`sail_report::paper_reproduction` in \
         `crates/report`). Run it again to regenerate this file and the figures in \
         `{FIGURE_DIR}/`: the {} simulations are deterministic and the file carries no date, \
         so the output is the same each time.\n\n\
         The paper is *Attitude Control of Solar Sail with Reflectivity Control Devices* \
         (`shared/paper`); its conventions, the presets and the metric definitions are in \
         `shared/reference/MODEL.md`. Two presets of the same physics are compared:\n\n\
         - `paper`: the published paper's values, 7-day runs;\n\
         - `simulink-head`: the values in the authors' Simulink model (an earlier \
         manuscript), 6-day runs as in its figures.\n\n\
         Both integrate with ode3 at 30 s, with the controller and the wheels at the same \
         30 s, and both point the sail orbit-anti-normal in \"Sun mode\", as the authors' \
         model does (MODEL.md convention 4; true Sun pointing is a \
         [separate case](#true-sun-pointing)). The paper's numbers are quoted from its \
         section 4 text, not read off its figures. Each run can be repeated alone with the \
         `sail run` command in the [run list](#runs).\n",
        all.0.len()
    )
    .unwrap();
}

fn write_glance(md: &mut String, all: &Results) {
    let pa = all.get("paper-model-a");
    let pb = all.get("paper-model-b");
    let ob = all.get("rcd-optics-b");
    let sw = all.get("space-weather-b");
    let (slew_rot, slew_axes) = pb.stats.longest_slews_s();
    let quiet_ratio = sw.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM;
    let paper_rss = paper::MODEL_A_POINTING_RAD
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    writeln!(md, "## At a glance\n").unwrap();
    writeln!(
        md,
        "**Agrees with the paper.** Model A's X wheel saturates at {} (paper: just before \
         48 h) and its total pointing error is {} rad (paper {}). Model B offloads {} times \
         (paper {}), spends {} of the time in Sun mode (paper {}), its RCDs reach {} N m \
         (paper {}) and its Z wheel would saturate after {} (paper: more than {:.0} days). \
         The residual dipole of 0.2 A m² saturates Model B's Z wheel after {} (paper: \
         {:.0} days); the 2.42 cm CoP offset raises the SRP torque in Sun mode to {} N m \
         (paper {}); the weaker RCD optics give {} N m (paper {}).\n",
        hours(pa.report.saturation_time_h.x),
        sci_opt(pa.report.pointing_error_max_rad.total),
        sci(paper::MODEL_A_POINTING_TOTAL_RAD),
        pb.report.offloads.len(),
        paper::MODEL_B_OFFLOADS,
        pct(pb.report.sun_mode_fraction),
        pct(paper::MODEL_B_SUN_SHARE),
        sci(rcd_max(&pb.report)),
        sci(paper::MODEL_B_RCD_NM),
        days(pb.report.wheel_z_saturation_days),
        paper::MODEL_B_Z_DAYS,
        days(
            all.get("dipole-b")
                .report
                .saturation_time_h
                .z
                .map(|h| h / 24.0)
        ),
        paper::DIPOLE_Z_DAYS,
        sci(max3(all.get("cop-b").stats.srp.sun)),
        sci(paper::COP_SRP_SUN_NM),
        sci(rcd_max(&ob.report)),
        sci(paper::OPTICS_RCD_NM),
    )
    .unwrap();
    writeln!(md, "**The three biggest differences.**\n").unwrap();
    writeln!(
        md,
        "1. *Drag torque in Sun mode* ([§4.3](#model-b)): up to {} N m about Y against the \
         paper's {}, {:.1} times as much. The anti-normal sail meets the flow of the \
         co-rotating atmosphere at up to {} (against {} when Earth pointing), and the \
         density of July 2024, near solar maximum, is high: with quiet-Sun drivers \
         (F10.7 = F10.7A = 150, Ap = 4) the same torque is {} N m, {}. The paper does not \
         give its drivers.",
        sci(pb.stats.drag.sun[1]),
        sci(paper::MODEL_B_DRAG_Y_SUN_NM),
        pb.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM,
        deg(pb.stats.flow_incidence_sun_max_rad),
        deg(pb.stats.flow_incidence_earth_max_rad),
        sci(sw.stats.drag.sun[1]),
        if (0.85..1.15).contains(&quiet_ratio) {
            format!(
                "within {:.0} % of the paper's",
                100.0 * (quiet_ratio - 1.0).abs()
            )
        } else {
            format!("{quiet_ratio:.1} times the paper's")
        },
    )
    .unwrap();
    writeln!(
        md,
        "2. *Model A's per-axis pointing errors* ([§4.2](#model-a)): {} / {} / {} rad \
         against the paper's {} / {} / {}, while the totals agree. The paper's three values \
         cannot be the components of its own total: their root sum of squares is {} rad, a \
         third of its {} rad, and a maximum of ‖e‖ can never exceed that root sum.",
        sci_opt(pa.report.pointing_error_max_rad.x),
        sci_opt(pa.report.pointing_error_max_rad.y),
        sci_opt(pa.report.pointing_error_max_rad.z),
        sci(paper::MODEL_A_POINTING_RAD[0]),
        sci(paper::MODEL_A_POINTING_RAD[1]),
        sci(paper::MODEL_A_POINTING_RAD[2]),
        sci(paper_rss),
        sci(paper::MODEL_A_POINTING_TOTAL_RAD),
    )
    .unwrap();
    writeln!(
        md,
        "3. *The slew time* ([§4.3](#model-b)): {} against the paper's {:.0} min. Our metric \
         waits for the whole error rotation to fall below 10°, while the slew about X \
         briefly couples into a Z error of about 10°; read axis by axis, as one reads the \
         paper's Fig. 9, the longest slew takes {}.\n",
        minutes(slew_rot),
        paper::MODEL_B_SLEW_MIN,
        minutes(slew_axes),
    )
    .unwrap();
    writeln!(
        md,
        "**Smaller differences.** With the weaker RCD optics our windows last {} on average \
         against the paper's \"~{:.0} hours\" ([§4.4.4](#rcd-reflectivity-444)). Our offload \
         windows last {} against the paper's 4 h 58 min – 5 h 22 min: the shortest agrees, \
         ours barely vary. The 1 s and 10 s timesteps agree with 30 s up to the first slew and \
         drift apart after it; above 60 s the runs break down, as the paper found \
         ([§4.4.1](#timestep-441)).\n",
        mean(&windows_h(&ob.report)).map_or("—".into(), h_min),
        paper::OPTICS_WINDOW_H,
        window_range(&pb.report),
    )
    .unwrap();
}

fn write_model_a(md: &mut String, all: &Results, fig: &Figures) {
    let pa = all.get("paper-model-a");
    let sa = all.get("simulink-head-model-a");
    let paper_rss = paper::MODEL_A_POINTING_RAD
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    writeln!(
        md,
        "## Model A\n\nSection 4.2, Figs. 6–8: reaction wheels only, Earth pointing all the \
         time.\n\n\
         | quantity | paper (§4.2) | ours, `paper` | ours, `simulink-head` |\n|---|---|---|---|"
    )
    .unwrap();
    let row = |md: &mut String, what: &str, paper: &str, f: &dyn Fn(&CaseResult) -> String| {
        writeln!(md, "| {what} | {paper} | {} | {} |", f(pa), f(sa)).unwrap();
    };
    row(
        md,
        "X wheel saturation",
        &format!("just before {:.0} h", paper::MODEL_A_X_SATURATION_H),
        &|r| hours(r.report.saturation_time_h.x),
    );
    row(
        md,
        "Y wheel saturation",
        "— (after X the sail spins)",
        &|r| hours(r.report.saturation_time_h.y),
    );
    row(
        md,
        "Z wheel saturation",
        "— (after X the sail spins)",
        &|r| hours(r.report.saturation_time_h.z),
    );
    row(
        md,
        "max \\|ω\\| before the first saturation, X / Y / Z",
        "Y \"does not deviate far from 0\"",
        &wheel_triplet,
    );
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        row(
            md,
            &format!("pointing error max \\|e_{name}\\|"),
            &format!("{} rad", sci(paper::MODEL_A_POINTING_RAD[i])),
            &|r| {
                let p = &r.report.pointing_error_max_rad;
                format!("{} rad", sci_opt([p.x, p.y, p.z][i]))
            },
        );
    }
    row(
        md,
        "pointing error max ‖e‖",
        &format!("{} rad", sci(paper::MODEL_A_POINTING_TOTAL_RAD)),
        &|r| format!("{} rad", sci_opt(r.report.pointing_error_max_rad.total)),
    );
    row(
        md,
        "SRP torque max, X",
        &format!("nearly {} N m", sci(paper::MODEL_A_SRP_X_NM)),
        &|r| format!("{} N m", sci(r.stats.srp.earth[0])),
    );
    row(
        md,
        "disturbance max X / Y / Z",
        "X largest; X and Z biased, Y averages out (Fig. 8)",
        &|r| format!("{} N m", triplet(r.stats.disturbance.earth)),
    );
    row(md, "Sun angle φ to the sail normal", "", &|r| {
        deg_range(r.stats.sun_angle_earth_rad)
    });
    row(md, "Z-wheel drift before the first saturation", "", &|r| {
        z_drift_before_saturation(r).map_or("—".into(), |d| format!("{d:.1} rad/s per day"))
    });
    writeln!(
        md,
        "\nPointing errors are the XYZ error angles of MODEL.md convention 6 over Earth-mode \
         steps before any wheel saturates (and at least {:.0} minutes after a mode switch, \
         which Model A never makes); the torques and the Sun angle are taken over the same \
         steps.\n",
        SETTLE_AFTER_SWITCH_S / 60.0
    )
    .unwrap();
    let w = |r: &CaseResult| r.scenario.wheels.inertia_kg_m2 * r.scenario.wheels.speed_limit_rad_s;
    writeln!(
        md,
        "**Why they differ.**\n\n\
         - *Saturation.* The X wheel saturates at the paper's time in both presets, although \
         their wheels differ (I_w {:e} and {:e} kg m², ω_max {:.0} and {:.0} rad/s): both \
         store the same momentum, I_w·ω_max = {:.4} and {:.4} N m s, and it is the \
         disturbance torque that fills it. The Y and Z wheels saturate only after X: with X \
         pinned the attitude is lost, the sail spins (§4.2) and the other two wheels run up \
         chasing it. The paper reports X alone.\n\
         - *Per-axis pointing errors.* The paper's total, {} rad, matches ours ({} rad), but \
         its per-axis values do not fit it: in any run max‖e‖ ≤ √(Σ max|e_i|²), and the \
         paper's three values give {} rad. They must have been measured differently from the \
         total, perhaps with the paper's own Eqs. 25 and 27–29 (a difference of \
         quaternions, and angle formulas of the ZYX order) which, as MODEL.md convention 6 \
         notes, are not what the authors' model computes. Ours are the components of the \
         same error as our total: the X error, driven by the largest disturbance (Fig. 8), \
         makes up nearly all of it.\n\
         - *SRP torque.* Ours peaks at {} N m about X, the paper's \"nearly 1.2e-6 N m\". The \
         dawn–dusk orbit keeps the Sun {} from the nadir-pointing sail's normal, close to the \
         sail plane, so the force is mostly in-plane and its X torque comes from the 0.15 m \
         out-of-plane offset of the centre of pressure.\n",
        pa.scenario.wheels.inertia_kg_m2,
        sa.scenario.wheels.inertia_kg_m2,
        pa.scenario.wheels.speed_limit_rad_s,
        sa.scenario.wheels.speed_limit_rad_s,
        w(pa),
        w(sa),
        sci(paper::MODEL_A_POINTING_TOTAL_RAD),
        sci_opt(pa.report.pointing_error_max_rad.total),
        sci(paper_rss),
        sci(pa.stats.srp.earth[0]),
        deg_range(pa.stats.sun_angle_earth_rad),
    )
    .unwrap();
    for (id, r) in [("paper-model-a", pa), ("simulink-head-model-a", sa)] {
        for kind in [Kind::Lvlh, Kind::Wheels, Kind::Disturbance] {
            writeln!(
                md,
                "![{}: Model A {} (cf. Fig. {})]({})\n",
                r.case.preset,
                kind.describe(),
                kind.paper_figure(false),
                fig.of(id, kind)
            )
            .unwrap();
        }
    }
}

fn write_model_b(md: &mut String, all: &Results, fig: &Figures) {
    let pa = all.get("paper-model-a");
    let pb = all.get("paper-model-b");
    let sb = all.get("simulink-head-model-b");
    let sun = all.get("sun-target-b");
    let sw = all.get("space-weather-b");
    writeln!(
        md,
        "## Model B\n\nSection 4.3, Figs. 9–12: wheels plus four RCDs, with the Earth/Sun \
         two-mode logic.\n\n\
         | quantity | paper (§4.3) | ours, `paper` | ours, `simulink-head` |\n|---|---|---|---|"
    )
    .unwrap();
    let row = |md: &mut String, what: &str, paper: &str, f: &dyn Fn(&CaseResult) -> String| {
        writeln!(md, "| {what} | {paper} | {} | {} |", f(pb), f(sb)).unwrap();
    };
    row(
        md,
        "offloads (Sun-mode windows)",
        &format!("{} in 7 days", paper::MODEL_B_OFFLOADS),
        &|r| format!("{} in {:.0} days", r.report.offloads.len(), r.report.days),
    );
    row(
        md,
        "window length",
        &format!(
            "{} – {}",
            h_min(paper::MODEL_B_WINDOW_H[0]),
            h_min(paper::MODEL_B_WINDOW_H[1])
        ),
        &|r| window_range(&r.report),
    );
    row(
        md,
        "share of time in Sun mode",
        &pct(paper::MODEL_B_SUN_SHARE),
        &|r| pct(r.report.sun_mode_fraction),
    );
    row(
        md,
        "longest slew, error rotation < 10° (run metric)",
        &format!("within {:.0} min", paper::MODEL_B_SLEW_MIN),
        &|r| minutes(r.stats.longest_slews_s().0),
    );
    row(md, "longest slew, every axis \\|e_i\\| < 10°", "", &|r| {
        minutes(r.stats.longest_slews_s().1)
    });
    row(
        md,
        "RCD torque max, X / Y (whole run)",
        &format!("up to {} N m", sci(paper::MODEL_B_RCD_NM)),
        &|r| {
            format!(
                "{} / {} N m",
                sci(r.report.rcd_torque_max_nm.x),
                sci(r.report.rcd_torque_max_nm.y)
            )
        },
    );
    row(md, "RCD torque max, X / Y, settled Sun mode", "", &|r| {
        format!(
            "{} / {} N m",
            sci(r.stats.rcd.sun[0]),
            sci(r.stats.rcd.sun[1])
        )
    });
    row(md, "Sun angle φ, settled Sun mode", "", &|r| {
        deg_range(r.stats.sun_angle_sun_rad)
    });
    row(
        md,
        "drag torque max, Y, settled Sun mode",
        &format!("up to {} N m", sci(paper::MODEL_B_DRAG_Y_SUN_NM)),
        &|r| format!("{} N m", sci(r.stats.drag.sun[1])),
    );
    row(
        md,
        "drag torque max, Y, settled Earth mode",
        "smaller than in Sun mode",
        &|r| format!("{} N m", sci(r.stats.drag.earth[1])),
    );
    row(
        md,
        "flow incidence on the sail, max, settled Sun / Earth mode",
        "\"larger ram area\" in Sun mode",
        &|r| {
            format!(
                "{} / {}",
                deg(r.stats.flow_incidence_sun_max_rad),
                deg(r.stats.flow_incidence_earth_max_rad)
            )
        },
    );
    row(
        md,
        "disturbance max X / Y / Z, settled Sun mode",
        "X and Y up in Sun mode (Fig. 11)",
        &|r| format!("{} N m", triplet(r.stats.disturbance.sun)),
    );
    row(
        md,
        "disturbance max X / Y / Z, settled Earth mode",
        "",
        &|r| format!("{} N m", triplet(r.stats.disturbance.earth)),
    );
    row(
        md,
        "max \\|ω\\| X / Y / Z",
        "X and Y offloaded, no saturation",
        &wheel_triplet,
    );
    row(md, "Z-wheel drift", "grows over time (Fig. 10)", &|r| {
        format!("{:.1} rad/s per day", r.report.wheel_z_rate_rad_s_per_day)
    });
    row(
        md,
        "days to Z saturation (extrapolated)",
        &format!("more than {:.0}", paper::MODEL_B_Z_DAYS),
        &|r| days(r.report.wheel_z_saturation_days),
    );
    row(
        md,
        &format!(
            "pointing error max ‖e‖, Earth mode ≥ {:.0} min after a switch (run metric)",
            SETTLE_AFTER_SWITCH_S / 60.0
        ),
        "not given",
        &|r| format!("{} rad", sci_opt(r.report.pointing_error_max_rad.total)),
    );
    row(
        md,
        &format!(
            "pointing error max ‖e‖, Earth mode ≥ {:.0} min after a switch",
            HELD_AFTER_SWITCH_S / 60.0
        ),
        "not given",
        &|r| format!("{} rad", sci_opt(r.stats.pointing_held_max_total_rad)),
    );
    writeln!(
        md,
        "\n\"Settled\" counts steps at least {:.0} minutes after a mode switch and before any \
         saturation, so that a slew, which sweeps the sail through the flow and the Sun, \
         counts as neither mode. The flow incidence is the angle between the sail plane and \
         the velocity relative to an atmosphere turning with the Earth (§3.3.2).\n",
        SETTLE_AFTER_SWITCH_S / 60.0
    )
    .unwrap();
    for r in [pb, sb] {
        writeln!(
            md,
            "Sun-mode windows, `{}` (slews: into Sun mode / back to Earth mode):\n\n\
             | # | start | end | length | slew, rotation < 10° | slew, every axis < 10° | largest \\|e_z\\| in the slew |\n\
             |---|---|---|---|---|---|---|",
            r.case.preset
        )
        .unwrap();
        writeln!(md, "{}", window_rows(r)).unwrap();
    }

    let (slew_rot, slew_axes) = pb.stats.longest_slews_s();
    let z_in_slews = pb
        .stats
        .slews
        .iter()
        .map(|w| w.max_error_rad[2])
        .fold(0.0, f64::max);
    let g = &pb.scenario.controller.gain_schedule;
    let inertia_x = pb.scenario.spacecraft.inertia_kg_m2[0][0];
    let omega_n = (g.kp_high / inertia_x).sqrt();
    let zeta = g.kd_high / (2.0 * (g.kp_high * inertia_x).sqrt());
    let bang_bang_s =
        2.0 * (std::f64::consts::FRAC_PI_2 * inertia_x / pb.scenario.wheels.torque_limit_nm).sqrt();
    writeln!(
        md,
        "**Why they differ.**\n\n\
         - *Slew time.* The paper: \"rotation was conducted within 11 minutes to within 10° \
         of the target\". Our run metric (MODEL.md) waits until the whole error rotation, \
         2·acos|q0|, is below 10°, which takes up to {}. The slew is a rotation of 90° about \
         X, and on the way it couples into a Z error of up to {}, so the combined rotation \
         stays above 10° for a few minutes after every single angle is below it. Read axis \
         by axis, as one reads the three curves of the paper's Fig. 9, the longest slew takes \
         {}, the paper's number. The pace is set by the gain schedule, not the torque limit: \
         at large errors Kp = {:e} N m/rad and Kd = {:e} N m s/rad on I_xx = {} kg m² give a \
         natural frequency of {:.1e} rad/s and a damping ratio of {:.2}, where a bang-bang \
         slew at the {:e} N m limit would take {:.1} min.\n\
         - *Spread of the windows.* A window opens when the X wheel passes {:.0} rad/s and \
         closes when X and Y are both below {:.0} rad/s; in between the RCDs, less the X \
         disturbance, empty the X wheel. The start speed is the same every time and the Sun \
         geometry changes little in a week (φ stays within {} in Sun mode), so our windows \
         come out within minutes of one another. The paper's shortest window is ours; its \
         longest, 24 minutes more, needs a window that started with more momentum on Y (the \
         window waits for Y too) or met a larger disturbance. The level of the atmosphere is \
         not it: with quiet-Sun drivers our windows still span only {}. What is left are \
         the differences in the authors' set-up that vary from window to window, their \
         atmosphere's clock frozen at the epoch (MODEL.md convention 13) and their DE432t \
         ephemerides; the text does not allow us to tell.\n\
         - *RCD torque.* Ours peaks at {} N m, the value of Eq. 32 at φ = 0 (MODEL.md \
         convention 11), reached when a slew sweeps the sail normal across the Sun line. \
         Settled in the anti-normal attitude, φ = {} and the torque is {} N m. The paper's \
         {} N m lies between, at φ = {} by the same equation: a maximum that depends on how \
         close to φ = 0 a 30 s sample falls during a slew.\n\
         - *Drag in Sun mode.* The paper puts the larger Y disturbance of Sun mode down to \
         drag on a larger ram area. In the anti-normal attitude the sail normal is \
         perpendicular to the orbital velocity, but the atmosphere turns with the Earth, and \
         in this near-polar orbit its eastward motion (up to ~0.5 km/s) crosses the track: \
         the flow meets the sail at up to {} in Sun mode against {} when Earth pointing, \
         where the normal is radial. Hence {} N m of Y drag torque in Sun mode against {} N m \
         in Earth mode, {:.1} times the paper's {}. The force is proportional to the density, \
         and the historical drivers of this week{} are those of a solar maximum; with the \
         quiet-Sun drivers F10.7 = F10.7A = 150, Ap = 4 ([below](#atmosphere-drivers)) the \
         torque falls to {} N m, {}. True Sun pointing, whose larger ram area is the paper's \
         words, raises it to {} N m ([below](#true-sun-pointing)). The paper does not say \
         which drivers it used.\n\
         - *Z wheel.* Our extrapolation, {}, agrees with \"more than 50 days\". The \
         `simulink-head` wheel drifts less in speed ({:.1} against {:.1} rad/s per day) but, \
         with its {:.1} times larger rotor, more in momentum ({:.1e} against {:.1e} N m s per \
         day) into the same capacity, hence {}.\n\
         - *Pointing in Model B.* The paper gives none. Twenty minutes after a switch back to \
         Earth mode the slew has not quite settled, so the run metric ({} rad) measures its \
         tail; from an hour after a switch the largest error is {} rad{}.\n",
        minutes(slew_rot),
        deg(z_in_slews),
        minutes(slew_axes),
        g.kp_high,
        g.kd_high,
        inertia_x,
        omega_n,
        zeta,
        pb.scenario.wheels.torque_limit_nm,
        bang_bang_s / 60.0,
        pb.scenario.modes.sun_mode_on_rad_s,
        pb.scenario.modes.sun_mode_off_rad_s,
        deg_range(pb.stats.sun_angle_sun_rad),
        window_range(&sw.report),
        sci(rcd_max(&pb.report)),
        deg_range(pb.stats.sun_angle_sun_rad),
        sci(pb.stats.rcd.sun[0]),
        sci(paper::MODEL_B_RCD_NM),
        sun_angle_for_rcd_torque(&pb.scenario, paper::MODEL_B_RCD_NM).map_or("—".into(), deg),
        deg(pb.stats.flow_incidence_sun_max_rad),
        deg(pb.stats.flow_incidence_earth_max_rad),
        sci(pb.stats.drag.sun[1]),
        sci(pb.stats.drag.earth[1]),
        pb.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM,
        sci(paper::MODEL_B_DRAG_Y_SUN_NM),
        historical_drivers(&pb.scenario).map_or(String::new(), |((f0, f1), (a0, a1))| format!(
            " (F10.7 {f0:.0}–{f1:.0}, F10.7A {a0:.0}–{a1:.0})"
        )),
        sci(sw.stats.drag.sun[1]),
        if (0.85..1.15).contains(&(sw.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM)) {
            "the paper's value"
        } else {
            "closer to the paper's value"
        },
        sci(sun.stats.drag.sun[1]),
        days(pb.report.wheel_z_saturation_days),
        sb.report.wheel_z_rate_rad_s_per_day.abs(),
        pb.report.wheel_z_rate_rad_s_per_day.abs(),
        sb.scenario.wheels.inertia_kg_m2 / pb.scenario.wheels.inertia_kg_m2,
        sb.report.wheel_z_rate_rad_s_per_day.abs() * sb.scenario.wheels.inertia_kg_m2,
        pb.report.wheel_z_rate_rad_s_per_day.abs() * pb.scenario.wheels.inertia_kg_m2,
        days(sb.report.wheel_z_saturation_days),
        sci_opt(pb.report.pointing_error_max_rad.total),
        sci_opt(pb.stats.pointing_held_max_total_rad),
        match (
            pb.stats.pointing_held_max_total_rad,
            pa.report.pointing_error_max_rad.total
        ) {
            (Some(b), Some(a)) if (b - a).abs() <= 1e-12 * a => {
                ", Model A's: until the first switch the two models are the same run, and the \
                 largest error falls in that part"
                    .to_string()
            }
            (Some(_), Some(a)) => format!(", against Model A's {}", sci(a)),
            _ => String::new(),
        }
    )
    .unwrap();
    for (id, r) in [("paper-model-b", pb), ("simulink-head-model-b", sb)] {
        for kind in [Kind::Lvlh, Kind::Wheels, Kind::Disturbance, Kind::Rcd] {
            writeln!(
                md,
                "![{}: Model B {} (cf. Fig. {})]({})\n",
                r.case.preset,
                kind.describe(),
                kind.paper_figure(true),
                fig.of(id, kind)
            )
            .unwrap();
        }
    }
}

/// Comparisons of the timestep runs stop this long before the first event, h.
const BEFORE_EVENT_H: f64 = 0.25;

/// A little before the first offload, or for Model A the X saturation, h.
fn first_event_h(r: &CaseResult) -> Option<f64> {
    first_offload_h(r)
        .or(r.report.saturation_time_h.x)
        .map(|t| t - BEFORE_EVENT_H)
}

fn write_timestep(md: &mut String, all: &Results, fig: &Figures) {
    writeln!(
        md,
        "### Timestep (4.4.1)\n\n\
         The paper: 30 s gave results \"similar to that of 10 seconds and 1 second timesteps \
         for shorter intervals\", and steps above 60 s \"resulted in discrepancies in the \
         angular velocities of the reaction wheels\". The control period and the wheel Δt \
         follow the step (MODEL.md convention 18); the adaptive reference (Dormand–Prince \
         5(4), relative tolerance 1e-9) keeps the 30 s control period. \
         `environment.slow_update_s` stays 120 s, a whole multiple of every control period \
         here. Δω compares the wheel speeds with the 30 s run of the same model at common \
         sample times (every 30 s, or every step when longer), up to {:.0} minutes before the \
         30 s run's first event (Model B: its first offload; Model A: its X saturation), and \
         over the whole run.\n\n\
         | step | model | status | X saturation | first offload | offloads | Sun share | longest slew (rotation) | max Δω vs 30 s, before the first event | max Δω vs 30 s, whole run | mean orbit radius, last − first revolution |\n\
         |---|---|---|---|---|---|---|---|---|---|---|",
        60.0 * BEFORE_EVENT_H
    )
    .unwrap();
    for model in ["a", "b"] {
        let reference = all.get(&format!("paper-model-{model}"));
        let until = first_event_h(reference);
        for (id, label) in timestep_ids(model) {
            let r = all.get(&id);
            let is_reference = id == reference.case.id;
            let diff = |until: Option<f64>| {
                if is_reference {
                    "—".to_string()
                } else {
                    max_wheel_difference(&r.trace, &reference.trace, until)
                        .map_or("—".into(), |d| format!("{d:.0} rad/s"))
                }
            };
            writeln!(
                md,
                "| {label} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                model.to_uppercase(),
                status_short(&r.report),
                hours(r.report.saturation_time_h.x),
                hours(first_offload_h(r)),
                r.report.offloads.len(),
                pct(r.report.sun_mode_fraction),
                minutes(r.stats.longest_slews_s().0),
                diff(until),
                diff(None),
                radius_change_km(r).map_or("—".into(), |d| format!("{d:+.1} km")),
            )
            .unwrap();
        }
    }
    let a30 = all.get("paper-model-a");
    let b30 = all.get("paper-model-b");
    let b1 = all.get("step-1s-b");
    let b10 = all.get("step-10s-b");
    let b60 = all.get("step-60s-b");
    let a120 = all.get("step-120s-a");
    let b120 = all.get("step-120s-b");
    let dopri = all.get("dopri45-b");
    let kd_low = b30.scenario.controller.gain_schedule.kd_low;
    let ixx = b30.scenario.spacecraft.inertia_kg_m2[0][0];
    let damping = |ts: f64| kd_low * ts / ixx;
    let before = first_event_h(b30);
    let d = |r: &CaseResult, until: Option<f64>| {
        max_wheel_difference(&r.trace, &b30.trace, until)
            .map_or("—".into(), |d| format!("{d:.0}"))
    };
    writeln!(
        md,
        "\n**Reading.**\n\n\
         - *Model A* hardly notices the step up to 60 s: X saturates at {} with 1 s and {} \
         with 30 s, because a wheel only integrates a slowly varying disturbance.\n\
         - *Model B agrees \"for shorter intervals\"*, as the paper says: up to the first \
         offload at {} the 1 s and 10 s wheels stay within {} and {} rad/s of the 30 s ones. \
         The slews are what differ: {} with 1 s, {} with 10 s, {} with 30 s and {} with 60 s. \
         The PD is discrete (MODEL.md convention 7): its derivative is a difference over one \
         control period, held for the next, so the longer the period the more the loop lags, \
         the less it is damped and the faster it turns; at 1 s it is close to the continuous \
         PD, critically damped and slow. A longer slew sweeps the sail through the flow and \
         the Sun for longer, each window starts from different wheel speeds, and the later \
         windows shift ({} offloads with 1 s, {} with 10 s, {} with 30 s); over the week the \
         wheels differ by up to {} and {} rad/s.\n\
         - *For the wheels the integrator is not the issue at 30 s*: the adaptive reference \
         with the same 30 s control period stays within {} rad/s of the ode3 run up to the \
         first offload; the {} rad/s over the week grow out of the slews, which amplify any \
         small difference. For the orbit it is: ode3 at 30 s moves the mean radius by {} in \
         a week, where the adaptive reference and the 1 s run move it by {} and {}. That is \
         ode3's truncation error, which grows as the cube of the step (third order): {} \
         at 60 s.\n\
         - *Above 60 s the scheme breaks down*, as the paper found. The derivative term \
         removes Kd·Ts/I of the body rate per period: {:.2} at 30 s, {:.2} at 60 s and {:.2} \
         at 120 s (low-error gains, X axis). Past 1 every correction overshoots, and with \
         the one-period hold the loop goes unstable: at 120 s Model A saturates its X wheel at \
         {} and tumbles until the run stops ({}); Model B never settles ({} offloads, the \
         first at {}), and its orbit, at about fifty ode3 steps per revolution, climbs {} \
         until it leaves the magnetic model's altitude range ({}).\n",
        hours(all.get("step-1s-a").report.saturation_time_h.x),
        hours(a30.report.saturation_time_h.x),
        hours(first_offload_h(b30)),
        d(b1, before),
        d(b10, before),
        minutes(b1.stats.longest_slews_s().0),
        minutes(b10.stats.longest_slews_s().0),
        minutes(b30.stats.longest_slews_s().0),
        minutes(b60.stats.longest_slews_s().0),
        b1.report.offloads.len(),
        b10.report.offloads.len(),
        b30.report.offloads.len(),
        d(b1, None),
        d(b10, None),
        d(dopri, before),
        d(dopri, None),
        radius_change_km(b30).map_or("—".into(), |d| format!("{d:+.1} km")),
        radius_change_km(dopri).map_or("—".into(), |d| format!("{d:+.1} km")),
        radius_change_km(b1).map_or("—".into(), |d| format!("{d:+.1} km")),
        radius_change_km(b60).map_or("—".into(), |d| format!("{d:+.1} km")),
        damping(30.0),
        damping(60.0),
        damping(120.0),
        hours(a120.report.saturation_time_h.x),
        status_short(&a120.report),
        b120.report.offloads.len(),
        hours(first_offload_h(b120)),
        radius_change_km(b120).map_or("—".into(), |d| format!("{d:+.0} km")),
        status_short(&b120.report),
    )
    .unwrap();
    writeln!(
        md,
        "![Model B wheel speeds against the timestep (§4.4.1)]({})\n",
        fig.timestep
    )
    .unwrap();
}

/// A table of the nominal and changed runs of Models A and B.
fn four_column_row(
    md: &mut String,
    what: &str,
    paper: &str,
    runs: [&CaseResult; 4],
    f: &dyn Fn(&CaseResult) -> String,
) {
    writeln!(
        md,
        "| {what} | {paper} | {} | {} | {} | {} |",
        f(runs[0]),
        f(runs[1]),
        f(runs[2]),
        f(runs[3])
    )
    .unwrap();
}

fn write_dipole(md: &mut String, all: &Results) {
    let runs = [
        all.get("paper-model-a"),
        all.get("dipole-a"),
        all.get("paper-model-b"),
        all.get("dipole-b"),
    ];
    writeln!(
        md,
        "### Residual dipole (4.4.2)\n\n\
         ‖M‖ = 0.2 A m² instead of 9e-3: `spacecraft.residual_dipole_a_m2 = {DIPOLE}`.\n\n\
         | quantity | paper | Model A, nominal | Model A, 0.2 A m² | Model B, nominal | Model B, 0.2 A m² |\n\
         |---|---|---|---|---|---|"
    )
    .unwrap();
    four_column_row(md, "Z wheel saturation", "after four days", runs, &|r| {
        hours(r.report.saturation_time_h.z)
    });
    four_column_row(md, "X wheel saturation", "", runs, &|r| {
        hours(r.report.saturation_time_h.x)
    });
    four_column_row(
        md,
        "Z-wheel drift before any saturation (rad/s per day)",
        "\"greatly increases\"",
        runs,
        &|r| z_drift_before_saturation(r).map_or("—".into(), |d| format!("{d:.1}")),
    );
    four_column_row(
        md,
        "magnetic torque max X / Y / Z, settled Earth mode (N m)",
        "the dominant torque",
        runs,
        &|r| triplet(r.stats.magnetic.earth),
    );
    four_column_row(
        md,
        "SRP torque max X / Y / Z, settled Earth mode (N m)",
        "",
        runs,
        &|r| triplet(r.stats.srp.earth),
    );
    four_column_row(
        md,
        "drag torque max X / Y / Z, settled Earth mode (N m)",
        "",
        runs,
        &|r| triplet(r.stats.drag.earth),
    );
    four_column_row(md, "offloads", "", runs, &|r| {
        if r.scenario.is_model_b() {
            r.report.offloads.len().to_string()
        } else {
            "—".into()
        }
    });
    writeln!(
        md,
        "\n**Reading.** As the paper says, the magnetic torque becomes the largest torque in \
         Earth pointing ({:.1} times the largest SRP torque) and Model B's Z wheel, which the \
         RCDs cannot unload, saturates after {} (the paper: four days). The X and Y torques \
         grow too, so Model B offloads {} times instead of {}. Without RCDs, Model A's X wheel \
         still goes first.\n",
        max3(runs[3].stats.magnetic.earth) / max3(runs[3].stats.srp.earth),
        days(runs[3].report.saturation_time_h.z.map(|h| h / 24.0)),
        runs[3].report.offloads.len(),
        runs[2].report.offloads.len(),
    )
    .unwrap();
}

fn write_cop(md: &mut String, all: &Results) {
    let runs = [
        all.get("paper-model-a"),
        all.get("cop-a"),
        all.get("paper-model-b"),
        all.get("cop-b"),
    ];
    writeln!(
        md,
        "### Centre of pressure (4.4.3)\n\n\
         A 2.42 cm in-plane offset for both c_s and c_a: \
         `sail.cop_srp_m = sail.cop_drag_m = {COP}`.\n\n\
         | quantity | paper | Model A, nominal | Model A, 2.42 cm | Model B, nominal | Model B, 2.42 cm |\n\
         |---|---|---|---|---|---|"
    )
    .unwrap();
    let model_b_only = |f: &dyn Fn(&CaseResult) -> String, r: &CaseResult| {
        if r.scenario.is_model_b() {
            f(r)
        } else {
            "—".into()
        }
    };
    four_column_row(
        md,
        "SRP torque max X / Y / Z, settled Sun mode (N m)",
        &format!("up to {}", sci(paper::COP_SRP_SUN_NM)),
        runs,
        &|r| model_b_only(&|r| triplet(r.stats.srp.sun), r),
    );
    four_column_row(
        md,
        "SRP torque max X / Y / Z, settled Earth mode (N m)",
        "",
        runs,
        &|r| triplet(r.stats.srp.earth),
    );
    four_column_row(md, "X wheel saturation", "", runs, &|r| {
        hours(r.report.saturation_time_h.x)
    });
    four_column_row(md, "offloads; window length", "", runs, &|r| {
        model_b_only(
            &|r| format!("{}; {}", r.report.offloads.len(), window_range(&r.report)),
            r,
        )
    });
    four_column_row(md, "Sun share", "", runs, &|r| {
        model_b_only(&|r| pct(r.report.sun_mode_fraction), r)
    });
    let nominal = runs[2];
    let cop = runs[3];
    writeln!(
        md,
        "\n**Reading.** The SRP torque in Sun mode reaches {} N m, the paper's 5.5e-6 N m \
         ({:+.0} % on the nominal {} N m). In Sun mode the Sun is {} from the sail normal, the \
         force is mostly normal and its lever is the in-plane offset, which this case moves. \
         In Earth pointing the Sun is {} from the normal, the force is mostly in-plane and \
         its lever is the 0.15 m out-of-plane offset, which this case leaves alone: Model A's \
         X torque grows by {:+.0} % only and its X wheel saturates at {} instead of {}. The \
         paper gives nothing else for this case; in ours the larger torque the RCDs work \
         against stretches the windows to {}.\n",
        sci(max3(cop.stats.srp.sun)),
        100.0 * (max3(cop.stats.srp.sun) / max3(nominal.stats.srp.sun) - 1.0),
        sci(max3(nominal.stats.srp.sun)),
        deg_range(nominal.stats.sun_angle_sun_rad),
        deg_range(runs[0].stats.sun_angle_earth_rad),
        100.0 * (runs[1].stats.srp.earth[0] / runs[0].stats.srp.earth[0] - 1.0),
        hours(runs[1].report.saturation_time_h.x),
        hours(runs[0].report.saturation_time_h.x),
        window_range(&cop.report),
    )
    .unwrap();
}

fn write_optics(md: &mut String, all: &Results, fig: &Figures) {
    let pb = all.get("paper-model-b");
    let ob = all.get("rcd-optics-b");
    writeln!(
        md,
        "### RCD reflectivity (4.4.4)\n\n\
         \"50 % increase in absorption rate when ON\": `rcd.on_optics = {ON_OPTICS}` (ρa \
         0.2 → 0.3, taken from ρs).\n\n\
         | quantity | paper | Model B, nominal | Model B, ON 0.4/0.3/0.3 |\n|---|---|---|---|"
    )
    .unwrap();
    let row = |md: &mut String, what: &str, paper: &str, f: &dyn Fn(&CaseResult) -> String| {
        writeln!(md, "| {what} | {paper} | {} | {} |", f(pb), f(ob)).unwrap();
    };
    row(
        md,
        "RCD torque max, X / Y",
        &format!("up to {} N m", sci(paper::OPTICS_RCD_NM)),
        &|r| {
            format!(
                "{} / {} N m",
                sci(r.report.rcd_torque_max_nm.x),
                sci(r.report.rcd_torque_max_nm.y)
            )
        },
    );
    row(md, "RCD torque at φ = 0, Eq. 32", "", &|r| {
        format!("{} N m", sci(rcd_pair_torque_nm(&r.scenario, 0.0)))
    });
    row(md, "RCD torque max, X, settled Sun mode", "", &|r| {
        format!("{} N m", sci(r.stats.rcd.sun[0]))
    });
    row(
        md,
        "window length",
        &format!("~{:.0} h", paper::OPTICS_WINDOW_H),
        &|r| window_range(&r.report),
    );
    row(md, "offloads; Sun share", "still offloads", &|r| {
        format!(
            "{}; {}",
            r.report.offloads.len(),
            pct(r.report.sun_mode_fraction)
        )
    });
    row(md, "max \\|ω\\| X / Y / Z", "no saturation", &wheel_triplet);
    row(md, "disturbance max X, settled Sun mode", "", &|r| {
        format!("{} N m", sci(r.stats.disturbance.sun[0]))
    });
    let nominal_h = mean(&windows_h(&pb.report));
    let weak_h = mean(&windows_h(&ob.report));
    let rcd_ratio = ob.stats.rcd.sun[0] / pb.stats.rcd.sun[0];
    let (Some(nominal_h), Some(weak_h)) = (nominal_h, weak_h) else {
        return;
    };
    // With the same momentum to remove, T ∝ 1/(τ_RCD − τ_d): solve for the mean τ_d.
    let growth = weak_h / nominal_h;
    let (t_nominal, t_weak) = (pb.stats.rcd.sun[0], ob.stats.rcd.sun[0]);
    let opposing = (growth * t_weak - t_nominal) / (growth - 1.0);
    let open = ob.report.offloads.iter().any(|o| o.end_h.is_none());
    let quiet = all.get("space-weather-b");
    writeln!(
        md,
        "\n**Why they differ.** The torque matches the paper's {} N m; it is Eq. 32 at φ = 0 \
         with the new optics. Our windows last {} on average, the paper's \"~10 hours\". A \
         window lasts as long as the X wheel's momentum at the switch (the same in both runs) \
         takes to be emptied by the *net* torque: the RCD torque less the mean X disturbance \
         it works against. Settled in Sun mode the RCD torque falls to {:.0} % of nominal, \
         but the window grows {:.2}-fold ({} → {}) rather than {:.2}-fold. Solving \
         T ∝ 1/(τ_RCD − τ_d) for the two runs gives a mean opposing torque τ_d ≈ {} N m, \
         {:.0} % of the nominal RCD torque; a 10-hour window would need τ_d ≈ {} N m. The \
         opposing X torque is solar pressure, not drag: with the quiet-Sun atmosphere \
         ([below](#atmosphere-drivers)) the largest X disturbance in Sun mode is still {} N m \
         (historical drivers: {} N m). At φ = {} it is mostly the normal SRP force on the \
         1 cm in-plane offset of the centre of pressure, plus the smaller in-plane force on \
         the 0.15 m out-of-plane offset: Sun geometry, optics and offsets that the paper \
         states, so its text gives no reason for an opposing torque a third smaller. The \
         paper's \"~10 hours\" may also be a loose figure.{}\n",
        sci(paper::OPTICS_RCD_NM),
        h_min(weak_h),
        100.0 * rcd_ratio,
        growth,
        h_min(nominal_h),
        h_min(weak_h),
        1.0 / rcd_ratio,
        sci(opposing),
        100.0 * opposing / t_nominal,
        sci({
            let g = paper::OPTICS_WINDOW_H / nominal_h;
            (g * t_weak - t_nominal) / (g - 1.0)
        }),
        sci(quiet.stats.disturbance.sun[0]),
        sci(pb.stats.disturbance.sun[0]),
        deg_range(pb.stats.sun_angle_sun_rad),
        if open {
            " The last window is still open at the end of the 7 days."
        } else {
            ""
        }
    )
    .unwrap();
    writeln!(
        md,
        "![Model B wheel speeds in the sensitivity cases]({})\n",
        fig.sensitivity
    )
    .unwrap();
}

fn write_sun_target(md: &mut String, all: &Results) {
    let pb = all.get("paper-model-b");
    let sun = all.get("sun-target-b");
    writeln!(
        md,
        "### True Sun pointing\n\n\
         The paper's text speaks of Sun pointing (sail normal on the Sun line), but its \
         numbers come from the authors' orbit-anti-normal attitude (MODEL.md convention 4). \
         `modes.sun_target = \"sun\"` points body +z at the Sun, with +x as close to \
         along-track as it can be, which tilts the sail into the flow.\n\n\
         | quantity | paper (§4.3) | orbit anti-normal (preset) | true Sun |\n|---|---|---|---|"
    )
    .unwrap();
    let row = |md: &mut String, what: &str, paper: &str, f: &dyn Fn(&CaseResult) -> String| {
        writeln!(md, "| {what} | {paper} | {} | {} |", f(pb), f(sun)).unwrap();
    };
    row(
        md,
        "offloads; window length",
        "4; 4 h 58 min – 5 h 22 min",
        &|r| format!("{}; {}", r.report.offloads.len(), window_range(&r.report)),
    );
    row(md, "Sun share", &pct(paper::MODEL_B_SUN_SHARE), &|r| {
        pct(r.report.sun_mode_fraction)
    });
    row(md, "Sun angle φ, settled Sun mode", "", &|r| {
        deg_range(r.stats.sun_angle_sun_rad)
    });
    row(md, "flow incidence max, settled Sun mode", "", &|r| {
        deg(r.stats.flow_incidence_sun_max_rad)
    });
    row(
        md,
        "drag torque max X / Y / Z, settled Sun mode (N m)",
        &format!("Y up to {}", sci(paper::MODEL_B_DRAG_Y_SUN_NM)),
        &|r| triplet(r.stats.drag.sun),
    );
    row(
        md,
        "SRP torque max X / Y / Z, settled Sun mode (N m)",
        "",
        &|r| triplet(r.stats.srp.sun),
    );
    row(
        md,
        "RCD torque max, X / Y",
        &format!("up to {} N m", sci(paper::MODEL_B_RCD_NM)),
        &|r| {
            format!(
                "{} / {} N m",
                sci(r.report.rcd_torque_max_nm.x),
                sci(r.report.rcd_torque_max_nm.y)
            )
        },
    );
    row(
        md,
        "longest slew (rotation / every axis < 10°)",
        "within 11 min",
        &|r| {
            let (a, b) = r.stats.longest_slews_s();
            format!("{} / {}", minutes(a), minutes(b))
        },
    );
    row(md, "days to Z saturation", "more than 50", &|r| {
        days(r.report.wheel_z_saturation_days)
    });
    writeln!(
        md,
        "\n**Reading.** Turned to the Sun, the sail meets the flow at up to {} and its Y drag \
         torque in Sun mode rises to {} N m, the \"larger ram area\" the paper describes, \
         while the RCDs work at φ ≈ 0. The offload count and share stay close to the paper's \
         either way, so its section 4.3 numbers do not tell the two attitudes apart; only the \
         drag torque does, and it is larger than the paper's in both.\n",
        deg(sun.stats.flow_incidence_sun_max_rad),
        sci(sun.stats.drag.sun[1]),
    )
    .unwrap();
}

fn write_space_weather(md: &mut String, all: &Results) {
    let pb = all.get("paper-model-b");
    let sw = all.get("space-weather-b");
    writeln!(
        md,
        "### Atmosphere drivers\n\n\
         Not a case of the paper: a test of the drag explanation in [Model B](#model-b). \
         `environment.space_weather = {FIXED_SPACE_WEATHER}` replaces the historical record \
         by fixed, quiet-Sun NRLMSISE-00 drivers (values many front ends default to).\n\n\
         | quantity | paper (§4.3) | historical drivers (preset) | F10.7 = F10.7A = 150, Ap = 4 |\n|---|---|---|---|"
    )
    .unwrap();
    let row = |md: &mut String, what: &str, paper: &str, f: &dyn Fn(&CaseResult) -> String| {
        writeln!(md, "| {what} | {paper} | {} | {} |", f(pb), f(sw)).unwrap();
    };
    row(
        md,
        "drag torque max, Y, settled Sun mode",
        &format!("up to {} N m", sci(paper::MODEL_B_DRAG_Y_SUN_NM)),
        &|r| format!("{} N m", sci(r.stats.drag.sun[1])),
    );
    row(
        md,
        "disturbance max X / Y / Z, settled Sun mode",
        "",
        &|r| format!("{} N m", triplet(r.stats.disturbance.sun)),
    );
    row(
        md,
        "offloads; window length",
        "4; 4 h 58 min – 5 h 22 min",
        &|r| format!("{}; {}", r.report.offloads.len(), window_range(&r.report)),
    );
    row(md, "Sun share", &pct(paper::MODEL_B_SUN_SHARE), &|r| {
        pct(r.report.sun_mode_fraction)
    });
    row(md, "days to Z saturation", "more than 50", &|r| {
        days(r.report.wheel_z_saturation_days)
    });
    writeln!(
        md,
        "\n**Reading.** The drag scales with the density: quiet-Sun drivers take the Sun-mode \
         Y drag torque from {} to {} N m, {:.2} times the paper's {} N m. {} of July 2024{}. The \
         offload count and Sun share hardly change, because the RCDs work against the X \
         torque, which is solar pressure (the X disturbance is {} N m either way), while the \
         Y wheel, which the drag loads, stays far below the Sun-mode threshold. The Z wheel \
         fills faster ({} against {}), which is still \"more than 50 days\".\n",
        sci(pb.stats.drag.sun[1]),
        sci(sw.stats.drag.sun[1]),
        sw.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM,
        sci(paper::MODEL_B_DRAG_Y_SUN_NM),
        if (0.85..1.15).contains(&(sw.stats.drag.sun[1] / paper::MODEL_B_DRAG_Y_SUN_NM)) {
            "The paper's number is what a quiet-Sun atmosphere gives, not the historical one"
        } else {
            "A quiet-Sun atmosphere comes closer to the paper's number than the historical one"
        },
        historical_drivers(&pb.scenario).map_or(String::new(), |((f0, f1), (a0, a1))| format!(
            " (F10.7 {f0:.0}–{f1:.0}, F10.7A {a0:.0}–{a1:.0})"
        )),
        sci(sw.stats.disturbance.sun[0]),
        days(sw.report.wheel_z_saturation_days),
        days(pb.report.wheel_z_saturation_days),
    )
    .unwrap();
}

fn write_notes(md: &mut String, all: &Results) {
    let pa = all.get("paper-model-a");
    let ts = pa
        .series
        .as_ref()
        .expect("preset runs keep their time series");
    let first = |name: &str| column(ts, name).first().copied().unwrap_or(f64::NAN);
    writeln!(
        md,
        "## Notes on the figures\n\n\
         - The per-run figures show every control step (30 s); the timestep and sensitivity \
         figures a sample every 30 s of simulated time. Torques are in µN m (1e-6 N m). X is \
         blue, Y orange, Z purple, as in the paper.\n\
         - The LVLH angles are the ZYX angles of C_body·C_RSWᵀ (MODEL.md), by the \
         formulas of the paper's Eqs. 27–29. In Earth pointing ours read ({:.4}, {:.4}, \
         {:.4}) rad about ({}), MODEL.md says ≈ (π/2, 0, −π/2). With the Earth-pointing axes \
         of MODEL.md convention 3 the matrix has the rows (0, 1, 0), (0, 0, −1), (−1, 0, 0), \
         so φ = atan2(C23, C33) = atan2(−1, 0) = −π/2 and ψ = atan2(C12, C11) = \
         atan2(1, 0) = +π/2: the signs of MODEL.md's values look like a slip (or another \
         sense of rotation). The paper's text does not say which its Figs. 6 and 9 show.\n\
         - Model A has no RCDs and so no RCD-torque figure, as in the paper.\n",
        first("lvlh_angle_x_rad"),
        first("lvlh_angle_y_rad"),
        first("lvlh_angle_z_rad"),
        AXIS_NAMES.join(", "),
    )
    .unwrap();
}

fn write_run_list(md: &mut String, all: &Results) {
    writeln!(
        md,
        "## Runs\n\n| case | command | steps | status |\n|---|---|---|---|"
    )
    .unwrap();
    for r in &all.0 {
        writeln!(
            md,
            "| {} | `{}` | {} | {} |",
            r.case.id,
            r.case.command(),
            r.report.steps,
            status(&r.report)
        )
        .unwrap();
    }
}
