//! Exact first hits: per ray, each leaf's polynomial restricted to the ray, its real roots in the clipped
//! interval, the inside intervals, combined by the set operations.

use super::analysis::{Csg, SoftLeaf};
use super::poly::{
    below, by_degree, each_root, horner, horner_with_derivative, negative_before, newton_root,
    reach, reparametrized, roots_in, Few, Flat, Interpolator, Poly, Reach, MAX_COEFFICIENTS,
};
use crate::scene::{Aabb, Ray};
use glam::DVec3;
use rayon::prelude::*;
use smallvec::{smallvec, SmallVec};

/// Closed intervals, sorted and disjoint: a few on the stack, since every leaf and set operation makes
/// some for every ray, and malloc and free took a fifth of a CSG model's roots.
type Spans = SmallVec<[(f64, f64); 4]>;

/// Spans in any order, sorted and merged where they meet.
fn merged(mut all: Spans) -> Spans {
    all.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out = Spans::new();
    for (s, e) in all {
        match out.last_mut() {
            Some(last) if s <= last.1 => last.1 = last.1.max(e),
            _ => out.push((s, e)),
        }
    }
    out
}

fn intersection(a: &Spans, b: &Spans) -> Spans {
    let mut out = Spans::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let s = a[i].0.max(b[j].0);
        let e = a[i].1.min(b[j].1);
        if s <= e {
            out.push((s, e));
        }
        if a[i].1 < b[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
    out
}

/// The closure of the complement within [t0, t1]: `-F >= 0` includes the boundary `F = 0`.
fn complement(a: &Spans, t0: f64, t1: f64) -> Spans {
    let mut out = Spans::new();
    let mut start = t0;
    for &(s, e) in a {
        if s > start {
            out.push((start, s));
        }
        start = e;
    }
    if start < t1 || a.is_empty() {
        out.push((start, t1));
    }
    out
}

/// A leaf ready for rays: its polynomial and degree.
#[derive(Clone, Debug)]
struct Leaf {
    /// Kept for packing the model for the GPU.
    poly: Poly,
    flat: Flat,
    degree: usize,
    interp: Interpolator,
    /// Where it may be inside, once [`Solver::culled`] has bounded it: a ray that misses this box
    /// has no inside span of the leaf, without solving it.
    reach: Reach,
    /// Its Taylor form at the eye, once [`Solver::culled`] was given one where that pays and is well
    /// conditioned: what restricts it to a ray from there.
    along: Option<Along>,
}

/// A leaf about one point o: P(o + q) as the sum of `coef · q^e`. Along a ray from o, P(o + t d) is the
/// polynomial in t whose t^k coefficient sums the terms of degree k, with q^e read at d: one
/// multiply-add a term instead of [`Interpolator`]'s `degree + 1` evaluations of the leaf. Rays of a
/// perspective camera share the eye, so this is made once a frame. Planes and quadrics get one too: with
/// the coefficients dense and compiled per degree it is faster than interpolating from their values
/// (the cup's roots 22.5 → 20.5 ms at 256²), where the sparse loop it replaced was 5–10% slower.
#[derive(Clone, Debug)]
struct Along {
    origin: DVec3,
    /// The leaf's value at the origin, as [`Flat::eval`] gives it: the scale of its touch tolerance.
    at_origin: f64,
    degree: usize,
    /// Every coefficient of degree at most `degree`, absent ones 0, in the order [`Along::coefficients`]
    /// reads them: by degree k, then the power of x, then of y (z's is what is left). Dense, so that
    /// the exponents follow from the loops and need not be read with each term, and each power of x
    /// sums its own terms (the sums of one degree then run side by side, not one after another).
    dense: Vec<f64>,
}

/// The worst growth of rounding, against evaluating the leaf at its own points, that [`Along`] may
/// bring: its terms grow like the eye's distance to the leaf's box over the box's size, to the power of
/// the degree, and cancel near the surface. Below this its roots are within about 1e6·ε of the leaf's,
/// far below an f32 depth, and only rays that graze a surface within about that of tangency could be
/// bracketed differently; past it (a far eye, a high degree) the leaf is interpolated along each ray.
const ALONG_GROWTH: f64 = 1e6;

impl Along {
    /// `p` about `eye`, where it is not constant and the growth above stays under [`ALONG_GROWTH`]
    /// over the box `reach`.
    fn new(p: &Poly, eye: DVec3, reach: &Aabb) -> Option<Along> {
        let size = 0.5 * (reach.max - reach.min).length();
        let far = (0..8)
            .map(|k| {
                let corner = DVec3::new(
                    if k & 1 == 0 { reach.min.x } else { reach.max.x },
                    if k & 2 == 0 { reach.min.y } else { reach.max.y },
                    if k & 4 == 0 { reach.min.z } else { reach.max.z },
                );
                (corner - eye).length()
            })
            .fold(0.0, f64::max);
        let degree = p.degree() as usize;
        let growth = (far / size).max(1.0).powi(degree as i32);
        (degree >= 1 && size > 0.0 && growth <= ALONG_GROWTH).then(|| {
            let terms: std::collections::HashMap<[u8; 3], f64> = p.shifted(eye).terms().collect();
            let mut dense = Vec::new();
            for k in 0..=degree {
                for a in 0..=k {
                    for b in 0..=k - a {
                        let e = [a as u8, b as u8, (k - a - b) as u8];
                        dense.push(terms.get(&e).copied().unwrap_or(0.0));
                    }
                }
            }
            Along {
                origin: eye,
                at_origin: Flat::new(p).eval(eye),
                degree,
                dense,
            }
        })
    }

    /// The coefficients of s^k of P(o + (tm + s·hw) d), for a ray from the origin o.
    fn restrict(&self, degree: usize, d: DVec3, tm: f64, hw: f64) -> [f64; MAX_COEFFICIENTS] {
        reparametrized(&self.coefficients(d)[..=degree], tm, hw)
    }

    /// The coefficients of t^k of P(o + t d), for a ray from the origin o.
    fn coefficients(&self, d: DVec3) -> [f64; MAX_COEFFICIENTS] {
        by_degree!(self.degree, coefficients_of(self, d))
    }
}

/// [`Along::coefficients`] for a leaf of degree `N` ([`by_degree`]).
fn coefficients_of<const N: usize>(along: &Along, d: DVec3) -> [f64; MAX_COEFFICIENTS] {
    let mut pw = [[1.0f64; MAX_COEFFICIENTS]; 3];
    for axis in 0..3 {
        for k in 1..=N {
            pw[axis][k] = pw[axis][k - 1] * d[axis];
        }
    }
    let [px, py, pz] = &pw;
    let dense = &along.dense[..(N + 1) * (N + 2) * (N + 3) / 6];
    let mut c = [0.0; MAX_COEFFICIENTS];
    let mut i = 0;
    for (k, ck) in c.iter_mut().enumerate().take(N + 1) {
        for (a, xa) in px.iter().enumerate().take(k + 1) {
            let mut sum = 0.0;
            for b in 0..=k - a {
                sum += dense[i] * py[b] * pz[k - a - b];
                i += 1;
            }
            *ck += xa * sum;
        }
    }
    c
}

/// A soft object compiled for rays.
#[derive(Clone, Debug)]
struct Soft {
    terms: Vec<(Flat, f64)>,
    /// Each term's squared distance, for its Taylor form.
    squared: Vec<Poly>,
    threshold: f64,
    /// Each term's squared distance about the eye, once [`Solver::culled`] was given one where every
    /// term's is well conditioned: then a ray's pieces are composed from them ([`soft_inside`]).
    along: Option<Vec<Along>>,
}

/// Wyvill's kernel `k(u) = 1 - 22u/9 + 17u²/9 - 4u³/9`, by its coefficients; it vanishes at u = 1, so a
/// soft object's sum is continuous where a term switches on.
const WYVILL: [f64; 4] = [1.0, -22.0 / 9.0, 17.0 / 9.0, -4.0 / 9.0];

fn wyvill(u: f64) -> f64 {
    horner(&WYVILL, u)
}

impl Soft {
    fn new(s: &SoftLeaf) -> Soft {
        Soft {
            terms: s.terms.iter().map(|(p, d)| (Flat::new(p), *d)).collect(),
            squared: s.terms.iter().map(|(p, _)| p.clone()).collect(),
            threshold: s.threshold,
            along: None,
        }
    }

    /// The sum over the terms `active` says are on (all in range when `None`).
    fn eval(&self, p: DVec3, active: Option<&[usize]>) -> f64 {
        let mut v = -self.threshold;
        let mut add = |i: usize| {
            let (r2, d) = &self.terms[i];
            let r2 = r2.eval(p);
            if active.is_some() || r2 <= d * d {
                v += wyvill(r2 / (d * d));
            }
        };
        match active {
            Some(a) => a.iter().for_each(|&i| add(i)),
            None => (0..self.terms.len()).for_each(&mut add),
        }
        v
    }
}

#[derive(Clone, Debug)]
enum Node {
    Leaf(usize),
    Soft(usize),
    /// Its operands, and once culled, a grid of them for a big union.
    Union(Vec<Node>, Option<Box<Grid>>),
    Inter(Vec<Node>),
    Not(Box<Node>),
}

/// A qualifying model, compiled for solving.
#[derive(Clone, Debug)]
pub struct Solver {
    leaves: Vec<Leaf>,
    softs: Vec<Soft>,
    /// Degree 6, for the pieces of soft objects.
    soft_interp: Interpolator,
    root: Node,
}

impl Solver {
    pub fn new(csg: &Csg) -> Solver {
        let mut leaves = Vec::new();
        let mut softs = Vec::new();
        let root = build(csg, &mut leaves, &mut softs);
        Solver {
            leaves,
            softs,
            soft_interp: Interpolator::new(6),
            root,
        }
    }

    /// The number of leaves and the highest degree (a soft object's pieces are of degree 6).
    pub fn shape(&self) -> (usize, usize) {
        let soft = if self.softs.is_empty() { 0 } else { 6 };
        (
            self.leaves.len() + self.softs.len(),
            self.leaves
                .iter()
                .map(|l| l.degree)
                .max()
                .unwrap_or(0)
                .max(soft),
        )
    }

    /// The first t in [t0, t1] where the model is inside, along `o + t d`.
    pub fn first_hit(&self, o: DVec3, d: DVec3, t0: f64, t1: f64) -> Option<f64> {
        self.first(&self.root, &Ray::new(o, d), t0, t1, None)
    }

    /// [`Solver::first_hit`], given `near`, a guess from neighbouring rays' hits ([`super::depths`]
    /// extrapolates the row's last two): a model that is one leaf starts Newton's iteration there and
    /// keeps the root it finds where it is proven the first ([`negative_before`]), before it isolates
    /// the roots from the derivatives'. The same hits to rounding, with fewer steps: neighbouring
    /// pixels' hits lie close together.
    pub fn first_hit_near(&self, ray: &Ray, t0: f64, t1: f64, near: Option<f64>) -> Option<f64> {
        self.first(&self.root, ray, t0, t1, near)
    }

    /// Where the ray first enters the node's inside. A union's is the earliest of its operands':
    /// they are solved in the order the ray enters their boxes, and once one is hit, those whose box
    /// the ray enters later are not solved at all (in a dense union only the few near the ray's entry
    /// are). `near` is a neighbouring ray's hit on this node ([`Solver::first_hit_near`]); a union's
    /// operands are not given it, as it came from one of them.
    fn first(&self, n: &Node, ray: &Ray, t0: f64, t1: f64, near: Option<f64>) -> Option<f64> {
        let (o, d) = (ray.o, ray.d);
        let Node::Union(v, grid) = n else {
            if let Node::Leaf(i) = n {
                let leaf = &self.leaves[*i];
                return reaches(leaf, ray, t0, t1)
                    .then(|| leaf_first(leaf, o, d, t0, t1, near))
                    .flatten();
            }
            if let Node::Soft(i) = n {
                let mut first = None;
                soft_inside(
                    &self.softs[*i],
                    &self.soft_interp,
                    (o, d),
                    (t0, t1),
                    &mut |a, _| {
                        first = Some(a);
                        true
                    },
                );
                return first;
            }
            return self.spans(n, ray, t0, t1).first().map(|s| s.0);
        };
        let candidates: Vec<u32> = match grid {
            Some(g) => g.visit(ray, t0, t1),
            None => (0..v.len() as u32).collect(),
        };
        let mut order: Vec<(f64, u32)> = candidates
            .into_iter()
            .filter_map(|i| {
                let entry = match &v[i as usize] {
                    Node::Leaf(l) => match self.leaves[*l].reach {
                        Reach::Nowhere => return None,
                        Reach::Within(b) => {
                            let (s, e) = b.clip_ray(ray)?;
                            if s > t1 || e < t0 {
                                return None;
                            }
                            s.max(t0)
                        }
                        Reach::Anywhere => t0,
                    },
                    _ => t0,
                };
                Some((entry, i))
            })
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut best: Option<f64> = None;
        for (entry, i) in order {
            if best.is_some_and(|b| entry > b) {
                break;
            }
            if let Some(h) = self.first(&v[i as usize], ray, t0, t1, None) {
                best = Some(best.map_or(h, |b| b.min(h)));
            }
        }
        best
    }

    fn spans(&self, n: &Node, ray: &Ray, t0: f64, t1: f64) -> Spans {
        let (o, d) = (ray.o, ray.d);
        match n {
            Node::Leaf(i) => {
                let leaf = &self.leaves[*i];
                if reaches(leaf, ray, t0, t1) {
                    leaf_spans(leaf, o, d, t0, t1)
                } else {
                    Spans::new()
                }
            }
            Node::Soft(i) => soft_spans(&self.softs[*i], &self.soft_interp, o, d, t0, t1),
            Node::Union(v, None) => {
                let mut all = Spans::new();
                for c in v {
                    all.extend(self.spans(c, ray, t0, t1));
                }
                merged(all)
            }
            // A union is the same whatever its operands' order: only those in the cells the ray
            // crosses, and those without a box.
            Node::Union(v, Some(g)) => {
                let mut all = Spans::new();
                for i in g.visit(ray, t0, t1) {
                    all.extend(self.spans(&v[i as usize], ray, t0, t1));
                }
                merged(all)
            }
            Node::Inter(v) => {
                let mut x = self.spans(&v[0], ray, t0, t1);
                for c in &v[1..] {
                    if x.is_empty() {
                        break;
                    }
                    x = intersection(&x, &self.spans(c, ray, t0, t1));
                }
                x
            }
            Node::Not(a) => complement(&self.spans(a, ray, t0, t1), t0, t1),
        }
    }

    /// The same solver with each leaf bounded within `within` ([`reach`]), so that a ray skips the
    /// leaves whose box it misses: a union of thousands of primitives costs a ray the few near it.
    /// With `eye`, the origin every ray will have, a leaf also gets its Taylor form there ([`Along`]).
    pub fn culled(&self, within: &Aabb, eye: Option<DVec3>) -> Solver {
        let mut s = self.clone();
        s.leaves.par_iter_mut().for_each(|l| {
            l.reach = reach(&l.poly, within);
            l.along = match (eye, l.reach) {
                (Some(eye), Reach::Within(b)) => Along::new(&l.poly, eye, &b),
                (Some(eye), Reach::Anywhere) => Along::new(&l.poly, eye, within),
                _ => None,
            };
        });
        s.softs.iter_mut().for_each(|soft| {
            soft.along = eye.and_then(|eye| {
                (soft.squared.iter())
                    .map(|p| Along::new(p, eye, within))
                    .collect::<Option<Vec<Along>>>()
                    .filter(|terms| !terms.is_empty())
            });
        });
        let leaves = std::mem::take(&mut s.leaves);
        grids(&mut s.root, &leaves);
        s.leaves = leaves;
        s
    }
}

/// The fewest operands of a union that get a [`Grid`].
const GRID_MIN: usize = 64;

/// Gives every big union of the tree a grid of its leaves' boxes.
fn grids(n: &mut Node, leaves: &[Leaf]) {
    match n {
        Node::Union(v, g) => {
            for c in v.iter_mut() {
                grids(c, leaves);
            }
            if v.len() >= GRID_MIN {
                *g = Grid::new(v, leaves).map(Box::new);
            }
        }
        Node::Inter(v) => v.iter_mut().for_each(|c| grids(c, leaves)),
        Node::Not(c) => grids(c, leaves),
        Node::Leaf(_) | Node::Soft(_) => {}
    }
}

/// A big union's operands by the cells of a uniform grid over their boxes, so that a ray solves the
/// operands in the cells it crosses (a 3D DDA), not all of them: 33,000 spheres tested every box
/// against every ray.
#[derive(Clone, Debug)]
struct Grid {
    min: DVec3,
    cell: DVec3,
    n: [usize; 3],
    /// Operands by cell, cell after cell (`starts` has one entry more than there are cells).
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Operands without a box, which every ray solves.
    always: Vec<u32>,
}

impl Grid {
    /// `None` when fewer than half the operands have a box.
    fn new(ops: &[Node], leaves: &[Leaf]) -> Option<Grid> {
        let mut boxed = Vec::new();
        let mut always = Vec::new();
        for (i, c) in ops.iter().enumerate() {
            match c {
                Node::Leaf(l) => match leaves[*l].reach {
                    // Never inside: it adds nothing to the union.
                    Reach::Nowhere => {}
                    Reach::Within(b) => boxed.push((i as u32, b)),
                    Reach::Anywhere => always.push(i as u32),
                },
                _ => always.push(i as u32),
            }
        }
        if boxed.len() * 2 < ops.len() {
            return None;
        }
        let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
        for (_, b) in &boxed {
            lo = lo.min(b.min);
            hi = hi.max(b.max);
        }
        let side = (boxed.len() as f64).cbrt().round().clamp(1.0, 64.0) as usize;
        let n = [side; 3];
        let cell = ((hi - lo) / side as f64).max(DVec3::splat(1e-300));
        let index = |p: DVec3, axis: usize| {
            (((p[axis] - lo[axis]) / cell[axis]).floor().max(0.0) as usize).min(side - 1)
        };
        let mut cells: Vec<Vec<u32>> = vec![Vec::new(); side * side * side];
        for (i, b) in &boxed {
            // A hundredth of a cell more each way, for rays that cross exactly at a cell's face.
            let pad = cell * 0.01;
            let (a, z) = (b.min - pad, b.max + pad);
            for x in index(a, 0)..=index(z, 0) {
                for y in index(a, 1)..=index(z, 1) {
                    for k in index(a, 2)..=index(z, 2) {
                        cells[(x * side + y) * side + k].push(*i);
                    }
                }
            }
        }
        let mut starts = vec![0u32];
        let mut items = Vec::new();
        for c in cells {
            items.extend(c);
            starts.push(items.len() as u32);
        }
        Some(Grid {
            min: lo,
            cell,
            n,
            starts,
            items,
            always,
        })
    }

    /// The operands a ray `o + t d`, t in [t0, t1], may meet, in increasing order, each once.
    fn visit(&self, ray: &Ray, t0: f64, t1: f64) -> Vec<u32> {
        let mut out = self.always.clone();
        let hi =
            self.min + self.cell * DVec3::new(self.n[0] as f64, self.n[1] as f64, self.n[2] as f64);
        let bounds = Aabb {
            min: self.min,
            max: hi,
        };
        if let Some((a, b)) = bounds.clip_ray(ray) {
            let (ta, tb) = (a.max(t0), b.min(t1));
            if ta <= tb {
                self.walk(ray.o, ray.d, ta, tb, &mut out);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Amanatides and Woo's walk through the cells from `ta` to `tb`.
    fn walk(&self, o: DVec3, d: DVec3, ta: f64, tb: f64, out: &mut Vec<u32>) {
        let p = o + d * ta;
        let mut c = [0i64; 3];
        let (mut next, mut delta, mut step) = ([f64::INFINITY; 3], [f64::INFINITY; 3], [0i64; 3]);
        for axis in 0..3 {
            let n = self.n[axis] as i64;
            c[axis] =
                (((p[axis] - self.min[axis]) / self.cell[axis]).floor() as i64).clamp(0, n - 1);
            if d[axis] > 0.0 {
                step[axis] = 1;
                let face = self.min[axis] + (c[axis] + 1) as f64 * self.cell[axis];
                next[axis] = ta + (face - p[axis]) / d[axis];
                delta[axis] = self.cell[axis] / d[axis];
            } else if d[axis] < 0.0 {
                step[axis] = -1;
                let face = self.min[axis] + c[axis] as f64 * self.cell[axis];
                next[axis] = ta + (face - p[axis]) / d[axis];
                delta[axis] = -self.cell[axis] / d[axis];
            }
        }
        let side = self.n[0] as i64;
        loop {
            let k = ((c[0] * side + c[1]) * side + c[2]) as usize;
            let (s, e) = (self.starts[k] as usize, self.starts[k + 1] as usize);
            out.extend_from_slice(&self.items[s..e]);
            let axis = if next[0] <= next[1] && next[0] <= next[2] {
                0
            } else if next[1] <= next[2] {
                1
            } else {
                2
            };
            if next[axis] > tb {
                break;
            }
            c[axis] += step[axis];
            if c[axis] < 0 || c[axis] >= self.n[axis] as i64 {
                break;
            }
            next[axis] += delta[axis];
        }
    }
}

/// Whether the ray `o + t d`, t in [t0, t1], may meet the leaf's inside (its box, once culled).
fn reaches(leaf: &Leaf, ray: &Ray, t0: f64, t1: f64) -> bool {
    match leaf.reach {
        Reach::Nowhere => false,
        Reach::Within(b) => meets(&b, ray, t0, t1),
        Reach::Anywhere => true,
    }
}

/// Whether the ray `o + t d`, t in [t0, t1], meets the box.
fn meets(b: &Aabb, ray: &Ray, t0: f64, t1: f64) -> bool {
    b.clip_ray(ray).is_some_and(|(s, e)| s <= t1 && e >= t0)
}

fn build(c: &Csg, leaves: &mut Vec<Leaf>, softs: &mut Vec<Soft>) -> Node {
    match c {
        Csg::Soft(s) => {
            softs.push(Soft::new(s));
            Node::Soft(softs.len() - 1)
        }
        Csg::Leaf(p) => {
            let degree = p.degree() as usize;
            leaves.push(Leaf {
                poly: p.clone(),
                flat: Flat::new(p),
                degree,
                interp: Interpolator::new(degree),
                reach: Reach::Anywhere,
                along: None,
            });
            Node::Leaf(leaves.len() - 1)
        }
        Csg::Union(v) => Node::Union(v.iter().map(|c| build(c, leaves, softs)).collect(), None),
        Csg::Inter(v) => Node::Inter(v.iter().map(|c| build(c, leaves, softs)).collect()),
        Csg::Not(a) => Node::Not(Box::new(build(a, leaves, softs))),
    }
}

fn inside(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// How far below zero the leaf may be at a root it touches (a double root, to rounding): relative to
/// its value at the ray's origin, so that one tolerance serves every ray from a perspective eye. A miss
/// is proven only below it ([`below`]), so that no ray the full solve would find touching is called
/// a miss.
fn touch_tolerance(l: &Leaf, o: DVec3) -> f64 {
    let at_origin = match &l.along {
        Some(a) if a.origin == o => a.at_origin,
        _ => l.flat.eval(o),
    };
    1e-12 * at_origin.abs().max(1.0)
}

/// Where `P(o + t d) >= 0` on [t0, t1].
fn leaf_spans(l: &Leaf, o: DVec3, d: DVec3, t0: f64, t1: f64) -> Spans {
    let at = |t: f64| l.flat.eval(o + d * t);
    if l.degree == 0 {
        return if inside(at(t0)) {
            smallvec![(t0, t1)]
        } else {
            Spans::new()
        };
    }
    // The polynomial in s ∈ [-1, 1], t = tm + s·hw: interpolated at Chebyshev points, exact to rounding.
    let (tm, hw) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
    if hw <= 0.0 {
        return if inside(at(t0)) {
            smallvec![(t0, t0)]
        } else {
            Spans::new()
        };
    }
    let (coeffs, n) = restricted(l, (o, d), &at, tm, hw);
    let coeffs = &coeffs[..n];
    if l.degree <= 2 {
        return low_degree_spans(coeffs, t0, t1);
    }
    let mut roots = Few::new();
    for &s in roots_in(coeffs, -1.0, 1.0).iter() {
        roots.push(polish(&at, coeffs, tm, hw, (tm + s * hw).clamp(t0, t1)));
    }
    classified(
        (t0, t1),
        &roots,
        |t| inside(at(t)),
        |r| at(r) >= -touch_tolerance(l, o),
    )
}

/// The spans of [lo, hi] cut at `roots` (sorted, within it): the pieces inside at their middles,
/// merged, and a span of its own for each root no piece covers that `touches` (a double root).
fn classified(
    (lo, hi): (f64, f64),
    roots: &[f64],
    inside_at: impl Fn(f64) -> bool,
    touches: impl Fn(f64) -> bool,
) -> Spans {
    let mut out = Spans::new();
    let mut start = lo;
    for &end in roots.iter().chain(&[hi]) {
        if inside_at(0.5 * (start + end)) {
            match out.last_mut() {
                Some(last) if last.1 >= start => last.1 = end,
                _ => out.push((start, end)),
            }
        }
        start = end;
    }
    for &r in roots {
        if !out.iter().any(|&(a, b)| a <= r && r <= b) && touches(r) {
            out.push((r, r));
        }
    }
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

/// [`leaf_spans`] of a plane or a quadric on [t0, t1], from its polynomial in s ∈ [-1, 1] alone. Its
/// roots in closed form are exact to rounding, and between them its sign is plain: the pieces are
/// classified by the polynomial at their middles, where the leaf took an evaluation each, and the
/// roots go unpolished, where polishing took two or more. (A higher degree's roots come from its
/// derivatives' and are polished and classified on the leaf.) A double root (the ray touches a
/// quadric) is a span of its own.
fn low_degree_spans(c: &[f64], t0: f64, t1: f64) -> Spans {
    let at = |s: f64| horner(c, s);
    let scale = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut out = classified(
        (-1.0, 1.0),
        &roots_in(c, -1.0, 1.0),
        |s| inside(at(s)),
        |r| at(r) >= -1e-12 * scale,
    );
    // The ends map to t0 and t1 exactly: a span from t0 is a hit on the box's face.
    let (tm, hw) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
    let t = |s: f64| match s {
        -1.0 => t0,
        1.0 => t1,
        _ => (tm + s * hw).clamp(t0, t1),
    };
    out.iter_mut().for_each(|(a, b)| (*a, *b) = (t(*a), t(*b)));
    out
}

/// The leaf's polynomial along the ray in s ∈ [-1, 1], t = tm + s·hw, interpolated at Chebyshev points
/// (exact to rounding): its coefficients, and how many there are.
fn restricted(
    l: &Leaf,
    (o, d): (DVec3, DVec3),
    at: &impl Fn(f64) -> f64,
    tm: f64,
    hw: f64,
) -> ([f64; MAX_COEFFICIENTS], usize) {
    if let Some(a) = l.along.as_ref().filter(|a| a.origin == o) {
        return (a.restrict(l.degree, d, tm, hw), l.degree + 1);
    }
    let mut values = [0.0; MAX_COEFFICIENTS];
    let n = l.interp.nodes.len();
    for (v, &s) in values.iter_mut().zip(&l.interp.nodes) {
        *v = at(tm + s * hw);
    }
    (l.interp.coefficients(&values[..n]), n)
}

/// Where the leaf is first inside on [t0, t1]: the start of the first of [`leaf_spans`], without
/// building them. The roots are polished and the pieces between them classified from the left, only
/// until the first inside piece: a ray that hits a torus needs the first two of its four roots.
fn leaf_first(l: &Leaf, o: DVec3, d: DVec3, t0: f64, t1: f64, near: Option<f64>) -> Option<f64> {
    let at = |t: f64| l.flat.eval(o + d * t);
    let (tm, hw) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
    if l.degree == 0 || hw <= 0.0 {
        return inside(at(t0)).then_some(t0);
    }
    // As in `leaf_spans`: a root the model touches (a double root) counts as a span of its own.
    let tolerance = touch_tolerance(l, o);
    let touching = |v: f64| v >= -tolerance;
    let touches = |r: f64| touching(at(r));
    let along = l.along.as_ref().filter(|a| a.origin == o);
    if let Some(a) = along {
        // The Taylor form, in t itself: it is the leaf to rounding (within `ALONG_GROWTH`·ε, far
        // below an f32 depth), so what it proves needs no polish on the leaf.
        let c = a.coefficients(d);
        let c = &c[..=l.degree];
        if let Some(r) = near
            .and_then(|t| newton_root(c, t.clamp(t0, t1), t0, t1))
            .filter(|&r| negative_before(c, t0, r))
        {
            return Some(r);
        }
        if below(c, t0, t1, tolerance) {
            return None;
        }
    }
    let (coeffs, n) = restricted(l, (o, d), &at, tm, hw);
    let coeffs = &coeffs[..n];
    if along.is_none() {
        // A neighbour's hit: Newton from there, kept where the interpolant is proven negative
        // before the root it reaches (then the first piece is outside, and the root the first).
        if let Some(s) = near
            .and_then(|t| newton_root(coeffs, ((t - tm) / hw).clamp(-1.0, 1.0), -1.0, 1.0))
            .filter(|&s| negative_before(coeffs, -1.0, s))
        {
            let (r, fr) = polished(&at, coeffs, tm, hw, (tm + s * hw).clamp(t0, t1));
            if touching(fr) {
                return Some(r);
            }
        }
        // A miss, where the interpolant is proven below the touch tolerance throughout: nothing
        // there could be a root, or a piece inside, of the solve below.
        if below(coeffs, -1.0, 1.0, tolerance) {
            return None;
        }
    }
    // The first root decides it but where rounding made the interpolant cross zero where the leaf
    // does not: before it the leaf is outside or inside throughout, and at it the leaf is zero. So
    // only it is solved, and only the derivatives' roots left of it ([`each_root`]).
    let mut first = None;
    each_root(coeffs, -1.0, 1.0, &mut |s| {
        first = Some(s);
        true
    });
    let Some(s) = first else {
        return inside(at(tm)).then_some(t0);
    };
    let (r, fr) = polished(&at, coeffs, tm, hw, (tm + s * hw).clamp(t0, t1));
    if inside(at(0.5 * (t0 + r))) {
        return Some(t0);
    }
    // `touches(r)` from the value the polish left, without evaluating the leaf again.
    if touching(fr) {
        return Some(r);
    }
    let raw = roots_in(coeffs, -1.0, 1.0);
    let mut roots = Few::new();
    let mut start = t0;
    for k in 0..=raw.len() {
        let end = match raw.get(k) {
            Some(&s) => {
                let r = polish(&at, coeffs, tm, hw, (tm + s * hw).clamp(t0, t1));
                roots.push(r);
                r
            }
            None => t1,
        };
        if inside(at(0.5 * (start + end))) {
            // The roots before this piece's start end pieces outside: the first it touches comes first.
            let before = &roots[..k.saturating_sub(1)];
            return Some(
                before
                    .iter()
                    .copied()
                    .find(|&r| touches(r))
                    .unwrap_or(start),
            );
        }
        start = end;
    }
    roots.iter().copied().find(|&r| touches(r))
}

/// The pieces of [t0, t1] where the soft object is inside, handed to `visit` in order until it returns
/// true: the ray is cut where it enters and leaves each sphere of
/// influence; on each piece the active terms sum to a polynomial of degree 6 in t, solved like a leaf.
fn soft_inside(
    s: &Soft,
    interp: &Interpolator,
    (o, d): (DVec3, DVec3),
    (t0, t1): (f64, f64),
    visit: &mut dyn FnMut(f64, f64) -> bool,
) {
    if let Some(along) = s.along.as_ref().filter(|a| a[0].origin == o) {
        return soft_inside_along(s, along, d, (t0, t1), visit);
    }
    let mut cuts = vec![t0, t1];
    for (r2, rad) in &s.terms {
        // r²(t) - d² is a quadratic in t: exact from three values.
        let q = |t: f64| r2.eval(o + d * t) - rad * rad;
        let (tm, hw) = (0.5 * (t0 + t1), 0.5 * (t1 - t0).max(1e-300));
        let (m1, z, p1) = (q(tm - hw), q(tm), q(tm + hw));
        let coeffs = [z, 0.5 * (p1 - m1), 0.5 * (p1 + m1) - z];
        cuts.extend(roots_in(&coeffs, -1.0, 1.0).iter().map(|x| tm + x * hw));
    }
    cuts.retain(|t| *t >= t0 && *t <= t1);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let at = |t: f64| s.eval(o + d * t, None);
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        let (tm, hw) = (0.5 * (a + b), 0.5 * (b - a));
        // The active set is the one at the piece's middle; evaluate that polynomial everywhere on the piece.
        let mid = o + d * tm;
        let active: Vec<usize> = (0..s.terms.len())
            .filter(|&i| s.terms[i].0.eval(mid) <= s.terms[i].1 * s.terms[i].1)
            .collect();
        let piece = |t: f64| s.eval(o + d * t, Some(&active));
        let values: Vec<f64> = interp.nodes.iter().map(|&x| piece(tm + x * hw)).collect();
        let coeffs = interp.coefficients(&values);
        let coeffs = &coeffs[..values.len()];
        // The piece is cut again at its polynomial's roots, found from the left only as far as the
        // caller looks: the first hit of a lone soft object needs the first piece inside.
        let mut start = a;
        let mut sub = |end: f64| {
            let from = std::mem::replace(&mut start, end);
            end > from && inside(at(0.5 * (from + end))) && visit(from, end)
        };
        let stop = each_root(coeffs, -1.0, 1.0, &mut |x| {
            sub(polish(&piece, coeffs, tm, hw, (tm + x * hw).clamp(a, b)))
        }) || sub(b);
        if stop {
            return;
        }
    }
}

/// [`soft_inside`] from the terms' Taylor forms at the ray's origin: each term's squared distance along
/// the ray is a quadratic in t, read off its form. Its roots cut the ray where it enters and leaves
/// the sphere of influence, and on each piece the active terms' kernels are composed into the sum's
/// polynomial, exact to rounding: in the piece's own s ∈ [-1, 1], where a term's u = r²/d² stays
/// within [0, 1], so its powers do not cancel. That took seven evaluations of every active term and
/// an interpolation a piece, polished the roots on the object and classified the pieces on it; here
/// the pieces are classified on the polynomial, which the active set makes the object's throughout.
fn soft_inside_along(
    s: &Soft,
    along: &[Along],
    d: DVec3,
    (t0, t1): (f64, f64),
    visit: &mut dyn FnMut(f64, f64) -> bool,
) {
    // The terms the ray meets, each with its squared distance over d² in t.
    let mut near: SmallVec<[[f64; 3]; 16]> = SmallVec::new();
    let mut cuts: SmallVec<[f64; 32]> = smallvec![t0, t1];
    for (a, (_, rad)) in along.iter().zip(&s.terms) {
        let c = a.coefficients(d);
        let inv = 1.0 / (rad * rad);
        let u = [c[0] * inv, c[1] * inv, c[2] * inv];
        let crossings = roots_in(&[u[0] - 1.0, u[1], u[2]], t0, t1);
        if !crossings.is_empty() || horner(&u, t0) <= 1.0 {
            cuts.extend(crossings.iter().copied());
            near.push(u);
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    // Sorted and without repeats (`dedup` takes -0 for 0 too), so each piece has a < b.
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (tm, hw) = (0.5 * (a + b), 0.5 * (b - a));
        // The sum on this piece in s, t = tm + hw·s, over the terms active at its middle.
        let mut p = [0.0; MAX_COEFFICIENTS];
        p[0] = -s.threshold;
        for u in near.iter().filter(|u| horner(&u[..], tm) <= 1.0) {
            let u = reparametrized(u, tm, hw);
            let u2 = [
                u[0] * u[0],
                2.0 * u[0] * u[1],
                u[1] * u[1] + 2.0 * u[0] * u[2],
                2.0 * u[1] * u[2],
                u[2] * u[2],
            ];
            p[0] += WYVILL[0];
            for k in 0..3 {
                p[k] += WYVILL[1] * u[k];
            }
            for k in 0..5 {
                p[k] += WYVILL[2] * u2[k];
            }
            for i in 0..5 {
                for j in 0..3 {
                    p[i + j] += WYVILL[3] * u2[i] * u[j];
                }
            }
        }
        let p = &p[..7];
        let t = |x: f64| (tm + x * hw).clamp(a, b);
        let mut start = -1.0;
        let mut sub = |end: f64| {
            let from = std::mem::replace(&mut start, end);
            end > from
                && inside(horner(p, 0.5 * (from + end)))
                && visit(
                    if from == -1.0 { a } else { t(from) },
                    if end == 1.0 { b } else { t(end) },
                )
        };
        if each_root(p, -1.0, 1.0, &mut |x| sub(x)) || sub(1.0) {
            return;
        }
    }
}

/// Where the soft object is inside on [t0, t1] ([`soft_inside`]).
fn soft_spans(s: &Soft, interp: &Interpolator, o: DVec3, d: DVec3, t0: f64, t1: f64) -> Spans {
    let mut out = Spans::new();
    soft_inside(s, interp, (o, d), (t0, t1), &mut |a, b| {
        match out.last_mut() {
            Some(last) if last.1 >= a => last.1 = b,
            _ => out.push((a, b)),
        }
        false
    });
    out
}

/// A few Newton steps on the true polynomial from an interpolated root, kept only if they improve |P|. The
/// slope is the interpolant's (`c`, in s = (t - tm) / hw), which is the polynomial's to rounding: one
/// evaluation a step, where central differences took three.
fn polish(at: &impl Fn(f64) -> f64, c: &[f64], tm: f64, hw: f64, t: f64) -> f64 {
    polished(at, c, tm, hw, t).0
}

/// [`polish`]'s root and the leaf's value there.
fn polished(at: &impl Fn(f64) -> f64, c: &[f64], tm: f64, hw: f64, t: f64) -> (f64, f64) {
    let mut best = t;
    let mut fx = at(t);
    for _ in 0..4 {
        let df = horner_with_derivative(c, (best - tm) / hw).1 / hw;
        if df == 0.0 || !df.is_finite() {
            break;
        }
        let x = best - fx / df;
        let fnew = at(x);
        if fnew.abs() < fx.abs() {
            best = x;
            fx = fnew;
        } else {
            break;
        }
    }
    (best, fx)
}

/// Words of the procedural solver's uniform block (`shaders/raycast.wgsl`, `PR`).
pub const PROCEDURAL_WORDS: usize = 1000;

/// Postfix opcodes of the procedural solver's set program.
const OP_LEAF: f32 = 0.0;
const OP_UNION: f32 = 1.0;
const OP_INTER: f32 = 2.0;
const OP_NOT: f32 = 3.0;

impl Solver {
    /// The model packed for the GPU's procedural solver: leaves as polynomials about the box centre
    /// (small coordinates keep f32 honest), and the set operations as a postfix program. `None` when it
    /// does not fit the uniform block or the shader's stack.
    pub fn pack(&self, center: DVec3) -> Option<Vec<[f32; 4]>> {
        // Soft objects are piecewise: the procedural shader solves plain polynomial leaves only.
        if !self.softs.is_empty() {
            return None;
        }
        let mut ops = Vec::new();
        let mut depth = (0usize, 0usize);
        postfix(&self.root, &mut ops, &mut depth);
        if depth.1 > 16 {
            return None;
        }
        let leaf_start = 2;
        let term_start = leaf_start + self.leaves.len();
        let mut words = vec![[0.0f32; 4]; term_start];
        let mut terms = Vec::new();
        for (i, l) in self.leaves.iter().enumerate() {
            let p = l.poly.shifted(center);
            let start = term_start + terms.len();
            let before = terms.len();
            terms.extend(
                p.terms()
                    .map(|(e, c)| [c as f32, f32::from(e[0]), f32::from(e[1]), f32::from(e[2])]),
            );
            words[leaf_start + i] = [
                start as f32,
                (terms.len() - before) as f32,
                l.degree as f32,
                0.0,
            ];
        }
        let ops_start = term_start + terms.len();
        words.extend(terms);
        words.extend(ops);
        words[0] = [
            self.leaves.len() as f32,
            (words.len() - ops_start) as f32,
            leaf_start as f32,
            ops_start as f32,
        ];
        words[1] = [center.x as f32, center.y as f32, center.z as f32, 0.0];
        (words.len() <= PROCEDURAL_WORDS).then_some(words)
    }
}

/// Emits the set program in postfix order; `depth` tracks (current, maximum) stack depth.
fn postfix(n: &Node, out: &mut Vec<[f32; 4]>, depth: &mut (usize, usize)) {
    let push = |d: &mut (usize, usize), delta: isize| {
        d.0 = (d.0 as isize + delta) as usize;
        d.1 = d.1.max(d.0);
    };
    match n {
        Node::Leaf(i) => {
            out.push([OP_LEAF, *i as f32, 0.0, 0.0]);
            push(depth, 1);
        }
        Node::Soft(_) => unreachable!("pack refuses soft objects"),
        Node::Union(v, _) | Node::Inter(v) => {
            let op = if matches!(n, Node::Union(..)) {
                OP_UNION
            } else {
                OP_INTER
            };
            // Pairwise from the left: the stack holds at most one operand more than a child needs.
            for (i, c) in v.iter().enumerate() {
                postfix(c, out, depth);
                if i > 0 {
                    out.push([op, 0.0, 0.0, 0.0]);
                    push(depth, -1);
                }
            }
        }
        Node::Not(a) => {
            postfix(a, out, depth);
            out.push([OP_NOT, 0.0, 0.0, 0.0]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interval_algebra() {
        let a: Spans = smallvec![(0.0, 2.0), (5.0, 6.0)];
        let b: Spans = smallvec![(1.0, 5.5)];
        let both: Spans = a.iter().chain(&b).copied().collect();
        assert_eq!(merged(both).as_slice(), [(0.0, 6.0)]);
        assert_eq!(intersection(&a, &b).as_slice(), [(1.0, 2.0), (5.0, 5.5)]);
        assert_eq!(
            complement(&a, 0.0, 10.0).as_slice(),
            [(2.0, 5.0), (6.0, 10.0)]
        );
        assert_eq!(complement(&Spans::new(), 0.0, 1.0).as_slice(), [(0.0, 1.0)]);
    }

    #[test]
    fn the_taylor_form_at_the_eye_restricts_a_leaf_as_interpolation_does() {
        // (x² + y² + z² + 5.25)² - 25 (x² + y²): the torus of radii 2.5 and 1; a quadric; a plane.
        let (x, y, z) = (Poly::var(0), Poly::var(1), Poly::var(2));
        let sq = |p: &Poly| p.square().unwrap();
        let rho = sq(&x).add(&sq(&y));
        let torus = sq(&rho.add(&sq(&z)).add(&Poly::constant(5.25)))
            .sub(&rho.scale(25.0))
            .scale(-1.0);
        let plane = x.scale(0.5).sub(&z).add(&Poly::constant(0.25));
        let within = Aabb {
            min: DVec3::new(-4.0, -4.0, -2.0),
            max: DVec3::new(4.0, 4.0, 2.0),
        };
        let eye = DVec3::new(8.0, 5.0, 6.0);
        assert!(Along::new(&torus, eye * 1e3, &within).is_none(), "too far");
        assert!(Along::new(&Poly::constant(2.0), eye, &within).is_none());
        for p in [&torus, &rho, &plane] {
            let along = Along::new(p, eye, &within).expect("well conditioned");
            let n = p.degree() as usize;
            let interp = Interpolator::new(n);
            let flat = Flat::new(p);
            for k in 0..50 {
                let f = |i: u32| (f64::from(k * 3 + i) * 0.77).sin();
                let d = (within.center() + DVec3::new(f(0), f(1), f(2)) * 3.0 - eye).normalize();
                let (tm, hw) = (10.0 + f(3), 4.0 + f(4));
                let values: Vec<f64> = interp
                    .nodes
                    .iter()
                    .map(|&s| flat.eval(eye + d * (tm + s * hw)))
                    .collect();
                let want = interp.coefficients(&values);
                let got = along.restrict(n, d, tm, hw);
                let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (g, w) in got.iter().zip(want) {
                    assert!(
                        (g - w).abs() <= 1e-11 * scale,
                        "degree {n}: {got:?} {want:?}"
                    );
                }
            }
        }
    }
}
