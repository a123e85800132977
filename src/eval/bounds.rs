//! Tight bounds of a model: the smallest box, within a given one, that holds every point where F may
//! be >= 0, found with the interval evaluator.
//!
//! One best-first octree search per face of the box. To find the largest x of the solid, cells are
//! taken in decreasing order of their largest x; a cell whose interval is entirely negative holds no
//! solid and is dropped, a cell that may hold some is split, down to a finest size. The first cell that
//! is entirely inside, or that may hold solid at the finest size, bounds the solid on that side: every
//! cell left has a smaller largest x. So the search only refines the cells near that face, a few
//! thousand interval evaluations for the whole box rather than an octree of the surface.
//!
//! Point samples bound the answer from below: F >= 0 at a point with a larger x than any found so far
//! (a coarse grid over the box, each face's best grid point climbed towards the face, then the middle of
//! each cell and of its far face as the search goes). Once the cell on top of the heap reaches no
//! further than that plus a tolerance, it is the answer: no finer search would move it by more. The
//! tolerance is 2% of the distance between the inside points furthest along the axis either way.
//! Without it the search refines the whole band of cells along the face where intervals stay
//! undecided (the top of a torus is a ring of them) and runs out of budget first. A cell's outer layer
//! beyond that tolerance is tested as one box before the cell is split: where it is empty, the cell is
//! trimmed to the rest, so a flat face is settled in a few evaluations instead of a layer of cubes.

use super::interval::IntervalEval;
use super::{Evaluator, Tape};
use crate::scene::Aabb;
use glam::DVec3;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The finest cell is this fraction of the starting box along each axis (2^-11).
const DEPTH: u32 = 11;
/// Interval evaluations a face may take before it settles for the cell it reached.
const BUDGET: usize = 20_000;
/// Point evaluations a face's climb may take.
const CLIMB: usize = 400;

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
/// `within`), or `None` where the interval evaluator finds no point that may be inside. `points` makes
/// a point evaluator of the same model (one per thread).
fn tight<'t>(
    eval: &IntervalEval,
    points: &(dyn Fn() -> Evaluator<'t> + Sync),
    within: &Aabb,
) -> Option<Aabb> {
    use rayon::prelude::*;
    // A coarse grid first; a finer one where it finds nothing inside (a thin model in hfp's big box),
    // since without inside points the faces get no tolerance and search down to the finest cells.
    let mut ev = points();
    let mut n = 16;
    let mut inside_points = grid(&mut ev, within, n);
    if inside_points.is_empty() {
        n = 32;
        inside_points = grid(&mut ev, within, n);
    }
    let cell = (within.max - within.min) / f64::from(n);
    // Per face (axis, sign): the furthest inside point that way, climbed from the best grid point,
    // and the tolerance of its axis.
    let mut faces = Vec::with_capacity(6);
    for axis in 0..3 {
        let finest = (within.max[axis] - within.min[axis]) / f64::from(1u32 << DEPTH);
        let mut reach = |sign: f64| {
            let best = inside_points
                .iter()
                .copied()
                .max_by(|a, b| (sign * a[axis]).total_cmp(&(sign * b[axis])))?;
            Some(sign * climb(&mut ev, within, best, axis, sign, cell, finest)[axis])
        };
        let (down, up) = (
            reach(-1.0).unwrap_or(f64::NEG_INFINITY),
            reach(1.0).unwrap_or(f64::NEG_INFINITY),
        );
        let tol = if (up + down).is_finite() {
            (0.02 * (up + down)).max(finest)
        } else {
            finest
        };
        faces.push((axis, -1.0, down, tol));
        faces.push((axis, 1.0, up, tol));
    }
    // The six searches are independent: one thread each, as many as there are cores.
    let reached: Vec<Option<f64>> = faces
        .par_iter()
        .map(|&(axis, sign, mut reached, tol)| {
            extent(eval, &mut points(), within, axis, sign, &mut reached, tol)
        })
        .collect();
    let mut lo = DVec3::ZERO;
    let mut hi = DVec3::ZERO;
    for (&(axis, sign, ..), r) in faces.iter().zip(reached) {
        if sign < 0.0 {
            lo[axis] = -r?;
        } else {
            hi[axis] = r?;
        }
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
    let options = super::EvalOptions::default();
    // Only where F may be >= 0 matters here: the rows of folds that can't reach a cell are skipped.
    let eval = IntervalEval::new(program, params, options.loop_cap)
        .culled(super::cull::row_boxes(program, params, within));
    let tape = Tape::new(program, &options);
    let points = || {
        let mut ev = Evaluator::new(&tape);
        ev.set_params(params);
        ev
    };
    tight(&eval, &points, within)
}

/// The default view of `program` in the box `b` (its bounds): [`Camera::fitting`] the points of a 33³
/// grid over the box where F >= 0, each widened by a quarter of a cell (the view keeps 4% more), so
/// that the model rather than its box fills the view (a round model in a tight box leaves its corners
/// empty). `Camera::framing(b)` where no grid point is inside.
pub fn framing(program: &crate::ir::Program, params: &[f64], b: &Aabb) -> crate::scene::Camera {
    let tape = Tape::new(program, &super::EvalOptions::default());
    let mut points = Evaluator::new(&tape);
    points.set_params(params);
    let n = 32;
    let cell = (b.max - b.min) / f64::from(n);
    let inside_points = grid(&mut points, b, n);
    if inside_points.is_empty() {
        return crate::scene::Camera::framing(b);
    }
    crate::scene::Camera::fitting(b, inside_points, 0.25 * cell.length(), 0.96)
}

/// The points of an (n + 1)³ grid over the box where F >= 0.
fn grid(points: &mut Evaluator, within: &Aabb, n: u32) -> Vec<DVec3> {
    let cell = (within.max - within.min) / f64::from(n);
    let mut out = Vec::new();
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let p = within.min + DVec3::new(f64::from(i), f64::from(j), f64::from(k)) * cell;
                if inside(points, p) {
                    out.push(p);
                }
            }
        }
    }
    out
}

/// From an inside point, steps towards the face (`sign` along `axis`), straight or sideways by as much,
/// while the step lands inside and in the box, halving the step when none does: an inside point near
/// the solid's furthest one that way, in a few hundred evaluations.
fn climb(
    points: &mut Evaluator,
    within: &Aabb,
    start: DVec3,
    axis: usize,
    sign: f64,
    cell: DVec3,
    finest: f64,
) -> DVec3 {
    let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut p = start;
    let mut h = 0.5;
    let mut spent = 0;
    while h * cell[axis] > finest && spent < CLIMB {
        let mut moved = false;
        for (da, db) in [(0.0, 0.0), (1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            let mut q = p;
            q[axis] += sign * h * cell[axis];
            q[a] += da * h * cell[a];
            q[b] += db * h * cell[b];
            let in_box = (0..3).all(|k| q[k] >= within.min[k] && q[k] <= within.max[k]);
            spent += 1;
            if in_box && inside(points, q) {
                p = q;
                moved = true;
                break;
            }
        }
        if !moved {
            h *= 0.5;
        }
    }
    p
}

fn inside(points: &mut Evaluator, p: DVec3) -> bool {
    let v = points.eval(&p.to_array());
    v.is_finite() && v >= 0.0
}

/// An upper bound of `sign·x[axis]` over the solid: the largest over the cells that may hold solid,
/// or the first within `tol` of `reached`, the largest `sign·x[axis]` of a point known to be inside
/// (which the search raises as it samples).
fn extent(
    eval: &IntervalEval,
    points: &mut Evaluator,
    within: &Aabb,
    axis: usize,
    sign: f64,
    reached: &mut f64,
    tol: f64,
) -> Option<f64> {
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
        if f.lo >= 0.0 || c.depth >= DEPTH || spent >= BUDGET || c.key <= *reached + tol {
            return Some(c.key);
        }
        // The middle of the cell, and of its far face.
        let mid = (c.min + c.max) * 0.5;
        let mut far = mid;
        far[axis] = if sign > 0.0 { c.max[axis] } else { c.min[axis] };
        for p in [far, mid] {
            if inside(points, p) {
                *reached = reached.max(sign * p[axis]);
                break;
            }
        }
        // The cell's outer layer, beyond what an inside point already reaches plus the tolerance, is
        // all that keeps the search going: where it is empty as a whole (below a flat floor), the
        // cell is trimmed to the rest in one evaluation, where cubes would tile the whole face.
        // `gap`: how far the cell reaches past that; `cut`: where along the axis the layer starts.
        let gap = c.key - (*reached + tol);
        let cut = if sign > 0.0 {
            c.max[axis] - gap
        } else {
            c.min[axis] + gap
        };
        if gap > 0.0 && gap < c.max[axis] - c.min[axis] {
            let (mut layer, mut rest) = ((c.min, c.max), (c.min, c.max));
            if sign > 0.0 {
                (layer.0[axis], rest.1[axis]) = (cut, cut);
            } else {
                (layer.1[axis], rest.0[axis]) = (cut, cut);
            }
            let f = eval.eval(layer.0.to_array(), layer.1.to_array());
            spent += 1;
            if f.hi < 0.0 || f.is_nan() {
                heap.push(Cell {
                    key: key(rest.0, rest.1),
                    min: rest.0,
                    max: rest.1,
                    depth: c.depth,
                });
                continue;
            }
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
                tables: Vec::new(),
                body: vec![Stmt {
                    kind: StmtKind::SetArray(ArrayRef::Local(0), c.to_vec()),
                    span: s,
                }],
                result: ExprId(1),
            }],
            root: ObjectId(0),
            attribute_alpha: None,
        }
    }

    #[test]
    fn a_sphere_is_bounded_by_its_box_within_the_padding() {
        let p = sphere([1.0, -2.0, 0.5], 1.5);
        let eval = IntervalEval::new(&p, &[], 1000);
        let tape = Tape::new(&p, &crate::eval::EvalOptions::default());
        let b = tight(&eval, &|| Evaluator::new(&tape), &Aabb::default()).unwrap();
        let want_min = DVec3::new(-0.5, -3.5, -1.0);
        let want_max = DVec3::new(2.5, -0.5, 2.0);
        for k in 0..3 {
            // Enclosing, and at most the 1% padding plus the 2% tolerance larger on each side.
            let slack = 3.0 * 0.03 + 2.0 * 20.0 / 2048.0;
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
        let tape = Tape::new(&far, &crate::eval::EvalOptions::default());
        let eval = IntervalEval::new(&far, &[], 1000);
        assert!(tight(&eval, &|| Evaluator::new(&tape), &Aabb::default()).is_none());
    }
}
