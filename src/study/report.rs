//! The benchmark's text outputs, as strings: `results.csv`, `results.json`, `table.md` (shaped like the
//! paper's results table) and `stability.md`.

use super::{Method, Row, Skipped};
use crate::accuracy::Verdict;
use std::fmt::Write as _;

/// The CSV's columns, in order.
pub const COLUMNS: [&str; 16] = [
    "model",
    "method",
    "setting",
    "size",
    "compile_ms",
    "frame_ms",
    "cpu_ms",
    "timer",
    "evals_per_pixel",
    "evals_p99",
    "interval_evals_per_pixel",
    "misclassified_pct",
    "depth_rms",
    "depth_max",
    "normal_mean_deg",
    "normal_p99_deg",
];

/// A CSV field, quoted where it holds a comma, a quote or a line break (RFC 4180).
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

pub fn csv(rows: &[Row]) -> String {
    let mut out = COLUMNS.join(",");
    out.push('\n');
    for r in rows {
        let e = &r.errors;
        let numbers = [
            r.compile_ms,
            r.frame_ms,
            r.cpu_ms,
            r.evals_per_pixel,
            r.evals_p99,
            r.interval_evals_per_pixel,
            e.misclassified_pct,
            e.depth_rms,
            e.depth_max,
            e.normal_mean_deg,
            e.normal_p99_deg,
        ]
        .map(|v| format!("{v}"));
        let mut cells = vec![
            field(&r.model),
            r.method.name().to_string(),
            field(&r.setting),
            r.size.to_string(),
        ];
        cells.extend(numbers[..3].iter().cloned());
        cells.push(field(&r.timer));
        cells.extend(numbers[3..].iter().cloned());
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// Everything a run found, with the machine it ran on.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct Results {
    pub machine: String,
    pub rows: Vec<Row>,
    pub skipped: Vec<Skipped>,
}

pub fn json(results: &Results) -> String {
    serde_json::to_string_pretty(results).unwrap_or_default()
}

/// A method's default row of `model` at `size`.
fn default_row<'r>(rows: &'r [Row], model: &str, method: Method, size: u32) -> Option<&'r Row> {
    rows.iter().find(|r| {
        r.model == model && r.method == method && r.size == size && r.setting == "default"
    })
}

fn models(rows: &[Row]) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for r in rows {
        if !out.contains(&r.model.as_str()) {
            out.push(&r.model);
        }
    }
    out
}

/// Frames per second of each model in each method at its default setting, at `size`: the paper's
/// results table, then the same cells' errors against the reference.
pub fn table(results: &Results, size: u32, methods: &[Method]) -> String {
    let rows = &results.rows;
    let mut out = format!(
        "# Frames per second at {size}×{size}\n\nOn {}. Each cell is the method at its default \
         setting: the median of the timed frames, GPU and CPU work together (exact mode's roots are \
         on the CPU; `cpu` is the CPU reference renderer at the GPU's sampling, the paper's \"CPU, \
         general\" column). Compare within this table; on a software rasterizer absolute numbers \
         say little about a GPU.\n\n",
        results.machine
    );
    let head: Vec<&str> = methods.iter().map(|m| m.name()).collect();
    let _ = writeln!(out, "| model | {} |", head.join(" | "));
    let _ = writeln!(out, "|---|{}", "---:|".repeat(methods.len()));
    let cell = |model: &str, m: Method, f: &dyn Fn(&Row) -> String| {
        default_row(rows, model, m, size).map_or("—".to_string(), f)
    };
    for model in models(rows) {
        let cells: Vec<String> = methods
            .iter()
            .map(|&m| {
                cell(model, m, &|r| {
                    format!("{:.1}", 1e3 / r.total_ms().max(1e-6))
                })
            })
            .collect();
        let _ = writeln!(out, "| {model} | {} |", cells.join(" | "));
    }
    let _ = write!(
        out,
        "\n## How wrong, at the same settings\n\nMisclassified pixels (%) / RMS depth error \
         (of the box diagonal) / mean normal error (degrees), against the reference.\n\n"
    );
    let _ = writeln!(out, "| model | {} |", head.join(" | "));
    let _ = writeln!(out, "|---|{}", "---:|".repeat(methods.len()));
    for model in models(rows) {
        let cells: Vec<String> = methods
            .iter()
            .map(|&m| {
                cell(model, m, &|r| {
                    let e = &r.errors;
                    format!(
                        "{:.3} / {:.1e} / {:.2}",
                        e.misclassified_pct, e.depth_rms, e.normal_mean_deg
                    )
                })
            })
            .collect();
        let _ = writeln!(out, "| {model} | {} |", cells.join(" | "));
    }
    skipped_list(&mut out, &results.skipped);
    out
}

fn skipped_list(out: &mut String, skipped: &[Skipped]) {
    if skipped.is_empty() {
        return;
    }
    let _ = writeln!(out, "\n— not drawn:\n");
    let mut seen = Vec::new();
    for s in skipped {
        if !seen.contains(&(&s.model, s.method)) {
            seen.push((&s.model, s.method));
            let _ = writeln!(
                out,
                "- {} in {} mode: {}",
                s.model,
                s.method.name(),
                s.reason
            );
        }
    }
}

/// The stability suite's report: for each stress model (with what its header says it breaks) and
/// each method at its default setting, the errors and the verdict.
pub fn stability(results: &Results, about: &[(String, String)], methods: &[Method]) -> String {
    let rows = &results.rows;
    let mut out = format!(
        "# Stability: where methods fail\n\nOn {}. Every method at its default setting against the \
         reference. Verdicts: **missed geometry** at {}% of the pixels misclassified or more, \
         **wrong depth** where the 99th-percentile depth error exceeds {} of the box diagonal, \
         **NaN pixels** for any; else fine.\n\n",
        results.machine,
        crate::accuracy::MISSED_PCT,
        crate::accuracy::WRONG_DEPTH
    );
    // The verdicts at a glance, then the numbers behind them.
    let head: Vec<&str> = methods.iter().map(|m| m.name()).collect();
    let _ = writeln!(out, "| model | {} |", head.join(" | "));
    let _ = writeln!(out, "|---|{}", "---|".repeat(methods.len()));
    for model in models(rows) {
        let size = rows.iter().find(|r| r.model == model).map_or(0, |r| r.size);
        let cells: Vec<String> = methods
            .iter()
            .map(|&m| {
                default_row(rows, model, m, size).map_or("—".into(), |r| {
                    let v: Vec<&str> = Verdict::of(&r.errors).iter().map(|v| v.text()).collect();
                    v.join(", ")
                })
            })
            .collect();
        let _ = writeln!(out, "| {model} | {} |", cells.join(" | "));
    }
    out.push_str("\n## The errors\n\n");
    out.push_str(
        "| model | method | misclassified % | depth p99 | normal p99 (°) | NaN pixels | verdict |\n",
    );
    out.push_str("|---|---|---:|---:|---:|---:|---|\n");
    for model in models(rows) {
        let size = rows.iter().find(|r| r.model == model).map_or(0, |r| r.size);
        for &m in methods {
            let Some(r) = default_row(rows, model, m, size) else {
                continue;
            };
            let e = &r.errors;
            let verdict: Vec<&str> = Verdict::of(e).iter().map(|v| v.text()).collect();
            let _ = writeln!(
                out,
                "| {model} | {} | {:.3} | {:.1e} | {:.2} | {} | {} |",
                m.name(),
                e.misclassified_pct,
                e.depth_p99,
                e.normal_p99_deg,
                e.nan_pixels,
                verdict.join(", ")
            );
        }
    }
    out.push_str("\n## The models\n\n");
    for (model, text) in about {
        let _ = writeln!(out, "- **{model}**: {text}");
    }
    skipped_list(&mut out, &results.skipped);
    out
}

/// What a stress model's header comment says: its leading `--` and `/* */` comment lines without the
/// `@` directives, joined.
pub fn header(text: &str) -> String {
    let mut words = Vec::new();
    for line in text.lines() {
        let l = line.trim();
        let Some(c) = l.strip_prefix("--").or_else(|| l.strip_prefix("//")) else {
            break;
        };
        let c = c.trim();
        if !c.starts_with('@') && !c.is_empty() {
            words.push(c.to_string());
        }
    }
    words.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::Errors;

    fn row(model: &str, method: Method, setting: &str, ms: f64, miss: f64) -> Row {
        Row {
            model: model.into(),
            method,
            setting: setting.into(),
            sweep: None,
            size: 64,
            compile_ms: 1.0,
            frame_ms: ms,
            cpu_ms: 0.0,
            timer: "wall".into(),
            evals_per_pixel: 10.0,
            evals_p99: 20.0,
            interval_evals_per_pixel: 0.0,
            errors: Errors {
                misclassified_pct: miss,
                ..Errors::default()
            },
        }
    }

    #[test]
    fn the_csv_has_its_columns_and_quotes_what_needs_it() {
        let rows = [row(
            "a,b",
            Method::General,
            "intervals=64 newton=2",
            2.5,
            0.0,
        )];
        let text = csv(&rows);
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap().split(',').count(), COLUMNS.len());
        assert_eq!(
            lines.next().unwrap(),
            "\"a,b\",general,intervals=64 newton=2,64,1,2.5,0,wall,10,20,0,0,0,0,0,0"
        );
    }

    #[test]
    fn tables_take_the_default_setting_and_mark_what_is_missing() {
        let results = Results {
            machine: "test".into(),
            rows: vec![
                row("torus", Method::General, "default", 4.0, 0.0),
                row("torus", Method::General, "intervals=16", 1.0, 9.0),
                row("shell", Method::General, "default", 10.0, 2.0),
            ],
            skipped: vec![],
        };
        let t = table(&results, 64, &[Method::General, Method::Exact]);
        assert!(t.contains("| torus | 250.0 | — |"), "{t}");
        assert!(t.contains("| shell | 100.0 | — |"), "{t}");
        let s = stability(&results, &[], &[Method::General, Method::Exact]);
        assert!(s.contains("| shell | missed geometry | — |"), "{s}");
        assert!(s.contains("| shell | general | 2.000 |"), "{s}");
        assert!(s.contains("missed geometry"), "{s}");
        assert!(
            s.contains("| torus | general | 0.000 | 0.0e0 | 0.00 | 0 | fine |"),
            "{s}"
        );
    }

    #[test]
    fn a_header_is_the_leading_comment_without_directives() {
        let text = "-- Stability: a shell.\n-- @bbox -1,-1,-1,1,1,1\n-- Thin.\nm(x[3], a[1]) { m = 1; }\n-- not this";
        assert_eq!(header(text), "Stability: a shell. Thin.");
    }
}
