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
//!
//! The same trace prints the interval form of a function ([`print_interval`]): then a value is a
//! `vec2<f32>` (lo, hi), a truth value a u32 of three states, and every operation a call of the
//! interval prelude (`shaders/interval.wgsl`, `hfi_` names) instead of an operator.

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
    /// An interval literal (lo, hi).
    I(f32, f32),
    U(u32),
    B(bool),
}

/// An f32 as WGSL text. Values f32 can't hold finitely are made at run time.
pub(super) fn f32_text(v: f32) -> String {
    if v.is_nan() {
        "hf_nan()".to_string()
    } else if v.is_infinite() {
        (if v > 0.0 { "hf_inf()" } else { "(-hf_inf())" }).to_string()
    } else if v.is_sign_negative() {
        // `{:?}` is the shortest text that reads back as the same f32, and keeps a `.0`.
        format!("({v:?})")
    } else {
        format!("{v:?}")
    }
}

/// An f64 as the f32 interval that holds it: one value where f32 holds it exactly, else the two f32s
/// around it.
pub fn interval_ends(v: f64) -> (f32, f32) {
    let f = v as f32;
    if f.is_nan() || f64::from(f) == v {
        return (f, f);
    }
    if f64::from(f) < v {
        (f, f.next_up())
    } else {
        (f.next_down(), f)
    }
}

/// The WGSL interval for the f32 ends `(lo, hi)`.
pub(super) fn interval_text(lo: f32, hi: f32) -> String {
    if lo.is_nan() {
        "hfi_nan()".to_string()
    } else {
        format!("vec2<f32>({}, {})", f32_text(lo), f32_text(hi))
    }
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Term::Var(n) => write!(f, "v{n}"),
            Term::Counter(n) => write!(f, "i{n}"),
            Term::Arg(k) => write!(f, "p{k}"),
            Term::Len(k) => write!(f, "p{k}_len"),
            Term::F(v) => f.write_str(&f32_text(v)),
            Term::I(lo, hi) => f.write_str(&interval_text(lo, hi)),
            Term::U(v) => write!(f, "{v}u"),
            // A truth value of the interval form is three-state.
            Term::B(v) if interval() => f.write_str(if v { "1u" } else { "0u" }),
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
    /// Array writes traced so far (a loop whose body writes leaves memory unknown after an exit the
    /// intervals don't decide).
    writes: u32,
    /// Printing the interval form.
    interval: bool,
    /// Printing a term list's variant ([`print_listed`]): the next loop is the term loop of that list.
    list: Option<TermData>,
    /// Inside the listed form of the term loop: its index, and where its numbers are.
    listed: Option<(u32, TermData)>,
    /// The array parameters the term data holds ([`Func::term_columns`]).
    columns: Vec<usize>,
}

/// Where a term list's call finds its terms' numbers: `hf_tables[base + column * n + i]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TermData {
    /// The list.
    pub k: usize,
    pub base: u32,
    /// The number of terms.
    pub n: u32,
}

thread_local! {
    static REC: RefCell<Recorder> = RefCell::new(Recorder::default());
}

fn interval() -> bool {
    REC.with(|r| r.borrow().interval)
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
    let key = if expr.starts_with("hf_at(") || expr.starts_with("hfi_at(") {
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

/// A binary operator, folded when both sides are literals (in f32, as the GPU computes it); in the
/// interval form the call `hfi_{name}` (never folded: a folded end would be rounded to nearest).
fn binary(a: Val, b: Val, op: &str, name: &str, fold: fn(f32, f32) -> f32) -> Val {
    if interval() {
        // One value times itself is a square, which is never below 0.
        if name == "mul" && a == b {
            return Val(emit(format!("hfi_sqr({})", a.0)));
        }
        return Val(emit(format!("hfi_{name}({}, {})", a.0, b.0)));
    }
    match (lit(a.0), lit(b.0)) {
        (Some(x), Some(y)) => Val(Term::F(fold(x, y))),
        _ => Val(emit(format!("{} {op} {}", a.0, b.0))),
    }
}

impl Add for Val {
    type Output = Val;
    fn add(self, o: Val) -> Val {
        binary(self, o, "+", "add", |x, y| x + y)
    }
}

impl Sub for Val {
    type Output = Val;
    fn sub(self, o: Val) -> Val {
        binary(self, o, "-", "sub", |x, y| x - y)
    }
}

impl Mul for Val {
    type Output = Val;
    fn mul(self, o: Val) -> Val {
        binary(self, o, "*", "mul", |x, y| x * y)
    }
}

impl Div for Val {
    type Output = Val;
    fn div(self, o: Val) -> Val {
        binary(self, o, "/", "div", |x, y| x / y)
    }
}

impl Neg for Val {
    type Output = Val;
    fn neg(self) -> Val {
        match self.0 {
            Term::F(v) => Val(Term::F(-v)),
            Term::I(lo, hi) => Val(Term::I(-hi, -lo)),
            t if interval() => Val(emit(format!("hfi_neg({t})"))),
            t => Val(emit(format!("-{t}"))),
        }
    }
}

/// A one-argument function: `point` in the f32 form, `hfi_{name}` in the interval form.
fn call1(point: &str, name: &str, a: Val) -> Val {
    if interval() {
        return Val(emit(format!("hfi_{name}({})", a.0)));
    }
    Val(emit(format!("{point}({})", a.0)))
}

/// `a op b`; the interval form has `hfi_lt`, `hfi_le` and `hfi_eq`, with `>` and `>=` as the first two
/// swapped.
fn compare(a: Val, b: Val, op: &str) -> Bool {
    if interval() {
        let (name, x, y) = match op {
            "<" => ("lt", a, b),
            "<=" => ("le", a, b),
            ">" => ("lt", b, a),
            ">=" => ("le", b, a),
            _ => ("eq", a, b),
        };
        return Bool(emit(format!("hfi_{name}({}, {})", x.0, y.0)));
    }
    Bool(emit(format!("{} {op} {}", a.0, b.0)))
}

/// `a && b`, `a || b`: an operator, or the interval form's three-state `hfi_and`/`hfi_or`.
fn logic(x: Term, y: Term, op: &str, name: &str) -> Bool {
    if interval() {
        return Bool(emit(format!("hfi_{name}({x}, {y})")));
    }
    Bool(emit(format!("{x} {op} {y}")))
}

impl Num for Val {
    type Bool = Bool;

    fn lit(v: f64) -> Val {
        if interval() {
            let (lo, hi) = interval_ends(v);
            return Val(Term::I(lo, hi));
        }
        Val(Term::F(v as f32))
    }

    fn truth(b: bool) -> Bool {
        Bool(Term::B(b))
    }

    /// f32/WGSL: the prelude's `hf_sqrt`, NaN below 0 as in C (WGSL leaves it undefined).
    fn sqrt(self) -> Val {
        call1("hf_sqrt", "sqrt", self)
    }

    fn abs(self) -> Val {
        call1("abs", "abs", self)
    }

    fn exp(self) -> Val {
        call1("exp", "exp", self)
    }

    /// f32/WGSL: the prelude's `hf_log`, NaN below 0 as in C.
    fn ln(self) -> Val {
        call1("hf_log", "log", self)
    }

    fn sin(self) -> Val {
        call1("sin", "sin", self)
    }

    fn cos(self) -> Val {
        call1("cos", "cos", self)
    }

    fn tan(self) -> Val {
        call1("tan", "tan", self)
    }

    /// f32/WGSL: the prelude's `hf_atan` (a driver's own may be off by thousands of ulps).
    fn atan(self) -> Val {
        call1("hf_atan", "atan", self)
    }

    /// f32/WGSL: the library's `hf_lib_pow`, C `pow` for a base >= 0 (WGSL's pow is undefined for a
    /// zero base with an exponent <= 0).
    fn powf(self, e: Val) -> Val {
        if interval() {
            return Val(emit(format!("hfi_powf({}, {})", self.0, e.0)));
        }
        need("hf_lib_pow");
        Val(emit(format!("hf_lib_pow({}, {})", self.0, e.0)))
    }

    fn floor(self) -> Val {
        call1("floor", "floor", self)
    }

    /// f32/WGSL: the library's `hf_lib_cint` (WGSL's conversion saturates; C's gives INT_MIN).
    fn cint(self) -> Val {
        if !interval() {
            need("hf_lib_cint");
        }
        call1("hf_lib_cint", "cint", self)
    }

    fn fmod(self, o: Val) -> Val {
        if interval() {
            return Val(emit(format!("hfi_fmod({}, {})", self.0, o.0)));
        }
        Val(emit(format!("{} % {}", self.0, o.0)))
    }

    /// The interval form's `hfi_within`; nothing at a point (the bounds are not even traced).
    fn within(self, bounds: impl FnOnce() -> (Val, Val)) -> Val {
        if interval() {
            let (lo, hi) = bounds();
            return Val(emit(format!("hfi_within({}, {}, {})", self.0, lo.0, hi.0)));
        }
        self
    }

    /// f32's: the GPU's point values are rounded in f32.
    fn epsilon() -> Val {
        Self::lit(f64::from(f32::EPSILON))
    }

    /// The interval form's `hfi_lo_end`/`hfi_hi_end`; the value itself at a point.
    fn ends(self) -> (Val, Val) {
        if interval() {
            return (
                Val(emit(format!("hfi_lo_end({})", self.0))),
                Val(emit(format!("hfi_hi_end({})", self.0))),
            );
        }
        (self, self)
    }

    /// The interval form's `hfi_nonneg`; nothing at a point.
    fn nonneg(self) -> Val {
        if interval() {
            return Val(emit(format!("hfi_nonneg({})", self.0)));
        }
        self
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
            (x, y) => logic(x, y, "&&", "and"),
        }
    }

    fn or(a: Bool, b: Bool) -> Bool {
        match (a.0, b.0) {
            (Term::B(true), _) | (_, Term::B(true)) => Bool(Term::B(true)),
            (Term::B(false), x) | (x, Term::B(false)) => Bool(x),
            (x, y) => logic(x, y, "||", "or"),
        }
    }

    fn not(a: Bool) -> Bool {
        match a.0 {
            Term::B(v) => Bool(Term::B(!v)),
            x if interval() => Bool(emit(format!("hfi_not({x})"))),
            x => Bool(emit(format!("!{x}"))),
        }
    }

    fn select(c: Bool, t: Val, f: Val) -> Val {
        match c.0 {
            Term::B(true) => t,
            Term::B(false) => f,
            _ if t == f => t,
            c if interval() => Val(emit(format!("hfi_select({c}, {}, {})", t.0, f.0))),
            c => Val(emit(format!("select({}, {}, {c})", f.0, t.0))),
        }
    }

    /// f32/WGSL: the library's `hf_lib_r_int`, the prelude's cancellation-free `hf_inter` for finite
    /// operands.
    fn r_int(p: Val, q: Val) -> Val {
        if interval() {
            // The interval prelude's one R-intersection serves the language's `&` and this.
            return Val(emit(format!("hfi_inter({}, {})", p.0, q.0)));
        }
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

    /// One turn of a loop's body at counter `i{counter}`, reading the term data of `listed` where it
    /// reads an array at the counter, then the state's new values.
    fn turn<const K: usize>(
        &mut self,
        body: &mut impl FnMut(&mut Self, Idx, [Val; K]) -> [Val; K],
        vars: [u32; K],
        counter: u32,
        listed: Option<TermData>,
    ) {
        REC.with(|r| r.borrow_mut().listed = listed.map(|t| (counter, t)));
        let next = body(
            self,
            Idx(Term::Counter(counter)),
            vars.map(|v| Val(Term::Var(v))),
        );
        REC.with(|r| r.borrow_mut().listed = None);
        Self::assign(vars, next);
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

/// A read of an array parameter at the index of a listed term loop: the term data's copy.
fn listed_at(a: usize, i: Idx) -> Option<Val> {
    let (j, t, col) = REC.with(|r| {
        let r = r.borrow();
        let (j, t) = r.listed?;
        Some((j, t, r.columns.iter().position(|&c| c == a)))
    })?;
    if i.0 != Term::Counter(j) {
        return None;
    }
    let col = col.expect("a term loop reads x at its index") as u32;
    let v = format!("hf_tables[{}u + i{j}]", t.base + col * t.n);
    // The copy is the f32 of a number the interval form holds as an interval: one ulp each way.
    Some(Val(emit(if interval() {
        format!("hfi_k({v})")
    } else {
        v
    })))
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
        let counter = REC.with(|r| r.borrow().listed.map(|(j, _)| Term::Counter(j)));
        assert!(
            counter != Some(i.0),
            "a term loop reads its arrays at its counter only"
        );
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
        if interval() {
            return Idx(emit(format!("hfi_vertex({})", v.0)));
        }
        need("hf_lib_vertex");
        Idx(emit(format!("hf_lib_vertex({})", v.0)))
    }

    fn at(&mut self, a: usize, i: Idx) -> Val {
        if let Some(v) = listed_at(a, i) {
            return v;
        }
        let f = if interval() { "hfi_at" } else { "hf_at" };
        Val(emit(format!("{f}(p{a}, p{a}_len, {})", i.0)))
    }

    fn set(&mut self, a: usize, i: Idx, v: Val) {
        let f = if interval() { "hfi_set" } else { "hf_set" };
        line(&format!("{f}(p{a}, p{a}_len, {}, {});", i.0, v.0));
        REC.with(|r| r.borrow_mut().writes += 1);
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
        if interval() {
            return Bool(emit(format!("select(0u, 1u, p{a}_len == {n}u)")));
        }
        Bool(emit(format!("p{a}_len == {n}u")))
    }

    fn idx_mad(&self, a: Idx, b: Idx, c: Idx) -> Idx {
        match (a.0, b.0, c.0) {
            (Term::U(a), Term::U(b), Term::U(c)) => {
                Idx(Term::U(a.saturating_mul(b).saturating_add(c)))
            }
            (Term::U(0), _, c) | (_, Term::U(0), c) => Idx(c),
            (a, b, Term::U(0)) => Idx(emit(format!("{a} * {b}"))),
            (a, b, c) => Idx(emit(format!("{a} * {b} + {c}"))),
        }
    }

    fn idx_div(&self, a: Idx, b: Idx) -> Idx {
        Idx(emit(format!(
            "select(0u, {} / {}, {} != 0u)",
            a.0, b.0, b.0
        )))
    }

    fn idx_sub(&self, a: Idx, k: usize) -> Idx {
        Idx(emit(format!("select(0u, {} - {k}u, {} >= {k}u)", a.0, a.0)))
    }

    fn idx_min(&self, a: Idx, b: Idx) -> Idx {
        Idx(emit(format!("min({}, {})", a.0, b.0)))
    }

    fn idx_eq(&self, a: Idx, b: Idx) -> Bool {
        if interval() {
            return Bool(emit(format!("select(0u, 1u, {} == {})", a.0, b.0)));
        }
        Bool(emit(format!("{} == {}", a.0, b.0)))
    }

    fn idx_num(&self, i: Idx) -> Val {
        if interval() {
            return Val(emit(format!("hfi_c(f32({}))", i.0)));
        }
        Val(emit(format!("f32({})", i.0)))
    }

    fn perm(&mut self, v: Val) -> Val {
        if interval() {
            need("hf_lib_perlin_i");
            return Val(emit(format!("hfi_perm({})", v.0)));
        }
        need("hf_lib_perlin");
        Val(emit(format!("hf_lib_perlin_row({}).w", v.0)))
    }

    fn grad(&mut self, v: Val, k: usize) -> Val {
        if interval() {
            need("hf_lib_perlin_i");
            return Val(emit(format!("hfi_grad({}, {k}u)", v.0)));
        }
        need("hf_lib_perlin");
        Val(emit(format!("hf_lib_perlin_row({})[{k}]", v.0)))
    }

    fn repeat<const K: usize>(
        &mut self,
        n: Idx,
        s: [Val; K],
        mut body: impl FnMut(&mut Self, Idx, [Val; K]) -> [Val; K],
    ) -> [Val; K] {
        let vars = Self::vars(s);
        let i = fresh();
        let list = REC.with(|r| r.borrow_mut().list.take());
        if let Some(t) = list {
            line(&format!("if hf_tall{} {{", t.k));
            indent(1);
        }
        line(&format!("for (var i{i} = 0u; i{i} < {}; i{i}++) {{", n.0));
        indent(1);
        // Every term, its numbers from the term data too: then nothing reads the model's memory at
        // a varying index, which a driver can then keep in registers.
        self.turn(&mut body, vars, i, list);
        indent(-1);
        line("}");
        if let Some(t) = list {
            // The terms `hf_cull` marked for this stretch of the ray, in order: the set bits of its
            // masks, which live in registers, and each term's numbers from the storage buffer. No
            // array of the invocation is indexed by a value: on a SIMD driver that puts the array
            // in memory, per pixel (through such a list the rabbit's frame took twice as long on
            // lavapipe as with no culling at all, and five times with the numbers copied into one).
            indent(-1);
            line("} else {");
            indent(1);
            for w in 0..t.n.div_ceil(32) {
                let m = fresh();
                line(&format!("var m{m} = hf_tmask{}_{w};", t.k));
                line(&format!("while m{m} != 0u {{"));
                indent(1);
                let j = fresh();
                line(&format!("let i{j} = {}u + firstTrailingBit(m{m});", 32 * w));
                line(&format!("m{m} = m{m} & (m{m} - 1u);"));
                self.turn(&mut body, vars, j, Some(t));
                indent(-1);
                line("}");
            }
            indent(-1);
            line("}");
        }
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
        let writes = REC.with(|r| r.borrow().writes);
        let (stop, next) = body(self, vars.map(|v| Val(Term::Var(v))));
        if interval() {
            // An exit the intervals don't decide leaves nothing known of the loop's state, which
            // becomes the whole line; where the body writes arrays, nothing is known of them either,
            // and the model is the whole line.
            line(&format!("if {} == 2u {{", stop.0));
            for v in vars {
                line(&format!("    v{v} = hfi_entire();"));
            }
            if REC.with(|r| r.borrow().writes) != writes {
                line("    hfi_whole = true;");
            }
            line("}");
            line(&format!("if {} != 0u {{ break; }}", stop.0));
        } else {
            line(&format!("if {} {{ break; }}", stop.0));
        }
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
    print_as(f, false)
}

/// The interval form `hfi_{snake}` of `f` (reals as `vec2<f32>`), from the same body.
pub fn print_interval(f: Func) -> Option<Printed> {
    print_as(f, true)
}

/// The variant `hf_{snake}_l{k}` (or `hfi_`) of a sum of terms ([`Func::terms`]) whose term loop runs
/// over the terms whose bits `hf_cull` set in `hf_tmask{k}_{w}`, reading their numbers from `t`, or
/// over all of them until a host calls it.
pub fn print_listed(f: Func, interval: bool, t: TermData) -> Option<Printed> {
    f.terms()?;
    let k = t.k;
    let mut p = print_with(f, interval, Some(t))?;
    let prefix = if interval { "hfi" } else { "hf" };
    let snake = f.info().snake;
    p.text = p.text.replacen(
        &format!("fn {prefix}_{snake}("),
        &format!("fn {prefix}_{snake}_l{k}("),
        1,
    );
    Some(p)
}

fn print_as(f: Func, interval: bool) -> Option<Printed> {
    print_with(f, interval, None)
}

fn print_with(f: Func, interval: bool, list: Option<TermData>) -> Option<Printed> {
    REC.with(|r| {
        *r.borrow_mut() = Recorder {
            interval,
            list,
            columns: f.term_columns(),
            ..Recorder::default()
        }
    });
    let result = crate::library::call::<Val, Args>(f, &mut Args);
    let rec = REC.with(|r| std::mem::take(&mut *r.borrow_mut()));
    let result = result?;
    let info = f.info();
    let (ty, prefix) = if interval {
        ("vec2<f32>", "hfi")
    } else {
        ("f32", "hf")
    };
    let params: Vec<String> = info
        .params
        .iter()
        .enumerate()
        .map(|(k, p)| match p {
            Param::Array => format!("p{k}: u32, p{k}_len: u32"),
            Param::Real | Param::Str => format!("p{k}: {ty}"),
        })
        .collect();
    let mut text = format!(
        "// {} (printed from src/library)\nfn {prefix}_{}({}) -> {ty} {{\n",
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
