//! The one library's polynomial instance: a number that is a constant, a polynomial in the world
//! coordinates, or what stopped being one, and why. Exact-root analysis runs the library's own bodies on
//! it ([`crate::library::call`]), so the quadrics and the affine space mappings have no second copy here.
//!
//! [`Sym`] must be `Copy` like every library number, so polynomials live in a per-thread arena while one
//! call is analysed ([`with_arena`]) and a `Sym` names its polynomial by index.

use super::poly::{Poly, MAX_DEGREE};
use crate::library::num::{CpuNum, Num};
use std::cell::RefCell;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Why a value is not polynomial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Why {
    /// A function (sqrt, exp, sin, ...) of a value that depends on the point.
    NotPolynomial,
    /// A product above [`MAX_DEGREE`].
    Degree,
    /// A division by zero, or by a value that depends on the point.
    Division,
    /// A branch on a condition that depends on the point, whose sides differ.
    Condition,
}

impl Why {
    pub fn text(self) -> String {
        match self {
            Why::NotPolynomial => "is not polynomial in the point".into(),
            Why::Degree => format!("has a degree above {MAX_DEGREE}"),
            Why::Division => "divides by zero or by a value that depends on the point".into(),
            Why::Condition => "depends on a condition on the point".into(),
        }
    }
}

/// A value of the polynomial instance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sym {
    Const(f64),
    /// Index into the arena.
    Poly(u32),
    Bad(Why),
}

thread_local! {
    static ARENA: RefCell<Vec<Poly>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` with an empty arena, and empties it again afterwards.
pub fn with_arena<T>(f: impl FnOnce() -> T) -> T {
    ARENA.with(|a| a.borrow_mut().clear());
    let out = f();
    ARENA.with(|a| a.borrow_mut().clear());
    out
}

impl Sym {
    pub fn of(p: Poly) -> Sym {
        if let Some(c) = p.as_constant() {
            return Sym::Const(c);
        }
        ARENA.with(|a| {
            let mut a = a.borrow_mut();
            a.push(p);
            Sym::Poly(a.len() as u32 - 1)
        })
    }

    /// The polynomial this stands for, or why there is none.
    pub fn poly(self) -> Result<Poly, Why> {
        match self {
            Sym::Const(c) => Ok(Poly::constant(c)),
            Sym::Poly(i) => Ok(ARENA.with(|a| a.borrow()[i as usize].clone())),
            Sym::Bad(w) => Err(w),
        }
    }

    fn both(self, o: Sym, f: impl FnOnce(&Poly, &Poly) -> Option<Poly>) -> Sym {
        match (self.poly(), o.poly()) {
            (Ok(a), Ok(b)) => f(&a, &b).map_or(Sym::Bad(Why::Degree), Sym::of),
            (Err(w), _) | (_, Err(w)) => Sym::Bad(w),
        }
    }

    /// A function of a constant, which is not polynomial of anything else.
    fn unary(self, f: fn(f64) -> f64) -> Sym {
        match self {
            Sym::Const(c) => Sym::Const(f(c)),
            Sym::Poly(_) => Sym::Bad(Why::NotPolynomial),
            bad => bad,
        }
    }

    /// A function of two constants; of anything else, not polynomial (or the operand's reason).
    fn binary(self, o: Sym, f: fn(f64, f64) -> f64) -> Sym {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Sym::Const(f(a, b)),
            (Sym::Bad(w), _) | (_, Sym::Bad(w)) => Sym::Bad(w),
            _ => Sym::Bad(Why::NotPolynomial),
        }
    }

    fn compare(self, o: Sym, f: fn(f64, f64) -> bool) -> Option<bool> {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Some(f(a, b)),
            _ => None,
        }
    }
}

impl Add for Sym {
    type Output = Sym;
    fn add(self, o: Sym) -> Sym {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Sym::Const(a + b),
            _ => self.both(o, |a, b| Some(a.add(b))),
        }
    }
}

impl Sub for Sym {
    type Output = Sym;
    fn sub(self, o: Sym) -> Sym {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Sym::Const(a - b),
            _ => self.both(o, |a, b| Some(a.sub(b))),
        }
    }
}

impl Mul for Sym {
    type Output = Sym;
    fn mul(self, o: Sym) -> Sym {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Sym::Const(a * b),
            // A constant factor scales, as exact mode always did.
            (Sym::Const(k), p) | (p, Sym::Const(k)) if k.is_finite() => match p.poly() {
                Ok(p) => Sym::of(p.scale(k)),
                Err(w) => Sym::Bad(w),
            },
            _ => self.both(o, |a, b| a.mul(b)),
        }
    }
}

impl Div for Sym {
    type Output = Sym;
    fn div(self, o: Sym) -> Sym {
        match (self, o) {
            (Sym::Const(a), Sym::Const(b)) => Sym::Const(a / b),
            (Sym::Bad(w), _) | (_, Sym::Bad(w)) => Sym::Bad(w),
            // As a scaling by 1/c, which is how exact mode always divided by a constant.
            (Sym::Poly(_), Sym::Const(c)) if c != 0.0 && c.is_finite() => match self.poly() {
                Ok(p) => Sym::of(p.scale(1.0 / c)),
                Err(w) => Sym::Bad(w),
            },
            _ => Sym::Bad(Why::Division),
        }
    }
}

impl Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        match self {
            Sym::Const(c) => Sym::Const(-c),
            _ => Sym::Const(-1.0) * self,
        }
    }
}

impl Num for Sym {
    /// `None`: it depends on the point.
    type Bool = Option<bool>;

    fn lit(v: f64) -> Sym {
        Sym::Const(v)
    }
    fn truth(b: bool) -> Option<bool> {
        Some(b)
    }
    fn sqrt(self) -> Sym {
        self.unary(f64::sqrt)
    }
    fn abs(self) -> Sym {
        self.unary(f64::abs)
    }
    fn exp(self) -> Sym {
        self.unary(f64::exp)
    }
    fn ln(self) -> Sym {
        self.unary(f64::ln)
    }
    fn sin(self) -> Sym {
        self.unary(f64::sin)
    }
    fn cos(self) -> Sym {
        self.unary(f64::cos)
    }
    fn tan(self) -> Sym {
        self.unary(f64::tan)
    }
    fn atan(self) -> Sym {
        self.unary(f64::atan)
    }
    fn powf(self, e: Sym) -> Sym {
        self.binary(e, f64::powf)
    }
    fn floor(self) -> Sym {
        self.unary(f64::floor)
    }
    fn cint(self) -> Sym {
        self.unary(<f64 as Num>::cint)
    }
    fn fmod(self, o: Sym) -> Sym {
        self.binary(o, |a, b| a % b)
    }
    fn lt(self, o: Sym) -> Option<bool> {
        self.compare(o, |a, b| a < b)
    }
    fn le(self, o: Sym) -> Option<bool> {
        self.compare(o, |a, b| a <= b)
    }
    fn gt(self, o: Sym) -> Option<bool> {
        self.compare(o, |a, b| a > b)
    }
    fn ge(self, o: Sym) -> Option<bool> {
        self.compare(o, |a, b| a >= b)
    }
    fn eq(self, o: Sym) -> Option<bool> {
        self.compare(o, |a, b| a == b)
    }
    fn and(a: Option<bool>, b: Option<bool>) -> Option<bool> {
        match (a, b) {
            (Some(false), _) | (_, Some(false)) => Some(false),
            (Some(true), Some(true)) => Some(true),
            _ => None,
        }
    }
    fn or(a: Option<bool>, b: Option<bool>) -> Option<bool> {
        match (a, b) {
            (Some(true), _) | (_, Some(true)) => Some(true),
            (Some(false), Some(false)) => Some(false),
            _ => None,
        }
    }
    fn not(a: Option<bool>) -> Option<bool> {
        a.map(|b| !b)
    }
    fn select_with(c: Option<bool>, t: impl FnOnce() -> Sym, f: impl FnOnce() -> Sym) -> Sym {
        match c {
            Some(true) => t(),
            Some(false) => f(),
            None => Sym::select(None, t(), f()),
        }
    }
    fn select(c: Option<bool>, t: Sym, f: Sym) -> Sym {
        match c {
            Some(true) => t,
            Some(false) => f,
            None if t == f => t,
            None => Sym::Bad(Why::Condition),
        }
    }
}

impl CpuNum for Sym {
    fn known(b: Option<bool>) -> Option<bool> {
        b
    }
    fn point(self) -> Option<f64> {
        match self {
            Sym::Const(c) => Some(c),
            _ => None,
        }
    }
    fn unknown() -> Sym {
        Sym::Bad(Why::Condition)
    }
    /// A table read at an index that depends on the point.
    fn between(_: f64, _: f64) -> Sym {
        Sym::Bad(Why::NotPolynomial)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_of_polynomials_and_why_not() {
        with_arena(|| {
            let x = Sym::of(Poly::var(0));
            let y = Sym::of(Poly::var(1));
            let p = (x * x + y * Sym::lit(2.0) - Sym::lit(1.0)).poly().unwrap();
            assert_eq!(p.degree(), 2);
            assert_eq!(p.eval(glam::DVec3::new(1.0, 2.0, 0.0)), 4.0);
            assert_eq!(
                (x / Sym::lit(2.0)).poly().unwrap().eval(glam::DVec3::X),
                0.5
            );
            assert_eq!(x.sqrt(), Sym::Bad(Why::NotPolynomial));
            assert_eq!(Sym::lit(1.0) / x, Sym::Bad(Why::Division));
            assert_eq!(x / Sym::lit(0.0), Sym::Bad(Why::Division));
            assert_eq!(Sym::select(x.lt(y), x, y), Sym::Bad(Why::Condition));
            assert_eq!(Sym::select(Some(true), x, y), x);
            let mut big = x;
            for _ in 0..MAX_DEGREE {
                big = big * x;
            }
            assert_eq!(big, Sym::Bad(Why::Degree));
            assert_eq!(Sym::lit(4.0).sqrt(), Sym::Const(2.0));
        });
    }
}
