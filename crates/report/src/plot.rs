//! PNG line charts against time in hours, in the style of the paper's Figs. 6–12: one
//! panel or several stacked, X blue, Y orange, Z purple, a legend, axes with units.
//!
//! Text is drawn by plotters' `ab_glyph` backend from the DejaVu Sans file embedded in
//! this crate, so no system font library is needed.

use crate::ReportError;
use plotters::prelude::*;
use std::path::Path;
use std::sync::OnceLock;

/// DejaVu Sans 2.37 (fonts/LICENSE-DejaVu.txt).
static FONT_TTF: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
/// The family name the charts ask for.
const FONT: &str = "sans-serif";

/// The paper's colours: X blue, Y orange, Z purple (Figs. 6–12).
pub const AXIS_COLOURS: [RGBColor; 3] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(126, 47, 142),
];

/// More colours for many series (the timestep comparison).
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(126, 47, 142),
    RGBColor(0, 0, 0),
];

/// About this many labels on a y axis.
const Y_TICKS: usize = 10;

/// One line of a chart.
pub struct Series<'a> {
    /// Legend text.
    pub label: String,
    /// Time, h.
    pub t_h: &'a [f64],
    /// Values, in the panel's unit.
    pub y: Vec<f64>,
    /// Colour.
    pub colour: RGBColor,
    /// Line width, pixels. Keep it at 1 or 2: plotters joins thicker polylines with
    /// mitres, which shoot spikes out of sharp reversals.
    pub width: u32,
    /// Draw open circles at every `n`-th point instead of a line (a reference run that
    /// lies under another).
    pub markers_every: Option<usize>,
}

impl<'a> Series<'a> {
    /// A 1-pixel line.
    pub fn new(label: String, t_h: &'a [f64], y: Vec<f64>, colour: RGBColor) -> Self {
        Self {
            label,
            t_h,
            y,
            colour,
            width: 1,
            markers_every: None,
        }
    }
}

/// One panel: a y-axis description (with its unit) and its lines.
pub struct Panel<'a> {
    /// Title of the panel (above it).
    pub title: String,
    /// Y-axis description with unit, e.g. `wheel speed (rad/s)`.
    pub y_desc: String,
    /// The lines, drawn in order (the last on top).
    pub series: Vec<Series<'a>>,
    /// A fixed y range (values outside are clipped), or `None` for the data's.
    pub y_range: Option<(f64, f64)>,
}

fn register_font() -> Result<(), ReportError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| plotters::style::register_font(FONT, FontStyle::Normal, FONT_TTF).is_ok());
    if ok {
        Ok(())
    } else {
        Err(ReportError::Plot {
            path: "(font)".into(),
            message: "the embedded DejaVu Sans font could not be read".into(),
        })
    }
}

/// The range a panel shows: the data's, widened by 5 %, never empty.
fn y_range(series: &[Series]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in series
        .iter()
        .flat_map(|s| s.y.iter())
        .filter(|v| v.is_finite())
    {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// Tick labels for an axis spanning `lo..hi` with about `ticks` labels: as many decimals
/// as the spacing needs, the same for every label.
fn tick_decimals(lo: f64, hi: f64, ticks: usize) -> usize {
    let step = (hi - lo).abs() / ticks.max(1) as f64;
    if step > 0.0 && step.is_finite() {
        (-step.log10().floor()).clamp(0.0, 6.0) as usize
    } else {
        0
    }
}

/// Draws `panels` stacked top to bottom into a PNG of `width` × `height` pixels, all on
/// the time axis `[0, t_end_h]`, with the legend in a strip of empty time to the right
/// (`legend_room` of the run's length), so that it hides no data.
pub fn time_chart(
    path: &Path,
    (width, height): (u32, u32),
    t_end_h: f64,
    legend_room: f64,
    panels: &[Panel],
) -> Result<(), ReportError> {
    register_font()?;
    let fail = |e: &dyn std::fmt::Display| ReportError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let areas = root.split_evenly((panels.len(), 1));
    for (area, panel) in areas.iter().zip(panels) {
        let (y0, y1) = panel.y_range.unwrap_or_else(|| y_range(&panel.series));
        let decimals = tick_decimals(y0, y1, Y_TICKS);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, (FONT, 18))
            .margin(8)
            .margin_right(20)
            .x_label_area_size(40)
            .y_label_area_size(78)
            .build_cartesian_2d(0.0..t_end_h * (1.0 + legend_room), y0..y1)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc("time (h)")
            .y_desc(panel.y_desc.as_str())
            .x_labels(16)
            .y_labels(Y_TICKS)
            .x_label_formatter(&|v| {
                if *v <= t_end_h + 1e-9 {
                    format!("{v:.0}")
                } else {
                    String::new()
                }
            })
            .y_label_formatter(&|v| {
                if v.abs() < 1e-12 * (y1 - y0).abs() {
                    "0".to_string()
                } else {
                    format!("{v:.*}", decimals)
                }
            })
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .light_line_style(WHITE)
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(|e| fail(&e))?;
        for s in &panel.series {
            let colour = s.colour;
            // Clip to the panel so that off-scale values of a fixed range stay inside it.
            let (lo, hi) = (y0, y1);
            let points = s
                .t_h
                .iter()
                .copied()
                .zip(s.y.iter().map(move |v| v.clamp(lo, hi)));
            if let Some(every) = s.markers_every {
                chart
                    .draw_series(
                        points
                            .step_by(every.max(1))
                            .map(|p| Circle::new(p, 3, colour.stroke_width(1))),
                    )
                    .map_err(|e| fail(&e))?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 11, y), 3, colour.stroke_width(1)));
            } else {
                chart
                    .draw_series(LineSeries::new(points, colour.stroke_width(s.width)))
                    .map_err(|e| fail(&e))?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
                    });
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FONT, 13))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}
