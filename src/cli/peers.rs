//! `hypercast bench --peers`: general mode (plain and after the tile pass) on the mesh benchmark's torus
//! and its CSG part with four balls added, beside Fidget 0.5.1's 3-D rasteriser on its JIT when hypercast
//! is built with `--features fidget`, and POV-Ray's isosurface where `povray` is installed, at the same
//! sizes in one run.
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
use std::process::{Command, ExitCode, Stdio};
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
    // Asked once: each ask starts a process.
    let has_povray = povray_installed();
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
            let pov = match has_povray.then(|| povray(shape.name, &s, &tape)) {
                Some(Ok((parse_ms, ms, hits))) => {
                    // Its image has no depths: only its silhouette is compared.
                    let wrong = hits
                        .iter()
                        .zip(&reference)
                        .filter(|(h, r)| **h != r.is_finite())
                        .count();
                    Some((parse_ms, ms, wrong))
                }
                Some(Err(e)) => {
                    eprintln!("{}, {n}²: POV-Ray: {e:#}", shape.name);
                    None
                }
                None => None,
            };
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
            if let Some((parse_ms, ms, wrong)) = pov {
                println!(
                    "| {} | {n}² | POV-Ray isosurface | {parse_ms:.1} | {ms:.1} | {:.2} | {wrong} | – | – |",
                    shape.name,
                    ms / pruned_ms
                );
            }
        }
    }
    if cfg!(not(feature = "fidget")) {
        println!("\n(Fidget's rows need a build with `--features fidget`.)");
    }
    if !has_povray {
        println!("\n(POV-Ray's rows need `povray` on the PATH.)");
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

/// POV-Ray's renders: each is a process of its own with nothing to warm, and the CSG part takes minutes
/// at 1024², so fewer than the others' frames.
const POV_RUNS: usize = 3;

/// Whether `povray` runs.
fn povray_installed() -> bool {
    Command::new("povray")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

/// The shape's function in POV-Ray's function language, in model coordinates: the same formulas as the
/// HyperFun text (the library's hfTorusZ, hfBlock as three R-intersected slabs, hfSphere, hfCylinder*,
/// the R-functions), written once more by hand, as for Fidget.
fn pov_function(name: &str) -> String {
    let r_functions = "#declare RAnd = function(P1, P2) { P1 + P2 - sqrt(P1 * P1 + P2 * P2) }\n\
                       #declare ROr = function(P1, P2) { P1 + P2 + sqrt(P1 * P1 + P2 * P2) }\n";
    let body = match name {
        "torus" => "#declare F = function(x, y, z) { 0.64 - x*x - y*y - z*z - 4.84 + 4.4 * sqrt(x*x + y*y) }\n"
            .to_string(),
        _ => {
            let mut f = String::from(
                "#declare Slab = function(P1) { (P1 + 1) * (1 - P1) }\n\
                 #declare Cyl = function(P1, P2) { 0.25 - P1 * P1 - P2 * P2 }\n\
                 #declare Part = function(x, y, z) { RAnd(RAnd(RAnd(RAnd(Slab(x), Slab(y)), Slab(z)), \
                 1.8225 - x*x - y*y - z*z), -ROr(ROr(Cyl(y, z), Cyl(x, z)), Cyl(x, y))) }\n",
            );
            if name == super::mesh_bench::BALLED {
                f.push_str(
                    "#declare Ball = function(x, y, z, P1, P2) \
                     { 0.0625 - (x - P1) * (x - P1) - (y - P2) * (y - P2) - (z - 0.8) * (z - 0.8) }\n\
                     #declare F = function(x, y, z) { ROr(ROr(ROr(ROr(Part(x, y, z), Ball(x, y, z, 0.8, 0.8)), \
                     Ball(x, y, z, -0.8, 0.8)), Ball(x, y, z, -0.8, -0.8)), Ball(x, y, z, 0.8, -0.8)) }\n",
                );
            } else {
                f.push_str("#declare F = function(x, y, z) { Part(x, y, z) }\n");
            }
            f
        }
    };
    format!("{r_functions}{body}")
}

/// The largest |∇F| over a 24³ grid of the box, by central differences, padded by a quarter: POV-Ray's
/// isosurface steps by it (`max_gradient`) and misses surface where it is too small.
fn max_gradient(tape: &Tape, b: &Aabb) -> f64 {
    let mut e = crate::eval::Evaluator::new(tape);
    let n = 24;
    let h = (b.max - b.min).max_element() * 1e-4;
    let mut worst = 0.0f64;
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let f = DVec3::new(f64::from(i), f64::from(j), f64::from(k)) / f64::from(n);
                let p = b.min + (b.max - b.min) * f;
                let mut g = DVec3::ZERO;
                for axis in 0..3 {
                    let mut d = DVec3::ZERO;
                    d[axis] = h;
                    let (a, z) = ((p + d).to_array(), (p - d).to_array());
                    g[axis] = (e.eval(&a) - e.eval(&z)) / (2.0 * h);
                }
                if g.is_finite() {
                    worst = worst.max(g.length());
                }
            }
        }
    }
    1.25 * worst
}

/// POV-Ray 3.7's isosurface of the same function in the same view, on all cores: the medians of its
/// parse and trace times (its own counts, over [`POV_RUNS`] renders), and which pixels hit, read from its
/// image (no depth: POV-Ray writes none). It lights the hits, so it computes their normals, as the others
/// do.
fn povray(name: &str, s: &Settings, tape: &Tape) -> Result<(f64, f64, Vec<bool>)> {
    let Projection::Ortho(half) = s.camera.projection else {
        anyhow::bail!("the peers' view is orthographic");
    };
    let (e, b, n) = (s.camera.eye, s.bbox, s.width);
    let scene = format!(
        "#version 3.7;\nglobal_settings {{ assumed_gamma 1 }}\n{}\
         camera {{ orthographic location <{ex}, {ey}, {ez}> direction <0, 0, -1> \
         right <{w}, 0, 0> up <0, {w}, 0> }}\n\
         light_source {{ <{ex}, {ey}, {ez}> rgb 1 }}\nbackground {{ rgb 0 }}\n\
         isosurface {{ function {{ -F(x, y, z) }} threshold 0 \
         contained_by {{ box {{ <{}, {}, {}>, <{}, {}, {}> }} }} max_gradient {g} accuracy {acc} \
         pigment {{ rgb 1 }} finish {{ ambient 0.2 diffuse 0.8 }} }}\n",
        pov_function(name),
        b.min.x,
        b.min.y,
        b.min.z,
        b.max.x,
        b.max.y,
        b.max.z,
        ex = e.x,
        ey = e.y,
        ez = e.z,
        w = 2.0 * half,
        g = max_gradient(tape, &b),
        acc = 1e-4 * half,
    );
    let dir = std::env::temp_dir().join(format!("hypercast-povray-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let (pov, png) = (dir.join("peer.pov"), dir.join("peer.png"));
    std::fs::write(&pov, scene)?;
    let mut parse = Vec::new();
    let mut trace = Vec::new();
    for _ in 0..POV_RUNS {
        let out = Command::new("povray")
            .arg(format!("+I{}", pov.display()))
            .arg(format!("+O{}", png.display()))
            .args([format!("+W{n}"), format!("+H{n}")])
            .args(["-D", "-A", "+FN", "-P", "-V"])
            .output()?;
        let log = String::from_utf8_lossy(&out.stderr);
        if !out.status.success() {
            anyhow::bail!("povray failed: {}", log.trim());
        }
        let seconds = |label: &str| -> Result<f64> {
            // "Trace Time:  0 hours  0 minutes  1 seconds (1.234 seconds)"
            let line = log
                .lines()
                .find(|l| l.trim_start().starts_with(label))
                .ok_or_else(|| anyhow::anyhow!("povray printed no `{label}`"))?;
            let inner = line.rsplit_once('(').map(|(_, r)| r).unwrap_or_default();
            let value = inner.split_whitespace().next().unwrap_or_default();
            value
                .parse::<f64>()
                .map_err(|_| anyhow::anyhow!("povray's `{}`", line.trim()))
        };
        parse.push(seconds("Parse Time:")? * 1e3);
        trace.push(seconds("Trace Time:")? * 1e3);
    }
    let image = image::open(&png)?.to_luma8();
    let hits = image.pixels().map(|p| p.0[0] > 0).collect();
    std::fs::remove_dir_all(&dir)?;
    trace.sort_by(f64::total_cmp);
    parse.sort_by(f64::total_cmp);
    Ok((parse[POV_RUNS / 2], trace[POV_RUNS / 2], hits))
}
