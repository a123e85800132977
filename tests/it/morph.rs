//! Metamorphosis (`ir::morph`): two models merged into one program whose F blends theirs by `t`, an
//! entry of `a`. The ends are each model alone, bit for bit on the CPU and pixel for pixel on the GPU,
//! and the colours of attributes blend with them.

use crate::common;
use glam::DVec3;
use hypercast::codegen::wgsl;
use hypercast::cpu_render;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::morph::{self, Morph};
use hypercast::ir::Program;
use hypercast::scene::{Aabb, Camera, Settings};

fn program(text: &str) -> Program {
    let c = compile(text, &Options::default());
    c.program
        .unwrap_or_else(|| panic!("{:?}", c.diagnostics.first()))
}

fn example(name: &str) -> Program {
    let path = common::examples_dir().join(name);
    program(&std::fs::read_to_string(path).unwrap())
}

fn values(p: &Program, params: &[f64], points: &[[f64; 3]]) -> Vec<f64> {
    let tape = Tape::new(p, &EvalOptions::default());
    let mut ev = Evaluator::new(&tape);
    ev.set_params(params);
    points.iter().map(|x| ev.eval(x)).collect()
}

#[test]
fn the_ends_of_a_morph_are_each_model_alone_and_between_is_the_blend() {
    let (a, b) = (example("rabbit.hf"), example("sandbox.hf"));
    let m: Morph = morph::merge(&a, &b);
    assert_eq!(m.t_slot, 1, "both declare a[1], which neither reads");
    assert!(
        m.program
            .objects
            .iter()
            .skip(a.objects.len())
            .take(b.objects.len())
            .all(|o| o.name.starts_with(morph::TARGET_PREFIX)),
        "the target's names are kept apart"
    );
    let points = common::scattered(400, 7, 5.0);
    let (fa, fb) = (values(&a, &[], &points), values(&b, &[], &points));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&values(&m.program, &m.params(&[], 0.0), &points)),
        bits(&fa)
    );
    assert_eq!(
        bits(&values(&m.program, &m.params(&[], 1.0), &points)),
        bits(&fb)
    );
    for t in [0.25, 0.5] {
        let blend = values(&m.program, &m.params(&[], t), &points);
        for ((v, x), y) in blend.iter().zip(&fa).zip(&fb) {
            assert_eq!(*v, (1.0 - t) * x + t * y, "t = {t}");
        }
    }
}

#[test]
fn both_models_read_the_same_parameters_and_t_comes_after_them() {
    let a = program("ma(x[3], a[2]) { ma = a[1] - x[1]*x[1] - x[2]*x[2] - x[3]*x[3]; }");
    let b = program("mb(x[3], a[1]) { mb = a[1] - x[1]*x[1]; }");
    let m = morph::merge(&a, &b);
    assert_eq!(m.t_slot, 2);
    assert_eq!(
        m.params(&[4.0], 0.5),
        vec![4.0, 0.0, 0.5],
        "a missing a[2] is 0"
    );
    assert_eq!(m.params(&[4.0, 1.0, 9.0], 0.5), vec![4.0, 1.0, 0.5]);
    let p = [[1.0, 0.5, 0.0]];
    let v = values(&m.program, &m.params(&[4.0, 0.0], 0.5), &p)[0];
    assert_eq!(v, 0.5 * (4.0 - 1.25) + 0.5 * (4.0 - 1.0));
}

const RED_BALL: &str = "red(x[3], a[1], s[3]) {\n  array c[3];\n  c = [0, 0, 0];\n  d = hfA_SetColor(1, s, 1, 0, 0);\n  red = hfSphere(x, c, 1);\n}\n";
const BLUE_BALL: &str = "blue(x[3], a[1], s[3]) {\n  array c[3];\n  c = [0, 0, 0];\n  d = hfA_SetColor(1, s, 0, 0, 1);\n  blue = hfSphere(x, c, 0.9);\n}\n";
const PLAIN_BALL: &str =
    "plain(x[3], a[1]) {\n  array c[3];\n  c = [0, 0, 0];\n  plain = hfSphere(x, c, 0.8);\n}\n";

fn ball_view() -> Settings {
    let bbox = Aabb {
        min: DVec3::splat(-1.2),
        max: DVec3::splat(1.2),
    };
    let mut s = Settings::new(64, 64, bbox, Camera::framing(&bbox));
    s.material.color = DVec3::new(0.0, 1.0, 0.0);
    s
}

#[test]
fn attributes_blend_and_a_model_without_them_weighs_in_the_material_colour() {
    let both = morph::merge(&program(RED_BALL), &program(BLUE_BALL));
    assert_eq!(both.program.attribute_alpha, None);
    let one = morph::merge(&program(RED_BALL), &program(PLAIN_BALL));
    assert_eq!(
        one.program.attribute_alpha,
        Some(3),
        "after the red ball's s[3]"
    );
    let other = morph::merge(&program(PLAIN_BALL), &program(BLUE_BALL));
    assert!(other.program.root_assigns_s());
    let none = morph::merge(&program(PLAIN_BALL), &program(PLAIN_BALL));
    assert!(
        !none.program.root_assigns_s(),
        "no colours, no attribute pass"
    );
    let s = ball_view();
    let t = 0.25;
    // On the CPU: red and blue blend; red and no colours mix red into the material's green.
    let centre = (32 * 64 + 32) as usize;
    for (m, want) in [
        (&both, DVec3::new(0.75, 0.0, 0.25)),
        (&one, DVec3::new(0.75, 0.25, 0.0)),
        (&other, DVec3::new(0.0, 0.75, 0.25)),
    ] {
        let mut s = s.clone();
        s.params = m.params(&[], t);
        let tape = Tape::new(&m.program, &EvalOptions::default());
        let f = cpu_render::render(&tape, &s, 1);
        let c = cpu_render::attributes(&tape, &s, &f).expect("colours")[centre];
        // The weight goes through the attribute target's 8 bits.
        assert!(
            (c - want).abs().max_element() < 1.0 / 255.0,
            "{c} vs {want}"
        );
    }
    // On the GPU: the attribute target holds the colours and, as alpha, their weight.
    for (backend, gpu) in common::gpus() {
        for (m, rgb, alpha) in [
            (&both, [191, 0, 64], 255),
            (&one, [255, 0, 0], 191),
            (&other, [0, 0, 255], 64),
        ] {
            let mut s = s.clone();
            s.params = m.params(&[], t);
            let pipeline = gpu.pipeline(&wgsl::generate(&m.program)).unwrap();
            let frame = gpu.render(&pipeline, &s, 1).unwrap();
            let colours = gpu.attributes(&frame).unwrap().expect("colours");
            let got = colours[centre];
            let near = |a: u8, b: u8| a.abs_diff(b) <= 1;
            assert!(
                (0..3).all(|c| near(got[c], rgb[c])) && near(got[3], alpha),
                "{backend}: {got:?}, want {rgb:?} and alpha {alpha}"
            );
            // The lit pixel mixes the material in: green shows exactly where a side has no colours.
            let px = &frame.rgba[centre * 4..centre * 4 + 3];
            assert_eq!(px[1] > 20, alpha < 255, "{backend}: {px:?}");
        }
    }
}

/// One box and camera for the rabbit, the sandbox and their blend, as `render --bbox --orbit` gives.
fn rabbit_view(size: u32) -> Settings {
    let bbox = Aabb {
        min: DVec3::new(-4.3, -3.3, -0.1),
        max: DVec3::new(4.3, 3.3, 5.95),
    };
    let camera = Camera::orbit(
        bbox.center(),
        35.0,
        30.0,
        14.0,
        Camera::framing(&bbox).projection,
    );
    Settings::new(size, size, bbox, camera)
}

#[test]
fn the_rabbit_morphs_to_the_sandbox_and_its_ends_are_their_own_renders() {
    let (a, b) = (example("rabbit.hf"), example("sandbox.hf"));
    let m = morph::merge(&a, &b);
    let merged = wgsl::generate(&m.program);
    let s = rabbit_view(64);
    let tape = Tape::new(&m.program, &EvalOptions::default());
    let mut ev = Evaluator::new(&tape);
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&merged).unwrap();
        let at = |t: f64| {
            let mut st = s.clone();
            st.params = m.params(&[], t);
            gpu.render(&pipeline, &st, 1).unwrap()
        };
        let (start, middle, end) = (at(0.0), at(0.5), at(1.0));
        for (frame, alone, name) in [(&start, &a, "rabbit"), (&end, &b, "sandbox")] {
            let own = gpu
                .render(&gpu.pipeline(&wgsl::generate(alone)).unwrap(), &s, 1)
                .unwrap();
            assert!(
                frame.rgba == own.rgba,
                "{backend}: the morph's end differs from the {name} alone"
            );
            assert_eq!(frame.depth, own.depth, "{backend}: {name}");
        }
        let hits = |f: &hypercast::render::Frame| f.depth.iter().filter(|d| d.is_finite()).count();
        assert!(hits(&start) > 300 && hits(&end) > 300, "{backend}");
        assert_ne!(middle.rgba, start.rgba, "{backend}");
        assert_ne!(middle.rgba, end.rgba, "{backend}");
        // Halfway, each hit lies on the blend's surface, as the CPU evaluates it.
        ev.set_params(&m.params(&[], 0.5));
        let eps = s.eps();
        let mut off = 0;
        for (k, d) in middle.depth.iter().enumerate() {
            if !d.is_finite() {
                continue;
            }
            let (o, dir) = s.camera.ray(k as u32 % 64, k as u32 / 64, 64, 64);
            let p = o + dir * f64::from(*d);
            let f = ev.eval(&p.to_array());
            let g: f64 = [DVec3::X, DVec3::Y, DVec3::Z]
                .iter()
                .map(|&e| (ev.eval(&(p + e * eps).to_array()) - f).abs() / eps)
                .sum();
            if f.abs() > 1e-2 * g.max(1e-3) {
                off += 1;
            }
        }
        assert!(hits(&middle) > 300, "{backend}");
        assert!(
            off * 100 <= hits(&middle),
            "{backend}: {off} hits off the surface"
        );
    }
}
