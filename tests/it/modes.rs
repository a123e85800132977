//! A snapshot of which render modes every corpus, tour and example model supports, and why not.
//! Run with `UPDATE_SNAPSHOTS=1` to rewrite `tests/snapshots/modes.txt`, then review the diff.

use crate::common;

use hypercast::diag::LineIndex;
use hypercast::hyperfun::{compile, Options};
use std::fmt::Write;

fn row(out: &mut String, label: &str, text: &str, object: Option<String>) {
    let Some(p) = compile(text, &Options { object }).program else {
        let _ = writeln!(out, "{label}\tdoes not compile");
        return;
    };
    let lines = LineIndex::new(text);
    let robust = match hypercast::eval::interval::without_interval_form(&p) {
        None => ("general robust", String::new()),
        Some((f, span)) => (
            "general",
            format!(
                "; robust: {} has no interval form at {}",
                f.name(),
                lines.line_col(text, span.start)
            ),
        ),
    };
    let exact = match hypercast::roots::analyze(&p, &[]) {
        Ok(s) => {
            let (leaves, degree) = s.shape();
            format!("{} exact\t{leaves} leaves, degree {degree}", robust.0)
        }
        Err(e) => {
            let lc = lines.line_col(text, e.span.start);
            format!("{}\t{} at {lc}", robust.0, e.reason)
        }
    };
    let _ = writeln!(out, "{label}\t{exact}{}", robust.1);
}

#[test]
fn qualification_table() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let mut out =
        String::from("# model\tmodes\twhy (exact-root qualification; robust mode's limits)\n");
    for (set, dir) in [
        ("examples", common::examples_dir()),
        ("models", shared.join("hyperfun/models")),
    ] {
        for path in common::hf_files(&dir) {
            let text = std::fs::read_to_string(&path).unwrap();
            let label = format!("{set}/{}", path.file_name().unwrap().to_string_lossy());
            row(&mut out, &label, &text, None);
        }
    }
    for path in common::hf_files(&shared.join("hyperfun/tour")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        for o in &program.objects {
            let label = format!(
                "tour/{} {}",
                path.file_name().unwrap().to_string_lossy(),
                o.name
            );
            row(&mut out, &label, &text, Some(o.name.clone()));
        }
    }
    if let Err(e) = common::snapshot("modes.txt", &out) {
        panic!("{e}");
    }
}
