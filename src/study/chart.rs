//! The benchmark's chart of one model at one size: frame time (x, log) against misclassified pixels
//! (left) and against RMS depth error (right), both on log axes, one curve per method's sweep through
//! its settings and a marker for each single setting. Drawn with plotters to SVG and to a bitmap, with
//! egui's own Ubuntu font registered from the binary, so that it has text on a machine without fonts.

use super::{Method, Row};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::sync::Once;

const SIZE: (u32, u32) = (1200, 520);

/// A curve of the chart: a method's sweep, or its single points.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub label: String,
    pub method: Method,
    /// Whether the points are joined (a sweep) or markers (single settings).
    pub joined: bool,
    /// (total frame ms, misclassified %, RMS depth error), in the sweep's order.
    pub points: Vec<(f64, f64, f64)>,
}

/// The curves of `model` at `size`: one per sweep, then one of every single setting of each method.
/// The reference itself is left out (its cost is not a frame's).
pub fn curves(rows: &[Row], model: &str, size: u32) -> Vec<Curve> {
    let mut out: Vec<Curve> = Vec::new();
    for r in rows.iter().filter(|r| r.model == model && r.size == size) {
        if r.setting.starts_with("reference") {
            continue;
        }
        let label = match &r.sweep {
            Some(s) => format!("{} ({s})", r.method.name()),
            None => r.method.name().to_string(),
        };
        let p = (r.total_ms(), r.errors.misclassified_pct, r.errors.depth_rms);
        match out.iter_mut().find(|c| c.label == label) {
            Some(c) => c.points.push(p),
            None => out.push(Curve {
                label,
                method: r.method,
                joined: r.sweep.is_some(),
                points: vec![p],
            }),
        }
    }
    out
}

fn colour(m: Method, joined_variant: usize) -> RGBColor {
    let base = match m {
        Method::General => RGBColor(31, 119, 180),
        Method::Robust => RGBColor(214, 39, 40),
        Method::Exact => RGBColor(44, 160, 44),
        Method::Procedural => RGBColor(148, 103, 189),
        Method::Cpu => RGBColor(127, 127, 127),
    };
    // A second sweep of the same method (general's Newton sweep) in a lighter shade.
    if joined_variant > 0 {
        RGBColor(base.0 / 2 + 110, base.1 / 2 + 110, base.2 / 2 + 110)
    } else {
        base
    }
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

/// The lowest value a log axis shows: zeros are drawn there (a method with no error at all).
fn floor(v: f64, floor: f64) -> f64 {
    if v > floor {
        v
    } else {
        floor
    }
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    curves: &[Curve],
    pixels: u32,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
    let panels = root.split_evenly((1, 2));
    // Half a pixel's share, in %: below what any image can misclassify.
    let miss_floor = 50.0 / f64::from(pixels.max(1));
    let depth_floor = 1e-7f64;
    let all = curves.iter().flat_map(|c| c.points.iter());
    let (mut x0, mut x1) = (f64::INFINITY, 0.0f64);
    let (mut m1, mut d1) = (miss_floor * 10.0, depth_floor * 10.0);
    for &(ms, miss, depth) in all {
        if ms.is_finite() && ms > 0.0 {
            x0 = x0.min(ms);
            x1 = x1.max(ms);
        }
        if miss.is_finite() {
            m1 = m1.max(miss);
        }
        if depth.is_finite() {
            d1 = d1.max(depth);
        }
    }
    if !x0.is_finite() {
        (x0, x1) = (0.1, 10.0);
    }
    let (x0, x1) = (x0 / 1.5, x1 * 1.5);
    let specs = [
        ("misclassified pixels (%)", miss_floor, m1 * 2.0, 1usize),
        (
            "RMS depth error (of the diagonal)",
            depth_floor,
            d1 * 2.0,
            2usize,
        ),
    ];
    for (panel, (y_label, y0, y1, index)) in panels.iter().zip(specs) {
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("frame time (ms)")
            .y_desc(y_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .x_labels(12)
            .x_label_formatter(&|v| ms_label(*v))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(err)?;
        let mut sweeps_of = std::collections::HashMap::new();
        for c in curves {
            let seen = sweeps_of.entry(c.method).or_insert(0usize);
            let col = colour(c.method, if c.joined { *seen } else { 0 });
            if c.joined {
                *seen += 1;
            }
            let pts: Vec<(f64, f64)> = c
                .points
                .iter()
                .map(|p| {
                    let y = if index == 1 { p.1 } else { p.2 };
                    (p.0, floor(y, y0))
                })
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            let style = ShapeStyle::from(&col).filled();
            let series = if c.joined {
                chart.draw_series(LineSeries::new(pts.clone(), col.stroke_width(2)))
            } else {
                chart.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            }
            .map_err(err)?;
            let label = c.label.clone();
            series
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, style));
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, style)))
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// A frame-time tick's label: only at 1, 2 and 5 times a power of ten (plotters places a tick at every
/// multiple of one, and their labels would overlap near each decade's end).
fn ms_label(v: f64) -> String {
    let decade = 10f64.powf(v.log10().floor());
    let m = v / decade;
    if ![1.0, 2.0, 5.0].iter().any(|k| (m - k).abs() < 0.01) {
        return String::new();
    }
    match v {
        v if v >= 10.0 => format!("{v:.0}"),
        v if v >= 1.0 => format!("{v:.1}"),
        v => format!("{v:.2}"),
    }
}

/// The chart as an SVG document.
pub fn svg(title: &str, curves: &[Curve], pixels: u32) -> Result<String, String> {
    register_font();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
        draw(root, title, curves, pixels)?;
    }
    Ok(out)
}

/// The chart as RGB rows, width × height.
pub fn bitmap(title: &str, curves: &[Curve], pixels: u32) -> Result<(u32, u32, Vec<u8>), String> {
    register_font();
    let mut rgb = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        draw(root, title, curves, pixels)?;
    }
    Ok((SIZE.0, SIZE.1, rgb))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::Errors;

    fn row(method: Method, setting: &str, sweep: Option<&str>, ms: f64, miss: f64) -> Row {
        Row {
            model: "m".into(),
            method,
            setting: setting.into(),
            sweep: sweep.map(str::to_string),
            size: 64,
            compile_ms: 0.0,
            frame_ms: ms,
            cpu_ms: 0.0,
            timer: "wall".into(),
            evals_per_pixel: 0.0,
            evals_p99: 0.0,
            interval_evals_per_pixel: 0.0,
            errors: Errors {
                misclassified_pct: miss,
                depth_rms: miss * 1e-3,
                ..Errors::default()
            },
        }
    }

    #[test]
    fn frame_time_ticks_are_labelled_at_one_two_and_five() {
        let labels: Vec<String> = [2.0, 3.0, 10.0, 50.0, 70.0, 0.5, 1000.0]
            .map(ms_label)
            .to_vec();
        assert_eq!(labels, ["2.0", "", "10", "50", "", "0.50", "1000"]);
    }

    #[test]
    fn sweeps_are_curves_and_the_chart_has_text() {
        let rows = [
            row(Method::Cpu, "reference (cpu)", None, 0.0, 0.0),
            row(Method::General, "default", None, 3.0, 0.1),
            row(Method::General, "intervals=16", Some("intervals"), 1.0, 5.0),
            row(Method::General, "intervals=32", Some("intervals"), 2.0, 0.0),
            row(Method::Robust, "default", None, 9.0, 0.0),
        ];
        let c = curves(&rows, "m", 64);
        let labels: Vec<&str> = c.iter().map(|c| c.label.as_str()).collect();
        assert_eq!(labels, ["general", "general (intervals)", "robust"]);
        assert_eq!(c[1].points, [(1.0, 5.0, 5e-3), (2.0, 0.0, 0.0)]);
        let svg = svg("m at 64²", &c, 64 * 64).unwrap();
        assert!(svg.contains("frame time (ms)"), "the axes are labelled");
        assert!(
            svg.contains("general (intervals)"),
            "the legend names the curves"
        );
        let (w, h, rgb) = bitmap("m at 64²", &c, 64 * 64).unwrap();
        assert_eq!(rgb.len(), (w * h * 3) as usize);
        // Dark pixels in the title's band: its text was drawn with the bundled font.
        let title_band = &rgb[..(w * 30 * 3) as usize];
        assert!(title_band
            .chunks(3)
            .any(|p| p[0] < 100 && p[1] < 100 && p[2] < 100));
    }
}
