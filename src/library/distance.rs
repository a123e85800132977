//! LIBRARY.md §5 (other registered functions): the distance-based primitives and the SARDF blends. The
//! rest of §5 are twins (hfBezierVolume, hfSawtooth, hfDUni/hfDInt/hfDSub; ARCHITECTURE.md says why).

use super::num::{Mem, Num};
use super::primitives::{any_tiny, point};
use super::{at3, guard, rel, sq, S11, S11B, S13};

/// The distance from the axis and the coordinate along it, summed in the code's order: (z, y) for X,
/// (z, x) for Y, (x, y) for Z (or (y, z), (x, z), (x, y) for the tori).
fn polar<N: Num>(axis: usize, d: [N; 3], torus: bool) -> (N, N) {
    let [xt, yt, zt] = d;
    let rho = match (axis, torus) {
        (0, false) => zt * zt + yt * yt,
        (1, false) => zt * zt + xt * xt,
        (0, true) => yt * yt + zt * zt,
        (1, true) => xt * xt + zt * zt,
        _ => xt * xt + yt * yt,
    };
    (rho.sqrt(), d[axis])
}

/// hfDConeX/Y/Z(x, c, R): signed distance to a double cone, `−(ρ·cos t − |w|·sin t)` with `t = atan(R)`.
pub fn dcone<N: Num, M: Mem<N>>(m: &mut M, axis: usize, x: M::Arr, c: M::Arr, r: N) -> N {
    let (ok, p) = point(m, x);
    let (rho, w) = polar(axis, rel(m, p, c), false);
    let t = r.atan();
    guard(ok, -(rho * t.cos() - w.abs() * t.sin()), S11)
}

/// hfDTorusX/Y/Z(x, c, R, r0): the exact torus SDF in HyperFun sign, `−(sqrt((ρ − R)² + w²) − r0)`.
pub fn dtorus<N: Num, M: Mem<N>>(
    m: &mut M,
    axis: usize,
    x: M::Arr,
    c: M::Arr,
    big_r: N,
    r0: N,
) -> N {
    let (ok, p) = point(m, x);
    let (rho, w) = polar(axis, rel(m, p, c), true);
    let rho = rho - big_r;
    let e = (rho * rho + w * w).sqrt();
    guard(ok, -(e - r0), S13)
}

/// hfDCylinder(x, c, u, R): R minus the distance to the line through `c` with direction `u`.
pub fn dcylinder<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, c: M::Arr, u: M::Arr, r: N) -> N {
    let (ok, p) = point(m, x);
    let i0 = m.idx(0);
    let cc = at3(m, c, i0);
    let uu = at3(m, u, i0);
    // The code forms the direction as (c + u) − c, which is not exactly u in floating point.
    let e = [
        (cc[0] + uu[0]) - cc[0],
        (cc[1] + uu[1]) - cc[1],
        (cc[2] + uu[2]) - cc[2],
    ];
    let g = [cc[0] - p[0], cc[1] - p[1], cc[2] - p[2]];
    let k0 = e[1] * g[2] - g[1] * e[2];
    let k1 = e[2] * g[0] - e[0] * g[2];
    let k2 = e[0] * g[1] - e[1] * g[0];
    let v = r - ((sq(k0) + sq(k1) + sq(k2)) / (sq(e[0]) + sq(e[1]) + sq(e[2]))).sqrt();
    guard(ok, v, S11B)
}

/// hfDEllipsoid(x, c, a, b, c3): signed Euclidean distance (positive inside) by Newton iteration on the
/// Lagrange parameter t of the closest point, at most 128 steps.
pub fn dellipsoid<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, c: M::Arr, a: N, b: N, c3: N) -> N {
    let (ok, p) = point(m, x);
    let ok = N::and(ok, N::not(any_tiny(&[a, b, c3])));
    let i0 = m.idx(0);
    let cc = at3(m, c, i0);
    let [xx, yy, zz] = rel(m, p, c);
    let a2 = a * a;
    let b2 = b * b;
    let c2 = c3 * c3;
    let ca = a2 * (xx * xx);
    let cb = b2 * (yy * yy);
    let cc3 = c2 * (zz * zz);
    let len = (xx * xx + yy * yy + zz * zz).sqrt();
    let inside = (sq(xx / a) + sq(yy / b) + sq(zz / c3)).lt(N::lit(1.0));
    // Signed comparisons, as in the code (not of the absolute values).
    let mx = N::select(b.gt(a), b, a);
    let mx = N::select(c3.gt(mx), c3, mx);
    let t0 = N::select(inside, N::lit(0.0), mx * len);
    let two = N::lit(2.0);
    let [t] = m.repeat_until(128, [t0], |_, [t]| {
        let pp = t + a2;
        let q = t + b2;
        let r = t + c2;
        let bp = pp * pp;
        let bq = q * q;
        let br = r * r;
        let s = bp * bq * br - ca * bq * br - cb * bp * br - cc3 * bp * bq;
        // Absolute convergence test, made before updating t.
        let stop = s.abs().lt(N::lit(1e-6));
        let pq = pp * q;
        let pr = pp * r;
        let qr = q * r;
        let pqr = pp * q * r;
        let ds = two
            * (pqr * (qr + pr + pq) - ca * qr * (q + r) - cb * pr * (pp + r) - cc3 * pq * (pp + q));
        (stop, [t - s / ds])
    });
    let cx = (a2 * p[0] + t * cc[0]) / (t + a2);
    let cy = (b2 * p[1] + t * cc[1]) / (t + b2);
    let cz = (c2 * p[2] + t * cc[2]) / (t + c2);
    let dist = (sq(cx - p[0]) + sq(cy - p[1]) + sq(cz - p[2])).sqrt();
    guard(ok, N::select(inside, dist, -dist), S13)
}

/// hfDBlendUni(f1, f2, r) (`union`) and hfDBlendInt(f1, f2, r): SARDF blends, quadratic in the band
/// |f1 − f2| ≤ r, max (union) or min (intersection) outside.
pub fn d_blend<N: Num>(union: bool, f1: N, f2: N, r: N) -> N {
    let (x, y) = (f1, f2);
    let two = N::lit(2.0);
    let four = N::lit(4.0);
    let zero = N::lit(0.0);
    let in_band = N::and(y.ge(x - r), y.le(x + r));
    let (b, c) = if union {
        (
            -two * x - four * r - two * y,
            x * x + y * y + r * r + two * x * r + two * y * r,
        )
    } else {
        (
            -two * x + four * r - two * y,
            x * x + y * y + r * r - two * x * r - two * y * r,
        )
    };
    let d = b * b - four * two * c;
    let root = if union {
        (-b - d.sqrt()) / (two * two)
    } else {
        (-b + d.sqrt()) / (two * two)
    };
    let band = N::select(d.ge(zero), root, zero);
    // For r < 0 both tests may fire; the second wins, as in the code.
    let (below, above) = if union { (x, y) } else { (y, x) };
    let outside = N::select(y.gt(x + r), above, N::select(y.lt(x - r), below, zero));
    N::select(in_band, band, outside)
}
