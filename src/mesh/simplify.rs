//! Merging cells: where the vertices of a block of 2×2×2 cells (then 4×4×4, ...) fit one point within
//! a tenth of a finest cell (their QEFs summed), they become that point, and the triangles between
//! them go. A merge is kept only if it leaves the mesh as it was topologically: the new vertex's
//! edges each in two triangles, run both ways, its triangles one fan, and the Euler characteristic
//! unchanged (so no handle closes and no sheet is pinched). Flat and gently curved parts lose most of
//! their triangles; sharp edges and corners keep theirs, because a block across them has a large
//! error.

use super::contour::{Origin, Qef};
use super::{Grid, Mesh};
use glam::DVec3;
use std::collections::HashMap;

/// Blocks up to 2^LEVELS finest cells a side merge.
const LEVELS: u32 = 3;

/// The RMS distance from the merged point to its crossings' planes that a merge may leave, in finest
/// cells.
const TOLERANCE: f64 = 0.1;

pub(super) fn merge(m: &mut Mesh, means: &mut Vec<DVec3>, origins: &[Origin], grid: &Grid) {
    let n = m.vertices.len();
    let mut alive = vec![true; n];
    // A vertex's finest cell; a merged vertex keeps its first member's, which is in the block.
    let cell = |v: usize| origins[v].map(|(c, _)| c);
    let mut qef: Vec<Qef> = origins
        .iter()
        .map(|o| o.map_or(Qef::default(), |(_, q)| q))
        .collect();
    let mut dead_triangle = vec![false; m.triangles.len()];
    let mut around: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (t, tri) in m.triangles.iter().enumerate() {
        for &v in tri {
            around[v as usize].push(t as u32);
        }
    }
    let tolerance = TOLERANCE * grid.cell;
    for level in 1..=LEVELS {
        let mut groups: Vec<(u64, u32)> = (0..n)
            .filter(|&v| alive[v])
            .filter_map(|v| cell(v).map(|c| (super::key(c.map(|x| x >> level)), v as u32)))
            .collect();
        groups.sort_unstable();
        for block in groups.chunk_by(|a, b| a.0 == b.0).filter(|b| b.len() > 1) {
            let g: Vec<u32> = block.iter().map(|g| g.1).collect();
            let mut q = Qef::default();
            for &v in &g {
                q += qef[v as usize];
            }
            let c = cell(g[0] as usize).expect("a cell vertex");
            let corner = c.map(|x| x >> level << level);
            let (lo, hi) = grid.cell_box(corner, 1 << level);
            let (x, rms) = q.solve(lo, hi);
            if rms > tolerance {
                continue;
            }
            let Some(kept) = collapse(m, &around, &dead_triangle, &g) else {
                continue;
            };
            let v0 = g[0];
            let mut fan = Vec::new();
            for (t, tri) in kept {
                match tri {
                    Some(tri) => {
                        m.triangles[t as usize] = tri;
                        fan.push(t);
                    }
                    None => dead_triangle[t as usize] = true,
                }
            }
            for &v in &g[1..] {
                alive[v as usize] = false;
                around[v as usize] = Vec::new();
            }
            around[v0 as usize] = fan;
            m.vertices[v0 as usize] = x;
            means[v0 as usize] = q.mean(lo, hi);
            qef[v0 as usize] = q;
        }
    }
    // Drop the merged vertices and the triangles that went, renumbering the rest.
    let mut index = vec![u32::MAX; n];
    let mut next = 0u32;
    for v in 0..n {
        if alive[v] {
            index[v] = next;
            m.vertices[next as usize] = m.vertices[v];
            means[next as usize] = means[v];
            next += 1;
        }
    }
    m.vertices.truncate(next as usize);
    means.truncate(next as usize);
    let triangles = std::mem::take(&mut m.triangles);
    m.triangles = triangles
        .into_iter()
        .zip(dead_triangle)
        .filter(|(_, dead)| !dead)
        .map(|(t, _)| t.map(|v| index[v as usize]))
        .collect();
}

/// The triangles around the group `g` after merging it into its first vertex (`None` for one that
/// degenerates), if the merge keeps the mesh's topology.
#[allow(clippy::type_complexity)]
fn collapse(
    m: &Mesh,
    around: &[Vec<u32>],
    dead: &[bool],
    g: &[u32],
) -> Option<Vec<(u32, Option<[u32; 3]>)>> {
    let v0 = g[0];
    let in_g = |v: u32| g.contains(&v);
    let mut ts: Vec<u32> = g
        .iter()
        .flat_map(|&v| around[v as usize].iter().copied())
        .filter(|&t| !dead[t as usize])
        .collect();
    ts.sort_unstable();
    ts.dedup();
    // Edges touching the group before, and the new vertex's after.
    let edge = |a: u32, b: u32| (a.min(b), a.max(b));
    let mut before = HashMap::new();
    let mut after: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    let mut out = Vec::with_capacity(ts.len());
    let mut removed = 0i64;
    let mut faces = Vec::new();
    for &t in &ts {
        let tri = m.triangles[t as usize];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if in_g(a) || in_g(b) {
                before.insert(edge(a, b), ());
            }
        }
        let mapped = tri.map(|v| if in_g(v) { v0 } else { v });
        if mapped[0] == mapped[1] || mapped[1] == mapped[2] || mapped[0] == mapped[2] {
            out.push((t, None));
            removed += 1;
            continue;
        }
        for k in 0..3 {
            let (a, b) = (mapped[k], mapped[(k + 1) % 3]);
            if a == v0 || b == v0 {
                let e = after.entry(edge(a, b)).or_insert((0, 0));
                if a < b {
                    e.0 += 1;
                } else {
                    e.1 += 1;
                }
            }
        }
        let mut sorted = mapped;
        sorted.sort_unstable();
        faces.push(sorted);
        out.push((t, Some(mapped)));
    }
    // Each new edge in two triangles, once each way.
    if after.values().any(|&(f, b)| f != 1 || b != 1) {
        return None;
    }
    // No triangle twice.
    faces.sort_unstable();
    if faces.windows(2).any(|w| w[0] == w[1]) {
        return None;
    }
    // One fan around the new vertex: its link is one cycle.
    let mut next: HashMap<u32, u32> = HashMap::new();
    for (_, tri) in &out {
        if let Some(t) = tri {
            let k = (0..3).find(|&k| t[k] == v0).expect("the fan's vertex");
            next.insert(t[(k + 1) % 3], t[(k + 2) % 3]);
        }
    }
    let start = *next.keys().next()?;
    let (mut at, mut steps) = (start, 0);
    loop {
        at = *next.get(&at)?;
        steps += 1;
        if at == start || steps > next.len() {
            break;
        }
    }
    if at != start || steps != next.len() {
        return None;
    }
    // The Euler characteristic V − E + F stays.
    let dv = -(g.len() as i64 - 1);
    let de = after.len() as i64 - before.len() as i64;
    if dv - de - removed != 0 {
        return None;
    }
    Some(out)
}
