//! Which models exact-root mode can render: an abstract interpretation of the IR.
//!
//! Every value is evaluated symbolically: a constant, a polynomial in the world coordinates, or a set (a CSG
//! tree whose leaves are polynomials). The R-functions with alpha = 0 have exactly the sign of max and min,
//! so `| & \ @ ~`, `max`, `min`, negation and positive scaling keep a value a set; the primitive library
//! functions become polynomial leaves (hfBlock three slabs, the tori their quartic); affine space mappings
//! transform the point. Anything else ends the analysis with the construct and its span.

use super::poly::{Poly, MAX_DEGREE};
use super::sym::{self, Sym, Why};
use crate::builtins::{Func, Group};
use crate::ir::BinOp;
use crate::ir::{self, Arg, ArrayRef, Expr, ExprId, Program, StmtKind};
use crate::library::num::{lay_out, CpuMem, Slot};
use crate::span::Span;

/// A set operation tree; leaves are `P >= 0`.
#[derive(Clone, Debug, PartialEq)]
pub enum Csg {
    Leaf(Poly),
    /// hfSoft: piecewise polynomial along a ray (degree 6 between the spheres of influence).
    Soft(SoftLeaf),
    /// Inside where any operand is, in operand order. A chain `u = u | sp` folded over thousands of
    /// statements is one flat node ([`Csg::union`]), not a tree thousands deep.
    Union(Vec<Csg>),
    Inter(Vec<Csg>),
    /// The closure of the complement (`-F >= 0`).
    Not(Box<Csg>),
}

impl Csg {
    /// `a ∪ b`, with the operands of a union among them spliced in.
    pub fn union(a: Csg, b: Csg) -> Csg {
        Csg::Union(splice(a, b, |c| match c {
            Csg::Union(v) => Ok(v),
            other => Err(other),
        }))
    }

    /// `a ∩ b`, with the operands of an intersection among them spliced in.
    pub fn inter(a: Csg, b: Csg) -> Csg {
        Csg::Inter(splice(a, b, |c| match c {
            Csg::Inter(v) => Ok(v),
            other => Err(other),
        }))
    }
}

/// `a`'s and then `b`'s operands, where `same` opens a node of the same operation.
fn splice(a: Csg, b: Csg, same: impl Fn(Csg) -> Result<Vec<Csg>, Csg>) -> Vec<Csg> {
    let mut out = same(a).unwrap_or_else(|a| vec![a]);
    match same(b) {
        Ok(v) => out.extend(v),
        Err(b) => out.push(b),
    }
    out
}

/// Wyvill's soft object (hfSoft): `Σ k(r²ᵢ/dᵢ²) - T` over the terms with `r²ᵢ <= dᵢ²`.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftLeaf {
    /// Each term's squared distance to its centre (a quadratic in x, y, z) and its radius.
    pub terms: Vec<(Poly, f64)>,
    pub threshold: f64,
}

/// Why a model does not qualify, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct NotExact {
    pub reason: String,
    pub span: Span,
}

#[derive(Clone, Debug)]
enum Av {
    Const(f64),
    Poly(Poly),
    Set(Csg),
}

impl Av {
    fn csg(self) -> Csg {
        match self {
            Av::Const(c) => Csg::Leaf(Poly::constant(c)),
            Av::Poly(p) => Csg::Leaf(p),
            Av::Set(s) => s,
        }
    }

    fn poly(&self) -> Option<Poly> {
        match self {
            Av::Const(c) => Some(Poly::constant(*c)),
            Av::Poly(p) => Some(p.clone()),
            Av::Set(_) => None,
        }
    }

    fn constant(&self) -> Option<f64> {
        match self {
            Av::Const(c) => Some(*c),
            Av::Poly(p) => p.as_constant(),
            Av::Set(_) => None,
        }
    }
}

fn poly_or_const(p: Poly) -> Av {
    match p.as_constant() {
        Some(c) => Av::Const(c),
        None => Av::Poly(p),
    }
}

struct Frame {
    x: Vec<Av>,
    a: Vec<Av>,
    s: Vec<Av>,
    arrays: Vec<Vec<Av>>,
    scalars: Vec<Option<Av>>,
    /// Each table's current row, while its fold runs.
    rows: Vec<u32>,
}

impl Frame {
    fn array(&mut self, a: ArrayRef) -> &mut Vec<Av> {
        match a {
            ArrayRef::X => &mut self.x,
            ArrayRef::A => &mut self.a,
            ArrayRef::S => &mut self.s,
            ArrayRef::Local(i) => &mut self.arrays[i as usize],
        }
    }
}

type R<T> = Result<T, NotExact>;

fn fail<T>(o: &ir::Object, id: ExprId, reason: impl Into<String>) -> R<T> {
    Err(NotExact {
        reason: reason.into(),
        span: o.span(id),
    })
}

/// Analyses the program's root with the given `a` values.
pub fn analyze(program: &Program, params: &[f64]) -> Result<Csg, NotExact> {
    let root = program.root();
    let x = (0..root.x_dim as usize)
        .map(|i| {
            if i < 3 {
                Av::Poly(Poly::var(i))
            } else {
                Av::Const(0.0)
            }
        })
        .collect();
    let a = (0..root.a_dim as usize)
        .map(|i| Av::Const(params.get(i).copied().unwrap_or(0.0)))
        .collect();
    let s = vec![Av::Const(0.0); root.s_dim as usize];
    let (v, _) = run(program, root, x, a, s)?;
    Ok(v.csg())
}

fn run(p: &Program, o: &ir::Object, x: Vec<Av>, a: Vec<Av>, s: Vec<Av>) -> R<(Av, Vec<Av>)> {
    let mut f = Frame {
        x,
        a,
        s,
        arrays: o
            .arrays
            .iter()
            .map(|arr| vec![Av::Const(f64::NAN); arr.len as usize])
            .collect(),
        scalars: vec![None; o.scalars.len()],
        rows: vec![0; o.tables.len()],
    };
    for st in &o.body {
        stmt(p, o, &mut f, st)?;
    }
    let v = expr(p, o, &mut f, o.result)?;
    Ok((v, f.s))
}

fn stmt(p: &Program, o: &ir::Object, f: &mut Frame, s: &ir::Stmt) -> R<()> {
    match &s.kind {
        StmtKind::Assign(v, e) => {
            let val = match accumulate(p, o, f, *v, *e)? {
                Some(val) => val,
                None => expr(p, o, f, *e)?,
            };
            f.scalars[*v as usize] = Some(val);
        }
        StmtKind::SetElem(arr, i, e) => {
            let Some(i) = expr(p, o, f, *i)?.constant() else {
                return fail(
                    o,
                    *i,
                    "an array index that depends on the point can't be analysed",
                );
            };
            let val = expr(p, o, f, *e)?;
            let idx = crate::ir::hf_round(i);
            let a = f.array(*arr);
            if idx >= 1.0 && idx <= a.len() as f64 {
                a[idx as usize - 1] = val;
            }
        }
        StmtKind::SetArray(arr, vals) => {
            *f.array(*arr) = vals.iter().map(|&v| Av::Const(v)).collect();
        }
        StmtKind::If(..) => {
            return Err(NotExact {
                reason: "`if` makes the function depend on a condition, not only on set operations"
                    .into(),
                span: s.span,
            })
        }
        StmtKind::While(..) => {
            return Err(NotExact {
                reason: "`while` loops can't be analysed for exact roots".into(),
                span: s.span,
            })
        }
        // A folded run is analysed as the run it was: its leaves are the table's rows.
        StmtKind::Fold(t, body) => {
            for row in 0..o.tables[*t as usize].rows() {
                f.rows[*t as usize] = row;
                for st in body {
                    stmt(p, o, f, st)?;
                }
            }
        }
    }
    Ok(())
}

/// `u = u | e` (or `&`, `max`, `min`) where `u` holds a set: the set grows in place. A run of thousands
/// of such statements would otherwise copy the growing set at every read of `u`.
fn accumulate(p: &Program, o: &ir::Object, f: &mut Frame, v: u32, e: ExprId) -> R<Option<Av>> {
    use ir::fold::AccOp;
    let Some(a) = ir::fold::accumulation(o, v, e) else {
        return Ok(None);
    };
    let (union, rhs) = match a.op {
        AccOp::Union | AccOp::Max => (true, a.rhs),
        AccOp::Inter | AccOp::Min => (false, a.rhs),
        AccOp::Add => return Ok(None),
    };
    if !matches!(f.scalars[v as usize], Some(Av::Set(_))) {
        return Ok(None);
    }
    // The right operand first, as the evaluator orders them; reading `u` has no effect to order.
    let r = expr(p, o, f, rhs)?.csg();
    if deeper_than(&r, MAX_SET_DEPTH - 1) {
        return fail(
            o,
            rhs,
            format!("set operations nest more than {MAX_SET_DEPTH} deep here"),
        );
    }
    let Some(Av::Set(acc)) = f.scalars[v as usize].take() else {
        unreachable!("checked above, and `rhs` can't assign `u`")
    };
    // Spliced into a node of the same operation, `u` nests no deeper; wrapped in a new node, one
    // level deeper.
    let same = matches!(
        (&acc, union),
        (Csg::Union(_), true) | (Csg::Inter(_), false)
    );
    if !same && deeper_than(&acc, MAX_SET_DEPTH - 1) {
        return fail(
            o,
            e,
            format!("set operations nest more than {MAX_SET_DEPTH} deep here"),
        );
    }
    Ok(Some(Av::Set(if union {
        Csg::union(acc, r)
    } else {
        Csg::inter(acc, r)
    })))
}

fn arith(o: &ir::Object, id: ExprId, op: BinOp, a: Av, b: Av) -> R<Av> {
    use BinOp::*;
    if let (Some(x), Some(y)) = (a.constant(), b.constant()) {
        return Ok(Av::Const(match op {
            Add => x + y,
            Sub => x - y,
            Mul => x * y,
            Div => x / y,
            Pow => crate::eval::math::pow(x, y),
            _ => unreachable!("set operations are handled by the caller"),
        }));
    }
    match op {
        Add | Sub => match (a.poly(), b.poly()) {
            (Some(x), Some(y)) => Ok(poly_or_const(if op == Add { x.add(&y) } else { x.sub(&y) })),
            _ => fail(
                o,
                id,
                "adding to the result of a set operation is not a set operation",
            ),
        },
        Mul | Div => {
            // A set scaled by a constant keeps (or, negative, flips) its sign.
            let k = if op == Mul {
                a.constant().or(b.constant())
            } else {
                b.constant().map(|c| 1.0 / c)
            };
            let other = if op == Mul && a.constant().is_some() {
                b.clone()
            } else {
                a.clone()
            };
            match (k, other) {
                (Some(k), Av::Set(s)) if k > 0.0 && k.is_finite() => Ok(Av::Set(s)),
                (Some(k), Av::Set(s)) if k < 0.0 && k.is_finite() => {
                    Ok(Av::Set(Csg::Not(Box::new(s))))
                }
                (Some(k), Av::Poly(q)) if k.is_finite() => Ok(poly_or_const(q.scale(k))),
                (None, _) if op == Mul => match (a.poly(), b.poly()) {
                    (Some(x), Some(y)) => match x.mul(&y) {
                        Some(pr) => Ok(poly_or_const(pr)),
                        None => fail(
                            o,
                            id,
                            format!("this product has a degree above {MAX_DEGREE}"),
                        ),
                    },
                    _ => fail(
                        o,
                        id,
                        "multiplying a set operation by a non-constant is not a set operation",
                    ),
                },
                _ => fail(
                    o,
                    id,
                    "dividing by something that is not a non-zero constant is not polynomial",
                ),
            }
        }
        Pow => {
            let (Some(base), Some(e)) = (a.poly(), b.constant()) else {
                return fail(o, id, "`^` with a non-constant exponent is not polynomial");
            };
            if e < 0.0 || e.fract() != 0.0 {
                return fail(
                    o,
                    id,
                    "`^` with an exponent that is not a non-negative integer is not polynomial",
                );
            }
            let mut r = Poly::constant(1.0);
            for _ in 0..(e as u32).min(MAX_DEGREE + 1) {
                r = match r.mul(&base) {
                    Some(r) => r,
                    None => {
                        return fail(o, id, format!("this power has a degree above {MAX_DEGREE}"))
                    }
                };
            }
            Ok(poly_or_const(r))
        }
        _ => unreachable!("set operations are handled by the caller"),
    }
}

/// Operands right to left, as everywhere, and without recursion ([`ir::Object::eval_order`]).
fn expr(p: &Program, o: &ir::Object, f: &mut Frame, root: ExprId) -> R<Av> {
    let mut done: Vec<Av> = Vec::new();
    for id in o.eval_order(root, |_| false) {
        let v = node(p, o, f, id, &mut done)?;
        let made = !matches!(
            o.expr(id),
            Expr::Scalar(_) | Expr::Elem(..) | Expr::Const(_)
        );
        if let (Av::Set(s), true) = (&v, made) {
            if deeper_than(s, MAX_SET_DEPTH) {
                return fail(
                    o,
                    id,
                    format!("set operations nest more than {MAX_SET_DEPTH} deep here"),
                );
            }
        }
        done.push(v);
    }
    Ok(done.pop().expect("the root comes last"))
}

/// How deep set operations may nest for exact roots. The solver, and the tree's own clone and drop,
/// recurse along it on the render's worker threads; a union folded over 3,300 statements overflowed
/// their stacks.
const MAX_SET_DEPTH: u32 = 512;

/// Whether the tree nests deeper than `limit`, recursing at most `limit` levels.
fn deeper_than(s: &Csg, limit: u32) -> bool {
    match s {
        Csg::Leaf(_) | Csg::Soft(_) => false,
        _ if limit == 0 => true,
        Csg::Not(a) => deeper_than(a, limit - 1),
        Csg::Union(v) | Csg::Inter(v) => v.iter().any(|c| deeper_than(c, limit - 1)),
    }
}

/// One node of [`expr`]'s walk; its operands' values are on top of `done`, the leftmost on top.
fn node(p: &Program, o: &ir::Object, f: &mut Frame, id: ExprId, done: &mut Vec<Av>) -> R<Av> {
    let mut pop = || done.pop().expect("operands come first");
    Ok(match o.expr(id) {
        Expr::Const(v) => Av::Const(*v),
        Expr::Table(t, c) => Av::Const(o.tables[*t as usize].get(f.rows[*t as usize], *c)),
        Expr::Scalar(v) => match &f.scalars[*v as usize] {
            Some(v) => v.clone(),
            None => Av::Const(f64::NAN),
        },
        Expr::Elem(arr, i) => {
            let Some(value) = pop().constant() else {
                return fail(
                    o,
                    *i,
                    "an array index that depends on the point can't be analysed",
                );
            };
            let idx = crate::ir::hf_round(value);
            let a = f.array(*arr);
            if idx >= 1.0 && idx <= a.len() as f64 {
                a[idx as usize - 1].clone()
            } else {
                Av::Const(f64::NAN)
            }
        }
        Expr::Neg(_) => match pop() {
            Av::Const(c) => Av::Const(-c),
            Av::Poly(q) => Av::Poly(q.scale(-1.0)),
            Av::Set(s) => Av::Set(Csg::Not(Box::new(s))),
        },
        Expr::Binary(op, ..) => {
            let (a, b) = (pop(), pop());
            match op {
                BinOp::Union => Av::Set(Csg::union(a.csg(), b.csg())),
                BinOp::Inter | BinOp::Cart => Av::Set(Csg::inter(a.csg(), b.csg())),
                BinOp::Diff => Av::Set(Csg::inter(a.csg(), Csg::Not(Box::new(b.csg())))),
                _ => arith(o, id, *op, a, b)?,
            }
        }
        Expr::Call(func, args) => {
            // Popped in argument order: the first argument was evaluated last.
            let vals: Vec<Option<Av>> = args
                .iter()
                .map(|a| matches!(a, Arg::Real(_)).then(&mut pop))
                .collect();
            call(o, f, id, *func, args, vals)?
        }
        Expr::Object(callee, arrays) => {
            let c = &p.objects[callee.0 as usize];
            let x = f.array(arrays[0]).clone();
            let a = f.array(arrays[1]).clone();
            let s = f.array(arrays[2]).clone();
            let (v, s_out) = run(p, c, x, a, s)?;
            *f.array(arrays[2]) = s_out;
            v
        }
        Expr::Compare(..) | Expr::And(..) | Expr::Or(..) | Expr::Not(..) => {
            return fail(o, id, "comparisons make the function depend on a condition");
        }
    })
}

/// The three coordinates of a point array, as polynomials.
fn point(o: &ir::Object, id: ExprId, arr: &[Av]) -> R<[Poly; 3]> {
    let get = |i: usize| arr.get(i).and_then(Av::poly);
    match (get(0), get(1), get(2)) {
        (Some(a), Some(b), Some(c)) => Ok([a, b, c]),
        _ => fail(o, id, "the point passed here is not polynomial"),
    }
}

fn consts(o: &ir::Object, id: ExprId, arr: &[Av], n: usize) -> R<Vec<f64>> {
    (0..n)
        .map(|i| match arr.get(i).and_then(Av::constant) {
            Some(c) if c.is_finite() => Ok(c),
            _ => fail(o, id, "this argument array must hold constants"),
        })
        .collect()
}

fn sq(o: &ir::Object, id: ExprId, p: &Poly) -> R<Poly> {
    p.square()
        .map_or_else(|| fail(o, id, format!("a degree above {MAX_DEGREE}")), Ok)
}

/// A call whose real arguments, `Some` in `vals`, are analysed already.
fn call(
    o: &ir::Object,
    f: &mut Frame,
    id: ExprId,
    func: Func,
    args: &[Arg],
    vals: Vec<Option<Av>>,
) -> R<Av> {
    let name = func.name();
    let real = |i: usize| -> R<f64> {
        match vals[i].as_ref().and_then(Av::constant) {
            Some(c) => Ok(c),
            None => fail(o, id, format!("{name} needs constant arguments here")),
        }
    };
    let array = |f: &mut Frame, i: usize| -> Vec<Av> {
        match &args[i] {
            Arg::Array(a) => f.array(*a).clone(),
            _ => Vec::new(),
        }
    };
    let group = func.info().group;
    if group == Group::Math {
        return match func {
            Func::Max | Func::Min => {
                let a = vals[0].clone().expect("real argument").csg();
                let b = vals[1].clone().expect("real argument").csg();
                Ok(Av::Set(if func == Func::Max {
                    Csg::union(a, b)
                } else {
                    Csg::inter(a, b)
                }))
            }
            _ => {
                let c: Vec<f64> = (0..args.len())
                    .map(|i| match vals[i].as_ref().and_then(Av::constant) {
                        Some(c) => Ok(c),
                        None => fail(
                            o,
                            id,
                            format!(
                                "`{name}` of a value that depends on the point is not polynomial"
                            ),
                        ),
                    })
                    .collect::<R<_>>()?;
                Ok(Av::Const(if c.len() == 1 {
                    crate::eval::math::call1(func, c[0])
                } else {
                    crate::eval::math::call2(func, c[0], c[1])
                }))
            }
        };
    }
    if group == Group::SpaceMap {
        return space_map(o, f, id, func, args, &vals);
    }
    let x_arr = array(f, 0);
    let x_len = match &args[0] {
        Arg::Array(a) => o.array_len(*a),
        _ => 0,
    };
    let is_primitive = matches!(
        func,
        Func::Sphere
            | Func::Ellipsoid
            | Func::CylinderX
            | Func::CylinderY
            | Func::CylinderZ
            | Func::EllCylX
            | Func::EllCylY
            | Func::EllCylZ
            | Func::TorusX
            | Func::TorusY
            | Func::TorusZ
            | Func::ConeX
            | Func::ConeY
            | Func::ConeZ
            | Func::EllConeX
            | Func::EllConeY
            | Func::EllConeZ
            | Func::Block
            | Func::Soft
    );
    if !is_primitive {
        let what = match group {
            Group::Blend => "is a blend, not a set operation",
            Group::Convolution => "is a convolution surface, not a polynomial",
            Group::Distance => "is a distance function, not a polynomial",
            _ => "is not a polynomial primitive",
        };
        return fail(o, id, format!("{name} {what}"));
    }
    if func == Func::Soft {
        return soft(o, f, id, args, &vals);
    }
    if !matches!(
        func,
        Func::TorusX | Func::TorusY | Func::TorusZ | Func::Block
    ) {
        // Every other polynomial primitive is the library's own body, run on polynomials.
        return library_call(f, func, args, &vals)
            .or_else(|why| fail(o, id, format!("{name} {}", why.text())));
    }
    if x_len != 3 {
        // The library returns its "far outside" sentinel for a point that is not 3-D.
        return Ok(Av::Const(crate::library::S13));
    }
    let x = point(o, id, &x_arr)?;
    let c = consts(o, id, &array(f, 1), 3)?;
    let k = |v: f64| Poly::constant(v);
    let leaf = match func {
        Func::TorusX | Func::TorusY | Func::TorusZ => {
            // The library's torus has a square root; its sign is that of a quartic, when R > r0 >= 0.
            let d: Vec<Poly> = (0..3).map(|i| x[i].sub(&k(c[i]))).collect();
            let sum = |ps: &[&Poly]| -> R<Poly> {
                let mut s = Poly::default();
                for q in ps {
                    s = s.add(&sq(o, id, q)?);
                }
                Ok(s)
            };
            let [u, v] = match func {
                Func::TorusX => [1, 2],
                Func::TorusY => [0, 2],
                _ => [0, 1],
            };
            let (big, r0) = (real(2)?, real(3)?);
            // F >= 0 exactly where the quartic (|p|² + R² - r0²)² - 4R²(u² + v²) <= 0, when R > r0 >= 0.
            if !(big > r0 && r0 >= 0.0) {
                return fail(
                    o,
                    id,
                    format!(
                        "{name} with R <= r0 (a spindle torus) has no quartic of the same sign"
                    ),
                );
            }
            let p2 = sum(&[&d[0], &d[1], &d[2]])?.add(&k(big * big - r0 * r0));
            let uv = sum(&[&d[u], &d[v]])?.scale(4.0 * big * big);
            sq(o, id, &p2)?.sub(&uv).scale(-1.0)
        }
        _ => {
            // hfBlock is an R-intersection, which has the sign of the intersection of its three slabs.
            let (dx, dy, dz) = (real(2)?, real(3)?, real(4)?);
            if dx < 0.0 || dy < 0.0 || dz < 0.0 {
                return Ok(Av::Const(crate::library::S13));
            }
            // The intersection of three slabs (x - v)(v + d - x) >= 0.
            let slab = |i: usize, e: f64| -> R<Csg> {
                let lo = x[i].sub(&k(c[i]));
                let hi = k(c[i] + e).sub(&x[i]);
                lo.mul(&hi)
                    .map(Csg::Leaf)
                    .map_or_else(|| fail(o, id, format!("a degree above {MAX_DEGREE}")), Ok)
            };
            return Ok(Av::Set(Csg::Inter(vec![
                slab(0, dx)?,
                slab(1, dy)?,
                slab(2, dz)?,
            ])));
        }
    };
    Ok(poly_or_const(leaf))
}

fn to_sym(v: &Av) -> Sym {
    match v {
        Av::Const(c) => Sym::Const(*c),
        Av::Poly(p) => Sym::of(p.clone()),
        Av::Set(_) => Sym::Bad(Why::NotPolynomial),
    }
}

fn to_av(v: Sym) -> Result<Av, Why> {
    v.poly().map(poly_or_const)
}

/// A library function's own body on polynomials ([`Sym`]): its value, with the arrays it writes (a
/// space mapping's point) written back to the frame.
fn library_call(f: &mut Frame, func: Func, args: &[Arg], vals: &[Option<Av>]) -> Result<Av, Why> {
    sym::with_arena(|| {
        let (mut mem, slots) = lay_out(
            args,
            |a| f.array(a).iter().map(to_sym).collect::<Vec<_>>(),
            |i| vals[i].as_ref().map_or(Sym::Const(f64::NAN), to_sym),
        );
        let v = crate::library::call(
            func,
            &mut CpuMem {
                mem: &mut mem,
                args: &slots,
            },
        )
        .unwrap_or(Sym::Bad(Why::NotPolynomial));
        for &k in func.info().mutates {
            if let (Arg::Array(arr), Slot::Array { base, len }) = (&args[k], slots[k]) {
                let back = mem[base as usize..(base + len) as usize]
                    .iter()
                    .map(|s| to_av(*s))
                    .collect::<Result<Vec<Av>, Why>>()?;
                *f.array(*arr) = back;
            }
        }
        to_av(v)
    })
}

fn soft(o: &ir::Object, f: &mut Frame, id: ExprId, args: &[Arg], vals: &[Option<Av>]) -> R<Av> {
    let arr = |f: &mut Frame, i: usize| match &args[i] {
        Arg::Array(a) => (f.array(*a).clone(), o.array_len(*a) as usize),
        _ => (Vec::new(), 0),
    };
    let (x, _) = arr(f, 0);
    let x = point(o, id, &x)?;
    if x.iter().any(|p| p.degree() > 1) {
        return fail(
            o,
            id,
            "hfSoft of a point that is not an affine function of x is not piecewise polynomial",
        );
    }
    // N is the length of x0, as in the library.
    let (x0, n) = arr(f, 1);
    let x0 = consts(o, id, &x0, n)?;
    let y0 = consts(o, id, &arr(f, 2).0, n)?;
    let z0 = consts(o, id, &arr(f, 3).0, n)?;
    let d = consts(o, id, &arr(f, 4).0, n)?;
    let Some(threshold) = vals[5].as_ref().and_then(Av::constant) else {
        return fail(o, id, "hfSoft needs a constant threshold here");
    };
    let mut terms = Vec::with_capacity(n);
    for i in 0..n {
        if d[i] <= 0.0 {
            return fail(
                o,
                id,
                "hfSoft with a radius <= 0 is not piecewise polynomial",
            );
        }
        let c = [x0[i], y0[i], z0[i]];
        let mut r2 = Poly::default();
        for k in 0..3 {
            r2 = r2.add(&sq(o, id, &x[k].sub(&Poly::constant(c[k])))?);
        }
        terms.push((r2, d[i]));
    }
    Ok(Av::Set(Csg::Soft(SoftLeaf { terms, threshold })))
}

fn space_map(
    o: &ir::Object,
    f: &mut Frame,
    id: ExprId,
    func: Func,
    args: &[Arg],
    vals: &[Option<Av>],
) -> R<Av> {
    let name = func.name();
    let constant = vals
        .iter()
        .flatten()
        .all(|v| v.constant().is_some_and(f64::is_finite));
    library_call(f, func, args, vals).or_else(|_| {
        if constant {
            fail(o, id, format!("{name} is not an affine mapping"))
        } else {
            fail(
                o,
                id,
                format!("{name} needs constant arguments to be an affine mapping"),
            )
        }
    })
}
