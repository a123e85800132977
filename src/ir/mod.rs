//! The lowered program that every backend reads: CPU evaluation, WGSL, exact roots, and interval
//! arithmetic later.
//!
//! One [`Object`] per HyperFun object, in file order; an object may only call objects before it, so the call
//! graph is acyclic and `objects[root]` is the rendered one. Names are resolved to slots, arrays to
//! [`ArrayRef`]s, functions to [`Func`]s, and every expression sits in an arena with its source span beside
//! it. Control flow stays structured (`If`, `While`), so that WGSL can be emitted directly.
//!
//! Semantics a backend must keep (LANGUAGE.md, with hypercast's deviations of §0):
//! - operands and arguments are evaluated right to left, as the original does; it matters only when a space
//!   mapping inside an expression moves a point that another operand reads;
//! - scalars and local arrays start every evaluation unassigned (NaN), `s` starts at 0;
//! - an element index is rounded with [`hf_round`]; out of range reads
//!   NaN and the write is dropped;
//! - conditions are values 1 or 0, and a value is true when `|v| >= 1e-6`.

pub mod fold;
pub mod lang;
pub mod morph;

use crate::builtins::Func;
use crate::span::Span;
use std::fmt::{self, Write};

pub use lang::ArrayName as ArrayRef;
pub use lang::{hf_round, BinOp, CmpOp, EPS};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ExprId(pub u32);

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjectId(pub u32);

#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub objects: Vec<Object>,
    pub root: ObjectId,
    /// The 0-based element of the root's `s` that weighs its colours against the material's, where a
    /// morph blends a model that has attributes with one that has none ([`morph`]); `None`: weight 1.
    pub attribute_alpha: Option<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub name: String,
    pub span: Span,
    pub x_dim: u32,
    pub a_dim: u32,
    /// 1 when the header has no `s[N]`.
    pub s_dim: u32,
    pub arrays: Vec<LocalArray>,
    pub scalars: Vec<Scalar>,
    pub exprs: Vec<Expr>,
    pub expr_spans: Vec<Span>,
    pub body: Vec<Stmt>,
    pub result: ExprId,
    /// The numbers of folded runs ([`fold`]), one table per [`StmtKind::Fold`].
    pub tables: Vec<Table>,
}

/// A folded run's numbers: one row per group of the run, one column per number that varies.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub cols: u32,
    /// Row-major: row `r` is `data[r * cols..(r + 1) * cols]`.
    pub data: Vec<f64>,
    /// The run's statements.
    pub span: Span,
}

impl Table {
    pub fn rows(&self) -> u32 {
        match self.cols {
            0 => 0,
            c => self.data.len() as u32 / c,
        }
    }

    pub fn get(&self, row: u32, col: u32) -> f64 {
        self.data[(row * self.cols + col) as usize]
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct LocalArray {
    pub name: String,
    pub len: u32,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scalar {
    pub name: String,
    /// Where it is first assigned.
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    Real(ExprId),
    Array(ArrayRef),
    Str(String),
}

#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Const(f64),
    Scalar(u32),
    Elem(ArrayRef, ExprId),
    Neg(ExprId),
    Binary(BinOp, ExprId, ExprId),
    Call(Func, Vec<Arg>),
    /// The callee's x, a and s arrays. With two arguments in the source, the caller's `s` is the third.
    Object(ObjectId, [ArrayRef; 3]),
    Compare(CmpOp, ExprId, ExprId),
    And(ExprId, ExprId),
    Or(ExprId, ExprId),
    Not(ExprId),
    /// Column `.1` of table `.0` in the current row of its fold.
    Table(u32, u32),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    Assign(u32, ExprId),
    SetElem(ArrayRef, ExprId, ExprId),
    SetArray(ArrayRef, Vec<f64>),
    If(ExprId, Vec<Stmt>, Vec<Stmt>),
    While(ExprId, Vec<Stmt>),
    /// The body once per row of table `.0`, in row order: a folded run ([`fold`]).
    Fold(u32, Vec<Stmt>),
}

impl Object {
    pub fn expr(&self, id: ExprId) -> &Expr {
        &self.exprs[id.0 as usize]
    }

    pub fn span(&self, id: ExprId) -> Span {
        self.expr_spans[id.0 as usize]
    }

    /// Calls `f` on each of a node's operands in source order, left to right: the reverse of the order
    /// they are evaluated in. Nothing is allocated: the interval evaluator walks every expression per box.
    pub fn operands(&self, id: ExprId, mut f: impl FnMut(ExprId)) {
        match self.expr(id) {
            Expr::Const(_) | Expr::Scalar(_) | Expr::Object(..) | Expr::Table(..) => {}
            Expr::Elem(_, e) | Expr::Neg(e) | Expr::Not(e) => f(*e),
            Expr::Binary(_, l, r) | Expr::Compare(_, l, r) | Expr::And(l, r) | Expr::Or(l, r) => {
                f(*l);
                f(*r);
            }
            Expr::Call(_, args) => {
                for a in args {
                    if let Arg::Real(e) = a {
                        f(*e);
                    }
                }
            }
        }
    }

    /// `root`'s tree in evaluation order: every node after its operands, operands right to left (a
    /// call's real arguments last to first), without recursion (a machine-written sum of 20,000 terms is a tree 20,000 deep). A
    /// pass that keeps a stack of values pops a node's operands in source order, left to right, because
    /// the last one evaluated is the leftmost. `prune(id)` true yields the node but not its operands.
    pub fn eval_order(&self, root: ExprId, mut prune: impl FnMut(ExprId) -> bool) -> Vec<ExprId> {
        let mut out = Vec::new();
        let mut stack = vec![(root, false)];
        while let Some((id, expanded)) = stack.pop() {
            if expanded || prune(id) {
                out.push(id);
                continue;
            }
            stack.push((id, true));
            // Pushed in source order, so that the rightmost, evaluated first, is on top.
            self.operands(id, |e| stack.push((e, false)));
        }
        out
    }

    /// Whether the object writes its `s` array (its attributes) itself: an element or the whole
    /// array assigned, or `s` passed to a library function that writes that argument. The objects it
    /// passes its `s` to (which copy theirs back) are [`Object::s_callees`].
    pub fn writes_s(&self) -> bool {
        let by_calls = self.exprs.iter().any(|e| match e {
            Expr::Call(f, args) => f
                .info()
                .mutates
                .iter()
                .any(|&k| matches!(args.get(k), Some(Arg::Array(ArrayRef::S)))),
            _ => false,
        });
        // An explicit stack: statements nest at most 64 deep, but no walk here recurses on input.
        let mut todo: Vec<&Stmt> = self.body.iter().collect();
        while let Some(st) = todo.pop() {
            match &st.kind {
                StmtKind::SetElem(ArrayRef::S, ..) | StmtKind::SetArray(ArrayRef::S, _) => {
                    return true
                }
                StmtKind::If(_, a, b) => todo.extend(a.iter().chain(b)),
                StmtKind::While(_, b) | StmtKind::Fold(_, b) => todo.extend(b),
                _ => {}
            }
        }
        by_calls
    }

    /// The objects this one calls with its own `s`.
    pub fn s_callees(&self) -> impl Iterator<Item = ObjectId> + '_ {
        self.exprs.iter().filter_map(|e| match e {
            Expr::Object(id, arrays) if arrays[2] == ArrayRef::S => Some(*id),
            _ => None,
        })
    }

    pub fn array_len(&self, a: ArrayRef) -> u32 {
        match a {
            ArrayRef::X => self.x_dim,
            ArrayRef::A => self.a_dim,
            ArrayRef::S => self.s_dim,
            ArrayRef::Local(i) => self.arrays[i as usize].len,
        }
    }

    pub fn array_name(&self, a: ArrayRef) -> &str {
        match a {
            ArrayRef::X => "x",
            ArrayRef::A => "a",
            ArrayRef::S => "s",
            ArrayRef::Local(i) => &self.arrays[i as usize].name,
        }
    }
}

impl Program {
    /// Whether evaluating the root may leave attributes in its `s`: it writes them, or an object it
    /// passes its `s` to does.
    pub fn root_assigns_s(&self) -> bool {
        let mut seen = vec![false; self.objects.len()];
        let mut todo = vec![self.root];
        while let Some(id) = todo.pop() {
            let Some(o) = self.objects.get(id.0 as usize) else {
                continue;
            };
            if std::mem::replace(&mut seen[id.0 as usize], true) {
                continue;
            }
            if o.writes_s() {
                return true;
            }
            todo.extend(o.s_callees());
        }
        false
    }

    pub fn root(&self) -> &Object {
        &self.objects[self.root.0 as usize]
    }

    /// Every library and built-in function the program can call from its root, in table order. Backends
    /// emit only these.
    pub fn used_funcs(&self) -> Vec<Func> {
        let mut out = Vec::new();
        for o in self.reachable() {
            for e in &self.objects[o.0 as usize].exprs {
                if let Expr::Call(f, _) = e {
                    out.push(*f);
                }
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// The objects the root depends on (itself included), callees before callers.
    pub fn reachable(&self) -> Vec<ObjectId> {
        let mut seen = vec![false; self.objects.len()];
        let mut stack = vec![self.root];
        while let Some(o) = stack.pop() {
            if std::mem::replace(&mut seen[o.0 as usize], true) {
                continue;
            }
            for e in &self.objects[o.0 as usize].exprs {
                if let Expr::Object(c, _) = e {
                    stack.push(*c);
                }
            }
        }
        (0..self.objects.len() as u32)
            .filter(|&i| seen[i as usize])
            .map(ObjectId)
            .collect()
    }

    /// The stable text form used in snapshot tests and `hypercast check --dump-ir`.
    pub fn dump(&self) -> String {
        let mut out = String::new();
        for (i, o) in self.objects.iter().enumerate() {
            let root = if i as u32 == self.root.0 {
                " (root)"
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "object {}(x[{}], a[{}], s[{}]){root}",
                o.name, o.x_dim, o.a_dim, o.s_dim
            );
            for a in &o.arrays {
                let _ = writeln!(out, "  array {}[{}]", a.name, a.len);
            }
            for s in &o.scalars {
                let _ = writeln!(out, "  scalar {}", s.name);
            }
            for s in &o.body {
                dump_stmt(self, o, s, 1, &mut out);
            }
            let _ = writeln!(out, "  result {}", Show(self, o, o.result));
        }
        out
    }
}

fn dump_stmt(p: &Program, o: &Object, s: &Stmt, depth: usize, out: &mut String) {
    let pad = "  ".repeat(depth);
    match &s.kind {
        StmtKind::Assign(v, e) => {
            let _ = writeln!(
                out,
                "{pad}{} = {}",
                o.scalars[*v as usize].name,
                Show(p, o, *e)
            );
        }
        StmtKind::SetElem(a, i, e) => {
            let _ = writeln!(
                out,
                "{pad}{}[{}] = {}",
                o.array_name(*a),
                Show(p, o, *i),
                Show(p, o, *e)
            );
        }
        StmtKind::SetArray(a, vals) => {
            let vals: Vec<String> = vals.iter().map(|v| format!("{v:?}")).collect();
            let _ = writeln!(out, "{pad}{} = [{}]", o.array_name(*a), vals.join(", "));
        }
        StmtKind::If(c, t, e) => {
            let _ = writeln!(out, "{pad}if {}", Show(p, o, *c));
            for s in t {
                dump_stmt(p, o, s, depth + 1, out);
            }
            if !e.is_empty() {
                let _ = writeln!(out, "{pad}else");
                for s in e {
                    dump_stmt(p, o, s, depth + 1, out);
                }
            }
            let _ = writeln!(out, "{pad}endif");
        }
        StmtKind::While(c, b) => {
            let _ = writeln!(out, "{pad}while {}", Show(p, o, *c));
            for s in b {
                dump_stmt(p, o, s, depth + 1, out);
            }
            let _ = writeln!(out, "{pad}endloop");
        }
        StmtKind::Fold(t, b) => {
            let table = &o.tables[*t as usize];
            let _ = writeln!(
                out,
                "{pad}fold t{t}[{} rows x {} columns]",
                table.rows(),
                table.cols
            );
            for s in b {
                dump_stmt(p, o, s, depth + 1, out);
            }
            let _ = writeln!(out, "{pad}endfold");
        }
    }
}

/// Fully parenthesised expression text, written without recursion (see [`Object::eval_order`]).
struct Show<'a>(&'a Program, &'a Object, ExprId);

impl fmt::Display for Show<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        enum Part<'a> {
            Node(ExprId),
            Text(&'a str),
            Quoted(&'a str),
        }
        use Part::{Node, Quoted, Text};
        let Show(p, o, root) = *self;
        let mut todo = vec![Node(root)];
        while let Some(part) = todo.pop() {
            let id = match part {
                Text(t) => {
                    f.write_str(t)?;
                    continue;
                }
                Quoted(t) => {
                    write!(f, "{t:?}")?;
                    continue;
                }
                Node(id) => id,
            };
            // What the node writes, in order; pushed onto `todo` last first.
            let parts: Vec<Part> = match o.expr(id) {
                // `{:?}` keeps a `.0` on integers, so constants read as reals and round-trip exactly.
                Expr::Const(v) => {
                    write!(f, "{v:?}")?;
                    continue;
                }
                Expr::Scalar(v) => vec![Text(&o.scalars[*v as usize].name)],
                Expr::Table(t, c) => {
                    write!(f, "t{t}.{c}")?;
                    continue;
                }
                Expr::Elem(a, i) => vec![Text(o.array_name(*a)), Text("["), Node(*i), Text("]")],
                Expr::Neg(e) => vec![Text("(-"), Node(*e), Text(")")],
                Expr::Not(e) => vec![Text("(not "), Node(*e), Text(")")],
                Expr::Binary(op, l, r) => {
                    let op = match op {
                        BinOp::Add => " + ",
                        BinOp::Sub => " - ",
                        BinOp::Mul => " * ",
                        BinOp::Div => " / ",
                        BinOp::Pow => " ^ ",
                        BinOp::Union => " | ",
                        BinOp::Inter => " & ",
                        BinOp::Diff => " \\ ",
                        BinOp::Cart => " @ ",
                    };
                    vec![Text("("), Node(*l), Text(op), Node(*r), Text(")")]
                }
                Expr::Compare(op, l, r) => {
                    let op = match op {
                        CmpOp::Lt => " < ",
                        CmpOp::Gt => " > ",
                        CmpOp::Le => " <= ",
                        CmpOp::Ge => " >= ",
                        CmpOp::Eq => " = ",
                        CmpOp::Ne => " /= ",
                    };
                    vec![Text("("), Node(*l), Text(op), Node(*r), Text(")")]
                }
                Expr::And(l, r) => vec![Text("("), Node(*l), Text(" and "), Node(*r), Text(")")],
                Expr::Or(l, r) => vec![Text("("), Node(*l), Text(" or "), Node(*r), Text(")")],
                Expr::Call(func, args) => {
                    write!(f, "{}(", func.name())?;
                    let mut parts = Vec::new();
                    for (i, a) in args.iter().enumerate() {
                        if i > 0 {
                            parts.push(Text(", "));
                        }
                        match a {
                            Arg::Real(e) => parts.push(Node(*e)),
                            Arg::Array(a) => parts.push(Text(o.array_name(*a))),
                            Arg::Str(s) => parts.push(Quoted(s)),
                        }
                    }
                    parts.push(Text(")"));
                    parts
                }
                Expr::Object(c, args) => {
                    let names: Vec<&str> = args.iter().map(|a| o.array_name(*a)).collect();
                    write!(f, "{}({})", p.objects[c.0 as usize].name, names.join(", "))?;
                    continue;
                }
            };
            todo.extend(parts.into_iter().rev());
        }
        Ok(())
    }
}
