//! The twins: the library functions that are not written over the number trait (`crate::library`),
//! here in f64 beside their WGSL twins in `shaders/library/` (ARCHITECTURE.md lists them and why).
//! hfBezierVolume and hfSawtooth loop a number of times that a real argument gives, and hfDUni/hfDInt
//! (and hfDSub through hfDInt) solve a quartic whose root list steers the rest.
//!
//! They follow LIBRARY.md to the bit, as the one library does: the same operations in the same order,
//! the same C library functions and sentinels. Loop counts derived from reals are clamped (hfSawtooth
//! at 1 000 000 terms, hfBezierVolume at 21 control points per axis, both giving NaN beyond), so that
//! nothing here can panic, hang or allocate.

// The library's own signatures have up to 8 arguments, and its formulas use the paper's one-letter names.
#![allow(clippy::too_many_arguments, clippy::many_single_char_names)]

use std::f64::consts::PI;

use crate::library::num::Num;
use crate::library::S13;

/// Zero threshold of the SARDF operations.
pub const T7: f64 = 1e-7;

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

/// The three elements `a[base..base+3]` (NaN past the end).
#[inline]
fn at3(a: &[f64], base: usize) -> [f64; 3] {
    [
        at(a, base),
        at(a, base.saturating_add(1)),
        at(a, base.saturating_add(2)),
    ]
}

/// The "chk" test: the point must have exactly three coordinates.
#[inline]
fn pt3(x: &[f64]) -> Option<[f64; 3]> {
    match x {
        [a, b, c] => Some([*a, *b, *c]),
        _ => None,
    }
}

/// C conversion of a double to an integer, toward zero (saturating; NaN gives 0).
#[inline]
fn trunc(v: f64) -> i64 {
    v as i64
}

// ---------------------------------------------------------------------------------------------------
// §5 Other registered functions

/// Binomial coefficients C(d, i) for d ≤ 20 (all exact in f64); exact mode's Bernstein proofs
/// (`roots::poly::negative_before`) read them too.
pub(crate) const BINOM: [[u64; BEZ_MAX]; BEZ_MAX] = {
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
    f64::r_int(f64::r_int(f64::r_int(cx, cy), cz), sum)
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
    fn bezier_volume_single_weight() {
        let bbox = [-1.0, -1.0, -1.0, 1.0, 1.0, 1.0];
        let w = [0.5];
        // F = Ri(cube, w[0]) for one control point.
        let cube = f64::r_int(f64::r_int(1.0, 1.0), 1.0);
        assert!(close(
            bezier_volume(&C0, 1.0, 1.0, 1.0, &bbox, &w),
            f64::r_int(cube, 0.5)
        ));
        // Degree 1 in x only: linear interpolation of w along x.
        let w2 = [-1.0, 3.0];
        let f = bezier_volume(&[0.5, 0.0, 0.0], 2.0, 1.0, 1.0, &bbox, &w2);
        let cube = f64::r_int(f64::r_int(0.75, 1.0), 1.0);
        assert!(close(f, f64::r_int(cube, 0.25 * w2[0] + 0.75 * w2[1])));
        assert!(bezier_volume(&C0, 22.0, 1.0, 1.0, &bbox, &w).is_nan());
        assert!(bezier_volume(&C0, 3.0, 1.0, 1e300, &bbox, &w).is_nan());
        assert!(close(
            bezier_volume(&C0, 0.0, 1.0, 1.0, &bbox, &w),
            f64::r_int(f64::r_int(f64::r_int(1.0, 1.0), 1.0), 0.0)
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
}
