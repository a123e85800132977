//! LIBRARY.md §2: convolution surfaces with the Cauchy kernel 1/(1 + s²r²)².

use super::num::{Mem, Num};
use super::primitives::point;
use super::{at3, guard, sq, EPS, S13};

/// `|PQ|` = sqrt of the squared differences, first point minus second, per component.
fn dist3<N: Num>(p: [N; 3], q: [N; 3]) -> N {
    (sq(p[0] - q[0]) + sq(p[1] - q[1]) + sq(p[2] - q[2])).sqrt()
}

fn sub3<N: Num>(p: [N; 3], q: [N; 3]) -> [N; 3] {
    [p[0] - q[0], p[1] - q[1], p[2] - q[2]]
}

/// hfConvPoint(x, vect, S, T): points `vect[3n..3n+2]`, N = len(S).
pub fn conv_point<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, vect: M::Arr, s: M::Arr, t: N) -> N {
    let (ok, p) = point(m, x);
    let n = m.len(s);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, i, [f]| {
        let sn = m.at(s, i);
        let base = m.idx_affine(i, 3, 0);
        let q = at3(m, vect, base);
        let r2 = sq(q[0] - p[0]) + sq(q[1] - p[1]) + sq(q[2] - p[2]);
        let k = N::lit(1.0) + sn * sn * r2;
        [f + N::lit(1.0) / (k * k)]
    });
    guard(ok, f - t, S13)
}

/// The closed-form line-segment integral `seg(B, E, s)` added to `f`; a zero-length segment (the
/// original's run-time error) makes `f` NaN for good.
fn seg<N: Num>(f: N, p: [N; 3], b: [N; 3], e: [N; 3], s: N) -> N {
    let (one, two) = (N::lit(1.0), N::lit(2.0));
    let l = dist3(e, b);
    let ax = (e[0] - b[0]) / l;
    let ay = (e[1] - b[1]) / l;
    let az = (e[2] - b[2]) / l;
    let [dx, dy, dz] = sub3(p, b);
    let xx = dx * ax + dy * ay + dz * az;
    let dd = sq(dx) + sq(dy) + sq(dz);
    let pp = (one + sq(s) * (dd - sq(xx)).nonneg()).sqrt();
    // |P − E|², >= 0 too.
    let q = (one + s * s * (dd + l * l - two * l * xx).nonneg()).sqrt();
    let v = xx / (two * pp * pp * (pp * pp + s * s * xx * xx))
        + (l - xx) / (two * pp * pp * q * q)
        + ((s * xx / pp).atan() + (s * (l - xx) / pp).atan()) / (two * s * pp * pp * pp);
    let v = v.within(|| (v, line_bound([dx, dy, dz], [ax, ay, az], xx, l, s)));
    N::select(l.eq(N::lit(0.0)), N::lit(f64::NAN), f + v)
}

/// An upper bound of the kernel integrated along a segment of length `l` with the unit direction `a`,
/// from a point `d` away from its start (`xx` = d·a), for the interval form's [`Num::within`]: with h the
/// distance to the segment's line and k = 1 + s²h², the integral is F(l − xx) − F(−xx) for
/// F(u) = ∫_0^u dt/(k + s²t²)² = u/(2k(k + s²u²)) + atan(|s|u/√k)/(2|s|k^1.5). It grows with the
/// window's upper end and falls with its lower end and with k, so its value at their ends bounds the
/// whole box, where the closed form's interval spreads over several times that (xx, the distance to
/// the line and the ends all move with the point).
fn line_bound<N: Num>(d: [N; 3], a: [N; 3], xx: N, l: N, s: N) -> N {
    let (one, two) = (N::lit(1.0), N::lit(2.0));
    // h² = |d × a|²: each component is linear in d, so each has its exact range.
    let h2 = sq(d[1] * a[2] - d[2] * a[1])
        + sq(d[2] * a[0] - d[0] * a[2])
        + sq(d[0] * a[1] - d[1] * a[0]);
    let s = s.abs();
    let (k, _) = (one + sq(s) * h2).ends();
    let (xx_lo, xx_hi) = xx.ends();
    let rk = k.sqrt();
    let f = |u: N| u / (two * k * (k + sq(s) * sq(u))) + (s * u / rk).atan() / (two * s * k * rk);
    let (up, down) = (f(l - xx_lo), f(-xx_hi));
    // The closed form's point value is rounded in a few dozen operations of numbers about this size.
    up - down + N::lit(64.0) * N::epsilon() * (up.abs() + down.abs())
}

/// hfConvLine(x, begin, end, S, T): segment n from `begin[3n..]` to `end[3n..]`, N = len(S).
pub fn conv_line<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    begin: M::Arr,
    end: M::Arr,
    s: M::Arr,
    t: N,
) -> N {
    segments(m, x, (begin, 0), (end, 0), s, t)
}

/// The sum of `seg` over segments n = 0 .. len(S), from `begin.0[3n + begin.1 ..]` to
/// `end.0[3n + end.1 ..]`, minus T.
fn segments<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    begin: (M::Arr, usize),
    end: (M::Arr, usize),
    s: M::Arr,
    t: N,
) -> N {
    let (ok, p) = point(m, x);
    let n = m.len(s);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, i, [f]| {
        let sn = m.at(s, i);
        let (b0, e0) = (m.idx_affine(i, 3, begin.1), m.idx_affine(i, 3, end.1));
        let (b, e) = (at3(m, begin.0, b0), at3(m, end.0, e0));
        [seg(f, p, b, e, sn)]
    });
    guard(ok, f - t, S13)
}

/// hfConvCurve(x, vect, S, T): polyline through the N+1 points of `vect`, N = len(S).
pub fn conv_curve<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, vect: M::Arr, s: M::Arr, t: N) -> N {
    segments(m, x, (vect, 0), (vect, 3), s, t)
}

/// hfConvLineR(x, begin, end, R): segments of radius R, automatic threshold, field clamped at 1.
/// N = trunc(len(end)/3); no zero-length check (l = 0 simply gives NaN, as in the original).
pub fn conv_line_r<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, begin: M::Arr, end: M::Arr, r: N) -> N {
    let (ok, pos) = point(m, x);
    let (one, two) = (N::lit(1.0), N::lit(2.0));
    let s = N::select(r.lt(one), one / r, one);
    let nseg = m.len_div(end, 3);
    let [thr, f] = m.repeat(nseg, [N::lit(0.0), N::lit(0.0)], |m, n, [_, f]| {
        let base = m.idx_affine(n, 3, 0);
        let b = at3(m, begin, base);
        let e = at3(m, end, base);
        let l = dist3(e, b);
        let ax = (e[0] - b[0]) / l;
        let ay = (e[1] - b[1]) / l;
        let az = (e[2] - b[2]) / l;
        let [dx, dy, dz] = sub3(pos, b);
        let xx = dx * ax + dy * ay + dz * az;
        // The threshold is seg()'s field at distance R from the axis, level with the segment's start;
        // each segment overwrites it, so the LAST segment's threshold is used.
        let pt = (one + (s * s) * (r * r)).sqrt();
        let qt2 = one + (s * s) * (r * r + l * l);
        let thr = l / (two * (pt * pt) * qt2) + (s * l / pt).atan() / (two * s * (pt * pt) * pt);
        let p = (one + (s * s) * (sq(dx) + sq(dy) + sq(dz) - sq(xx)).nonneg()).sqrt();
        let q2 = one + (s * s) * (sq(dx) + sq(dy) + sq(dz) + l * l - two * l * xx).nonneg();
        let ft = xx / (two * p * p * (p * p + s * s * xx * xx))
            + (l - xx) / (two * p * p * q2)
            + ((s * xx / p).atan() + (s * (l - xx) / p).atan()) / (two * s * p * p * p);
        // The field is clamped at 1: once it reaches 1 further segments are not added.
        let g = f + ft;
        let g = N::select(g.gt(one), one, g);
        [thr, N::select(f.lt(one), g, f)]
    });
    guard(ok, f - thr, S13)
}

/// Picks `a` or `b` per component.
fn select3<N: Num>(c: N::Bool, a: [N; 3], b: [N; 3]) -> [N; 3] {
    [0, 1, 2].map(|k| N::select(c, a[k], b[k]))
}

/// The closed-form triangle integral `tri(A1, A2, A3, s)` (degenerate triangles give NaN/inf).
fn tri<N: Num>(p: [N; 3], a1: [N; 3], a2: [N; 3], a3: [N; 3], s: N) -> N {
    let (one, two) = (N::lit(1.0), N::lit(2.0));
    let l0 = dist3(a2, a1);
    let l1 = dist3(a3, a2);
    let l2 = dist3(a1, a3);
    // Relabel so that A1A2 is the longest edge.
    let first = N::and(l1.ge(l2), l1.gt(l0));
    let second = N::and(l2.ge(l1), l2.gt(l0));
    let relabel = |x: [N; 3], y: [N; 3], z: [N; 3]| select3(first, y, select3(second, z, x));
    let (a1, a2, a3) = (
        relabel(a1, a2, a3),
        relabel(a2, a3, a1),
        relabel(a3, a1, a2),
    );
    let l0 = dist3(a2, a1);
    let e = sub3(a2, a1);
    let g = sub3(a1, a3);
    let t = -(e[0] * g[0] + e[1] * g[1] + e[2] * g[2]) / (l0 * l0);
    // Foot of the altitude from A3.
    let bf = [a1[0] + t * e[0], a1[1] + t * e[1], a1[2] + t * e[2]];
    let d = sub3(p, bf);
    let uu = sub3(a2, bf);
    let un = (sq(uu[0]) + sq(uu[1]) + sq(uu[2])).sqrt();
    let uu = [uu[0] / un, uu[1] / un, uu[2] / un];
    let vv = sub3(a3, bf);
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
    let mm = e2 * gg + u * h;
    let k = u * h - e1 * gg;
    let c2 = one / (s * s) + d2 - u * u;
    let c = c2.sqrt();
    let q = c2 - v * v;
    let w = c2 - two * v * h + h * h;
    let a2s = (e1 * e1) * w + (h * h) * (q + u * u) - two * e1 * h * u * gg;
    let aa = a2s.sqrt();
    let b2s = (e2 * e2) * w + (h * h) * (q + u * u) + two * e2 * h * u * gg;
    let bb = b2s.sqrt();
    let n1 = e1 + u;
    let n2 = e2 - u;
    let n3 = e1 * n1 + v * h;
    let n4 = -e1 * u - gg * h;
    let n5 = -e2 * n2 - v * h;
    let n6 = -e2 * u + gg * h;
    let arc1 = k * ((n3 / aa).atan() + (n4 / aa).atan()) / aa;
    let arc2 = mm * ((n5 / bb).atan() + (n6 / bb).atan()) / bb;
    let arc3 = v * ((n1 / c).atan() + (n2 / c).atan()) / c;
    (arc1 + arc2 + arc3) / (two * q * s)
}

/// hfConvTriangle(x, vect, S, T): triangle n has vertices `vect[9n..]`, `vect[9n+3..]`, `vect[9n+6..]`.
pub fn conv_triangle<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, vect: M::Arr, s: M::Arr, t: N) -> N {
    let (ok, p) = point(m, x);
    let n = m.len(s);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, i, [f]| {
        let sn = m.at(s, i);
        let [b0, b1, b2] = [0, 3, 6].map(|k| m.idx_affine(i, 9, k));
        let (a1, a2, a3) = (at3(m, vect, b0), at3(m, vect, b1), at3(m, vect, b2));
        [f + tri(p, a1, a2, a3, sn)]
    });
    guard(ok, f - t, S13)
}

/// hfConvMesh(x, vect, tri, S, T): triangle n uses the 1-based vertex numbers `trunc(tri[3n..3n+2])`;
/// an out-of-range number reads NaN.
pub fn conv_mesh<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    vect: M::Arr,
    tri_idx: M::Arr,
    s: M::Arr,
    t: N,
) -> N {
    let (ok, p) = point(m, x);
    let n = m.len(s);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, i, [f]| {
        let sn = m.at(s, i);
        let base = m.idx_affine(i, 3, 0);
        let nums = at3(m, tri_idx, base);
        let [a0, a1, a2] = nums.map(|v| {
            let b = m.idx_vertex(v);
            at3(m, vect, b)
        });
        [f + tri(p, a0, a1, a2, sn)]
    });
    guard(ok, f - t, S13)
}

/// Rodrigues rotation about the unit axis (i, j, k) with cosine `c` and sine `s`, in the code's exact form.
fn rot<N: Num>(i: N, j: N, k: N, c: N, s: N, p: [N; 3]) -> [N; 3] {
    let [x, y, z] = p;
    let o = N::lit(1.0) - c;
    [
        (c + i * i * o) * x + (-(k * s) + (i * j) * o) * y + ((j * s) + (k * i) * o) * z,
        ((k * s) + (i * j) * o) * x + (c + (j * j) * o) * y + (-(i * s) + (j * k) * o) * z,
        (-(j * s) + (k * i) * o) * x + ((i * s) + (j * k) * o) * y + (c + (k * k) * o) * z,
    ]
}

/// `log((1+z)·sqrt(1/(1 − z²)))` = atanh(z), written as the code computes it.
fn arc_at<N: Num>(z: N) -> N {
    let one = N::lit(1.0);
    ((one + z) * (one / (one - z * z)).sqrt()).ln()
}

/// Field of an arc of radius `r` and angle `th` (radians) in the local z = 0 plane, starting on +x.
fn arcterm<N: Num>(p: [N; 3], r: N, s: N, th: N) -> N {
    let (one, two) = (N::lit(1.0), N::lit(2.0));
    let [x, y, z] = p;
    let a = two * r * s * s;
    let d2 = sq(x) + sq(y) + sq(z);
    let b = one + (r * r) * (s * s) + (s * s) * d2;
    let r4 = (r * r) * (r * r);
    let s4 = (s * s) * (s * s);
    let e = one + (s * s) * d2;
    let p2 = -r4 * s4 + two * (r * r) * (s * s) * ((s * s) * (d2 - two * sq(z)) - one) - e * e;
    let p1 = p2.abs().sqrt();
    let p3 = p1 * p2;
    let (sn, cs) = (th.sin(), th.cos());
    let f1 = (b * y) / (x * p2 * (a * x - b))
        + (a * (sq(x) + sq(y)) * sn - b * y) / (x * p2 * (a * (x * cs + y * sn) - b));
    let th2 = (th / two).tan();
    // Mathematically p2 < 0 always; the second branch is only reached when p2 is NaN.
    let f2 = N::select_with(
        p2.lt(N::lit(0.0)),
        || two * b * ((-a * y / p1).atan() + ((a * y - (a * x + b) * th2) / p1).atan()) / p3,
        || two * b * (arc_at(a * y / p1) + arc_at(((a * x + b) * th2 - a * y) / p1)) / p3,
    );
    // The closed form is the kernel 1/(1 + s²d²)² integrated along the arc: above 0, and at most the
    // arc's length (radius times angle, or the angle alone for a radius below 1, whichever is more)
    // times the kernel at the nearest point of the whole circle (the whole circle's integral bounds
    // the two halves of an arc over 180° together: `circle_bound`). f1 divides by x, so a box that
    // crosses x = 0, however far from the arc, leaves an interval only these can bound.
    (f1 + f2).within(|| {
        let len = N::select(r.gt(one), r, one) * th.abs();
        (N::lit(0.0), len / sq(circle_k(p, r, s)))
    })
}

/// 1 + s²·dmin², with dmin the distance from `p` (in the arc's plane z = 0, centred) to its circle
/// (of radius |r|: a negative radius draws the same circle, turned by half a turn).
fn circle_k<N: Num>(p: [N; 3], r: N, s: N) -> N {
    let rho = (sq(p[0]) + sq(p[1])).sqrt();
    N::lit(1.0) + sq(s) * (sq(rho - r.abs()) + sq(p[2]))
}

/// The kernel integrated over the whole circle of radius |r| from `p` (in its frame, as for
/// [`arcterm`]), an upper bound of any arc of it: with d² = dmin² + 4ρ|r|·sin²(Δ/2), k = 1 + s²·dmin²
/// and m = 4s²ρ|r|, that is |r|·π(2k + m)/(k(k + m))^1.5 (near the circle, about π/(2s), what a line
/// gives). (2k + m)/(k(k + m))^1.5 falls as k or m (>= 0) grows, so its value at their lower ends
/// bounds a box, without the dependency between k and m.
fn circle_bound<N: Num>(p: [N; 3], r: N, s: N) -> N {
    let r = r.abs();
    let rho = (sq(p[0]) + sq(p[1])).sqrt();
    let k = circle_k(p, r, s).ends().0;
    let m = (N::lit(4.0) * sq(s) * rho * r).ends().0;
    let q = k * (k + m);
    r * N::lit(std::f64::consts::PI) * (N::lit(2.0) * k + m) / (q * q.sqrt())
}

/// hfConvArc(x, center, radius, theta, axis, angle, S, T): arc n has centre `center[3n..]`, radius
/// `radius[n]`, angle `theta[n]` degrees, rotation axis `axis[3n..]` and rotation `angle[n]` degrees.
/// Like the original it MUTATES `angle` (+EPS on every call) and `theta` (clamped to 360, then to 180
/// once its "over π" part has been added), so a second call with the same arrays differs.
#[allow(clippy::too_many_arguments)]
pub fn conv_arc<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    center: M::Arr,
    radius: M::Arr,
    theta: M::Arr,
    axis: M::Arr,
    angle: M::Arr,
    s: M::Arr,
    t: N,
) -> N {
    let (ok, pt) = point(m, x);
    // The original's PI = 3.141592 (sic), so rd·(−180) is not exactly −π.
    #[allow(clippy::approx_constant)]
    let rd = N::lit(3.141592) / N::lit(180.0);
    let eps = N::lit(EPS);
    let n = m.len(s);
    let [f] = m.repeat(n, [N::lit(0.0)], |m, n, [f]| {
        let sn = m.at(s, n);
        let base = m.idx_affine(n, 3, 0);
        let ang = m.at(angle, n) + eps;
        m.set(angle, n, ang);
        // The +EPS nudges keep X away from exactly 0 (a division by X in arcterm).
        let [ai, aj, ak] = at3(m, axis, base);
        let (i, j, k) = (ai + eps, aj + eps, ak + eps);
        let len = (i * i + j * j + k * k).sqrt();
        let len = N::select(len.lt(eps), eps, len);
        let (i, j, k) = (i / len, j / len, k / len);
        let ca = (rd * -ang).cos();
        let sa = (rd * -ang).sin();
        let cen = at3(m, center, base);
        let p = sub3(pt, cen);
        let r = m.at(radius, n);
        let th = m.at(theta, n);
        let th = N::select(th.gt(N::lit(360.0)), N::lit(360.0), th);
        m.set(theta, n, th);
        // Arcs over 180° are split: the part beyond 180° is computed rotated by −180° about z.
        let split = th.gt(N::lit(180.0));
        let over = (th - N::lit(180.0)) * rd;
        let th = N::select(split, N::lit(180.0), th);
        m.set(theta, n, th);
        let q = rot(i, j, k, ca, sa, p);
        let beyond = || {
            let half = rd * N::lit(-180.0);
            let (zero, one) = (N::lit(0.0), N::lit(1.0));
            let q2 = rot(zero, zero, one, half.cos(), half.sin(), q);
            f + arcterm(q2, r, sn, over)
        };
        let g = N::select_with(split, beyond, || f) + arcterm(q, r, sn, th * rd);
        // The arc's share, both halves together, is at most the whole circle's.
        [g.within(|| {
            let most = circle_bound(q, r, sn);
            (f, f + most + N::lit(64.0) * N::epsilon() * most.abs())
        })]
    });
    guard(ok, f - t, S13)
}
