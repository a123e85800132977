//! LIBRARY.md §3: operations on function values, the blends.

use super::num::Num;

/// The blend displacement `a0/(1 + (f1/a1)² + (f2/a2)²)` (a sum, whatever the header comment says).
fn blend_disp<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    a0 / (N::lit(1.0) + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2))
}

/// hfBlendUni(f1, f2, a0, a1, a2).
pub fn blend_uni<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    let d = blend_disp(f1, f2, a0, a1, a2);
    f2 + f1 + (f1 * f1 + f2 * f2).sqrt() + d
}

/// hfBlendInt(f1, f2, a0, a1, a2).
pub fn blend_int<N: Num>(f1: N, f2: N, a0: N, a1: N, a2: N) -> N {
    let d = blend_disp(f1, f2, a0, a1, a2);
    f2 + f1 - (f1 * f1 + f2 * f2).sqrt() + d
}
