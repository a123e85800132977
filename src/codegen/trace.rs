//! WGSL from the one library: a tracing number type records the operations of a library body, and
//! the record is printed as a WGSL function.
//!
//! Tracing runs the very Rust body that `eval` runs for `f64` ([`crate::library::call`]), with
//! [`Val`]s that stand for WGSL values. Every operation becomes one `let` in the order the body makes
//! it; a [`Mem::repeat`] becomes one WGSL `for` loop over its state (`var`s), traced once, never
//! unrolled, so that the shader grows with the code, not with the data. Array reads and writes go
//! through the prelude's `hf_at`/`hf_set` on the (base, len) pairs of the calling convention.
//!
//! The f32 forms of a few operations differ from the f64 ones; they are the [`Num`] methods this type
//! overrides (see there), each printed as a prelude or library helper.

use crate::builtins::{Func, Param};
use crate::library::num::{Mem, Num};
use std::cell::RefCell;
use std::collections::{BTreeSet, HashMap};
use std::fmt::{self, Write};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A WGSL value: a named `let`/`var`/parameter, or a literal.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Term {
    /// `v{n}`.
    Var(u32),
    /// A loop's counter `i{n}`.
    Counter(u32),
    /// Parameter `p{k}`.
    Arg(usize),
    /// Parameter `p{k}_len`.
    Len(usize),
    F(f32),
    U(u32),
    B(bool),
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Term::Var(n) => write!(f, "v{n}"),
            Term::Counter(n) => write!(f, "i{n}"),
            Term::Arg(k) => write!(f, "p{k}"),
            Term::Len(k) => write!(f, "p{k}_len"),
            Term::F(v) if v.is_nan() => f.write_str("hf_nan()"),
            Term::F(v) if v.is_infinite() => {
                f.write_str(if v > 0.0 { "hf_inf()" } else { "(-hf_inf())" })
            }
            // `{:?}` is the shortest text that reads back as the same f32, and keeps a `.0`.
            Term::F(v) if v.is_sign_negative() => write!(f, "({v:?})"),
            Term::F(v) => write!(f, "{v:?}"),
            Term::U(v) => write!(f, "{v}u"),
            Term::B(v) => write!(f, "{v}"),
        }
    }
}

/// The function being traced: its text so far and the helpers it calls.
#[derive(Default)]
struct Recorder {
    body: String,
    depth: usize,
    next: u32,
    needs: BTreeSet<&'static str>,
    /// The `let`s made so far by their expression, one map per open block (the innermost last), so
    /// that an expression the body computes twice is one `let`: a software driver's compile time grows
    /// with the shader's text. A `let` inside a loop is not visible after it.
    seen: Vec<HashMap<String, Term>>,
    /// Bumped by every array write and at every loop's start and end: an element read is the same
    /// value only within one epoch.
    epoch: u32,
}

thread_local! {
    static REC: RefCell<Recorder> = RefCell::new(Recorder::default());
}

fn line(text: &str) {
    REC.with(|r| {
        let mut r = r.borrow_mut();
        let pad = "    ".repeat(r.depth + 1);
        let _ = writeln!(r.body, "{pad}{text}");
    });
}

fn fresh() -> u32 {
    REC.with(|r| {
        let mut r = r.borrow_mut();
        r.next += 1;
        r.next
    })
}

/// `let v{n} = {expr};`, or the `let` that holds the same expression already.
fn emit(expr: String) -> Term {
    let key = if expr.starts_with("hf_at(") {
        format!("{expr} @{}", REC.with(|r| r.borrow().epoch))
    } else {
        expr.clone()
    };
    let known = REC.with(|r| {
        let r = r.borrow();
        r.seen.iter().rev().find_map(|m| m.get(&key).copied())
    });
    if let Some(t) = known {
        return t;
    }
    let t = emit_fresh(expr);
    REC.with(|r| {
        let mut r = r.borrow_mut();
        if r.seen.is_empty() {
            r.seen.push(HashMap::new());
        }
        r.seen.last_mut().expect("a block").insert(key, t);
    });
    t
}

/// `let v{n} = {expr};`, always a new one.
fn emit_fresh(expr: String) -> Term {
    let n = fresh();
    line(&format!("let v{n} = {expr};"));
    Term::Var(n)
}

/// Memory may have changed: element reads from before are not reused.
fn new_epoch() {
    REC.with(|r| r.borrow_mut().epoch += 1);
}

fn need(helper: &'static str) {
    REC.with(|r| r.borrow_mut().needs.insert(helper));
}

/// Opens (`by` = 1) or closes (-1) a loop's block: its `let`s are not visible outside it, and memory
/// may change at every turn.
fn indent(by: isize) {
    REC.with(|r| {
        let mut r = r.borrow_mut();
        r.depth = r.depth.saturating_add_signed(by);
        if by > 0 {
            r.seen.push(HashMap::new());
        } else {
            r.seen.pop();
        }
        r.epoch += 1;
    });
}

/// An f32 value of the traced function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Val(Term);

/// A bool value of the traced function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bool(Term);

/// A u32 index of the traced function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Idx(Term);

fn lit(v: Term) -> Option<f32> {
    match v {
        Term::F(v) => Some(v),
        _ => None,
    }
}

/// A binary operator, folded when both sides are literals (in f32, as the GPU computes it).
fn binary(a: Val, b: Val, op: &str, fold: fn(f32, f32) -> f32) -> Val {
    match (lit(a.0), lit(b.0)) {
        (Some(x), Some(y)) => Val(Term::F(fold(x, y))),
        _ => Val(emit(format!("{} {op} {}", a.0, b.0))),
    }
}

impl Add for Val {
    type Output = Val;
    fn add(self, o: Val) -> Val {
        binary(self, o, "+", |x, y| x + y)
    }
}

impl Sub for Val {
    type Output = Val;
    fn sub(self, o: Val) -> Val {
        binary(self, o, "-", |x, y| x - y)
    }
}

impl Mul for Val {
    type Output = Val;
    fn mul(self, o: Val) -> Val {
        binary(self, o, "*", |x, y| x * y)
    }
}

impl Div for Val {
    type Output = Val;
    fn div(self, o: Val) -> Val {
        binary(self, o, "/", |x, y| x / y)
    }
}

impl Neg for Val {
    type Output = Val;
    fn neg(self) -> Val {
        match lit(self.0) {
            Some(v) => Val(Term::F(-v)),
            None => Val(emit(format!("-{}", self.0))),
        }
    }
}

fn call1(name: &str, a: Val) -> Val {
    Val(emit(format!("{name}({})", a.0)))
}

fn compare(a: Val, b: Val, op: &str) -> Bool {
    Bool(emit(format!("{} {op} {}", a.0, b.0)))
}

impl Num for Val {
    type Bool = Bool;

    fn lit(v: f64) -> Val {
        Val(Term::F(v as f32))
    }

    fn truth(b: bool) -> Bool {
        Bool(Term::B(b))
    }

    /// f32/WGSL: the prelude's `hf_sqrt`, NaN below 0 as in C (WGSL leaves it undefined).
    fn sqrt(self) -> Val {
        call1("hf_sqrt", self)
    }

    fn abs(self) -> Val {
        call1("abs", self)
    }

    fn exp(self) -> Val {
        call1("exp", self)
    }

    /// f32/WGSL: the prelude's `hf_log`, NaN below 0 as in C.
    fn ln(self) -> Val {
        call1("hf_log", self)
    }

    fn sin(self) -> Val {
        call1("sin", self)
    }

    fn cos(self) -> Val {
        call1("cos", self)
    }

    fn tan(self) -> Val {
        call1("tan", self)
    }

    /// f32/WGSL: the prelude's `hf_atan` (a driver's own may be off by thousands of ulps).
    fn atan(self) -> Val {
        call1("hf_atan", self)
    }

    /// f32/WGSL: the library's `hf_lib_pow`, C `pow` for a base >= 0 (WGSL's pow is undefined for a
    /// zero base with an exponent <= 0).
    fn powf(self, e: Val) -> Val {
        need("hf_lib_pow");
        Val(emit(format!("hf_lib_pow({}, {})", self.0, e.0)))
    }

    fn lt(self, o: Val) -> Bool {
        compare(self, o, "<")
    }

    fn le(self, o: Val) -> Bool {
        compare(self, o, "<=")
    }

    fn gt(self, o: Val) -> Bool {
        compare(self, o, ">")
    }

    fn ge(self, o: Val) -> Bool {
        compare(self, o, ">=")
    }

    fn eq(self, o: Val) -> Bool {
        compare(self, o, "==")
    }

    fn and(a: Bool, b: Bool) -> Bool {
        match (a.0, b.0) {
            (Term::B(false), _) | (_, Term::B(false)) => Bool(Term::B(false)),
            (Term::B(true), x) | (x, Term::B(true)) => Bool(x),
            (x, y) => Bool(emit(format!("{x} && {y}"))),
        }
    }

    fn or(a: Bool, b: Bool) -> Bool {
        match (a.0, b.0) {
            (Term::B(true), _) | (_, Term::B(true)) => Bool(Term::B(true)),
            (Term::B(false), x) | (x, Term::B(false)) => Bool(x),
            (x, y) => Bool(emit(format!("{x} || {y}"))),
        }
    }

    fn not(a: Bool) -> Bool {
        match a.0 {
            Term::B(v) => Bool(Term::B(!v)),
            x => Bool(emit(format!("!{x}"))),
        }
    }

    fn select(c: Bool, t: Val, f: Val) -> Val {
        match c.0 {
            Term::B(true) => t,
            Term::B(false) => f,
            _ if t == f => t,
            c => Val(emit(format!("select({}, {}, {c})", f.0, t.0))),
        }
    }

    /// f32/WGSL: the library's `hf_lib_r_int`, the prelude's cancellation-free `hf_inter` for finite
    /// operands.
    fn r_int(p: Val, q: Val) -> Val {
        need("hf_lib_r_int");
        Val(emit(format!("hf_lib_r_int({}, {})", p.0, q.0)))
    }
}

/// The arguments of the traced function: array `k` is the pair `p{k}`, `p{k}_len`, real `k` is `p{k}`.
struct Args;

impl Args {
    /// Makes the loop's state `var`s, and lets that read them, so the state a body returns can be
    /// assigned back in any order.
    fn vars<const K: usize>(init: [Val; K]) -> [u32; K] {
        init.map(|v| {
            let n = fresh();
            line(&format!("var v{n} = {};", v.0));
            n
        })
    }

    fn assign<const K: usize>(vars: [u32; K], next: [Val; K]) {
        // A state element that is another state var is copied first, so no assignment reads a var
        // that an earlier one of the same turn has changed.
        let next = next.map(|v| match v.0 {
            Term::Var(n) if vars.contains(&n) => Val(emit_fresh(format!("v{n}"))),
            _ => v,
        });
        for (n, v) in vars.iter().zip(next) {
            if v.0 != Term::Var(*n) {
                line(&format!("v{n} = {};", v.0));
            }
        }
    }
}

impl Mem<Val> for Args {
    type Arr = usize;
    type Idx = Idx;

    fn arr(&self, k: usize) -> usize {
        k
    }

    fn real(&self, k: usize) -> Val {
        Val(Term::Arg(k))
    }

    fn idx(&self, i: usize) -> Idx {
        Idx(Term::U(i as u32))
    }

    fn idx_affine(&self, i: Idx, mul: usize, add: usize) -> Idx {
        match i.0 {
            Term::U(v) => {
                let k = u64::from(v) * mul as u64 + add as u64;
                Idx(Term::U(u32::try_from(k).unwrap_or(u32::MAX)))
            }
            _ if mul == 1 && add == 0 => i,
            t => {
                let mut e = t.to_string();
                if mul != 1 {
                    e = format!("{e} * {mul}u");
                }
                if add != 0 {
                    e = format!("{e} + {add}u");
                }
                Idx(emit(e))
            }
        }
    }

    fn idx_vertex(&mut self, v: Val) -> Idx {
        need("hf_lib_vertex");
        Idx(emit(format!("hf_lib_vertex({})", v.0)))
    }

    fn at(&mut self, a: usize, i: Idx) -> Val {
        Val(emit(format!("hf_at(p{a}, p{a}_len, {})", i.0)))
    }

    fn set(&mut self, a: usize, i: Idx, v: Val) {
        line(&format!("hf_set(p{a}, p{a}_len, {}, {});", i.0, v.0));
        new_epoch();
    }

    fn len(&self, a: usize) -> Idx {
        Idx(Term::Len(a))
    }

    fn groups(&self, a: usize, step: usize) -> Idx {
        Idx(emit(format!("(p{a}_len + {}u) / {step}u", step - 1)))
    }

    fn len_div(&self, a: usize, d: usize) -> Idx {
        Idx(emit(format!("p{a}_len / {d}u")))
    }

    fn has_len(&self, a: usize, n: usize) -> Bool {
        Bool(emit(format!("p{a}_len == {n}u")))
    }

    fn repeat<const K: usize>(
        &mut self,
        n: Idx,
        s: [Val; K],
        mut body: impl FnMut(&mut Self, Idx, [Val; K]) -> [Val; K],
    ) -> [Val; K] {
        let vars = Self::vars(s);
        let i = fresh();
        line(&format!("for (var i{i} = 0u; i{i} < {}; i{i}++) {{", n.0));
        indent(1);
        let next = body(self, Idx(Term::Counter(i)), vars.map(|v| Val(Term::Var(v))));
        Self::assign(vars, next);
        indent(-1);
        line("}");
        vars.map(|v| Val(Term::Var(v)))
    }

    fn repeat_until<const K: usize>(
        &mut self,
        max: usize,
        s: [Val; K],
        mut body: impl FnMut(&mut Self, [Val; K]) -> (Bool, [Val; K]),
    ) -> [Val; K] {
        let vars = Self::vars(s);
        let i = fresh();
        line(&format!("for (var i{i} = 0u; i{i} < {max}u; i{i}++) {{"));
        indent(1);
        let (stop, next) = body(self, vars.map(|v| Val(Term::Var(v))));
        line(&format!("if {} {{ break; }}", stop.0));
        Self::assign(vars, next);
        indent(-1);
        line("}");
        vars.map(|v| Val(Term::Var(v)))
    }
}

/// A library function printed as WGSL, and the hand-written helpers it calls.
#[derive(Clone, Debug)]
pub struct Printed {
    pub text: String,
    pub needs: Vec<&'static str>,
}

/// The WGSL function `hf_{snake}` for `f`, traced from the library's body, or `None` for a function
/// that is not generic (a twin or a language built-in).
pub fn print(f: Func) -> Option<Printed> {
    REC.with(|r| *r.borrow_mut() = Recorder::default());
    let result = crate::library::call::<Val, Args>(f, &mut Args)?;
    let rec = REC.with(|r| std::mem::take(&mut *r.borrow_mut()));
    let info = f.info();
    let params: Vec<String> = info
        .params
        .iter()
        .enumerate()
        .map(|(k, p)| match p {
            Param::Array => format!("p{k}: u32, p{k}_len: u32"),
            Param::Real | Param::Str => format!("p{k}: f32"),
        })
        .collect();
    let mut text = format!(
        "// {} (printed from src/library)\nfn hf_{}({}) -> f32 {{\n",
        info.name,
        info.snake,
        params.join(", ")
    );
    text.push_str(&rec.body);
    let _ = writeln!(text, "    return {};\n}}", result.0);
    Some(Printed {
        text,
        needs: rec.needs.into_iter().collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_let_per_expression_but_reads_after_writes_and_loops_are_fresh() {
        REC.with(|r| *r.borrow_mut() = Recorder::default());
        let mut m = Args;
        let i0 = m.idx(0);
        let a = m.at(0, i0);
        assert_eq!(m.at(0, i0), a, "the same read, nothing written between");
        assert_eq!(a * a, a * a, "a pure expression is one let");
        m.set(0, i0, a + Val::lit(1.0));
        let b = m.at(0, i0);
        assert_ne!(b, a, "a read after a write reads again");
        let n = m.len(1);
        m.repeat(n, [Val::lit(0.0)], |m, _, [s]| {
            // Memory may change at every turn: the read before the loop is not reused.
            let r = m.at(0, i0);
            assert_ne!(r, b);
            [s + r * Val::lit(2.0)]
        });
        let after = m.at(0, i0);
        assert_ne!(after, b, "the loop may have written");
        let text = REC.with(|r| r.borrow().body.clone());
        assert_eq!(text.matches("hf_at(").count(), 4, "{text}");
        assert_eq!(text.matches(" * ").count(), 2, "{text}");
    }
}
