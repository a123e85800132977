//! Bounds of a fold's rows, for culling: where each row's entry may be `>= 0` (a union) or nonzero (a
//! sum), within the scene's box. A ray that misses a row's box skips the row ([`ir::fold::cullable`]
//! says which folds qualify, and why skipping is sound).

use super::interval::IntervalEval;
use crate::interval::Interval;
use crate::ir::fold::{cullable, Cull, CullOp};
use crate::ir::{Program, StmtKind};
use crate::scene::Aabb;
use rayon::prelude::*;

/// Bisection steps per face of a row's box: each face is within 2^-STEPS of the box's side of the
/// tightest the interval evaluator can prove.
pub const STEPS: u32 = 14;
/// Rounds over the six faces: a face moved in makes the others' slabs thinner, so their bounds
/// tighter.
const ROUNDS: usize = 2;

/// Per cullable fold of the root, in body order, per row: the box where the row may matter, or `None`
/// where it matters nowhere in `within`.
pub fn row_boxes(program: &Program, params: &[f64], within: &Aabb) -> Vec<Vec<Option<Aabb>>> {
    let eval = IntervalEval::new(program, params, 0);
    let root = program.root();
    cullable(root)
        .iter()
        .map(|c| {
            let rows = match &root.body[c.stmt].kind {
                StmtKind::Fold(t, _) => root.tables[*t as usize].rows(),
                _ => 0,
            };
            (0..rows)
                .into_par_iter()
                .map(|r| row_box(&eval, c, r, within))
                .collect()
        })
        .collect()
}

fn matters(op: CullOp, v: Interval) -> bool {
    // NaN (or maybe NaN) always matters: skipping it would change what the fold computes.
    if v.is_nan() || v.lo.is_nan() || v.hi.is_nan() {
        return true;
    }
    match op {
        CullOp::Positive => v.hi >= 0.0,
        CullOp::NonZero => !(v.lo == 0.0 && v.hi == 0.0),
    }
}

/// The box where a row may matter: the scene's box with each face moved in as far as the slab it
/// sweeps is proven not to matter, by bisection. A slab is as wide as the rest of the box, which is
/// what makes this tight: over a slab that spans a sphere's centre in y and z, the interval of
/// `r² - (x-cx)² - (y-cy)² - (z-cz)²` has the exact bound in x. About 170 interval evaluations a row.
fn row_box(eval: &IntervalEval, c: &Cull, row: u32, within: &Aabb) -> Option<Aabb> {
    within.shrunk(ROUNDS, STEPS, |a, b| {
        matters(c.op, eval.fold_entry(c, row, a.to_array(), b.to_array()))
    })
}
