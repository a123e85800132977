//! LIBRARY.md §4: space mappings. A space mapping overwrites components 0..2 of its point array (the
//! inverse mapping of the point) and returns 1; all new components are computed from the old ones before
//! any is stored.

use super::num::{Mem, Num};
use super::{at3, get3, put3, sq, EPS};

/// hfScale3D(xt, sx, sy, sz).
pub fn scale3d<N: Num, M: Mem<N>>(m: &mut M, xt: M::Arr, sx: N, sy: N, sz: N) -> N {
    let [x, y, z] = get3(m, xt);
    put3(m, xt, [x / sx, y / sy, z / sz]);
    N::lit(1.0)
}

/// hfShift3D(xt, dx, dy, dz): the object moves by +d.
pub fn shift3d<N: Num, M: Mem<N>>(m: &mut M, xt: M::Arr, dx: N, dy: N, dz: N) -> N {
    let [x, y, z] = get3(m, xt);
    put3(m, xt, [x - dx, y - dy, z - dz]);
    N::lit(1.0)
}

/// The (p, q) → (p·ct + q·st, −p·st + q·ct) rotation shared by hfRotate3D* and hfTwist*.
fn rot2<N: Num>(p: N, q: N, theta: N) -> (N, N) {
    let ct = theta.cos();
    let st = theta.sin();
    (p * ct + q * st, -p * st + q * ct)
}

/// Rotates the two coordinates across `axis` by `theta`: (y, z) for x, (z, x) for y, (x, y) for z.
fn rotate_across<N: Num>(axis: usize, p: [N; 3], theta: N) -> [N; 3] {
    let [x, y, z] = p;
    match axis {
        0 => {
            let (y2, z2) = rot2(y, z, theta);
            [x, y2, z2]
        }
        1 => {
            let (z2, x2) = rot2(z, x, theta);
            [x2, y, z2]
        }
        _ => {
            let (x2, y2) = rot2(x, y, theta);
            [x2, y2, z]
        }
    }
}

/// hfRotate3DX/Y/Z(xt, θ).
pub fn rotate3d<N: Num, M: Mem<N>>(m: &mut M, axis: usize, xt: M::Arr, theta: N) -> N {
    let p = get3(m, xt);
    put3(m, xt, rotate_across(axis, p, theta));
    N::lit(1.0)
}

/// hfStretch3D(xt, x0, sx, sy, sz): scaling about the point `x0`.
pub fn stretch3d<N: Num, M: Mem<N>>(m: &mut M, xt: M::Arr, x0: M::Arr, sx: N, sy: N, sz: N) -> N {
    let [x, y, z] = get3(m, xt);
    let i0 = m.idx(0);
    let [o0, o1, o2] = at3(m, x0, i0);
    put3(
        m,
        xt,
        [o0 + (x - o0) / sx, o1 + (y - o1) / sy, o2 + (z - o2) / sz],
    );
    N::lit(1.0)
}

/// hfTwistX/Y/Z(xt, p1, p2, θ1, θ2): the angle is linear in the axis coordinate u, from θ1 at p1 to θ2
/// at p2, not clamped.
pub fn twist<N: Num, M: Mem<N>>(
    m: &mut M,
    axis: usize,
    xt: M::Arr,
    p1: N,
    p2: N,
    th1: N,
    th2: N,
) -> N {
    let p = get3(m, xt);
    let t = (p[axis] - p1) / (p2 - p1);
    let angle = (N::lit(1.0) - t) * th1 + t * th2;
    put3(m, xt, rotate_across(axis, p, angle));
    N::lit(1.0)
}

/// hfTaperX/Y/Z(xt, p1, p2, s1, s2): scales the two coordinates across the axis by a factor linear in
/// the axis coordinate between p1 and p2, constant outside.
pub fn taper<N: Num, M: Mem<N>>(
    m: &mut M,
    axis: usize,
    xt: M::Arr,
    p1: N,
    p2: N,
    s1: N,
    s2: N,
) -> N {
    let p = get3(m, xt);
    let u = p[axis];
    let t = (u - p1) / (p2 - p1);
    let inner = (N::lit(1.0) - t) * s1 + t * s2;
    let scale = N::select(u.lt(p1), s1, N::select(u.gt(p2), s2, inner));
    // A near-zero scale is replaced by 1: a discontinuity, but that is what the original does.
    let sc = N::select(scale.abs().lt(N::lit(EPS)), N::lit(1.0), scale);
    let mut q = p;
    for (k, v) in q.iter_mut().enumerate() {
        if k != axis {
            *v = *v / sc;
        }
    }
    put3(m, xt, q);
    N::lit(1.0)
}

/// hfSpaceMapCubic/Exp(xt, source, target, b): groups `i = 0, 3, 6, … < len(source)` are applied one
/// after the other, each to the point as already moved. `cubic` picks the fall-off: cubic and zero
/// beyond distance 1 (in units of b), else Gaussian and always applied.
pub fn space_map<N: Num, M: Mem<N>>(
    m: &mut M,
    cubic: bool,
    xt: M::Arr,
    source: M::Arr,
    target: M::Arr,
    b: M::Arr,
) -> N {
    let n = m.groups(source, 3);
    m.repeat(n, [], |m, g, []| {
        let i = m.idx_affine(g, 3, 0);
        let p = get3(m, xt);
        let tg = at3(m, target, i);
        let sr = at3(m, source, i);
        let bb = at3(m, b, i);
        let one = N::lit(1.0);
        let dt = [tg[0] - sr[0], tg[1] - sr[1], tg[2] - sr[2]];
        let u = [
            (p[0] - tg[0]) / (bb[0] * (one + (dt[0] * dt[0]).sqrt())),
            (p[1] - tg[1]) / (bb[1] * (one + (dt[1] * dt[1]).sqrt())),
            (p[2] - tg[2]) / (bb[2] * (one + (dt[2] * dt[2]).sqrt())),
        ];
        let w2 = sq(u[0]) + sq(u[1]) + sq(u[2]);
        let (apply, w) = if cubic {
            let r = w2.sqrt();
            (r.le(one), (one - r) * (one - r) * (one - r) / (one + r))
        } else {
            (N::truth(true), (-w2).exp())
        };
        let moved = [p[0] - w * dt[0], p[1] - w * dt[1], p[2] - w * dt[2]];
        put3(m, xt, [0, 1, 2].map(|k| N::select(apply, moved[k], p[k])));
        []
    });
    N::lit(1.0)
}
