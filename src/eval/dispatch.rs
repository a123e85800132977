//! Calls of library functions from evaluator code: argument slots in, the function's value out.
//!
//! Array arguments are ranges of the evaluator's memory, and the library writes straight into them (the
//! space mappings and hfConvArc), as the original's library writes through its pointers.

use super::library as lib;
use super::LibArg;
use crate::builtins::{Func, Group};
use crate::library::num::CpuMem;

fn real(m: &[f64], args: &[LibArg], k: usize) -> f64 {
    match args.get(k) {
        Some(LibArg::Real(s)) => m[*s as usize],
        _ => f64::NAN,
    }
}

fn array<'m>(m: &'m [f64], args: &[LibArg], k: usize) -> &'m [f64] {
    match args.get(k) {
        Some(LibArg::Array { base, len }) => &m[*base as usize..(base + len) as usize],
        _ => &[],
    }
}

/// Calls `f`: the twins of `eval::library` by name, every other library function through the one
/// library (`crate::library::call`).
pub(super) fn call_library(f: Func, m: &mut [f64], args: &[LibArg]) -> f64 {
    let r = |m: &[f64], k: usize| real(m, args, k);
    match f {
        // Language built-ins normally have instructions of their own.
        _ if f.info().group == Group::Math => match f.info().params.len() {
            1 => super::math::call1(f, r(m, 0)),
            _ => super::math::call2(f, r(m, 0), r(m, 1)),
        },
        Func::BezierVolume => lib::bezier_volume(
            array(m, args, 0),
            r(m, 1),
            r(m, 2),
            r(m, 3),
            array(m, args, 4),
            array(m, args, 5),
        ),
        Func::DUni => lib::d_uni(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::DInt => lib::d_int(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::DSub => lib::d_sub(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::Sawtooth => lib::sawtooth(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        // Generic: `call` gives a value for every function it doesn't name a twin (tested).
        _ => crate::library::call(f, &mut CpuMem { mem: m, args }).unwrap_or(f64::NAN),
    }
}
