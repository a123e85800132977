//! Repeated structure as data: a run of statement groups that differ only in their numbers becomes one
//! [`StmtKind::Fold`] over a [`Table`] of those numbers.
//!
//! Machine-written models repeat one primitive with thousands of parameter sets (`c = [..]; sp =
//! hfSphere(x, c, 0.3); u = u | sp;` 3,300 times). Inlined, every backend's work grows with the count: the
//! WGSL (and so the driver's compile) and the exact-root CSG tree. As a fold, the body is written once and
//! the numbers are a table that a backend iterates over, in the run's order (`|` and `&` are not
//! associative, and the fold keeps the order exactly: a fold does what its run did, statement for
//! statement, and only the numbers come from the table).
//!
//! A run qualifies when its groups have the same shape (statement kinds, scalars, arrays, operators,
//! functions: everything but the numbers), the group ends by accumulating into a scalar (`u = u | e`, `&`,
//! `+`, or `u = max(u, e)`, `min`), and there are at least [`MIN_ROWS`] groups. Numbers equal in every
//! group stay in the body; those that vary become the table's columns.

use super::{Arg, BinOp, Expr, ExprId, Object, Stmt, StmtKind, Table};
use crate::builtins::Func;

/// The fewest groups folded: a short run gains nothing from a loop, and hand-written models keep the
/// WGSL and IR they had.
pub const MIN_ROWS: usize = 32;

/// The most statements in a group.
const MAX_GROUP: usize = 8;

/// Where a number of a statement sits: an expression node, or an element of an array literal.
#[derive(Clone, Copy, Debug)]
enum Loc {
    Expr(ExprId),
    /// Statement index within the block, element.
    Literal(usize, usize),
}

/// A statement's shape (every token but the numbers) and its numbers in a fixed order.
#[derive(Default)]
struct Shape {
    tokens: Vec<u64>,
    numbers: Vec<(Loc, f64)>,
}

/// Folds every qualifying run of `o`'s top-level statements, and of the blocks inside them.
pub fn fold_runs(o: &mut Object) {
    let body = std::mem::take(&mut o.body);
    o.body = fold_block(o, body);
    if !o.tables.is_empty() {
        compact(o);
    }
}

/// Drops the expressions that no statement reaches any more (a folded run keeps its first group's
/// and leaves the rest), keeping the others in order. A model of 3,300 folded calls would otherwise
/// carry all their expressions in every copy of its IR, and every pass over its arena.
fn compact(o: &mut Object) {
    let mut live = vec![false; o.exprs.len()];
    let mut stack = vec![o.result];
    for s in &o.body {
        stmt_exprs(s, &mut stack);
    }
    while let Some(id) = stack.pop() {
        if !std::mem::replace(&mut live[id.0 as usize], true) {
            o.operands(id, |e| stack.push(e));
        }
    }
    let mut map = vec![u32::MAX; o.exprs.len()];
    let mut next = 0u32;
    for (i, &l) in live.iter().enumerate() {
        if l {
            map[i] = next;
            next += 1;
        }
    }
    let m = |e: &mut ExprId| e.0 = map[e.0 as usize];
    let exprs = std::mem::take(&mut o.exprs);
    let spans = std::mem::take(&mut o.expr_spans);
    for (mut e, span) in exprs
        .into_iter()
        .zip(spans)
        .zip(&live)
        .filter_map(|(x, &l)| l.then_some(x))
    {
        match &mut e {
            Expr::Const(_) | Expr::Scalar(_) | Expr::Object(..) | Expr::Table(..) => {}
            Expr::Elem(_, a) | Expr::Neg(a) | Expr::Not(a) => m(a),
            Expr::Binary(_, a, b) | Expr::Compare(_, a, b) | Expr::And(a, b) | Expr::Or(a, b) => {
                m(a);
                m(b);
            }
            Expr::Call(_, args) => {
                for a in args {
                    if let super::Arg::Real(a) = a {
                        m(a);
                    }
                }
            }
        }
        o.exprs.push(e);
        o.expr_spans.push(span);
    }
    m(&mut o.result);
    remap_stmts(&mut o.body, &map);
}

fn remap_stmts(stmts: &mut [Stmt], map: &[u32]) {
    let m = |e: &mut ExprId| e.0 = map[e.0 as usize];
    for s in stmts {
        match &mut s.kind {
            StmtKind::Assign(_, e) => m(e),
            StmtKind::SetElem(_, i, e) => {
                m(i);
                m(e);
            }
            StmtKind::SetArray(..) => {}
            StmtKind::If(c, t, e) => {
                m(c);
                remap_stmts(t, map);
                remap_stmts(e, map);
            }
            StmtKind::While(c, b) => {
                m(c);
                remap_stmts(b, map);
            }
            StmtKind::Fold(_, b) => remap_stmts(b, map),
        }
    }
}

fn fold_block(o: &mut Object, stmts: Vec<Stmt>) -> Vec<Stmt> {
    // Blocks first, so that a run inside an `if` folds too (statements nest at most 64 deep).
    let stmts: Vec<Stmt> = stmts
        .into_iter()
        .map(|s| {
            let kind = match s.kind {
                StmtKind::If(c, t, e) => StmtKind::If(c, fold_block(o, t), fold_block(o, e)),
                StmtKind::While(c, b) => StmtKind::While(c, fold_block(o, b)),
                k => k,
            };
            Stmt { kind, span: s.span }
        })
        .collect();
    let shapes: Vec<Shape> = stmts
        .iter()
        .enumerate()
        .map(|(i, s)| shape(o, s, i))
        .collect();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < stmts.len() {
        let found: Vec<(usize, usize)> = (1..=MAX_GROUP)
            .filter(|&len| i + len <= stmts.len() && accumulates(o, &stmts[i + len - 1]))
            .map(|len| (len, groups(&shapes, i, len)))
            .filter(|&(_, n)| n >= MIN_ROWS)
            .collect();
        // The shortest group that covers nearly all the longest run does: a run of period 3 also
        // matches as groups of 6, which may cover up to one group more.
        let most = found.iter().map(|&(len, n)| len * n).max().unwrap_or(0);
        let best = found
            .into_iter()
            .find(|&(len, n)| len * n + MAX_GROUP >= most);
        match best {
            Some((len, n)) => {
                runs.push((i, len, n));
                i += len * n;
            }
            None => i += 1,
        }
    }
    if runs.is_empty() {
        return stmts;
    }
    let mut out = Vec::with_capacity(stmts.len());
    let mut rest = stmts.into_iter();
    let mut pos = 0;
    for (start, len, n) in runs {
        out.extend(rest.by_ref().take(start - pos));
        let run: Vec<Stmt> = rest.by_ref().take(len * n).collect();
        out.push(fold(o, &shapes[start..start + len * n], run, start, len));
        pos = start + len * n;
    }
    out.extend(rest);
    out
}

/// How a statement accumulates into a scalar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccOp {
    Union,
    Inter,
    Add,
    Max,
    Min,
}

/// A statement that accumulates into a scalar: `u = u op e` (`|`, `&`, `+`) or `u = max(u, e)`
/// (`min`). Folds end with one, culling reads its operation, and exact mode grows its set in place.
#[derive(Clone, Copy, Debug)]
pub struct Accumulation {
    /// The scalar `u`.
    pub acc: u32,
    pub op: AccOp,
    /// The entry `e`.
    pub rhs: ExprId,
}

/// The accumulation `u = e` is, if it is one.
pub fn accumulation(o: &Object, v: u32, e: ExprId) -> Option<Accumulation> {
    let (op, l, rhs) = match o.expr(e) {
        Expr::Binary(BinOp::Union, l, r) => (AccOp::Union, *l, *r),
        Expr::Binary(BinOp::Inter, l, r) => (AccOp::Inter, *l, *r),
        Expr::Binary(BinOp::Add, l, r) => (AccOp::Add, *l, *r),
        Expr::Call(f @ (Func::Max | Func::Min), args) => match args.as_slice() {
            [Arg::Real(l), Arg::Real(r)] => {
                let op = if *f == Func::Max {
                    AccOp::Max
                } else {
                    AccOp::Min
                };
                (op, *l, *r)
            }
            _ => return None,
        },
        _ => return None,
    };
    matches!(o.expr(l), Expr::Scalar(w) if *w == v).then_some(Accumulation { acc: v, op, rhs })
}

/// Does the statement accumulate into a scalar ([`accumulation`])?
fn accumulates(o: &Object, s: &Stmt) -> bool {
    matches!(&s.kind, StmtKind::Assign(v, e) if accumulation(o, *v, *e).is_some())
}

/// How many consecutive groups of `len` statements from `start` have the shape of the first.
fn groups(shapes: &[Shape], start: usize, len: usize) -> usize {
    let mut n = 1;
    while start + (n + 1) * len <= shapes.len()
        && (0..len).all(|j| shapes[start + n * len + j].tokens == shapes[start + j].tokens)
    {
        n += 1;
    }
    n
}

/// Turns a run (`n` groups of `len` statements) into a fold: the first group's statements with each
/// varying number replaced by its table column.
fn fold(o: &mut Object, shapes: &[Shape], run: Vec<Stmt>, start: usize, len: usize) -> Stmt {
    let n = run.len() / len;
    let per_group: Vec<Vec<f64>> = (0..n)
        .map(|g| {
            shapes[g * len..(g + 1) * len]
                .iter()
                .flat_map(|s| s.numbers.iter().map(|&(_, v)| v))
                .collect()
        })
        .collect();
    let locs: Vec<Loc> = shapes[..len]
        .iter()
        .flat_map(|s| s.numbers.iter().map(|&(l, _)| l))
        .collect();
    let varying: Vec<usize> = (0..locs.len())
        .filter(|&k| {
            per_group
                .iter()
                .any(|g| g[k].to_bits() != per_group[0][k].to_bits())
        })
        .collect();
    let table = o.tables.len() as u32;
    let mut data = Vec::with_capacity(n * varying.len());
    for g in &per_group {
        data.extend(varying.iter().map(|&k| g[k]));
    }
    let span = run[0].span.to(run[run.len() - 1].span);
    o.tables.push(Table {
        cols: varying.len() as u32,
        data,
        span,
    });
    let body = run.into_iter().take(len);
    // Array literals with a varying element become element assignments, one per element.
    let mut literal_cols: Vec<Vec<Option<u32>>> = vec![Vec::new(); len];
    for (col, &k) in varying.iter().enumerate() {
        match locs[k] {
            Loc::Expr(id) => o.exprs[id.0 as usize] = Expr::Table(table, col as u32),
            Loc::Literal(stmt, elem) => {
                let cols = &mut literal_cols[stmt - start];
                if cols.len() <= elem {
                    cols.resize(elem + 1, None);
                }
                cols[elem] = Some(col as u32);
            }
        }
    }
    let mut out = Vec::with_capacity(len);
    for (j, s) in body.enumerate() {
        match s.kind {
            StmtKind::SetArray(arr, vals) if !literal_cols[j].is_empty() => {
                for (k, v) in vals.iter().enumerate() {
                    let index = push(o, Expr::Const(k as f64 + 1.0), s.span);
                    let value = match literal_cols[j].get(k).copied().flatten() {
                        Some(col) => Expr::Table(table, col),
                        None => Expr::Const(*v),
                    };
                    let value = push(o, value, s.span);
                    out.push(Stmt {
                        kind: StmtKind::SetElem(arr, index, value),
                        span: s.span,
                    });
                }
            }
            kind => out.push(Stmt { kind, span: s.span }),
        }
    }
    Stmt {
        kind: StmtKind::Fold(table, out),
        span,
    }
}

fn push(o: &mut Object, e: Expr, span: crate::span::Span) -> ExprId {
    o.exprs.push(e);
    o.expr_spans.push(span);
    ExprId(o.exprs.len() as u32 - 1)
}

/// The shape of statement `index` of a block.
fn shape(o: &Object, s: &Stmt, index: usize) -> Shape {
    let mut sh = Shape::default();
    stmt_shape(o, s, index, &mut sh);
    sh
}

fn stmt_shape(o: &Object, s: &Stmt, index: usize, sh: &mut Shape) {
    match &s.kind {
        StmtKind::Assign(v, e) => {
            sh.tokens.extend([1, u64::from(*v)]);
            expr_shape(o, *e, sh);
        }
        StmtKind::SetElem(a, i, e) => {
            sh.tokens.extend([2, array_token(*a)]);
            expr_shape(o, *i, sh);
            expr_shape(o, *e, sh);
        }
        StmtKind::SetArray(a, vals) => {
            sh.tokens.extend([3, array_token(*a), vals.len() as u64]);
            sh.numbers.extend(
                vals.iter()
                    .enumerate()
                    .map(|(k, &v)| (Loc::Literal(index, k), v)),
            );
        }
        // A group with a block in it is never folded: no two blocks have the same shape.
        StmtKind::If(..) | StmtKind::While(..) | StmtKind::Fold(..) => {
            sh.tokens.extend([4, u64::MAX - index as u64]);
        }
    }
}

fn array_token(a: super::ArrayRef) -> u64 {
    match a {
        super::ArrayRef::X => 0,
        super::ArrayRef::A => 1,
        super::ArrayRef::S => 2,
        super::ArrayRef::Local(i) => 3 + u64::from(i),
    }
}

/// An expression's tokens in evaluation order (post-order, each node's arity implied by its token,
/// which makes the sequence determine the tree).
fn expr_shape(o: &Object, root: ExprId, sh: &mut Shape) {
    for id in o.eval_order(root, |_| false) {
        match o.expr(id) {
            Expr::Const(v) => {
                sh.tokens.push(10);
                sh.numbers.push((Loc::Expr(id), *v));
            }
            Expr::Scalar(v) => sh.tokens.extend([11, u64::from(*v)]),
            Expr::Elem(a, _) => sh.tokens.extend([12, array_token(*a)]),
            Expr::Neg(_) => sh.tokens.push(13),
            Expr::Binary(op, ..) => sh.tokens.extend([14, *op as u64]),
            Expr::Call(f, args) => {
                sh.tokens.extend([15, *f as u64, args.len() as u64]);
                for a in args {
                    match a {
                        Arg::Real(_) => sh.tokens.push(0),
                        Arg::Array(a) => sh.tokens.extend([1, array_token(*a)]),
                        // A string argument is never folded: its text is part of the shape.
                        Arg::Str(s) => {
                            sh.tokens.push(2);
                            sh.tokens.extend(s.bytes().map(u64::from));
                        }
                    }
                }
            }
            Expr::Object(c, arrays) => {
                sh.tokens.extend([16, u64::from(c.0)]);
                sh.tokens.extend(arrays.iter().map(|a| array_token(*a)));
            }
            Expr::Compare(op, ..) => sh.tokens.extend([17, *op as u64]),
            Expr::And(..) => sh.tokens.push(18),
            Expr::Or(..) => sh.tokens.push(19),
            Expr::Not(_) => sh.tokens.push(20),
            Expr::Table(t, c) => sh.tokens.extend([21, u64::from(*t), u64::from(*c)]),
        }
    }
}

/// How a fold's rows may be skipped where they can't matter ([`cullable`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullOp {
    /// `|` or `max`: a row whose entry is negative over a region leaves the sign of the result there
    /// (R-function union with alpha 0 has the sign of max), and its zero set.
    Positive,
    /// `+` (soft objects): a row whose entry is 0 over a region leaves the result exactly as it is.
    NonZero,
}

/// A fold of the root whose rows a ray may skip: where a row's entry can't be `>= 0` (or nonzero), the
/// row is left out. The fold sits at the top of the root's body, and skipping a row changes nothing
/// but the accumulated value: its entry depends only on x (unchanged before it), `a` and the row, and
/// nothing it writes is read after the fold.
#[derive(Clone, Debug, PartialEq)]
pub struct Cull {
    pub table: u32,
    /// The fold's index in the root's body.
    pub stmt: usize,
    pub op: CullOp,
    /// The accumulated entry: the right operand of the fold's last statement.
    pub entry: ExprId,
    /// The statements before the fold (indices in the root's body) that set what the entry reads to
    /// numbers: a row's bound runs them first.
    pub prefix: Vec<usize>,
}

/// The root object's folds that rays may cull, in body order.
pub fn cullable(o: &Object) -> Vec<Cull> {
    let mut out = Vec::new();
    for (i, s) in o.body.iter().enumerate() {
        if let StmtKind::Fold(t, body) = &s.kind {
            let (known, prefix) = constants_before(o, &o.body[..i]);
            if let Some((op, entry)) = cull_of(o, body, known) {
                let before_pure = o.body[..i].iter().all(|s| !writes_x(o, s));
                // The accumulator is what culling may change; the setup's temporaries must not be read.
                let written = writes(o, &body[..body.len() - 1]);
                let after_reads = o.body[i + 1..]
                    .iter()
                    .any(|s| stmt_mentions(o, s, &written))
                    || expr_mentions(o, o.result, &written);
                if before_pure && !after_reads {
                    out.push(Cull {
                        table: *t,
                        stmt: i,
                        op,
                        entry,
                        prefix,
                    });
                }
            }
        }
    }
    out
}

/// The most term lists a model's root gets ([`term_culls`]); each costs a list per ray.
pub const MAX_TERM_CULLS: usize = 8;

/// A call of a sum of terms ([`Func::terms`]) in the root whose terms a ray may skip where it misses
/// their balls. It is sound because the call's point is the root's x, which nothing in the root
/// writes, and its centres and radii are local arrays that a statement at the top of the root sets to
/// numbers before the call's statement, and nothing else writes: the balls are known before F is.
#[derive(Clone, Debug, PartialEq)]
pub struct TermCull {
    pub call: ExprId,
    pub func: Func,
    /// The local array of each of [`Func::term_columns`], in order.
    pub arrays: Vec<u32>,
}

impl TermCull {
    /// The local arrays of the balls: the centres' x, y and z, and the radii.
    pub fn balls(&self) -> ([u32; 3], u32) {
        let t = self.func.terms().expect("a sum of terms");
        let cols = self.func.term_columns();
        let at = |k: usize| self.arrays[cols.iter().position(|&c| c == k).expect("a column")];
        (t.centre.map(at), at(t.radius))
    }
}

/// The root's calls whose terms rays may cull, in body order, at most [`MAX_TERM_CULLS`].
pub fn term_culls(o: &Object) -> Vec<TermCull> {
    use super::ArrayRef;
    let all = writes(o, &o.body);
    if o.x_dim < 3 || all.x {
        return Vec::new();
    }
    // Where each local array is set at the top, when that is the only write to it.
    let mut set_at = std::collections::HashMap::new();
    for (i, s) in o.body.iter().enumerate() {
        if let StmtKind::SetArray(ArrayRef::Local(a), _) = s.kind {
            if all.arrays.iter().filter(|&&w| w == a).count() == 1 {
                set_at.insert(a, i);
            }
        }
    }
    let mut out = Vec::new();
    // The statements, and the object's result after them.
    for i in 0..=o.body.len() {
        let mut roots = Vec::new();
        match o.body.get(i) {
            Some(s) => stmt_exprs(s, &mut roots),
            None => roots.push(o.result),
        }
        for id in roots.into_iter().flat_map(|e| o.eval_order(e, |_| false)) {
            let Expr::Call(f, args) = o.expr(id) else {
                continue;
            };
            if f.terms().is_none() || !matches!(args.first(), Some(Arg::Array(ArrayRef::X))) {
                continue;
            }
            let set_before = |k: usize| match args.get(k) {
                Some(Arg::Array(ArrayRef::Local(a))) if set_at.get(a).is_some_and(|&j| j < i) => {
                    Some(*a)
                }
                _ => None,
            };
            let arrays: Option<Vec<u32>> = f.term_columns().into_iter().map(set_before).collect();
            if let Some(arrays) = arrays {
                if out.len() < MAX_TERM_CULLS {
                    out.push(TermCull {
                        call: id,
                        func: *f,
                        arrays,
                    });
                }
            }
        }
    }
    out
}

/// The expressions of a statement and of the blocks inside it (statements nest at most 64 deep).
fn stmt_exprs(s: &Stmt, out: &mut Vec<ExprId>) {
    match &s.kind {
        StmtKind::Assign(_, e) => out.push(*e),
        StmtKind::SetElem(_, i, e) => out.extend([*i, *e]),
        StmtKind::SetArray(..) => {}
        StmtKind::If(c, t, f) => {
            out.push(*c);
            for s in t.iter().chain(f) {
                stmt_exprs(s, out);
            }
        }
        StmtKind::While(c, b) => {
            out.push(*c);
            for s in b {
                stmt_exprs(s, out);
            }
        }
        StmtKind::Fold(_, b) => {
            for s in b {
                stmt_exprs(s, out);
            }
        }
    }
}

/// The scalars and local arrays that the statements before a fold set exactly once, at their top, to
/// numbers (`r = 0.3;`, `d = [0.9];`), and nothing else writes: a row's entry may read them. With the
/// indices of those statements, which a row's bound replays.
fn constants_before(o: &Object, before: &[Stmt]) -> (Names, Vec<usize>) {
    let mut writes_of = Names::default();
    for s in before {
        stmt_writes(o, s, &mut writes_of);
    }
    let once = |v: &u32, all: &[u32]| all.iter().filter(|w| *w == v).count() == 1;
    let mut known = Names::default();
    let mut prefix = Vec::new();
    for (i, s) in before.iter().enumerate() {
        match &s.kind {
            StmtKind::Assign(v, e)
                if matches!(o.expr(*e), Expr::Const(_)) && once(v, &writes_of.scalars) =>
            {
                known.scalars.push(*v);
                prefix.push(i);
            }
            StmtKind::SetArray(super::ArrayRef::Local(a), _) if once(a, &writes_of.arrays) => {
                known.arrays.push(*a);
                prefix.push(i);
            }
            _ => {}
        }
    }
    (known, prefix)
}

/// Every scalar and local array a statement may write, once per write: assignments, and arrays passed
/// to a space mapping or an object; and whether it may write x (any space mapping or object call
/// counts, whatever its arguments).
fn stmt_writes(o: &Object, s: &Stmt, out: &mut Names) {
    let calls = |e: ExprId, out: &mut Names| {
        for id in o.eval_order(e, |_| false) {
            let arrays: &[_] = match o.expr(id) {
                Expr::Call(f, args) if !f.info().mutates.is_empty() => {
                    out.x = true;
                    for a in args {
                        if let Arg::Array(super::ArrayRef::Local(i)) = a {
                            out.arrays.push(*i);
                        }
                    }
                    continue;
                }
                Expr::Object(_, arrays) => arrays,
                _ => continue,
            };
            out.x = true;
            for a in arrays {
                if let super::ArrayRef::Local(i) = a {
                    out.arrays.push(*i);
                }
            }
        }
    };
    let array = |a: &super::ArrayRef, out: &mut Names| match a {
        super::ArrayRef::Local(i) => out.arrays.push(*i),
        super::ArrayRef::X => out.x = true,
        _ => {}
    };
    match &s.kind {
        StmtKind::Assign(v, e) => {
            out.scalars.push(*v);
            calls(*e, out);
        }
        StmtKind::SetElem(a, i, e) => {
            array(a, out);
            calls(*i, out);
            calls(*e, out);
        }
        StmtKind::SetArray(a, _) => array(a, out),
        StmtKind::If(c, t, f) => {
            calls(*c, out);
            for s in t.iter().chain(f) {
                stmt_writes(o, s, out);
            }
        }
        StmtKind::While(c, b) => {
            calls(*c, out);
            for s in b {
                stmt_writes(o, s, out);
            }
        }
        StmtKind::Fold(_, b) => {
            for s in b {
                stmt_writes(o, s, out);
            }
        }
    }
}

/// Names a statement or expression may read or write: scalars and local arrays, and (as written)
/// whether x may be.
#[derive(Default)]
struct Names {
    scalars: Vec<u32>,
    arrays: Vec<u32>,
    x: bool,
}

fn cull_of(o: &Object, body: &[Stmt], known: Names) -> Option<(CullOp, ExprId)> {
    let (last, setup) = body.split_last()?;
    let StmtKind::Assign(v, e) = &last.kind else {
        return None;
    };
    let a = accumulation(o, *v, *e)?;
    let (op, acc, entry) = match a.op {
        AccOp::Union | AccOp::Max => (CullOp::Positive, &a.acc, a.rhs),
        AccOp::Add => (CullOp::NonZero, &a.acc, a.rhs),
        AccOp::Inter | AccOp::Min => return None,
    };
    // The setup writes scalars and local arrays only, each before it reads them (or reads what was set
    // to numbers before the fold); nothing reads the accumulator but its own statement.
    let mut written = known;
    written.scalars.retain(|v| v != acc);
    for s in setup {
        match &s.kind {
            StmtKind::Assign(v, e) if v != acc && reads_only(o, *e, &written) => {
                written.scalars.push(*v)
            }
            StmtKind::SetElem(super::ArrayRef::Local(a), i, e)
                if matches!(o.expr(*i), Expr::Const(_)) && reads_only(o, *e, &written) =>
            {
                written.arrays.push(*a)
            }
            StmtKind::SetArray(super::ArrayRef::Local(a), _) => written.arrays.push(*a),
            _ => return None,
        }
    }
    reads_only(o, entry, &written).then_some((op, entry))
}

/// Whether the expression reads nothing but x, a, constants, the table and `names`, and writes
/// nothing (no space mapping, no object call).
fn reads_only(o: &Object, e: ExprId, names: &Names) -> bool {
    use super::ArrayRef;
    let array_ok = |a: &ArrayRef| match a {
        ArrayRef::X | ArrayRef::A => true,
        ArrayRef::S => false,
        ArrayRef::Local(i) => names.arrays.contains(i),
    };
    o.eval_order(e, |_| false)
        .into_iter()
        .all(|id| match o.expr(id) {
            Expr::Scalar(v) => names.scalars.contains(v),
            Expr::Elem(a, _) => array_ok(a),
            Expr::Call(f, args) => {
                f.info().mutates.is_empty()
                    && args.iter().all(|a| match a {
                        Arg::Array(a) => array_ok(a),
                        _ => true,
                    })
            }
            Expr::Object(..) => false,
            _ => true,
        })
}

/// The scalars and local arrays statements write ([`stmt_writes`]).
fn writes(o: &Object, body: &[Stmt]) -> Names {
    let mut n = Names::default();
    for s in body {
        stmt_writes(o, s, &mut n);
    }
    n
}

/// Whether a statement may change x: writes it, or calls what might ([`stmt_writes`]).
fn writes_x(o: &Object, s: &Stmt) -> bool {
    let mut n = Names::default();
    stmt_writes(o, s, &mut n);
    n.x
}

/// Whether a statement reads any of `names` (or, for an accumulator, assigns it: conservatively,
/// any mention at all).
fn stmt_mentions(o: &Object, s: &Stmt, names: &Names) -> bool {
    let e = |id: ExprId| expr_mentions(o, id, names);
    match &s.kind {
        StmtKind::Assign(_, x) => e(*x),
        StmtKind::SetElem(_, i, x) => e(*i) || e(*x),
        StmtKind::SetArray(..) => false,
        StmtKind::If(c, t, f) => e(*c) || t.iter().chain(f).any(|s| stmt_mentions(o, s, names)),
        StmtKind::While(c, b) => e(*c) || b.iter().any(|s| stmt_mentions(o, s, names)),
        StmtKind::Fold(_, b) => b.iter().any(|s| stmt_mentions(o, s, names)),
    }
}

fn expr_mentions(o: &Object, e: ExprId, names: &Names) -> bool {
    let array =
        |a: &super::ArrayRef| matches!(a, super::ArrayRef::Local(i) if names.arrays.contains(i));
    o.eval_order(e, |_| false)
        .into_iter()
        .any(|id| match o.expr(id) {
            Expr::Scalar(v) => names.scalars.contains(v),
            Expr::Elem(a, _) => array(a),
            Expr::Call(_, args) => args.iter().any(|a| matches!(a, Arg::Array(a) if array(a))),
            Expr::Object(_, arrays) => arrays.iter().any(array),
            _ => false,
        })
}
