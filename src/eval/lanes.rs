//! Batch evaluation of straight-line code, [`LANES`] points at a time.
//!
//! Most real models are long chains of arithmetic with no `if`, `while` or object call (machine-generated
//! ones always are). For those, each instruction is decoded once per batch of points instead of once per
//! point, and its inner loop over the lanes is plain array arithmetic the compiler vectorises. Memory is
//! laid out slot-major: lane `l` of slot `s` is at `s * LANES + l`.
//!
//! Results are bit-identical with [`Evaluator::eval`](super::Evaluator::eval): the same operations in the
//! same order, only interleaved across points.

use super::{dispatch, index, math, Code, LibArg, Op, Slot, Tape};

pub(super) const LANES: usize = 16;

type Row = [f64; LANES];

/// Whether a code block can run in lanes: no jumps (lanes would diverge) and no calls.
pub(super) fn is_straight(code: &Code) -> bool {
    code.ops.iter().all(|op| {
        !matches!(
            op,
            Op::Jump { .. }
                | Op::JumpIfFalse { .. }
                | Op::LoopGuard { .. }
                | Op::Call { .. }
                | Op::Zero { .. }
        )
    })
}

#[inline(always)]
fn row(m: &[f64], s: Slot) -> Row {
    let s = s as usize * LANES;
    let mut r = [0.0; LANES];
    r.copy_from_slice(&m[s..s + LANES]);
    r
}

#[inline(always)]
fn put(m: &mut [f64], s: Slot, r: Row) {
    let s = s as usize * LANES;
    m[s..s + LANES].copy_from_slice(&r);
}

#[inline(always)]
fn un(m: &mut [f64], dst: Slot, a: Slot, f: impl Fn(f64) -> f64) {
    put(m, dst, row(m, a).map(f));
}

#[inline(always)]
fn bin(m: &mut [f64], dst: Slot, a: Slot, b: Slot, f: impl Fn(f64, f64) -> f64) {
    let (a, b) = (row(m, a), row(m, b));
    let mut o = [0.0; LANES];
    for l in 0..LANES {
        o[l] = f(a[l], b[l]);
    }
    put(m, dst, o);
}

/// Slot-major memory for one straight-line code block.
#[derive(Debug)]
pub(super) struct Lanes {
    mem: Vec<f64>,
}

impl Lanes {
    pub(super) fn new(tape: &Tape) -> Lanes {
        let mut mem = Vec::with_capacity(tape.init.len() * LANES);
        for &v in &tape.init {
            mem.extend_from_slice(&[v; LANES]);
        }
        Lanes { mem }
    }

    /// Evaluates up to [`LANES`] points of the root (which must be straight-line code). `scratch` is scalar
    /// memory laid out like the tape's, used for library calls.
    pub(super) fn run(
        &mut self,
        tape: &Tape,
        scratch: &mut [f64],
        params: &[f64],
        points: &[[f64; 3]],
        out: &mut [f64],
    ) {
        let code = &tape.codes[tape.root];
        let m = &mut self.mem[..];
        let base = code.base;
        for i in 0..code.x_dim {
            let mut r = [0.0; LANES];
            for (l, v) in r.iter_mut().enumerate() {
                // Unused lanes repeat the last point; their values are dropped.
                let p = points[l.min(points.len() - 1)];
                *v = p.get(i as usize).copied().unwrap_or(0.0);
            }
            put(m, base + i, r);
        }
        for (i, &p) in params.iter().enumerate() {
            put(m, base + code.x_dim + i as u32, [p; LANES]);
        }
        for i in 0..code.s_dim {
            put(m, base + code.x_dim + code.a_dim + i, [0.0; LANES]);
        }
        m[code.locals.start * LANES..code.locals.end * LANES].fill(f64::NAN);
        for op in &code.ops {
            match *op {
                Op::Copy { dst, src } => put(m, dst, row(m, src)),
                Op::Neg { dst, a } => un(m, dst, a, |a| -a),
                Op::Add { dst, a, b } => bin(m, dst, a, b, |a, b| a + b),
                Op::Sub { dst, a, b } => bin(m, dst, a, b, |a, b| a - b),
                Op::Mul { dst, a, b } => bin(m, dst, a, b, |a, b| a * b),
                Op::Div { dst, a, b } => bin(m, dst, a, b, |a, b| a / b),
                Op::Pow { dst, a, b } => bin(m, dst, a, b, math::pow),
                Op::Union { dst, a, b } => bin(m, dst, a, b, math::union),
                Op::Inter { dst, a, b } => bin(m, dst, a, b, math::intersection),
                Op::Diff { dst, a, b } => bin(m, dst, a, b, math::subtraction),
                Op::Math1 { f, dst, a } => un(m, dst, a, |a| math::call1(f, a)),
                Op::Math2 { f, dst, a, b } => bin(m, dst, a, b, |a, b| math::call2(f, a, b)),
                Op::Cmp { op, dst, a, b } => bin(m, dst, a, b, |a, b| math::compare(op, a, b)),
                Op::And { dst, a, b } => bin(m, dst, a, b, math::and),
                Op::Or { dst, a, b } => bin(m, dst, a, b, math::or),
                Op::Not { dst, a } => un(m, dst, a, math::not),
                Op::Load {
                    dst,
                    base,
                    len,
                    idx,
                } => {
                    let ix = row(m, idx);
                    let mut o = [f64::NAN; LANES];
                    for l in 0..LANES {
                        if let Some(i) = index(ix[l], len) {
                            o[l] = m[(base as usize + i) * LANES + l];
                        }
                    }
                    put(m, dst, o);
                }
                Op::Store {
                    base,
                    len,
                    idx,
                    src,
                } => {
                    let (ix, v) = (row(m, idx), row(m, src));
                    for l in 0..LANES {
                        if let Some(i) = index(ix[l], len) {
                            m[(base as usize + i) * LANES + l] = v[l];
                        }
                    }
                }
                Op::Fill { base, len, pool } => {
                    for k in 0..len {
                        put(m, base + k, [tape.pool[(pool + k) as usize]; LANES]);
                    }
                }
                Op::Lib { f, dst, args, n } => {
                    let args = &tape.lib_args[args as usize..(args + n) as usize];
                    let mutates = f.info().mutates;
                    for l in 0..LANES {
                        for a in args {
                            match *a {
                                LibArg::Real(s) => scratch[s as usize] = m[s as usize * LANES + l],
                                LibArg::Array { base, len } => {
                                    for e in base..base + len {
                                        scratch[e as usize] = m[e as usize * LANES + l];
                                    }
                                }
                            }
                        }
                        let v = dispatch::call_library(f, scratch, args);
                        m[dst as usize * LANES + l] = v;
                        for &k in mutates {
                            if let LibArg::Array { base, len } = args[k] {
                                for e in base..base + len {
                                    m[e as usize * LANES + l] = scratch[e as usize];
                                }
                            }
                        }
                    }
                }
                // Excluded by `is_straight`.
                Op::Zero { .. }
                | Op::Jump { .. }
                | Op::JumpIfFalse { .. }
                | Op::LoopGuard { .. }
                | Op::Call { .. } => unreachable!("lanes run straight-line code only"),
            }
        }
        let r = row(m, code.result);
        out.copy_from_slice(&r[..out.len()]);
    }
}
