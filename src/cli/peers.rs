//! `hypercast bench --peers`: general mode (plain and after the tile pass) on the mesh benchmark's torus
//! and its CSG part with four balls added, beside Fidget 0.5.1's 3-D rasteriser on its JIT when hypercast is built with
//! `--features fidget`, at the same sizes in one run.
//!
//! The same work on both sides: an orthographic view down -z of the shape's cube, whose every pixel
//! gets a depth and a normal; warm frames timed (the median), compile and JIT time apart. Fidget's
//! pixels sample the cube at their corners, hypercast's at their centres, so hypercast's camera is
//! moved by half a pixel: both then cast the same rays, and one CPU reference (f64, `render --cpu`'s
//! renderer) measures both: the pixels each classifies otherwise, and its depth error.

use super::mesh_bench::peer_shapes;
use crate::cpu_render;
use crate::eval::{EvalOptions, Tape};
use crate::render::Gpu;
use crate::scene::{Aabb, Camera, Projection, Settings};
use anyhow::Result;
use glam::DVec3;
use std::process::ExitCode;
use std::time::Instant;

/// Frames (or Fidget renders) timed after a warm one.
const RUNS: usize = 5;

/// The cube around a shape's box, and the view of it down -z at `n`² whose rays are Fidget's.
fn view(bbox: &Aabb, n: u32) -> (DVec3, f64, Settings) {
    let centre = bbox.center();
    let half = (bbox.max - bbox.min).max_element() * 0.5;
    let cube = Aabb {
        min: centre - DVec3::splat(half),
        max: centre + DVec3::splat(half),
    };
    // Fidget's pixel (i, j) is at x = 2i/n - 1, y = 1 - 2(j + 1)/n of its unit square; hypercast's at
    // its centre, so the eye moves half a pixel left and down.
    let shift = DVec3::new(-half / f64::from(n), -half / f64::from(n), 0.0);
    let camera = Camera {
        eye: centre + shift + DVec3::new(0.0, 0.0, 4.0 * half),
        target: centre + shift,
        up: DVec3::Y,
        projection: Projection::Ortho(half),
    };
    (centre, half, Settings::new(n, n, cube, camera))
}

/// Against the reference depths (inf: a miss): pixels classified otherwise, and the mean and largest
/// depth error where both hit.
fn errors(got: &[f64], reference: &[f64]) -> (usize, f64, f64) {
    let mut wrong = 0;
    let (mut sum, mut worst, mut both) = (0.0, 0.0f64, 0usize);
    for (g, r) in got.iter().zip(reference) {
        match (g.is_finite(), r.is_finite()) {
            (true, true) => {
                let e = (g - r).abs();
                sum += e;
                worst = worst.max(e);
                both += 1;
            }
            (false, false) => {}
            _ => wrong += 1,
        }
    }
    (wrong, sum / both.max(1) as f64, worst)
}

#[cfg(feature = "fidget")]
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

pub fn run(sizes: &[u32]) -> Result<ExitCode> {
    let gpu = Gpu::new()?;
    println!("| shape | size | method | compile + first frame ms | frame ms | / hypercast pruned | misclassified px | mean depth error | max depth error |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for shape in peer_shapes() {
        let program = shape.program()?;
        let tape = Tape::new(&program, &EvalOptions::default());
        for &n in sizes {
            let (centre, half, s) = view(&shape.bbox, n);
            let reference = cpu_render::render(&tape, &s, 4).depth;
            let begin = Instant::now();
            let pipeline = gpu.pipeline(&crate::codegen::wgsl::generate(&program))?;
            let mut rows = Vec::new();
            let mut pruned_ms = f64::NAN;
            for prune in [true, false] {
                let s = Settings { prune, ..s.clone() };
                // The first frame compiles the passes (a software driver compiles at the first draw).
                let start = Instant::now();
                gpu.render(&pipeline, &s, 1)?;
                let compile_ms = if prune {
                    begin.elapsed().as_secs_f64() * 1e3
                } else {
                    start.elapsed().as_secs_f64() * 1e3
                };
                let frame = gpu.render(&pipeline, &s, RUNS as u32)?;
                let ms = frame.median_frame_ms();
                if prune {
                    pruned_ms = ms;
                }
                let depth: Vec<f64> = frame.depth.iter().map(|&d| f64::from(d)).collect();
                let label = if prune {
                    "hypercast, pruned"
                } else {
                    "hypercast, plain walk"
                };
                rows.push((
                    label.to_string(),
                    compile_ms,
                    ms,
                    errors(&depth, &reference),
                ));
            }
            if let Some((jit_ms, ms, depth)) = peer(shape.name, centre, half, &s) {
                let eye_z = s.camera.eye.z;
                // Fidget's heights as distances from hypercast's eye, the reference's measure.
                let t: Vec<f64> = depth
                    .iter()
                    .map(|z| z.map_or(f64::INFINITY, |z| eye_z - z))
                    .collect();
                rows.push((
                    "Fidget 0.5.1 JIT".into(),
                    jit_ms,
                    ms,
                    errors(&t, &reference),
                ));
            }
            for (label, compile_ms, ms, (wrong, mean, worst)) in rows {
                println!(
                    "| {} | {n}² | {label} | {compile_ms:.1} | {ms:.1} | {:.2} | {wrong} | {mean:.2e} | {worst:.2e} |",
                    shape.name,
                    ms / pruned_ms
                );
            }
        }
    }
    if cfg!(not(feature = "fidget")) {
        println!("\n(Fidget's rows need a build with `--features fidget`.)");
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(not(feature = "fidget"))]
fn peer(_: &str, _: DVec3, _: f64, _: &Settings) -> Option<(f64, f64, Vec<Option<f64>>)> {
    None
}

/// Fidget's voxel rasteriser on the same function over the same cube, `n`³ voxels: its JIT time (it
/// has no first-frame compile), the median render time, and each pixel's height (the top of its
/// highest filled voxel), or `None`.
#[cfg(feature = "fidget")]
fn peer(
    name: &str,
    centre: DVec3,
    half: f64,
    s: &Settings,
) -> Option<(f64, f64, Vec<Option<f64>>)> {
    use fidget::raster::voxel::RenderConfig;
    use fidget::render::VoxelSize;
    let n = s.width;
    let start = Instant::now();
    let shape = fidget::jit::JitShape::from(super::mesh_bench::fidget_tree(name, centre, half));
    let bound: fidget::shape::BoundShape<_, f32> = shape.try_into().ok()?;
    let jit_ms = start.elapsed().as_secs_f64() * 1e3;
    let config = RenderConfig::from_size(VoxelSize::from(n));
    let mut image = config.run(bound.clone());
    let mut times = Vec::new();
    for _ in 0..RUNS {
        let t = Instant::now();
        image = config.run(bound.clone());
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    // Voxel index d (0: empty) covers world z from 2(d - 1)/n - 1 to 2d/n - 1 of the unit cube.
    let voxel = 2.0 / f64::from(n);
    let depth = image
        .iter()
        .map(|p| (p.depth > 0).then(|| centre.z + half * (f64::from(p.depth) * voxel - 1.0)))
        .collect();
    Some((jit_ms, median(times), depth))
}
