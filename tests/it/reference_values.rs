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

/// The attribute library against the original: F and s[1..3] at every point of the attribute models
/// (ATTRIBUTES.md §6), through `hypercast eval --attributes`, to 1e-9 relative.
#[test]
fn attribute_models_agree_with_the_original() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let dir = shared.join("hyperfun/attributes");
    let text = std::fs::read_to_string(dir.join("reference-values.tsv")).unwrap();
    let mut rows: BTreeMap<String, Vec<Vec<f64>>> = BTreeMap::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 9, "bad row: {line}");
        let nums = f[2..].iter().map(|v| v.parse::<f64>().unwrap()).collect();
        rows.entry(f[0].to_string()).or_default().push(nums);
    }
    assert_eq!(rows.len(), 4, "{:?}", rows.keys());
    let mut failures = Vec::new();
    let mut checked = 0;
    for (file, points) in &rows {
        let input: String = points
            .iter()
            .map(|p| format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]))
            .collect();
        let path = dir.join(file);
        let out = crate::cli::hypercast(&["eval", "--attributes", path.to_str().unwrap()], &input);
        assert!(out.status.success(), "{file}: {out:?}");
        let lines: Vec<String> = String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect();
        assert_eq!(lines.len(), points.len(), "{file}");
        for (p, line) in points.iter().zip(&lines) {
            let got: Vec<f64> = line.split(' ').map(|v| v.parse().unwrap()).collect();
            assert_eq!(got.len(), 4, "{file}: {line}");
            for (k, (g, w)) in got.iter().zip(&p[3..]).enumerate() {
                checked += 1;
                // Written so that a NaN fails.
                let close = (g - w).abs() <= 1e-9 * w.abs().max(1.0);
                if !close {
                    let what = ["F", "s1", "s2", "s3"][k];
                    failures.push(format!("{file} at {:?}: {what} {g:e}, want {w:e}", &p[..3]));
                }
            }
        }
    }
    assert_eq!(checked, 4 * 60 * 4);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The Perlin tables built in code (glibc `rand()` after `srand(1)`) are the ones of the reference data,
/// bit for bit.
#[test]
fn perlin_tables_are_the_reference_ones() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let text =
        std::fs::read_to_string(shared.join("hyperfun/attributes/perlin-tables.tsv")).unwrap();
    let t = hypercast::library::attributes::perlin();
    let mut rows = 0;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let f: Vec<&str> = line.split('\t').collect();
        let i: usize = f[0].parse().unwrap();
        assert_eq!(t.p[i].to_string(), f[1], "p[{i}]");
        for k in 0..3 {
            let want: f64 = f[5 + k].parse().unwrap();
            assert_eq!(t.g[i][k].to_bits(), want.to_bits(), "g[{i}][{k}]");
        }
        rows += 1;
    }
    assert_eq!(rows, 256);
}
