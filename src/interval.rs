//! Intervals of f64 with outward rounding: one more instance of the one library ([`crate::library`]).
//!
//! An [`Interval`] encloses every value its operation can take over its arguments' intervals. Anything
//! that may be NaN or a number (a square root or logarithm of a possibly negative value, `0·inf`, a
//! division by an interval holding 0) is the whole real line, never a false empty interval; a value that
//! is NaN for certain (computed from a NaN) is [`Interval::NAN`], which compares false as NaN does. An interval holds the values the f64 evaluator computes at the points
//! of a box. Results are widened by one ulp each way: `+ − × ÷ sqrt` are correctly rounded in IEEE, so
//! that is enough for them (rounding is monotone: it can't take a value past a rounded end); the C
//! library's transcendental functions are not, and get [`LIBM_ULPS`]. A zero end is not widened: the
//! evaluator's rounded results there are ±0 themselves.
//!
//! This is the minimal instance that shows the trait admits intervals; robust ray casting builds on it.

use crate::library::num::{CpuNum, Num};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// How many ulps a libm transcendental function may be off (glibc documents at most a few).
pub const LIBM_ULPS: u32 = 4;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

/// The answer of a comparison over intervals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tri {
    False,
    True,
    /// True for some values and false for others.
    Maybe,
}

impl Tri {
    fn of(always: bool, never: bool) -> Tri {
        match (always, never) {
            (true, _) => Tri::True,
            (_, true) => Tri::False,
            _ => Tri::Maybe,
        }
    }
}

/// `v` moved `ulps` down; a zero stays: an interval holds the values the f64 evaluator computes, and a
/// result that rounds to ±0 is one of them (a square root of `x·x` over a box touching 0 must not see a
/// negative end).
fn down(v: f64, ulps: u32) -> f64 {
    if v == 0.0 {
        return v;
    }
    (0..ulps).fold(v, |v, _| v.next_down())
}

fn up(v: f64, ulps: u32) -> f64 {
    if v == 0.0 {
        return v;
    }
    (0..ulps).fold(v, |v, _| v.next_up())
}

impl Interval {
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    pub fn new(lo: f64, hi: f64) -> Interval {
        Interval::widened(lo, hi, 0)
    }

    /// A single value; NaN gives [`Interval::NAN`].
    pub fn point(v: f64) -> Interval {
        if v.is_nan() {
            return Interval::NAN;
        }
        Interval::new(v, v)
    }

    /// NaN for certain: what the f64 evaluator computes from a NaN, or reads past an array's end. (An
    /// interval that may be NaN or a number is the whole line.)
    pub const NAN: Interval = Interval {
        lo: f64::NAN,
        hi: f64::NAN,
    };

    pub fn is_nan(self) -> bool {
        self.lo.is_nan()
    }

    /// `[lo, hi]` widened by `ulps` each way; the whole line if either end is NaN.
    pub(crate) fn widened(lo: f64, hi: f64, ulps: u32) -> Interval {
        if lo.is_nan() || hi.is_nan() {
            return Interval::ENTIRE;
        }
        Interval {
            lo: down(lo, ulps),
            hi: up(hi, ulps),
        }
    }

    /// The smallest interval holding all of `vals`, `ulps` wider each way (the whole line if one is
    /// NaN). One pass of plain comparisons: every interval product comes through here, and it was the
    /// bounds search's hottest function with three passes and NaN-aware `min`/`max`.
    fn hull_of(vals: &[f64], ulps: u32) -> Interval {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in vals {
            if v.is_nan() {
                return Interval::ENTIRE;
            }
            if v < lo {
                lo = v;
            }
            if v > hi {
                hi = v;
            }
        }
        Interval::widened(lo, hi, ulps)
    }

    pub fn hull(self, o: Interval) -> Interval {
        match (self.is_nan(), o.is_nan()) {
            (true, true) => return Interval::NAN,
            (true, false) | (false, true) => return Interval::ENTIRE,
            _ => {}
        }
        Interval {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    pub fn is_entire(self) -> bool {
        self.lo == f64::NEG_INFINITY && self.hi == f64::INFINITY
    }

    /// Whether `v` is one of the values: NaN only in the whole line.
    pub fn contains(self, v: f64) -> bool {
        if v.is_nan() {
            self.is_entire() || self.is_nan()
        } else {
            self.lo <= v && v <= self.hi
        }
    }

    /// A monotone non-decreasing function over the interval.
    pub(crate) fn rising(self, f: fn(f64) -> f64, ulps: u32) -> Interval {
        Interval::widened(f(self.lo), f(self.hi), ulps)
    }

    /// `sin` over the interval: the ends, and ±1 where the interval holds a peak.
    fn periodic(self, f: fn(f64) -> f64, peak: f64) -> Interval {
        let two_pi = 2.0 * std::f64::consts::PI;
        // Far from 0 a period is a handful of ulps, and the peak test below means nothing there.
        let far = self.lo.abs().max(self.hi.abs()) > 1e9;
        let short = self.hi - self.lo < two_pi;
        if far || !short {
            return Interval::new(-1.0, 1.0);
        }
        // Peaks (of value +1) at peak + 2kπ and troughs (-1) at peak + π + 2kπ; the interval is shorter
        // than a period, so checking the k just below its start and the next is enough. The test is
        // widened, so a peak that rounding places just outside still counts.
        let holds = |at: f64| {
            let k = ((self.lo - at) / two_pi).floor();
            (0..2).any(|j| {
                let p = at + (k + f64::from(j)) * two_pi;
                p >= self.lo - 1e-9 && p <= self.hi + 1e-9
            })
        };
        let ends = Interval::hull_of(&[f(self.lo), f(self.hi)], LIBM_ULPS);
        Interval {
            lo: if holds(peak + std::f64::consts::PI) {
                -1.0
            } else {
                ends.lo.max(-1.0)
            },
            hi: if holds(peak) { 1.0 } else { ends.hi.min(1.0) },
        }
    }
}

/// `a + b` as rounded, and whether it is exact (Knuth's TwoSum: the rounding error is itself a double).
fn sum(a: f64, b: f64) -> (f64, bool) {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s, err == 0.0 && s.is_finite())
}

/// An end of a sum, widened only when the sum was rounded: a loop counter `i = i + 1` stays a single
/// value, so that `while i < n` stays decided.
fn sum_interval(lo: (f64, bool), hi: (f64, bool)) -> Interval {
    if lo.0.is_nan() || hi.0.is_nan() {
        return Interval::ENTIRE;
    }
    Interval {
        lo: if lo.1 { lo.0 } else { down(lo.0, 1) },
        hi: if hi.1 { hi.0 } else { up(hi.0, 1) },
    }
}

impl Add for Interval {
    type Output = Interval;
    fn add(self, o: Interval) -> Interval {
        if self.is_nan() || o.is_nan() {
            return Interval::NAN;
        }
        sum_interval(sum(self.lo, o.lo), sum(self.hi, o.hi))
    }
}

impl Sub for Interval {
    type Output = Interval;
    fn sub(self, o: Interval) -> Interval {
        if self.is_nan() || o.is_nan() {
            return Interval::NAN;
        }
        sum_interval(sum(self.lo, -o.hi), sum(self.hi, -o.lo))
    }
}

impl Mul for Interval {
    type Output = Interval;
    fn mul(self, o: Interval) -> Interval {
        if self.is_nan() || o.is_nan() {
            return Interval::NAN;
        }
        let p = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        Interval::hull_of(&p, 1)
    }
}

impl Div for Interval {
    type Output = Interval;
    fn div(self, o: Interval) -> Interval {
        if self.is_nan() || o.is_nan() {
            return Interval::NAN;
        }
        if o.lo <= 0.0 && o.hi >= 0.0 {
            return Interval::ENTIRE;
        }
        let q = [
            self.lo / o.lo,
            self.lo / o.hi,
            self.hi / o.lo,
            self.hi / o.hi,
        ];
        Interval::hull_of(&q, 1)
    }
}

impl Neg for Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Num for Interval {
    type Bool = Tri;

    fn lit(v: f64) -> Interval {
        Interval::point(v)
    }

    fn truth(b: bool) -> Tri {
        if b {
            Tri::True
        } else {
            Tri::False
        }
    }

    fn sqrt(self) -> Interval {
        // Entirely below 0: NaN at every point, which robust mode and pruning skip, not the whole line.
        if self.is_nan() || self.hi < 0.0 {
            return Interval::NAN;
        }
        if self.lo < 0.0 {
            return Interval::ENTIRE;
        }
        Interval::widened(self.lo.sqrt(), self.hi.sqrt(), 1).clamp_low(0.0)
    }

    fn abs(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            -self
        } else {
            Interval::new(0.0, self.hi.max(-self.lo))
        }
    }

    fn exp(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        self.rising(f64::exp, LIBM_ULPS).clamp_low(0.0)
    }

    fn ln(self) -> Interval {
        // Entirely below 0: NaN at every point, which robust mode and pruning skip, not the whole line.
        if self.is_nan() || self.hi < 0.0 {
            return Interval::NAN;
        }
        if self.lo < 0.0 {
            return Interval::ENTIRE;
        }
        self.rising(f64::ln, LIBM_ULPS)
    }

    fn sin(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        self.periodic(f64::sin, std::f64::consts::FRAC_PI_2)
    }

    fn cos(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        self.periodic(f64::cos, 0.0)
    }

    fn tan(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        // Monotone between two poles (π/2 + kπ); an interval that may hold one is the whole line.
        let pi = std::f64::consts::PI;
        let k_lo = ((self.lo - pi / 2.0) / pi).floor();
        let k_hi = ((self.hi - pi / 2.0) / pi).floor();
        if k_lo != k_hi || self.hi - self.lo >= pi {
            return Interval::ENTIRE;
        }
        self.rising(f64::tan, LIBM_ULPS)
    }

    fn atan(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        self.rising(f64::atan, LIBM_ULPS)
    }

    fn powf(self, e: Interval) -> Interval {
        if self.is_nan() || e.is_nan() {
            return Interval::NAN;
        }
        // b^e = exp(e·ln b) for b > 0: e·ln b is bilinear, so its extremes are at the corners.
        if self.lo > 0.0 {
            let p = [
                self.lo.powf(e.lo),
                self.lo.powf(e.hi),
                self.hi.powf(e.lo),
                self.hi.powf(e.hi),
            ];
            return Interval::hull_of(&p, LIBM_ULPS).clamp_low(0.0);
        }
        // A base down to 0 with a positive exponent: 0 is the least value.
        if self.lo == 0.0 && e.lo > 0.0 {
            let hi = Interval::hull_of(&[self.hi.powf(e.lo), self.hi.powf(e.hi)], LIBM_ULPS).hi;
            return Interval::new(0.0, hi);
        }
        Interval::ENTIRE
    }

    /// Non-decreasing and exact.
    fn floor(self) -> Interval {
        if self.is_nan() || self.is_entire() {
            return self;
        }
        Interval::new(self.lo.floor(), self.hi.floor())
    }

    /// Non-decreasing within `int`'s range; NaN and values outside it give `INT_MIN`.
    fn cint(self) -> Interval {
        const INT_MIN: f64 = -2147483648.0;
        if self.is_nan() {
            return Interval::point(INT_MIN);
        }
        if self.lo > -2147483649.0 && self.hi < 2147483648.0 {
            return Interval::new(self.lo.trunc(), self.hi.trunc());
        }
        // Some values leave the range (or are NaN, in the whole line): INT_MIN, and up to the
        // largest truncation within it.
        let top = if self.hi < 2147483648.0 {
            self.hi.trunc()
        } else {
            2147483647.0
        };
        Interval::new(INT_MIN, top.max(INT_MIN))
    }

    /// `|fmod(a, b)| < |b|`, with the sign of `a`; one value at a point.
    fn fmod(self, o: Interval) -> Interval {
        if self.is_nan() || o.is_nan() {
            return Interval::NAN;
        }
        if let (Some(a), Some(b)) = (self.point(), o.point()) {
            return Interval::point(a % b);
        }
        // fmod(±inf, b) and fmod(a, 0) are NaN.
        let finite = self.lo.is_finite() && self.hi.is_finite();
        if !finite || o.is_entire() || (o.lo <= 0.0 && o.hi >= 0.0) {
            return Interval::ENTIRE;
        }
        let m = o.lo.abs().max(o.hi.abs());
        Interval::new(
            if self.lo >= 0.0 { 0.0 } else { -m },
            if self.hi <= 0.0 { 0.0 } else { m },
        )
    }

    /// Every comparison with NaN is false.
    fn lt(self, o: Interval) -> Tri {
        if self.is_nan() || o.is_nan() {
            return Tri::False;
        }
        Tri::of(self.hi < o.lo, self.lo >= o.hi)
    }

    fn le(self, o: Interval) -> Tri {
        if self.is_nan() || o.is_nan() {
            return Tri::False;
        }
        Tri::of(self.hi <= o.lo, self.lo > o.hi)
    }

    fn gt(self, o: Interval) -> Tri {
        o.lt(self)
    }

    fn ge(self, o: Interval) -> Tri {
        o.le(self)
    }

    fn eq(self, o: Interval) -> Tri {
        if self.is_nan() || o.is_nan() {
            return Tri::False;
        }
        let point = self.lo == self.hi && o.lo == o.hi;
        Tri::of(point && self.lo == o.lo, self.hi < o.lo || o.hi < self.lo)
    }

    fn and(a: Tri, b: Tri) -> Tri {
        match (a, b) {
            (Tri::False, _) | (_, Tri::False) => Tri::False,
            (Tri::True, Tri::True) => Tri::True,
            _ => Tri::Maybe,
        }
    }

    fn or(a: Tri, b: Tri) -> Tri {
        match (a, b) {
            (Tri::True, _) | (_, Tri::True) => Tri::True,
            (Tri::False, Tri::False) => Tri::False,
            _ => Tri::Maybe,
        }
    }

    fn not(a: Tri) -> Tri {
        match a {
            Tri::True => Tri::False,
            Tri::False => Tri::True,
            Tri::Maybe => Tri::Maybe,
        }
    }

    fn select(c: Tri, t: Interval, f: Interval) -> Interval {
        match c {
            Tri::True => t,
            Tri::False => f,
            Tri::Maybe => t.hull(f),
        }
    }

    fn select_with(c: Tri, t: impl FnOnce() -> Interval, f: impl FnOnce() -> Interval) -> Interval {
        match c {
            Tri::True => t(),
            Tri::False => f(),
            Tri::Maybe => t().hull(f()),
        }
    }

    fn square(self) -> Interval {
        if self.is_nan() {
            return self;
        }
        let (l, h) = (self.lo * self.lo, self.hi * self.hi);
        if self.lo >= 0.0 {
            Interval::widened(l, h, 1).clamp_low(0.0)
        } else if self.hi <= 0.0 {
            Interval::widened(h, l, 1).clamp_low(0.0)
        } else {
            Interval::widened(0.0, l.max(h), 1)
        }
    }

    /// Where the value's own enclosure is the whole line (a division by an interval holding 0), this
    /// also drops NaN: the bounds hold the function's value, which a closed form may lose to 0/0 only at
    /// points of its removable singularities.
    fn within(self, bounds: impl FnOnce() -> (Interval, Interval)) -> Interval {
        if self.is_nan() {
            return self;
        }
        let (lo, hi) = bounds();
        if lo.is_nan() || hi.is_nan() {
            return self;
        }
        let (l, h) = (self.lo.max(lo.lo), self.hi.min(hi.hi));
        if l > h {
            return self;
        }
        Interval::new(l, h)
    }

    fn ends(self) -> (Interval, Interval) {
        if self.is_nan() {
            return (self, self);
        }
        (Interval::point(self.lo), Interval::point(self.hi))
    }

    fn nonneg(self) -> Interval {
        if self.is_nan() || self.hi < 0.0 {
            return self;
        }
        Interval::new(self.lo.max(0.0), self.hi)
    }

    /// `p + q − sqrt(p² + q²)` is non-decreasing in both arguments (each partial derivative is
    /// `1 − p/sqrt(p² + q²)` ≥ 0), so its range is its value at the two corners. The f64 value at a
    /// point is rounded in four operations; the ends are widened by that much of the operands' size.
    fn r_int(p: Interval, q: Interval) -> Interval {
        if p.is_nan() || q.is_nan() {
            return Interval::NAN;
        }
        let f = |a: f64, b: f64| a + b - (a * a + b * b).sqrt();
        let slack = |a: f64, b: f64| 4.0 * f64::EPSILON * (a.abs() + b.abs());
        let (lo, hi) = (f(p.lo, q.lo), f(p.hi, q.hi));
        Interval::widened(lo - slack(p.lo, q.lo), hi + slack(p.hi, q.hi), 1)
    }
}

impl Interval {
    /// Cuts a lower end that widening pushed below a bound the function can't go under.
    fn clamp_low(self, bound: f64) -> Interval {
        if self.is_entire() {
            return self;
        }
        Interval {
            lo: self.lo.max(bound),
            hi: self.hi,
        }
    }
}

impl CpuNum for Interval {
    fn known(b: Tri) -> Option<bool> {
        match b {
            Tri::True => Some(true),
            Tri::False => Some(false),
            Tri::Maybe => None,
        }
    }

    fn point(self) -> Option<f64> {
        (self.lo == self.hi).then_some(self.lo)
    }

    fn unknown() -> Interval {
        Interval::ENTIRE
    }

    fn between(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtins::Func;
    use crate::library::num::{CpuMem, Slot};
    use crate::library::testing::{lib, Arg};

    /// xorshift64*: the tests' own reproducible random numbers.
    struct Rng(u64);

    impl Rng {
        fn unit(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }

        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.unit()
        }
    }

    /// One argument of a random call: an array (a point box, or fixed values) or a real (a point, or an
    /// interval around one).
    enum Spec {
        Box,
        Fixed(Vec<f64>),
        Real { lo: f64, hi: f64, width: f64 },
    }

    /// Random boxes and reals for `f`; at random points inside them the f64 value (and, for a space
    /// mapping, every moved coordinate) must lie in the interval.
    fn check(f: Func, specs: &[Spec], boxes: usize) {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ f as u64);
        for _ in 0..boxes {
            let size = rng.range(1e-3, 2.0);
            let mut ivs: Vec<Vec<Interval>> = Vec::new();
            for s in specs {
                ivs.push(match s {
                    Spec::Box => (0..3)
                        .map(|_| {
                            let lo = rng.range(-3.0, 3.0);
                            Interval::new(lo, lo + size * rng.unit())
                        })
                        .collect(),
                    Spec::Fixed(v) => v.iter().map(|&v| Interval::point(v)).collect(),
                    Spec::Real { lo, hi, width } => {
                        let a = rng.range(*lo, *hi);
                        vec![Interval::new(a, a + width * rng.unit())]
                    }
                });
            }
            // The interval call, on one memory of intervals laid out as the evaluator would.
            let mut mem = Vec::new();
            let mut slots = Vec::new();
            for (s, v) in specs.iter().zip(&ivs) {
                let at = mem.len() as u32;
                slots.push(match s {
                    Spec::Real { .. } => Slot::Real(at),
                    _ => Slot::Array {
                        base: at,
                        len: v.len() as u32,
                    },
                });
                mem.extend_from_slice(v);
            }
            let whole = crate::library::call(
                f,
                &mut CpuMem {
                    mem: &mut mem,
                    args: &slots,
                },
            )
            .expect("generic");
            for _ in 0..20 {
                let vals: Vec<Vec<f64>> = ivs
                    .iter()
                    .map(|v| v.iter().map(|i| rng.range(i.lo, i.hi)).collect())
                    .collect();
                let mut owned = vals.clone();
                let mut args: Vec<Arg> = owned
                    .iter_mut()
                    .zip(specs)
                    .map(|(v, s)| match s {
                        Spec::Real { .. } => Arg::R(v[0]),
                        _ => Arg::M(v.as_mut_slice()),
                    })
                    .collect();
                let v = lib(f, &mut args);
                assert!(
                    whole.contains(v),
                    "{}: {v} outside {whole:?} at {vals:?}",
                    f.name()
                );
                // A space mapping's moved point lies in the moved box.
                if let (Some(Slot::Array { base, len }), Some(moved)) =
                    (slots.first(), owned.first())
                {
                    for (k, c) in moved.iter().enumerate().take(*len as usize) {
                        let iv = mem[*base as usize + k];
                        assert!(iv.contains(*c), "{}: x[{k}] = {c} outside {iv:?}", f.name());
                    }
                }
            }
        }
    }

    fn real(lo: f64, hi: f64) -> Spec {
        Spec::Real { lo, hi, width: 0.5 }
    }

    #[test]
    fn point_values_lie_in_the_intervals_of_library_functions() {
        // CI runs 1,000 boxes per function; HYPERCAST_LONG=1 runs 100,000 (README, long runs).
        let boxes = if std::env::var_os("HYPERCAST_LONG").is_some() {
            100_000
        } else {
            1_000
        };
        let c = || Spec::Fixed(vec![0.25, -0.5, 0.75]);
        check(Func::Sphere, &[Spec::Box, c(), real(0.5, 2.0)], boxes);
        check(
            Func::Ellipsoid,
            &[
                Spec::Box,
                c(),
                real(0.5, 2.0),
                real(0.5, 2.0),
                real(0.5, 2.0),
            ],
            boxes,
        );
        check(
            Func::TorusZ,
            &[Spec::Box, c(), real(1.0, 2.0), real(0.2, 0.5)],
            boxes,
        );
        check(
            Func::Block,
            &[
                Spec::Box,
                c(),
                real(0.5, 2.0),
                real(0.5, 2.0),
                real(0.5, 2.0),
            ],
            boxes,
        );
        check(
            Func::BlendUni,
            &[
                real(-2.0, 2.0),
                real(-2.0, 2.0),
                real(0.1, 1.0),
                real(0.5, 2.0),
                real(0.5, 2.0),
            ],
            boxes,
        );
        check(Func::Rotate3DY, &[Spec::Box, real(-4.0, 4.0)], boxes);
        check(
            Func::TwistZ,
            &[
                Spec::Box,
                real(-2.0, -1.0),
                real(1.0, 2.0),
                real(-1.0, 1.0),
                real(-1.0, 1.0),
            ],
            boxes,
        );
        check(
            Func::ConvPoint,
            &[
                Spec::Box,
                Spec::Fixed(vec![0.0, 0.5, 0.0, 1.0, -1.0, 0.5]),
                Spec::Fixed(vec![1.5, 0.8]),
                real(0.0, 0.5),
            ],
            boxes,
        );
        // The attribute library: table reads at an index that is not one value, truncations and
        // loops whose exit the intervals may not decide.
        check(Func::ANoiseP, &[Spec::Box], boxes);
        check(Func::ATurbulence, &[Spec::Box, real(0.5, 8.0)], boxes);
        check(
            Func::ANoiseG,
            &[Spec::Box, real(0.5, 4.0), real(-2.0, 2.0)],
            boxes,
        );
        check(
            Func::AWave,
            &[
                real(-3.0, 3.0),
                real(0.0, 1.0),
                real(0.0, 1.0),
                real(1.0, 6.0),
            ],
            boxes,
        );
        check(Func::AModulo, &[real(-5.0, 5.0), real(0.5, 2.0)], boxes);
        check(Func::AFloor, &[real(-5.0, 5.0)], boxes);
        check(
            Func::ASmoothStep,
            &[
                real(0.0, 1.0),
                real(0.0, 1.0),
                real(0.0, 1.0),
                real(-1.0, 2.0),
                real(-0.5, 0.0),
                real(1.0, 1.5),
            ],
            boxes,
        );
        check(
            Func::AUnion,
            &[
                real(-2.0, 2.0),
                real(-2.0, 2.0),
                Spec::Fixed(vec![0.0; 3]),
                c(),
                Spec::Fixed(vec![1.0, 0.0, 0.5]),
                real(0.0, 5.0),
            ],
            boxes,
        );
    }

    #[test]
    fn undecided_branches_take_the_hull_and_nan_domains_the_whole_line() {
        let a = Interval::new(-1.0, 2.0);
        assert_eq!(
            Interval::select(a.lt(Interval::point(0.0)), Interval::point(5.0), a),
            Interval::new(-1.0, 5.0)
        );
        assert!(a.sqrt().is_entire());
        assert!(a.ln().is_entire());
        // Entirely outside the domain: NaN at every point, for certain.
        let below = Interval::new(-2.0, -1.0);
        assert!(below.sqrt().is_nan() && below.ln().is_nan());
        assert!(Interval::new(-1.0, 0.0).sqrt().is_entire());
        assert!((Interval::point(1.0) / a).is_entire());
        assert!(Interval::lit(f64::NAN).is_nan() && Interval::lit(f64::NAN).contains(f64::NAN));
        assert!(!Interval::NAN.contains(0.0) && (Interval::NAN + a).is_nan());
        assert_eq!(Interval::NAN.lt(a), Tri::False);
        assert!(Interval::NAN.hull(a).is_entire());
        let s = Interval::new(0.0, 3.0).sin();
        assert_eq!(s.hi, 1.0);
        assert!(s.lo <= 0.0 && s.lo > -1e-15);
        assert_eq!(Interval::new(3.0, 3.5).cos().lo, -1.0);
        // Outward rounding: 0.1 + 0.2 is not exactly 0.3, and both neighbours are kept; an exact sum
        // is not widened.
        let t = Interval::point(0.1) + Interval::point(0.2);
        assert!(t.lo < 0.1 + 0.2 && t.hi > 0.1 + 0.2);
        assert_eq!(
            Interval::point(7.0) + Interval::point(1.0),
            Interval::point(8.0)
        );
        assert_eq!(
            Interval::point(0.5) - Interval::point(2.0),
            Interval::point(-1.5)
        );
    }
}
