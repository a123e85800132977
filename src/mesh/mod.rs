//! Mesh export: a closed, manifold triangle mesh of the solid `F >= iso` cut by the box, by dual
//! contouring over an adaptive octree.
//!
//! The stages, each a plain function of the one before:
//! 1. **Octree** ([`build`]). The grid has `2^depth` cubic cells a side and overhangs the box by 1.5
//!    cells on each side, so that nothing outside the box is inside and the mesh closes there, as hfp
//!    caps its own. The function sampled is `G = min(F - iso, distance inside the box)`. A cell whose
//!    interval of G is all `>= 0` or all `< 0` holds no surface and is not split; memory and time go
//!    with the surface, not the volume. Where a fold's rows can't matter in a cell (the culling of
//!    [`crate::eval::cull`]), the cell's subtree evaluates a program without them, which keeps G's
//!    sign and its zero set, and so the mesh: a union of thousands of balls costs each cell the few
//!    near it.
//! 2. **Hermite data.** Each finest cell that the octree keeps evaluates its corners (a cell two a side
//!    evaluates its 27 points at once, without intervals); each edge of the grid whose ends differ in
//!    sign gets its crossing, by regula falsi, from the one cell that owns it, and G's gradient there
//!    by central differences.
//! 3. **Vertices** ([`contour`]). A cell gets one vertex per component of the surface inside it (the
//!    polygons of marching cubes with face-consistent rules, [`cube`]), placed by a QEF on its
//!    component's crossings, so that sharp edges and corners of CSG stay sharp, and clamped to the
//!    cell, so that no vertex leaves it.
//! 4. **Faces.** Every sign-changing edge gives the polygon of the four vertices around it, oriented
//!    outward, split into triangles.
//!
//! The mesh is the dual of a marching-cubes surface, which is closed and manifold; where two of its
//! polygons share two edges (a tunnel thinner than a cell), the dual would join two vertices twice,
//! and [`contour`] puts a vertex on each of the two joins instead.

pub mod check;
mod contour;
mod cube;
mod simplify;
pub mod write;

use crate::eval::cull::row_boxes;
use crate::eval::interval::IntervalEval;
use crate::eval::{EvalOptions, Evaluator, Tape};
use crate::ir::fold::{cullable, Cull};
use crate::ir::Program;
use crate::scene::Aabb;
use glam::DVec3;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The deepest octree: 4096 cells a side.
pub const MAX_DEPTH: u32 = 12;

/// The octree's depth where the user gives none (`hypercast mesh`, the IDE's export): 125 cells
/// along the box's longest side.
pub const DEFAULT_DEPTH: u32 = 7;

/// An edge's crossing is found within 2^-CROSSING_BITS of the edge...
const CROSSING_BITS: u32 = 20;
/// ...in at most this many evaluations (regula falsi takes 4 to 8 where F is smooth).
const CROSSING_STEPS: u32 = 30;

/// A subtree gets a program of its own only where the rows it keeps are at most this share of its
/// parent's: a new program costs a compile.
const SPECIALISE_SHARE: f64 = 0.75;

/// What to mesh.
#[derive(Clone, Debug)]
pub struct Options {
    /// The box the mesh is cut by.
    pub bbox: Aabb,
    /// The octree's depth: `2^depth` cells a side.
    pub depth: u32,
    /// hfp's iso value: the surface is `F = iso`.
    pub iso: f64,
    /// The root's `a` array.
    pub params: Vec<f64>,
}

/// The cubic grid of the octree's finest cells.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub bbox: Aabb,
    pub depth: u32,
    /// The corner of cell (0, 0, 0).
    pub origin: DVec3,
    /// A finest cell's side.
    pub cell: f64,
}

impl Grid {
    /// `2^depth` cells a side over the box's longest side, with 1.5 cells to spare on each side.
    pub fn new(bbox: Aabb, depth: u32) -> Grid {
        let n = f64::from(1u32 << depth);
        let side = (bbox.max - bbox.min).max_element();
        let cell = side / (n - 3.0);
        Grid {
            bbox,
            depth,
            origin: bbox.center() - DVec3::splat(0.5 * n * cell),
            cell,
        }
    }

    /// The shallowest grid whose cells are at most `cell` across, if one is within [`MAX_DEPTH`].
    pub fn with_cell(bbox: Aabb, cell: f64) -> Option<Grid> {
        let side = (bbox.max - bbox.min).max_element();
        (2..=MAX_DEPTH)
            .map(|d| Grid::new(bbox, d))
            .find(|g| g.cell <= cell * (1.0 + 1e-12) || side == 0.0)
    }

    fn n(&self) -> u32 {
        1 << self.depth
    }

    /// A grid point. Monotone in each coordinate, so a point of a cell's closed box is inside it as
    /// the interval evaluator sees it.
    pub fn point(&self, p: [u32; 3]) -> DVec3 {
        self.origin + DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])) * self.cell
    }

    fn cell_box(&self, p: [u32; 3], size: u32) -> (DVec3, DVec3) {
        (
            self.point(p),
            self.point([p[0] + size, p[1] + size, p[2] + size]),
        )
    }
}

/// A triangle mesh with outward (counter-clockwise) triangles.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub vertices: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    /// Per vertex, the model's `s[1..3]` there, when the model has attributes.
    pub colours: Option<Vec<[f32; 3]>>,
    /// The grid it was made on.
    pub grid: Option<Grid>,
    /// Pairs of triangles that still cross after [`build`] untangled them ([`check::crossing_pairs`]).
    pub crossings: usize,
}

/// Where a build is, for a progress bar: `done` of `total` units of work.
pub trait Progress: Sync {
    fn advance(&self, done: usize, total: usize);
}

impl<F: Fn(usize, usize) + Sync> Progress for F {
    fn advance(&self, done: usize, total: usize) {
        self(done, total)
    }
}

/// `G` at a point from F there: `F - iso`, cut by the box (negative outside it). NaN stays NaN, which
/// is outside.
fn cut(f: f64, iso: f64, b: &Aabb, p: DVec3) -> f64 {
    let v = f - iso;
    if v.is_nan() {
        return v;
    }
    v.min((p - b.min).min(b.max - p).min_element())
}

fn inside(g: f64) -> bool {
    g >= 0.0
}

/// A crossing of the surface on a grid edge, with G's gradient there.
#[derive(Clone, Copy, Debug)]
struct Hermite {
    p: DVec3,
    n: DVec3,
}

/// A finest cell that the surface may cross.
#[derive(Clone, Debug)]
struct Leaf {
    pos: [u32; 3],
    /// Bit `c`: corner `c` is inside.
    signs: u8,
    /// The first of its own edges' crossings in [`Part::edges`]: its edges from corner 0 along x, y
    /// and z that change sign, in that order.
    first_edge: u32,
    /// The program it was evaluated with.
    region: Arc<Region>,
}

impl Leaf {
    fn key(&self) -> u64 {
        key(self.pos)
    }

    /// The index of its own edge along `axis`, if that edge changes sign.
    fn edge(&self, axis: usize) -> Option<u32> {
        let changes = |a: usize| cube::inside(self.signs, 0) != cube::inside(self.signs, 1 << a);
        changes(axis).then(|| self.first_edge + (0..axis).filter(|&a| changes(a)).count() as u32)
    }
}

/// A cell's corner `c`, in grid points.
fn offset(cell: [u32; 3], c: usize) -> [u32; 3] {
    let o = cube::corner(c);
    [cell[0] + o[0], cell[1] + o[1], cell[2] + o[2]]
}

fn key(p: [u32; 3]) -> u64 {
    u64::from(p[0]) | u64::from(p[1]) << 21 | u64::from(p[2]) << 42
}

/// The leaf at a cell, in leaves sorted by [`Leaf::key`].
fn find(leaves: &[Leaf], p: [u32; 3]) -> Option<usize> {
    leaves.binary_search_by_key(&key(p), Leaf::key).ok()
}

/// One task's output.
#[derive(Default)]
struct Part {
    leaves: Vec<Leaf>,
    edges: Vec<Hermite>,
    /// Cells handed on to parallel tasks, with the program they run.
    tasks: Vec<([u32; 3], Arc<Region>)>,
}

/// The program a subtree evaluates: the model with the rows of its cullable folds that can't matter
/// there left out.
#[derive(Debug)]
struct Region {
    program: Program,
    tape: Tape,
    /// Per cullable fold (in [`cullable`]'s order), the rows kept, as indices into the model's table.
    rows: Vec<Vec<u32>>,
}

struct Ctx<'a> {
    grid: Grid,
    iso: f64,
    params: &'a [f64],
    /// The model with the tables of its cullable folds emptied, to clone regions from.
    template: Program,
    full: &'a Program,
    culls: Vec<Cull>,
    /// Per cullable fold, per row: where the row may matter.
    boxes: Vec<Vec<Option<Aabb>>>,
    options: EvalOptions,
}

impl<'a> Ctx<'a> {
    fn region(&self, rows: Vec<Vec<u32>>) -> Region {
        let mut program = self.template.clone();
        let root = program.root.0 as usize;
        for (c, keep) in self.culls.iter().zip(&rows) {
            let from = &self.full.objects[root].tables[c.table as usize];
            let to = &mut program.objects[root].tables[c.table as usize];
            let cols = from.cols as usize;
            to.data = keep
                .iter()
                .flat_map(|&r| from.data[r as usize * cols..(r as usize + 1) * cols].iter())
                .copied()
                .collect();
        }
        let tape = Tape::new(&program, &self.options);
        Region {
            program,
            tape,
            rows,
        }
    }

    /// A region for the box, if leaving out the rows that can't matter there pays.
    fn specialise(&self, r: &Region, lo: DVec3, hi: DVec3) -> Option<Region> {
        let before: usize = r.rows.iter().map(Vec::len).sum();
        if before == 0 {
            return None;
        }
        let meets = |b: &Option<Aabb>| {
            b.as_ref()
                .is_some_and(|b| b.min.cmple(hi).all() && b.max.cmpge(lo).all())
        };
        let rows: Vec<Vec<u32>> = r
            .rows
            .iter()
            .zip(&self.boxes)
            .map(|(keep, boxes)| {
                keep.iter()
                    .copied()
                    .filter(|&i| meets(&boxes[i as usize]))
                    .collect()
            })
            .collect();
        let after: usize = rows.iter().map(Vec::len).sum();
        (after as f64 <= SPECIALISE_SHARE * before as f64).then(|| self.region(rows))
    }

    /// G's interval over a cell says it holds no surface.
    fn empty(&self, ie: &IntervalEval, lo: DVec3, hi: DVec3) -> bool {
        let b = &self.grid.bbox;
        // The distance inside the box, over the cell.
        let d_lo = (lo - b.min).min(b.max - hi).min_element();
        let d_hi = (hi - b.min).min(b.max - lo).min_element();
        if d_hi < 0.0 {
            return true;
        }
        let f = ie.eval(lo.to_array(), hi.to_array());
        if f.lo.is_nan() || f.hi.is_nan() {
            return f.is_nan();
        }
        let (g_lo, g_hi) = ((f.lo - self.iso).min(d_lo), (f.hi - self.iso).min(d_hi));
        g_lo >= 0.0 || g_hi < 0.0
    }

    fn g(&self, ev: &mut Evaluator, p: DVec3) -> f64 {
        cut(ev.eval(&p.to_array()), self.iso, &self.grid.bbox, p)
    }

    /// The octree below a cell of `size` finest cells a side. Cells of `stop` are handed on as tasks.
    #[allow(clippy::too_many_arguments)]
    fn descend(
        &self,
        r: &Arc<Region>,
        ie: &IntervalEval,
        ev: &mut Evaluator,
        cell: [u32; 3],
        size: u32,
        stop: u32,
        out: &mut Part,
    ) {
        let (lo, hi) = self.grid.cell_box(cell, size);
        if let Some(r2) = self.specialise(r, lo, hi) {
            let r2 = Arc::new(r2);
            let ie2 = IntervalEval::new(&r2.program, self.params, self.options.loop_cap);
            let mut ev2 = Evaluator::new(&r2.tape);
            ev2.set_params(self.params);
            return self.descend(&r2, &ie2, &mut ev2, cell, size, stop, out);
        }
        if self.empty(ie, lo, hi) {
            return;
        }
        if size == stop {
            out.tasks.push((cell, r.clone()));
        } else if size == 1 {
            self.leaf(r, ev, cell, out);
        } else if size == 2 {
            self.block(r, ev, cell, out);
        } else {
            let h = size / 2;
            for c in 0..8 {
                let o = cube::corner(c);
                let child = [cell[0] + o[0] * h, cell[1] + o[1] * h, cell[2] + o[2] * h];
                self.descend(r, ie, ev, child, h, stop, out);
            }
        }
    }

    fn leaf(&self, r: &Arc<Region>, ev: &mut Evaluator, cell: [u32; 3], out: &mut Part) {
        let values = std::array::from_fn(|c| self.g(ev, self.grid.point(offset(cell, c))));
        self.leaf_from(r, ev, cell, &values, out);
    }

    /// The eight finest cells of a cell two a side, from its 27 grid points: at this size an
    /// interval evaluation per cell costs more than the points it would spare.
    fn block(&self, r: &Arc<Region>, ev: &mut Evaluator, cell: [u32; 3], out: &mut Part) {
        let mut v = [0.0f64; 27];
        for (k, value) in v.iter_mut().enumerate() {
            let p = [k % 3, k / 3 % 3, k / 9].map(|o| o as u32);
            *value = self.g(
                ev,
                self.grid
                    .point([cell[0] + p[0], cell[1] + p[1], cell[2] + p[2]]),
            );
        }
        for child in 0..8 {
            let o = cube::corner(child);
            let values = std::array::from_fn(|c| {
                let q = cube::corner(c);
                v[(o[0] + q[0] + 3 * (o[1] + q[1]) + 9 * (o[2] + q[2])) as usize]
            });
            self.leaf_from(r, ev, offset(cell, child), &values, out);
        }
    }

    fn leaf_from(
        &self,
        r: &Arc<Region>,
        ev: &mut Evaluator,
        cell: [u32; 3],
        values: &[f64; 8],
        out: &mut Part,
    ) {
        let signs = (0..8)
            .filter(|&c| inside(values[c]))
            .fold(0u8, |s, c| s | 1 << c);
        if signs == 0 || signs == 255 {
            return;
        }
        let first_edge = self.own_edges(ev, cell, signs, Some(values), &mut out.edges);
        out.leaves.push(Leaf {
            pos: cell,
            signs,
            first_edge,
            region: r.clone(),
        });
    }

    /// The crossings of a cell's own edges (from corner 0 along x, y, z) that change sign under
    /// `signs`, appended to `edges`; the index of the first. `values` are G at its corners, where
    /// they are known.
    fn own_edges(
        &self,
        ev: &mut Evaluator,
        cell: [u32; 3],
        signs: u8,
        values: Option<&[f64; 8]>,
        edges: &mut Vec<Hermite>,
    ) -> u32 {
        let first = edges.len() as u32;
        let a = self.grid.point(cell);
        let a_in = cube::inside(signs, 0);
        let value = |ev: &mut Evaluator, c: usize, p: DVec3| match values {
            Some(v) => v[c],
            None => self.g(ev, p),
        };
        let fa = value(ev, 0, a);
        for axis in (0..3).filter(|&axis| cube::inside(signs, 1 << axis) != a_in) {
            let b = self.grid.point(offset(cell, 1 << axis));
            let fb = value(ev, 1 << axis, b);
            let p = self.crossing(ev, a, b, fa, fb, a_in);
            let n = self.gradient(ev, p);
            edges.push(Hermite { p, n });
        }
        first
    }

    /// Where G crosses 0 between `a` (inside if `a_in`) and `b` (the other side), whose values are
    /// `fa` and `fb`: regula falsi with the Illinois rule, within 2^-20 of the edge. Where the values
    /// disagree with the sides asked for (a grid point whose sign another program rounded the other
    /// way, [`Ctx::agree`]), G is within rounding of 0 at that end, and the crossing is there.
    fn crossing(
        &self,
        ev: &mut Evaluator,
        a: DVec3,
        b: DVec3,
        fa: f64,
        fb: f64,
        a_in: bool,
    ) -> DVec3 {
        if inside(fa) != a_in {
            return a;
        }
        if inside(fb) == a_in {
            return b;
        }
        let (mut t0, mut f0, mut t1, mut f1) = (0.0f64, fa, 1.0f64, fb);
        let mut kept = 0i8;
        for _ in 0..CROSSING_STEPS {
            let w = t1 - t0;
            if w <= 1.0 / f64::from(1u32 << CROSSING_BITS) {
                break;
            }
            // The secant's point, kept a hundredth of the bracket from its ends; the midpoint where
            // the values can't be interpolated (infinite, NaN).
            let secant = t0 + w * f0 / (f0 - f1);
            let t = if secant.is_finite() {
                secant.clamp(t0 + 0.01 * w, t1 - 0.01 * w)
            } else {
                t0 + 0.5 * w
            };
            let f = self.g(ev, a.lerp(b, t));
            if f == 0.0 {
                return a.lerp(b, t);
            }
            if inside(f) == a_in {
                (t0, f0) = (t, f);
                // The same end moved twice: halve the other's weight (Illinois), so that the
                // bracket closes from both sides.
                if kept == -1 {
                    f1 *= 0.5;
                }
                kept = -1;
            } else {
                (t1, f1) = (t, f);
                if kept == 1 {
                    f0 *= 0.5;
                }
                kept = 1;
            }
        }
        let secant = t0 + (t1 - t0) * f0 / (f0 - f1);
        let t = if secant.is_finite() && (t0..=t1).contains(&secant) {
            secant
        } else {
            0.5 * (t0 + t1)
        };
        a.lerp(b, t)
    }

    /// G's gradient by central differences, a thousandth of a cell apart; zero where it is not
    /// finite.
    fn gradient(&self, ev: &mut Evaluator, p: DVec3) -> DVec3 {
        let h = 1e-3 * self.grid.cell;
        let mut n = DVec3::ZERO;
        for axis in 0..3 {
            let mut d = DVec3::ZERO;
            d[axis] = h;
            n[axis] = self.g(ev, p + d) - self.g(ev, p - d);
        }
        let n = n.normalize_or_zero();
        if n.is_finite() {
            n
        } else {
            DVec3::ZERO
        }
    }
}

impl Ctx<'_> {
    /// Gives every grid point one sign for all the leaves it is a corner of. Leaves of different
    /// regions run different programs, which agree on G's sign except within rounding of 0 (an
    /// R-function union's value at a point changes in its last bits with the rows it runs): a point
    /// is inside if any of its leaves found it inside. A leaf whose own edges change because of that
    /// finds their crossings again. Returns the inside points' keys, sorted.
    fn agree(&self, leaves: &mut Vec<Leaf>, edges: &mut Vec<Hermite>) -> Vec<u64> {
        let mut ins: Vec<u64> = leaves
            .par_iter()
            .flat_map_iter(|l| {
                (0..8)
                    .filter(|&c| cube::inside(l.signs, c))
                    .map(|c| key(offset(l.pos, c)))
            })
            .collect();
        ins.par_sort_unstable();
        ins.dedup();
        let changed: Vec<(usize, u8)> = leaves
            .par_iter()
            .enumerate()
            .filter_map(|(i, l)| {
                let signs = (0..8)
                    .filter(|&c| ins.binary_search(&key(offset(l.pos, c))).is_ok())
                    .fold(0u8, |s, c| s | 1 << c);
                (signs != l.signs).then_some((i, signs))
            })
            .collect();
        for (i, signs) in changed {
            let l = &mut leaves[i];
            let own = |s: u8| (0..3).map(move |a| cube::inside(s, 0) != cube::inside(s, 1 << a));
            if !own(signs).eq(own(l.signs)) {
                let mut ev = Evaluator::new(&l.region.tape);
                ev.set_params(self.params);
                l.first_edge = self.own_edges(&mut ev, l.pos, signs, None, edges);
            }
            l.signs = signs;
        }
        leaves.retain(|l| l.signs != 0 && l.signs != 255);
        ins
    }

    /// Adds the cells that a sign-changing edge of a leaf needs and the octree left out: a cell that
    /// its interval proved empty under its own program, beside a point whose sign another program
    /// rounded the other way. Their new corners and crossings come from the whole model, and the
    /// cells they need in turn are added until none is missing, so that every sign-changing edge has
    /// its four cells and the mesh is closed.
    fn close(
        &self,
        top: &Arc<Region>,
        leaves: &mut Vec<Leaf>,
        edges: &mut Vec<Hermite>,
        inside_points: &[u64],
    ) {
        let n = self.grid.n();
        let mut ins: Vec<u64> = inside_points.to_vec();
        let mut check: Vec<[u32; 3]> = leaves.iter().map(|l| l.pos).collect();
        let mut ev = Evaluator::new(&top.tape);
        ev.set_params(self.params);
        while !check.is_empty() {
            let here = |p: [u32; 3]| find(leaves, p).is_some();
            let mut missing: Vec<[u32; 3]> = check
                .par_iter()
                .flat_map_iter(|&pos| {
                    let l = &leaves[find(leaves, pos).expect("a leaf")];
                    let mut out = Vec::new();
                    for e in 0..12 {
                        let (a, b) = cube::edge_corners(e);
                        if cube::inside(l.signs, a) == cube::inside(l.signs, b) {
                            continue;
                        }
                        let axis = e / 4;
                        let p = offset(l.pos, a);
                        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                        for (du, dv) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                            let mut c = p;
                            let (Some(cu), Some(cv)) = (p[u].checked_sub(du), p[v].checked_sub(dv))
                            else {
                                continue;
                            };
                            c[u] = cu;
                            c[v] = cv;
                            if c.iter().all(|&x| x < n) && !here(c) {
                                out.push(c);
                            }
                        }
                    }
                    out
                })
                .collect();
            missing.sort_unstable_by_key(|&p| key(p));
            missing.dedup();
            // A new cell's corners keep the sign they have where a leaf has them; the rest are the
            // whole model's.
            let is_corner = |q: [u32; 3]| {
                (0..8).any(|c| {
                    let o = cube::corner(c);
                    match (
                        q[0].checked_sub(o[0]),
                        q[1].checked_sub(o[1]),
                        q[2].checked_sub(o[2]),
                    ) {
                        (Some(x), Some(y), Some(z)) => here([x, y, z]),
                        _ => false,
                    }
                })
            };
            let mut added = Vec::new();
            let mut new_inside = Vec::new();
            for &cell in &missing {
                let mut signs = 0u8;
                for c in 0..8 {
                    let q = offset(cell, c);
                    let inside_q = if ins.binary_search(&key(q)).is_ok() {
                        true
                    } else if is_corner(q) || new_inside.contains(&key(q)) {
                        false
                    } else {
                        let g = self.g(&mut ev, self.grid.point(q));
                        if inside(g) {
                            new_inside.push(key(q));
                        }
                        inside(g)
                    };
                    if inside_q {
                        signs |= 1 << c;
                    }
                }
                let first_edge = self.own_edges(&mut ev, cell, signs, None, edges);
                added.push(Leaf {
                    pos: cell,
                    signs,
                    first_edge,
                    region: top.clone(),
                });
            }
            ins.extend(new_inside);
            ins.sort_unstable();
            ins.dedup();
            check = added.iter().map(|l| l.pos).collect();
            leaves.extend(added);
            leaves.sort_unstable_by_key(Leaf::key);
        }
    }
}

/// The box a mesh is cut by where the user gives none: the model's `-- @bbox` (`directive`), else
/// its bounds ([`crate::eval::bounds`]) with 2% to spare, so that the cut doesn't flatten what
/// touches them, else hfp's [-10,10]³.
pub fn default_box(program: &Program, params: &[f64], directive: Option<Aabb>) -> Aabb {
    directive
        .or_else(|| {
            crate::eval::bounds::of(program, params, &Aabb::default()).map(|b| {
                let pad = 0.02 * (b.max - b.min).max_element();
                Aabb {
                    min: b.min - pad,
                    max: b.max + pad,
                }
            })
        })
        .unwrap_or_default()
}

/// Meshes the program's root object. `progress` hears of the octree's tasks as they finish.
pub fn build(program: &Program, o: &Options, progress: &dyn Progress) -> Mesh {
    let grid = Grid::new(o.bbox, o.depth.clamp(2, MAX_DEPTH));
    let root = program.root();
    let culls = cullable(root);
    let boxes = if culls.is_empty() {
        Vec::new()
    } else {
        row_boxes(program, &o.params, &o.bbox)
    };
    let mut template = program.clone();
    let ri = program.root.0 as usize;
    for c in &culls {
        template.objects[ri].tables[c.table as usize].data.clear();
    }
    let ctx = Ctx {
        grid,
        iso: o.iso,
        params: &o.params,
        template,
        full: program,
        culls,
        boxes,
        options: EvalOptions::default(),
    };
    let all_rows = ctx
        .culls
        .iter()
        .map(|c| (0..root.tables[c.table as usize].rows()).collect())
        .collect();
    let top = Arc::new(ctx.region(all_rows));

    // The top of the tree on this thread, down to cells of an eighth of the grid, which are the
    // parallel tasks.
    let n = grid.n();
    let stop = (n / 8).max(1);
    let mut head = Part::default();
    {
        let ie = IntervalEval::new(&top.program, &o.params, ctx.options.loop_cap);
        let mut ev = Evaluator::new(&top.tape);
        ev.set_params(&o.params);
        ctx.descend(&top, &ie, &mut ev, [0; 3], n, stop, &mut head);
    }
    let total = head.tasks.len();
    let done = AtomicUsize::new(0);
    progress.advance(0, total);
    let parts: Vec<Part> = std::mem::take(&mut head.tasks)
        .into_par_iter()
        .map(|(cell, r)| {
            let ie = IntervalEval::new(&r.program, &o.params, ctx.options.loop_cap);
            let mut ev = Evaluator::new(&r.tape);
            ev.set_params(&o.params);
            let mut part = Part::default();
            ctx.descend(&r, &ie, &mut ev, cell, stop, 0, &mut part);
            progress.advance(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            part
        })
        .collect();

    // One list of leaves, sorted by position so that neighbours are found by search.
    let mut leaves = Vec::new();
    let mut edges = Vec::new();
    for p in std::iter::once(head).chain(parts) {
        let base = edges.len() as u32;
        leaves.extend(p.leaves.into_iter().map(|mut l| {
            l.first_edge += base;
            l
        }));
        edges.extend(p.edges);
    }
    leaves.par_sort_unstable_by_key(Leaf::key);
    let inside_points = ctx.agree(&mut leaves, &mut edges);
    ctx.close(&top, &mut leaves, &mut edges, &inside_points);
    let (mut mesh, mut means, origins) = contour::contour(&grid, &leaves, &edges);
    drop(leaves);
    simplify::merge(&mut mesh, &mut means, &origins, &grid);
    untangle(&mut mesh, &means);
    mesh.grid = Some(grid);
    if root.s_dim >= 3 {
        mesh.colours = Some(colours(program, &o.params, &mesh.vertices));
    }
    mesh
}

/// Rounds of [`untangle`] before it gives up and reports the crossings left.
const UNTANGLE_ROUNDS: usize = 4;

/// Where triangles cross, their vertices move from the QEF's point to their crossings' mean, the
/// round after with their neighbours too. A QEF point can fold the surface through itself where
/// features are closer than a cell (thin walls, the cusps of a gyroid); the mean is inside the
/// crossings' hull and seldom does, and the vertices that don't cross keep their sharp corners.
fn untangle(m: &mut Mesh, means: &[DVec3]) {
    for round in 0..=UNTANGLE_ROUNDS {
        let pairs = check::crossing_pairs(m);
        m.crossings = pairs.len();
        if pairs.is_empty() || round == UNTANGLE_ROUNDS {
            return;
        }
        let mut moved = vec![false; m.vertices.len()];
        for (a, b) in pairs {
            for t in [a, b] {
                for v in m.triangles[t as usize] {
                    moved[v as usize] = true;
                }
            }
        }
        if round > 0 {
            let first = moved.clone();
            for t in &m.triangles {
                if t.iter().any(|&v| first[v as usize]) {
                    for &v in t {
                        moved[v as usize] = true;
                    }
                }
            }
        }
        for (v, _) in moved.iter().enumerate().filter(|(_, &m)| m) {
            m.vertices[v] = means[v];
        }
    }
}

/// The model's `s[1..3]` at each vertex, clamped to [0, 1] (NaN as 0).
fn colours(program: &Program, params: &[f64], vertices: &[DVec3]) -> Vec<[f32; 3]> {
    let tape = Tape::new(program, &EvalOptions::default());
    vertices
        .par_iter()
        .map_init(
            || {
                let mut ev = Evaluator::new(&tape);
                ev.set_params(params);
                ev
            },
            |ev, v| {
                ev.eval(&v.to_array());
                let s = ev.attributes();
                [0, 1, 2].map(|i| {
                    let c = s.get(i).copied().unwrap_or(0.0);
                    if c.is_nan() {
                        0.0
                    } else {
                        c.clamp(0.0, 1.0) as f32
                    }
                })
            },
        )
        .collect()
}
