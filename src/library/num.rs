//! The operations the library is written over: [`Num`] (a real number type) and [`Mem`] (the arrays a
//! call reads and writes). Each backend implements these and nothing of the library itself.
//!
//! A body branches only through [`Num::select`] and the comparisons, never through a Rust `if` on a
//! value: the WGSL tracer then records the branch as a `select`, and an interval type can take the hull
//! of both sides. A loop over an array stays a loop ([`Mem::repeat`]), so the tracer prints one WGSL
//! loop instead of unrolling it. Rust `if`s remain only on what every backend knows while it builds the
//! call: the number of arguments, never their values.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A real number type: `f64` for the reference evaluator, a tracer that records WGSL, intervals.
///
/// The default methods are the forms the original computes; a backend overrides one only where its
/// own arithmetic needs another form of the same function (the `f32/WGSL` adaptations), so that both
/// forms sit side by side here and in the tracer.
pub trait Num:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The result of a comparison.
    type Bool: Copy;

    fn lit(v: f64) -> Self;
    fn truth(b: bool) -> Self::Bool;

    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn exp(self) -> Self;
    /// The natural logarithm (C `log`).
    fn ln(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    fn atan(self) -> Self;
    /// C `pow(self, e)`.
    fn powf(self, e: Self) -> Self;
    /// C `floor`.
    fn floor(self) -> Self;
    /// C's conversion `(int)v` as a real: toward zero, and `INT_MIN` (what x86-64 gives) for NaN and
    /// for values out of `int`'s range.
    fn cint(self) -> Self;
    /// C `fmod(self, o)`.
    fn fmod(self, o: Self) -> Self;

    fn lt(self, o: Self) -> Self::Bool;
    fn le(self, o: Self) -> Self::Bool;
    fn gt(self, o: Self) -> Self::Bool;
    fn ge(self, o: Self) -> Self::Bool;
    /// Exact equality (`==` of the C code, not HyperFun's `=` with EPS).
    fn eq(self, o: Self) -> Self::Bool;
    fn and(a: Self::Bool, b: Self::Bool) -> Self::Bool;
    fn or(a: Self::Bool, b: Self::Bool) -> Self::Bool;
    fn not(a: Self::Bool) -> Self::Bool;

    /// `c ? t : f`. Both sides are computed.
    fn select(c: Self::Bool, t: Self, f: Self) -> Self;

    /// `c ? t() : f()`, for sides that cost something. By default both are computed and selected (the
    /// tracer must record both); a number that knows `c` computes only the side it takes.
    fn select_with(c: Self::Bool, t: impl FnOnce() -> Self, f: impl FnOnce() -> Self) -> Self {
        Self::select(c, t(), f())
    }

    /// R-intersection with ALPHA = 0, `p + q − sqrt(p² + q²)`. f32/WGSL: the prelude's cancellation-free
    /// `hf_inter` (a block's slab products span many orders of magnitude far from the block, and in f32
    /// the rounding of the square root alone is then larger than the near value).
    fn r_int(p: Self, q: Self) -> Self {
        p + q - (p * p + q * q).sqrt()
    }

    /// `self * self`, one value times itself: an interval knows it is never below 0 (two different
    /// values of one interval could be of either sign).
    fn square(self) -> Self {
        self * self
    }

    /// A value that is >= 0 in exact arithmetic (|d|² − (d·a)² of a convolution, with |a| = 1): the
    /// same value at a point, rounding and all, as in the original; an interval drops the part below 0
    /// that only its dependency problem put there (|d|² and (d·a)² of one box taken as independent),
    /// which would otherwise reach a square root or a division and make the whole line.
    fn nonneg(self) -> Self {
        self
    }

    /// The machine epsilon of the point arithmetic: f64's, and f32's in WGSL. For the slack of
    /// [`Num::within`]'s bounds, which must hold the point value with its rounding, not only the exact
    /// value.
    fn epsilon() -> Self {
        Self::lit(f64::EPSILON)
    }

    /// The two ends of the value's enclosure, each as a value of its own: an interval's lower and upper
    /// end, the value itself twice at a point. For the bounds of [`Num::within`] only, where a function
    /// known to be monotone in this value is bounded by its value at an end (an interval computes it
    /// there with the dependency problem gone).
    fn ends(self) -> (Self, Self) {
        (self, self)
    }

    /// A value known to lie between two others in exact arithmetic, which only an interval computes:
    /// it keeps the part of its own enclosure between them. A point keeps its value, rounding, NaN at a
    /// removable singularity and all, as in the original.
    fn within(self, _bounds: impl FnOnce() -> (Self, Self)) -> Self {
        self
    }
}

/// The arrays of one library call: its arguments by position, element reads and writes, and loops over
/// elements.
///
/// An index is `usize` on the CPU and a `u32` expression in WGSL. An index past the end reads NaN and
/// drops the write, as everywhere in hypercast.
pub trait Mem<N: Num> {
    /// An array argument.
    type Arr: Copy;
    /// An element index.
    type Idx: Copy;

    /// Array argument number `k` (0-based, in HyperFun order).
    fn arr(&self, k: usize) -> Self::Arr;
    /// Real argument number `k`.
    fn real(&self, k: usize) -> N;

    fn idx(&self, i: usize) -> Self::Idx;
    /// `i·mul + add`, saturating on the CPU (an index that far is out of range either way).
    fn idx_affine(&self, i: Self::Idx, mul: usize, add: usize) -> Self::Idx;
    /// The 0-based index of element 3·(trunc(v) − 1) for a 1-based vertex number `v`, out of range when
    /// that is negative or `v` is NaN.
    fn idx_vertex(&mut self, v: N) -> Self::Idx;

    fn at(&mut self, a: Self::Arr, i: Self::Idx) -> N;
    fn set(&mut self, a: Self::Arr, i: Self::Idx, v: N);

    /// The declared length, as a loop count.
    fn len(&self, a: Self::Arr) -> Self::Idx;
    /// `ceil(len / step)`: the number of groups `0, step, 2·step, … < len`.
    fn groups(&self, a: Self::Arr, step: usize) -> Self::Idx;
    /// `trunc(len / d)`.
    fn len_div(&self, a: Self::Arr, d: usize) -> Self::Idx;
    /// Whether the array has exactly `n` elements (the library's "chk" test of a point).
    fn has_len(&self, a: Self::Arr, n: usize) -> N::Bool;

    /// `a·b + c` of indices known only when the call runs (the attribute library's `d·i + j` over a
    /// colour table of `d`-element colours), saturating on the CPU.
    fn idx_mad(&self, a: Self::Idx, b: Self::Idx, c: Self::Idx) -> Self::Idx;
    /// `a / b` rounded down, 0 when `b` is 0.
    fn idx_div(&self, a: Self::Idx, b: Self::Idx) -> Self::Idx;
    /// `a − k`, 0 below 0.
    fn idx_sub(&self, a: Self::Idx, k: usize) -> Self::Idx;
    fn idx_min(&self, a: Self::Idx, b: Self::Idx) -> Self::Idx;
    fn idx_eq(&self, a: Self::Idx, b: Self::Idx) -> N::Bool;
    /// The index as a number.
    fn idx_num(&self, i: Self::Idx) -> N;

    /// Row `trunc(v) mod 256` (two's complement) of the attribute library's Perlin permutation
    /// (ATTRIBUTES.md §3.8): a table read at a computed index, which no array argument is.
    fn perm(&mut self, v: N) -> N;
    /// Component `k` of the unit gradient in row `trunc(v) mod 256` of the Perlin tables.
    fn grad(&mut self, v: N, k: usize) -> N;

    /// Runs `body` for `i = 0 .. n`, threading the state `s` through.
    fn repeat<const K: usize>(
        &mut self,
        n: Self::Idx,
        s: [N; K],
        body: impl FnMut(&mut Self, Self::Idx, [N; K]) -> [N; K],
    ) -> [N; K];

    /// At most `max` turns of `body`; each returns whether to stop before taking its new state.
    fn repeat_until<const K: usize>(
        &mut self,
        max: usize,
        s: [N; K],
        body: impl FnMut(&mut Self, [N; K]) -> (N::Bool, [N; K]),
    ) -> [N; K];
}

impl Num for f64 {
    type Bool = bool;

    #[inline]
    fn lit(v: f64) -> f64 {
        v
    }
    #[inline]
    fn truth(b: bool) -> bool {
        b
    }
    #[inline]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline]
    fn exp(self) -> f64 {
        f64::exp(self)
    }
    #[inline]
    fn ln(self) -> f64 {
        f64::ln(self)
    }
    #[inline]
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    #[inline]
    fn cos(self) -> f64 {
        f64::cos(self)
    }
    #[inline]
    fn tan(self) -> f64 {
        f64::tan(self)
    }
    #[inline]
    fn atan(self) -> f64 {
        f64::atan(self)
    }
    #[inline]
    fn powf(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    #[inline]
    fn floor(self) -> f64 {
        f64::floor(self)
    }
    #[inline]
    fn cint(self) -> f64 {
        // In range, C's conversion truncates; everything else is x86-64's "integer indefinite".
        if self > -2147483649.0 && self < 2147483648.0 {
            self.trunc()
        } else {
            -2147483648.0
        }
    }
    #[inline]
    fn fmod(self, o: f64) -> f64 {
        // Rust's `%` on floats is C's fmod, exactly.
        self % o
    }
    #[inline]
    fn lt(self, o: f64) -> bool {
        self < o
    }
    #[inline]
    fn le(self, o: f64) -> bool {
        self <= o
    }
    #[inline]
    fn gt(self, o: f64) -> bool {
        self > o
    }
    #[inline]
    fn ge(self, o: f64) -> bool {
        self >= o
    }
    #[inline]
    fn eq(self, o: f64) -> bool {
        self == o
    }
    #[inline]
    fn and(a: bool, b: bool) -> bool {
        a && b
    }
    #[inline]
    fn or(a: bool, b: bool) -> bool {
        a || b
    }
    #[inline]
    fn not(a: bool) -> bool {
        !a
    }
    #[inline]
    fn select(c: bool, t: f64, f: f64) -> f64 {
        if c {
            t
        } else {
            f
        }
    }
    #[inline]
    fn select_with(c: bool, t: impl FnOnce() -> f64, f: impl FnOnce() -> f64) -> f64 {
        if c {
            t()
        } else {
            f()
        }
    }
}

/// Where an argument of a CPU call lives in the evaluator's memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// A real, at this memory slot.
    Real(u32),
    /// An array of `len` elements from `base`.
    Array { base: u32, len: u32 },
}

/// A call's arguments laid out in one memory, the way the evaluator lays them out (an array's elements,
/// a real's value), for an analysis that keeps its arrays elsewhere: `array(a)` gives the values of an
/// array argument, `real(i)` the value of argument `i`.
pub fn lay_out<T, I: IntoIterator<Item = T>>(
    args: &[crate::ir::Arg],
    mut array: impl FnMut(crate::ir::ArrayRef) -> I,
    mut real: impl FnMut(usize) -> T,
) -> (Vec<T>, Vec<Slot>) {
    let mut mem = Vec::new();
    let mut slots = Vec::with_capacity(args.len());
    for (i, a) in args.iter().enumerate() {
        let at = mem.len() as u32;
        match a {
            crate::ir::Arg::Array(arr) => {
                mem.extend(array(*arr));
                slots.push(Slot::Array {
                    base: at,
                    len: mem.len() as u32 - at,
                });
            }
            crate::ir::Arg::Real(_) | crate::ir::Arg::Str(_) => {
                slots.push(Slot::Real(at));
                mem.push(real(i));
            }
        }
    }
    (mem, slots)
}

/// The arrays of a call on the CPU: one flat memory of values (`f64` or intervals) and the arguments'
/// places in it. Writes go straight to the memory, as the original's library writes through its
/// pointers.
#[derive(Debug)]
pub struct CpuMem<'a, T> {
    pub mem: &'a mut [T],
    pub args: &'a [Slot],
}

/// What a CPU memory must know of its numbers to run loops and vertex lookups: a decided comparison
/// and a single value.
pub trait CpuNum: Num {
    /// The comparison's answer when it is decided (always for `f64`).
    fn known(b: Self::Bool) -> Option<bool>;
    /// The single value this stands for, if it is one.
    fn point(self) -> Option<f64>;
    /// What stands for any value at all (a loop's state after an exit it can't decide).
    fn unknown() -> Self;
    /// What stands for any value in `[lo, hi]` (a table read at an index that is not one value).
    fn between(lo: f64, hi: f64) -> Self;
}

impl CpuNum for f64 {
    #[inline]
    fn known(b: bool) -> Option<bool> {
        Some(b)
    }
    #[inline]
    fn point(self) -> Option<f64> {
        Some(self)
    }
    /// Never needed: every f64 comparison is decided.
    fn unknown() -> f64 {
        f64::NAN
    }
    /// Never needed: every f64 is one value.
    fn between(_: f64, _: f64) -> f64 {
        f64::NAN
    }
}

/// The Perlin row that `v` names: `trunc(v) & 255`, in two's complement.
fn perlin_row(v: f64) -> usize {
    // `as i64` truncates and saturates (NaN gives 0, as C's INT_MIN & 255 does).
    ((v as i64) & 255) as usize
}

/// An index that may be any (a vertex number that is an interval): what it reads is
/// [`CpuNum::unknown`]. `idx_affine` saturates, so it stays this value.
const UNKNOWN_INDEX: usize = usize::MAX;

impl<T: CpuNum> Mem<T> for CpuMem<'_, T> {
    type Arr = (usize, usize);
    type Idx = usize;

    fn arr(&self, k: usize) -> (usize, usize) {
        match self.args.get(k) {
            Some(Slot::Array { base, len }) => (*base as usize, *len as usize),
            _ => (0, 0),
        }
    }

    fn real(&self, k: usize) -> T {
        match self.args.get(k) {
            Some(Slot::Real(s)) => self.mem[*s as usize],
            _ => T::lit(f64::NAN),
        }
    }

    #[inline]
    fn idx(&self, i: usize) -> usize {
        i
    }

    #[inline]
    fn idx_affine(&self, i: usize, mul: usize, add: usize) -> usize {
        i.saturating_mul(mul).saturating_add(add)
    }

    fn idx_vertex(&mut self, v: T) -> usize {
        // C's conversion toward zero (saturating, NaN gives 0). Only a single value names a vertex; a
        // wider interval may name any, so its reads are unknown ([`UNKNOWN_INDEX`]).
        let Some(v) = v.point() else {
            return UNKNOWN_INDEX;
        };
        (v as i64)
            .checked_sub(1)
            .and_then(|i| i.checked_mul(3))
            .and_then(|i| usize::try_from(i).ok())
            .unwrap_or(usize::MAX / 2)
    }

    #[inline]
    fn at(&mut self, (base, len): (usize, usize), i: usize) -> T {
        if i == UNKNOWN_INDEX {
            return T::unknown();
        }
        if i < len {
            self.mem[base + i]
        } else {
            T::lit(f64::NAN)
        }
    }

    #[inline]
    fn set(&mut self, (base, len): (usize, usize), i: usize, v: T) {
        if i < len {
            self.mem[base + i] = v;
        }
    }

    #[inline]
    fn len(&self, (_, len): (usize, usize)) -> usize {
        len
    }

    #[inline]
    fn groups(&self, (_, len): (usize, usize), step: usize) -> usize {
        len.div_ceil(step)
    }

    #[inline]
    fn len_div(&self, (_, len): (usize, usize), d: usize) -> usize {
        len / d
    }

    #[inline]
    fn has_len(&self, (_, len): (usize, usize), n: usize) -> T::Bool {
        T::truth(len == n)
    }

    #[inline]
    fn idx_mad(&self, a: usize, b: usize, c: usize) -> usize {
        a.saturating_mul(b).saturating_add(c)
    }

    #[inline]
    fn idx_div(&self, a: usize, b: usize) -> usize {
        a.checked_div(b).unwrap_or(0)
    }

    #[inline]
    fn idx_sub(&self, a: usize, k: usize) -> usize {
        a.saturating_sub(k)
    }

    #[inline]
    fn idx_min(&self, a: usize, b: usize) -> usize {
        a.min(b)
    }

    #[inline]
    fn idx_eq(&self, a: usize, b: usize) -> T::Bool {
        T::truth(a == b)
    }

    #[inline]
    fn idx_num(&self, i: usize) -> T {
        T::lit(i as f64)
    }

    fn perm(&mut self, v: T) -> T {
        match v.point() {
            Some(v) => T::lit(f64::from(super::attributes::perlin().p[perlin_row(v)])),
            None => T::between(0.0, 255.0),
        }
    }

    fn grad(&mut self, v: T, k: usize) -> T {
        match v.point() {
            Some(v) => T::lit(super::attributes::perlin().g[perlin_row(v)][k]),
            None => T::between(-1.0, 1.0),
        }
    }

    #[inline]
    fn repeat<const K: usize>(
        &mut self,
        n: usize,
        mut s: [T; K],
        mut body: impl FnMut(&mut Self, usize, [T; K]) -> [T; K],
    ) -> [T; K] {
        for i in 0..n {
            s = body(self, i, s);
        }
        s
    }

    fn repeat_until<const K: usize>(
        &mut self,
        max: usize,
        mut s: [T; K],
        mut body: impl FnMut(&mut Self, [T; K]) -> (T::Bool, [T; K]),
    ) -> [T; K] {
        for _ in 0..max {
            let (stop, next) = body(self, s);
            match T::known(stop) {
                Some(true) => break,
                Some(false) => s = next,
                // An exit that can't be decided (an interval) leaves nothing known of the state.
                None => return [T::unknown(); K],
            }
        }
        s
    }
}
