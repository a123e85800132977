//! HyperFun attributes on the GPU: the attribute pass colours each hit by the object's `s[1..3]` there,
//! which must be what the CPU evaluates at the same point; a model without attributes keeps the
//! material's colour and never runs the pass.

use crate::common;
use glam::DVec3;
use hypercast::codegen::wgsl;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::scene::Aabb;

/// Colours that vary smoothly over the surface (no threshold at the surface, where f32 and f64 hit
/// points would fall on either side), through Lerp, Gardner and Perlin noise and a wave.
const MODEL: &str = "attr_gpu(x[3], a[1], s[3])
{
  array c[3], lo[3], hi[3], m[3], q[3];
  c = [0, 0, 0];
  lo = [0.9, 0.2, 0.1];
  hi = [0.1, 0.3, 0.9];
  m = [0, 0, 0];
  q[1] = 2 * x[1]; q[2] = 2 * x[2]; q[3] = 2 * x[3];
  f = hfSphere(x, c, 1.2);
  t = hfA_Lerp(m, lo, hi, x[3], -1.2, 1.2);
  n = hfA_NoiseG(x, 2.0, 0.7);
  w = hfA_Wave(x[1], 0.2, 0.8, 3);
  d = hfA_SetColor(1, s, m[1], 0.5 * m[2] + 0.5 * n, 0.5 * w + 0.25 * (1 + hfA_NoiseP(q)));
  attr_gpu = f;
}
";

#[test]
fn gpu_colours_are_the_cpu_attributes_at_the_gpus_hit_points() {
    let program = compile(MODEL, &Options::default()).program.unwrap();
    let model = wgsl::generate(&program);
    assert!(model.attributes, "the object assigns s");
    let bbox = Aabb {
        min: DVec3::splat(-1.5),
        max: DVec3::splat(1.5),
    };
    let size = 64;
    let s = common::view(MODEL, bbox, size);
    let tape = Tape::new(&program, &EvalOptions::default());
    let mut ev = Evaluator::new(&tape);
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&model).unwrap();
        let frame = gpu.render(&pipeline, &s, 1).unwrap();
        let colours = gpu
            .attributes(&frame)
            .unwrap()
            .expect("a model with attributes keeps them");
        let (mut hits, mut worst, mut sum) = (0, 0.0f64, 0.0);
        for j in 0..size {
            for i in 0..size {
                let k = (j * size + i) as usize;
                let t = frame.depth[k];
                if !t.is_finite() {
                    assert_eq!(colours[k][3], 0, "{backend}: a miss has no attributes");
                    continue;
                }
                assert_eq!(colours[k][3], 255, "{backend}: a hit has attributes");
                hits += 1;
                let (o, d) = s.camera.ray(i, j, size, size);
                ev.eval(&(o + d * f64::from(t)).to_array());
                let want = ev.attributes().to_vec();
                for c in 0..3 {
                    let gap = (f64::from(colours[k][c]) / 255.0 - want[c].clamp(0.0, 1.0)).abs();
                    worst = worst.max(gap);
                    sum += gap;
                }
            }
        }
        assert!(hits > 600, "{backend}: {hits} hits");
        // Rounding to 8 bits is half a step; f32 evaluation (Perlin's lattice keeps 11 bits of the
        // fraction in f32) adds less than another.
        assert!(
            worst <= 1.5 / 255.0,
            "{backend}: worst {:.2}/255",
            worst * 255.0
        );
        assert!(sum / f64::from(3 * hits) <= 0.5 / 255.0, "{backend}");
        // The colours reach the image: the left and right of the sphere differ in red (Lerp over z is
        // blue to red from bottom to top; the wave runs along x).
        let centre = |i: u32, j: u32| frame.rgba[((j * size + i) * 4) as usize..][..3].to_vec();
        assert_ne!(centre(32, 12), centre(32, 52), "{backend}");
        // Shading again with another light keeps the attributes (no new trace).
        let mut other = s.clone();
        other.lights[0].color = DVec3::new(0.2, 0.2, 0.2);
        let again = gpu.reshade(frame.clone(), &other).unwrap();
        assert_ne!(again.rgba, frame.rgba, "{backend}");
        assert_eq!(gpu.attributes(&again).unwrap(), Some(colours), "{backend}");
    }
}

#[test]
fn a_model_without_attributes_keeps_its_material_colour() {
    // An object call passes the caller's s, but this callee writes none.
    let text = "ball(x[3], a[1]) { array c[3]; c = [0, 0, 0]; ball = hfSphere(x, c, 1); }\n\
                my_model(x[3], a[1], s[3]) { my_model = ball(x, a); }\n";
    let program = compile(text, &Options::default()).program.unwrap();
    let model = wgsl::generate(&program);
    assert!(!model.attributes);
    let bbox = Aabb {
        min: DVec3::splat(-1.2),
        max: DVec3::splat(1.2),
    };
    let mut s = common::view(text, bbox, 64);
    s.material.color = DVec3::splat(0.5);
    for (backend, gpu) in common::gpus() {
        let frame = gpu.render(&gpu.pipeline(&model).unwrap(), &s, 1).unwrap();
        assert_eq!(gpu.attributes(&frame).unwrap(), None, "{backend}");
        // The material colour is grey, and so are the lights: a lit pixel has equal channels.
        let k = ((32 * 64 + 32) * 4) as usize;
        let px = &frame.rgba[k..k + 3];
        assert!(
            px[0] > 40 && px[0] == px[1] && px[1] == px[2],
            "{backend}: {px:?}"
        );
    }
}
