//! The GPU ray caster on both wgpu backends (lavapipe through Vulkan, llvmpipe through GL), against the CPU
//! reference renderer, plus golden images of the examples.
//!
//! When `CI` is set, a backend without an adapter fails the test; elsewhere it is skipped with a message.

use crate::common;

use glam::DVec3;
use hypercast::codegen::wgsl;
use hypercast::cpu_render;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::Program;
use hypercast::render::{self, ModeData};
use hypercast::scene::{self, Aabb, Camera, Mode, Settings};
use std::path::PathBuf;

/// The model's `@bbox`, or else a box fitted to where F >= 0 on a coarse grid of [-10,10]³ (corpus models
/// carry no box, and many are small in hfp's default one).
fn bbox_for(text: &str, program: &Program) -> Aabb {
    if let Some(b) = scene::directives(text).unwrap().bbox {
        return b;
    }
    let tape = Tape::new(program, &EvalOptions { loop_cap: 1000 });
    let mut ev = Evaluator::new(&tape);
    let n = 40;
    let cell = 20.0 / n as f64;
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let p = DVec3::new(i as f64, j as f64, k as f64) * cell - 10.0;
                let v = ev.eval(&p.to_array());
                if v.is_finite() && v >= 0.0 {
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
        }
    }
    if lo.x > hi.x {
        return Aabb::default();
    }
    Aabb {
        min: (lo - 2.0 * cell).max(DVec3::splat(-10.0)),
        max: (hi + 2.0 * cell).min(DVec3::splat(10.0)),
    }
}

fn settings_for(text: &str, program: &Program, size: u32) -> Settings {
    common::view(text, bbox_for(text, program), size)
}

/// The settings of a `size`² render, the CPU reference at `oversample` samples per interval, and which
/// of its pixels are near a silhouette.
fn reference(
    text: &str,
    program: &Program,
    size: u32,
    oversample: u32,
) -> (Settings, cpu_render::CpuFrame, Vec<bool>) {
    let s = settings_for(text, program, size);
    let tape = Tape::new(
        program,
        &EvalOptions {
            loop_cap: s.loop_cap,
        },
    );
    let frame = cpu_render::render(&tape, &s, oversample);
    let near = near_silhouette(&frame.depth, size as usize, size as usize);
    (s, frame, near)
}

fn corpus_and_examples() -> Vec<PathBuf> {
    let mut v = common::hf_files(&common::examples_dir());
    if let Some(shared) = common::shared_dir() {
        v.extend(common::hf_files(&shared.join("hyperfun/models")));
    }
    v
}

/// Pixels whose 3×3 neighbourhood in the reference holds both hits and misses.
fn near_silhouette(depth: &[f64], w: usize, h: usize) -> Vec<bool> {
    let hit = |x: usize, y: usize| depth[y * w + x].is_finite();
    let mut out = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            let me = hit(x, y);
            'n: for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if nx >= 0
                        && ny >= 0
                        && (nx as usize) < w
                        && (ny as usize) < h
                        && hit(nx as usize, ny as usize) != me
                    {
                        out[y * w + x] = true;
                        break 'n;
                    }
                }
            }
        }
    }
    out
}

#[test]
fn gpu_depth_agrees_with_the_cpu_reference_on_every_model() {
    let gpus = common::gpus();
    if gpus.is_empty() {
        return;
    }
    let size = 128;
    let mut failures = Vec::new();
    let mut compared = 0;
    for path in corpus_and_examples() {
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(program) = compile(&text, &Options::default()).program else {
            continue;
        };
        let (s, reference, near) = reference(&text, &program, size, 4);
        let model = wgsl::generate(&program);
        let diag = s.bbox.diagonal();
        for (backend, gpu) in &gpus {
            let name = format!(
                "{} on {backend}",
                path.file_name().unwrap().to_string_lossy()
            );
            let pipeline = match gpu.pipeline(&model) {
                Ok(p) => p,
                Err(e) => {
                    failures.push(format!("{name}: {e}"));
                    continue;
                }
            };
            let frame = gpu.render(&pipeline, &s, 1).unwrap();
            let (mut away, mut agree) = (0usize, 0usize);
            let mut errors = Vec::new();
            for (k, (&g, &c)) in frame.depth.iter().zip(&reference.depth).enumerate() {
                if near[k] {
                    continue;
                }
                away += 1;
                if g.is_finite() == c.is_finite() {
                    agree += 1;
                    if c.is_finite() {
                        errors.push((f64::from(g) - c).abs());
                    }
                }
            }
            errors.sort_by(f64::total_cmp);
            let median = errors.get(errors.len() / 2).copied().unwrap_or(0.0);
            let share = agree as f64 / away.max(1) as f64;
            compared += 1;
            if share < 0.99 || median > 1e-3 * diag {
                failures.push(format!(
                    "{name}: hit/miss agree on {:.2}% of {away} pixels away from silhouettes; median depth error {:.2e} of the diagonal",
                    share * 100.0,
                    median / diag
                ));
            }
        }
    }
    assert!(compared > 0);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn an_endless_loop_renders_ends_and_is_counted() {
    let gpus = common::gpus();
    let text = "m(x[3], a[1])\n{\n  v = 0;\n  while 1 > 0 loop\n    v = v + 1;\n  endloop;\n  m = 1 - (x[1]*x[1] + x[2]*x[2] + x[3]*x[3]);\n}\n";
    let program = compile(text, &Options::default()).program.unwrap();
    let bbox = Aabb {
        min: DVec3::splat(-2.0),
        max: DVec3::splat(2.0),
    };
    let mut s = Settings::new(64, 64, bbox, Camera::framing(&bbox));
    s.loop_cap = 200;
    let model = wgsl::generate(&program);
    for (backend, gpu) in &gpus {
        let frame = gpu.render(&gpu.pipeline(&model).unwrap(), &s, 1).unwrap();
        let capped = frame.count(render::LOOP_CAP);
        // Every ray that enters the box evaluates F, and every evaluation runs into the cap.
        let in_box = (0..64 * 64).filter(|k| {
            let (o, d) = s.camera.ray(k % 64, k / 64, 64, 64);
            bbox.clip(o, d).is_some()
        });
        assert_eq!(capped, in_box.count(), "{backend}");
        let magenta = frame
            .rgba
            .chunks(4)
            .filter(|p| p == &[255, 0, 255, 255])
            .count();
        assert_eq!(
            magenta, capped,
            "{backend}: loop-cap pixels are shown as errors"
        );
    }
    // The CPU evaluator caps the same loop.
    let tape = Tape::new(&program, &EvalOptions { loop_cap: 200 });
    let mut ev = Evaluator::new(&tape);
    assert!(ev.eval(&[0.0, 0.0, 0.0]).is_nan());
    assert_eq!(ev.status(), hypercast::eval::Status::LoopCap);
}

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// Compares with a tolerance: a pixel differs when a channel is off by more than 24; at most 1% may differ.
pub(crate) fn compare_golden(name: &str, frame: &render::Frame) -> Result<(), String> {
    let path = golden_dir().join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        image::save_buffer(
            &path,
            &frame.rgba,
            frame.width,
            frame.height,
            image::ExtendedColorType::Rgba8,
        )
        .unwrap();
        return Ok(());
    }
    let golden = image::open(&path)
        .map_err(|e| format!("{name}: {e} (run with UPDATE_GOLDEN=1 to create it)"))?
        .to_rgba8();
    let (w, h) = (frame.width, frame.height);
    if golden.dimensions() != (w, h) {
        return Err(format!(
            "{name}: golden is {:?}, frame is {w}x{h}",
            golden.dimensions()
        ));
    }
    let mut diff = vec![0u8; frame.rgba.len()];
    let mut differing = 0;
    for (k, (a, b)) in frame
        .rgba
        .chunks(4)
        .zip(golden.as_raw().chunks(4))
        .enumerate()
    {
        let off = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        if off > 24 {
            differing += 1;
        }
        diff[k * 4..k * 4 + 4].copy_from_slice(&[off.saturating_mul(4), 0, 0, 255]);
    }
    let share = differing as f64 / f64::from(w * h);
    if share > 0.01 {
        let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let save = |suffix: &str, data: &[u8]| {
            let p = out.join(format!("{}-{suffix}.png", name.replace('/', "-")));
            image::save_buffer(&p, data, w, h, image::ExtendedColorType::Rgba8).unwrap();
            p
        };
        let actual = save("actual", &frame.rgba);
        let diff = save("diff", &diff);
        return Err(format!(
            "{name}: {:.2}% of the pixels differ from {}; see {} and {}",
            share * 100.0,
            path.display(),
            actual.display(),
            diff.display()
        ));
    }
    Ok(())
}

#[test]
fn examples_match_their_golden_images() {
    let gpus = common::gpus();
    let mut failures = Vec::new();
    for path in common::hf_files(&common::examples_dir()) {
        let text = std::fs::read_to_string(&path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let s = settings_for(&text, &program, 128);
        let model = wgsl::generate(&program);
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        // Goldens come from Vulkan; GL must match them within the same tolerance.
        for (backend, gpu) in &gpus {
            let frame = gpu.render(&gpu.pipeline(&model).unwrap(), &s, 1).unwrap();
            if *backend != "vulkan" && std::env::var_os("UPDATE_GOLDEN").is_some() {
                continue;
            }
            if let Err(e) = compare_golden(&stem, &frame) {
                failures.push(format!("{backend}: {e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn exact_and_general_modes_agree_on_every_qualifying_model() {
    let gpus = common::gpus();
    let mut files = corpus_and_examples();
    if let Some(shared) = common::shared_dir() {
        files.extend(common::hf_files(&shared.join("hyperfun/tour")));
    }
    let size = 96;
    let mut failures = Vec::new();
    let mut qualifying = 0;
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(program) = compile(&text, &Options::default()).program else {
            continue;
        };
        let Ok(solver) = hypercast::roots::analyze(&program, &[]) else {
            continue;
        };
        qualifying += 1;
        let mut s = settings_for(&text, &program, size);
        let exact = hypercast::roots::depths(&solver, &s);
        let exact_depth: Vec<f64> = exact
            .iter()
            .map(|e| e.map_or(f64::INFINITY, |e| e.0))
            .collect();
        let near = near_silhouette(&exact_depth, size as usize, size as usize);
        let model = wgsl::generate(&program);
        let diag = s.bbox.diagonal();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        for (backend, gpu) in &gpus {
            let pipeline = gpu.pipeline(&model).unwrap();
            // The exact-mode image itself, shaded on the GPU.
            let t = hypercast::roots::encode(&exact);
            let ex = gpu
                .render_mode(&pipeline, &s, Mode::Exact, ModeData::PixelDepths(&t), 1)
                .unwrap();
            assert_eq!(
                ex.count(render::HIT),
                exact.iter().filter(|e| e.is_some()).count(),
                "{name}"
            );
            let mut errors = Vec::new();
            for steps in [32u32, 128, 512] {
                s.sampling = hypercast::scene::Sampling::Steps(steps);
                let g = gpu.render(&pipeline, &s, 1).unwrap();
                let (mut away, mut agree, mut err) = (0, 0, Vec::new());
                for (k, (&gd, &ed)) in g.depth.iter().zip(&exact_depth).enumerate() {
                    if near[k] {
                        continue;
                    }
                    away += 1;
                    if gd.is_finite() == ed.is_finite() {
                        agree += 1;
                        if ed.is_finite() {
                            err.push((f64::from(gd) - ed).abs() / diag);
                        }
                    }
                }
                err.sort_by(f64::total_cmp);
                let mean = err.iter().sum::<f64>() / err.len().max(1) as f64;
                errors.push(mean);
                if steps == 512 && (agree as f64) < 0.99 * away as f64 {
                    failures.push(format!(
                        "{name} on {backend}: hit/miss agree on {agree} of {away} pixels"
                    ));
                }
            }
            // Shorter intervals bring the general mode closer to the exact roots (or keep it at f32's floor).
            let floor = 1e-6;
            if !(errors[1] <= errors[0].max(floor) && errors[2] <= errors[1].max(floor)) {
                failures.push(format!("{name} on {backend}: mean depth error by interval count 32/128/512: {errors:?}"));
            }
        }
    }
    assert!(qualifying >= 10, "{qualifying}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn procedural_solution_is_within_1e_4_of_the_exact_roots() {
    let gpus = common::gpus();
    // The exact solver matches analytic answers to 1e-9 (tests/exact.rs), so it is the truth here.
    let models = [
        "m(x[3], a[1]) { array c[3]; c = [0.3, -0.2, 0.1]; m = hfSphere(x, c, 1.5); }",
        "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfCylinderZ(x, c, 1) & (x[3] + 1.5) & (1.5 - x[3]); }",
        "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; q = hfRotate3DX(x, 0.6); m = hfTorusZ(x, c, 1.4, 0.5); }",
        "m(x[3], a[1]) { array v[3]; v = [-1, -1.2, -0.8]; m = hfBlock(x, v, 2, 2.4, 1.6); }",
        "m(x[3], a[1]) { array v[3], c[3]; v = [-1, -1, -1]; c = [0.8, 0.8, 0.8]; m = (hfBlock(x, v, 2, 2, 2) \\ hfSphere(x, c, 1.1)) | hfSphere(x, v, 0.6); }",
    ];
    let bbox = Aabb {
        min: DVec3::splat(-2.0),
        max: DVec3::splat(2.0),
    };
    let mut failures = Vec::new();
    for text in models {
        let program = compile(text, &Options::default()).program.unwrap();
        let solver = hypercast::roots::analyze(&program, &[]).unwrap();
        let s = Settings::new(96, 96, bbox, Camera::framing(&bbox));
        let exact = hypercast::roots::depths(&solver, &s);
        let exact_depth: Vec<f64> = exact
            .iter()
            .map(|e| e.map_or(f64::INFINITY, |e| e.0))
            .collect();
        let near = near_silhouette(&exact_depth, 96, 96);
        let words = solver.pack(bbox.center()).unwrap();
        let model = wgsl::generate(&program);
        for (backend, gpu) in &gpus {
            let pipeline = gpu.pipeline(&model).unwrap();
            let f = gpu
                .render_mode(&pipeline, &s, Mode::Procedural, ModeData::Words(&words), 1)
                .unwrap();
            let mut worst = 0.0f64;
            let mut hits = 0;
            for (k, (&g, &e)) in f.depth.iter().zip(&exact_depth).enumerate() {
                if near[k] {
                    continue;
                }
                if g.is_finite() != e.is_finite() {
                    failures.push(format!("{text} on {backend}: hit/miss differ at pixel {k}"));
                    break;
                }
                if e.is_finite() {
                    hits += 1;
                    worst = worst.max((f64::from(g) - e).abs() / bbox.diagonal());
                }
            }
            if worst > 1e-4 || hits < 100 {
                failures.push(format!("{text} on {backend}: worst depth error {worst:.2e} of the diagonal over {hits} hits"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A new version of a model that compiles to the same shader (a comment, a layout change) keeps its
/// pipeline; any other change builds a new one.
#[test]
fn only_a_different_shader_needs_a_new_pipeline() {
    let text = "m(x[3], a[1]) {\n  m = 1 - x[1]*x[1] - x[2]*x[2] - x[3]*x[3];\n}\n";
    let model = |t: &str| wgsl::generate(&compile(t, &Options::default()).program.unwrap());
    for (name, gpu) in common::gpus() {
        let p = gpu.pipeline(&model(text)).unwrap();
        let commented = format!("-- a ball\n{}", text.replace("  m =", "    m  ="));
        assert!(p.same_shader(&model(&commented)), "{name}");
        assert!(
            !p.same_shader(&model(&text.replace("1 -", "2 -"))),
            "{name}"
        );
    }
}

#[test]
fn a_shader_the_gpu_rejects_is_reported_at_the_hyperfun_line() {
    let text = "m(x[3], a[1])\n{\n  r = sqrt(x[1]*x[1] + x[2]*x[2]);\n  m = 1 - r;\n}\n";
    let program = compile(text, &Options::default()).program.unwrap();
    // Break the WGSL that line 3's `sqrt` became, as a codegen bug would.
    let mut broken = wgsl::generate(&program);
    broken.source = broken.source.replacen("hf_sqrt(t", "hf_sqrt_missing(t", 1);
    for (name, gpu) in common::gpus() {
        match gpu.pipeline(&broken) {
            Err(render::RenderError::Shader(d)) => {
                let lc = hypercast::diag::LineIndex::new(text).line_col(text, d.span.start);
                assert_eq!(lc.line, 3, "{name}: {d:?}");
            }
            other => panic!("{name}: {other:?}"),
        }
        // The device is still usable afterwards.
        assert!(gpu.pipeline(&wgsl::generate(&program)).is_ok(), "{name}");
    }
}

#[test]
fn lifted_numbers_draw_what_the_compiled_shader_draws() {
    let size = 64;
    let gpus = common::gpus();
    let mut failures = Vec::new();
    let mut compared = 0;
    for path in common::hf_files(&common::examples_dir()) {
        let text = std::fs::read_to_string(&path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let Some(lifted) = wgsl::generate_lifted(&program) else {
            continue;
        };
        let s = settings_for(&text, &program, size);
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        for (backend, gpu) in &gpus {
            let want = gpu
                .render(&gpu.pipeline(&wgsl::generate(&program)).unwrap(), &s, 1)
                .unwrap();
            let got = gpu.render(&gpu.pipeline(&lifted).unwrap(), &s, 1).unwrap();
            compared += 1;
            // The driver folds constants in one and not the other, so the last bits may differ, and with them
            // where Newton stops (the torus takes 2% fewer evaluations lifted, with the same pixels).
            let differ = want
                .rgba
                .chunks(4)
                .zip(got.rgba.chunks(4))
                .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 8))
                .count();
            let evals = (got.mean_evals() - want.mean_evals()).abs() / want.mean_evals();
            if differ > (size * size / 100) as usize || evals > 0.05 {
                failures.push(format!(
                    "{name} on {backend}: {differ} pixels differ, evaluations {:.2} against {:.2}",
                    got.mean_evals(),
                    want.mean_evals()
                ));
            }
        }
    }
    assert!(compared > 0 || gpus.is_empty());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn new_numbers_need_no_new_shader() {
    let text = "m(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  m = hfSphere(x, c, 1.5);\n}\n";
    let bigger = text.replace("1.5", "2.5");
    let program = |t: &str| compile(t, &Options::default()).program.unwrap();
    let bbox = Aabb {
        min: DVec3::splat(-3.0),
        max: DVec3::splat(3.0),
    };
    let s = Settings::new(48, 48, bbox, Camera::framing(&bbox));
    for (name, gpu) in common::gpus() {
        let first = gpu
            .pipeline(&wgsl::generate_lifted(&program(text)).unwrap())
            .unwrap();
        let lifted = wgsl::generate_lifted(&program(&bigger)).unwrap();
        let quick = gpu.with_constants(&first, &lifted).unwrap();
        let got = gpu.render(&quick, &s, 1).unwrap();
        let want = gpu
            .render(
                &gpu.pipeline(&wgsl::generate(&program(&bigger))).unwrap(),
                &s,
                1,
            )
            .unwrap();
        let small = gpu.render(&first, &s, 1).unwrap();
        assert_eq!(got.count(render::HIT), want.count(render::HIT), "{name}");
        assert!(
            got.count(render::HIT) > small.count(render::HIT),
            "{name}: the new radius is drawn"
        );
        // A different shape is refused rather than drawn wrong.
        let other = wgsl::generate_lifted(&program(
            &text.replace("hfSphere(x, c, 1.5)", "hfSphere(x, c, 1.5) + 0.5"),
        ))
        .unwrap();
        assert!(gpu.with_constants(&first, &other).is_err(), "{name}");
    }
}

#[test]
fn a_new_look_is_shaded_again_without_tracing_again() {
    let text = std::fs::read_to_string(common::examples_dir().join("torus.hf")).unwrap();
    let program = compile(&text, &Options::default()).program.unwrap();
    let s = settings_for(&text, &program, 64);
    let mut look = s.clone();
    look.material.color = DVec3::new(0.9, 0.3, 0.1);
    look.material.shininess = 5.0;
    look.lights[1].position = DVec3::new(-20.0, 5.0, 3.0);
    look.background = DVec3::new(0.0, 0.2, 0.0);
    let mut moved = s.clone();
    moved.camera.eye += DVec3::new(0.5, 0.0, 0.0);
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
        let first = gpu.render(&pipeline, &s, 1).unwrap();
        let again = gpu.reshade(first.clone(), &look).unwrap();
        let want = gpu.render(&pipeline, &look, 1).unwrap();
        assert_ne!(first.rgba, want.rgba, "{backend}: the new look shows");
        assert_eq!(
            again.rgba, want.rgba,
            "{backend}: the same pixels as a full render"
        );
        assert_eq!(again.evals, want.evals, "{backend}");
        // A frame can't be shaded again from another camera: that needs a trace.
        assert!(gpu.reshade(first, &moved).is_err(), "{backend}");
    }
}

/// Robust mode against the CPU reference (8 samples per pixel footprint), beside general mode: on every
/// example, corpus and tour model whose functions all have an interval form, it misclassifies (hit
/// against miss, away from silhouettes) at most as many pixels as general mode does, give or take 0.5%
/// of the image, at 64² on Vulkan.
#[test]
fn robust_mode_agrees_with_the_reference_at_least_as_well_as_general_mode() {
    let gpus = common::gpus();
    let Some((_, gpu)) = gpus.first() else {
        return;
    };
    let size = 64;
    let mut paths = corpus_and_examples();
    if let Some(shared) = common::shared_dir() {
        paths.extend(common::hf_files(&shared.join("hyperfun/tour")));
    }
    let (mut failures, mut compared) = (Vec::new(), 0);
    for path in paths {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(program) = compile(&text, &Options::default()).program else {
            continue;
        };
        if hypercast::eval::interval::without_interval_form(&program).is_some() {
            continue;
        }
        let (s, reference, near) = reference(&text, &program, size, 8);
        let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
        let wrong = |mode| {
            let f = hypercast::shot::render_mode(gpu, &pipeline, &program, &s, mode, 1)
                .unwrap()
                .frame;
            (0..f.depth.len())
                .filter(|&k| !near[k] && f.depth[k].is_finite() != reference.depth[k].is_finite())
                .count()
        };
        let (general, robust) = (wrong(Mode::General), wrong(Mode::Robust));
        eprintln!("{name}: misclassified pixels: general {general}, robust {robust}");
        compared += 1;
        if robust > general + (size * size) as usize / 200 {
            failures.push(format!(
                "{name}: robust mode misclassifies {robust} pixels, general mode {general}"
            ));
        }
    }
    assert!(compared > 20, "{compared}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The IDE draws a frame's model pass in bands of rows, one submission each (`Gpu::in_pieces`), so
/// that the UI's paint can run between them: every mode's image is the whole pass's, byte for byte.
#[test]
fn a_frame_drawn_in_bands_is_the_frame_drawn_at_once() {
    use hypercast::render::{Backend, Gpu};
    let text = std::fs::read_to_string(common::examples_dir().join("cup.hf")).unwrap();
    let program = compile(&text, &Options::default()).program.unwrap();
    // 52 rows: bands of 16, and a last one of 4, shorter than half the fewest.
    let mut s = settings_for(&text, &program, 64);
    s.height = 52;
    let model = wgsl::generate(&program);
    for (name, backend) in [("vulkan", Backend::Vulkan), ("gl", Backend::Gl)] {
        let open = || match Gpu::open(backend) {
            Ok(g) => Some(g),
            Err(e) if std::env::var_os("CI").is_some() => panic!("{name}: {e}"),
            Err(_) => None,
        };
        let (Some(whole), Some(banded)) = (open(), open()) else {
            continue;
        };
        // Each band takes longer than this, so every band has the fewest rows.
        let banded = banded.in_pieces(std::time::Duration::from_nanos(1));
        for mode in [Mode::General, Mode::Robust, Mode::Exact] {
            let frame = |gpu: &Gpu| {
                let pipeline = gpu.pipeline(&model).unwrap();
                hypercast::shot::render_mode(gpu, &pipeline, &program, &s, mode, 1)
                    .unwrap_or_else(|e| panic!("{mode:?} on {name}: {e}"))
                    .frame
            };
            let (a, b) = (frame(&whole), frame(&banded));
            assert!(a.depth.iter().filter(|d| d.is_finite()).count() > 200);
            assert!(a.rgba == b.rgba, "{mode:?} on {name}: colours");
            assert!(
                a.depth == b.depth && a.evals == b.evals,
                "{mode:?} on {name}: depths"
            );
        }
    }
}

#[test]
fn an_exact_frame_shaded_in_its_own_pass_has_the_shading_passs_colours() {
    for name in ["torus.hf", "cup.hf"] {
        let text = std::fs::read_to_string(common::examples_dir().join(name)).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let s = settings_for(&text, &program, 64);
        let mut marble = s.clone();
        marble.material.texture.kind = hypercast::texture::TextureKind::Marble;
        for (backend, gpu) in common::gpus() {
            let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
            let frame = |s: &Settings| {
                hypercast::shot::render_mode(&gpu, &pipeline, &program, s, Mode::Exact, 1)
                    .unwrap()
                    .frame
            };
            // Lavapipe takes the three targets; a texture needs the shading pass.
            if backend == "vulkan" {
                assert!(gpu.shades_in_its_pass(&pipeline, Mode::Exact, &s), "{name}");
            }
            assert!(!gpu.shades_in_its_pass(&pipeline, Mode::Exact, &marble));
            assert!(!gpu.shades_in_its_pass(&pipeline, Mode::General, &s));
            let own = frame(&s);
            assert!(own.depth.iter().filter(|d| d.is_finite()).count() > 500);
            // A reshade with the same look runs the shading pass over what the frame traced.
            let again = gpu.reshade(own.clone(), &s).unwrap();
            assert!(own.rgba == again.rgba, "{name} on {backend}");
            // And a textured frame, shaded by the shading pass, is the reshade of the plain one.
            let textured = frame(&marble);
            let reshaded = gpu.reshade(own, &marble).unwrap();
            assert!(
                textured.rgba == reshaded.rgba,
                "{name} on {backend}: marble"
            );
            assert_ne!(textured.rgba, again.rgba, "{name} on {backend}");
        }
    }
}
