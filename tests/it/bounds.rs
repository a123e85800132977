//! Automatic bounds (`eval::bounds`, `hypercast check --bounds`): they hold every point where F >= 0.

use crate::common;
use glam::DVec3;
use hypercast::eval::bounds;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::Program;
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

/// Each example (name, text, program) with its bounds in hfp's box.
fn examples_with_bounds() -> Vec<(String, String, Program, Aabb)> {
    common::hf_files(&common::examples_dir())
        .into_iter()
        .map(|path| {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&path).unwrap();
            let program = compile(&text, &Options::default()).program.unwrap();
            let b = bounds::of(&program, &[], &Aabb::default()).expect("a solid in the box");
            (name, text, program, b)
        })
        .collect()
}

/// The bounds against the extent F >= 0 really has: at most 10% more along each axis than what a
/// 96³ grid over the bounds finds inside (which is itself at most the true extent).
#[test]
fn bounds_are_within_a_tenth_of_the_extent() {
    let mut failures = Vec::new();
    for (name, _, program, b) in examples_with_bounds() {
        let tape = Tape::new(&program, &EvalOptions::default());
        let mut ev = Evaluator::new(&tape);
        let n = 96;
        let cell = (b.max - b.min) / n as f64;
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for i in 0..=n {
            for j in 0..=n {
                for k in 0..=n {
                    let p = b.min + DVec3::new(i as f64, j as f64, k as f64) * cell;
                    let v = ev.eval(&p.to_array());
                    if v.is_finite() && v >= 0.0 {
                        lo = lo.min(p);
                        hi = hi.max(p);
                    }
                }
            }
        }
        for k in 0..3 {
            let (size, extent) = (b.max[k] - b.min[k], hi[k] - lo[k]);
            if size > 1.1 * extent {
                failures.push(format!(
                    "{name}: axis {k}: bounds {:.4}..{:.4} ({size:.4}), inside from {:.4} to {:.4} ({extent:.4})",
                    b.min[k], b.max[k], lo[k], hi[k]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The bounds hold every hit of a reference render of each example in its own box and view.
#[test]
fn bounds_hold_every_hit_of_the_reference() {
    use hypercast::cpu_render;
    use hypercast::scene::{self, Camera, Settings};
    let mut failures = Vec::new();
    for (name, text, program, b) in examples_with_bounds() {
        let tape = Tape::new(&program, &EvalOptions::default());
        // Every hit of the reference render in the model's own box and view.
        let d = scene::directives(&text).unwrap();
        let bbox = d.bbox.unwrap();
        let (az, el, dist) = d.orbit.unwrap();
        let camera = Camera::orbit(
            bbox.center(),
            az,
            el,
            dist,
            Camera::framing(&bbox).projection,
        );
        let s = Settings::new(48, 48, bbox, camera);
        let f = cpu_render::render(&tape, &s, 2);
        let slack = b.diagonal() * 1e-6;
        for (k, t) in f.depth.iter().enumerate() {
            if !t.is_finite() {
                continue;
            }
            let (o, dir) = s.camera.ray(k as u32 % 48, k as u32 / 48, 48, 48);
            let p = o + dir * *t;
            if (0..3).any(|a| p[a] < b.min[a] - slack || p[a] > b.max[a] + slack) {
                failures.push(format!("{name}: the hit {p} of pixel {k} is outside {b:?}"));
                break;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A model typed without `-- @bbox` and `-- @camera` is drawn in its bounds from the default view, as
/// `hypercast render` does: it covers at least a tenth of the image, and its silhouette spans at least
/// 60% of the image's side.
#[test]
fn a_model_without_a_box_fills_the_view() {
    use hypercast::codegen::wgsl;
    use hypercast::scene::{Mode, Settings};
    let gpus = common::gpus();
    let Some((_, gpu)) = gpus.first() else {
        return;
    };
    let mut failures = Vec::new();
    for (name, text) in bare_examples() {
        let program = compile(&text, &Options::default()).program.unwrap();
        let b = bounds::of(&program, &[], &Aabb::default()).unwrap();
        let size = 96u32;
        let s = Settings::new(size, size, b, bounds::framing(&program, &[], &b));
        let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
        let frame = hypercast::shot::render_mode(gpu, &pipeline, &program, &s, Mode::General, 1)
            .unwrap()
            .frame;
        let hits: Vec<(u32, u32)> = (0..size * size)
            .filter(|&k| frame.depth[k as usize].is_finite())
            .map(|k| (k % size, k / size))
            .collect();
        let cover = hits.len() as f64 / f64::from(size * size);
        let span = |f: fn(&(u32, u32)) -> u32| {
            let (lo, hi) = (hits.iter().map(f).min(), hits.iter().map(f).max());
            lo.zip(hi).map_or(0, |(l, h)| h - l + 1)
        };
        let spans = span(|p| p.0).max(span(|p| p.1)) as f64 / f64::from(size);
        eprintln!(
            "{name}: covers {:.0}%, spans {:.0}%",
            cover * 100.0,
            spans * 100.0
        );
        if cover < 0.1 || spans < 0.6 {
            failures.push(format!(
                "{name}: covers {:.1}% of the image and spans {:.0}% of its side, in {b:?}",
                cover * 100.0,
                spans * 100.0
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
