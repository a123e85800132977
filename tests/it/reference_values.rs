//! The CPU evaluator against the original interpreter: every point of both reference-values.tsv files
//! (the real models and the library tour) must agree to |ours - ref| <= 1e-9 * max(1, |ref|).

use crate::common;

use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use std::collections::BTreeMap;
use std::path::Path;

/// Reference points of one object: the point and F there.
type Points = Vec<([f64; 3], f64)>;

/// Reads `file object x y z F` rows, grouped by (file, object).
fn read_tsv(path: &Path) -> BTreeMap<(String, String), Points> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut rows: BTreeMap<_, Vec<_>> = BTreeMap::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 6, "bad row in {}: {line}", path.display());
        let n = |i: usize| f[i].parse::<f64>().unwrap();
        rows.entry((f[0].to_string(), f[1].to_string()))
            .or_default()
            .push(([n(2), n(3), n(4)], n(5)));
    }
    rows
}

fn checked_in(points: &Points, p: &[f64; 3]) -> usize {
    points.iter().position(|q| &q.0 == p).unwrap()
}

fn check_set(tsv: &Path, dir: &Path) -> usize {
    let rows = read_tsv(tsv);
    assert!(!rows.is_empty());
    let mut failures = Vec::new();
    let mut checked = 0;
    for ((file, object), points) in &rows {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let compiled = compile(
            &text,
            &Options {
                object: Some(object.clone()),
            },
        );
        let Some(program) = compiled.program else {
            failures.push(format!(
                "{file}: does not compile: {:?}",
                compiled.first_error()
            ));
            continue;
        };
        let tape = Tape::new(&program, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        // The batch entry point must give the very same bits as point evaluation.
        let cloud: Vec<[f64; 3]> = points.iter().map(|p| p.0).collect();
        let mut batch = vec![0.0; cloud.len()];
        ev.eval_batch(&cloud, &mut batch);
        for (p, want) in points {
            let got = ev.eval(p);
            let b = batch[checked_in(points, p)];
            if b.to_bits() != got.to_bits() {
                failures.push(format!(
                    "{file} {object} at {p:?}: batch gave {b:e}, point gave {got:e}"
                ));
            }
            checked += 1;
            // Written so that a NaN result fails.
            let close = (got - want).abs() <= 1e-9 * want.abs().max(1.0);
            if !close {
                failures.push(format!(
                    "{file} {object} at {p:?}: got {got:e}, want {want:e}"
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {checked} points disagree:\n{}",
        failures.len(),
        failures
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
    checked
}

#[test]
fn real_models_agree_with_the_original() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let n = check_set(
        &shared.join("hyperfun/reference-values.tsv"),
        &shared.join("hyperfun/models"),
    );
    // 21 good models at 48 points each.
    assert_eq!(n, 21 * 48);
}

#[test]
fn library_tour_agrees_with_the_original() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let tour = shared.join("hyperfun/tour");
    let n = check_set(&tour.join("reference-values.tsv"), &tour);
    assert!(n >= 67 * 32, "only {n} tour points");
}
