//! The language's own semantics that every backend shares, whatever its number type: the operators, the
//! kinds of array, the interpreter's epsilon and its rounding. The front end produces these and the
//! backends read them through [`crate::ir`], never through `hyperfun`.

/// The interpreter-wide epsilon of the original (`int_global.c: EPS = 0.1e-5`): the truth threshold, the
/// tolerance of `=` and `/=`, and the library's guard against zero radii.
pub const EPS: f64 = 1e-6;

/// The original's `HF_round`: round half up (`2.5 → 3`, `-2.5 → -2`), LANGUAGE.md §4.
pub fn hf_round(v: f64) -> f64 {
    let c = v.ceil();
    if c - v > 0.5 {
        c - 1.0
    } else {
        c
    }
}

/// The array a name refers to: one of the three argument arrays or a local array (by declaration index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ArrayName {
    X,
    A,
    S,
    Local(u32),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    /// `|`: R-union.
    Union,
    /// `&`: R-intersection.
    Inter,
    /// `\`: R-subtraction.
    Diff,
    /// `@`: documented as Cartesian product, computed as intersection by the original.
    Cart,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CmpOp {
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
}
