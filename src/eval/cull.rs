//! Bounds of a fold's rows, for culling: where each row's entry may be `>= 0` (a union) or nonzero (a
//! sum), within the scene's box. A ray that misses a row's box skips the row ([`ir::fold::cullable`]
//! says which folds qualify, and why skipping is sound).

use super::interval::IntervalEval;
use crate::interval::Interval;
use crate::ir::fold::{cullable, Cull, CullOp};
use crate::ir::{Program, StmtKind};
use crate::scene::Aabb;
use glam::DVec3;
use rayon::prelude::*;

/// Levels of the octree over the box that bounds each row: a row's box is at most a cell of the
/// finest level, 2^-DEPTH of the box, larger than it must be on each side.
pub const DEPTH: u32 = 7;
/// The most cells a row may examine before it is given the whole box.
const CELLS: usize = 4096;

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

fn row_box(eval: &IntervalEval, c: &Cull, row: u32, within: &Aabb) -> Option<Aabb> {
    let mut cells = vec![(within.min, within.max, 0u32)];
    let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
    let mut examined = 0;
    while let Some((a, b, depth)) = cells.pop() {
        examined += 1;
        if examined > CELLS {
            return Some(*within);
        }
        if !matters(c.op, eval.fold_entry(c, row, a.to_array(), b.to_array())) {
            continue;
        }
        if depth == DEPTH {
            lo = lo.min(a);
            hi = hi.max(b);
            continue;
        }
        let m = (a + b) * 0.5;
        for k in 0..8u32 {
            let pick = |axis: usize| {
                if k >> axis & 1 == 0 {
                    (a[axis], m[axis])
                } else {
                    (m[axis], b[axis])
                }
            };
            let (x, y, z) = (pick(0), pick(1), pick(2));
            cells.push((
                DVec3::new(x.0, y.0, z.0),
                DVec3::new(x.1, y.1, z.1),
                depth + 1,
            ));
        }
    }
    (lo.x <= hi.x).then_some(Aabb { min: lo, max: hi })
}
