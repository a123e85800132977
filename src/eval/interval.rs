//! Interval evaluation of the IR on the CPU: an [`Interval`] that holds F at every point of a box.
//!
//! This is an interpreter of the structured IR, not of the f64 tape: a condition that the box does not
//! decide runs both branches on copies of the frame and takes the hull of everything they leave. The
//! library calls are the one library's bodies over intervals ([`crate::library::call`]); the language's
//! operators and built-ins have inclusion functions here, beside their f64 forms in [`super::math`]:
//! - the R-functions are monotone in both arguments, so their range is their value at the corners;
//! - powers follow the original's integral and real cases, and even powers and `abs` their sign cases;
//! - a comparison or a truth value that the box does not decide is `[0, 1]`;
//! - a `while` loop whose exit the box does not decide, or that reaches the iteration cap, makes the
//!   whole evaluation the real line (the f64 evaluation gives NaN at the cap);
//! - anything that may be NaN is the whole real line, never a false empty interval.
//!
//! The twins (hfBezierVolume, hfSawtooth, hfDUni, hfDInt, hfDSub) have no interval form yet: they give
//! the whole real line.

use super::math;
use crate::builtins::Func;
use crate::interval::{Interval, Tri};
use crate::ir::{self, Arg, ArrayRef, BinOp, CmpOp, Expr, ExprId, Program, StmtKind, EPS};
use crate::library::num::{lay_out, CpuMem, Num, Slot};
use std::sync::OnceLock;

/// The first call in `program` of a library function without an interval form (a twin), with its span:
/// wherever it is evaluated the interval is the whole line, so robust mode draws that part as solid.
pub fn without_interval_form(program: &Program) -> Option<(Func, crate::span::Span)> {
    program.reachable().into_iter().find_map(|id| {
        let o = &program.objects[id.0 as usize];
        (0..o.exprs.len()).find_map(|i| match &o.exprs[i] {
            Expr::Call(f, _)
                if f.info().group != crate::builtins::Group::Math
                    && !crate::library::generic(*f) =>
            {
                Some((*f, o.span(ExprId(i as u32))))
            }
            _ => None,
        })
    })
}

/// An evaluation that can only give the whole real line.
struct Unbounded;

type R<T> = Result<T, Unbounded>;

/// Encloses the root object's F over boxes.
#[derive(Debug)]
pub struct IntervalEval<'p> {
    program: &'p Program,
    params: Vec<f64>,
    loop_cap: u32,
    /// Per table of the root: the boxes of its rows, for [`IntervalEval::culled`].
    rows: Vec<Option<Vec<Option<crate::scene::Aabb>>>>,
    /// Per object, per expression: its evaluation order, made on first use (a search evaluates the
    /// same expressions thousands of times, and listing them each time was a tenth of its time).
    orders: Vec<Vec<OnceLock<Vec<ExprId>>>>,
}

/// One object's arrays (x, a, s, then its local arrays) and scalars.
#[derive(Clone)]
struct Frame {
    arrays: Vec<Vec<Interval>>,
    scalars: Vec<Interval>,
    /// Each table's current row, while its fold runs.
    rows: Vec<u32>,
    /// The object's index in the program, for its cached evaluation orders.
    object: usize,
}

impl Frame {
    /// An object's frame with its x, a and s; its scalars and local arrays unassigned (NaN, as in the
    /// f64 evaluator).
    fn new(
        o: &ir::Object,
        object: usize,
        x: Vec<Interval>,
        a: Vec<Interval>,
        s: Vec<Interval>,
    ) -> Frame {
        let mut arrays = vec![x, a, s];
        arrays.extend(
            o.arrays
                .iter()
                .map(|arr| vec![Interval::NAN; arr.len as usize]),
        );
        Frame {
            arrays,
            scalars: vec![Interval::NAN; o.scalars.len()],
            rows: vec![0; o.tables.len()],
            object,
        }
    }

    fn array(&mut self, a: ArrayRef) -> &mut Vec<Interval> {
        let i = match a {
            ArrayRef::X => 0,
            ArrayRef::A => 1,
            ArrayRef::S => 2,
            ArrayRef::Local(i) => 3 + i as usize,
        };
        &mut self.arrays[i]
    }

    /// Both frames' values, element by element.
    fn hull(&mut self, o: &Frame) {
        for (a, b) in self.arrays.iter_mut().zip(&o.arrays) {
            for (x, y) in a.iter_mut().zip(b) {
                *x = x.hull(*y);
            }
        }
        for (x, y) in self.scalars.iter_mut().zip(&o.scalars) {
            *x = x.hull(*y);
        }
    }
}

/// What can't be bounded: NaN or any number.
fn nan() -> Interval {
    Interval::ENTIRE
}

/// A truth value as the language's 1 or 0.
fn value(t: Tri) -> Interval {
    match t {
        Tri::True => Interval::point(1.0),
        Tri::False => Interval::point(0.0),
        Tri::Maybe => Interval::new(0.0, 1.0),
    }
}

/// `|v| >= EPS` (NaN is false).
fn truth(v: Interval) -> Tri {
    let a = v.abs();
    if v.is_nan() {
        Tri::False
    } else if v.is_entire() {
        Tri::Maybe
    } else if a.lo >= EPS {
        Tri::True
    } else if a.hi < EPS {
        Tri::False
    } else {
        Tri::Maybe
    }
}

impl<'p> IntervalEval<'p> {
    pub fn new(program: &'p Program, params: &[f64], loop_cap: u32) -> IntervalEval<'p> {
        IntervalEval {
            program,
            params: params.to_vec(),
            loop_cap,
            rows: Vec::new(),
            orders: program
                .objects
                .iter()
                .map(|o| (0..o.exprs.len()).map(|_| OnceLock::new()).collect())
                .collect(),
        }
    }

    /// The same evaluator, skipping the rows of the root's culled folds whose box (`boxes`, from
    /// [`super::cull::row_boxes`] in the same order) a box misses. What it gives then holds a function
    /// of F's sign over the box, not of its value: for a search of where F may be `>= 0`, such as the
    /// model's bounds.
    pub fn culled(mut self, boxes: Vec<Vec<Option<crate::scene::Aabb>>>) -> IntervalEval<'p> {
        let root = self.program.root();
        self.rows = vec![None; root.tables.len()];
        for (c, b) in ir::fold::cullable(root).iter().zip(boxes) {
            self.rows[c.table as usize] = Some(b);
        }
        self
    }

    /// An interval that holds F at every point of the box `lo..=hi` (NaN included, as the whole line).
    pub fn eval(&self, lo: [f64; 3], hi: [f64; 3]) -> Interval {
        let root = self.program.root();
        let mut f = self.root_frame(lo, hi);
        self.block(root, &mut f, &root.body)
            .and_then(|()| self.expr(root, &mut f, root.result))
            .unwrap_or(Interval::ENTIRE)
    }

    /// The root's frame at the start of an evaluation over the box: x the box (coordinates past the
    /// third 0), `a` the parameters, `s` 0, everything else unassigned (NaN, as in the f64 evaluator).
    fn root_frame(&self, lo: [f64; 3], hi: [f64; 3]) -> Frame {
        let root = self.program.root();
        let x = (0..root.x_dim as usize)
            .map(|i| match (lo.get(i), hi.get(i)) {
                (Some(l), Some(h)) => Interval::new(l.min(*h), l.max(*h)),
                _ => Interval::point(0.0),
            })
            .collect();
        let a = (0..root.a_dim as usize)
            .map(|i| Interval::point(self.params.get(i).copied().unwrap_or(0.0)))
            .collect();
        let s = vec![Interval::point(0.0); root.s_dim as usize];
        Frame::new(root, self.program.root.0 as usize, x, a, s)
    }

    /// An interval that holds a cullable fold's entry for `row` over the box (`ir::fold::Cull`): the
    /// fold's setup statements from a fresh frame, then the entry. The whole line where it can't be
    /// bounded.
    pub fn fold_entry(
        &self,
        cull: &ir::fold::Cull,
        row: u32,
        lo: [f64; 3],
        hi: [f64; 3],
    ) -> Interval {
        let root = self.program.root();
        let StmtKind::Fold(_, body) = &root.body[cull.stmt].kind else {
            return Interval::ENTIRE;
        };
        let mut f = self.root_frame(lo, hi);
        f.rows[cull.table as usize] = row;
        let setup = &body[..body.len().saturating_sub(1)];
        for &i in &cull.prefix {
            if self.stmt(root, &mut f, &root.body[i]).is_err() {
                return Interval::ENTIRE;
            }
        }
        self.block(root, &mut f, setup)
            .and_then(|()| self.expr(root, &mut f, cull.entry))
            .unwrap_or(Interval::ENTIRE)
    }

    fn run(
        &self,
        object: usize,
        x: Vec<Interval>,
        a: Vec<Interval>,
        s: Vec<Interval>,
    ) -> R<(Interval, Vec<Interval>)> {
        let o = &self.program.objects[object];
        let mut f = Frame::new(o, object, x, a, s);
        self.block(o, &mut f, &o.body)?;
        let v = self.expr(o, &mut f, o.result)?;
        Ok((v, std::mem::take(&mut f.arrays[2])))
    }

    fn block(&self, o: &ir::Object, f: &mut Frame, stmts: &[ir::Stmt]) -> R<()> {
        for s in stmts {
            self.stmt(o, f, s)?;
        }
        Ok(())
    }

    fn stmt(&self, o: &ir::Object, f: &mut Frame, s: &ir::Stmt) -> R<()> {
        match &s.kind {
            StmtKind::Assign(v, e) => {
                f.scalars[*v as usize] = self.expr(o, f, *e)?;
            }
            StmtKind::SetElem(arr, i, e) => {
                // The index first, then the value, as the original does.
                let i = self.expr(o, f, *i)?;
                let val = self.expr(o, f, *e)?;
                let a = f.array(*arr);
                match indices(i, a.len()) {
                    (Some(k), _) if i.lo == i.hi => a[k] = val,
                    // Any element the index may name either takes the value or keeps its own.
                    (_, range) => {
                        for k in range {
                            a[k] = a[k].hull(val);
                        }
                    }
                }
            }
            StmtKind::SetArray(arr, vals) => {
                *f.array(*arr) = vals.iter().map(|&v| Interval::point(v)).collect();
            }
            StmtKind::If(c, t, e) => match truth(self.expr(o, f, *c)?) {
                Tri::True => self.block(o, f, t)?,
                Tri::False => self.block(o, f, e)?,
                Tri::Maybe => {
                    let mut other = f.clone();
                    self.block(o, f, t)?;
                    self.block(o, &mut other, e)?;
                    f.hull(&other);
                }
            },
            StmtKind::While(c, body) => {
                for _ in 0..self.loop_cap {
                    match truth(self.expr(o, f, *c)?) {
                        Tri::False => return Ok(()),
                        Tri::True => self.block(o, f, body)?,
                        Tri::Maybe => return Err(Unbounded),
                    }
                }
                return Err(Unbounded);
            }
            StmtKind::Fold(t, body) => {
                // A culled fold sits at the top of the root, where x is still the box.
                let boxes = match self.rows.get(*t as usize) {
                    Some(Some(b)) if std::ptr::eq(o, self.program.root()) => Some(b),
                    _ => None,
                };
                let (lo, hi) = (
                    f.arrays[0].iter().map(|v| v.lo).collect::<Vec<_>>(),
                    f.arrays[0].iter().map(|v| v.hi).collect::<Vec<_>>(),
                );
                let meets = |b: &crate::scene::Aabb| {
                    (0..lo.len().min(3)).all(|i| b.min[i] <= hi[i] && b.max[i] >= lo[i])
                };
                for row in 0..o.tables[*t as usize].rows() {
                    if let Some(b) = boxes {
                        if !b[row as usize].as_ref().is_some_and(meets) {
                            continue;
                        }
                    }
                    f.rows[*t as usize] = row;
                    self.block(o, f, body)?;
                }
            }
        }
        Ok(())
    }

    /// Operands right to left, as the f64 evaluator computes them, without recursion
    /// ([`ir::Object::eval_order`]).
    fn expr(&self, o: &ir::Object, f: &mut Frame, root: ExprId) -> R<Interval> {
        let order =
            self.orders[f.object][root.0 as usize].get_or_init(|| o.eval_order(root, |_| false));
        let mut done: Vec<Interval> = Vec::with_capacity(order.len());
        for &id in order {
            let mut pop = || done.pop().expect("operands come first");
            let v = match o.expr(id) {
                Expr::Const(v) => Interval::point(*v),
                Expr::Table(t, c) => {
                    Interval::point(o.tables[*t as usize].get(f.rows[*t as usize], *c))
                }
                Expr::Scalar(v) => f.scalars[*v as usize],
                Expr::Elem(arr, _) => {
                    let i = pop();
                    let a = f.array(*arr);
                    let (_, range) = indices(i, a.len());
                    let mut v: Option<Interval> = None;
                    for k in range.clone() {
                        v = Some(v.map_or(a[k], |v| v.hull(a[k])));
                    }
                    let whole = !i.is_entire() && range_is_all(i, &range);
                    match v {
                        Some(v) if whole => v,
                        // An index that may fall outside the array may read NaN.
                        Some(v) => v.hull(Interval::NAN),
                        // Every index it may be is outside: NaN for certain.
                        None if !i.is_entire() => Interval::NAN,
                        None => nan(),
                    }
                }
                Expr::Neg(_) => -pop(),
                Expr::Binary(op, ..) => {
                    let (a, b) = (pop(), pop());
                    binary(*op, a, b)
                }
                Expr::Compare(op, ..) => {
                    let (a, b) = (pop(), pop());
                    value(compare(*op, a, b))
                }
                Expr::And(..) => {
                    let (a, b) = (pop(), pop());
                    value(Interval::and(truth(a), truth(b)))
                }
                Expr::Or(..) => {
                    let (a, b) = (pop(), pop());
                    value(Interval::or(truth(a), truth(b)))
                }
                Expr::Not(_) => value(Interval::not(truth(pop()))),
                Expr::Call(func, args) => {
                    let n = args.iter().filter(|a| matches!(a, Arg::Real(_))).count();
                    // Popped in argument order: the first argument was evaluated last.
                    let vals: Vec<Interval> = (0..n).map(|_| pop()).collect();
                    self.call(f, *func, args, &vals)?
                }
                Expr::Object(callee, arrays) => {
                    let x = f.array(arrays[0]).clone();
                    let a = f.array(arrays[1]).clone();
                    let s = f.array(arrays[2]).clone();
                    let (v, s_out) = self.run(callee.0 as usize, x, a, s)?;
                    *f.array(arrays[2]) = s_out;
                    v
                }
            };
            done.push(v);
        }
        Ok(done.pop().expect("the root comes last"))
    }

    /// A call whose real arguments, in `vals` in argument order, are evaluated already.
    fn call(&self, f: &mut Frame, func: Func, args: &[Arg], vals: &[Interval]) -> R<Interval> {
        let mut vals = vals.iter();
        let reals: Vec<Interval> = args
            .iter()
            .map(|a| match a {
                Arg::Real(_) => *vals.next().expect("one value per real argument"),
                _ => nan(),
            })
            .collect();
        if func.info().group == crate::builtins::Group::Math {
            return Ok(match reals.as_slice() {
                [v] => math1(func, *v),
                [a, b] => math2(func, *a, *b),
                _ => nan(),
            });
        }
        // The library's own body over intervals, on a memory laid out as the evaluator's.
        let (mut mem, slots) = lay_out(args, |a| f.array(a).clone(), |i| reals[i]);
        let v = crate::library::call(
            func,
            &mut CpuMem {
                mem: &mut mem,
                args: &slots,
            },
        );
        for &k in func.info().mutates {
            if let (Arg::Array(arr), Slot::Array { base, len }) = (&args[k], slots[k]) {
                let moved = &mem[base as usize..(base + len) as usize];
                // A twin has no interval form: what it writes is unknown too.
                let unknown = v.is_none();
                for (d, s) in f.array(*arr).iter_mut().zip(moved) {
                    *d = if unknown { nan() } else { *s };
                }
            }
        }
        Ok(v.unwrap_or_else(nan))
    }
}

/// The 0-based elements a (1-based, rounded half up) index interval may name: the single one for a
/// single value in range, and the range of those in range.
fn indices(i: Interval, len: usize) -> (Option<usize>, std::ops::Range<usize>) {
    if i.is_nan() {
        return (None, 0..0);
    }
    if i.is_entire() || len == 0 {
        return (None, 0..len);
    }
    let lo = ir::hf_round(i.lo).max(1.0);
    let hi = ir::hf_round(i.hi).min(len as f64);
    if lo > hi {
        return (None, 0..0);
    }
    let range = (lo as usize - 1)..(hi as usize);
    let single = (range.len() == 1).then_some(range.start);
    (single, range)
}

/// Whether every value of `i` names an element of `range` (none falls past either end).
fn range_is_all(i: Interval, range: &std::ops::Range<usize>) -> bool {
    !range.is_empty()
        && ir::hf_round(i.lo) >= (range.start + 1) as f64
        && ir::hf_round(i.hi) <= range.end as f64
}

fn binary(op: BinOp, a: Interval, b: Interval) -> Interval {
    match op {
        BinOp::Add => a + b,
        BinOp::Sub => a - b,
        BinOp::Mul => a * b,
        BinOp::Div => a / b,
        BinOp::Pow => pow(a, b),
        BinOp::Union => union(a, b),
        BinOp::Inter | BinOp::Cart => intersection(a, b),
        BinOp::Diff => intersection(a, -b),
    }
}

fn finite(i: Interval) -> bool {
    i.lo.is_finite() && i.hi.is_finite()
}

/// The language's `&` ([`math::intersection`]): the library's R-intersection where both are finite;
/// an infinite operand makes it NaN (its vanishing alpha term is `0·inf`).
fn intersection(l: Interval, r: Interval) -> Interval {
    if l.is_nan() || r.is_nan() {
        return Interval::NAN;
    }
    if !finite(l) || !finite(r) {
        return nan();
    }
    Interval::r_int(l, r)
}

/// `|`: `l + r + sqrt(l² + r²) = −((−l) & (−r))`, also monotone in both.
fn union(l: Interval, r: Interval) -> Interval {
    -intersection(-l, -r)
}

fn compare(op: CmpOp, a: Interval, b: Interval) -> Tri {
    // NaN compares false (`/=` too: it is `|a − b| >= EPS`); an interval that may be NaN can't decide.
    if a.is_nan() || b.is_nan() {
        return Tri::False;
    }
    if a.is_entire() || b.is_entire() {
        return Tri::Maybe;
    }
    let near = || (a - b).abs().lt(Interval::point(EPS));
    match op {
        CmpOp::Lt => a.lt(b),
        CmpOp::Gt => a.gt(b),
        CmpOp::Le => a.le(b),
        CmpOp::Ge => a.ge(b),
        CmpOp::Eq => near(),
        CmpOp::Ne => Interval::not(near()),
    }
}

/// `b^n` for an integer `n >= 0`, with the sign cases of even and odd powers.
fn powi(b: Interval, n: u32) -> Interval {
    if n == 0 {
        return Interval::point(1.0);
    }
    let p = |v: f64| v.powi(n as i32);
    // The f64 evaluator multiplies n times: allow that many roundings each way.
    let ulps = n.min(64) + 1;
    if n % 2 == 1 || b.lo >= 0.0 {
        Interval::widened(p(b.lo), p(b.hi), ulps)
    } else if b.hi <= 0.0 {
        Interval::widened(p(b.hi), p(b.lo), ulps)
    } else {
        Interval::widened(0.0, p(b.lo).max(p(b.hi)), ulps)
    }
}

/// `b ^ e` as [`math::pow`] computes it, over intervals.
fn pow(b: Interval, e: Interval) -> Interval {
    if b.is_nan() || e.is_nan() {
        return Interval::NAN;
    }
    if b.is_entire() || e.is_entire() {
        return nan();
    }
    let near_zero = b.lo < EPS && b.hi > -EPS;
    // The original's case for a base within EPS of 0: 1 or inf for e <= EPS, else 0.
    let tiny = |r: Interval| {
        if !near_zero {
            r
        } else if e.lo > EPS {
            r.hull(Interval::point(0.0))
        } else {
            nan()
        }
    };
    if e.lo == e.hi {
        let v = e.lo;
        if v - v.floor() < EPS {
            let n = ir::hf_round(v.abs());
            let r = if n > 64.0 {
                // powf beyond 64 factors: of either sign, at most |b|^n.
                let m = b.abs().powf(Interval::point(n));
                m.hull(-m)
            } else {
                powi(b, n as u32)
            };
            return tiny(if v < 0.0 { Interval::point(1.0) / r } else { r });
        }
        // exp(e·ln b): NaN for a negative base.
        return tiny((Interval::point(v) * b.ln()).exp());
    }
    if b.lo > 0.0 {
        // Over a range of exponents the integral ones are computed by multiplication, the others as
        // exp(e·ln b); both are b^e up to rounding, which the wider ends cover.
        let r = (e * b.ln()).exp();
        let slack = |v: f64| 1e-12 * v.abs();
        return tiny(Interval::new(r.lo - slack(r.lo), r.hi + slack(r.hi)));
    }
    nan()
}

/// A non-decreasing function over `v`, widened for libm's rounding.
fn rising(v: Interval, f: fn(f64) -> f64) -> Interval {
    v.rising(f, crate::interval::LIBM_ULPS)
}

/// A one-argument built-in over an interval (the f64 forms are [`math::call1`]).
fn math1(f: Func, v: Interval) -> Interval {
    // Every built-in gives NaN for NaN.
    if v.is_nan() {
        return v;
    }
    if v.is_entire() {
        return nan();
    }
    let in_unit = v.lo >= -1.0 && v.hi <= 1.0;
    match f {
        Func::Sqrt => v.sqrt(),
        Func::Exp => v.exp(),
        Func::Log => v.ln(),
        Func::Logd if v.lo >= 0.0 => rising(v, f64::log10),
        // Entirely below 0: NaN at every point.
        Func::Logd if v.hi < 0.0 => Interval::NAN,
        Func::Sin => v.sin(),
        Func::Cos => v.cos(),
        Func::Tan => v.tan(),
        Func::Asin if in_unit => rising(v, f64::asin),
        // acos falls: acos(−y) rises in y = −v.
        Func::Acos if in_unit => rising(-v, |y| (-y).acos()),
        Func::Atan => v.atan(),
        Func::Abs => v.abs(),
        Func::Sinh => rising(v, f64::sinh),
        Func::Cosh => rising(v.abs(), f64::cosh),
        Func::Tanh => rising(v, f64::tanh),
        Func::Sign => Interval::new(math::call1(f, v.lo), math::call1(f, v.hi)),
        // Steps: non-decreasing and exact.
        Func::Ceil | Func::Floor | Func::Int => {
            Interval::new(math::call1(f, v.lo), math::call1(f, v.hi))
        }
        Func::Frac if v.lo.trunc() == v.hi.trunc() => {
            Interval::new(math::call1(f, v.lo), math::call1(f, v.hi))
        }
        Func::Frac => Interval::new(-1.0, 1.0),
        _ => nan(),
    }
}

/// A two-argument built-in over intervals (the f64 forms are [`math::call2`]).
fn math2(f: Func, a: Interval, b: Interval) -> Interval {
    match f {
        // `a > b ? a : b` (and `<` for min): a NaN b gives b, a NaN a gives b.
        Func::Max | Func::Min if b.is_nan() => Interval::NAN,
        Func::Max | Func::Min if a.is_nan() => b,
        Func::Mod | Func::Atan2 if a.is_nan() || b.is_nan() => Interval::NAN,
        // `a > b ? a : b`: a NaN b gives b, a NaN a gives b.
        Func::Max if !b.is_entire() => Interval::new(a.lo.max(b.lo), a.hi.max(b.hi)),
        Func::Min if !b.is_entire() => Interval::new(a.lo.min(b.lo), a.hi.min(b.hi)),
        Func::Mod if !a.is_entire() && !b.is_entire() => {
            let (x, y) = (rounded(a), rounded(b));
            if x.lo == x.hi && y.lo == y.hi {
                return Interval::point(math::call2(f, a.lo, b.lo));
            }
            if y.lo <= 0.0 && y.hi >= 0.0 || !finite(y) {
                return nan();
            }
            // |x mod y| < |y|, with the sign of x.
            let m = y.lo.abs().max(y.hi.abs());
            Interval::new(
                if x.lo >= 0.0 { 0.0 } else { -m },
                if x.hi <= 0.0 { 0.0 } else { m },
            )
        }
        Func::Atan2 if !a.is_entire() && !b.is_entire() => {
            let pi = std::f64::consts::PI;
            Interval::new(-pi.next_up(), pi.next_up())
        }
        _ => nan(),
    }
}

/// `hf_round` over an interval (it is non-decreasing).
fn rounded(v: Interval) -> Interval {
    Interval::new(ir::hf_round(v.lo), ir::hf_round(v.hi))
}
