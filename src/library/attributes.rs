//! The attribute library (`hfA_*`, ATTRIBUTES.md §3): colours and other attributes of points, written to
//! output arrays (often `s`, the object's attributes). Each body computes what the original's C code
//! computes, in its order; where ATTRIBUTES.md lists a bug of the original (§5), the body keeps it unless
//! it reads or writes outside an array, which here reads NaN or drops the write, as everywhere in
//! hypercast. The deviations are listed in docs/language.md.
//!
//! The original writes its output arrays under an `if`; here each element is written with a `select` of
//! the new value and the old one, so that every backend traces the same straight code. Searches over a
//! table (the lookup tables, the spline's span) are loops over every entry that keep the one that
//! matches, since no array here is read at an index computed from a value.

use super::num::{Mem, Num};
use super::{get3, sq, EPS};
use std::sync::OnceLock;

fn lit<N: Num>(v: f64) -> N {
    N::lit(v)
}

/// The Perlin tables of hfA_NoiseP and hfA_Turbulence (ATTRIBUTES.md §4.3): the original's table build
/// fed with glibc `rand()` after `srand(1)`.
#[derive(Debug)]
pub struct Perlin {
    pub p: [u8; 256],
    pub g: [[f64; 3]; 256],
}

/// glibc's `rand()` (the TYPE_3 additive generator) after `srand(seed)`.
struct GlibcRand {
    r: Vec<u32>,
    k: usize,
}

impl GlibcRand {
    fn new(seed: u32) -> GlibcRand {
        let mut r: Vec<u32> = Vec::with_capacity(344 + 2048);
        r.push(seed);
        for i in 1..31 {
            // 16807·r mod (2³¹ − 1), on the signed 32-bit state glibc keeps.
            let v = (16807 * i64::from(r[i - 1] as i32)) % 2147483647;
            r.push((if v < 0 { v + 2147483647 } else { v }) as u32);
        }
        for i in 31..34 {
            r.push(r[i - 31]);
        }
        let mut g = GlibcRand { r, k: 34 };
        // The first 310 outputs are discarded by srand.
        for _ in 34..344 {
            g.step();
        }
        g
    }

    fn step(&mut self) -> u32 {
        let v = self.r[self.k - 31].wrapping_add(self.r[self.k - 3]);
        self.r.push(v);
        self.k += 1;
        v >> 1
    }
}

/// The tables, built once.
pub fn perlin() -> &'static Perlin {
    static TABLES: OnceLock<Perlin> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut rng = GlibcRand::new(1);
        let mut next = || rng.step();
        let mut p = [0u8; 256];
        let mut g = [[0.0; 3]; 256];
        for i in 0..256 {
            p[i] = i as u8;
            // The original also draws its 1-D and 2-D gradients, which no hfA_* function reads.
            for _ in 0..3 {
                next();
            }
            let v = [(); 3].map(|_| f64::from((next() % 512) as i32 - 256) / 256.0);
            let s = ((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]).sqrt();
            g[i] = v.map(|c| c / s);
        }
        for i in (1..256).rev() {
            let j = (next() % 256) as usize;
            p.swap(i, j);
        }
        Perlin { p, g }
    })
}

/// `out[i] = c ? v : out[i]`: the original's conditional store.
fn store_if<N: Num, M: Mem<N>>(m: &mut M, a: M::Arr, i: M::Idx, c: N::Bool, v: N) {
    let old = m.at(a, i);
    m.set(a, i, N::select(c, v, old));
}

/// hfA_Wave(t, b1, b2, freq), §3.1.
pub fn wave<N: Num>(t: N, b1: N, b2: N, freq: N) -> N {
    let c = (lit::<N>(1.0) + (freq * t).sin()) / lit(2.0);
    N::select(b1.gt(b2), c * (b1 - b2) + b2, c * (b2 - b1) + b1)
}

/// hfA_CheckerBoard(x, block, gap, out, cblock, cgap), §3.2.
pub fn checker_board<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    block: M::Arr,
    gap: M::Arr,
    out: M::Arr,
    cblock: M::Arr,
    cgap: M::Arr,
) -> N {
    let mut inside = N::truth(true);
    for k in 0..3 {
        let i = m.idx(k);
        let (xk, bk, gk) = (m.at(x, i), m.at(block, i), m.at(gap, i));
        let period = gk + bk;
        let lo = period * (xk / period).floor();
        let hi = lo + bk;
        inside = N::and(inside, N::and(lo.lt(xk), xk.lt(hi)));
    }
    let (nb, ng) = (m.len(cblock), m.len(cgap));
    let same = m.idx_eq(nb, ng);
    m.repeat(nb, [], |m, i, []| {
        let v = N::select(inside, m.at(cblock, i), m.at(cgap, i));
        store_if(m, out, i, same, v);
        []
    });
    lit(1.0)
}

/// hfA_Union(f1, f2, out, c1, c2, op), §3.3: the R-union's value, and the colours it chooses.
pub fn union<N: Num, M: Mem<N>>(
    m: &mut M,
    f1: N,
    f2: N,
    out: M::Arr,
    c1: M::Arr,
    c2: M::Arr,
    op: N,
) -> N {
    let u = (f1 + f2) + (sq(f1) + sq(f2)).sqrt();
    let zero = lit::<N>(0.0);
    let first = N::and(f1.ge(zero), f2.lt(zero));
    let second = N::and(f2.ge(zero), f1.lt(zero));
    let k = op.cint();
    let write = u.gt(lit(-EPS));
    let n = m.len(out);
    m.repeat(n, [], |m, i, []| {
        let (a, b, old) = (m.at(c1, i), m.at(c2, i), m.at(out, i));
        let is = |v: f64| k.eq(lit(v));
        // An operator other than 0..4 writes nothing.
        let both = N::select(
            is(0.0),
            a,
            N::select(
                is(1.0),
                b,
                N::select(
                    is(2.0),
                    a + b,
                    N::select(
                        is(3.0),
                        N::select(a.gt(b), b, a),
                        N::select(is(4.0), N::select(a.gt(b), a, b), old),
                    ),
                ),
            ),
        );
        let v = N::select(first, a, N::select(second, b, both));
        m.set(out, i, N::select(write, v, old));
        []
    });
    u
}

/// Gardner noise mapped onto [0, 1], §3.4.
fn g01<N: Num>(u: N, v: N, w: N, phase: N, freq: N) -> N {
    let (ax, ay, az) = (freq * u, freq * v, freq * w);
    let (sx, sy, sz) = (ax.sin(), ay.sin(), az.sin());
    let k = lit::<N>(1.0 / 1.17);
    let one = lit::<N>(1.0);
    let nx = one * sx + k * (ax / lit(1.35) + phase * sz).sin();
    let ny = one * sy + k * (ay / lit(1.35) + phase * sx).sin();
    let nz = one * sz + k * (az / lit(1.35) + phase * sy).sin();
    let s = (nx * ny) * nz;
    let cmin = G01_MIN;
    (s - lit(cmin)) / (lit::<N>(-cmin) - lit(cmin))
}

/// `pow(−1·(2.17/1.17), 3)`, as the C library computes it.
const G01_MIN: f64 = -6.380_013_773_614_475_5;

/// hfA_NoiseG(x, freq, phase), §3.5.
pub fn noise_g<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, freq: N, phase: N) -> N {
    let [x0, x1, x2] = get3(m, x);
    g01(x0, x1, x2, phase, freq)
}

/// The colour of interval `i` of a lookup over `table`, `out[j] = cin[d·i + j]`, where `hit`.
fn copy_colour<N: Num, M: Mem<N>>(m: &mut M, out: M::Arr, cin: M::Arr, i: M::Idx, hit: N::Bool) {
    let d = m.len(out);
    m.repeat(d, [], |m, j, []| {
        let at = m.idx_mad(i, d, j);
        let v = m.at(cin, at);
        store_if(m, out, j, hit, v);
        []
    });
}

/// hfA_Crackles(x, out, freq, cin, table), §3.6, with the original's store of 1.1 into `cin[N]` and
/// without its `break` (a later matching interval wins).
pub fn crackles<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    out: M::Arr,
    freq: N,
    cin: M::Arr,
    table: M::Arr,
) -> N {
    let [x0, x1, x2] = get3(m, x);
    let phase = ((sq(x0).sqrt() + sq(x1).sqrt()) + sq(x2).sqrt()) / lit(3.0);
    let two = lit::<N>(2.0);
    let nx = lit::<N>(-1.0) + g01(x0, x0, x2, phase, freq) * two;
    let ny = lit::<N>(-1.0) + g01(x1, x1, x0, phase, freq) * two;
    let nz = lit::<N>(-1.0) + g01(x2, x2, x1, phase, freq) * two;
    let v = (nx + ny) + nz;
    let q = ((v - v.floor()) * lit(1000.0)).cint();
    let noise =
        (lit::<N>(1.0) + (((q * two) * lit(std::f64::consts::PI)) / lit(1000.0)).sin()) / two;
    lookup_intervals(m, out, cin, table, noise, false)
}

/// hfA_Circles(x, out, cin, table), §3.7: shells of width 1 around the origin; the first matching
/// interval wins.
pub fn circles<N: Num, M: Mem<N>>(
    m: &mut M,
    x: M::Arr,
    out: M::Arr,
    cin: M::Arr,
    table: M::Arr,
) -> N {
    let [x0, x1, x2] = get3(m, x);
    let noise = ((x0 * x0 + x1 * x1) + x2 * x2).sqrt().fmod(lit(1.0));
    lookup_intervals(m, out, cin, table, noise, true)
}

/// The lookup of hfA_Crackles and hfA_Circles: `cin[len(table)] = 1.1`, then the colour of each
/// interval `table[i] <= noise < table[i+1]` (the first one only when `first`).
fn lookup_intervals<N: Num, M: Mem<N>>(
    m: &mut M,
    out: M::Arr,
    cin: M::Arr,
    table: M::Arr,
    noise: N,
    first: bool,
) -> N {
    let n = m.len(table);
    m.set(cin, n, lit(1.1));
    let intervals = m.idx_sub(n, 1);
    m.repeat(intervals, [lit(0.0)], |m, i, [found]| {
        let next = m.idx_affine(i, 1, 1);
        let (lo, hi) = (m.at(table, i), m.at(table, next));
        let mut hit = N::and(lo.le(noise), noise.lt(hi));
        if first {
            hit = N::and(hit, found.eq(lit(0.0)));
        }
        copy_colour(m, out, cin, i, hit);
        [N::select(hit, lit(1.0), found)]
    });
    lit(1.0)
}

/// Perlin's `noise3` with the original's lattice (`t = c + 4096`), §3.8.
fn noise3<N: Num, M: Mem<N>>(m: &mut M, c: [N; 3]) -> N {
    // Per axis: the lattice cell `n` (its row, `n & 255`, is taken by the table reads) and the
    // offsets from its two corners.
    let axis = |c: N| {
        let t = c + lit(4096.0);
        let n = t.cint();
        let r0 = t - n;
        (n, r0, r0 - lit(1.0))
    };
    let (bx, rx0, rx1) = axis(c[0]);
    let (by, ry0, ry1) = axis(c[1]);
    let (bz, rz0, rz1) = axis(c[2]);
    let one = lit::<N>(1.0);
    let i = m.perm(bx);
    let j = m.perm(bx + one);
    let b00 = m.perm(i + by);
    let b10 = m.perm(j + by);
    let b01 = m.perm(i + by + one);
    let b11 = m.perm(j + by + one);
    let s = |r: N| sq(r) * (lit::<N>(3.0) - lit::<N>(2.0) * r);
    let (sx, sy, sz) = (s(rx0), s(ry0), s(rz0));
    let dot = |m: &mut M, row: N, a: N, b: N, c: N| {
        let (q0, q1, q2) = (m.grad(row, 0), m.grad(row, 1), m.grad(row, 2));
        (a * q0 + b * q1) + c * q2
    };
    let lerp = |s: N, a: N, b: N| a + s * (b - a);
    let face = |m: &mut M, bz: N, rz: N| {
        let u = dot(m, b00 + bz, rx0, ry0, rz);
        let v = dot(m, b10 + bz, rx1, ry0, rz);
        let a = lerp(sx, u, v);
        let u = dot(m, b01 + bz, rx0, ry1, rz);
        let v = dot(m, b11 + bz, rx1, ry1, rz);
        let b = lerp(sx, u, v);
        lerp(sy, a, b)
    };
    let c0 = face(m, bz, rz0);
    let d0 = face(m, bz + one, rz1);
    lerp(sz, c0, d0)
}

/// hfA_NoiseP(x), §3.9.
pub fn noise_p<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr) -> N {
    let p = get3(m, x);
    noise3(m, p)
}

/// The most octaves hfA_Turbulence takes: one per binary exponent of a finite f64 of at least 1.
const MAX_OCTAVES: usize = 1025;

/// hfA_Turbulence(x, freq), §3.10: octaves f = freq, freq/2, … while f >= 1.
pub fn turbulence<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr, freq: N) -> N {
    let [x0, x1, x2] = get3(m, x);
    let [t, _] = m.repeat_until(MAX_OCTAVES, [lit(0.0), freq], |m, [t, f]| {
        let stop = N::not(f.ge(lit(1.0)));
        let n = noise3(m, [x0 * f, x1 * f, x2 * f]);
        let t = t + (lit::<N>(2.0) * n - lit(1.0)).abs() / f;
        (stop, [t, f / lit(2.0)])
    });
    t
}

/// hfA_SetColor(f, s, r, g, b), §3.11: always three elements.
pub fn set_color<N: Num, M: Mem<N>>(m: &mut M, f: N, s: M::Arr, rgb: [N; 3]) -> N {
    let c = f.ge(lit(0.0));
    for (k, v) in rgb.into_iter().enumerate() {
        let i = m.idx(k);
        store_if(m, s, i, c, v);
    }
    lit(1.0)
}

/// hfA_SetAttributes(f, s, src), §3.12.
pub fn set_attributes<N: Num, M: Mem<N>>(m: &mut M, f: N, s: M::Arr, src: M::Arr) -> N {
    let c = f.ge(lit(0.0));
    let (ls, lsrc) = (m.len(s), m.len(src));
    let n = m.idx_min(ls, lsrc);
    m.repeat(n, [], |m, i, []| {
        let v = m.at(src, i);
        store_if(m, s, i, c, v);
        []
    });
    lit(1.0)
}

/// hfA_Lerp(out, c1, c2, f, fmin, fmax), §3.13 (hfA_Cerp is the same function in the original).
pub fn lerp<N: Num, M: Mem<N>>(
    m: &mut M,
    out: M::Arr,
    c1: M::Arr,
    c2: M::Arr,
    f: N,
    fmin: N,
    fmax: N,
) -> N {
    let t = (f - fmin) / (fmax - fmin);
    let n = m.len(out);
    m.repeat(n, [], |m, i, []| {
        let (a, b) = (m.at(c1, i), m.at(c2, i));
        let mid = (lit::<N>(1.0) - t) * a + t * b;
        let v = N::select(t.lt(lit(0.0)), a, N::select(t.gt(lit(1.0)), b, mid));
        m.set(out, i, v);
        []
    });
    t
}

/// hfA_Clamp(f, a, b), §3.14.
pub fn clamp<N: Num>(f: N, a: N, b: N) -> N {
    N::select(f.lt(a), a, N::select(f.gt(b), b, f))
}

/// hfA_Step(f, a), §3.14.
pub fn step<N: Num>(f: N, a: N) -> N {
    N::select(f.lt(a), lit(0.0), lit(1.0))
}

/// hfA_Pulse(f, hi, lo), §3.14: the upper bound is the second argument.
pub fn pulse<N: Num>(f: N, hi: N, lo: N) -> N {
    N::select(N::or(f.lt(lo), f.gt(hi)), lit(0.0), lit(1.0))
}

/// hfA_SmoothStep(u1, u2, u3, f, a, b), §3.15: the first three arguments are ignored.
pub fn smooth_step<N: Num>(f: N, a: N, b: N) -> N {
    let t = (f - a) / (b - a);
    let s = sq(t) * (lit::<N>(3.0) - lit::<N>(2.0) * t);
    N::select(f.gt(b), lit(1.0), N::select(f.lt(a), lit(0.0), s))
}

/// hfA_Modulo(a, b), §3.15.
pub fn modulo<N: Num>(a: N, b: N) -> N {
    let n = (a / b).cint();
    let r = a - n * b;
    N::select(r.lt(lit(0.0)), r + b, r)
}

/// hfA_LookUpTable and hfA_SmoothLookUpTable(t, out, cm, e), §3.16: colour k for the first
/// `e[k] <= t < e[k+1]` (blended towards colour k+1 when `smooth`), else the last colour, below
/// `e[0]` too.
pub fn look_up_table<N: Num, M: Mem<N>>(
    m: &mut M,
    smooth: bool,
    t: N,
    out: M::Arr,
    cm: M::Arr,
    e: M::Arr,
) -> N {
    let n = m.len(e);
    let d = m.len(out);
    let i0 = m.idx(0);
    let above = N::not(t.lt(m.at(e, i0)));
    let spans = m.idx_sub(n, 1);
    let [found] = m.repeat(spans, [lit(0.0)], |m, k, [found]| {
        let k1 = m.idx_affine(k, 1, 1);
        let (lo, hi) = (m.at(e, k), m.at(e, k1));
        let hit = N::and(
            N::and(above, found.eq(lit(0.0))),
            N::and(lo.le(t), t.lt(hi)),
        );
        let l = (t - lo) / (hi - lo);
        m.repeat(d, [], |m, j, []| {
            let a = m.idx_mad(k, d, j);
            let c = m.at(cm, a);
            let v = if smooth {
                let b = m.idx_mad(k1, d, j);
                let c1 = m.at(cm, b);
                (lit::<N>(1.0) - l) * c + l * c1
            } else {
                c
            };
            store_if(m, out, j, hit, v);
            []
        });
        [N::select(hit, lit(1.0), found)]
    });
    let last = m.idx_sub(n, 1);
    copy_colour(m, out, cm, last, found.eq(lit(0.0)));
    lit(1.0)
}

/// hfA_Spline(out, knots, t, tmin, tmax), §3.17: uniform Catmull-Rom through knots of `len(out)`
/// elements, with the original's span at `t = tmax` (evaluated at w = 3). That span is before the
/// first knot when there are fewer than six: the original reads the arrays before `knots` there, this
/// gives NaN.
pub fn spline<N: Num, M: Mem<N>>(
    m: &mut M,
    out: M::Arr,
    knots: M::Arr,
    t: N,
    tmin: N,
    tmax: N,
) -> N {
    let n = m.len(out);
    let lk = m.len(knots);
    let count = m.idx_div(lk, n);
    let u = (t - tmin) / (tmax - tmin);
    let spans = m.idx_num(count) - lit(3.0);
    let w = u * spans;
    let k = w.cint();
    let k = N::select(k.ge(spans), spans - lit(3.0), k);
    let w = w - k;
    let below = u.lt(lit(0.0));
    let beyond = u.gt(lit(1.0));
    let last = m.idx_sub(count, 1);
    let span_count = m.idx_sub(count, 3);
    m.repeat(n, [], |m, i, []| {
        let first = m.at(knots, i);
        let at_last = m.idx_mad(last, n, i);
        let final_knot = m.at(knots, at_last);
        let [inside] = m.repeat(span_count, [lit(f64::NAN)], |m, s, [v]| {
            let p = [0, 1, 2, 3].map(|j| {
                let row = m.idx_affine(s, 1, j);
                let at = m.idx_mad(row, n, i);
                m.at(knots, at)
            });
            let c3 = ((lit::<N>(-0.5) * p[0] + lit::<N>(1.5) * p[1]) + lit::<N>(-1.5) * p[2])
                + lit::<N>(0.5) * p[3];
            let c2 = ((lit::<N>(1.0) * p[0] + lit::<N>(-2.5) * p[1]) + lit::<N>(2.0) * p[2])
                + lit::<N>(-0.5) * p[3];
            let c1 = ((lit::<N>(-0.5) * p[0] + lit::<N>(0.0) * p[1]) + lit::<N>(0.5) * p[2])
                + lit::<N>(0.0) * p[3];
            let c0 = ((lit::<N>(0.0) * p[0] + lit::<N>(1.0) * p[1]) + lit::<N>(0.0) * p[2])
                + lit::<N>(0.0) * p[3];
            let value = ((c3 * w + c2) * w + c1) * w + c0;
            [N::select(m.idx_num(s).eq(k), value, v)]
        });
        let v = N::select(below, first, N::select(beyond, final_knot, inside));
        m.set(out, i, v);
        []
    });
    lit(1.0)
}

/// The most turns of hfA_HSVToRGB's wrapping loops. The original loops for ever where `h ± 360 = h`;
/// this stops (a hue more than 360,000 degrees out of range is not wrapped completely).
const MAX_WRAPS: usize = 1000;

/// hfA_RGBToHSV(rgb, hsv), §3.18: the hue in degrees, in (−60, 300], not wrapped.
pub fn rgb_to_hsv<N: Num, M: Mem<N>>(m: &mut M, rgb: M::Arr, hsv: M::Arr) -> N {
    let [r, g, b] = get3(m, rgb);
    let lo = |a: N, b: N| N::select(a.lt(b), a, b);
    let hi = |a: N, b: N| N::select(a.gt(b), a, b);
    let mn = lo(r, lo(g, b));
    let mx = hi(r, hi(g, b));
    let delta = mx - mn;
    let zero = lit::<N>(0.0);
    let s = N::select(mx.gt(zero), delta / mx, zero);
    // The maximum is `a` and not `b`: exactly one of the three holds where delta > 0.
    let is = |a: N, b: N| N::and(mx.eq(a), N::not(mx.eq(b)));
    let h = zero;
    let h = N::select(is(r, g), h + (g - b) / delta, h);
    let h = N::select(is(g, b), h + (lit::<N>(2.0) + (b - r) / delta), h);
    let h = N::select(is(b, r), h + (lit::<N>(4.0) + (r - g) / delta), h);
    let h = N::select(delta.gt(zero), h * lit(60.0), zero);
    super::put3(m, hsv, [h, s, mx]);
    lit(1.0)
}

/// hfA_HSVToRGB(hsv, rgb), §3.19.
pub fn hsv_to_rgb<N: Num, M: Mem<N>>(m: &mut M, hsv: M::Arr, rgb: M::Arr) -> N {
    let [h, s, v] = get3(m, hsv);
    let full = lit::<N>(360.0);
    let [h] = m.repeat_until(MAX_WRAPS, [h], |_, [h]| {
        (N::not(h.lt(lit(0.0))), [h + full])
    });
    let [h] = m.repeat_until(MAX_WRAPS, [h], |_, [h]| (N::not(h.gt(full)), [h - full]));
    let sixty = lit::<N>(60.0);
    let zero = lit::<N>(0.0);
    let first = h.lt(lit(120.0));
    let second = h.lt(lit(240.0));
    let pick = |a: N, b: N, c: N| N::select(first, a, N::select(second, b, c));
    let r = pick(
        (lit::<N>(120.0) - h) / sixty,
        zero,
        (h - lit(240.0)) / sixty,
    );
    let g = pick(h / sixty, (lit::<N>(240.0) - h) / sixty, zero);
    let b = pick(zero, (h - lit(120.0)) / sixty, (full - h) / sixty);
    let one = lit::<N>(1.0);
    let cap = |c: N| N::select(c.lt(one), c, one);
    let mix = |c: N| ((one - s) + s * cap(c)) * v;
    super::put3(m, rgb, [mix(r), mix(g), mix(b)]);
    lit(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtins::Func;
    use crate::library::testing::{lib, Arg::*};

    #[test]
    fn glibc_rand_after_srand_1() {
        let mut r = GlibcRand::new(1);
        let first: Vec<u32> = (0..4).map(|_| r.step()).collect();
        assert_eq!(first, [1804289383, 846930886, 1681692777, 1714636915]);
    }

    #[test]
    fn gardner_bound_is_the_c_librarys_cube() {
        assert_eq!(G01_MIN, f64::from_bits(0xc019_8522_54a6_d09c));
        assert_eq!(G01_MIN, -6.380_013_773_614_475_5);
    }

    /// hfA_RGBToHSV and hfA_HSVToRGB have no reference model: their §3.18/§3.19 cases directly.
    #[test]
    fn hsv_conversions_keep_the_originals_hue_range_and_ties() {
        let hsv = |rgb: [f64; 3]| {
            let mut out = [9.0; 3];
            assert_eq!(lib(Func::ARGBToHSV, &mut [A(&rgb), M(&mut out)]), 1.0);
            out
        };
        assert_eq!(hsv([1.0, 0.0, 0.0]), [0.0, 1.0, 1.0]);
        assert_eq!(hsv([0.0, 0.5, 0.0]), [120.0, 1.0, 0.5]);
        assert_eq!(hsv([0.0, 0.0, 1.0]), [240.0, 1.0, 1.0]);
        // Red the largest with blue above green: a negative hue, not wrapped.
        assert_eq!(hsv([1.0, 0.0, 0.5]), [-30.0, 1.0, 1.0]);
        // r = g the largest takes the second branch: 60·(2 + (b − r)/δ).
        assert_eq!(hsv([1.0, 1.0, 0.0]), [60.0, 1.0, 1.0]);
        assert_eq!(hsv([0.5, 0.5, 0.5]), [0.0, 0.0, 0.5]);
        let rgb = |h: [f64; 3]| {
            let mut out = [9.0; 3];
            lib(Func::AHSVToRGB, &mut [A(&h), M(&mut out)]);
            out
        };
        assert_eq!(rgb([-30.0, 1.0, 1.0]), [1.0, 0.0, 0.5]);
        assert_eq!(rgb([120.0, 1.0, 0.5]), [0.0, 0.5, 0.0]);
        // 360 stays 360 (the last branch), 720 wraps to it.
        assert_eq!(rgb([360.0, 1.0, 1.0]), [1.0, 0.0, 0.0]);
        assert_eq!(rgb([720.0, 1.0, 1.0]), [1.0, 0.0, 0.0]);
        assert_eq!(rgb([30.0, 0.0, 0.8]), [0.8, 0.8, 0.8]);
        // NaN takes the last branch, where `R < 1 ? R : 1` turns NaN into 1.
        assert_eq!(rgb([f64::NAN, 1.0, 1.0]), [1.0, 0.0, 1.0]);
    }

    #[test]
    fn scalar_functions_keep_the_originals_surprises() {
        let r1 = |f: Func, a: &[f64]| {
            let mut args: Vec<_> = a.iter().map(|&v| R(v)).collect();
            lib(f, &mut args)
        };
        // hfA_Pulse: the upper bound comes first.
        assert_eq!(r1(Func::APulse, &[0.5, 1.0, 0.0]), 1.0);
        assert_eq!(r1(Func::APulse, &[0.5, 0.0, 1.0]), 0.0);
        assert_eq!(r1(Func::APulse, &[f64::NAN, 1.0, 0.0]), 1.0);
        // hfA_Floor truncates, and gives INT_MIN out of range.
        assert_eq!(r1(Func::AFloor, &[-1.5]), -1.0);
        assert_eq!(r1(Func::AFloor, &[f64::NAN]), -2147483648.0);
        assert_eq!(r1(Func::AFloor, &[3e11]), -2147483648.0);
        assert_eq!(r1(Func::AModulo, &[-2.5, 1.7]), 0.899_999_999_999_999_9);
        assert_eq!(r1(Func::AModulo, &[-5.0, -3.0]), -5.0);
        assert_eq!(r1(Func::AModulo, &[5.0, -3.0]), 2.0);
        assert_eq!(r1(Func::AModulo, &[4.5, 0.0]), 4.5);
        assert_eq!(r1(Func::AStep, &[f64::NAN, 0.0]), 1.0);
        assert_eq!(r1(Func::ASmoothStep, &[9.0, 9.0, 9.0, 0.5, 0.0, 1.0]), 0.5);
        // Either argument may hold the upper bound.
        let w = r1(Func::AWave, &[std::f64::consts::FRAC_PI_2, 3.0, 1.0, 1.0]);
        assert_eq!(w, 3.0);
        let w = r1(Func::AWave, &[std::f64::consts::FRAC_PI_2, 1.0, 3.0, 1.0]);
        assert_eq!(w, 3.0);
    }

    #[test]
    fn lookup_tables_fall_back_to_the_last_colour_below_the_first_bound() {
        let e = [0.0, 1.0, 2.0];
        let cm = [10.0, 11.0, 20.0, 21.0, 30.0, 31.0];
        let look = |f: Func, t: f64| {
            let mut out = [0.0; 2];
            lib(f, &mut [R(t), M(&mut out), A(&cm), A(&e)]);
            out
        };
        assert_eq!(look(Func::ALookUpTable, 0.5), [10.0, 11.0]);
        assert_eq!(look(Func::ALookUpTable, 1.0), [20.0, 21.0]);
        assert_eq!(look(Func::ALookUpTable, -1.0), [30.0, 31.0]);
        assert_eq!(look(Func::ALookUpTable, 2.0), [30.0, 31.0]);
        assert_eq!(look(Func::ASmoothLookUpTable, 0.5), [15.0, 16.0]);
        assert_eq!(look(Func::ASmoothLookUpTable, -1.0), [30.0, 31.0]);
    }

    #[test]
    fn crackles_and_circles_store_their_stray_value_and_pick_their_match() {
        // Shells of width 1: at radius 1.25 the noise is 0.25, in the first interval.
        let x = [1.25, 0.0, 0.0];
        let table = [0.0, 0.5, 1.0];
        let mut cin = [1.0, 2.0, 3.0, 4.0];
        let mut out = [0.0; 2];
        lib(
            Func::ACircles,
            &mut [A(&x), M(&mut out), M(&mut cin), A(&table)],
        );
        // cin[len(table)] = 1.1 before the lookup, and the caller sees it.
        assert_eq!(cin, [1.0, 2.0, 3.0, 1.1]);
        assert_eq!(out, [1.0, 2.0]);
        // No interval matches: out keeps its values.
        let mut out = [7.0; 2];
        let far = [0.0; 3];
        lib(
            Func::ACircles,
            &mut [A(&far), M(&mut out), M(&mut cin), A(&[0.5, 1.0])],
        );
        assert_eq!(out, [7.0, 7.0]);
    }

    #[test]
    fn spline_passes_through_its_inner_knots_and_takes_the_originals_span_at_tmax() {
        // Seven one-element knots m³: the curve runs from knot 1 to knot 5 (Catmull-Rom is exact for
        // quadratics only, so a cube tells the spans apart).
        let knots: Vec<f64> = (0..7).map(|m| f64::from(m * m * m)).collect();
        let at = |t: f64| {
            let mut out = [0.0];
            lib(
                Func::ASpline,
                &mut [M(&mut out), A(&knots), R(t), R(0.0), R(1.0)],
            );
            out[0]
        };
        assert_eq!(at(0.0), 1.0);
        assert_eq!(at(0.5), 27.0);
        assert_eq!(at(-0.1), 0.0);
        assert_eq!(at(1.1), 216.0);
        // At u = 1 the original takes span S − 3 = 1 (knots 1, 8, 27, 64) at w = 3: 155, not knot 5's
        // 125.
        assert_eq!(at(1.0), 155.0);
    }
}
