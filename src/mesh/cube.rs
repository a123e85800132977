//! One cube's combinatorics: its corners, edges and faces, and for each of the 256 sign patterns of
//! its corners the surface's components inside it.
//!
//! Corner `c` is at `(c & 1, c >> 1 & 1, c >> 2 & 1)`. Edge `4a + k` runs along axis `a` from the
//! corner whose other two coordinates are the bits of `k` (the lower axis first). A component is a
//! cycle of sign-changing edges, joined across each face by the face's segments: a face with two
//! sign changes has one segment; a face with four (an ambiguous face) has one segment around each
//! inside corner, so that its inside corners are kept apart. The rule depends on the face's own
//! four signs only, so the two cells that share a face always cut it the same way. Each
//! sign-changing edge lies on two faces, so the segments join the edges into cycles: the faces of a
//! polygon of marching cubes, which dual contouring gives one vertex each.

use std::sync::OnceLock;

/// A corner's offset in the cube, per axis.
pub fn corner(c: usize) -> [u32; 3] {
    [(c & 1) as u32, (c >> 1 & 1) as u32, (c >> 2 & 1) as u32]
}

/// The corner with these offsets.
fn corner_at(p: [u32; 3]) -> usize {
    (p[0] | p[1] << 1 | p[2] << 2) as usize
}

/// Edge `e`'s two corners, lower first.
pub fn edge_corners(e: usize) -> (usize, usize) {
    let (a, k) = (e / 4, e % 4);
    let (b, c) = ((a + 1) % 3, (a + 2) % 3);
    let (lo, hi) = (b.min(c), b.max(c));
    let mut p = [0u32; 3];
    p[lo] = (k & 1) as u32;
    p[hi] = (k >> 1 & 1) as u32;
    let from = corner_at(p);
    (from, from | 1 << a)
}

/// The edge along `axis` that starts at corner offsets `p` (whose `axis` coordinate is 0).
pub fn edge_from(axis: usize, p: [u32; 3]) -> usize {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    let (lo, hi) = (b.min(c), b.max(c));
    axis * 4 + (p[lo] | p[hi] << 1) as usize
}

/// The four corners of face (axis, side), in order around it.
fn face_corners(axis: usize, side: u32) -> [usize; 4] {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    [(0, 0), (1, 0), (1, 1), (0, 1)].map(|(u, v)| {
        let mut p = [0u32; 3];
        p[axis] = side;
        p[b] = u;
        p[c] = v;
        corner_at(p)
    })
}

/// The edge between two corners that differ in one coordinate.
fn edge_between(c0: usize, c1: usize) -> usize {
    let (lo, hi) = (c0.min(c1), c0.max(c1));
    let axis = (hi ^ lo).trailing_zeros() as usize;
    edge_from(axis, corner(lo))
}

/// Whether a corner is inside, in a sign pattern (bit `c` set: corner `c` is inside).
pub fn inside(signs: u8, c: usize) -> bool {
    signs >> c & 1 == 1
}

/// The segments that cut face (axis, side) under `signs`: pairs of sign-changing edges.
pub fn face_segments(signs: u8, axis: usize, side: u32) -> Vec<(usize, usize)> {
    let cs = face_corners(axis, side);
    let edges: Vec<usize> = (0..4)
        .filter(|&i| inside(signs, cs[i]) != inside(signs, cs[(i + 1) % 4]))
        .map(|i| edge_between(cs[i], cs[(i + 1) % 4]))
        .collect();
    match edges.len() {
        2 => vec![(edges[0], edges[1])],
        4 => (0..4)
            .filter(|&i| inside(signs, cs[i]))
            .map(|i| {
                (
                    edge_between(cs[(i + 3) % 4], cs[i]),
                    edge_between(cs[i], cs[(i + 1) % 4]),
                )
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// The surface's components in one cell for one sign pattern.
#[derive(Clone, Debug, Default)]
pub struct Pattern {
    /// Each component's edges.
    pub components: Vec<Vec<usize>>,
    /// Per edge, its component (`u8::MAX` where the edge has no sign change).
    pub component_of: [u8; 12],
}

/// The components of all 256 sign patterns, made once.
pub fn patterns() -> &'static [Pattern; 256] {
    static TABLE: OnceLock<Box<[Pattern; 256]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let v: Vec<Pattern> = (0..=255u8).map(pattern).collect();
        Box::new(v.try_into().expect("256 patterns"))
    })
}

fn pattern(signs: u8) -> Pattern {
    // Each sign-changing edge's two neighbours along the cycle, one per face it lies on.
    let mut next: [Vec<usize>; 12] = Default::default();
    for axis in 0..3 {
        for side in 0..2 {
            for (a, b) in face_segments(signs, axis, side) {
                next[a].push(b);
                next[b].push(a);
            }
        }
    }
    let mut p = Pattern {
        components: Vec::new(),
        component_of: [u8::MAX; 12],
    };
    for start in 0..12 {
        if next[start].is_empty() || p.component_of[start] != u8::MAX {
            continue;
        }
        let id = p.components.len() as u8;
        let mut cycle = Vec::new();
        let (mut prev, mut at) = (usize::MAX, start);
        loop {
            p.component_of[at] = id;
            cycle.push(at);
            let n = if next[at][0] != prev || next[at].len() < 2 {
                next[at][0]
            } else {
                next[at][1]
            };
            prev = at;
            at = n;
            if at == start {
                break;
            }
        }
        p.components.push(cycle);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_sign_changing_edge_is_in_one_cycle_and_cycles_close() {
        for (signs, p) in patterns().iter().enumerate() {
            for e in 0..12 {
                let (a, b) = edge_corners(e);
                let changes = inside(signs as u8, a) != inside(signs as u8, b);
                assert_eq!(
                    p.component_of[e] != u8::MAX,
                    changes,
                    "pattern {signs} edge {e}"
                );
            }
            let total: usize = p.components.iter().map(Vec::len).sum();
            assert_eq!(
                total,
                p.component_of.iter().filter(|&&c| c != u8::MAX).count()
            );
            for c in &p.components {
                assert!(c.len() >= 3, "pattern {signs}: a cycle of {}", c.len());
            }
        }
    }

    #[test]
    fn known_patterns_have_the_components_of_marching_cubes() {
        let count = |s: u8| patterns()[s as usize].components.len();
        assert_eq!(count(0), 0);
        assert_eq!(count(255), 0);
        assert_eq!(count(0b0000_0001), 1, "one corner");
        assert_eq!(count(0b0000_0011), 1, "one edge");
        // Two inside corners across a face's diagonal: the face keeps them apart.
        assert_eq!(count(0b0000_1001), 2);
        // Two outside corners across a face's diagonal: the inside joins across it.
        assert_eq!(count(!0b0000_1001), 1);
        // Opposite corners of the cube.
        assert_eq!(count(0b1000_0001), 2);
        assert_eq!(count(0b0111_1110), 2);
    }

    #[test]
    fn edges_and_their_corners_agree() {
        for e in 0..12 {
            let (a, b) = edge_corners(e);
            assert_eq!(b ^ a, 1 << (e / 4));
            assert_eq!(edge_from(e / 4, corner(a)), e);
            assert_eq!(edge_between(a, b), e);
        }
    }
}
