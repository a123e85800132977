//! Solid textures and diagnostic views: each on both backends against its golden image, the patterns
//! against their CPU twin at the GPU's hit points, the backends against each other, and a texture
//! change drawn by the shading pass alone.

use crate::common;
use glam::{DVec3, Vec3};
use hypercast::codegen::wgsl;
use hypercast::hyperfun::{compile, Options};
use hypercast::scene::{Aabb, Settings};
use hypercast::texture::{Texture, TextureKind};

const MODEL: &str = "-- @camera orbit 30,35,6.5
textured(x[3], a[1])
{
  array c[3], b[3];
  c = [0, 0, 0];
  b = [0.6, 0.2, -0.4];
  textured = hfTorusZ(x, c, 1.3, 0.5) | hfSphere(x, b, 0.7);
}
";

fn scene(size: u32) -> (hypercast::ir::Program, Settings) {
    let program = compile(MODEL, &Options::default()).program.unwrap();
    let bbox = Aabb {
        min: DVec3::new(-1.9, -1.9, -1.2),
        max: DVec3::new(1.9, 1.9, 1.2),
    };
    (program, common::view(MODEL, bbox, size))
}

fn with(s: &Settings, kind: TextureKind) -> Settings {
    let mut s = s.clone();
    s.material.texture = Texture::of(kind);
    s
}

/// Pixels differ when a channel is off by more than `tol`; returns how many.
fn differing(a: &[u8], b: &[u8], tol: u8) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| x.iter().zip(*y).any(|(p, q)| p.abs_diff(*q) > tol))
        .count()
}

#[test]
fn every_texture_and_view_matches_its_golden_image_on_both_backends() {
    let (program, s) = scene(96);
    let model = wgsl::generate(&program);
    let gpus = common::gpus();
    let mut failures = Vec::new();
    let mut plain = None;
    for (backend, gpu) in &gpus {
        let pipeline = gpu.pipeline(&model).unwrap();
        let base = gpu.render(&pipeline, &s, 1).unwrap();
        plain.get_or_insert(base.rgba.clone());
        for kind in TextureKind::ALL.into_iter().skip(1) {
            let frame = gpu.render(&pipeline, &with(&s, kind), 1).unwrap();
            // Each one changes the image.
            assert!(
                differing(&frame.rgba, &base.rgba, 24) > 500,
                "{backend}: {} looks untextured",
                kind.name()
            );
            // Goldens come from Vulkan, and GL must match them; but the heat maps show each
            // backend's own walk, whose f32 steps differ, so they have one golden per backend.
            let name = match kind.is_heat_map() {
                true => format!("{}-{backend}", kind.name()),
                false => kind.name().to_string(),
            };
            if *backend != "vulkan"
                && !kind.is_heat_map()
                && std::env::var_os("UPDATE_GOLDEN").is_some()
            {
                continue;
            }
            if let Err(e) = crate::gpu::compare_golden(&format!("textures/{name}"), &frame) {
                failures.push(format!("{backend}: {e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn patterns_are_their_cpu_twin_at_the_gpus_hit_points_and_the_backends_agree() {
    let size = 64;
    let (program, s) = scene(size);
    let model = wgsl::generate(&program);
    let gpus = common::gpus();
    let mut by_backend: Vec<Vec<Vec<u8>>> = Vec::new();
    for (backend, gpu) in &gpus {
        let pipeline = gpu.pipeline(&model).unwrap();
        let mut images = Vec::new();
        for kind in TextureKind::ALL.into_iter().skip(1) {
            let mut unlit = with(&s, kind);
            // Ambient light alone: a hit's colour is its base colour.
            unlit.material.ambient = 1.0;
            unlit.material.diffuse = 0.0;
            unlit.material.specular = 0.0;
            let frame = gpu.render(&pipeline, &unlit, 1).unwrap();
            images.push(frame.rgba.clone());
            if kind.is_view() {
                continue;
            }
            let (mut hits, mut close) = (0, 0);
            for j in 0..size {
                for i in 0..size {
                    let k = (j * size + i) as usize;
                    let t = frame.depth[k];
                    if !t.is_finite() {
                        continue;
                    }
                    hits += 1;
                    let (o, d) = s.camera.ray(i, j, size, size);
                    let p = (o + d * f64::from(t)).as_vec3();
                    let want = unlit.material.texture.colour(
                        p,
                        s.bbox.min.as_vec3(),
                        s.bbox.max.as_vec3(),
                    );
                    let want = want.expect("a pattern").clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
                    let got = &frame.rgba[k * 4..k * 4 + 3];
                    let gap = (0..3)
                        .map(|c| (f32::from(got[c]) - want[c]).abs())
                        .fold(0.0f32, f32::max);
                    if gap <= 1.5 {
                        close += 1;
                    }
                }
            }
            assert!(hits > 600, "{backend}: {hits} hits");
            // Hard edges (checker, stripes, rings, wood's grain) may fall on either side of an f32
            // hit point; elsewhere the twin and the shader agree within rounding.
            assert!(
                close * 100 >= hits * 96,
                "{backend}: {}: {close} of {hits} hits match the CPU twin",
                kind.name()
            );
        }
        by_backend.push(images);
    }
    // Deterministic: lavapipe and llvmpipe draw the same pixels within 1/255, but for a few on edges.
    // (Not the heat maps: the backends' walks may take a different number of steps.)
    if let [a, b] = &by_backend[..] {
        for (kind, (x, y)) in TextureKind::ALL.into_iter().skip(1).zip(a.iter().zip(b)) {
            if kind.is_heat_map() {
                continue;
            }
            // Curvature's f32 second differences amplify the backends' last-bit differences in the
            // hit points: within 4/255.
            let tol = if kind == TextureKind::Curvature { 4 } else { 1 };
            let off = differing(x, y, tol);
            assert!(
                off * 100 <= (size * size) as usize,
                "{}: {off} pixels differ between the backends",
                kind.name()
            );
        }
    }
}

#[test]
fn a_texture_change_is_drawn_by_the_shading_pass_alone() {
    let (program, s) = scene(64);
    let model = wgsl::generate(&program);
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&model).unwrap();
        let first = gpu.render(&pipeline, &s, 1).unwrap();
        let marble = with(&s, TextureKind::Marble);
        assert!(
            first.can_reshade(&marble),
            "{backend}: a texture is shading only"
        );
        // The curvature view is the model pass's: turning it on or off traces again.
        let curvature = with(&s, TextureKind::Curvature);
        assert!(!first.can_reshade(&curvature), "{backend}");
        let again = gpu.reshade(first, &marble).unwrap();
        let traced = gpu.render(&pipeline, &marble, 1).unwrap();
        assert_eq!(differing(&again.rgba, &traced.rgba, 1), 0, "{backend}");
        let curved = gpu.render(&pipeline, &curvature, 1).unwrap();
        assert!(!curved.can_reshade(&marble), "{backend}");
        // Its extra samples are the view's: the method's evaluations and depths are unchanged.
        assert_eq!(curved.evals, traced.evals, "{backend}");
        assert_eq!(curved.depth, traced.depth, "{backend}");
    }
}

/// The curvature view's values, read back from the surface target's fourth word, against the mean
/// curvature of a sphere (1/r) and of a bowl's inside (-1/r).
#[test]
fn the_curvature_view_measures_mean_curvature() {
    let text = "-- @camera orbit 30,60,6
bowl(x[3], a[1]) { array c[3]; c = [0, 0, 0]; bowl = (hfSphere(x, c, 1) \\ hfSphere(x, c, 0.8)) & (0.2 - x[3]); }
";
    let program = compile(text, &Options::default()).program.unwrap();
    let bbox = Aabb {
        min: DVec3::splat(-1.5),
        max: DVec3::splat(1.5),
    };
    let s = with(&common::view(text, bbox, 64), TextureKind::Curvature);
    for (backend, gpu) in common::gpus() {
        let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
        let frame = gpu.render(&pipeline, &s, 1).unwrap();
        let k = gpu.curvatures(&frame).unwrap().expect("kept on the GPU");
        let (mut outer, mut inner) = (0, 0);
        for (j, row) in k.chunks(64).enumerate() {
            for (i, &c) in row.iter().enumerate() {
                let t = frame.depth[j * 64 + i];
                if !t.is_finite() {
                    continue;
                }
                let (o, d) = s.camera.ray(i as u32, j as u32, 64, 64);
                let p = o + d * f64::from(t);
                let r = p.length();
                // Away from the rim, where the surface is a sphere of radius 1 or 0.8.
                if p.z < 0.0 && (r - 1.0).abs() < 0.01 {
                    assert!((c - 1.0).abs() < 0.1, "{backend}: {c} on the outside");
                    outer += 1;
                } else if p.z < 0.0 && (r - 0.8).abs() < 0.01 {
                    assert!((c + 1.25).abs() < 0.12, "{backend}: {c} on the inside");
                    inner += 1;
                }
            }
        }
        assert!(
            outer > 20 && inner > 200,
            "{backend}: {outer} outside, {inner} inside"
        );
    }
}
