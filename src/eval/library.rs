//! The HyperFun FRep library (LIBRARY.md §1–§5), evaluated in `f64`.
//!
//! Every function takes its HyperFun arguments in HyperFun order: a point or array argument is a 0-based
//! slice (`&[f64]`, or `&mut [f64]` for the arrays the original writes to: the point of a space mapping
//! and hfConvArc's `theta`/`angle`), a real is an `f64`, and every function returns the `f64` value of the
//! call. The formulas follow LIBRARY.md to the bit: the same operations in the same order (left to right
//! as written, `u²` = `u*u`, never a fused multiply-add), the same C library functions (`pow` = `powf`,
//! `log` = `ln`, ...), the same sentinels (`S13`, `S11`, `S11B`) and the same guards, so values agree with
//! the original C interpreter to rounding level. The deliberate deviations are: the one library run-time
//! error (a zero-length segment in hfConvLine/hfConvCurve) returns NaN instead of aborting the evaluation;
//! a read past the end of an array returns NaN where the original read neighbouring storage of the
//! calling object (and a write past the end is dropped); and loop counts derived from reals are clamped
//! (hfSawtooth at 1 000 000 terms, hfBezierVolume at 21 control points per axis, both giving NaN beyond),
//! so that nothing here can panic, hang or allocate.

// The library's own signatures have up to 8 arguments, and its formulas use the paper's one-letter names.
#![allow(clippy::too_many_arguments, clippy::many_single_char_names)]

use std::f64::consts::PI;

/// The usual "error / far outside" sentinel.
pub const S13: f64 = -1111111111111.0;
/// Sentinel of hfDConeX/Y/Z only (eleven 1s).
pub const S11: f64 = -11111111111.0;
/// Sentinel of hfDCylinder only.
pub const S11B: f64 = -11111111111.1;
/// The interpreter-wide epsilon (`0.1e-5` in `int_global.c`).
pub const EPS: f64 = 1e-6;
/// Zero threshold of the SARDF operations.
pub const T7: f64 = 1e-7;

/// hfConvArc's own value of π: the original code writes this truncated literal, not `M_PI`.
#[allow(clippy::approx_constant)]
const ARC_PI: f64 = 3.141592;

/// Largest number of hfSawtooth terms evaluated; more gives NaN.
const SAW_MAX_TERMS: i64 = 1_000_000;

/// Largest control-point count per axis of hfBezierVolume (the original's binomial table covers degree 20).
const BEZ_MAX: usize = 21;

// ---------------------------------------------------------------------------------------------------
// Small helpers

/// Element `i` of `a`, or NaN past the end (the original would read the caller's neighbouring storage).
#[inline]
fn at(a: &[f64], i: usize) -> f64 {
    a.get(i).copied().unwrap_or(f64::NAN)
}

/// Stores `v` at `a[i]`; a write past the end is dropped.
#[inline]
fn set(a: &mut [f64], i: usize, v: f64) {
    if let Some(slot) = a.get_mut(i) {
        *slot = v;
    }
}

/// The three elements `a[base..base+3]` (NaN past the end).
#[inline]
fn at3(a: &[f64], base: usize) -> [f64; 3] {
    [
        at(a, base),
        at(a, base.saturating_add(1)),
        at(a, base.saturating_add(2)),
    ]
}

/// Components 0..2 of a space-mapped point, NaN where missing.
#[inline]
fn get3(a: &[f64]) -> [f64; 3] {
    at3(a, 0)
}

/// Stores components 0..2 of a space-mapped point; those past the end are dropped.
#[inline]
fn put3(a: &mut [f64], v: [f64; 3]) {
    for (slot, val) in a.iter_mut().zip(v) {
        *slot = val;
    }
}

/// The "chk" test: the point must have exactly three coordinates.
#[inline]
fn pt3(x: &[f64]) -> Option<[f64; 3]> {
    match x {
        [a, b, c] => Some([*a, *b, *c]),
        _ => None,
    }
}

/// `u²`, always the product `u·u`.
#[inline]
fn sq(u: f64) -> f64 {
    u * u
}

/// `(x − c)` per component, with `c` read from a centre array.
#[inline]
fn rel(p: [f64; 3], c: &[f64]) -> [f64; 3] {
    [p[0] - at(c, 0), p[1] - at(c, 1), p[2] - at(c, 2)]
}

/// C conversion of a double to an integer, toward zero (saturating; NaN gives 0).
#[inline]
fn trunc(v: f64) -> i64 {
    v as i64
}

// ---------------------------------------------------------------------------------------------------
// §1 Core primitives

/// hfSphere(x, c, R).
pub fn sphere(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    r * r - sq(xt) - sq(yt) - sq(zt)
}

/// hfEllipsoid(x, c, a, b, c3).
pub fn ellipsoid(x: &[f64], c: &[f64], a: f64, b: f64, c3: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    if a.abs() < EPS || b.abs() < EPS || c3.abs() < EPS {
        return S13;
    }
    let [xt, yt, zt] = rel(p, c);
    let u = xt / a;
    let v = yt / b;
    let w = zt / c3;
    1.0 - sq(u) - sq(v) - sq(w)
}

/// hfCylinderX(x, c, R).
pub fn cylinder_x(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [_, yt, zt] = rel(p, c);
    r * r - sq(yt) - sq(zt)
}

/// hfCylinderY(x, c, R).
pub fn cylinder_y(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, _, zt] = rel(p, c);
    r * r - sq(xt) - sq(zt)
}

/// hfCylinderZ(x, c, R).
pub fn cylinder_z(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, _] = rel(p, c);
    r * r - sq(xt) - sq(yt)
}

/// `1 − (p/a)² − (q/b)²` with the elliptic-cylinder guard.
#[inline]
fn ell_cyl(p: f64, q: f64, a: f64, b: f64) -> f64 {
    if a.abs() < EPS || b.abs() < EPS {
        return S13;
    }
    let u = p / a;
    let v = q / b;
    1.0 - sq(u) - sq(v)
}

/// hfEllCylX(x, c, a, b).
pub fn ell_cyl_x(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [_, yt, zt] = rel(p, c);
    ell_cyl(yt, zt, a, b)
}

/// hfEllCylY(x, c, a, b).
pub fn ell_cyl_y(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, _, zt] = rel(p, c);
    ell_cyl(xt, zt, a, b)
}

/// hfEllCylZ(x, c, a, b).
pub fn ell_cyl_z(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, _] = rel(p, c);
    ell_cyl(xt, yt, a, b)
}

/// Torus about an axis; `(p, q)` are the two coordinates across the axis, in the order the code sums them.
#[inline]
fn torus(d: [f64; 3], p: f64, q: f64, big_r: f64, r0: f64) -> f64 {
    let [xt, yt, zt] = d;
    r0 * r0 - sq(xt) - sq(yt) - sq(zt) - big_r * big_r + 2.0 * big_r * (sq(p) + sq(q)).sqrt()
}

/// hfTorusX(x, c, R, r0).
pub fn torus_x(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let d = rel(p, c);
    torus(d, d[2], d[1], big_r, r0)
}

/// hfTorusY(x, c, R, r0).
pub fn torus_y(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let d = rel(p, c);
    torus(d, d[2], d[0], big_r, r0)
}

/// hfTorusZ(x, c, R, r0).
pub fn torus_z(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let d = rel(p, c);
    torus(d, d[0], d[1], big_r, r0)
}

/// Double cone `w² − (p/a)² − (q/b)²` (no guard: a zero radius gives inf/NaN as in the original).
#[inline]
fn ell_cone(w: f64, p: f64, q: f64, a: f64, b: f64) -> f64 {
    let u = p / a;
    let v = q / b;
    sq(w) - sq(u) - sq(v)
}

/// hfConeX(x, c, R).
pub fn cone_x(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(xt, yt, zt, r, r)
}

/// hfConeY(x, c, R).
pub fn cone_y(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(yt, xt, zt, r, r)
}

/// hfConeZ(x, c, R).
pub fn cone_z(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(zt, xt, yt, r, r)
}

/// hfEllConeX(x, c, a, b).
pub fn ell_cone_x(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(xt, yt, zt, a, b)
}

/// hfEllConeY(x, c, a, b).
pub fn ell_cone_y(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(yt, xt, zt, a, b)
}

/// hfEllConeZ(x, c, a, b).
pub fn ell_cone_z(x: &[f64], c: &[f64], a: f64, b: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    ell_cone(zt, xt, yt, a, b)
}

/// R-intersection with ALPHA = 0: `p + q − sqrt(p² + q²)`.
#[inline]
fn r_int(p: f64, q: f64) -> f64 {
    p + q - (p * p + q * q).sqrt()
}

/// hfBlock(x, v, dx, dy, dz): `v` is the min corner; zero edges are allowed, negative ones are not.
pub fn block(x: &[f64], v: &[f64], dx: f64, dy: f64, dz: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    if dx < 0.0 || dy < 0.0 || dz < 0.0 {
        return S13;
    }
    let [v0, v1, v2] = at3(v, 0);
    let sx = (p[0] - v0) * ((v0 + dx) - p[0]);
    let sy = (p[1] - v1) * ((v1 + dy) - p[1]);
    let sz = (p[2] - v2) * ((v2 + dz) - p[2]);
    // The code's ALPHA is always 0, so its `min` branch and `−2·ALPHA·…` term vanish exactly.
    let f = r_int(sx, sy);
    r_int(f, sz)
}

/// hfSuperell(x, c, a, b, c3, s1, s2).
pub fn superell(x: &[f64], c: &[f64], a: f64, b: f64, c3: f64, s1: f64, s2: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    if a.abs() < EPS || b.abs() < EPS || c3.abs() < EPS || s1.abs() < EPS || s2.abs() < EPS {
        return S13;
    }
    let [xt, yt, zt] = rel(p, c);
    let u = xt / a;
    let v = yt / b;
    let w = zt / c3;
    let e = 2.0 / s2;
    1.0 - (u.abs().powf(e) + v.abs().powf(e)).powf(s2 / s1) - w.abs().powf(2.0 / s1)
}

/// hfBlobby(x, x0, y0, z0, a, b, T): N = len(x0); no length check of `x`.
pub fn blobby(x: &[f64], x0: &[f64], y0: &[f64], z0: &[f64], a: &[f64], b: &[f64], t: f64) -> f64 {
    // The code's `N < 1 → S13` cannot happen in HyperFun (declared sizes are ≥ 1) but can here.
    if x0.is_empty() {
        return S13;
    }
    let [px, py, pz] = get3(x);
    let mut f = 0.0;
    for (i, &xi) in x0.iter().enumerate() {
        let dx = px - xi;
        let dy = py - at(y0, i);
        let dz = pz - at(z0, i);
        f += at(b, i) * (-at(a, i) * (dx * dx + dy * dy + dz * dz)).exp();
    }
    f - t
}

/// hfMetaball(x, x0, y0, z0, b, d, T): N = len(x0); terms with `d[i] <= 0` are skipped.
pub fn metaball(
    x: &[f64],
    x0: &[f64],
    y0: &[f64],
    z0: &[f64],
    b: &[f64],
    d: &[f64],
    t: f64,
) -> f64 {
    let [px, py, pz] = get3(x);
    let mut mb = 0.0;
    for (i, &xi) in x0.iter().enumerate() {
        let di = at(d, i);
        if di > 0.0 {
            let dx = px - xi;
            let dy = py - at(y0, i);
            let dz = pz - at(z0, i);
            let r = (dx * dx + dy * dy + dz * dz).sqrt();
            let rd = r / di;
            if r <= di / 3.0 {
                mb += at(b, i) * (1.0 - 3.0 * rd * rd);
            } else if r < di {
                mb += 1.5 * at(b, i) * (1.0 - rd) * (1.0 - rd);
            }
        }
    }
    mb - t
}

/// hfSoft(x, x0, y0, z0, d, T): Wyvill's soft objects, N = len(x0).
pub fn soft(x: &[f64], x0: &[f64], y0: &[f64], z0: &[f64], d: &[f64], t: f64) -> f64 {
    let [px, py, pz] = get3(x);
    let mut s = 0.0;
    for (i, &xi) in x0.iter().enumerate() {
        let dx = px - xi;
        let dy = py - at(y0, i);
        let dz = pz - at(z0, i);
        let r2 = dx * dx + dy * dy + dz * dz;
        let r4 = r2 * r2;
        let di = at(d, i);
        let d2 = di * di;
        let d4 = d2 * d2;
        if r2.sqrt() <= di {
            // Accumulated as `s + 1 − … + … − …`, starting with (s + 1), as the C expression does.
            s = s + 1.0 - 22.0 * r2 / (9.0 * d2) + 17.0 * r4 / (9.0 * d4)
                - 4.0 * r4 * r2 / (9.0 * d4 * d2);
        }
    }
    s - t
}

/// hfNoiseG(x, amp, freq, phase): Gardner series (a perturbation to add to a shape, not a solid).
pub fn noise_g(x: &[f64], amp: f64, freq: f64, phase: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let ax = freq * p[0];
    let ay = freq * p[1];
    let az = freq * p[2];
    let sx = ax.sin();
    let sy = ay.sin();
    let sz = az.sin();
    let k = amp / 1.17;
    let nx = amp * sx + k * (ax / 1.35 + phase * sz).sin();
    let ny = amp * sy + k * (ay / 1.35 + phase * sx).sin();
    let nz = amp * sz + k * (az / 1.35 + phase * sy).sin();
    nx * ny * nz
}

// ---------------------------------------------------------------------------------------------------
// §2 Convolution surfaces (Cauchy kernel 1/(1 + s²r²)²)

/// `|PQ|` = sqrt of the squared differences, first point minus second, per component.
#[inline]
fn dist3(p: [f64; 3], q: [f64; 3]) -> f64 {
    (sq(p[0] - q[0]) + sq(p[1] - q[1]) + sq(p[2] - q[2])).sqrt()
}

/// hfConvPoint(x, vect, S, T): points `vect[3n..3n+2]`, N = len(S).
pub fn conv_point(x: &[f64], vect: &[f64], s: &[f64], t: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let q = at3(vect, n.saturating_mul(3));
        let r2 = sq(q[0] - p[0]) + sq(q[1] - p[1]) + sq(q[2] - p[2]);
        let k = 1.0 + sn * sn * r2;
        f += 1.0 / (k * k);
    }
    f - t
}

/// The closed-form line-segment integral `seg(B, E, s)`; `None` for the zero-length run-time error.
#[inline]
fn seg(p: [f64; 3], b: [f64; 3], e: [f64; 3], s: f64) -> Option<f64> {
    let l = dist3(e, b);
    if l == 0.0 {
        return None;
    }
    let ax = (e[0] - b[0]) / l;
    let ay = (e[1] - b[1]) / l;
    let az = (e[2] - b[2]) / l;
    let dx = p[0] - b[0];
    let dy = p[1] - b[1];
    let dz = p[2] - b[2];
    let xx = dx * ax + dy * ay + dz * az;
    let dd = dx * dx + dy * dy + dz * dz;
    let pp = (1.0 + s * s * (dd - xx * xx)).sqrt();
    let q = (1.0 + s * s * (dd + l * l - 2.0 * l * xx)).sqrt();
    Some(
        xx / (2.0 * pp * pp * (pp * pp + s * s * xx * xx))
            + (l - xx) / (2.0 * pp * pp * q * q)
            + ((s * xx / pp).atan() + (s * (l - xx) / pp).atan()) / (2.0 * s * pp * pp * pp),
    )
}

/// hfConvLine(x, begin, end, S, T): segment n from `begin[3n..]` to `end[3n..]`, N = len(S).
/// A zero-length segment (a run-time error in the original) gives NaN.
pub fn conv_line(x: &[f64], begin: &[f64], end: &[f64], s: &[f64], t: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let base = n.saturating_mul(3);
        match seg(p, at3(begin, base), at3(end, base), sn) {
            Some(v) => f += v,
            None => return f64::NAN,
        }
    }
    f - t
}

/// hfConvCurve(x, vect, S, T): polyline through the N+1 points of `vect`, N = len(S).
/// A zero-length segment (a run-time error in the original) gives NaN.
pub fn conv_curve(x: &[f64], vect: &[f64], s: &[f64], t: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let base = n.saturating_mul(3);
        match seg(p, at3(vect, base), at3(vect, base.saturating_add(3)), sn) {
            Some(v) => f += v,
            None => return f64::NAN,
        }
    }
    f - t
}

/// hfConvLineR(x, begin, end, R): segments of radius R, automatic threshold, field clamped at 1.
/// N = trunc(len(end)/3); no zero-length check (l = 0 simply gives NaN, as in the original).
pub fn conv_line_r(x: &[f64], begin: &[f64], end: &[f64], r: f64) -> f64 {
    let Some(pos) = pt3(x) else { return S13 };
    let s = if r < 1.0 { 1.0 / r } else { 1.0 };
    let nseg = end.len() / 3;
    let mut thr = 0.0;
    let mut f = 0.0;
    for n in 0..nseg {
        let b = at3(begin, 3 * n);
        let e = at3(end, 3 * n);
        let l = dist3(e, b);
        let ax = (e[0] - b[0]) / l;
        let ay = (e[1] - b[1]) / l;
        let az = (e[2] - b[2]) / l;
        let dx = pos[0] - b[0];
        let dy = pos[1] - b[1];
        let dz = pos[2] - b[2];
        let xx = dx * ax + dy * ay + dz * az;
        // The threshold is seg()'s field at distance R from the axis, level with the segment's start;
        // each segment overwrites it, so the LAST segment's threshold is used.
        let pt = (1.0 + (s * s) * (r * r)).sqrt();
        let qt2 = 1.0 + (s * s) * (r * r + l * l);
        thr = l / (2.0 * (pt * pt) * qt2) + (s * l / pt).atan() / (2.0 * s * (pt * pt) * pt);
        let p = (1.0 + (s * s) * (dx * dx + dy * dy + dz * dz - xx * xx)).sqrt();
        let q2 = 1.0 + (s * s) * (dx * dx + dy * dy + dz * dz + l * l - 2.0 * l * xx);
        let ft = xx / (2.0 * p * p * (p * p + s * s * xx * xx))
            + (l - xx) / (2.0 * p * p * q2)
            + ((s * xx / p).atan() + (s * (l - xx) / p).atan()) / (2.0 * s * p * p * p);
        // The field is clamped at 1: once it reaches 1 further segments are not added.
        if f < 1.0 {
            f += ft;
            if f > 1.0 {
                f = 1.0;
            }
        }
    }
    f - thr
}

/// The closed-form triangle integral `tri(A1, A2, A3, s)` (degenerate triangles give NaN/inf).
fn tri(p: [f64; 3], a1: [f64; 3], a2: [f64; 3], a3: [f64; 3], s: f64) -> f64 {
    let l0 = dist3(a2, a1);
    let l1 = dist3(a3, a2);
    let l2 = dist3(a1, a3);
    // Relabel so that A1A2 is the longest edge.
    let (a1, a2, a3) = if l1 >= l2 && l1 > l0 {
        (a2, a3, a1)
    } else if l2 >= l1 && l2 > l0 {
        (a3, a1, a2)
    } else {
        (a1, a2, a3)
    };
    let l0 = dist3(a2, a1);
    let e = [a2[0] - a1[0], a2[1] - a1[1], a2[2] - a1[2]];
    let g = [a1[0] - a3[0], a1[1] - a3[1], a1[2] - a3[2]];
    let t = -(e[0] * g[0] + e[1] * g[1] + e[2] * g[2]) / (l0 * l0);
    // Foot of the altitude from A3.
    let bf = [a1[0] + t * e[0], a1[1] + t * e[1], a1[2] + t * e[2]];
    let d = [p[0] - bf[0], p[1] - bf[1], p[2] - bf[2]];
    let uu = [a2[0] - bf[0], a2[1] - bf[1], a2[2] - bf[2]];
    let un = (sq(uu[0]) + sq(uu[1]) + sq(uu[2])).sqrt();
    let uu = [uu[0] / un, uu[1] / un, uu[2] / un];
    let vv = [a3[0] - bf[0], a3[1] - bf[1], a3[2] - bf[2]];
    let vn = (sq(vv[0]) + sq(vv[1]) + sq(vv[2])).sqrt();
    let vv = [vv[0] / vn, vv[1] / vn, vv[2] / vn];
    let d2 = sq(d[0]) + sq(d[1]) + sq(d[2]);
    let u = d[0] * uu[0] + d[1] * uu[1] + d[2] * uu[2];
    let v = d[0] * vv[0] + d[1] * vv[1] + d[2] * vv[2];
    // The doc's a1, a2 (distances from the foot to A1, A2) are e1, e2 here: a1..a3 name the vertices.
    let h = dist3(a3, bf);
    let e1 = dist3(a1, bf);
    let e2 = dist3(a2, bf);
    let gg = v - h;
    let m = e2 * gg + u * h;
    let k = u * h - e1 * gg;
    let c2 = 1.0 / (s * s) + d2 - u * u;
    let c = c2.sqrt();
    let q = c2 - v * v;
    let w = c2 - 2.0 * v * h + h * h;
    let a2s = (e1 * e1) * w + (h * h) * (q + u * u) - 2.0 * e1 * h * u * gg;
    let aa = a2s.sqrt();
    let b2s = (e2 * e2) * w + (h * h) * (q + u * u) + 2.0 * e2 * h * u * gg;
    let bb = b2s.sqrt();
    let n1 = e1 + u;
    let n2 = e2 - u;
    let n3 = e1 * n1 + v * h;
    let n4 = -e1 * u - gg * h;
    let n5 = -e2 * n2 - v * h;
    let n6 = -e2 * u + gg * h;
    let arc1 = k * ((n3 / aa).atan() + (n4 / aa).atan()) / aa;
    let arc2 = m * ((n5 / bb).atan() + (n6 / bb).atan()) / bb;
    let arc3 = v * ((n1 / c).atan() + (n2 / c).atan()) / c;
    (arc1 + arc2 + arc3) / (2.0 * q * s)
}

/// hfConvTriangle(x, vect, S, T): triangle n has vertices `vect[9n..]`, `vect[9n+3..]`, `vect[9n+6..]`.
pub fn conv_triangle(x: &[f64], vect: &[f64], s: &[f64], t: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let base = n.saturating_mul(9);
        let a1 = at3(vect, base);
        let a2 = at3(vect, base.saturating_add(3));
        let a3 = at3(vect, base.saturating_add(6));
        f += tri(p, a1, a2, a3, sn);
    }
    f - t
}

/// Vertex number `num` (1-based, as a real) of a mesh; an out-of-range number reads NaN.
#[inline]
fn mesh_vertex(vect: &[f64], num: f64) -> [f64; 3] {
    let base = trunc(num)
        .checked_sub(1)
        .and_then(|i| i.checked_mul(3))
        .and_then(|i| usize::try_from(i).ok());
    match base {
        Some(b) => at3(vect, b),
        None => [f64::NAN; 3],
    }
}

/// hfConvMesh(x, vect, tri, S, T): triangle n uses the 1-based vertex numbers `trunc(tri[3n..3n+2])`.
pub fn conv_mesh(x: &[f64], vect: &[f64], tri_idx: &[f64], s: &[f64], t: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let [i0, i1, i2] = at3(tri_idx, n.saturating_mul(3));
        let a0 = mesh_vertex(vect, i0);
        let a1 = mesh_vertex(vect, i1);
        let a2 = mesh_vertex(vect, i2);
        f += tri(p, a0, a1, a2, sn);
    }
    f - t
}

/// Rodrigues rotation about the unit axis (i, j, k) with cosine `c` and sine `s`, in the code's exact form.
#[inline]
fn rot(i: f64, j: f64, k: f64, c: f64, s: f64, p: [f64; 3]) -> [f64; 3] {
    let [x, y, z] = p;
    let o = 1.0 - c;
    [
        (c + i * i * o) * x + (-(k * s) + (i * j) * o) * y + ((j * s) + (k * i) * o) * z,
        ((k * s) + (i * j) * o) * x + (c + (j * j) * o) * y + (-(i * s) + (j * k) * o) * z,
        (-(j * s) + (k * i) * o) * x + ((i * s) + (j * k) * o) * y + (c + (k * k) * o) * z,
    ]
}

/// `log((1+z)·sqrt(1/(1 − z²)))` = atanh(z), written as the code computes it.
#[inline]
fn arc_at(z: f64) -> f64 {
    ((1.0 + z) * (1.0 / (1.0 - z * z)).sqrt()).ln()
}

/// Field of an arc of radius `r` and angle `th` (radians) in the local z = 0 plane, starting on +x.
fn arcterm(p: [f64; 3], r: f64, s: f64, th: f64) -> f64 {
    let [x, y, z] = p;
    let a = 2.0 * r * s * s;
    let d2 = sq(x) + sq(y) + sq(z);
    let b = 1.0 + (r * r) * (s * s) + (s * s) * d2;
    let r4 = (r * r) * (r * r);
    let s4 = (s * s) * (s * s);
    let e = 1.0 + (s * s) * d2;
    let p2 = -r4 * s4 + 2.0 * (r * r) * (s * s) * ((s * s) * (d2 - 2.0 * sq(z)) - 1.0) - e * e;
    let p1 = p2.abs().sqrt();
    let p3 = p1 * p2;
    let (sn, cs) = (th.sin(), th.cos());
    let f1 = (b * y) / (x * p2 * (a * x - b))
        + (a * (sq(x) + sq(y)) * sn - b * y) / (x * p2 * (a * (x * cs + y * sn) - b));
    let th2 = (th / 2.0).tan();
    // Mathematically p2 < 0 always; the second branch is only reached when p2 is NaN.
    let f2 = if p2 < 0.0 {
        2.0 * b * ((-a * y / p1).atan() + ((a * y - (a * x + b) * th2) / p1).atan()) / p3
    } else {
        2.0 * b * (arc_at(a * y / p1) + arc_at(((a * x + b) * th2 - a * y) / p1)) / p3
    };
    f1 + f2
}

/// hfConvArc(x, center, radius, theta, axis, angle, S, T): arc n has centre `center[3n..]`, radius
/// `radius[n]`, angle `theta[n]` degrees, rotation axis `axis[3n..]` and rotation `angle[n]` degrees.
/// Like the original it MUTATES `angle` (+EPS on every call) and `theta` (clamped to 360, then to 180
/// once its "over π" part has been added), so a second call with the same arrays differs.
pub fn conv_arc(
    x: &[f64],
    center: &[f64],
    radius: &[f64],
    theta: &mut [f64],
    axis: &[f64],
    angle: &mut [f64],
    s: &[f64],
    t: f64,
) -> f64 {
    let Some(pt) = pt3(x) else { return S13 };
    // The original's PI = 3.141592 (sic), so rd·(−180) is not exactly −π.
    let rd = ARC_PI / 180.0;
    let mut f = 0.0;
    for (n, &sn) in s.iter().enumerate() {
        let base = n.saturating_mul(3);
        let ang = at(angle, n) + EPS;
        set(angle, n, ang);
        // The +EPS nudges keep X away from exactly 0 (a division by X in arcterm).
        let [ai, aj, ak] = at3(axis, base);
        let (mut i, mut j, mut k) = (ai + EPS, aj + EPS, ak + EPS);
        let mut len = (i * i + j * j + k * k).sqrt();
        if len < EPS {
            len = EPS;
        }
        i /= len;
        j /= len;
        k /= len;
        let ca = (rd * -ang).cos();
        let sa = (rd * -ang).sin();
        let cen = at3(center, base);
        let p = [pt[0] - cen[0], pt[1] - cen[1], pt[2] - cen[2]];
        let r = at(radius, n);
        let mut th = at(theta, n);
        if th > 360.0 {
            th = 360.0;
            set(theta, n, th);
        }
        if th > 180.0 {
            // Arcs over 180° are split: the part beyond 180° is computed rotated by −180° about z.
            let over = (th - 180.0) * rd;
            th = 180.0;
            set(theta, n, th);
            let q = rot(i, j, k, ca, sa, p);
            let q2 = rot(0.0, 0.0, 1.0, (rd * -180.0).cos(), (rd * -180.0).sin(), q);
            f += arcterm(q2, r, sn, over);
        }
        f += arcterm(rot(i, j, k, ca, sa, p), r, sn, th * rd);
    }
    f - t
}

// ---------------------------------------------------------------------------------------------------
// §3 Operations on function values

/// The blend displacement `a0/(1 + (f1/a1)² + (f2/a2)²)` (a sum, whatever the header comment says).
#[inline]
fn blend_disp(f1: f64, f2: f64, a0: f64, a1: f64, a2: f64) -> f64 {
    a0 / (1.0 + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2))
}

/// hfBlendUni(f1, f2, a0, a1, a2).
pub fn blend_uni(f1: f64, f2: f64, a0: f64, a1: f64, a2: f64) -> f64 {
    let d = blend_disp(f1, f2, a0, a1, a2);
    f2 + f1 + (f1 * f1 + f2 * f2).sqrt() + d
}

/// hfBlendInt(f1, f2, a0, a1, a2).
pub fn blend_int(f1: f64, f2: f64, a0: f64, a1: f64, a2: f64) -> f64 {
    let d = blend_disp(f1, f2, a0, a1, a2);
    f2 + f1 - (f1 * f1 + f2 * f2).sqrt() + d
}

// ---------------------------------------------------------------------------------------------------
// §4 Space mappings: overwrite components 0..2 of `xt` (inverse mapping of the point) and return 1.0.
// All new components are computed from the old ones before any is stored.

/// hfScale3D(xt, sx, sy, sz).
pub fn scale3d(xt: &mut [f64], sx: f64, sy: f64, sz: f64) -> f64 {
    let [x, y, z] = get3(xt);
    put3(xt, [x / sx, y / sy, z / sz]);
    1.0
}

/// hfShift3D(xt, dx, dy, dz): the object moves by +d.
pub fn shift3d(xt: &mut [f64], dx: f64, dy: f64, dz: f64) -> f64 {
    let [x, y, z] = get3(xt);
    put3(xt, [x - dx, y - dy, z - dz]);
    1.0
}

/// The (p, q) → (p·ct + q·st, −p·st + q·ct) rotation shared by hfRotate3D* and hfTwist*.
#[inline]
fn rot2(p: f64, q: f64, theta: f64) -> (f64, f64) {
    let ct = theta.cos();
    let st = theta.sin();
    (p * ct + q * st, -p * st + q * ct)
}

/// hfRotate3DX(xt, θ): rotates (y, z).
pub fn rotate3d_x(xt: &mut [f64], theta: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (y2, z2) = rot2(y, z, theta);
    put3(xt, [x, y2, z2]);
    1.0
}

/// hfRotate3DY(xt, θ): rotates (z, x).
pub fn rotate3d_y(xt: &mut [f64], theta: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (z2, x2) = rot2(z, x, theta);
    put3(xt, [x2, y, z2]);
    1.0
}

/// hfRotate3DZ(xt, θ): rotates (x, y).
pub fn rotate3d_z(xt: &mut [f64], theta: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (x2, y2) = rot2(x, y, theta);
    put3(xt, [x2, y2, z]);
    1.0
}

/// hfStretch3D(xt, x0, sx, sy, sz): scaling about the point `x0`.
pub fn stretch3d(xt: &mut [f64], x0: &[f64], sx: f64, sy: f64, sz: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let [o0, o1, o2] = at3(x0, 0);
    put3(
        xt,
        [o0 + (x - o0) / sx, o1 + (y - o1) / sy, o2 + (z - o2) / sz],
    );
    1.0
}

/// The twist angle at axis coordinate `u`: linear from θ1 at p1 to θ2 at p2, not clamped.
#[inline]
fn twist_angle(u: f64, p1: f64, p2: f64, th1: f64, th2: f64) -> f64 {
    let t = (u - p1) / (p2 - p1);
    (1.0 - t) * th1 + t * th2
}

/// hfTwistX(xt, x1, x2, θ1, θ2).
pub fn twist_x(xt: &mut [f64], p1: f64, p2: f64, th1: f64, th2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (y2, z2) = rot2(y, z, twist_angle(x, p1, p2, th1, th2));
    put3(xt, [x, y2, z2]);
    1.0
}

/// hfTwistY(xt, y1, y2, θ1, θ2).
pub fn twist_y(xt: &mut [f64], p1: f64, p2: f64, th1: f64, th2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (z2, x2) = rot2(z, x, twist_angle(y, p1, p2, th1, th2));
    put3(xt, [x2, y, z2]);
    1.0
}

/// hfTwistZ(xt, z1, z2, θ1, θ2).
pub fn twist_z(xt: &mut [f64], p1: f64, p2: f64, th1: f64, th2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let (x2, y2) = rot2(x, y, twist_angle(z, p1, p2, th1, th2));
    put3(xt, [x2, y2, z]);
    1.0
}

/// The taper scale at axis coordinate `u`.
#[inline]
fn taper_scale(u: f64, p1: f64, p2: f64, s1: f64, s2: f64) -> f64 {
    let scale = if u < p1 {
        s1
    } else if u > p2 {
        s2
    } else {
        let t = (u - p1) / (p2 - p1);
        (1.0 - t) * s1 + t * s2
    };
    // A near-zero scale is replaced by 1: a discontinuity, but that is what the original does.
    if scale.abs() < EPS {
        1.0
    } else {
        scale
    }
}

/// hfTaperX(xt, x1, x2, s1, s2): scales y and z.
pub fn taper_x(xt: &mut [f64], p1: f64, p2: f64, s1: f64, s2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let sc = taper_scale(x, p1, p2, s1, s2);
    put3(xt, [x, y / sc, z / sc]);
    1.0
}

/// hfTaperY(xt, y1, y2, s1, s2): scales z and x.
pub fn taper_y(xt: &mut [f64], p1: f64, p2: f64, s1: f64, s2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let sc = taper_scale(y, p1, p2, s1, s2);
    put3(xt, [x / sc, y, z / sc]);
    1.0
}

/// hfTaperZ(xt, z1, z2, s1, s2): scales x and y.
pub fn taper_z(xt: &mut [f64], p1: f64, p2: f64, s1: f64, s2: f64) -> f64 {
    let [x, y, z] = get3(xt);
    let sc = taper_scale(z, p1, p2, s1, s2);
    put3(xt, [x / sc, y / sc, z]);
    1.0
}

/// Shared loop of hfSpaceMapCubic/Exp: groups `i = 0, 3, 6, … < len(source)` are applied one after the
/// other, each to the point as already moved; `weight(w2)` gives the displacement weight or `None`.
#[inline]
fn space_map(
    xt: &mut [f64],
    source: &[f64],
    target: &[f64],
    b: &[f64],
    weight: impl Fn(f64) -> Option<f64>,
) -> f64 {
    for i in (0..source.len()).step_by(3) {
        let p = get3(xt);
        let tg = at3(target, i);
        let sr = at3(source, i);
        let bb = at3(b, i);
        let dt = [tg[0] - sr[0], tg[1] - sr[1], tg[2] - sr[2]];
        let u = [
            (p[0] - tg[0]) / (bb[0] * (1.0 + (dt[0] * dt[0]).sqrt())),
            (p[1] - tg[1]) / (bb[1] * (1.0 + (dt[1] * dt[1]).sqrt())),
            (p[2] - tg[2]) / (bb[2] * (1.0 + (dt[2] * dt[2]).sqrt())),
        ];
        let w2 = sq(u[0]) + sq(u[1]) + sq(u[2]);
        if let Some(w) = weight(w2) {
            put3(xt, [p[0] - w * dt[0], p[1] - w * dt[1], p[2] - w * dt[2]]);
        }
    }
    1.0
}

/// hfSpaceMapCubic(xt, source, target, b): cubic fall-off, zero beyond distance 1 (in units of b).
pub fn space_map_cubic(xt: &mut [f64], source: &[f64], target: &[f64], b: &[f64]) -> f64 {
    space_map(xt, source, target, b, |w2| {
        let r = w2.sqrt();
        (r <= 1.0).then(|| (1.0 - r) * (1.0 - r) * (1.0 - r) / (1.0 + r))
    })
}

/// hfSpaceMapExp(xt, source, target, b): Gaussian fall-off, always applied.
pub fn space_map_exp(xt: &mut [f64], source: &[f64], target: &[f64], b: &[f64]) -> f64 {
    space_map(xt, source, target, b, |w2| Some((-w2).exp()))
}

// ---------------------------------------------------------------------------------------------------
// §5 Other registered functions

/// Binomial coefficients C(d, i) for d ≤ 20 (all exact in f64).
const BINOM: [[u64; BEZ_MAX]; BEZ_MAX] = {
    let mut t = [[0u64; BEZ_MAX]; BEZ_MAX];
    let mut d = 0;
    while d < BEZ_MAX {
        t[d][0] = 1;
        let mut i = 1;
        while i <= d {
            t[d][i] = t[d - 1][i - 1] + t[d - 1][i];
            i += 1;
        }
        d += 1;
    }
    t
};

/// The Bernstein basis of degree `count − 1` at `t`, in `out[..count]` (`count` ≤ 21).
#[inline]
fn bernstein(count: usize, t: f64, out: &mut [f64; BEZ_MAX]) {
    if count == 0 {
        return;
    }
    let d = count - 1;
    for (i, slot) in out.iter_mut().enumerate().take(count) {
        *slot = BINOM[d][i] as f64 * (1.0 - t).powf((d - i) as f64) * t.powf(i as f64);
    }
}

/// hfBezierVolume(x, l, m, n, bbox, w): trivariate Bézier field clipped to the box
/// `bbox = [xmin, ymin, zmin, xmax, ymax, zmax]`. `l, m, n` are control-point COUNTS (not degrees), and
/// the original pairs `m` with z and `n` with y. More than 21 points on an axis gives NaN.
pub fn bezier_volume(x: &[f64], l: f64, m: f64, n: f64, bbox: &[f64], w: &[f64]) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let count = |v: f64| -> Option<usize> {
        let k = trunc(v);
        if k > BEZ_MAX as i64 {
            None
        } else {
            Some(usize::try_from(k).unwrap_or(0))
        }
    };
    let (Some(cl), Some(cm), Some(ck)) = (count(l), count(m), count(n)) else {
        return f64::NAN;
    };
    let [b0, b1, b2] = at3(bbox, 0);
    let [b3, b4, b5] = at3(bbox, 3);
    let u = (p[0] - b0) / (b3 - b0);
    let vy = (p[1] - b1) / (b4 - b1);
    let vz = (p[2] - b2) / (b5 - b2);
    let mut bu = [0.0; BEZ_MAX];
    let mut bv = [0.0; BEZ_MAX];
    let mut bw = [0.0; BEZ_MAX];
    bernstein(cl, u, &mut bu);
    bernstein(cm, vz, &mut bv);
    bernstein(ck, vy, &mut bw);
    let mut sum = 0.0;
    for (i, &bi) in bu.iter().enumerate().take(cl) {
        for (j, &bj) in bv.iter().enumerate().take(cm) {
            for (k, &bk) in bw.iter().enumerate().take(ck) {
                sum += bi * bj * bk * at(w, i * cm * ck + j * ck + k);
            }
        }
    }
    let cx = (b3 - p[0]) * (p[0] - b0);
    let cy = (b4 - p[1]) * (p[1] - b1);
    let cz = (b5 - p[2]) * (p[2] - b2);
    r_int(r_int(r_int(cx, cy), cz), sum)
}

/// Signed distance to a double cone: `ρ·cos t − |w|·sin t`, negated; `t = atan(R)`.
#[inline]
fn dcone(rho: f64, w: f64, r: f64) -> f64 {
    let t = r.atan();
    -(rho * t.cos() - w.abs() * t.sin())
}

/// hfDConeX(x, c, R).
pub fn dcone_x(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S11 };
    let [xt, yt, zt] = rel(p, c);
    dcone((zt * zt + yt * yt).sqrt(), xt, r)
}

/// hfDConeY(x, c, R).
pub fn dcone_y(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S11 };
    let [xt, yt, zt] = rel(p, c);
    dcone((zt * zt + xt * xt).sqrt(), yt, r)
}

/// hfDConeZ(x, c, R).
pub fn dcone_z(x: &[f64], c: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S11 };
    let [xt, yt, zt] = rel(p, c);
    dcone((xt * xt + yt * yt).sqrt(), zt, r)
}

/// hfDCylinder(x, c, u, R): R minus the distance to the line through `c` with direction `u`.
pub fn dcylinder(x: &[f64], c: &[f64], u: &[f64], r: f64) -> f64 {
    let Some(p) = pt3(x) else { return S11B };
    let cc = at3(c, 0);
    let uu = at3(u, 0);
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
    r - ((sq(k0) + sq(k1) + sq(k2)) / (sq(e[0]) + sq(e[1]) + sq(e[2]))).sqrt()
}

/// hfDEllipsoid(x, c, a, b, c3): signed Euclidean distance (positive inside) by Newton iteration on the
/// Lagrange parameter t of the closest point.
pub fn dellipsoid(x: &[f64], c: &[f64], a: f64, b: f64, c3: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    if a.abs() < EPS || b.abs() < EPS || c3.abs() < EPS {
        return S13;
    }
    let cc = at3(c, 0);
    let [xx, yy, zz] = rel(p, c);
    let a2 = a * a;
    let b2 = b * b;
    let c2 = c3 * c3;
    let ca = a2 * (xx * xx);
    let cb = b2 * (yy * yy);
    let cc3 = c2 * (zz * zz);
    let len = (xx * xx + yy * yy + zz * zz).sqrt();
    let inside = sq(xx / a) + sq(yy / b) + sq(zz / c3) < 1.0;
    let mut t = if inside {
        0.0
    } else {
        // Signed comparison, as in the code (not of the absolute values).
        let mut mx = a;
        if b > mx {
            mx = b;
        }
        if c3 > mx {
            mx = c3;
        }
        mx * len
    };
    for _ in 0..128 {
        let pp = t + a2;
        let q = t + b2;
        let r = t + c2;
        let bp = pp * pp;
        let bq = q * q;
        let br = r * r;
        let s = bp * bq * br - ca * bq * br - cb * bp * br - cc3 * bp * bq;
        // Absolute convergence test, made before updating t.
        if s.abs() < 1e-6 {
            break;
        }
        let pq = pp * q;
        let pr = pp * r;
        let qr = q * r;
        let pqr = pp * q * r;
        let ds = 2.0
            * (pqr * (qr + pr + pq) - ca * qr * (q + r) - cb * pr * (pp + r) - cc3 * pq * (pp + q));
        t -= s / ds;
    }
    let cx = (a2 * p[0] + t * cc[0]) / (t + a2);
    let cy = (b2 * p[1] + t * cc[1]) / (t + b2);
    let cz = (c2 * p[2] + t * cc[2]) / (t + c2);
    let dist = (sq(cx - p[0]) + sq(cy - p[1]) + sq(cz - p[2])).sqrt();
    if inside {
        dist
    } else {
        -dist
    }
}

/// Exact torus SDF in HyperFun sign: `−(sqrt((ρ − R)² + w²) − r0)`.
#[inline]
fn dtorus(rho: f64, w: f64, big_r: f64, r0: f64) -> f64 {
    let rho = rho - big_r;
    let e = (rho * rho + w * w).sqrt();
    -(e - r0)
}

/// hfDTorusX(x, c, R, r0).
pub fn dtorus_x(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    dtorus((yt * yt + zt * zt).sqrt(), xt, big_r, r0)
}

/// hfDTorusY(x, c, R, r0).
pub fn dtorus_y(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    dtorus((xt * xt + zt * zt).sqrt(), yt, big_r, r0)
}

/// hfDTorusZ(x, c, R, r0).
pub fn dtorus_z(x: &[f64], c: &[f64], big_r: f64, r0: f64) -> f64 {
    let Some(p) = pt3(x) else { return S13 };
    let [xt, yt, zt] = rel(p, c);
    dtorus((xt * xt + yt * yt).sqrt(), zt, big_r, r0)
}

/// hfDBlendUni(f1, f2, r): SARDF union blend, quadratic in the band |f1 − f2| ≤ r, max outside.
pub fn d_blend_uni(f1: f64, f2: f64, r: f64) -> f64 {
    let (x, y) = (f1, f2);
    let mut f = 0.0;
    if (x - r..=x + r).contains(&y) {
        let b = -2.0 * x - 4.0 * r - 2.0 * y;
        let c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
        let d = b * b - 4.0 * 2.0 * c;
        if d >= 0.0 {
            f = (-b - d.sqrt()) / (2.0 * 2.0);
        }
    } else {
        // For r < 0 both tests may fire; the second wins, as in the code.
        if y < x - r {
            f = x;
        }
        if y > x + r {
            f = y;
        }
    }
    f
}

/// hfDBlendInt(f1, f2, r): SARDF intersection blend, quadratic in the band |f1 − f2| ≤ r, min outside.
pub fn d_blend_int(f1: f64, f2: f64, r: f64) -> f64 {
    let (x, y) = (f1, f2);
    let mut f = 0.0;
    if (x - r..=x + r).contains(&y) {
        let b = -2.0 * x + 4.0 * r - 2.0 * y;
        let c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
        let d = b * b - 4.0 * 2.0 * c;
        if d >= 0.0 {
            f = (-b + d.sqrt()) / (2.0 * 2.0);
        }
    } else {
        if y < x - r {
            f = y;
        }
        if y > x + r {
            f = x;
        }
    }
    f
}

/// hfDUni(f1, f2, r, α): SARDF union (angle approach in quadrant I, bounded approach in quadrant III).
/// Falling through every test returns 0, as the original does.
pub fn d_uni(f1: f64, f2: f64, r: f64, alpha: f64) -> f64 {
    let (x, y) = (f1, f2);
    if x.abs() < T7 && y.abs() < T7 {
        return 0.0;
    }
    if x.abs() < T7 && y > 0.0 {
        return y;
    }
    if x.abs() < T7 && y < 0.0 {
        return 0.0;
    }
    if y.abs() < T7 && x > 0.0 {
        return x;
    }
    if y.abs() < T7 && x < 0.0 {
        return 0.0;
    }
    if y.abs() > T7 && x.abs() > T7 {
        if y > 0.0 && x < 0.0 {
            return y;
        }
        if x > 0.0 && y < 0.0 {
            return x;
        }
        if x > 0.0 && y > 0.0 {
            let g = 1.0 / alpha.tan();
            let g2 = alpha.tan();
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = alpha.tan();
                let aa = t * t + 2.0 * t - 1.0;
                let b = -2.0 * t * (x + y);
                let c = x * x + y * y;
                return (-b - (b * b - 4.0 * aa * c).sqrt()) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
        let lim2 = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
        if x < 0.0 && y < 0.0 {
            if x >= -r || y >= -r || (x >= -2.0 * r && y >= -2.0 * r && lim2 >= r * r) {
                let xx = -(x * x) / (4.0 * r);
                let yy = -(y * y) / (4.0 * r);
                if x <= yy && y <= xx {
                    let sr = r.sqrt();
                    let m = quartic(
                        1.0,
                        -4.0 * sr,
                        -4.0 * r,
                        -4.0 * sr * (x + y),
                        -(x * x + y * y),
                    )
                    .get(1);
                    return -m * m;
                }
                if y > xx {
                    return y;
                }
                if yy < x {
                    return x;
                }
            } else if (x - r..=x + r).contains(&y) {
                let b = -2.0 * x - 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b - ds.sqrt()) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return x;
                }
                if y > x + r {
                    return y;
                }
            }
        }
    }
    0.0
}

/// hfDInt(f1, f2, r, α): SARDF intersection (bounded approach in quadrant I, angle approach in III).
/// Falling through every test returns 0, as the original does.
pub fn d_int(f1: f64, f2: f64, r: f64, alpha: f64) -> f64 {
    let (x, y) = (f1, f2);
    if x.abs() < T7 && y.abs() < T7 {
        return 0.0;
    }
    if y.abs() < T7 && x > 0.0 {
        return 0.0;
    }
    if y.abs() < T7 && x < 0.0 {
        return x;
    }
    if x.abs() < T7 && y > 0.0 {
        return 0.0;
    }
    if x.abs() < T7 && y < 0.0 {
        return y;
    }
    if y.abs() > T7 && x.abs() > T7 {
        if x < 0.0 && y > 0.0 {
            return x;
        }
        if y < 0.0 && x > 0.0 {
            return y;
        }
        if x > 0.0 && y > 0.0 {
            let lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
            if x <= r || y <= r || (x <= 2.0 * r && y <= 2.0 * r && lim >= r * r) {
                let xx = (x * x) / (4.0 * r);
                let yy = (y * y) / (4.0 * r);
                if xx <= y && yy <= x {
                    let sr = r.sqrt();
                    // Note the association (4·(X+Y))·sR, unlike hfDUni's ((−4)·sR)·(X+Y).
                    let m = quartic(
                        1.0,
                        -4.0 * sr,
                        -4.0 * r,
                        4.0 * (x + y) * sr,
                        -(x * x + y * y),
                    )
                    .get(1);
                    return m * m;
                }
                if xx > y {
                    return y;
                }
                if yy > x {
                    return x;
                }
            } else if (x - r..=x + r).contains(&y) {
                let b = -2.0 * x + 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b + ds.sqrt()) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return y;
                }
                if y > x + r {
                    return x;
                }
            }
        }
        if x < 0.0 && y < 0.0 {
            let g = 1.0 / alpha.tan();
            let g2 = alpha.tan();
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = alpha.tan();
                let aa = 1.0 - t * t - 2.0 * t;
                let b = 2.0 * t * (x + y);
                let c = -x * x - y * y;
                return (-b - (b * b - 4.0 * aa * c).sqrt()) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
    }
    0.0
}

/// hfDSub(f1, f2, r, α) = hfDInt(f1, −f2, r, α).
pub fn d_sub(f1: f64, f2: f64, r: f64, alpha: f64) -> f64 {
    d_int(f1, -f2, r, alpha)
}

/// hfSawtooth(t, n, a, f): `n − 1` terms of the Fourier series of a sawtooth; `n <= 1` gives 0 and
/// more than 1 000 000 terms gives NaN.
pub fn sawtooth(t: f64, n: f64, a: f64, f: f64) -> f64 {
    let k = trunc(n);
    if k <= 1 {
        return 0.0;
    }
    if k - 1 > SAW_MAX_TERMS {
        return f64::NAN;
    }
    let mut res = 0.5;
    for i in 1..k {
        let fi = i as f64;
        res -= (2.0 * PI * fi * f * t).sin() / fi;
    }
    res * (2.0 / (a * PI))
}

// ---------------------------------------------------------------------------------------------------
// The SARDF polynomial solver (`quartic.c`): roots in production order, no heap allocation.

/// A root list of at most 4 entries, in the order the solver produces them.
#[derive(Clone, Copy)]
struct Roots {
    v: [f64; 4],
    n: usize,
}

impl Roots {
    const EMPTY: Roots = Roots { v: [0.0; 4], n: 0 };

    fn one(r: f64) -> Roots {
        let mut out = Roots::EMPTY;
        out.push(r);
        out
    }

    fn push(&mut self, r: f64) {
        if let Some(slot) = self.v.get_mut(self.n) {
            *slot = r;
            self.n += 1;
        }
    }

    /// Root `i` in production order, NaN if there are fewer (the original read an uninitialised value).
    fn get(&self, i: usize) -> f64 {
        if i < self.n {
            self.v[i]
        } else {
            f64::NAN
        }
    }

    fn as_slice(&self) -> &[f64] {
        &self.v[..self.n]
    }
}

const LARGE: f64 = 1e10;

/// `sign(v)`: 0, −1 or 1 (NaN counts as positive, as in the C `else`).
#[inline]
fn sign(v: f64) -> f64 {
    if v == 0.0 {
        0.0
    } else if v < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The solver's "safe" division: 0/0 = 0, a/0 = ±LARGE, and a quotient that would overflow is ±LARGE.
#[inline]
fn fdiv(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        return if a == 0.0 { 0.0 } else { LARGE * sign(a) };
    }
    if a == 0.0 {
        return 0.0;
    }
    if a + b == a {
        return LARGE * sign(a) * sign(b);
    }
    a / b
}

fn linear(c1: f64, c0: f64) -> Roots {
    if c1 == 0.0 {
        Roots::EMPTY
    } else {
        Roots::one(fdiv(-c0, c1))
    }
}

fn quadratic(c2: f64, c1: f64, c0: f64) -> Roots {
    if c2 == 0.0 {
        return linear(c1, c0);
    }
    let d = c1 * c1 - 4.0 * c2 * c0;
    let mut out = Roots::EMPTY;
    if d == 0.0 {
        out.push(fdiv(-c1, 2.0 * c2));
    } else if d > 0.0 {
        out.push(fdiv(-c1 + d.sqrt(), 2.0 * c2));
        out.push(fdiv(-c1 - d.sqrt(), 2.0 * c2));
    }
    out
}

fn cubic(c3: f64, c2: f64, c1: f64, c0: f64) -> Roots {
    if c3 == 0.0 {
        return quadratic(c2, c1, c0);
    }
    if c2 == 0.0 && c1 == 0.0 {
        return Roots::one(fdiv(-c0, c3).cbrt());
    }
    if c0 == 0.0 {
        let mut out = Roots::one(0.0);
        for &r in quadratic(c3, c2, c1).as_slice() {
            if r != 0.0 {
                out.push(r);
            }
        }
        return out;
    }
    let (k, p, q) = if c2 != 0.0 {
        (
            fdiv(-c2, 3.0 * c3),
            fdiv(3.0 * c3 * c1 - c2 * c2, -3.0 * c3 * c3),
            fdiv(
                2.0 * c2 * c2 * c2 - 9.0 * c3 * c2 * c1 + 27.0 * c3 * c3 * c0,
                -27.0 * c3 * c3 * c3,
            ),
        )
    } else {
        (0.0, fdiv(-c1, c3), fdiv(-c0, c3))
    };
    let pp = p * p / 27.0 * p;
    let w = q / 4.0 * q - pp;
    if w < 0.0 {
        let a = fdiv(q, 2.0 * pp.sqrt()).acos() / 3.0;
        // The code's literal, not 4/3.
        let t = (p * 1.33333333333333).sqrt();
        let mut out = Roots::EMPTY;
        out.push(t * a.cos() + k);
        out.push(t * (a + (2.0 * PI) / 3.0).cos() + k);
        out.push(t * (a + (4.0 * PI) / 3.0).cos() + k);
        out
    } else if w == 0.0 {
        Roots::one(2.0 * (q / 2.0).cbrt() + k)
    } else {
        Roots::one((q / 2.0 + w.sqrt()).cbrt() + (q / 2.0 - w.sqrt()).cbrt() + k)
    }
}

fn quartic(c4: f64, c3: f64, c2: f64, c1: f64, c0: f64) -> Roots {
    if c0 == 0.0 {
        let mut out = Roots::one(0.0);
        for &r in cubic(c4, c3, c2, c1).as_slice() {
            if r != 0.0 {
                out.push(r);
            }
        }
        return out;
    }
    let a3 = fdiv(c3, c4);
    let a2 = fdiv(c2, c4);
    let a1 = fdiv(c1, c4);
    let a0 = fdiv(c0, c4);
    // Resolvent cubic; h is its largest root, chosen in the code's order of comparisons.
    let rc = cubic(
        -8.0,
        4.0 * a2,
        8.0 * a0 - 2.0 * a1 * a3,
        a1 * a1 - a0 * (4.0 * a2 - a3 * a3),
    );
    let mut h = rc.get(0);
    if rc.n == 2 {
        if rc.v[1] > h {
            h = rc.v[1];
        }
    } else if rc.n == 3 {
        if rc.v[1] > rc.v[2] {
            if rc.v[1] > h {
                h = rc.v[1];
            }
        } else if rc.v[2] > h {
            h = rc.v[2];
        }
    }
    let mut out = Roots::EMPTY;
    if h * h > a0 {
        let bb = (h * h - a0).sqrt();
        let m = fdiv(a3 * h - a1, 2.0 * bb);
        for &r in quadratic(1.0, a3 / 2.0 + m, h + bb).as_slice() {
            out.push(r);
        }
        for &r in quadratic(1.0, a3 / 2.0 - m, h - bb).as_slice() {
            out.push(r);
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;

    const C0: [f64; 3] = [0.0, 0.0, 0.0];

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn quadrics_at_hand_computed_points() {
        let c = [0.2, -0.1, 0.3];
        assert_eq!(sphere(&c, &c, 1.1), 1.1 * 1.1);
        assert!(close(sphere(&[1.2, -0.1, 0.3], &c, 1.1), 0.21));
        // Point on the ellipsoid's x semi-axis end, and at its centre.
        assert!(close(ellipsoid(&[1.7, -0.1, 0.3], &c, 1.5, 0.8, 1.2), 0.0));
        assert_eq!(ellipsoid(&c, &c, 1.5, 0.8, 1.2), 1.0);
        assert_eq!(ellipsoid(&c, &c, 1e-7, 0.8, 1.2), S13);
        // Cylinders ignore their axis coordinate.
        assert!(close(cylinder_x(&[5.0, 0.3, 0.4], &C0, 1.0), 0.75));
        assert!(close(cylinder_y(&[0.3, 5.0, 0.4], &C0, 1.0), 0.75));
        assert!(close(cylinder_z(&[0.3, 0.4, 5.0], &C0, 1.0), 0.75));
        assert!(close(
            ell_cyl_x(&[9.0, 1.0, 1.0], &C0, 2.0, 4.0),
            1.0 - 0.25 - 0.0625
        ));
        assert!(close(
            ell_cyl_y(&[1.0, 9.0, 1.0], &C0, 2.0, 4.0),
            1.0 - 0.25 - 0.0625
        ));
        assert!(close(
            ell_cyl_z(&[1.0, 1.0, 9.0], &C0, 2.0, 4.0),
            1.0 - 0.25 - 0.0625
        ));
        assert_eq!(ell_cyl_z(&[1.0, 1.0, 9.0], &C0, 0.0, 4.0), S13);
        // Cones: radius R at distance 1 from the apex is on the surface.
        assert!(close(cone_x(&[1.0, 0.5, 0.0], &C0, 0.5), 0.0));
        assert!(close(cone_y(&[0.0, 2.0, 0.6], &C0, 0.5), 4.0 - 1.44));
        assert!(close(cone_z(&[0.3, 0.4, 1.0], &C0, 0.5), 0.0));
        assert!(close(
            ell_cone_x(&[2.0, 1.0, 1.0], &C0, 0.5, 2.0),
            4.0 - 4.0 - 0.25
        ));
        assert!(close(
            ell_cone_y(&[1.0, 2.0, 1.0], &C0, 0.5, 2.0),
            4.0 - 4.0 - 0.25
        ));
        assert!(close(
            ell_cone_z(&[1.0, 1.0, 2.0], &C0, 0.5, 2.0),
            4.0 - 4.0 - 0.25
        ));
    }

    #[test]
    fn wrong_point_length_gives_the_sentinels() {
        let x4 = [0.0; 4];
        assert_eq!(sphere(&x4, &C0, 1.0), S13);
        assert_eq!(conv_point(&[0.0, 0.0], &C0, &[1.0], 0.0), S13);
        assert_eq!(dcone_x(&x4, &C0, 1.0), S11);
        assert_eq!(dcone_z(&[], &C0, 1.0), S11);
        assert_eq!(dcylinder(&x4, &C0, &[1.0, 0.0, 0.0], 1.0), S11B);
    }

    #[test]
    fn tori_on_their_core_circle() {
        let c = [0.1, 0.2, 0.3];
        assert!(close(torus_x(&[0.1, 1.2, 0.3], &c, 1.0, 0.25), 0.0625));
        assert!(close(torus_y(&[0.1, 0.2, -0.7], &c, 1.0, 0.25), 0.0625));
        assert!(close(torus_z(&[1.1, 0.2, 0.3], &c, 1.0, 0.25), 0.0625));
        // The exact-distance tori are r0 there, and 0 on the surface.
        assert!(close(dtorus_z(&[1.1, 0.2, 0.3], &c, 1.0, 0.25), 0.25));
        assert!(close(dtorus_x(&[0.1, 1.45, 0.3], &c, 1.0, 0.25), 0.0));
        assert!(close(
            dtorus_y(&[0.1, 0.2, 0.3], &c, 1.0, 0.25),
            -(1.0 - 0.25)
        ));
    }

    #[test]
    fn block_signs() {
        let v = [-0.6, -0.4, -0.8];
        assert!(block(&[0.0, 0.0, 0.0], &v, 1.2, 0.8, 1.6) > 0.0);
        assert!(block(&[0.7, 0.0, 0.0], &v, 1.2, 0.8, 1.6) < 0.0);
        assert!(block(&[0.0, 0.0, -0.9], &v, 1.2, 0.8, 1.6) < 0.0);
        assert_eq!(block(&[0.0, 0.0, 0.0], &v, 1.2, -0.1, 1.6), S13);
        // On a face the R-intersection is exactly 0.
        assert_eq!(block(&[0.6, 0.0, 0.0], &v, 1.2, 0.8, 1.6), 0.0);
    }

    #[test]
    fn superellipsoid_with_exponents_one_is_the_ellipsoid() {
        let p = [0.3, -0.2, 0.1];
        let e = ellipsoid(&p, &C0, 1.0, 0.8, 0.6);
        assert!(close(superell(&p, &C0, 1.0, 0.8, 0.6, 1.0, 1.0), e));
        assert_eq!(superell(&p, &C0, 1.0, 0.8, 0.6, 0.0, 1.0), S13);
    }

    #[test]
    fn blobs() {
        let x0 = [0.0, 10.0];
        let y0 = [0.0, 0.0];
        let z0 = [0.0, 0.0];
        // At a blob centre the far blob contributes ~0.
        assert!(close(
            blobby(&C0, &x0, &y0, &z0, &[2.0, 2.0], &[1.5, 1.0], 0.5),
            1.0
        ));
        assert_eq!(blobby(&C0, &[], &[], &[], &[], &[], 0.5), S13);
        // Metaball: centre gives b; at r = d/2 the second piece 1.5·b·(1/2)².
        let mb = metaball(&C0, &x0, &y0, &z0, &[2.0, 1.0], &[1.0, 1.0], 0.0);
        assert!(close(mb, 2.0));
        let mb = metaball(
            &[0.5, 0.0, 0.0],
            &[0.0],
            &[0.0],
            &[0.0],
            &[2.0],
            &[1.0],
            0.0,
        );
        assert!(close(mb, 1.5 * 2.0 * 0.25));
        // Soft: 1 at the centre, 0 at r = d.
        assert!(close(soft(&C0, &[0.0], &[0.0], &[0.0], &[1.0], 0.25), 0.75));
        assert!(close(
            soft(&[1.0, 0.0, 0.0], &[0.0], &[0.0], &[0.0], &[1.0], 0.0),
            0.0
        ));
    }

    #[test]
    fn noise_is_zero_at_origin() {
        assert_eq!(noise_g(&C0, 0.4, 3.0, 0.7), 0.0);
        assert!(noise_g(&[0.1, 0.2, 0.3], 0.4, 3.0, 0.7) != 0.0);
    }

    #[test]
    fn convolution() {
        // A point primitive at distance 0 gives 1.
        assert!(close(conv_point(&C0, &C0, &[1.3], 0.25), 0.75));
        // Line: zero length is the run-time error, here NaN.
        assert!(conv_line(&C0, &[1.0, 1.0, 1.0], &[1.0, 1.0, 1.0], &[1.0], 0.0).is_nan());
        assert!(conv_curve(&C0, &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], &[1.0], 0.0).is_nan());
        // A segment's field is symmetric about its middle, and a curve of one segment equals the line.
        let b = [-1.0, 0.0, 0.0];
        let e = [1.0, 0.0, 0.0];
        let f1 = conv_line(&[0.3, 0.5, 0.0], &b, &e, &[1.1], 0.0);
        let f2 = conv_line(&[-0.3, 0.5, 0.0], &b, &e, &[1.1], 0.0);
        assert!(f1 > 0.0 && (f1 - f2).abs() < 1e-12);
        let cv = conv_curve(
            &[0.3, 0.5, 0.0],
            &[-1.0, 0.0, 0.0, 1.0, 0.0, 0.0],
            &[1.1],
            0.0,
        );
        assert_eq!(cv, f1);
        // On its segment LineR's field is clamped at 1, so the value is 1 − T with 0 < T < 1.
        let lr = conv_line_r(&C0, &[0.0, -0.7, 0.0], &[0.0, 0.7, 0.1], 0.3);
        assert!(lr > 0.0 && lr < 1.0);
        assert_eq!(conv_line_r(&C0, &[], &[], 0.3), 0.0);
        // The mesh of one triangle equals the triangle.
        let v = [0.0, 0.0, -0.5, 1.0, 0.0, -0.5, 0.0, 1.0, -0.5];
        let p = [0.2, 0.3, 0.1];
        let t1 = conv_triangle(&p, &v, &[1.2], 0.0);
        let t2 = conv_mesh(&p, &v, &[1.0, 2.0, 3.0], &[1.2], 0.0);
        assert!(t1 > 0.0 && t1.is_finite());
        assert_eq!(t1, t2);
        assert!(conv_mesh(&p, &v, &[0.0, 2.0, 3.0], &[1.2], 0.0).is_nan());
        assert!(conv_mesh(&p, &v, &[1.0, 2.0, 4.0], &[1.2], 0.0).is_nan());
    }

    #[test]
    fn conv_arc_mutates_its_arrays() {
        let p = [0.5, 0.4, 0.1];
        let mut th = [200.0];
        let mut ang = [0.0];
        let f = conv_arc(
            &p,
            &C0,
            &[0.9],
            &mut th,
            &[0.0, 0.0, 1.0],
            &mut ang,
            &[1.5],
            0.3,
        );
        assert!(f.is_finite());
        assert_eq!(th[0], 180.0);
        assert_eq!(ang[0], EPS);
        let g = conv_arc(
            &p,
            &C0,
            &[0.9],
            &mut th,
            &[0.0, 0.0, 1.0],
            &mut ang,
            &[1.5],
            0.3,
        );
        assert!(g.is_finite() && g != f);
        assert_eq!(ang[0], EPS + EPS);
        let mut th = [400.0];
        conv_arc(
            &p,
            &C0,
            &[0.9],
            &mut th,
            &[0.0, 0.0, 1.0],
            &mut ang,
            &[1.5],
            0.3,
        );
        assert_eq!(th[0], 180.0);
    }

    #[test]
    fn blends() {
        // With a0 = 0 the blends are the plain R-functions.
        assert!(close(blend_uni(3.0, 4.0, 0.0, 1.0, 1.0), 12.0));
        assert!(close(blend_int(3.0, 4.0, 0.0, 1.0, 1.0), 2.0));
        assert!(close(blend_uni(0.0, 0.0, 0.5, 1.0, 1.0), 0.5));
    }

    #[test]
    fn space_mappings_move_the_point() {
        let mut p = [1.0, 2.0, 3.0];
        assert_eq!(shift3d(&mut p, 0.5, -1.0, 2.0), 1.0);
        assert_eq!(p, [0.5, 3.0, 1.0]);
        assert_eq!(scale3d(&mut p, 0.5, 3.0, -1.0), 1.0);
        assert_eq!(p, [1.0, 1.0, -1.0]);
        assert_eq!(stretch3d(&mut p, &[1.0, 0.0, 1.0], 2.0, 4.0, 2.0), 1.0);
        assert_eq!(p, [1.0, 0.25, 0.0]);

        let q = [0.3, -0.7, 1.1];
        type Rot = fn(&mut [f64], f64) -> f64;
        for rot in [rotate3d_x as Rot, rotate3d_y, rotate3d_z] {
            let mut p = q;
            assert_eq!(rot(&mut p, 0.9), 1.0);
            assert!(p != q);
            assert_eq!(rot(&mut p, -0.9), 1.0);
            for (a, b) in p.iter().zip(q) {
                assert!((a - b).abs() < 1e-14);
            }
        }
        let mut p = [1.0, 0.0, 5.0];
        rotate3d_z(&mut p, std::f64::consts::FRAC_PI_2);
        assert!(p[0].abs() < 1e-15 && (p[1] + 1.0).abs() < 1e-15 && p[2] == 5.0);

        // Twist at the start of the range is a rotation by θ1; taper scales the cross coordinates.
        let mut p = [-1.0, 0.3, 0.4];
        assert_eq!(twist_x(&mut p, -1.0, 1.0, 0.5, 1.2), 1.0);
        let mut r = [-1.0, 0.3, 0.4];
        rotate3d_x(&mut r, 0.5);
        assert_eq!(p, r);
        let mut p = [0.4, 0.0, 0.3];
        assert_eq!(twist_y(&mut p, -1.0, 1.0, 0.0, 0.0), 1.0);
        assert_eq!(p, [0.4, 0.0, 0.3]);
        let mut p = [0.4, 0.2, 1.0];
        assert_eq!(twist_z(&mut p, -1.0, 1.0, 0.0, 1.0), 1.0);
        let mut r = [0.4, 0.2, 1.0];
        rotate3d_z(&mut r, 1.0);
        assert_eq!(p, r);

        let mut p = [0.0, 1.0, 2.0];
        assert_eq!(taper_x(&mut p, -1.0, 1.0, 1.0, 0.5), 1.0);
        assert!(close(p[1], 1.0 / 0.75) && close(p[2], 2.0 / 0.75) && p[0] == 0.0);
        let mut p = [1.0, 5.0, 2.0];
        assert_eq!(taper_y(&mut p, -1.0, 1.0, 1.0, 0.5), 1.0);
        assert_eq!(p, [2.0, 5.0, 4.0]);
        let mut p = [1.0, 2.0, -5.0];
        assert_eq!(taper_z(&mut p, -1.0, 1.0, 1e-9, 0.5), 1.0);
        assert_eq!(p, [1.0, 2.0, -5.0]);

        // At the target the cubic map moves the point back to the source.
        let mut p = [0.2, 1.2, 0.0];
        let (s, t, b) = ([0.0, 0.8, 0.0], [0.2, 1.2, 0.0], [0.7, 0.7, 0.7]);
        assert_eq!(space_map_cubic(&mut p, &s, &t, &b), 1.0);
        assert!(close(p[0], 0.0) && close(p[1], 0.8) && p[2] == 0.0);
        let mut p = [0.2, 1.2, 0.0];
        assert_eq!(space_map_exp(&mut p, &s, &t, &b), 1.0);
        assert!(close(p[0], 0.0) && close(p[1], 0.8));
        // Far away the cubic map does nothing, the exponential one a little.
        let mut p = [9.0, 9.0, 9.0];
        space_map_cubic(&mut p, &s, &t, &b);
        assert_eq!(p, [9.0, 9.0, 9.0]);

        // Short point arrays: the existing components are written, nothing panics.
        let mut p = [1.0];
        shift3d(&mut p, 0.5, 0.0, 0.0);
        assert_eq!(p, [0.5]);
    }

    fn poly(c: [f64; 5], t: f64) -> f64 {
        (((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]
    }

    #[test]
    fn quartic_solver_finds_known_roots() {
        // (t − 1)(t − 2)(t + 1)(t + 3) = t⁴ + t³ − 7t² − t + 6
        let c = [1.0, 1.0, -7.0, -1.0, 6.0];
        let r = quartic(c[0], c[1], c[2], c[3], c[4]);
        assert_eq!(r.n, 4);
        let mut got: Vec<f64> = r.as_slice().to_vec();
        got.sort_by(f64::total_cmp);
        for (g, want) in got.iter().zip([-3.0, -1.0, 1.0, 2.0]) {
            assert!((g - want).abs() < 1e-9, "{got:?}");
            assert!(poly(c, *g).abs() < 1e-9);
        }
        // c0 = 0: the zero root first.
        let r = quartic(1.0, 0.0, -1.0, 0.0, 0.0);
        assert_eq!(r.get(0), 0.0);
        assert!(r.n >= 3 && r.get(5).is_nan());
        // Cubic with three real roots: (t − 1)(t − 2)(t − 3).
        let r = cubic(1.0, -6.0, 11.0, -6.0);
        assert_eq!(r.n, 3);
        for &t in r.as_slice() {
            assert!((((t - 6.0) * t + 11.0) * t - 6.0).abs() < 1e-9);
        }
        assert_eq!(quadratic(1.0, 0.0, 1.0).n, 0);
        assert_eq!(linear(0.0, 1.0).n, 0);
        assert_eq!(fdiv(0.0, 0.0), 0.0);
        assert_eq!(fdiv(-3.0, 0.0), -LARGE);
    }

    #[test]
    fn sardf_operations() {
        for &(a, b) in &[
            (0.3, 0.5),
            (-0.2, 0.4),
            (-0.3, -0.25),
            (0.6, -0.1),
            (0.05, 0.07),
            (-0.01, -0.02),
        ] {
            assert_eq!(d_sub(a, b, 0.3, 0.5), d_int(a, -b, 0.3, 0.5));
        }
        // Opposite signs: union takes the positive one, intersection the negative one.
        assert_eq!(d_uni(-0.2, 0.4, 0.3, 0.5), 0.4);
        assert_eq!(d_int(-0.2, 0.4, 0.3, 0.5), -0.2);
        // Far from each other (outside the band) the bounded approach is max/min.
        assert_eq!(d_uni(-5.0, -0.5, 0.3, 0.5), -0.5);
        assert_eq!(d_int(5.0, 0.5, 0.3, 0.5), 0.5);
        // Inside the bounded region the quartic branch is used and lies between the two and the min/max.
        let u = d_uni(-0.05, -0.06, 0.3, 0.5);
        assert!(u.is_finite() && u > -0.05, "{u}");
        let i = d_int(0.05, 0.06, 0.3, 0.5);
        assert!(i.is_finite() && i < 0.05, "{i}");
        assert_eq!(d_uni(0.0, 0.0, 0.3, 0.5), 0.0);
        assert_eq!(d_int(f64::NAN, 1.0, 0.3, 0.5), 0.0);
        // Blends: outside the band max/min, inside a smooth value above max (union) / below min (int).
        assert_eq!(d_blend_uni(1.0, -1.0, 0.2), 1.0);
        assert_eq!(d_blend_int(1.0, -1.0, 0.2), -1.0);
        assert!(d_blend_uni(0.1, 0.1, 0.2) > 0.1);
        assert!(d_blend_int(0.1, 0.1, 0.2) < 0.1);
        assert_eq!(d_blend_uni(f64::NAN, 0.0, 0.2), 0.0);
    }

    #[test]
    fn distance_primitives() {
        // Cone: on the axis the distance is |w|·sin(atan R) inside.
        let d = dcone_z(&[0.0, 0.0, 2.0], &C0, 1.0);
        assert!(close(d, 2.0 * std::f64::consts::FRAC_1_SQRT_2));
        assert!(close(dcone_x(&[1.0, 1.0, 0.0], &C0, 1.0), 0.0));
        assert!(dcone_y(&[3.0, 0.1, 0.0], &C0, 1.0) < 0.0);
        // Cylinder along x of radius 0.4.
        assert!(close(
            dcylinder(&[5.0, 0.3, 0.0], &C0, &[2.0, 0.0, 0.0], 0.4),
            0.1
        ));
        // Ellipsoid: on the minor axis the nearest point is the minor vertex (Newton stops at |s| < 1e-6,
        // hence the tolerance); outside on the major axis the gap, negative.
        assert!((dellipsoid(&[0.0, 0.3, 0.0], &C0, 1.2, 0.7, 0.9) - 0.4).abs() < 1e-5);
        assert!((dellipsoid(&[2.0, 0.0, 0.0], &C0, 1.2, 0.7, 0.9) + 0.8).abs() < 1e-6);
        assert_eq!(dellipsoid(&C0, &C0, 1.2, 0.0, 0.9), S13);
    }

    #[test]
    fn bezier_volume_single_weight() {
        let bbox = [-1.0, -1.0, -1.0, 1.0, 1.0, 1.0];
        let w = [0.5];
        // F = Ri(cube, w[0]) for one control point.
        let cube = r_int(r_int(1.0, 1.0), 1.0);
        assert!(close(
            bezier_volume(&C0, 1.0, 1.0, 1.0, &bbox, &w),
            r_int(cube, 0.5)
        ));
        // Degree 1 in x only: linear interpolation of w along x.
        let w2 = [-1.0, 3.0];
        let f = bezier_volume(&[0.5, 0.0, 0.0], 2.0, 1.0, 1.0, &bbox, &w2);
        let cube = r_int(r_int(0.75, 1.0), 1.0);
        assert!(close(f, r_int(cube, 0.25 * w2[0] + 0.75 * w2[1])));
        assert!(bezier_volume(&C0, 22.0, 1.0, 1.0, &bbox, &w).is_nan());
        assert!(bezier_volume(&C0, 3.0, 1.0, 1e300, &bbox, &w).is_nan());
        assert!(close(
            bezier_volume(&C0, 0.0, 1.0, 1.0, &bbox, &w),
            r_int(r_int(r_int(1.0, 1.0), 1.0), 0.0)
        ));
        assert_eq!(BINOM[20][10], 184_756);
    }

    #[test]
    fn sawtooth_terms() {
        assert_eq!(sawtooth(0.3, 1.0, 1.0, 0.5), 0.0);
        assert_eq!(sawtooth(0.3, -7.0, 1.0, 0.5), 0.0);
        assert_eq!(sawtooth(0.3, f64::NAN, 1.0, 0.5), 0.0);
        assert!(sawtooth(0.3, 1e12, 1.0, 0.5).is_nan());
        // Two terms: 0.5 − sin(2π·f·t), scaled by 2/(aπ).
        let v = sawtooth(0.3, 2.0, 1.0, 0.5);
        assert!(close(v, (0.5 - (PI * 0.3).sin()) * (2.0 / PI)));
    }

    #[test]
    fn short_slices_never_panic() {
        let e: [f64; 0] = [];
        let mut m: [f64; 0] = [];
        let one = [1.0];
        let p = [0.1, 0.2, 0.3];
        let mut results = vec![
            sphere(&p, &e, 1.0),
            ellipsoid(&p, &e, 1.0, 1.0, 1.0),
            cylinder_x(&p, &e, 1.0),
            cylinder_y(&p, &e, 1.0),
            cylinder_z(&p, &e, 1.0),
            ell_cyl_x(&p, &e, 1.0, 1.0),
            ell_cyl_y(&p, &e, 1.0, 1.0),
            ell_cyl_z(&p, &e, 1.0, 1.0),
            torus_x(&p, &e, 1.0, 0.5),
            torus_y(&p, &e, 1.0, 0.5),
            torus_z(&p, &e, 1.0, 0.5),
            cone_x(&p, &e, 1.0),
            cone_y(&p, &e, 1.0),
            cone_z(&p, &e, 1.0),
            ell_cone_x(&p, &e, 1.0, 1.0),
            ell_cone_y(&p, &e, 1.0, 1.0),
            ell_cone_z(&p, &e, 1.0, 1.0),
            block(&p, &e, 1.0, 1.0, 1.0),
            superell(&p, &e, 1.0, 1.0, 1.0, 1.0, 1.0),
            blobby(&e, &one, &e, &e, &e, &e, 0.1),
            metaball(&e, &one, &e, &e, &e, &one, 0.1),
            soft(&e, &one, &e, &e, &e, 0.1),
            noise_g(&e, 1.0, 1.0, 1.0),
            conv_point(&p, &e, &one, 0.1),
            conv_line(&p, &e, &e, &one, 0.1),
            conv_curve(&p, &e, &one, 0.1),
            conv_line_r(&p, &e, &[1.0, 2.0, 3.0], 0.5),
            conv_triangle(&p, &e, &one, 0.1),
            conv_mesh(&p, &e, &e, &one, 0.1),
            conv_mesh(&p, &e, &[1e300, -1e300, f64::NAN], &one, 0.1),
            conv_arc(&p, &e, &e, &mut m, &e, &mut [], &one, 0.1),
            bezier_volume(&p, 2.0, 2.0, 2.0, &e, &e),
            dcone_x(&p, &e, 1.0),
            dcone_y(&p, &e, 1.0),
            dcone_z(&p, &e, 1.0),
            dcylinder(&p, &e, &e, 1.0),
            dellipsoid(&p, &e, 1.0, 1.0, 1.0),
            dtorus_x(&p, &e, 1.0, 0.5),
            dtorus_y(&p, &e, 1.0, 0.5),
            dtorus_z(&p, &e, 1.0, 0.5),
        ];
        results.push(scale3d(&mut m, 1.0, 1.0, 1.0));
        results.push(shift3d(&mut m, 1.0, 1.0, 1.0));
        results.push(rotate3d_x(&mut m, 1.0));
        results.push(rotate3d_y(&mut m, 1.0));
        results.push(rotate3d_z(&mut m, 1.0));
        results.push(stretch3d(&mut m, &e, 1.0, 1.0, 1.0));
        results.push(twist_x(&mut m, 0.0, 1.0, 0.0, 1.0));
        results.push(twist_y(&mut m, 0.0, 1.0, 0.0, 1.0));
        results.push(twist_z(&mut m, 0.0, 1.0, 0.0, 1.0));
        results.push(taper_x(&mut m, 0.0, 1.0, 1.0, 2.0));
        results.push(taper_y(&mut m, 0.0, 1.0, 1.0, 2.0));
        results.push(taper_z(&mut m, 0.0, 1.0, 1.0, 2.0));
        results.push(space_map_cubic(&mut m, &[1.0, 2.0, 3.0, 4.0], &e, &e));
        results.push(space_map_exp(&mut m, &[1.0, 2.0], &e, &e));
        let mut two = [0.5, 0.5];
        results.push(space_map_exp(
            &mut two,
            &[0.0, 0.0, 0.0],
            &[0.1, 0.1, 0.1],
            &one,
        ));
        assert!(two[0].is_nan() && two[1].is_nan());
        assert_eq!(results.len(), 55);
        // Missing centre coordinates read NaN; every space mapping still returns 1.
        assert!(results[0].is_nan() && results[17].is_nan() && results[39].is_nan());
        assert!(results[40..].iter().all(|&v| v == 1.0));
        // Empty point arrays are "wrong length" for every chk function.
        assert_eq!(sphere(&e, &e, 1.0), S13);
        assert_eq!(conv_arc(&e, &e, &e, &mut m, &e, &mut [], &one, 0.1), S13);
        assert_eq!(bezier_volume(&e, 1.0, 1.0, 1.0, &e, &e), S13);
    }
}
