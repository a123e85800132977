//! The language's own arithmetic (LANGUAGE.md §6.3, §7, §8), with hypercast's IEEE policy: where the
//! original raises a silent run-time error, these return the IEEE result (±inf or NaN).
//!
//! Shared by every CPU evaluator layer so that point, batch and (later) interval evaluation agree on what
//! each operator means.

use crate::builtins::Func;
use crate::ir::{hf_round, CmpOp, EPS};

/// `b ^ e` exactly as the original computes it: repeated multiplication for integral exponents,
/// `exp(e·log b)` (not `pow`) otherwise.
pub fn pow(b: f64, e: f64) -> f64 {
    if b.abs() < EPS {
        // The original raises an error when e <= EPS (`0^0`, `0^-1`); IEEE pow gives 1 or inf there.
        return if e <= EPS { b.powf(e) } else { 0.0 };
    }
    if e - e.floor() < EPS {
        let n = hf_round(e.abs());
        // The original multiplies n times; past a few dozen factors the result is over- or underflowing or
        // dominated by rounding anyway, and a loop of 10^9 multiplications is no good on a GPU or here.
        let r = if n <= 64.0 {
            let mut r = 1.0;
            for _ in 0..n as u32 {
                r *= b;
            }
            r
        } else {
            b.powf(n)
        };
        return if e < 0.0 { 1.0 / r } else { r };
    }
    (e * b.ln()).exp()
}

/// The vanishing alpha term of the R-functions is kept, because `0·inf` makes an infinite operand give NaN
/// exactly as in the original.
#[inline]
fn rsqrt_term(l: f64, r: f64) -> f64 {
    ((l * l + r * r) - ((2.0 * 0.0) * r) * l).abs().sqrt()
}

#[inline]
pub fn union(l: f64, r: f64) -> f64 {
    l + r + rsqrt_term(l, r)
}

#[inline]
pub fn intersection(l: f64, r: f64) -> f64 {
    l + r - rsqrt_term(l, r)
}

#[inline]
pub fn subtraction(l: f64, r: f64) -> f64 {
    intersection(l, -r)
}

/// A value used as a condition is true when `|v| >= EPS` (so NaN is false).
#[inline]
pub fn truth(v: f64) -> bool {
    v.abs() >= EPS
}

#[inline]
pub fn bool_value(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// `a and b`, `a or b`, `not a` as values 1 or 0, on the truth of their operands (no short circuit: the
/// evaluators have computed both operands already, as the original does).
#[inline]
pub fn and(a: f64, b: f64) -> f64 {
    bool_value(truth(a) && truth(b))
}

#[inline]
pub fn or(a: f64, b: f64) -> f64 {
    bool_value(truth(a) || truth(b))
}

#[inline]
pub fn not(a: f64) -> f64 {
    bool_value(!truth(a))
}

/// A comparison as a value: 1 or 0. `<`, `>`, `<=`, `>=` are plain IEEE comparisons; `=` and `/=` use EPS
/// (LANGUAGE.md §6.2). Any comparison with NaN is 0.
#[inline]
pub fn compare(op: CmpOp, a: f64, b: f64) -> f64 {
    bool_value(match op {
        CmpOp::Lt => a < b,
        CmpOp::Gt => a > b,
        CmpOp::Le => a <= b,
        CmpOp::Ge => a >= b,
        CmpOp::Eq => (a - b).abs() < EPS,
        CmpOp::Ne => (a - b).abs() >= EPS,
    })
}

/// `sign` as hypercast defines it: -1, 0 or 1 (the original always returns 1), NaN for NaN.
fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        v * 0.0
    }
}

/// A one-argument built-in. Library functions never come here.
pub fn call1(f: Func, v: f64) -> f64 {
    match f {
        Func::Sqrt => v.sqrt(),
        Func::Exp => v.exp(),
        Func::Log => v.ln(),
        Func::Logd => v.log10(),
        Func::Sin => v.sin(),
        Func::Cos => v.cos(),
        Func::Tan => v.tan(),
        Func::Asin => v.asin(),
        Func::Acos => v.acos(),
        Func::Atan => v.atan(),
        Func::Abs => v.abs(),
        Func::Sinh => v.sinh(),
        Func::Cosh => v.cosh(),
        Func::Tanh => v.tanh(),
        Func::Sign => sign(v),
        Func::Ceil => v.ceil(),
        Func::Floor => v.floor(),
        Func::Int => v.trunc(),
        Func::Frac => v - v.trunc(),
        _ => f64::NAN,
    }
}

/// A two-argument built-in.
pub fn call2(f: Func, a: f64, b: f64) -> f64 {
    match f {
        // C's fmod on the rounded operands; Rust's `%` on f64 is fmod.
        Func::Mod => hf_round(a) % hf_round(b),
        // Written as the original's ternaries, so that a NaN picks the same operand.
        Func::Max => {
            if a > b {
                a
            } else {
                b
            }
        }
        Func::Min => {
            if a < b {
                a
            } else {
                b
            }
        }
        Func::Atan2 => a.atan2(b),
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_follows_the_original() {
        assert_eq!(pow(2.0, 3.0), 8.0);
        assert_eq!(pow(-2.0, 3.0), -8.0);
        assert_eq!(pow(-2.0, -2.0), 0.25);
        assert_eq!(pow(1e-7, 2.0), 0.0);
        assert!(pow(-2.0, 0.5).is_nan());
        assert_eq!(pow(2.0, 0.5), (0.5 * 2f64.ln()).exp());
        // 3.0000001 counts as an integer exponent: computed as b³.
        assert_eq!(pow(1.5, 3.0000001), 1.5 * 1.5 * 1.5);
        assert_eq!(pow(0.0, 0.0), 1.0);
        assert_eq!(pow(0.0, -1.0), f64::INFINITY);
    }

    #[test]
    fn r_functions_with_alpha_zero() {
        assert_eq!(union(3.0, 4.0), 12.0);
        assert_eq!(intersection(3.0, 4.0), 2.0);
        assert_eq!(subtraction(3.0, -4.0), 2.0);
        assert!(union(f64::INFINITY, 1.0).is_nan());
    }

    #[test]
    fn builtins() {
        assert_eq!(call2(Func::Mod, -2.5, 10.0), -2.0);
        assert_eq!(call2(Func::Mod, 7.0, -2.5), 1.0);
        assert!(call2(Func::Mod, 1.0, 0.2).is_nan());
        assert_eq!(call1(Func::Sign, -5.0), -1.0);
        assert_eq!(call1(Func::Sign, 0.0), 0.0);
        assert_eq!(call1(Func::Int, -2.7), -2.0);
        assert!((call1(Func::Frac, -2.75) + 0.75).abs() < 1e-15);
        assert_eq!(call2(Func::Max, f64::NAN, 1.0), 1.0);
        assert_eq!(call2(Func::Atan2, 1.0, 0.0), std::f64::consts::FRAC_PI_2);
    }
}
