//! The interval evaluator against the point evaluator: on random boxes of every corpus, tour and
//! example object, F at random points inside a box lies in the box's interval (NaN only in the whole
//! line), and along segments through them the slope form holds F's difference quotients. 1,000 boxes
//! per object; `HYPERCAST_LONG=1` runs 100,000.

use crate::common;
use hypercast::eval::interval::IntervalEval;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::Program;
use std::collections::BTreeMap;
use std::path::Path;

/// xorshift64*: reproducible random numbers.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Each object of a reference table with the points listed for it (where the interesting part is).
fn objects(tsv: &Path) -> BTreeMap<(String, String), Vec<[f64; 3]>> {
    let mut out: BTreeMap<(String, String), Vec<[f64; 3]>> = BTreeMap::new();
    for line in std::fs::read_to_string(tsv).unwrap().lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        let n = |i: usize| f[i].parse::<f64>().unwrap();
        out.entry((f[0].to_string(), f[1].to_string()))
            .or_default()
            .push([n(2), n(3), n(4)]);
    }
    out
}

/// One object's random boxes, and F in f64 at random points inside each.
struct Case {
    name: String,
    /// Where the object comes from: `examples`, `models` (the corpus) or `tour`.
    set: &'static str,
    program: Program,
    boxes: Vec<([f64; 3], [f64; 3])>,
    /// Per box: points inside it and F there.
    samples: Vec<Vec<([f64; 3], f64)>>,
}

/// `boxes` random boxes around the `centres`, sides from 1e-4 to 2 (log-uniform), 8 points in each.
fn case(
    name: String,
    set: &'static str,
    program: Program,
    centres: &[[f64; 3]],
    boxes: usize,
) -> Case {
    let tape = Tape::new(&program, &EvalOptions::default());
    let mut ev = Evaluator::new(&tape);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ name.len() as u64);
    let mut out = Case {
        name: name.clone(),
        set,
        program: program.clone(),
        boxes: Vec::new(),
        samples: Vec::new(),
    };
    for b in 0..boxes {
        let c = centres[b % centres.len()];
        let side = |r: &mut Rng| 1e-4 * 2e4f64.powf(r.unit());
        let lo: [f64; 3] = std::array::from_fn(|k| c[k] - side(&mut rng) * rng.unit());
        let hi: [f64; 3] = std::array::from_fn(|k| lo[k] + side(&mut rng));
        let samples = (0..8)
            .map(|_| {
                let p: [f64; 3] = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * rng.unit());
                (p, ev.eval(&p))
            })
            .collect();
        out.boxes.push((lo, hi));
        out.samples.push(samples);
    }
    out
}

/// Every example, corpus and tour object with its boxes.
fn cases(boxes: usize) -> Vec<Case> {
    let mut out = Vec::new();
    // Our examples, around points of a grid over their box.
    for path in common::hf_files(&common::examples_dir()) {
        let text = std::fs::read_to_string(&path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let centres: Vec<[f64; 3]> = (0..27)
            .map(|i| {
                [
                    (i % 3) as f64 - 1.0,
                    (i / 3 % 3) as f64 - 1.0,
                    (i / 9) as f64 - 1.0,
                ]
            })
            .collect();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        out.push(case(name, "examples", program, &centres, boxes));
    }
    if let Some(shared) = common::shared_dir() {
        for (tsv, dir, set) in [
            ("hyperfun/reference-values.tsv", "hyperfun/models", "models"),
            (
                "hyperfun/tour/reference-values.tsv",
                "hyperfun/tour",
                "tour",
            ),
        ] {
            for ((file, object), centres) in objects(&shared.join(tsv)) {
                let text = std::fs::read_to_string(shared.join(dir).join(&file)).unwrap();
                let options = Options {
                    object: Some(object.clone()),
                };
                let program = compile(&text, &options).program.unwrap();
                out.push(case(
                    format!("{file} {object}"),
                    set,
                    program,
                    &centres,
                    boxes,
                ));
            }
        }
    }
    assert!(out.len() > 10, "{}", out.len());
    out
}

fn box_count() -> usize {
    if std::env::var_os("HYPERCAST_LONG").is_some() {
        100_000
    } else {
        1_000
    }
}

/// Not a test of tightness, but of use: an evaluator that gave the whole line everywhere would pass
/// the containment tests.
fn assert_useful(what: &str, decided: usize, boxes: usize) {
    let share = decided as f64 / boxes as f64;
    eprintln!(
        "{what}: the interval decided the sign on {:.0}% of the boxes",
        share * 100.0
    );
    assert!(
        share > 0.3,
        "{what}: decided only {:.0}% of the boxes",
        share * 100.0
    );
}

#[test]
fn point_values_lie_in_the_interval_of_their_box() {
    let mut failures = Vec::new();
    let (mut total, mut decided) = (0, 0);
    for c in cases(box_count()) {
        let iv = IntervalEval::new(&c.program, &[], EvalOptions::default().loop_cap);
        for (&(lo, hi), samples) in c.boxes.iter().zip(&c.samples) {
            let range = iv.eval(lo, hi);
            assert!(
                range.is_nan() || range.lo <= range.hi,
                "{}: an empty interval {range:?}",
                c.name
            );
            total += 1;
            decided += usize::from(range.lo >= 0.0 || range.hi < 0.0);
            for &(p, v) in samples {
                if !range.contains(v) && failures.len() < 5 {
                    failures.push(format!(
                        "{}: F({p:?}) = {v} outside {range:?} of the box {lo:?}..{hi:?}",
                        c.name
                    ));
                }
            }
        }
    }
    assert_useful("CPU", decided, total);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Whether the f32 interval `(lo, hi)` holds the f64 value `v`: NaN only in the whole line or in NaN
/// for certain (lo > hi), a value past f32's range only where that end is infinite.
fn holds(lo: f32, hi: f32, v: f64) -> bool {
    let nan_for_certain = lo > hi;
    if v.is_nan() {
        return nan_for_certain || (lo == f32::NEG_INFINITY && hi == f32::INFINITY);
    }
    !nan_for_certain && f64::from(lo) <= v && v <= f64::from(hi)
}

/// The same boxes through the model's WGSL interval form: every object on Vulkan, our examples on GL
/// too (a cold driver compile of the interval form of the largest tour models takes 20 s on each).
#[test]
fn point_values_lie_in_the_gpu_interval_of_their_box() {
    let gpus = common::gpus();
    if gpus.is_empty() {
        return;
    }
    let cases = cases(box_count());
    for (backend, gpu) in &gpus {
        let mut failures = Vec::new();
        let (mut total, mut decided) = (0, 0);
        let examples = common::hf_files(&common::examples_dir()).len();
        let shown = if *backend == "gl" {
            examples
        } else {
            cases.len()
        };
        for c in &cases[..shown] {
            let model = hypercast::codegen::wgsl::generate(&c.program);
            let got = gpu
                .eval_boxes(&model, &[], EvalOptions::default().loop_cap, &c.boxes)
                .unwrap_or_else(|e| panic!("{} on {backend}: {e}", c.name));
            for ((&(lo, hi), samples), &(l, h)) in c.boxes.iter().zip(&c.samples).zip(&got) {
                total += 1;
                decided += usize::from(l <= h && (l >= 0.0 || h < 0.0));
                for &(p, v) in samples {
                    if !holds(l, h, v) && failures.len() < 8 {
                        failures.push(format!(
                            "{} on {backend}: F({p:?}) = {v} outside [{l:e}, {h:e}] of the box {lo:?}..{hi:?}",
                            c.name
                        ));
                    }
                }
            }
        }
        assert_useful(backend, decided, total);
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}

/// Segments through the boxes of a case, for the slope form: from a random point of each box along a
/// random direction (f32, as the GPU takes it) for as long as the box's diagonal, with F in f64 at 8
/// points along it, sorted by t.
struct Segments {
    segments: Vec<([f64; 3], [f64; 3], [f32; 3])>,
    /// Per segment: (t, F) at the points, which lie inside the segment's box.
    samples: Vec<Vec<(f64, f64)>>,
}

fn segments(c: &Case) -> Segments {
    let tape = Tape::new(&c.program, &EvalOptions::default());
    let mut ev = Evaluator::new(&tape);
    let mut rng = Rng(0x2545_f491_4f6c_dd1d ^ c.name.len() as u64);
    let mut out = Segments {
        segments: Vec::new(),
        samples: Vec::new(),
    };
    for &(lo, hi) in &c.boxes {
        let a: [f64; 3] = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * rng.unit());
        let d = glam::DVec3::from_array(std::array::from_fn(|_| rng.unit() - 0.5)).normalize();
        let d = d.as_vec3().to_array();
        let dir = glam::DVec3::from_array(d.map(f64::from));
        let len = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt();
        let at = |t: f64| glam::DVec3::from_array(a) + dir * t;
        let (p, q) = (at(0.0), at(len));
        let mut ts: Vec<f64> = (0..8).map(|_| len * (0.001 + 0.998 * rng.unit())).collect();
        ts.sort_by(f64::total_cmp);
        out.samples.push(
            ts.iter()
                .map(|&t| (t, ev.eval(&at(t).to_array())))
                .collect(),
        );
        out.segments
            .push((p.min(q).to_array(), p.max(q).to_array(), d));
    }
    out
}

/// The slope form on the GPU: along every segment, F's values lie in its interval and every difference
/// quotient of two of them in its slope's ball (by the mean value theorem, a quotient is a slope F takes
/// between them, or, across a kink, between the slopes it takes), up to f64's own rounding of F. Our
/// examples and the tour's objects, each of which calls its own few library functions, on Vulkan, the
/// examples on GL too. Left out: the corpus's models and each tour file's `my_model`, which combine the
/// same functions, and each of which costs a cold driver compile of its slope form (tour_conv.hf's took
/// 91 s, tour_ops_maps.hf's 66 s).
#[test]
fn difference_quotients_lie_in_the_gpu_slope_of_their_segment() {
    let gpus = common::gpus();
    if gpus.is_empty() {
        return;
    }
    let cases = cases(box_count());
    let segs: Vec<Segments> = cases.iter().map(segments).collect();
    for (backend, gpu) in &gpus {
        let mut failures = Vec::new();
        let (mut total, mut monotone) = (0, 0);
        let examples = common::hf_files(&common::examples_dir()).len();
        let shown = if *backend == "gl" {
            examples
        } else {
            cases.len()
        };
        for (c, s) in cases[..shown].iter().zip(&segs).filter(|(c, _)| {
            c.set == "examples" || (c.set == "tour" && !c.name.ends_with(" my_model"))
        }) {
            let model = hypercast::codegen::wgsl::generate(&c.program);
            let got = gpu
                .eval_segments(&model, &[], EvalOptions::default().loop_cap, &s.segments)
                .unwrap_or_else(|e| panic!("{} on {backend}: {e}", c.name));
            for ((seg, samples), r) in s.segments.iter().zip(&s.samples).zip(&got) {
                total += 1;
                for &(t, v) in samples {
                    if !holds(r[0], r[1], v) && failures.len() < 8 {
                        failures.push(format!(
                            "{} on {backend}: F at t = {t} = {v} outside [{:e}, {:e}] of {seg:?}",
                            c.name, r[0], r[1]
                        ));
                    }
                }
                let (m, rad) = (f64::from(r[2]), f64::from(r[3]));
                if !(m.is_finite() && rad.is_finite()) {
                    continue;
                }
                monotone += usize::from(m.abs() > rad);
                for w in samples.windows(2) {
                    let ((ta, fa), (tb, fb)) = (w[0], w[1]);
                    if !(fa.is_finite() && fb.is_finite()) || tb <= ta {
                        continue;
                    }
                    let q = (fb - fa) / (tb - ta);
                    let slack = 1e-6 * (m.abs() + rad) + 1e-14 * (fa.abs() + fb.abs()) / (tb - ta);
                    if (q - m).abs() > rad + slack && failures.len() < 8 {
                        failures.push(format!(
                            "{} on {backend}: the quotient {q:e} over t in [{ta}, {tb}] outside the slope {m:e} ± {rad:e} of {seg:?}",
                            c.name
                        ));
                    }
                }
            }
        }
        // Not vacuous: a form that knew no slope would pass the containment above.
        let share = monotone as f64 / total as f64;
        eprintln!(
            "{backend}: the slope proved F monotone on {:.0}% of the segments",
            share * 100.0
        );
        assert!(
            share > 0.2,
            "{backend}: monotone on only {share:.3} of the segments"
        );
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}

/// The interval is tight where it can be: a sphere over a box inside it is positive, outside negative.
#[test]
fn intervals_decide_boxes_away_from_the_surface() {
    let text = "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 1) & (x[1] + 2); }";
    let program = compile(text, &Options::default()).program.unwrap();
    let iv = IntervalEval::new(&program, &[], 1000);
    let inside = iv.eval([-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]);
    assert!(inside.lo > 0.0, "{inside:?}");
    let outside = iv.eval([2.0, 2.0, 2.0], [2.5, 2.5, 2.5]);
    assert!(outside.hi < 0.0, "{outside:?}");
    let across = iv.eval([0.9, -0.1, -0.1], [1.1, 0.1, 0.1]);
    assert!(across.lo < 0.0 && across.hi > 0.0, "{across:?}");
    // An even power over a box touching 0 starts at 0, not below it, so its square root is bounded.
    let text = "m(x[3], a[1]) { m = 1 - sqrt(x[1]^2 + x[2]^2); }";
    let program = compile(text, &Options::default()).program.unwrap();
    let r = IntervalEval::new(&program, &[], 1000).eval([0.0; 3], [1.0; 3]);
    assert!(
        r.lo > -0.4143 && r.lo <= 1.0 - 2f64.sqrt() && r.hi >= 1.0,
        "{r:?}"
    );
    // An undecided `if` takes the hull of both branches; a decided one only its own.
    let text = "m(x[3], a[1]) { if (x[1] > 0) then v = 1; else v = -1; endif; m = v; }";
    let program = compile(text, &Options::default()).program.unwrap();
    let iv = IntervalEval::new(&program, &[], 1000);
    assert_eq!(iv.eval([0.5, 0.0, 0.0], [1.0, 1.0, 1.0]).lo, 1.0);
    let both = iv.eval([-1.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
    assert!(both.lo <= -1.0 && both.hi >= 1.0, "{both:?}");
    // A loop whose exit depends on the point is unbounded.
    let text = "m(x[3], a[1]) { i = 0; while (i < x[1]) loop i = i + 1; endloop; m = i; }";
    let program = compile(text, &Options::default()).program.unwrap();
    let iv = IntervalEval::new(&program, &[], 1000);
    assert!(iv.eval([0.5, 0.0, 0.0], [3.5, 1.0, 1.0]).is_entire());
    // Decided at every turn: three additions, each rounded outward.
    let three = iv.eval([2.5, 0.0, 0.0], [2.5, 1.0, 1.0]);
    assert!(
        three.contains(3.0) && three.hi - three.lo < 1e-12,
        "{three:?}"
    );
}
