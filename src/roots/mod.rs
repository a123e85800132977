//! Exact-root mode (the paper's §4.2): for models that are CSG of polynomial primitives, the first hit of
//! each pixel's ray is found on the CPU, exactly, and the GPU only computes normals and shading.
//!
//! [`analyze`] decides whether a model qualifies ([`analysis`]), and [`depths`] solves every pixel in f64 in
//! parallel ([`solve`]). This module does no I/O and knows nothing of wgpu.

pub mod analysis;
pub mod poly;
pub mod solve;
pub mod sym;

pub use analysis::{Csg, NotExact};
pub use solve::Solver;

use crate::ir::Program;
use crate::scene::{Projection, Ray, Settings};
use rayon::prelude::*;

/// Whether the model's rendered object qualifies for exact roots, with its `a` values.
pub fn analyze(program: &Program, params: &[f64]) -> Result<Solver, NotExact> {
    analysis::analyze(program, params).map(|c| Solver::new(&c))
}

/// The first hit of each pixel (row by row from the top), in f64: `None` for a miss, `Some((t, face))`
/// with `face` when the solid is clipped by the box at the entry point.
pub fn depths(solver: &Solver, s: &Settings) -> Vec<Option<(f64, bool)>> {
    let (w, h) = (s.width, s.height);
    let eye = matches!(s.camera.projection, Projection::Perspective(_)).then_some(s.camera.eye);
    let solver = &solver.culled(&s.bbox, eye);
    let rays = s.camera.rays(w, h);
    let mut out = vec![None; (w * h) as usize];
    // Row by row, each from its left end, so that a ray starts from where its left neighbours' hits
    // lead ([`Solver::first_hit_near`]) and the result does not depend on how the rows are shared out.
    // Two hits in a row extrapolate: that guess is off by the change of slope, one more Newton step's
    // worth closer than the neighbour's hit, off by the slope.
    out.par_chunks_mut(w as usize)
        .enumerate()
        .for_each(|(j, row)| {
            let (mut last, mut before) = (None, None);
            for (i, px) in row.iter_mut().enumerate() {
                // Solved along the direction as it comes, not normalised (the hits' t are the
                // same to rounding, in units of its length): only a hit pays for the length.
                let (o, d) = rays.through(i as u32, j as u32);
                let ray = Ray::new(o, d);
                let near = match (last, before) {
                    (Some(a), Some(b)) => Some(2.0 * a - b),
                    (a, _) => a,
                };
                let hit = s.bbox.clip_ray(&ray).and_then(|(t0, t1)| {
                    let t = solver.first_hit_near(&ray, t0, t1, near)?;
                    Some((t, t == t0))
                });
                *px = hit.map(|(t, face)| (t * d.length(), face));
                before = std::mem::replace(&mut last, hit.map(|(t, _)| t));
            }
        });
    out
}

/// The per-pixel values the GPU's exact mode reads: t for a hit, -1 for a miss, -(t + 2) for a box face.
pub fn encode(depths: &[Option<(f64, bool)>]) -> Vec<f32> {
    depths
        .iter()
        .map(|d| match d {
            None => -1.0,
            Some((t, false)) => *t as f32,
            Some((t, true)) => -(*t as f32) - 2.0,
        })
        .collect()
}
