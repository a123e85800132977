//! Metamorphosis: two programs merged into one whose function blends theirs by a time `t` in [0, 1],
//! F = (1 − t)·F_A + t·F_B (the paper's §3.3), with F_A alone at t = 0 and F_B alone at t = 1, so that
//! an infinite or NaN F_B can't spoil the t = 0 frame, and that frame is A's own, bit for bit.
//!
//! `t` is one more entry of the root's `a` array, after the entries both models read, so the blend is a
//! uniform: a frame of an animation sets it without compiling anything. Both models read the same
//! `a[1..n]`. Their objects keep their own ids apart (B's after A's), and B's names are prefixed, so the
//! IR's text form tells them apart.
//!
//! Attributes blend as the functions do. Where only one model assigns `s`, the other shows the
//! material's colour: the blend's weight of the colour that does exist is written to one more element of
//! `s` ([`Program::attribute_alpha`]), which the shading pass mixes with the material by.

use super::{
    ArrayRef, BinOp, CmpOp, Expr, ExprId, LocalArray, Object, ObjectId, Program, Scalar, Stmt,
    StmtKind,
};
use crate::span::Span;

/// The prefix of the morph target's object names in the merged program.
pub const TARGET_PREFIX: &str = "target.";

/// A merged program and where its blend parameter lives.
#[derive(Clone, Debug, PartialEq)]
pub struct Morph {
    pub program: Program,
    /// The 0-based entry of the root's `a` that holds `t`: the number of entries the two models read.
    pub t_slot: usize,
}

impl Morph {
    /// The `a` values of a frame at time `t`: the models' own values (missing ones 0, as unset
    /// uniforms are, extra ones dropped), then `t`.
    pub fn params(&self, params: &[f64], t: f64) -> Vec<f64> {
        params_at(params, self.t_slot, t)
    }
}

/// [`Morph::params`] for a morph whose time is entry `t_slot`.
pub fn params_at(params: &[f64], t_slot: usize, t: f64) -> Vec<f64> {
    let mut p: Vec<f64> = params.iter().copied().take(t_slot).collect();
    p.resize(t_slot, 0.0);
    p.push(t);
    p
}

/// `a` at `t = 0` and `b` at `t = 1`, blended between.
pub fn merge(a: &Program, b: &Program) -> Morph {
    let shift = a.objects.len() as u32;
    let mut objects = a.objects.clone();
    objects.extend(b.objects.iter().map(|o| {
        let mut o = o.clone();
        o.name = format!("{TARGET_PREFIX}{}", o.name);
        for e in &mut o.exprs {
            if let Expr::Object(id, _) = e {
                id.0 += shift;
            }
        }
        o
    }));
    let (ra, rb) = (a.root(), b.root());
    let (root_a, root_b) = (a.root, ObjectId(b.root.0 + shift));
    let t_slot = ra.a_dim.max(rb.a_dim) as usize;
    let colours = (a.root_assigns_s(), b.root_assigns_s());
    let s_len = |o: &Object, has: bool| if has { o.s_dim } else { 0 };
    let (sa_len, sb_len) = (s_len(ra, colours.0), s_len(rb, colours.1));
    // With colours on one side only, the element after them holds that side's weight.
    let alpha = (colours.0 != colours.1).then(|| sa_len.max(sb_len));
    let mut m = Builder {
        o: Object {
            name: "morph".into(),
            span: ra.span,
            x_dim: ra.x_dim.max(rb.x_dim),
            a_dim: t_slot as u32 + 1,
            s_dim: ra.s_dim.max(rb.s_dim).max(alpha.map_or(0, |k| k + 1)),
            arrays: vec![
                LocalArray {
                    name: "s_source".into(),
                    len: ra.s_dim,
                    span: Span::default(),
                },
                LocalArray {
                    name: "s_target".into(),
                    len: rb.s_dim,
                    span: Span::default(),
                },
            ],
            scalars: ["f_source", "f_target", "f"]
                .into_iter()
                .map(|n| Scalar {
                    name: n.into(),
                    span: Span::default(),
                })
                .collect(),
            exprs: Vec::new(),
            expr_spans: Vec::new(),
            body: Vec::new(),
            result: ExprId(0),
            tables: Vec::new(),
        },
    };
    let (sa, sb) = (ArrayRef::Local(0), ArrayRef::Local(1));
    let (fa, fb, f) = (0, 1, 2);
    let t_index = m.num(t_slot as f64 + 1.0);
    let t = m.push(Expr::Elem(ArrayRef::A, t_index));
    let zero = m.num(0.0);
    let one = m.num(1.0);
    // The ends evaluate one model straight into `s`, exactly as it renders alone.
    let call_a = m.push(Expr::Object(
        root_a,
        [ArrayRef::X, ArrayRef::A, ArrayRef::S],
    ));
    let call_b = m.push(Expr::Object(
        root_b,
        [ArrayRef::X, ArrayRef::A, ArrayRef::S],
    ));
    let mut at_b = vec![m.stmt(StmtKind::Assign(f, call_b))];
    if let Some(k) = alpha {
        // Past a model's own `s`, the element keeps the 0 it starts an evaluation with.
        let w = if colours.1 { one } else { zero };
        at_b.push(m.set_s(k, w));
    }
    let a_apart = m.push(Expr::Object(root_a, [ArrayRef::X, ArrayRef::A, sa]));
    let b_apart = m.push(Expr::Object(root_b, [ArrayRef::X, ArrayRef::A, sb]));
    let one_minus_t = m.push(Expr::Binary(BinOp::Sub, one, t));
    // Each model's `s` starts at 0, as it does when the model renders alone.
    let mut between = vec![
        m.stmt(StmtKind::SetArray(sa, vec![0.0; ra.s_dim as usize])),
        m.stmt(StmtKind::SetArray(sb, vec![0.0; rb.s_dim as usize])),
        m.stmt(StmtKind::Assign(fa, a_apart)),
        m.stmt(StmtKind::Assign(fb, b_apart)),
    ];
    let (va, vb) = (m.push(Expr::Scalar(fa)), m.push(Expr::Scalar(fb)));
    let blend = m.mix(one_minus_t, va, t, vb);
    between.push(m.stmt(StmtKind::Assign(f, blend)));
    for k in 0..sa_len.max(sb_len) {
        let i = m.num(f64::from(k) + 1.0);
        let (ea, eb) = (m.push(Expr::Elem(sa, i)), m.push(Expr::Elem(sb, i)));
        // One side's colours alone are unweighted where the other has none at all, since then the
        // weight goes to the alpha element; past the end of the other's `s`, they are weighted.
        let v = if k < sa_len && k < sb_len {
            m.mix(one_minus_t, ea, t, eb)
        } else if k < sa_len {
            match alpha {
                Some(_) => ea,
                None => m.push(Expr::Binary(BinOp::Mul, one_minus_t, ea)),
            }
        } else {
            match alpha {
                Some(_) => eb,
                None => m.push(Expr::Binary(BinOp::Mul, t, eb)),
            }
        };
        between.push(m.set_s(k, v));
    }
    if let Some(k) = alpha {
        let w = if colours.0 { one_minus_t } else { t };
        between.push(m.set_s(k, w));
    }
    let t_le_0 = m.push(Expr::Compare(CmpOp::Le, t, zero));
    let t_ge_1 = m.push(Expr::Compare(CmpOp::Ge, t, one));
    let inner = m.stmt(StmtKind::If(t_ge_1, at_b, between));
    let at_a = m.stmt(StmtKind::Assign(f, call_a));
    let top = m.stmt(StmtKind::If(t_le_0, vec![at_a], vec![inner]));
    m.o.body.push(top);
    m.o.result = m.push(Expr::Scalar(f));
    let root = ObjectId(objects.len() as u32);
    objects.push(m.o);
    Morph {
        program: Program {
            objects,
            root,
            attribute_alpha: alpha,
        },
        t_slot,
    }
}

struct Builder {
    o: Object,
}

impl Builder {
    fn push(&mut self, e: Expr) -> ExprId {
        self.o.exprs.push(e);
        self.o.expr_spans.push(self.o.span);
        ExprId(self.o.exprs.len() as u32 - 1)
    }

    fn num(&mut self, v: f64) -> ExprId {
        self.push(Expr::Const(v))
    }

    fn stmt(&self, kind: StmtKind) -> Stmt {
        Stmt {
            kind,
            span: self.o.span,
        }
    }

    /// `wa * a + wb * b`.
    fn mix(&mut self, wa: ExprId, a: ExprId, wb: ExprId, b: ExprId) -> ExprId {
        let l = self.push(Expr::Binary(BinOp::Mul, wa, a));
        let r = self.push(Expr::Binary(BinOp::Mul, wb, b));
        self.push(Expr::Binary(BinOp::Add, l, r))
    }

    /// `s[k + 1] = v`.
    fn set_s(&mut self, k: u32, v: ExprId) -> Stmt {
        let i = self.num(f64::from(k) + 1.0);
        self.stmt(StmtKind::SetElem(ArrayRef::S, i, v))
    }
}
