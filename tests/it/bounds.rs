//! Automatic bounds (`eval::bounds`, `hypercast check --bounds`): they hold every point where F >= 0.

use crate::common;
use glam::DVec3;
use hypercast::eval::bounds;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::scene::Aabb;

/// Our examples without their `-- @bbox` and `-- @camera` lines, as a new user types a model.
fn bare_examples() -> Vec<(String, String)> {
    common::hf_files(&common::examples_dir())
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let bare: String = text
                .lines()
                .filter(|l| !l.contains("@bbox") && !l.contains("@camera"))
                .map(|l| format!("{l}\n"))
                .collect();
            (p.file_name().unwrap().to_string_lossy().into_owned(), bare)
        })
        .collect()
}

fn inside(b: &Aabb, p: DVec3) -> bool {
    (0..3).all(|k| p[k] >= b.min[k] && p[k] <= b.max[k])
}

#[test]
fn bounds_hold_every_inside_point() {
    let mut failures = Vec::new();
    for (name, text) in bare_examples() {
        let program = compile(&text, &Options::default()).program.unwrap();
        let bounds = bounds::of(&program, &[], &Aabb::default()).expect("a solid in the box");
        assert!(bounds.min.cmplt(bounds.max).all(), "{name}: {bounds:?}");
        let tape = Tape::new(&program, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        // Every sampled point of hfp's box where F >= 0 lies in the bounds.
        let mut seed = 0x2545_f491_4f6c_dd1du64 ^ name.len() as u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        };
        for _ in 0..40_000 {
            let p = DVec3::new(next(), next(), next());
            if ev.eval(&p.to_array()) >= 0.0 && !inside(&bounds, p) {
                failures.push(format!("{name}: F >= 0 at {p} outside {bounds:?}"));
                break;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
