//! The WGSL library and language semantics against the CPU evaluator: F at every reference point of the
//! library tour and the real models, computed in f32 on each GPU backend, must match the f64 values.

use crate::common;

use hypercast::codegen::wgsl;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use std::collections::BTreeMap;
use std::path::Path;

type Rows = BTreeMap<(String, String), Vec<[f64; 3]>>;

fn points(tsv: &Path) -> Rows {
    let mut rows: Rows = BTreeMap::new();
    for line in std::fs::read_to_string(tsv).unwrap().lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        let n = |i: usize| f[i].parse::<f64>().unwrap();
        rows.entry((f[0].to_string(), f[1].to_string()))
            .or_default()
            .push([n(2), n(3), n(4)]);
    }
    rows
}

#[test]
fn gpu_values_match_the_cpu_at_every_reference_point() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let gpus = common::gpus();
    let sets = [
        (
            shared.join("hyperfun/reference-values.tsv"),
            shared.join("hyperfun/models"),
        ),
        (
            shared.join("hyperfun/tour/reference-values.tsv"),
            shared.join("hyperfun/tour"),
        ),
    ];
    let mut failures = Vec::new();
    let mut checked = 0;
    for (tsv, dir) in &sets {
        for ((file, object), pts) in points(tsv) {
            let text = std::fs::read_to_string(dir.join(&file)).unwrap();
            let program = compile(
                &text,
                &Options {
                    object: Some(object.clone()),
                },
            )
            .program
            .unwrap();
            let tape = Tape::new(&program, &EvalOptions::default());
            let mut ev = Evaluator::new(&tape);
            let model = wgsl::generate(&program);
            for (backend, gpu) in &gpus {
                let got = gpu.eval_points(&model, &[], 100_000, &pts).unwrap();
                for (p, g) in pts.iter().zip(got) {
                    let want = ev.eval(p);
                    checked += 1;
                    // f32 against f64: relative to max(1, |F|).
                    let close = (f64::from(g) - want).abs() <= 1e-4 * want.abs().max(1.0);
                    if want.is_finite() && !close {
                        failures.push(format!(
                            "{file} {object} on {backend} at {p:?}: GPU {g:e}, CPU {want:e}"
                        ));
                    }
                }
            }
        }
    }
    assert!(gpus.is_empty() || checked > 1000, "{checked}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn scalars_keep_their_meaning_whether_lets_or_vars() {
    // Codegen makes a scalar a WGSL `let` when it is assigned once, at the top of the body, before any
    // read (sema rejects a read that comes first in the text); every other scalar stays a `var` that
    // starts as NaN. Each case below must give the CPU's value, NaN included.
    let cases = [
        // Assigned twice: the second value counts.
        ("m(x[3], a[1]) { z = 1; z = z + x[1]; m = z; }", "var v0_z"),
        // Assigned again inside an `if`.
        ("m(x[3], a[1]) { q = 0; if (x[1] > 0) then q = 2; endif; m = q; }", "var v0_q"),
        // Read inside a loop after its single top-level assignment: a `let`.
        (
            "m(x[3], a[1]) { k = x[1]; i = 0; t = 0; while (i < 3) loop t = t + k; i = i + 1; endloop; m = t; }",
            "let v0_k",
        ),
        // Elements at number indices are read and written in place; past the end a write is dropped...
        (
            "m(x[3], a[1]) { array b[2]; b[1] = x[1]; b[2] = 3; b[3] = 5; m = b[1] * b[2]; }",
            "hf_mem[6u] = 3.0;",
        ),
        // ...and a read is NaN.
        (
            "m(x[3], a[1]) { array b[2]; b[1] = x[1]; m = b[1] + b[3]; }",
            "= hf_nan();",
        ),
    ];
    let gpus = common::gpus();
    let pts = [[1.0, 2.0, 3.0], [-1.0, 0.5, 0.0]];
    for (text, want) in cases {
        let program = compile(text, &Options::default())
            .program
            .unwrap_or_else(|| panic!("{text} compiles"));
        let model = wgsl::generate(&program);
        assert!(model.source.contains(want), "{want:?} in\n{}", model.source);
        let tape = Tape::new(&program, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        for (backend, gpu) in &gpus {
            let got = gpu.eval_points(&model, &[], 100_000, &pts).unwrap();
            for (p, g) in pts.iter().zip(got) {
                let cpu = ev.eval(p);
                let same = if cpu.is_nan() {
                    g.is_nan()
                } else {
                    (f64::from(g) - cpu).abs() <= 1e-6 * cpu.abs().max(1.0)
                };
                assert!(same, "{text} on {backend} at {p:?}: GPU {g}, CPU {cpu}");
            }
        }
    }
}
