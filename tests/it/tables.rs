//! Repeated structure as data (`ir::fold`): a machine-written run folds into a table, and every
//! backend computes what the run computed. The models are generated here (`hypercast::generate`).

use crate::common;
use glam::DVec3;
use hypercast::codegen::wgsl;
use hypercast::eval::cull::{row_boxes, STEPS};
use hypercast::eval::interval::IntervalEval;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::generate::{sphere_union, Join, Spelling};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::fold::{cullable, CullOp, MIN_ROWS};
use hypercast::ir::{Program, StmtKind};
use hypercast::scene::{self, Aabb, Camera, Mode, Settings};
use hypercast::shot;

fn program(text: &str) -> Program {
    let c = compile(text, &Options::default());
    if let Some(d) = c.first_error() {
        panic!("{}", d.message);
    }
    c.program.unwrap()
}

/// Points spread over the spheres' box, and each sphere's centre (inside it).
fn points(text: &str, n: usize) -> Vec<[f64; 3]> {
    let mut out = common::scattered(n, 0x2545_F491_4F6C_DD1D, 6.0);
    for line in text.lines().filter(|l| l.starts_with("c = [")) {
        let v: Vec<f64> = line[5..line.len() - 2]
            .split(", ")
            .map(|s| s.parse().unwrap())
            .collect();
        out.push([v[0], v[1], v[2]]);
    }
    out
}

fn folds(p: &Program) -> usize {
    p.root()
        .body
        .iter()
        .filter(|s| matches!(s.kind, StmtKind::Fold(..)))
        .count()
}

#[test]
fn gpu_folds_agree_with_the_cpu() {
    for n in [200, 3300] {
        let text = sphere_union(n, 0.3, 7, Join::Max, Spelling::Run);
        let p = program(&text);
        assert_eq!(folds(&p), 1);
        let tape = Tape::new(&p, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        let pts = points(&text, 300);
        let cpu: Vec<f64> = pts.iter().map(|q| ev.eval(q)).collect();
        let model = wgsl::generate(&p);
        for (backend, gpu) in common::gpus() {
            let got = gpu.eval_points(&model, &[], 100_000, &pts).unwrap();
            let bad = cpu
                .iter()
                .zip(&got)
                .filter(|(c, g)| (**c - f64::from(**g)).abs() > 1e-4 * c.abs().max(1.0))
                .count();
            assert_eq!(bad, 0, "{n} spheres on {backend}: {:?}", &got[300..310]);
        }
    }
}

fn settings(size: u32) -> Settings {
    let bbox = Aabb {
        min: DVec3::splat(-6.0),
        max: DVec3::splat(6.0),
    };
    Settings::new(size, size, bbox, Camera::framing(&bbox))
}

#[test]
fn a_folded_run_computes_what_the_run_did_on_the_cpu() {
    for join in [Join::RUnion, Join::Max] {
        let run = sphere_union(200, 0.3, 11, join, Spelling::Run);
        let (folded, inline) = (
            program(&run),
            program(&sphere_union(200, 0.3, 11, join, Spelling::Distinct)),
        );
        assert_eq!((folds(&folded), folds(&inline)), (1, 0));
        let (ta, tb) = (
            Tape::new(&folded, &EvalOptions::default()),
            Tape::new(&inline, &EvalOptions::default()),
        );
        let (mut a, mut b) = (Evaluator::new(&ta), Evaluator::new(&tb));
        for q in points(&run, 300) {
            assert_eq!(
                a.eval(&q).to_bits(),
                b.eval(&q).to_bits(),
                "{join:?} at {q:?}"
            );
        }
        // Intervals, from the same IR walked over the table.
        let (ia, ib) = (
            IntervalEval::new(&folded, &[], 100_000),
            IntervalEval::new(&inline, &[], 100_000),
        );
        for q in points(&run, 40) {
            let (lo, hi) = (q.map(|v| v - 0.2), q.map(|v| v + 0.3));
            let (x, y) = (ia.eval(lo, hi), ib.eval(lo, hi));
            assert_eq!(
                (x.lo.to_bits(), x.hi.to_bits()),
                (y.lo.to_bits(), y.hi.to_bits())
            );
        }
        // Exact roots: the table's rows are the union's leaves.
        let s = settings(24);
        let (sa, sb) = (
            hypercast::roots::analyze(&folded, &[]).ok().unwrap(),
            hypercast::roots::analyze(&inline, &[]).ok().unwrap(),
        );
        assert_eq!(sa.shape(), (200, 2));
        assert_eq!(
            hypercast::roots::depths(&sa, &s),
            hypercast::roots::depths(&sb, &s)
        );
    }
}

#[test]
fn a_culled_fold_renders_the_image_of_the_run() {
    let s = settings(64);
    let diag = (s.bbox.max - s.bbox.min).length();
    for join in [Join::Max, Join::RUnion] {
        let folded = program(&sphere_union(200, 0.3, 5, join, Spelling::Run));
        let inline = program(&sphere_union(200, 0.3, 5, join, Spelling::Distinct));
        let model = wgsl::generate(&folded);
        assert!(model.cull.is_some(), "{join:?} is culled");
        for (backend, gpu) in common::gpus() {
            let depth = |m: &wgsl::ModelWgsl| {
                let pipeline = gpu.pipeline(m).unwrap();
                gpu.render(&pipeline, &s, 1).unwrap().depth
            };
            let (a, b) = (depth(&model), depth(&wgsl::generate(&inline)));
            let hits = b.iter().filter(|d| d.is_finite()).count();
            assert!(hits > 300, "{hits}");
            let differ = a
                .iter()
                .zip(&b)
                .filter(|(x, y)| {
                    x.is_finite() != y.is_finite() || (x.is_finite() && (*x - *y).abs() > 1e-3)
                })
                .count();
            match join {
                // A max over the rows near the ray is the max over all of them near the surface:
                // the same image, but for Newton's first step, taken from a sample far from it.
                Join::Max => assert_eq!(differ, 0, "{backend}"),
                // A `|` without the far rows has another value but the same sign: the same hits,
                // and depths within Newton's tolerance (a thousandth of the box's diagonal).
                Join::RUnion => {
                    let class = a
                        .iter()
                        .zip(&b)
                        .filter(|(x, y)| x.is_finite() != y.is_finite());
                    assert_eq!(class.count(), 0, "{backend}");
                    let worst = a
                        .iter()
                        .zip(&b)
                        .filter(|(x, y)| x.is_finite() && y.is_finite())
                        .map(|(x, y)| (x - y).abs())
                        .fold(0.0f32, f32::max);
                    assert!(f64::from(worst) < 1e-3 * diag, "{backend}: {worst}");
                }
            }
        }
    }
}

#[test]
fn a_union_of_3300_spheres_renders_as_exact_mode_solves_it() {
    unions_render_as_exact_mode_solves_them(3300, 80);
}

/// 20,000 spheres: a ray's list overflows over most of the ray, and the walk culls shorter stretches
/// (one fold over every row for every sample would pass Mesa's loop limit, and come out wrong).
#[test]
fn a_dense_union_is_culled_a_stretch_at_a_time() {
    unions_render_as_exact_mode_solves_them(20_000, 48);
}

fn unions_render_as_exact_mode_solves_them(n: usize, size: u32) {
    let p = program(&sphere_union(n, 0.3, 1, Join::Max, Spelling::Run));
    let mut s = settings(size);
    s.sampling = hypercast::scene::Sampling::Length(0.05);
    let solver = hypercast::roots::analyze(&p, &[]).ok().unwrap();
    assert_eq!(solver.shape(), (n, 2));
    let exact = hypercast::roots::depths(&solver, &s);
    let hits = exact.iter().filter(|d| d.is_some()).count();
    assert!(hits * 3 > exact.len(), "{hits}");
    let model = wgsl::generate(&p);
    let diag = (s.bbox.max - s.bbox.min).length();
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&model).unwrap();
        let frame = gpu.render(&pipeline, &s, 1).unwrap();
        let (mut class, mut far) = (0, 0);
        for (g, e) in frame.depth.iter().zip(&exact) {
            match (g.is_finite(), e) {
                (true, Some((t, _))) => {
                    if (f64::from(*g) - t).abs() > 1e-3 * diag {
                        far += 1;
                    }
                }
                (false, None) => {}
                _ => class += 1,
            }
        }
        // General mode samples the ray: a sphere it steps over at a silhouette may be missed.
        assert!(
            class * 200 <= exact.len(),
            "{backend}: {class} pixels hit/miss differ"
        );
        assert!(
            far * 100 <= hits,
            "{backend}: {far} of {hits} depths differ, {class} hit/miss"
        );
    }
}

/// `n` spheres joined by `join` (`|`, `&`, `+` or `max`), each group `c = [..]; sp = ...; u = ..`,
/// then `after`.
fn run(n: usize, join: &str, after: &str) -> String {
    let mut body = String::from("array c[3];\nc = [0, 0, 0];\nu = hfSphere(x, c, 0.5);\n");
    for i in 0..n {
        let acc = if join == "max" {
            "u = max(u, sp);".to_string()
        } else {
            format!("u = u {join} sp;")
        };
        body.push_str(&format!(
            "c = [{}, {}, 0];\nsp = hfSphere(x, c, 0.5);\n{acc}\n",
            i % 5,
            i % 3
        ));
    }
    format!("m(x[3], a[1]) {{\n{body}{after}m = u;\n}}\n")
}

/// Each fold of the root: its table's rows and columns.
fn tables(p: &Program) -> Vec<(u32, u32)> {
    let o = p.root();
    o.body
        .iter()
        .filter_map(|s| match &s.kind {
            StmtKind::Fold(t, _) => {
                let t = &o.tables[*t as usize];
                Some((t.rows(), t.cols))
            }
            _ => None,
        })
        .collect()
}

#[test]
fn runs_of_at_least_min_rows_fold_and_only_varying_numbers_become_columns() {
    assert!(tables(&program(&run(MIN_ROWS - 1, "|", ""))).is_empty());
    // x and y of the centre vary, z and the radius don't.
    assert_eq!(
        tables(&program(&run(MIN_ROWS, "|", ""))),
        vec![(MIN_ROWS as u32, 2)]
    );
    let dump = program(&run(40, "|", "")).dump();
    assert!(dump.contains("c[1.0] = t0.0"), "{dump}");
    assert!(dump.contains("c[3.0] = 0.0"), "{dump}");
    assert!(dump.contains("hfSphere(x, c, 0.5)"), "{dump}");
}

#[test]
fn a_group_of_another_shape_ends_the_run() {
    // The 20th group writes its sphere into another variable: two runs of 19 and 20, too short.
    let text = run(40, "|", "").replacen(
        "sp = hfSphere(x, c, 0.5);\nu = u | sp;",
        "q = hfSphere(x, c, 0.5);\nu = u | q;",
        20,
    );
    assert!(tables(&program(&text)).is_empty());
    // A group that doesn't end by accumulating is not a fold's.
    let plain: String = (0..40).map(|i| format!("v = x[1] * {i};\n")).collect();
    let text = format!("m(x[3], a[1]) {{\n{plain}m = v;\n}}\n");
    assert!(tables(&program(&text)).is_empty());
}

#[test]
fn folds_of_union_max_and_sum_are_culled_and_others_not() {
    let culled = |text: &str| {
        let p = program(text);
        cullable(p.root()).iter().map(|c| c.op).collect::<Vec<_>>()
    };
    assert_eq!(culled(&run(40, "|", "")), vec![CullOp::Positive]);
    assert_eq!(culled(&run(40, "max", "")), vec![CullOp::Positive]);
    assert_eq!(culled(&run(40, "+", "")), vec![CullOp::NonZero]);
    assert!(culled(&run(40, "&", "")).is_empty());
    // The last sphere is read after the fold: skipping rows would change it.
    assert!(culled(&run(40, "|", "u = u + sp * 0;\n")).is_empty());
    // x moved before the fold: a row's box is not where its entry is.
    let moved = run(40, "|", "").replacen(
        "array c[3];\n",
        "array c[3];\nt = hfShift3D(x, 1, 0, 0);\n",
        1,
    );
    assert!(culled(&moved).is_empty());
    // A radius set to a number before the fold is known to every row; one computed from x is not.
    let radius = |r: &str| {
        run(40, "|", "")
            .replace("sp = hfSphere(x, c, 0.5);", "sp = hfSphere(x, c, r);")
            .replacen("array c[3];\n", &format!("array c[3];\nr = {r};\n"), 1)
    };
    assert_eq!(culled(&radius("0.5")), vec![CullOp::Positive]);
    assert!(culled(&radius("x[1] * 0 + 0.5")).is_empty());
}

#[test]
fn a_spheres_row_box_holds_the_sphere_and_little_more() {
    let text = sphere_union(60, 0.3, 3, Join::RUnion, Spelling::Run);
    let p = program(&text);
    let within = settings(8).bbox;
    let boxes = row_boxes(&p, &[], &within);
    assert_eq!(boxes.len(), 1);
    // The first sphere is not in the fold; the others are its rows, in order.
    let centres = &points(&text, 0)[1..];
    assert_eq!(boxes[0].len(), centres.len());
    let cell = (within.max.x - within.min.x) / f64::from(1u32 << STEPS);
    for (c, b) in centres.iter().zip(&boxes[0]) {
        let b = b.expect("each sphere is inside the box");
        let c = DVec3::from_array(*c);
        assert!(
            b.min.cmple(c - 0.3).all() && b.max.cmpge(c + 0.3).all(),
            "{b:?} {c}"
        );
        let (lo, hi) = (c - 0.3 - cell, c + 0.3 + cell);
        assert!(b.min.cmpge(lo).all() && b.max.cmple(hi).all(), "{b:?} {c}");
    }
}

/// A sum of `n` one-centre soft objects (Wyvill's kernel, exactly 0 outside its radius), each into
/// `sp` (a run that folds) or a scalar of its own (`distinct`: nothing folds).
fn soft_sum(n: usize, distinct: bool) -> String {
    let mut body = String::from("array px[1], py[1], pz[1], d[1];\nd = [0.9];\nu = 0;\n");
    for i in 0..n {
        let k = i as f64;
        let (x, y, z) = (
            (k * 0.37).sin() * 4.0,
            (k * 0.71).cos() * 4.0,
            (k * 0.13).sin() * 4.0,
        );
        let s = if distinct {
            format!("s{i}")
        } else {
            "sp".into()
        };
        body.push_str(&format!(
            "px = [{x:.3}];\npy = [{y:.3}];\npz = [{z:.3}];\n{s} = hfSoft(x, px, py, pz, d, 0);\nu = u + {s};\n"
        ));
    }
    format!("-- @bbox -6,6\nm(x[3], a[1]) {{\n{body}m = u - 0.3;\n}}\n")
}

#[test]
fn a_culled_sum_of_soft_objects_is_the_sum_bit_for_bit() {
    let folded = program(&soft_sum(120, false));
    let inline = program(&soft_sum(120, true));
    assert_eq!((folds(&folded), folds(&inline)), (1, 0));
    assert_eq!(
        cullable(folded.root())
            .iter()
            .map(|c| c.op)
            .collect::<Vec<_>>(),
        vec![CullOp::NonZero]
    );
    let s = settings(64);
    let model = wgsl::generate(&folded);
    for (backend, gpu) in common::gpus() {
        let depth = |m: &wgsl::ModelWgsl| {
            let pipeline = gpu.pipeline(m).unwrap();
            gpu.render(&pipeline, &s, 1).unwrap().depth
        };
        let (a, b) = (depth(&model), depth(&wgsl::generate(&inline)));
        assert!(b.iter().filter(|d| d.is_finite()).count() > 300);
        // A row left out is a row that adds exactly 0 wherever the ray's samples are.
        assert!(a == b, "{backend}");
    }
}

/// The sphere run of [`sphere_union`], inside an `if` of the root (`nested`), or in an object the root
/// calls: folds that no ray culls.
fn wrapped(n: usize, distinct: bool, nested: bool) -> String {
    let spelling = if distinct {
        Spelling::Distinct
    } else {
        Spelling::Run
    };
    let inner = sphere_union(n, 0.3, 9, Join::RUnion, spelling);
    let body = &inner[inner.find("{\n").unwrap() + 2..inner.rfind(" my_model = u;").unwrap()];
    let body = body
        .strip_prefix(" array c[3];\n")
        .expect("the declaration first");
    if nested {
        format!("-- @bbox -6,6\nmy_model(x[3], a[1]) {{\narray c[3];\nu = -1;\nif x[3] < 100 then\n{body}endif;\nmy_model = u;\n}}\n")
    } else {
        format!(
            "-- @bbox -6,6\nballs(x[3], a[1]) {{\narray c[3];\n{body}balls = u;\n}}\nmy_model(x[3], a[1]) {{\nmy_model = balls(x, a) * 2;\n}}\n"
        )
    }
}

#[test]
fn folds_in_blocks_and_called_objects_run_every_row_on_every_backend() {
    let s = settings(64);
    for nested in [true, false] {
        let folded = program(&wrapped(150, false, nested));
        let inline = program(&wrapped(150, true, nested));
        let count: usize = folded.objects.iter().map(|o| o.tables.len()).sum();
        assert_eq!(count, 1, "nested {nested}");
        assert!(cullable(folded.root()).is_empty());
        let (ta, tb) = (
            Tape::new(&folded, &EvalOptions::default()),
            Tape::new(&inline, &EvalOptions::default()),
        );
        let (mut a, mut b) = (Evaluator::new(&ta), Evaluator::new(&tb));
        for q in points("", 200) {
            assert_eq!(a.eval(&q).to_bits(), b.eval(&q).to_bits(), "at {q:?}");
        }
        // The lifted form (the IDE's pipeline for number edits) validates and draws the same hits.
        let lifted = wgsl::generate_lifted(&folded).expect("numbers to lift");
        for (backend, gpu) in common::gpus() {
            let depth = |m: &wgsl::ModelWgsl| {
                let pipeline = gpu.pipeline(m).unwrap();
                gpu.render(&pipeline, &s, 1).unwrap().depth
            };
            let (x, y, z) = (
                depth(&wgsl::generate(&folded)),
                depth(&wgsl::generate(&inline)),
                depth(&lifted),
            );
            assert!(y.iter().filter(|d| d.is_finite()).count() > 100);
            assert!(x == y, "{backend}, nested {nested}");
            let differ = y
                .iter()
                .zip(&z)
                .filter(|(p, q)| p.is_finite() != q.is_finite())
                .count();
            assert!(differ <= 2, "{backend}: lifted, {differ} pixels");
        }
    }
}

#[test]
fn exact_modes_grid_and_early_exit_find_what_solving_every_leaf_finds() {
    let p = program(&sphere_union(3300, 0.3, 4, Join::RUnion, Spelling::Run));
    let solver = hypercast::roots::analyze(&p, &[]).ok().unwrap();
    let s = settings(40);
    // `depths` bounds the leaves, grids the union and stops at the first hit; `first_hit` on the
    // solver as analysed solves every leaf on every ray. The hits agree to rounding: `depths` reads
    // each sphere along the ray from its Taylor form at the eye, `first_hit` interpolates it.
    let culled = hypercast::roots::depths(&solver, &s);
    let (w, h) = (s.width, s.height);
    let mut hits = 0;
    for (k, c) in culled.iter().enumerate() {
        let (o, d) = s.camera.ray(k as u32 % w, k as u32 / w, w, h);
        let plain = s
            .bbox
            .clip(o, d)
            .and_then(|(t0, t1)| solver.first_hit(o, d, t0, t1));
        match (c.map(|(t, _)| t), plain) {
            (Some(g), Some(w)) => assert!((g - w).abs() <= 1e-12 * w, "pixel {k}: {g} vs {w}"),
            (g, w) => assert_eq!(g, w, "pixel {k}"),
        }
        hits += usize::from(plain.is_some());
    }
    assert!(hits * 3 > culled.len(), "{hits}");
}

/// A model of `n` metaballs in one call, with centres spread over [-3, 3]³.
fn metaballs(n: usize) -> String {
    let col = |f: &dyn Fn(f64) -> f64| {
        (0..n)
            .map(|i| format!("{:.3}", f(i as f64)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "-- @bbox -4.5,4.5\nm(x[3], a[1]) {{\narray cx[{n}], cy[{n}], cz[{n}], b[{n}], d[{n}];\n\
         cx = [{}];\ncy = [{}];\ncz = [{}];\nb = [{}];\nd = [{}];\n\
         m = hfMetaball(x, cx, cy, cz, b, d, 0.4);\n}}\n",
        col(&|k| (k * 0.37).sin() * 3.0),
        col(&|k| (k * 0.71).cos() * 3.0),
        col(&|k| (k * 1.13).sin() * 3.0),
        col(&|k| 1.0 + 0.5 * (k * 0.5).cos()),
        col(&|k| 1.2 + 0.4 * (k * 0.9).sin()),
    )
}

/// The same model with one element of `array` written again to the value it has, before the object's
/// last statement: written twice, the balls are no longer known before F is, and no ray culls the
/// terms.
fn unculled(text: &str, array: &str) -> String {
    let end = text.rfind('}').unwrap();
    let (head, tail) = text.split_at(end);
    let last = head.trim_end().rfind('\n').unwrap();
    format!(
        "{}\n{array}[1] = {array}[1];{}{tail}",
        &head[..last],
        &head[last..]
    )
}

fn term_culls(p: &Program) -> Vec<hypercast::builtins::Func> {
    hypercast::ir::fold::term_culls(p.root())
        .iter()
        .map(|t| t.func)
        .collect()
}

#[test]
fn sums_of_terms_with_balls_known_before_f_are_culled_and_others_not() {
    use hypercast::builtins::Func;
    let rabbit = std::fs::read_to_string(common::examples_dir().join("rabbit.hf")).unwrap();
    assert_eq!(term_culls(&program(&rabbit)), vec![Func::Soft]);
    assert_eq!(term_culls(&program(&metaballs(16))), vec![Func::Metaball]);
    let model = wgsl::generate(&program(&rabbit));
    assert!(model.source.contains("hf_soft_l0(") && model.source.contains("hfi_soft_l0("));
    // The terms' numbers follow the model's own tables in `hf_tables`: 4 columns of 30.
    assert_eq!(model.tables.len(), 4 * 30);
    for (what, text) in [
        ("an array written again", unculled(&rabbit, "px")),
        (
            "x written",
            rabbit.replace(
                "body = hfSoft",
                "moved = hfShift3D(x, 0, 0, 0);\n  body = hfSoft",
            ),
        ),
        (
            "the centres from a",
            rabbit.replace("hfSoft(x, px,", "hfSoft(x, a,"),
        ),
        (
            "the call in an object",
            format!("{rabbit}\nmy_model(x[3], a[1]) {{ my_model = rabbit(x, a); }}\n"),
        ),
    ] {
        let p = program(&text);
        assert!(term_culls(&p).is_empty(), "{what}");
        assert!(!wgsl::generate(&p).source.contains("_l0("), "{what}");
    }
    // A short sum is left as it is: the driver unrolls its loop (see `codegen::wgsl::MIN_TERMS`).
    let few = program(&metaballs(4));
    assert_eq!(term_culls(&few).len(), 1);
    assert!(!wgsl::generate(&few).source.contains("hf_metaball_l0("));
}

/// Leaving out a term whose ball the ray misses changes nothing: general mode's image (depths and
/// shading) is the unculled one bit for bit, on both backends; robust mode finds the same surface.
#[test]
fn culled_terms_leave_the_image_as_it_was() {
    let rabbit = std::fs::read_to_string(common::examples_dir().join("rabbit.hf")).unwrap();
    let gpus = common::gpus();
    for (name, text, array) in [("rabbit", rabbit, "px"), ("metaballs", metaballs(24), "cx")] {
        let (culled, plain) = (program(&text), program(&unculled(&text, array)));
        assert_eq!(
            (term_culls(&culled).len(), term_culls(&plain).len()),
            (1, 0)
        );
        let bbox = scene::directives(&text).unwrap().bbox.unwrap();
        let s = common::view(&text, bbox, 64);
        let diag = (bbox.max - bbox.min).length() as f32;
        for (backend, gpu) in &gpus {
            let frame = |p: &Program, mode| {
                let pipeline = gpu.pipeline(&wgsl::generate(p)).unwrap();
                shot::render_mode(gpu, &pipeline, p, &s, mode, 1)
                    .unwrap_or_else(|e| panic!("{name} {mode:?} on {backend}: {e}"))
                    .frame
            };
            let (a, b) = (frame(&culled, Mode::General), frame(&plain, Mode::General));
            let hits = b.depth.iter().filter(|d| d.is_finite()).count();
            assert!(hits > 64 * 64 / 10, "{name}: {hits} hits");
            assert!(a.depth == b.depth, "{name} on {backend}: depths");
            assert!(a.rgba == b.rgba, "{name} on {backend}: shading");
            let (a, b) = (frame(&culled, Mode::Robust), frame(&plain, Mode::Robust));
            let (class, worst) = common::depth_gap(&a.depth, &b.depth);
            assert!(
                class <= 8,
                "{name} robust on {backend}: {class} pixels hit in one only"
            );
            assert!(worst < 1e-3 * diag, "{name} robust on {backend}: {worst}");
        }
    }
}
