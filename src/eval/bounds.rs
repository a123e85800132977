//! Tight bounds of a model: the smallest box, within a given one, that holds every point where F may
//! be >= 0, found with the interval evaluator.
//!
//! One best-first octree search per face of the box. To find the largest x of the solid, cells are
//! taken in decreasing order of their largest x; a cell whose interval is entirely negative holds no
//! solid and is dropped, a cell that may hold some is split, down to a finest size. The first cell that
//! is entirely inside, or that may hold solid at the finest size, bounds the solid on that side: every
//! cell left has a smaller largest x. So the search only refines the cells near that face, a few
//! thousand interval evaluations for the whole box rather than an octree of the surface.

use super::interval::IntervalEval;
use crate::scene::Aabb;
use glam::DVec3;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The finest cell is this fraction of the starting box along each axis (2^-11).
const DEPTH: u32 = 11;
/// Interval evaluations a face may take before it settles for the cell it reached.
const BUDGET: usize = 100_000;

/// A cell, ordered by how far its face reaches in the searched direction.
struct Cell {
    key: f64,
    min: DVec3,
    max: DVec3,
    depth: u32,
}

impl PartialEq for Cell {
    fn eq(&self, o: &Cell) -> bool {
        self.key.total_cmp(&o.key) == Ordering::Equal
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Cell) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    fn cmp(&self, o: &Cell) -> Ordering {
        self.key.total_cmp(&o.key)
    }
}

/// The bounds of the solid within `within`, padded by 1% of their size on each side (and never past
/// `within`), or `None` where the interval evaluator finds no point that may be inside.
pub fn tight(eval: &IntervalEval, within: &Aabb) -> Option<Aabb> {
    let mut lo = DVec3::ZERO;
    let mut hi = DVec3::ZERO;
    for axis in 0..3 {
        lo[axis] = -extent(eval, within, axis, -1.0)?;
        hi[axis] = extent(eval, within, axis, 1.0)?;
    }
    let pad = (hi - lo).max(DVec3::splat(within.diagonal() * 1e-6)) * 0.01;
    Some(Aabb {
        min: (lo - pad).max(within.min),
        max: (hi + pad).min(within.max),
    })
}

/// The bounds of `program` with the `a` values `params` within `within` (what `check --bounds` reports:
/// within the model's `-- @bbox`, else hfp's [-10,10]³).
pub fn of(program: &crate::ir::Program, params: &[f64], within: &Aabb) -> Option<Aabb> {
    let eval = IntervalEval::new(program, params, super::EvalOptions::default().loop_cap);
    tight(&eval, within)
}

/// The largest `sign·x[axis]` over the cells that may hold solid.
fn extent(eval: &IntervalEval, within: &Aabb, axis: usize, sign: f64) -> Option<f64> {
    let key = |min: DVec3, max: DVec3| if sign > 0.0 { max[axis] } else { -min[axis] };
    let mut heap = BinaryHeap::new();
    heap.push(Cell {
        key: key(within.min, within.max),
        min: within.min,
        max: within.max,
        depth: 0,
    });
    let mut spent = 0;
    while let Some(c) = heap.pop() {
        let f = eval.eval(c.min.to_array(), c.max.to_array());
        spent += 1;
        // Entirely outside, or NaN for certain (which renders as outside).
        if f.hi < 0.0 || f.is_nan() {
            continue;
        }
        if f.lo >= 0.0 || c.depth >= DEPTH || spent >= BUDGET {
            return Some(c.key);
        }
        let mid = (c.min + c.max) * 0.5;
        for k in 0..8 {
            let pick = |bit: usize, axis: usize| {
                if k & bit == 0 {
                    (c.min[axis], mid[axis])
                } else {
                    (mid[axis], c.max[axis])
                }
            };
            let (x, y, z) = (pick(1, 0), pick(2, 1), pick(4, 2));
            let (min, max) = (DVec3::new(x.0, y.0, z.0), DVec3::new(x.1, y.1, z.1));
            heap.push(Cell {
                key: key(min, max),
                min,
                max,
                depth: c.depth + 1,
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtins::Func;
    use crate::ir::{
        Arg, ArrayRef, Expr, ExprId, LocalArray, Object, ObjectId, Program, Stmt, StmtKind,
    };
    use crate::span::Span;

    /// `hfSphere(x, c, r)` with the centre in a local array, as sema would lower it.
    fn sphere(c: [f64; 3], r: f64) -> Program {
        let s = Span::default();
        let exprs = vec![
            Expr::Const(r),
            Expr::Call(
                Func::Sphere,
                vec![
                    Arg::Array(ArrayRef::X),
                    Arg::Array(ArrayRef::Local(0)),
                    Arg::Real(ExprId(0)),
                ],
            ),
        ];
        Program {
            objects: vec![Object {
                name: "m".into(),
                span: s,
                x_dim: 3,
                a_dim: 1,
                s_dim: 1,
                arrays: vec![LocalArray {
                    name: "c".into(),
                    len: 3,
                    span: s,
                }],
                scalars: Vec::new(),
                expr_spans: vec![s; exprs.len()],
                exprs,
                body: vec![Stmt {
                    kind: StmtKind::SetArray(ArrayRef::Local(0), c.to_vec()),
                    span: s,
                }],
                result: ExprId(1),
            }],
            root: ObjectId(0),
        }
    }

    #[test]
    fn a_sphere_is_bounded_by_its_box_within_the_padding() {
        let p = sphere([1.0, -2.0, 0.5], 1.5);
        let eval = IntervalEval::new(&p, &[], 1000);
        let b = tight(&eval, &Aabb::default()).unwrap();
        let want_min = DVec3::new(-0.5, -3.5, -1.0);
        let want_max = DVec3::new(2.5, -0.5, 2.0);
        for k in 0..3 {
            // Enclosing, and at most the 1% padding plus two finest cells larger on each side (the
            // interval over a cell that only touches the sphere may still reach 0).
            let slack = 3.0 * 0.01 + 2.0 * 20.0 / 2048.0;
            assert!(
                b.min[k] <= want_min[k] && b.min[k] >= want_min[k] - slack,
                "{b:?}"
            );
            assert!(
                b.max[k] >= want_max[k] && b.max[k] <= want_max[k] + slack,
                "{b:?}"
            );
        }
        // Nothing inside the box: no bounds.
        let far = sphere([50.0, 0.0, 0.0], 1.0);
        assert!(tight(&IntervalEval::new(&far, &[], 1000), &Aabb::default()).is_none());
    }
}
