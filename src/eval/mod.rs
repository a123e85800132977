//! CPU evaluation in f64: an [`ir::Program`] in, F at points out.
//!
//! [`Tape::new`] compiles the IR once into flat register code: one code block per object, every value in a
//! numbered slot of one memory array, jumps for `if` and `while`. Evaluating a point is then a loop over
//! small `Copy` instructions, with no tree walking and no hashing. Because an object can only call objects
//! defined before it, no object is ever active twice at once, so each object's frame has a fixed place in
//! memory and calls need no stack.
//!
//! An [`Evaluator`] holds the memory; make one per thread from a shared [`Tape`].
//!
//! This is the reference every other backend is checked against. It follows the original interpreter to
//! the bit, except for the deviations listed in the project docs (IEEE results instead of silent run-time
//! errors, `sign`, NaN for out-of-range indices, a cap on `while` iterations).

pub mod bounds;
pub mod cull;
mod dispatch;
pub mod interval;
mod lanes;
pub mod library;
pub mod math;

use crate::builtins::Func;
use crate::ir::{self, Arg, ArrayRef, Expr, ExprId, Program, StmtKind};
use crate::ir::{hf_round, BinOp, CmpOp};

/// Settings of the evaluator.
#[derive(Clone, Copy, Debug)]
pub struct EvalOptions {
    /// Iterations one `while` loop may run in one evaluation before the evaluation is abandoned with NaN.
    /// The original has no limit (an endless loop hangs it); the GPU has the same cap.
    pub loop_cap: u32,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions { loop_cap: 100_000 }
    }
}

/// How the last evaluation ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Ok,
    /// A `while` loop hit [`EvalOptions::loop_cap`]; the value is NaN.
    LoopCap,
}

type Slot = u32;

/// Where a library call's argument is: the library's own [`crate::library::num::Slot`].
use crate::library::num::Slot as LibArg;

#[derive(Clone, Copy, Debug)]
enum Op {
    Copy {
        dst: Slot,
        src: Slot,
    },
    Neg {
        dst: Slot,
        a: Slot,
    },
    Add {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Sub {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Mul {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Div {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Pow {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Union {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Inter {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Diff {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Math1 {
        f: Func,
        dst: Slot,
        a: Slot,
    },
    Math2 {
        f: Func,
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Cmp {
        op: CmpOp,
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    And {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Or {
        dst: Slot,
        a: Slot,
        b: Slot,
    },
    Not {
        dst: Slot,
        a: Slot,
    },
    /// `dst = array[round(idx)]`, NaN when out of range.
    Load {
        dst: Slot,
        base: Slot,
        len: u32,
        idx: Slot,
    },
    /// `array[round(idx)] = src`, dropped when out of range.
    Store {
        base: Slot,
        len: u32,
        idx: Slot,
        src: Slot,
    },
    /// Copies `len` constants from the pool into an array.
    Fill {
        base: Slot,
        len: u32,
        pool: u32,
    },
    Zero {
        dst: Slot,
    },
    Jump {
        to: u32,
    },
    JumpIfFalse {
        cond: Slot,
        to: u32,
    },
    /// Counts one loop iteration; past the cap the evaluation ends with [`Status::LoopCap`].
    LoopGuard {
        counter: Slot,
    },
    Lib {
        f: Func,
        dst: Slot,
        args: u32,
        n: u32,
    },
    Call {
        callee: u32,
        dst: Slot,
        args: [Slot; 3],
    },
}

impl Op {
    /// The slot an instruction writes its value to, if it has one.
    fn dst_mut(&mut self) -> Option<&mut Slot> {
        match self {
            Op::Copy { dst, .. }
            | Op::Neg { dst, .. }
            | Op::Add { dst, .. }
            | Op::Sub { dst, .. }
            | Op::Mul { dst, .. }
            | Op::Div { dst, .. }
            | Op::Pow { dst, .. }
            | Op::Union { dst, .. }
            | Op::Inter { dst, .. }
            | Op::Diff { dst, .. }
            | Op::Math1 { dst, .. }
            | Op::Math2 { dst, .. }
            | Op::Cmp { dst, .. }
            | Op::And { dst, .. }
            | Op::Or { dst, .. }
            | Op::Not { dst, .. }
            | Op::Load { dst, .. }
            | Op::Zero { dst }
            | Op::Lib { dst, .. }
            | Op::Call { dst, .. } => Some(dst),
            Op::Store { .. }
            | Op::Fill { .. }
            | Op::Jump { .. }
            | Op::JumpIfFalse { .. }
            | Op::LoopGuard { .. } => None,
        }
    }
}

#[derive(Clone, Debug)]
struct Code {
    ops: Vec<Op>,
    /// Where the frame's x, a, s arrays start (x at `base`, a after it, s after a).
    base: Slot,
    x_dim: u32,
    a_dim: u32,
    s_dim: u32,
    /// The slots reset to NaN on entry: local arrays and scalars.
    locals: std::ops::Range<usize>,
    /// The object's scalar variables, in the IR's order.
    scalars: std::ops::Range<usize>,
    result: Slot,
}

/// A compiled program, shareable between threads.
#[derive(Clone, Debug)]
pub struct Tape {
    codes: Vec<Code>,
    root: usize,
    /// The memory at rest: constants in place, everything else NaN.
    init: Vec<f64>,
    pool: Vec<f64>,
    lib_args: Vec<LibArg>,
    loop_cap: u32,
    /// Whether the root assigns its attributes ([`crate::ir::Program::root_assigns_s`]).
    attributes: bool,
    /// The element of the root's `s` that weighs its colours ([`Program::attribute_alpha`]).
    attribute_alpha: Option<u32>,
}

struct Builder {
    init: Vec<f64>,
    pool: Vec<f64>,
    lib_args: Vec<LibArg>,
    /// The code index of each IR object (only objects the root can reach are compiled).
    code_of: Vec<Option<u32>>,
    codes: Vec<Code>,
}

struct FrameMap {
    x: Slot,
    a: Slot,
    s: Slot,
    arrays: Vec<Slot>,
    scalars: Slot,
    tables: Vec<TableMap>,
}

/// A folded run's table in memory, column after column so that a column reads like an array indexed by
/// the row (1-based in `row`, as `Load` expects).
struct TableMap {
    base: Slot,
    rows: u32,
    row: Slot,
}

impl FrameMap {
    fn array(&self, a: ArrayRef) -> Slot {
        match a {
            ArrayRef::X => self.x,
            ArrayRef::A => self.a,
            ArrayRef::S => self.s,
            ArrayRef::Local(i) => self.arrays[i as usize],
        }
    }
}

impl Tape {
    pub fn new(program: &Program, options: &EvalOptions) -> Tape {
        let mut b = Builder {
            init: Vec::new(),
            pool: Vec::new(),
            lib_args: Vec::new(),
            code_of: vec![None; program.objects.len()],
            codes: Vec::new(),
        };
        // Callees come first in `reachable`, so every call finds its callee compiled.
        for o in program.reachable() {
            let code = b.object(&program.objects[o.0 as usize]);
            b.code_of[o.0 as usize] = Some(b.codes.len() as u32);
            b.codes.push(code);
        }
        let root = b.code_of[program.root.0 as usize].unwrap_or(0) as usize;
        Tape {
            codes: b.codes,
            root,
            init: b.init,
            pool: b.pool,
            lib_args: b.lib_args,
            loop_cap: options.loop_cap,
            attributes: program.root_assigns_s(),
            attribute_alpha: program.attribute_alpha,
        }
    }

    /// Whether the rendered object assigns its `s` array, whose `s[1..3]` then colour its surface.
    pub fn has_attributes(&self) -> bool {
        self.attributes
    }

    /// The element of the rendered object's `s` that weighs its colours against the material's
    /// (a morph's, [`crate::ir::morph`]); `None`: weight 1.
    pub fn attribute_alpha(&self) -> Option<usize> {
        self.attribute_alpha.map(|k| k as usize)
    }

    /// The rendered object's x dimension.
    pub fn x_dim(&self) -> usize {
        self.codes[self.root].x_dim as usize
    }

    pub fn a_dim(&self) -> usize {
        self.codes[self.root].a_dim as usize
    }

    /// Instructions in all code blocks, a measure of evaluation cost.
    pub fn len(&self) -> usize {
        self.codes.iter().map(|c| c.ops.len()).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Builder {
    fn alloc(&mut self, n: u32) -> Slot {
        let s = self.init.len() as Slot;
        self.init.resize(self.init.len() + n as usize, f64::NAN);
        s
    }

    fn constant(&mut self, v: f64) -> Slot {
        let s = self.alloc(1);
        self.init[s as usize] = v;
        s
    }

    fn object(&mut self, o: &ir::Object) -> Code {
        let x = self.alloc(o.x_dim);
        let a = self.alloc(o.a_dim);
        let s = self.alloc(o.s_dim);
        let locals_start = self.init.len();
        let arrays = o.arrays.iter().map(|arr| self.alloc(arr.len)).collect();
        let scalars = self.alloc(o.scalars.len() as u32);
        let locals = locals_start..self.init.len();
        let tables = o
            .tables
            .iter()
            .map(|t| {
                let rows = t.rows();
                let base = self.alloc(rows * t.cols);
                for c in 0..t.cols {
                    for r in 0..rows {
                        self.init[(base + c * rows + r) as usize] = t.get(r, c);
                    }
                }
                TableMap {
                    base,
                    rows,
                    row: self.alloc(1),
                }
            })
            .collect();
        let frame = FrameMap {
            x,
            a,
            s,
            arrays,
            scalars,
            tables,
        };
        let mut ops = Vec::new();
        let mut f = FnBuilder {
            b: self,
            o,
            frame: &frame,
            ops: &mut ops,
        };
        f.stmts(&o.body);
        let result = f.expr(o.result);
        Code {
            ops,
            base: x,
            x_dim: o.x_dim,
            a_dim: o.a_dim,
            s_dim: o.s_dim,
            locals,
            scalars: scalars as usize..scalars as usize + o.scalars.len(),
            result,
        }
    }
}

struct FnBuilder<'a> {
    b: &'a mut Builder,
    o: &'a ir::Object,
    frame: &'a FrameMap,
    ops: &'a mut Vec<Op>,
}

impl FnBuilder<'_> {
    fn here(&self) -> u32 {
        self.ops.len() as u32
    }

    fn patch(&mut self, at: u32, target: u32) {
        match &mut self.ops[at as usize] {
            Op::Jump { to } | Op::JumpIfFalse { to, .. } => *to = target,
            _ => unreachable!("only jumps are patched"),
        }
    }

    fn stmts(&mut self, stmts: &[ir::Stmt]) {
        for s in stmts {
            match &s.kind {
                StmtKind::Assign(v, e) => {
                    let dst = self.frame.scalars + v;
                    let src = self.expr(*e);
                    // Machine-generated models are long chains of `t = expr;`: write the value straight
                    // into the variable instead of through a temporary. Only an expression that emitted an
                    // instruction has a fresh temporary as its value.
                    let emitted = !matches!(self.o.expr(*e), Expr::Const(_) | Expr::Scalar(_));
                    match self.ops.last_mut().and_then(Op::dst_mut) {
                        Some(d) if emitted && *d == src => *d = dst,
                        _ => self.ops.push(Op::Copy { dst, src }),
                    }
                }
                StmtKind::SetElem(arr, i, e) => {
                    // The index first, then the value, as the original does.
                    let idx = self.expr(*i);
                    let src = self.expr(*e);
                    self.ops.push(Op::Store {
                        base: self.frame.array(*arr),
                        len: self.o.array_len(*arr),
                        idx,
                        src,
                    });
                }
                StmtKind::SetArray(arr, vals) => {
                    let pool = self.b.pool.len() as u32;
                    self.b.pool.extend_from_slice(vals);
                    self.ops.push(Op::Fill {
                        base: self.frame.array(*arr),
                        len: vals.len() as u32,
                        pool,
                    });
                }
                StmtKind::If(c, t, e) => {
                    let cond = self.expr(*c);
                    let jf = self.here();
                    self.ops.push(Op::JumpIfFalse { cond, to: 0 });
                    self.stmts(t);
                    if e.is_empty() {
                        let end = self.here();
                        self.patch(jf, end);
                    } else {
                        let jend = self.here();
                        self.ops.push(Op::Jump { to: 0 });
                        let else_start = self.here();
                        self.patch(jf, else_start);
                        self.stmts(e);
                        let end = self.here();
                        self.patch(jend, end);
                    }
                }
                StmtKind::While(c, body) => {
                    let counter = self.b.alloc(1);
                    self.ops.push(Op::Zero { dst: counter });
                    let head = self.here();
                    let cond = self.expr(*c);
                    let jf = self.here();
                    self.ops.push(Op::JumpIfFalse { cond, to: 0 });
                    self.ops.push(Op::LoopGuard { counter });
                    self.stmts(body);
                    self.ops.push(Op::Jump { to: head });
                    let end = self.here();
                    self.patch(jf, end);
                }
                StmtKind::Fold(t, body) => {
                    // row = 1, 2, ... rows: a loop with a known count, never capped.
                    let table = &self.frame.tables[*t as usize];
                    let (row, rows) = (table.row, table.rows);
                    let one = self.b.constant(1.0);
                    let last = self.b.constant(f64::from(rows));
                    self.ops.push(Op::Zero { dst: row });
                    let head = self.here();
                    self.ops.push(Op::Add {
                        dst: row,
                        a: row,
                        b: one,
                    });
                    let cond = self.temp();
                    self.ops.push(Op::Cmp {
                        op: CmpOp::Le,
                        dst: cond,
                        a: row,
                        b: last,
                    });
                    let jf = self.here();
                    self.ops.push(Op::JumpIfFalse { cond, to: 0 });
                    self.stmts(body);
                    self.ops.push(Op::Jump { to: head });
                    let end = self.here();
                    self.patch(jf, end);
                }
            }
        }
    }

    fn temp(&mut self) -> Slot {
        self.b.alloc(1)
    }

    /// Emits code for an expression and returns the slot holding its value. Operands are evaluated right
    /// to left, as in the original, and without recursion ([`ir::Object::eval_order`]).
    fn expr(&mut self, root: ExprId) -> Slot {
        let mut done: Vec<Slot> = Vec::new();
        for id in self.o.eval_order(root, |_| false) {
            let mut pop = || done.pop().expect("operands come first");
            let slot = match self.o.expr(id) {
                Expr::Const(v) => self.b.constant(*v),
                Expr::Scalar(v) => self.frame.scalars + v,
                Expr::Table(t, c) => {
                    let table = &self.frame.tables[*t as usize];
                    let (base, len, idx) = (table.base + c * table.rows, table.rows, table.row);
                    let dst = self.temp();
                    self.ops.push(Op::Load {
                        dst,
                        base,
                        len,
                        idx,
                    });
                    dst
                }
                Expr::Elem(arr, _) => {
                    let idx = pop();
                    let dst = self.temp();
                    self.ops.push(Op::Load {
                        dst,
                        base: self.frame.array(*arr),
                        len: self.o.array_len(*arr),
                        idx,
                    });
                    dst
                }
                Expr::Neg(_) => {
                    let a = pop();
                    let dst = self.temp();
                    self.ops.push(Op::Neg { dst, a });
                    dst
                }
                Expr::Binary(op, ..) => {
                    let (a, b) = (pop(), pop());
                    let dst = self.temp();
                    self.ops.push(match op {
                        BinOp::Add => Op::Add { dst, a, b },
                        BinOp::Sub => Op::Sub { dst, a, b },
                        BinOp::Mul => Op::Mul { dst, a, b },
                        BinOp::Div => Op::Div { dst, a, b },
                        BinOp::Pow => Op::Pow { dst, a, b },
                        BinOp::Union => Op::Union { dst, a, b },
                        BinOp::Inter | BinOp::Cart => Op::Inter { dst, a, b },
                        BinOp::Diff => Op::Diff { dst, a, b },
                    });
                    dst
                }
                Expr::Compare(op, ..) => {
                    let (a, b) = (pop(), pop());
                    let dst = self.temp();
                    self.ops.push(Op::Cmp { op: *op, dst, a, b });
                    dst
                }
                Expr::And(..) | Expr::Or(..) => {
                    let is_and = matches!(self.o.expr(id), Expr::And(..));
                    let (a, b) = (pop(), pop());
                    let dst = self.temp();
                    self.ops.push(if is_and {
                        Op::And { dst, a, b }
                    } else {
                        Op::Or { dst, a, b }
                    });
                    dst
                }
                Expr::Not(_) => {
                    let a = pop();
                    let dst = self.temp();
                    self.ops.push(Op::Not { dst, a });
                    dst
                }
                Expr::Call(f, args) => {
                    let reals = args.iter().filter(|a| matches!(a, Arg::Real(_))).count();
                    // Popped in argument order: the first argument was evaluated last.
                    let vals: Vec<Slot> = (0..reals).map(|_| pop()).collect();
                    self.call(*f, args, &vals)
                }
                Expr::Object(callee, arrays) => {
                    let callee =
                        self.b.code_of[callee.0 as usize].expect("callees are compiled first");
                    let dst = self.temp();
                    let args = arrays.map(|a| self.frame.array(a));
                    self.ops.push(Op::Call { callee, dst, args });
                    dst
                }
            };
            done.push(slot);
        }
        done.pop().expect("the root comes last")
    }

    /// A call whose real arguments, in `reals` in argument order, are evaluated already.
    fn call(&mut self, f: Func, args: &[Arg], reals: &[Slot]) -> Slot {
        let mut reals = reals.iter();
        let slots: Vec<Slot> = args
            .iter()
            .map(|a| match a {
                Arg::Real(_) => *reals.next().expect("one slot per real argument"),
                _ => 0,
            })
            .collect();
        let dst = self.temp();
        if f.info().group == crate::builtins::Group::Math {
            self.ops.push(match slots.as_slice() {
                [a] => Op::Math1 { f, dst, a: *a },
                [a, b] => Op::Math2 {
                    f,
                    dst,
                    a: *a,
                    b: *b,
                },
                _ => unreachable!("math built-ins take one or two arguments"),
            });
            return dst;
        }
        let start = self.b.lib_args.len() as u32;
        for (i, a) in args.iter().enumerate() {
            let arg = match a {
                Arg::Real(_) => LibArg::Real(slots[i]),
                Arg::Array(arr) => LibArg::Array {
                    base: self.frame.array(*arr),
                    len: self.o.array_len(*arr),
                },
                // No geometric function takes a string; should one arrive, it reads as NaN.
                Arg::Str(_) => LibArg::Real(self.b.constant(f64::NAN)),
            };
            self.b.lib_args.push(arg);
        }
        self.ops.push(Op::Lib {
            f,
            dst,
            args: start,
            n: args.len() as u32,
        });
        dst
    }
}

/// Evaluates a [`Tape`] at points. Cheap to create; one per thread.
#[derive(Debug)]
pub struct Evaluator<'t> {
    tape: &'t Tape,
    mem: Vec<f64>,
    params: Vec<f64>,
    status: Status,
    /// Batch memory, made on the first batch of a straight-line root.
    lanes: Option<lanes::Lanes>,
}

/// Unwinds an evaluation that hit the loop cap.
struct LoopCapHit;

impl<'t> Evaluator<'t> {
    pub fn new(tape: &'t Tape) -> Evaluator<'t> {
        Evaluator {
            tape,
            mem: tape.init.clone(),
            params: vec![0.0; tape.a_dim()],
            status: Status::Ok,
            lanes: None,
        }
    }

    /// Sets the root object's `a` array; missing entries are 0 (hfp's `-a`), extra ones are ignored.
    pub fn set_params(&mut self, a: &[f64]) {
        for (i, p) in self.params.iter_mut().enumerate() {
            *p = a.get(i).copied().unwrap_or(0.0);
        }
    }

    pub fn status(&self) -> Status {
        self.status
    }

    /// F at one point. Coordinates past the model's x dimension are ignored, missing ones are 0.
    pub fn eval(&mut self, point: &[f64]) -> f64 {
        let code = &self.tape.codes[self.tape.root];
        let base = code.base as usize;
        let (xd, ad, sd) = (
            code.x_dim as usize,
            code.a_dim as usize,
            code.s_dim as usize,
        );
        for i in 0..xd {
            self.mem[base + i] = point.get(i).copied().unwrap_or(0.0);
        }
        self.mem[base + xd..base + xd + ad].copy_from_slice(&self.params);
        self.mem[base + xd + ad..base + xd + ad + sd].fill(0.0);
        match run(self.tape, &mut self.mem, self.tape.root) {
            Ok(v) => {
                self.status = Status::Ok;
                v
            }
            Err(LoopCapHit) => {
                self.status = Status::LoopCap;
                f64::NAN
            }
        }
    }

    /// F at many 3-D points, bit-identical with [`Evaluator::eval`] at each. Straight-line models (no
    /// `if`, `while` or object call) run several points per instruction.
    pub fn eval_batch(&mut self, points: &[[f64; 3]], out: &mut [f64]) {
        let n = points.len().min(out.len());
        if !lanes::is_straight(&self.tape.codes[self.tape.root]) {
            for (p, o) in points[..n].iter().zip(out[..n].iter_mut()) {
                *o = self.eval(p);
            }
            return;
        }
        let tape = self.tape;
        let lanes = self.lanes.get_or_insert_with(|| lanes::Lanes::new(tape));
        for (p, o) in points[..n]
            .chunks(lanes::LANES)
            .zip(out[..n].chunks_mut(lanes::LANES))
        {
            lanes.run(tape, &mut self.mem, &self.params, p, o);
        }
        self.status = Status::Ok;
    }

    /// The root object's scalar variables after the last [`Evaluator::eval`], in the order of its IR's
    /// `scalars` (NaN for one the evaluation did not assign). For the IDE's look at a model's values.
    pub fn scalars(&self) -> &[f64] {
        &self.mem[self.tape.codes[self.tape.root].scalars.clone()]
    }

    /// The root's `s` array after the last evaluation (HyperFun attributes).
    pub fn attributes(&self) -> &[f64] {
        let code = &self.tape.codes[self.tape.root];
        let s = code.base as usize + (code.x_dim + code.a_dim) as usize;
        &self.mem[s..s + code.s_dim as usize]
    }
}

/// Runs one object's code in `m`, whose x, a and s the caller has filled.
fn run(tape: &Tape, m: &mut [f64], code_index: usize) -> Result<f64, LoopCapHit> {
    let code = &tape.codes[code_index];
    m[code.locals.clone()].fill(f64::NAN);
    let ops = &code.ops;
    let mut pc = 0usize;
    while let Some(op) = ops.get(pc) {
        pc += 1;
        match *op {
            Op::Copy { dst, src } => m[dst as usize] = m[src as usize],
            Op::Neg { dst, a } => m[dst as usize] = -m[a as usize],
            Op::Add { dst, a, b } => m[dst as usize] = m[a as usize] + m[b as usize],
            Op::Sub { dst, a, b } => m[dst as usize] = m[a as usize] - m[b as usize],
            Op::Mul { dst, a, b } => m[dst as usize] = m[a as usize] * m[b as usize],
            Op::Div { dst, a, b } => m[dst as usize] = m[a as usize] / m[b as usize],
            Op::Pow { dst, a, b } => m[dst as usize] = math::pow(m[a as usize], m[b as usize]),
            Op::Union { dst, a, b } => m[dst as usize] = math::union(m[a as usize], m[b as usize]),
            Op::Inter { dst, a, b } => {
                m[dst as usize] = math::intersection(m[a as usize], m[b as usize])
            }
            Op::Diff { dst, a, b } => {
                m[dst as usize] = math::subtraction(m[a as usize], m[b as usize])
            }
            Op::Math1 { f, dst, a } => m[dst as usize] = math::call1(f, m[a as usize]),
            Op::Math2 { f, dst, a, b } => {
                m[dst as usize] = math::call2(f, m[a as usize], m[b as usize])
            }
            Op::Cmp { op, dst, a, b } => {
                let (a, b) = (m[a as usize], m[b as usize]);
                m[dst as usize] = math::bool_value(match op {
                    CmpOp::Lt => a < b,
                    CmpOp::Gt => a > b,
                    CmpOp::Le => a <= b,
                    CmpOp::Ge => a >= b,
                    CmpOp::Eq => (a - b).abs() < ir::EPS,
                    CmpOp::Ne => (a - b).abs() >= ir::EPS,
                });
            }
            Op::And { dst, a, b } => m[dst as usize] = math::and(m[a as usize], m[b as usize]),
            Op::Or { dst, a, b } => m[dst as usize] = math::or(m[a as usize], m[b as usize]),
            Op::Not { dst, a } => m[dst as usize] = math::not(m[a as usize]),
            Op::Load {
                dst,
                base,
                len,
                idx,
            } => {
                m[dst as usize] = match index(m[idx as usize], len) {
                    Some(i) => m[base as usize + i],
                    None => f64::NAN,
                }
            }
            Op::Store {
                base,
                len,
                idx,
                src,
            } => {
                if let Some(i) = index(m[idx as usize], len) {
                    m[base as usize + i] = m[src as usize];
                }
            }
            Op::Fill { base, len, pool } => {
                let (base, len, pool) = (base as usize, len as usize, pool as usize);
                m[base..base + len].copy_from_slice(&tape.pool[pool..pool + len]);
            }
            Op::Zero { dst } => m[dst as usize] = 0.0,
            Op::Jump { to } => pc = to as usize,
            Op::JumpIfFalse { cond, to } => {
                if !math::truth(m[cond as usize]) {
                    pc = to as usize;
                }
            }
            Op::LoopGuard { counter } => {
                m[counter as usize] += 1.0;
                if m[counter as usize] > f64::from(tape.loop_cap) {
                    return Err(LoopCapHit);
                }
            }
            Op::Lib { f, dst, args, n } => {
                let args = &tape.lib_args[args as usize..(args + n) as usize];
                m[dst as usize] = dispatch::call_library(f, m, args);
            }
            Op::Call { callee, dst, args } => {
                let c = &tape.codes[callee as usize];
                let cb = c.base as usize;
                let (xd, ad, sd) = (c.x_dim as usize, c.a_dim as usize, c.s_dim as usize);
                m.copy_within(args[0] as usize..args[0] as usize + xd, cb);
                m.copy_within(args[1] as usize..args[1] as usize + ad, cb + xd);
                m.copy_within(args[2] as usize..args[2] as usize + sd, cb + xd + ad);
                let v = run(tape, m, callee as usize)?;
                // Only `s` is copied back out (LANGUAGE.md §3).
                m.copy_within(cb + xd + ad..cb + xd + ad + sd, args[2] as usize);
                m[dst as usize] = v;
            }
        }
    }
    Ok(m[code.result as usize])
}

/// A 1-based HyperFun index, rounded as the original rounds it, as a 0-based offset if it is in range.
#[inline]
fn index(v: f64, len: u32) -> Option<usize> {
    let i = hf_round(v);
    if i >= 1.0 && i <= f64::from(len) {
        Some(i as usize - 1)
    } else {
        None
    }
}
