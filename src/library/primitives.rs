//! LIBRARY.md §1: core primitives.

use super::num::{Mem, Num};
use super::{at3, get3, guard, rel, sq, EPS, S13};

/// The point `x` as three values and whether it has exactly three (the "chk" test).
pub(super) fn point<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr) -> (N::Bool, [N; 3]) {
    let ok = m.has_len(x, 3);
    let z = m.idx(0);
    (ok, at3(m, x, z))
}

/// Whether any of `vals` has `|v| < EPS` (the library's guard against a zero radius).
pub(super) fn any_tiny<N: Num>(vals: &[N]) -> N::Bool {
    let mut bad = N::truth(false);
    for &v in vals {
        bad = N::or(bad, v.abs().lt(N::lit(EPS)));
    }
    bad
}

/// hfSphere(x, c, R).
pub fn sphere<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, c: M::Arr, r: N) -> N {
    let (ok, p) = point(m, x);
    let [xt, yt, zt] = rel(m, p, c);
    guard(ok, r * r - sq(xt) - sq(yt) - sq(zt), S13)
}

/// hfEllipsoid(x, c, a, b, c3).
pub fn ellipsoid<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, c: M::Arr, a: N, b: N, c3: N) -> N {
    let (ok, p) = point(m, x);
    let ok = N::and(ok, N::not(any_tiny(&[a, b, c3])));
    let [xt, yt, zt] = rel(m, p, c);
    let u = xt / a;
    let v = yt / b;
    let w = zt / c3;
    guard(ok, N::lit(1.0) - sq(u) - sq(v) - sq(w), S13)
}

/// hfCylinderX/Y/Z(x, c, R): `axis` is the coordinate along the cylinder.
pub fn cylinder<N: Num, M: Mem<N>>(m: &mut M, axis: usize, x: M::Arr, c: M::Arr, r: N) -> N {
    let (ok, p) = point(m, x);
    let d = rel(m, p, c);
    // The two coordinates across the axis, in increasing order, as the code subtracts them.
    let (i, j) = across(axis);
    guard(ok, r * r - sq(d[i]) - sq(d[j]), S13)
}

/// The two coordinates across `axis` (0, 1, 2 for x, y, z), in increasing order.
fn across(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// hfEllCylX/Y/Z(x, c, a, b): `1 − (p/a)² − (q/b)²` across the axis.
pub fn ell_cyl<N: Num, M: Mem<N>>(m: &mut M, axis: usize, x: M::Arr, c: M::Arr, a: N, b: N) -> N {
    let (ok, p) = point(m, x);
    let ok = N::and(ok, N::not(any_tiny(&[a, b])));
    let d = rel(m, p, c);
    let (i, j) = across(axis);
    let u = d[i] / a;
    let v = d[j] / b;
    guard(ok, N::lit(1.0) - sq(u) - sq(v), S13)
}

/// hfTorusX/Y/Z(x, c, R, r0). The two coordinates across the axis are summed in the code's order: (z, y)
/// for X, (z, x) for Y, (x, y) for Z.
pub fn torus<N: Num, M: Mem<N>>(
    m: &mut M,
    axis: usize,
    x: M::Arr,
    c: M::Arr,
    big_r: N,
    r0: N,
) -> N {
    let (ok, p) = point(m, x);
    let d = rel(m, p, c);
    let (pp, qq) = match axis {
        0 => (d[2], d[1]),
        1 => (d[2], d[0]),
        _ => (d[0], d[1]),
    };
    let [xt, yt, zt] = d;
    let v = r0 * r0 - sq(xt) - sq(yt) - sq(zt) - big_r * big_r
        + N::lit(2.0) * big_r * (sq(pp) + sq(qq)).sqrt();
    // The same function as r0² − w² − (ρ − R)², without the dependency between −x² and 2R·ρ that
    // makes the interval of the original's form several times too wide: an interval takes both.
    let v = v.within(|| {
        let rho = (sq(pp) + sq(qq)).sqrt();
        let w = r0 * r0 - sq(d[axis.min(2)]) - sq(rho - big_r);
        (w, w)
    });
    guard(ok, v, S13)
}

/// hfConeX/Y/Z(x, c, R) and hfEllConeX/Y/Z(x, c, a, b): the double cone `w² − (p/a)² − (q/b)²` along
/// `axis` (no guard: a zero radius gives inf/NaN as in the original).
pub fn ell_cone<N: Num, M: Mem<N>>(m: &mut M, axis: usize, x: M::Arr, c: M::Arr, a: N, b: N) -> N {
    let (ok, p) = point(m, x);
    let d = rel(m, p, c);
    let (i, j) = across(axis);
    let u = d[i] / a;
    let v = d[j] / b;
    guard(ok, sq(d[axis]) - sq(u) - sq(v), S13)
}

/// hfBlock(x, v, dx, dy, dz): `v` is the min corner; zero edges are allowed, negative ones are not.
pub fn block<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, v: M::Arr, dx: N, dy: N, dz: N) -> N {
    let (ok, p) = point(m, x);
    let zero = N::lit(0.0);
    let negative = N::or(N::or(dx.lt(zero), dy.lt(zero)), dz.lt(zero));
    let ok = N::and(ok, N::not(negative));
    let i0 = m.idx(0);
    let [v0, v1, v2] = at3(m, v, i0);
    let sx = (p[0] - v0) * ((v0 + dx) - p[0]);
    let sy = (p[1] - v1) * ((v1 + dy) - p[1]);
    let sz = (p[2] - v2) * ((v2 + dz) - p[2]);
    // The code's ALPHA is always 0, so its `min` branch and `−2·ALPHA·…` term vanish exactly.
    let f = N::r_int(sx, sy);
    guard(ok, N::r_int(f, sz), S13)
}

/// hfSuperell(x, c, a, b, c3, s1, s2).
#[allow(clippy::too_many_arguments)]
pub fn superell<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    c: M::Arr,
    a: N,
    b: N,
    c3: N,
    s1: N,
    s2: N,
) -> N {
    let (ok, p) = point(m, x);
    let ok = N::and(ok, N::not(any_tiny(&[a, b, c3, s1, s2])));
    let [xt, yt, zt] = rel(m, p, c);
    let u = xt / a;
    let v = yt / b;
    let w = zt / c3;
    let e = N::lit(2.0) / s2;
    let f = N::lit(1.0)
        - (u.abs().powf(e) + v.abs().powf(e)).powf(s2 / s1)
        - w.abs().powf(N::lit(2.0) / s1);
    guard(ok, f, S13)
}

/// Element `i` of each of three coordinate arrays: a blob's centre.
fn centre<N: Num, M: Mem<N>>(m: &mut M, arrays: [M::Arr; 3], i: M::Idx) -> [N; 3] {
    arrays.map(|a| m.at(a, i))
}

/// hfBlobby(x, x0, y0, z0, a, b, T): N = len(x0); no length check of `x`.
#[allow(clippy::too_many_arguments)]
pub fn blobby<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    x0: M::Arr,
    y0: M::Arr,
    z0: M::Arr,
    a: M::Arr,
    b: M::Arr,
    t: N,
) -> N {
    // The code's `N < 1 → S13` cannot happen in HyperFun (declared sizes are ≥ 1) but can here.
    let empty = m.has_len(x0, 0);
    let [px, py, pz] = get3(m, x);
    let n = m.len(x0);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, i, [f]| {
        let [xi, yi, zi] = centre(m, [x0, y0, z0], i);
        let dx = px - xi;
        let dy = py - yi;
        let dz = pz - zi;
        let (ai, bi) = (m.at(a, i), m.at(b, i));
        [f + bi * (-ai * (sq(dx) + sq(dy) + sq(dz))).exp()]
    });
    N::select(empty, N::lit(S13), f - t)
}

/// hfMetaball(x, x0, y0, z0, b, d, T): N = len(x0); terms with `d[i] <= 0` are skipped.
#[allow(clippy::too_many_arguments)]
pub fn metaball<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    x0: M::Arr,
    y0: M::Arr,
    z0: M::Arr,
    b: M::Arr,
    d: M::Arr,
    t: N,
) -> N {
    let [px, py, pz] = get3(m, x);
    let n = m.len(x0);
    let [mb] = m.repeat(n, [N::lit(0.0)], |m, i, [mb]| {
        let di = m.at(d, i);
        let [xi, yi, zi] = centre(m, [x0, y0, z0], i);
        let bi = m.at(b, i);
        let dx = px - xi;
        let dy = py - yi;
        let dz = pz - zi;
        let r = (sq(dx) + sq(dy) + sq(dz)).sqrt();
        let rd = r / di;
        let one = N::lit(1.0);
        let near = || mb + bi * (one - N::lit(3.0) * rd * rd);
        let far = || mb + N::lit(1.5) * bi * (one - rd) * (one - rd);
        let term = || {
            N::select_with(r.le(di / N::lit(3.0)), near, || {
                N::select_with(r.lt(di), far, || mb)
            })
        };
        [N::select_with(di.gt(N::lit(0.0)), term, || mb)]
    });
    mb - t
}

/// hfSoft(x, x0, y0, z0, d, T): Wyvill's soft objects, N = len(x0).
#[allow(clippy::too_many_arguments)]
pub fn soft<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    x0: M::Arr,
    y0: M::Arr,
    z0: M::Arr,
    d: M::Arr,
    t: N,
) -> N {
    let [px, py, pz] = get3(m, x);
    let n = m.len(x0);
    let [s] = m.repeat(n, [N::lit(0.0)], |m, i, [s]| {
        let [xi, yi, zi] = centre(m, [x0, y0, z0], i);
        let dx = px - xi;
        let dy = py - yi;
        let dz = pz - zi;
        let r2 = sq(dx) + sq(dy) + sq(dz);
        let r4 = r2 * r2;
        let di = m.at(d, i);
        let d2 = di * di;
        let d4 = d2 * d2;
        // Accumulated as `s + 1 − … + … − …`, starting with (s + 1), as the C expression does.
        let inside = || {
            s + N::lit(1.0) - N::lit(22.0) * r2 / (N::lit(9.0) * d2)
                + N::lit(17.0) * r4 / (N::lit(9.0) * d4)
                - N::lit(4.0) * r4 * r2 / (N::lit(9.0) * d4 * d2)
        };
        let term = N::select_with(r2.sqrt().le(di), inside, || s);
        // With u = r²/d², the term is 1 − 22u/9 + 17u²/9 − 4u³/9 = c²(5 + 4c)/9 for c = 1 − u in
        // [0, 1], and 0 past d (c = 0): non-decreasing in c, so its range is its value at c's ends,
        // where the C form's four powers of one interval spread a box's value over several times
        // that. A point's value is rounded in about a dozen operations of numbers up to |s| + 5;
        // the bounds leave that much room.
        let term = term.within(|| {
            let u = r2 / d2;
            let live = N::and(u.lt(N::lit(1.0)), di.gt(N::lit(0.0)));
            let c = N::select(live, N::lit(1.0) - u, N::lit(0.0)).nonneg();
            let g = sq(c) * (N::lit(5.0) + N::lit(4.0) * c) / N::lit(9.0);
            let slack = N::lit(16.0) * N::epsilon() * (s.abs() + N::lit(5.0));
            (s + g - slack, s + g + slack)
        });
        [term]
    });
    s - t
}

/// hfNoiseG(x, amp, freq, phase): Gardner series (a perturbation to add to a shape, not a solid).
pub fn noise_g<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, amp: N, freq: N, phase: N) -> N {
    let (ok, p) = point(m, x);
    let ax = freq * p[0];
    let ay = freq * p[1];
    let az = freq * p[2];
    let sx = ax.sin();
    let sy = ay.sin();
    let sz = az.sin();
    let k = amp / N::lit(1.17);
    let nx = amp * sx + k * (ax / N::lit(1.35) + phase * sz).sin();
    let ny = amp * sy + k * (ay / N::lit(1.35) + phase * sx).sin();
    let nz = amp * sz + k * (az / N::lit(1.35) + phase * sy).sin();
    guard(ok, nx * ny * nz, S13)
}
