//! What a mesh is: closed, manifold, consistently oriented, its volume, and whether it cuts itself.
//! The CLI reports the first ones after every export; the tests check all of them.

use super::Mesh;
use glam::DVec3;
use rayon::prelude::*;

/// A mesh's topology and volume.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Report {
    /// Edges in one triangle only.
    pub boundary_edges: usize,
    /// Edges in more than two triangles.
    pub non_manifold_edges: usize,
    /// Edges whose two triangles run them the same way.
    pub misoriented_edges: usize,
    /// Vertices whose triangles don't form one fan (two sheets that meet at a point).
    pub non_manifold_vertices: usize,
    /// Triangles that name a vertex twice.
    pub degenerate: usize,
    /// The enclosed volume (divergence theorem), positive for outward triangles.
    pub volume: f64,
}

impl Report {
    /// Every edge in exactly two triangles.
    pub fn closed(&self) -> bool {
        self.boundary_edges == 0 && self.non_manifold_edges == 0 && self.degenerate == 0
    }

    /// Closed, with one fan at every vertex and every edge run both ways.
    pub fn manifold(&self) -> bool {
        self.closed() && self.misoriented_edges == 0 && self.non_manifold_vertices == 0
    }
}

/// `N triangles, M vertices, …; closed and manifold` (or what is wrong), and the pairs of triangles
/// that still cross, if any: what the CLI prints and the IDE's status bar shows after an export. Also
/// whether the mesh is closed and manifold.
pub fn summary(m: &Mesh, seconds: f64) -> (String, bool) {
    let r = report(m);
    let mut shape = if m.triangles.is_empty() {
        "empty: nothing in the box is inside".to_string()
    } else if r.manifold() {
        "closed and manifold".to_string()
    } else {
        format!(
            "NOT closed and manifold: {} open, {} non-manifold and {} flipped edges, {} pinched \
             vertices",
            r.boundary_edges, r.non_manifold_edges, r.misoriented_edges, r.non_manifold_vertices
        )
    };
    shape += &match m.crossings {
        0 => ", no self-intersections".to_string(),
        n => format!(
            ", but {n} pairs of triangles cross (surfaces closer than a cell: a finer --max-depth \
             parts them)"
        ),
    };
    let cell = m.grid.map_or(0.0, |g| g.cell);
    (
        format!(
            "{} triangles, {} vertices, cell {cell:.4}, {seconds:.2} s, volume {:.6}; {shape}",
            m.triangles.len(),
            m.vertices.len(),
            r.volume
        ),
        r.manifold(),
    )
}

pub fn report(m: &Mesh) -> Report {
    let mut r = Report {
        volume: m
            .triangles
            .par_iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.vertices[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum(),
        ..Report::default()
    };
    r.degenerate = m
        .triangles
        .iter()
        .filter(|t| t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        .count();
    // Half-edges, grouped by their undirected edge.
    let mut half: Vec<(u64, bool)> = m
        .triangles
        .par_iter()
        .flat_map_iter(|t| {
            (0..3).map(move |k| {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                (u64::from(a.min(b)) << 32 | u64::from(a.max(b)), a < b)
            })
        })
        .collect();
    half.par_sort_unstable();
    for e in half.chunk_by(|a, b| a.0 == b.0) {
        match e.len() {
            1 => r.boundary_edges += 1,
            2 if e[0].1 == e[1].1 => r.misoriented_edges += 1,
            2 => {}
            _ => r.non_manifold_edges += 1,
        }
    }
    // Each vertex's link: the edges opposite it, which must form one cycle.
    let mut link: Vec<(u32, u32, u32)> = m
        .triangles
        .par_iter()
        .flat_map_iter(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3], t[(k + 2) % 3])))
        .collect();
    link.par_sort_unstable();
    r.non_manifold_vertices = link
        .chunk_by(|a, b| a.0 == b.0)
        .filter(|l| !one_cycle(l))
        .count();
    r
}

/// Whether a vertex's link edges (sorted by their start) chain into one cycle through them all.
fn one_cycle(edges: &[(u32, u32, u32)]) -> bool {
    let next = |from: u32| {
        let k = edges.partition_point(|e| e.1 < from);
        (k < edges.len() && edges[k].1 == from && (k + 1 == edges.len() || edges[k + 1].1 != from))
            .then(|| edges[k].2)
    };
    let start = edges[0].1;
    let mut at = start;
    for _ in 0..edges.len() {
        match next(at) {
            Some(n) => at = n,
            None => return false,
        }
    }
    at == start && {
        // The walk came back after exactly as many steps as there are edges; it must not have come
        // back sooner.
        let mut at = next(start).unwrap_or(start);
        let mut steps = 1;
        while at != start {
            at = next(at).unwrap_or(start);
            steps += 1;
        }
        steps == edges.len()
    }
}

/// Pairs of triangles that cross each other: triangles that share no vertex and intersect, or that
/// share one vertex and the edge of one opposite it passes through the other. Triangles that share
/// an edge are neighbours and are not tested.
pub fn self_intersections(m: &Mesh) -> usize {
    crossing_pairs(m).len()
}

/// The pairs of triangles that [`self_intersections`] counts, each once, lower index first.
pub fn crossing_pairs(m: &Mesh) -> Vec<(u32, u32)> {
    if m.triangles.is_empty() {
        return Vec::new();
    }
    let tri = |i: usize| m.triangles[i].map(|v| m.vertices[v as usize]);
    // A grid twice as coarse as the mean triangle, as a sorted list of (cell, triangle): each
    // triangle is listed in every cell its box meets, and pairs are tested within a cell.
    let size = 2.0
        * m.triangles
            .par_iter()
            .enumerate()
            .map(|(i, _)| {
                let [a, b, c] = tri(i);
                (a.max(b).max(c) - a.min(b).min(c)).max_element()
            })
            .sum::<f64>()
        / m.triangles.len() as f64;
    let size = if size > 0.0 { size } else { 1.0 };
    let cell = |p: DVec3| (p / size).floor().as_i64vec3();
    let mut listed: Vec<(u64, u32)> = (0..m.triangles.len())
        .into_par_iter()
        .flat_map_iter(|i| {
            let [a, b, c] = tri(i);
            let (lo, hi) = (cell(a.min(b).min(c)), cell(a.max(b).max(c)));
            let key = |x: i64, y: i64, z: i64| {
                // 21 bits a coordinate, wrapped: a collision only tests a pair more.
                (x as u64 & 0x1f_ffff) | (y as u64 & 0x1f_ffff) << 21 | (z as u64 & 0x1f_ffff) << 42
            };
            (lo.x..=hi.x).flat_map(move |x| {
                (lo.y..=hi.y)
                    .flat_map(move |y| (lo.z..=hi.z).map(move |z| (key(x, y, z), i as u32)))
            })
        })
        .collect();
    listed.par_sort_unstable();
    let groups: Vec<&[(u64, u32)]> = listed
        .chunk_by(|a, b| a.0 == b.0)
        .filter(|g| g.len() > 1)
        .collect();
    let eps = 1e-9 * size;
    let mut pairs: Vec<(u32, u32)> = groups
        .par_iter()
        .flat_map_iter(|g| {
            let mut found = Vec::new();
            for (k, &(_, i)) in g.iter().enumerate() {
                for &(_, j) in &g[k + 1..] {
                    let (ti, tj) = (m.triangles[i as usize], m.triangles[j as usize]);
                    let shared = ti.iter().filter(|v| tj.contains(v)).count();
                    let hit = match shared {
                        0 => tri_tri(tri(i as usize), tri(j as usize), eps),
                        1 => {
                            let opposite = |t: [u32; 3], o: [u32; 3]| {
                                let k = (0..3).find(|&k| o.contains(&t[k])).expect("shared");
                                (
                                    m.vertices[t[(k + 1) % 3] as usize],
                                    m.vertices[t[(k + 2) % 3] as usize],
                                )
                            };
                            let (a, b) = opposite(ti, tj);
                            let (c, d) = opposite(tj, ti);
                            segment_hits(a, b, tri(j as usize), eps)
                                || segment_hits(c, d, tri(i as usize), eps)
                        }
                        _ => false,
                    };
                    if hit {
                        found.push((i.min(j), i.max(j)));
                    }
                }
            }
            found
        })
        .collect();
    pairs.par_sort_unstable();
    pairs.dedup();
    pairs
}

/// Whether segment a–b passes through the inside of triangle t (Möller–Trumbore).
fn segment_hits(a: DVec3, b: DVec3, t: [DVec3; 3], eps: f64) -> bool {
    let d = b - a;
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() <= eps * eps * eps {
        return false;
    }
    let s = a - t[0];
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = d.dot(q) / det;
    let w = e2.dot(q) / det;
    let tol = 1e-9;
    u > tol && v > tol && u + v < 1.0 - tol && w > tol && w < 1.0 - tol
}

/// Whether two triangles that share no vertex cross: where they do (and are not coplanar), their
/// common segment ends on an edge of one inside the other, so one of the six edges pierces the other
/// triangle. Edge tests stay exact where the planes are nearly parallel, which the interval test on
/// the planes' common line does not.
fn tri_tri(a: [DVec3; 3], b: [DVec3; 3], eps: f64) -> bool {
    let lo = |t: &[DVec3; 3]| t[0].min(t[1]).min(t[2]);
    let hi = |t: &[DVec3; 3]| t[0].max(t[1]).max(t[2]);
    if lo(&a).cmpgt(hi(&b) + eps).any() || lo(&b).cmpgt(hi(&a) + eps).any() {
        return false;
    }
    (0..3).any(|k| segment_hits(a[k], a[(k + 1) % 3], b, eps))
        || (0..3).any(|k| segment_hits(b[k], b[(k + 1) % 3], a, eps))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> Mesh {
        Mesh {
            vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
            ..Mesh::default()
        }
    }

    #[test]
    fn a_tetrahedron_is_closed_and_manifold_with_its_volume() {
        let r = report(&tetra());
        assert!(r.manifold(), "{r:?}");
        assert!((r.volume - 1.0 / 6.0).abs() < 1e-15);
        assert_eq!(self_intersections(&tetra()), 0);
    }

    #[test]
    fn holes_flips_and_pinches_are_found() {
        let mut open = tetra();
        open.triangles.pop();
        assert_eq!(report(&open).boundary_edges, 3);
        let mut flipped = tetra();
        flipped.triangles[3] = [1, 3, 2];
        assert_eq!(report(&flipped).misoriented_edges, 3);
        // Two tetrahedra that share one vertex: closed, but not manifold there.
        let mut two = tetra();
        let off = DVec3::splat(-1.0);
        two.vertices
            .extend([off + DVec3::X, off + DVec3::Y, off + DVec3::Z]);
        two.triangles
            .extend([[0, 5, 4], [0, 4, 6], [0, 6, 5], [4, 5, 6]]);
        let r = report(&two);
        assert!(r.closed() && !r.manifold(), "{r:?}");
        assert_eq!(r.non_manifold_vertices, 1);
    }

    #[test]
    fn crossing_triangles_are_found() {
        let m = Mesh {
            vertices: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0),
                DVec3::new(0.0, 2.0, 0.0),
                DVec3::new(0.5, 0.5, -1.0),
                DVec3::new(0.5, 0.5, 1.0),
                DVec3::new(1.5, 1.5, 1.0),
            ],
            triangles: vec![[0, 1, 2], [3, 4, 5]],
            ..Mesh::default()
        };
        assert_eq!(self_intersections(&m), 1);
        let mut apart = m.clone();
        apart.vertices[3].z = 0.5;
        assert_eq!(self_intersections(&apart), 0);
        // Sharing a vertex, with the other's far edge through it.
        let shared = Mesh {
            vertices: m.vertices[..5].to_vec(),
            triangles: vec![[0, 1, 2], [0, 3, 4]],
            ..Mesh::default()
        };
        assert_eq!(self_intersections(&shared), 1);
    }
}
