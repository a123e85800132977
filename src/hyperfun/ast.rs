//! The syntax tree the parser builds: what the text says, with a span beside every node.
//!
//! Names are already classified (variable, array, function, object), because HyperFun's grammar depends on
//! it: the original decides at parse time whether `v[` starts an element assignment, and whether a name in an
//! expression is a variable or an object call. A statement that failed to parse is left out of the tree (its
//! diagnostic says why), so the tree only holds what parsed.

use crate::builtins::Func;
pub use crate::ir::lang::{ArrayName, BinOp, CmpOp};
use crate::span::Span;

/// A name as written, with its lower-cased spelling (HyperFun names ignore case).
#[derive(Clone, Debug, PartialEq)]
pub struct Name {
    pub text: String,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct File {
    pub objects: Vec<Object>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub name: Name,
    pub x_dim: u32,
    pub a_dim: u32,
    /// `None` when the header has no `s[N]`: the object behaves as if `s[1]` were declared.
    pub s_dim: Option<u32>,
    pub arrays: Vec<ArrayDecl>,
    pub body: Vec<Stmt>,
    /// The final `name = expr;`; `None` only when it failed to parse.
    pub result: Option<Expr>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ArrayDecl {
    pub name: Name,
    pub len: u32,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    Assign {
        target: Name,
        value: Expr,
    },
    SetElem {
        array: ArrayName,
        target: Name,
        index: Expr,
        value: Expr,
    },
    /// `arr = [c1, ..., cN];` (numeric literals only).
    SetArray {
        array: ArrayName,
        target: Name,
        values: Vec<(f64, Span)>,
    },
    If {
        cond: Expr,
        then: Vec<Stmt>,
        otherwise: Vec<Stmt>,
    },
    While {
        cond: Expr,
        body: Vec<Stmt>,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CallArg {
    Real(Expr),
    Array(ArrayName, Span),
    Str(String, Span),
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    Number(f64),
    Var(Name),
    /// `x[e]`, `a[e]`, `s[e]` or `arr[e]`.
    Index(ArrayName, Box<Expr>),
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Call(Func, Vec<CallArg>),
    /// A call of an earlier object, by its index in the file.
    Object(u32, Vec<(ArrayName, Span)>),
    Compare(CmpOp, Box<Expr>, Box<Expr>),
    And(Box<Expr>, Box<Expr>),
    Or(Box<Expr>, Box<Expr>),
    Not(Box<Expr>),
}

impl Expr {
    /// The node's sub-expressions, in source order.
    pub fn operands(&self) -> Vec<&Expr> {
        match &self.kind {
            ExprKind::Number(_) | ExprKind::Var(_) | ExprKind::Object(..) => Vec::new(),
            ExprKind::Index(_, e) | ExprKind::Neg(e) | ExprKind::Not(e) => vec![&**e],
            ExprKind::Binary(_, l, r)
            | ExprKind::Compare(_, l, r)
            | ExprKind::And(l, r)
            | ExprKind::Or(l, r) => vec![&**l, &**r],
            ExprKind::Call(_, args) => args
                .iter()
                .filter_map(|a| match a {
                    CallArg::Real(e) => Some(e),
                    _ => None,
                })
                .collect(),
        }
    }

    /// The node's kind, leaving a placeholder: for the parser, which rewraps a parenthesised
    /// expression in a wider span (a type with `Drop` can't be taken apart by a move).
    pub fn take_kind(&mut self) -> ExprKind {
        std::mem::replace(&mut self.kind, ExprKind::Number(0.0))
    }

    fn is_leaf(&self) -> bool {
        matches!(
            self.kind,
            ExprKind::Number(_) | ExprKind::Var(_) | ExprKind::Object(..)
        )
    }
}

/// Drops a tree without recursion: the derived drop would take a stack frame per level, and a
/// machine-written chain of 20,000 terms is a tree 20,000 deep.
impl Drop for Expr {
    fn drop(&mut self) {
        fn detach(e: &mut Expr, out: &mut Vec<Expr>) {
            let mut take = |b: &mut Expr| {
                if !b.is_leaf() {
                    out.push(Expr {
                        kind: b.take_kind(),
                        span: b.span,
                    });
                }
            };
            match &mut e.kind {
                ExprKind::Number(_) | ExprKind::Var(_) | ExprKind::Object(..) => {}
                ExprKind::Index(_, b) | ExprKind::Neg(b) | ExprKind::Not(b) => take(b),
                ExprKind::Binary(_, l, r)
                | ExprKind::Compare(_, l, r)
                | ExprKind::And(l, r)
                | ExprKind::Or(l, r) => {
                    take(l);
                    take(r);
                }
                ExprKind::Call(_, args) => {
                    for a in args {
                        if let CallArg::Real(b) = a {
                            take(b);
                        }
                    }
                }
            }
        }
        if self.is_leaf() {
            return;
        }
        let mut detached = Vec::new();
        detach(self, &mut detached);
        while let Some(mut e) = detached.pop() {
            detach(&mut e, &mut detached);
        }
    }
}
