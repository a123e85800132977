//! Dual contouring's vertices and faces, from the octree's leaves (see the module above).

use super::cube::{self, patterns};
use super::{find, key, Grid, Hermite, Leaf, Mesh};
use glam::DVec3;
use rayon::prelude::*;

/// Singular values of the QEF below this share of the largest are dropped, so that a flat or
/// slightly curved patch puts its vertex near its crossings' mean rather than far along a tangent.
const TRUNCATE: f64 = 0.1;

/// A vertex's origin: its finest cell and its QEF, for merging; `None` for a vertex put on a face
/// between two cells ([`contour`]), which never merges.
pub(super) type Origin = Option<([u32; 3], Qef)>;

/// The mesh, and per vertex the mean of its crossings (the fallback where a QEF vertex folds the
/// surface through itself) and its origin.
pub(super) fn contour(
    grid: &Grid,
    leaves: &[Leaf],
    edges: &[Hermite],
) -> (Mesh, Vec<DVec3>, Vec<Origin>) {
    let table = patterns();
    // The crossing of a leaf's cube edge: its own, or that of the leaf that owns the edge.
    let crossing = |l: &Leaf, e: usize| -> Option<Hermite> {
        let (from, _) = cube::edge_corners(e);
        let o = cube::corner(from);
        let owner = find(leaves, [l.pos[0] + o[0], l.pos[1] + o[1], l.pos[2] + o[2]])?;
        leaves[owner].edge(e / 4).map(|i| edges[i as usize])
    };

    let mut base = Vec::with_capacity(leaves.len());
    let mut count = 0u32;
    for l in leaves {
        base.push(count);
        count += table[l.signs as usize].components.len() as u32;
    }
    let placed: Vec<(DVec3, DVec3, Origin)> = leaves
        .par_iter()
        .flat_map_iter(|l| {
            let (lo, hi) = grid.cell_box(l.pos, 1);
            table[l.signs as usize].components.iter().map(move |c| {
                let hs: Vec<Hermite> = c.iter().filter_map(|&e| crossing(l, e)).collect();
                let q = Qef::of(&hs);
                (q.solve(lo, hi).0, q.mean(lo, hi), Some((l.pos, q)))
            })
        })
        .collect();
    let mut vertices: Vec<DVec3> = placed.iter().map(|p| p.0).collect();
    let mut means: Vec<DVec3> = placed.iter().map(|p| p.1).collect();
    let mut origins: Vec<Origin> = placed.into_iter().map(|p| p.2).collect();

    // Each leaf's own sign-changing edges give a polygon of the four cells around them.
    let base = &base;
    let polygons: Vec<Polygon> = leaves
        .par_iter()
        .flat_map_iter(|l| {
            (0..3).filter_map(move |axis| {
                let edge = edges[l.edge(axis)? as usize];
                polygon(l, axis, edge.p, leaves, base)
            })
        })
        .collect();

    // A pair of vertices that more than two polygons join: two polygons of marching cubes that
    // share two edges. Each of those edges gets a vertex of its own on the face between the cells.
    let mut sides: Vec<(u64, u64, u32, u8)> = polygons
        .par_iter()
        .enumerate()
        .flat_map_iter(|(i, p)| {
            (0..4).map(move |s| {
                let (a, b) = (p.v[s], p.v[(s + 1) % 4]);
                let pair = u64::from(a.min(b)) << 32 | u64::from(a.max(b));
                (pair, p.segment[s], i as u32, s as u8)
            })
        })
        .collect();
    sides.par_sort_unstable();
    let mut mids: Vec<[u32; 4]> = vec![[u32::MAX; 4]; polygons.len()];
    for pair in sides.chunk_by(|a, b| a.0 == b.0).filter(|p| p.len() > 2) {
        for segment in pair.chunk_by(|a, b| a.1 == b.1) {
            let at = segment
                .iter()
                .map(|s| polygons[s.2 as usize].crossing)
                .sum::<DVec3>()
                / segment.len() as f64;
            let v = vertices.len() as u32;
            vertices.push(at);
            means.push(at);
            origins.push(None);
            for s in segment {
                mids[s.2 as usize][s.3 as usize] = v;
            }
        }
    }

    let triangles = polygons
        .par_iter()
        .zip(&mids)
        .flat_map_iter(|(p, m)| triangulate(p, m, &vertices))
        .collect();
    let mesh = Mesh {
        vertices,
        triangles,
        colours: None,
        grid: None,
        crossings: 0,
    };
    (mesh, means, origins)
}

/// The four vertices around a sign-changing edge, outward.
struct Polygon {
    v: [u32; 4],
    /// Per side (from `v[s]` to `v[s + 1]`): which of its face's segments it crosses, where the face
    /// has two (the inside end of the edge); `u64::MAX` where the face has one.
    segment: [u64; 4],
    /// The edge's crossing.
    crossing: DVec3,
}

fn polygon(
    l: &Leaf,
    axis: usize,
    crossing: DVec3,
    leaves: &[Leaf],
    base: &[u32],
) -> Option<Polygon> {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    let g = l.pos;
    let lo_in = cube::inside(l.signs, 0);
    // Counter-clockwise seen from +axis, so outward when the lower end is inside.
    let mut around = [(-1i64, -1i64), (0, -1), (0, 0), (-1, 0)];
    if !lo_in {
        around.reverse();
    }
    let mut cells = [[0u32; 3]; 4];
    let mut v = [0u32; 4];
    let mut local = [0usize; 4];
    for (k, &(db, dc)) in around.iter().enumerate() {
        let mut p = g;
        p[b] = u32::try_from(i64::from(g[b]) + db).ok()?;
        p[c] = u32::try_from(i64::from(g[c]) + dc).ok()?;
        let li = find(leaves, p)?;
        let mut o = [0u32; 3];
        o[b] = u32::from(db == -1);
        o[c] = u32::from(dc == -1);
        let e = cube::edge_from(axis, o);
        let comp = patterns()[leaves[li].signs as usize].component_of[e];
        if comp == u8::MAX {
            return None;
        }
        cells[k] = p;
        v[k] = base[li] + u32::from(comp);
        local[k] = li;
    }
    let inside_end = if lo_in {
        g
    } else {
        let mut p = g;
        p[axis] += 1;
        p
    };
    let mut segment = [u64::MAX; 4];
    for s in 0..4 {
        let (p, q) = (cells[s], cells[(s + 1) % 4]);
        let d = if p[b] != q[b] { b } else { c };
        let side = u32::from(q[d] > p[d]);
        let signs = leaves[local[s]].signs;
        if cube::face_segments(signs, d, side).len() == 2 {
            segment[s] = key(inside_end);
        }
    }
    Some(Polygon {
        v,
        segment,
        crossing,
    })
}

fn normal(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    (b - a).cross(c - a).normalize_or_zero()
}

/// A polygon's triangles: a quad split along the diagonal that folds it least; a polygon with
/// vertices on its sides ([`contour`]) fanned from one of them, so that no two cells' vertices are
/// joined twice.
fn triangulate(p: &Polygon, mids: &[u32; 4], vs: &[DVec3]) -> Vec<[u32; 3]> {
    let v = p.v;
    if mids.iter().all(|&m| m == u32::MAX) {
        let at = |i: usize| vs[v[i] as usize];
        let fold02 = normal(at(0), at(1), at(2)).dot(normal(at(0), at(2), at(3)));
        let fold13 = normal(at(1), at(2), at(3)).dot(normal(at(1), at(3), at(0)));
        return if fold02 >= fold13 {
            vec![[v[0], v[1], v[2]], [v[0], v[2], v[3]]]
        } else {
            vec![[v[1], v[2], v[3]], [v[1], v[3], v[0]]]
        };
    }
    let mut ring = Vec::with_capacity(8);
    for s in 0..4 {
        ring.push(v[s]);
        if mids[s] != u32::MAX {
            ring.push(mids[s]);
        }
    }
    let first = ring
        .iter()
        .position(|r| mids.contains(r))
        .expect("a vertex on a side");
    ring.rotate_left(first);
    (1..ring.len() - 1)
        .map(|k| [ring[0], ring[k], ring[k + 1]])
        .collect()
}

/// A quadratic error function: the squared distances of a point from the planes of crossings,
/// summed. Sums of them are the QEF of a merged cell.
#[derive(Clone, Copy, Debug)]
pub(super) struct Qef {
    ata: glam::DMat3,
    atb: DVec3,
    btb: f64,
    /// The crossings' sum and count, for the mean.
    sum: DVec3,
    count: f64,
    planes: f64,
}

impl Default for Qef {
    /// No planes (glam's default matrix is the identity, not zero).
    fn default() -> Qef {
        Qef {
            ata: glam::DMat3::ZERO,
            atb: DVec3::ZERO,
            btb: 0.0,
            sum: DVec3::ZERO,
            count: 0.0,
            planes: 0.0,
        }
    }
}

impl std::ops::AddAssign for Qef {
    fn add_assign(&mut self, o: Qef) {
        self.ata += o.ata;
        self.atb += o.atb;
        self.btb += o.btb;
        self.sum += o.sum;
        self.count += o.count;
        self.planes += o.planes;
    }
}

impl Qef {
    pub(super) fn of(hs: &[Hermite]) -> Qef {
        let mut q = Qef::default();
        for h in hs {
            q.sum += h.p;
            q.count += 1.0;
            if h.n != DVec3::ZERO {
                let d = h.n.dot(h.p);
                q.ata += glam::DMat3::from_cols(h.n * h.n.x, h.n * h.n.y, h.n * h.n.z);
                q.atb += h.n * d;
                q.btb += d * d;
                q.planes += 1.0;
            }
        }
        q
    }

    /// The crossings' mean, clamped to the box (its centre where there are none).
    pub(super) fn mean(&self, lo: DVec3, hi: DVec3) -> DVec3 {
        if self.count == 0.0 {
            return 0.5 * (lo + hi);
        }
        (self.sum / self.count).clamp(lo, hi)
    }

    /// The point in the box that fits the planes best, and its RMS distance from them.
    pub(super) fn solve(&self, lo: DVec3, hi: DVec3) -> (DVec3, f64) {
        if self.count == 0.0 {
            return (self.mean(lo, hi), 0.0);
        }
        let mass = self.sum / self.count;
        // Around the mean: AᵀA (x − m) = Aᵀb − AᵀA m, with A's small singular values dropped.
        let rhs = self.atb - self.ata * mass;
        let (values, vectors) = eigen(self.ata.to_cols_array_2d());
        let largest = values.iter().fold(0.0f64, |m, v| m.max(*v));
        let mut x = mass;
        for k in 0..3 {
            // The eigenvalues of AᵀA are the squares of A's singular values.
            if largest > 0.0 && values[k] > TRUNCATE * TRUNCATE * largest {
                let u = DVec3::new(vectors[0][k], vectors[1][k], vectors[2][k]);
                x += u * (u.dot(rhs) / values[k]);
            }
        }
        let x = if x.is_finite() { x } else { mass };
        let x = x.clamp(lo, hi);
        let err = x.dot(self.ata * x) - 2.0 * x.dot(self.atb) + self.btb;
        let rms = if self.planes > 0.0 {
            (err.max(0.0) / self.planes).sqrt()
        } else {
            0.0
        };
        (x, rms)
    }
}

/// The eigenvalues of a symmetric 3×3 matrix, and its eigenvectors as columns (cyclic Jacobi).
fn eigen(mut a: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let scale: f64 = (0..3).map(|i| a[i][i].abs()).sum();
    for _ in 0..32 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        if off <= 1e-30 * scale * scale {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in a.iter_mut() {
                let (kp, kq) = (row[p], row[q]);
                row[p] = c * kp - s * kq;
                row[q] = s * kp + c * kq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in v.iter_mut() {
                let (kp, kq) = (row[p], row[q]);
                row[p] = c * kp - s * kq;
                row[q] = s * kp + c * kq;
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The QEF's point in the box, and the crossings' mean.
    fn place(hs: &[Hermite], lo: DVec3, hi: DVec3) -> (DVec3, DVec3) {
        let q = Qef::of(hs);
        (q.solve(lo, hi).0, q.mean(lo, hi))
    }

    #[test]
    fn eigen_rebuilds_the_matrix() {
        let m = [[4.0, 1.0, -2.0], [1.0, 2.0, 0.5], [-2.0, 0.5, 3.0]];
        let (l, v) = eigen(m);
        for i in 0..3 {
            for j in 0..3 {
                let r: f64 = (0..3).map(|k| v[i][k] * l[k] * v[j][k]).sum();
                assert!((r - m[i][j]).abs() < 1e-12, "{i},{j}: {r} vs {}", m[i][j]);
            }
        }
    }

    #[test]
    fn three_planes_meet_at_the_corner_and_one_plane_keeps_the_mean() {
        let h = |p: [f64; 3], n: [f64; 3]| Hermite {
            p: DVec3::from(p),
            n: DVec3::from(n),
        };
        let corner = [
            h([0.3, 0.9, 0.9], [1.0, 0.0, 0.0]),
            h([0.9, 0.3, 0.9], [0.0, 1.0, 0.0]),
            h([0.9, 0.9, 0.3], [0.0, 0.0, 1.0]),
        ];
        let x = place(&corner, DVec3::ZERO, DVec3::ONE).0;
        assert!((x - DVec3::splat(0.3)).length() < 1e-12, "{x}");
        let (_, rms) = Qef::of(&corner).solve(DVec3::ZERO, DVec3::ONE);
        assert!(rms < 1e-9, "{rms}");
        // Off the corner by 0.1 in x only: one plane of three is 0.1 away.
        let (_, rms) = Qef::of(&corner).solve(DVec3::new(0.4, 0.0, 0.0), DVec3::ONE);
        assert!((rms - 0.1 / 3f64.sqrt()).abs() < 1e-9, "{rms}");
        let flat = [
            h([0.2, 0.1, 0.5], [0.0, 0.0, 1.0]),
            h([0.8, 0.7, 0.5], [0.0, 0.0, 1.0]),
        ];
        let x = place(&flat, DVec3::ZERO, DVec3::ONE).0;
        assert!((x - DVec3::new(0.5, 0.4, 0.5)).length() < 1e-12, "{x}");
        // A vertex never leaves its cell.
        let far = [
            h([0.5, 0.5, 0.5], [1.0, 0.0, 0.0]),
            h([0.5, 0.5, 0.5], [0.99, 0.141, 0.0]),
        ];
        let x = place(&far, DVec3::ZERO, DVec3::ONE).0;
        assert!(x.cmpge(DVec3::ZERO).all() && x.cmple(DVec3::ONE).all());
    }
}
