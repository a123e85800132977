//! LIBRARY.md §3: operations on function values, the blends.

use super::num::Num;

/// The blend displacement `a0/(1 + (f1/a1)² + (f2/a2)²)` (a sum, whatever the header comment says).
fn blend_disp<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    a0 / (N::lit(1.0) + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2))
}

/// hfBlendUni(f1, f2, a0, a1, a2): `f2 + f1 + sqrt(f1² + f2²) + d`. The R-union is written as
/// `−r_int(−f2, −f1)`, the same bits in f64 (negation is exact, and IEEE rounding symmetric), so that
/// each number type takes its own R-function: corners for intervals, the cancellation-free form in f32.
pub fn blend_uni<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    let d = blend_disp(f1, f2, a0, a1, a2);
    -N::r_int(-f2, -f1) + d
}

/// hfBlendInt(f1, f2, a0, a1, a2): `f2 + f1 − sqrt(f1² + f2²) + d`, the R-intersection `r_int(f2, f1)`
/// plus the displacement.
pub fn blend_int<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    let d = blend_disp(f1, f2, a0, a1, a2);
    N::r_int(f2, f1) + d
}
