//! Sema: the syntax tree in, the lowered [`ir::Program`] out (or diagnostics).
//!
//! The parser has already resolved what HyperFun resolves at parse time (which names are variables, arrays,
//! functions or objects, argument kinds, object call signatures). Sema assigns storage slots, picks the
//! rendered object, and lowers expressions into the IR's arena with their spans.

use super::ast::{self, CallArg, ExprKind, StmtKind};
use crate::diag::Diagnostic;
use crate::ir::{self, Arg, ArrayRef, Expr, ExprId, ObjectId, Program};
use crate::span::Span;
use std::collections::HashMap;

/// Which object to render: `--object NAME` if given, else `my_model`, else the first object (hfp's rule,
/// LANGUAGE.md §3). Names compare case-insensitively.
pub fn choose_root(file: &ast::File, requested: Option<&str>) -> Result<usize, Diagnostic> {
    if let Some(name) = requested {
        return file
            .objects
            .iter()
            .position(|o| o.name.text.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                let names: Vec<&str> = file.objects.iter().map(|o| o.name.text.as_str()).collect();
                Diagnostic::error(
                    Span::default(),
                    format!("there is no object named `{name}`"),
                )
                .with_hint(format!("this file defines: {}", names.join(", ")))
            });
    }
    Ok(file
        .objects
        .iter()
        .position(|o| o.name.text == "my_model")
        .unwrap_or(0))
}

pub fn lower(file: &ast::File, root: usize) -> Program {
    let objects = file.objects.iter().map(lower_object).collect();
    Program {
        objects,
        root: ObjectId(root as u32),
        attribute_alpha: None,
    }
}

struct Lowerer {
    obj: ir::Object,
    scalar_slots: HashMap<String, u32>,
}

fn lower_object(o: &ast::Object) -> ir::Object {
    let mut l = Lowerer {
        obj: ir::Object {
            name: o.name.text.clone(),
            span: o.span,
            x_dim: o.x_dim,
            a_dim: o.a_dim,
            s_dim: o.s_dim.unwrap_or(1),
            arrays: o
                .arrays
                .iter()
                .map(|a| ir::LocalArray {
                    name: a.name.text.clone(),
                    len: a.len,
                    span: a.name.span,
                })
                .collect(),
            scalars: Vec::new(),
            exprs: Vec::new(),
            expr_spans: Vec::new(),
            body: Vec::new(),
            result: ExprId(0),
            tables: Vec::new(),
        },
        scalar_slots: HashMap::new(),
    };
    let body = l.stmts(&o.body);
    l.obj.body = body;
    // Sema only runs on error-free trees, where the result always exists; stay total anyway.
    l.obj.result = match &o.result {
        Some(e) => l.expr(e),
        None => l.push(Expr::Const(f64::NAN), o.span),
    };
    ir::fold::fold_runs(&mut l.obj);
    l.obj
}

impl Lowerer {
    fn push(&mut self, e: Expr, span: Span) -> ExprId {
        self.obj.exprs.push(e);
        self.obj.expr_spans.push(span);
        ExprId(self.obj.exprs.len() as u32 - 1)
    }

    fn slot(&mut self, name: &ast::Name) -> u32 {
        if let Some(&s) = self.scalar_slots.get(&name.text) {
            return s;
        }
        let s = self.obj.scalars.len() as u32;
        self.obj.scalars.push(ir::Scalar {
            name: name.text.clone(),
            span: name.span,
        });
        self.scalar_slots.insert(name.text.clone(), s);
        s
    }

    fn stmts(&mut self, stmts: &[ast::Stmt]) -> Vec<ir::Stmt> {
        stmts
            .iter()
            .map(|s| {
                let kind = match &s.kind {
                    StmtKind::Assign { target, value } => {
                        // The slot exists before the right-hand side, as the name does in the original.
                        let slot = self.slot(target);
                        ir::StmtKind::Assign(slot, self.expr(value))
                    }
                    StmtKind::SetElem {
                        array,
                        index,
                        value,
                        ..
                    } => {
                        let i = self.expr(index);
                        let v = self.expr(value);
                        ir::StmtKind::SetElem(*array, i, v)
                    }
                    StmtKind::SetArray { array, values, .. } => {
                        ir::StmtKind::SetArray(*array, values.iter().map(|v| v.0).collect())
                    }
                    StmtKind::If {
                        cond,
                        then,
                        otherwise,
                    } => {
                        let c = self.expr(cond);
                        let t = self.stmts(then);
                        let e = self.stmts(otherwise);
                        ir::StmtKind::If(c, t, e)
                    }
                    StmtKind::While { cond, body } => {
                        let c = self.expr(cond);
                        let b = self.stmts(body);
                        ir::StmtKind::While(c, b)
                    }
                };
                ir::Stmt { kind, span: s.span }
            })
            .collect()
    }

    /// Lowers an expression without recursion (a machine-written chain of 20,000 terms is a tree
    /// 20,000 deep), each node after its operands, left to right.
    fn expr(&mut self, root: &ast::Expr) -> ExprId {
        let mut todo = vec![(root, false)];
        // The lowered operands of the nodes in progress, the rightmost on top.
        let mut done: Vec<ExprId> = Vec::new();
        while let Some((e, expanded)) = todo.pop() {
            if !expanded {
                todo.push((e, true));
                todo.extend(e.operands().into_iter().rev().map(|o| (o, false)));
                continue;
            }
            let mut pop = || done.pop().expect("operands are lowered first");
            let lowered = match &e.kind {
                ExprKind::Number(v) => Expr::Const(*v),
                ExprKind::Var(name) => Expr::Scalar(self.slot(name)),
                ExprKind::Index(a, _) => Expr::Elem(*a, pop()),
                ExprKind::Neg(_) => Expr::Neg(pop()),
                ExprKind::Not(_) => Expr::Not(pop()),
                ExprKind::Binary(op, ..) => {
                    let r = pop();
                    Expr::Binary(*op, pop(), r)
                }
                ExprKind::Compare(op, ..) => {
                    let r = pop();
                    Expr::Compare(*op, pop(), r)
                }
                ExprKind::And(..) => {
                    let r = pop();
                    Expr::And(pop(), r)
                }
                ExprKind::Or(..) => {
                    let r = pop();
                    Expr::Or(pop(), r)
                }
                ExprKind::Call(f, args) => {
                    let reals = args
                        .iter()
                        .filter(|a| matches!(a, CallArg::Real(_)))
                        .count();
                    let mut reals = done.split_off(done.len() - reals).into_iter();
                    let args = args
                        .iter()
                        .map(|a| match a {
                            CallArg::Real(_) => Arg::Real(reals.next().expect("counted above")),
                            CallArg::Array(a, _) => Arg::Array(*a),
                            CallArg::Str(s, _) => Arg::Str(s.clone()),
                        })
                        .collect();
                    Expr::Call(*f, args)
                }
                ExprKind::Object(callee, args) => {
                    let third = args.get(2).map_or(ArrayRef::S, |a| a.0);
                    Expr::Object(ObjectId(*callee), [args[0].0, args[1].0, third])
                }
            };
            let id = self.push(lowered, e.span);
            done.push(id);
        }
        done.pop().expect("the root is lowered last")
    }
}

/// Warnings for the attribute library's calls that read or write past the end of an array argument
/// (ATTRIBUTES.md §0, §5). Each function takes its counts from the declared length of one array and
/// indexes the others blindly; the lengths are static, so every such overrun shows here. hypercast
/// reads NaN past an end and drops the writes, where the original reaches the next array's storage.
pub fn attribute_overruns(program: &Program) -> Vec<Diagnostic> {
    use crate::builtins::Func;
    let mut out = Vec::new();
    for o in &program.objects {
        for (e, span) in o.exprs.iter().zip(&o.expr_spans) {
            let Expr::Call(f, args) = e else { continue };
            let arr = |k: usize| match args.get(k) {
                Some(Arg::Array(a)) => Some(*a),
                _ => None,
            };
            let len = |k: usize| arr(k).map_or(0, |a| o.array_len(a) as usize);
            // (argument, elements the call touches, whether it writes them)
            let mut uses: Vec<(usize, usize, bool)> = Vec::new();
            let mut note = None;
            // The stray store of hfA_Crackles and hfA_Circles past the end: (argument, 0-based index).
            let mut stray = None;
            match f {
                Func::ACheckerBoard => {
                    uses.extend([(0, 3, false), (1, 3, false), (2, 3, false)]);
                    if len(4) == len(5) {
                        uses.push((3, len(4), true));
                    } else {
                        note = Some(format!(
                            "`{}` has {} elements and `{}` {}: hfA_CheckerBoard writes nothing unless \
                             they have the same length",
                            o.array_name(arr(4).unwrap_or(ArrayRef::X)),
                            len(4),
                            o.array_name(arr(5).unwrap_or(ArrayRef::X)),
                            len(5)
                        ));
                    }
                }
                Func::AUnion | Func::ALerp | Func::ACerp => {
                    let (out, c1, c2) = if *f == Func::AUnion {
                        (2, 3, 4)
                    } else {
                        (0, 1, 2)
                    };
                    uses.extend([(c1, len(out), false), (c2, len(out), false)]);
                }
                Func::ACrackles | Func::ACircles => {
                    let (out, cin, table) = if *f == Func::ACrackles {
                        (1, 3, 4)
                    } else {
                        (1, 2, 3)
                    };
                    uses.push((0, 3, false));
                    // The colours of the intervals, then the stray store of 1.1 into cin[len(table)].
                    uses.push((cin, len(out) * len(table).saturating_sub(1), false));
                    if len(table) >= len(cin) {
                        stray = Some((cin, len(table)));
                    }
                }
                Func::ANoiseG | Func::ANoiseP | Func::ATurbulence => uses.push((0, 3, false)),
                Func::ASetColor => uses.push((1, 3, true)),
                Func::ALookUpTable | Func::ASmoothLookUpTable => {
                    uses.push((2, len(3) * len(1), false));
                }
                Func::ASpline => {
                    let knots = len(1).checked_div(len(0)).unwrap_or(0);
                    if knots < 6 {
                        note = Some(format!(
                            "hfA_Spline gets {knots} knots of {} elements from `{}`: it needs at least 4, \
                             and at t = tmax fewer than 6 read before the array (NaN here)",
                            len(0),
                            o.array_name(arr(1).unwrap_or(ArrayRef::X)),
                        ));
                    }
                }
                Func::ARGBToHSV | Func::AHSVToRGB => uses.extend([(0, 3, false), (1, 3, true)]),
                _ => {}
            }
            for (k, n, write) in uses {
                let Some(a) = arr(k) else { continue };
                let have = o.array_len(a) as usize;
                if n > have {
                    let (verb, then) = if write {
                        ("writes", "the writes past its end are dropped (the original overwrites the arrays after it)")
                    } else {
                        ("reads", "the elements past its end read as NaN (the original reads the arrays after it)")
                    };
                    out.push(
                        Diagnostic::warning(
                            *span,
                            format!(
                                "`{}` {verb} {n} elements of `{}`, which has {have}",
                                f.name(),
                                o.array_name(a)
                            ),
                        )
                        .with_hint(then),
                    );
                }
            }
            if let Some((k, at)) = stray.and_then(|(k, at)| Some((arr(k)?, at))) {
                out.push(
                    Diagnostic::warning(
                        *span,
                        format!(
                            "`{}` stores 1.1 into `{}[{}]`, past the end of `{}`, which has {}",
                            f.name(),
                            o.array_name(k),
                            at + 1,
                            o.array_name(k),
                            o.array_len(k)
                        ),
                    )
                    .with_hint(
                        "the original always stores 1.1 at the table's length plus one, here \
                         overwriting the arrays after it; hypercast drops the store",
                    ),
                );
            }
            if let Some(n) = note {
                out.push(Diagnostic::warning(*span, n));
            }
        }
    }
    out
}
