// hypercast's hand-written WGSL library: what is left of it now that the HyperFun library is written once
// in Rust (src/library) and printed as WGSL from there (src/codegen/trace.rs). These are the twins of
// src/eval/library.rs (ARCHITECTURE.md says why each can't be traced) and the helpers that printed
// functions call.
//
// Codegen includes only the sections a model uses: `// @fn NAME` (a HyperFun name of the builtins table)
// or `// @helper NAME` opens a section, `// @needs A, B` lists the helpers it calls, `// @end` closes it.
// The prelude (prelude.wgsl) is always present: arrays are touched only through hf_at/hf_set.
//
// Calling convention: `hf_<snake>` with the HyperFun parameters in order, each array as two u32 (base
// offset into hf_mem and declared length), each real as f32; returns f32. Formulas keep library.rs's
// operations and order; the f32 adaptations are marked "f32/WGSL:".

// ---------------------------------------------------------------------------------------------------
// Shared constants and small helpers

// @helper hf_lib_consts
// The sentinel is not exactly representable in f32: this is the nearest f32 value.
const HF_S13: f32 = -1111111111111.0;
// Zero threshold of the SARDF operations.
const HF_LIB_T7: f32 = 1e-7;
// LARGE of the SARDF polynomial solver.
const HF_LIB_LARGE: f32 = 1e10;
// 2^-53: half an f64 ulp relative to the value (see hf_lib_fdiv).
const HF_LIB_F64_HALF_ULP: f32 = 1.1102230246251565e-16;
// Largest number of hfSawtooth terms; more gives NaN.
const HF_LIB_SAW_MAX_TERMS: f32 = 1000000.0;
// @end

// @helper hf_lib_cint
// C's conversion (int)v as a real (ATTRIBUTES.md §0): toward zero, and INT_MIN, what x86-64 gives, for
// NaN and out of range. WGSL's own conversion saturates instead.
fn hf_lib_cint(v: f32) -> f32 {
    if hf_is_nan(v) || !(v >= -2147483648.0 && v < 2147483648.0) {
        return -2147483648.0;
    }
    return trunc(v);
}
// @end

// @helper hf_lib_perlin
// Row trunc(v) mod 256 (two's complement) of the attribute library's Perlin tables, which lead hf_tables
// in a model that calls hfA_NoiseP or hfA_Turbulence (codegen puts them there): the unit gradient and, in
// w, the permutation.
fn hf_lib_perlin_row(v: f32) -> vec4<f32> {
    let r = 4u * (u32(i32(v)) & 255u);
    return vec4<f32>(hf_tables[r], hf_tables[r + 1u], hf_tables[r + 2u], hf_tables[r + 3u]);
}
// @end

// @helper hf_lib_perlin_i
// @needs hf_lib_perlin
// A Perlin table read at an interval: the row where the interval is one value, else the tables' range
// (a gradient's f32 one ulp each way, for the f64 it stands for).
fn hfi_perm(v: vec2<f32>) -> vec2<f32> {
    if v.x == v.y {
        return hfi_c(hf_lib_perlin_row(v.x).w);
    }
    return vec2<f32>(0.0, 255.0);
}

fn hfi_grad(v: vec2<f32>, k: u32) -> vec2<f32> {
    if v.x == v.y {
        return hfi_k(hf_lib_perlin_row(v.x)[k]);
    }
    return vec2<f32>(-1.0, 1.0);
}
// @end

// @helper hf_lib_at3
// Elements i, i+1, i+2 of an array (NaN past the end).
fn hf_lib_at3(base: u32, len: u32, i: u32) -> vec3<f32> {
    return vec3<f32>(hf_at(base, len, i), hf_at(base, len, i + 1u), hf_at(base, len, i + 2u));
}
// @end

// @helper hf_lib_r_int
// R-intersection with ALPHA = 0: p + q − sqrt(p² + q²), in the prelude's cancellation-free form (see
// hf_inter: a block's slab products span many orders of magnitude far from the block). The library drops
// ALPHA exactly, so unlike the language's `&` an infinite operand gives the IEEE value of the plain form
// (−inf for a −inf operand), as the f64 library does.
fn hf_lib_r_int(p: f32, q: f32) -> f32 {
    if !hf_rfinite(p, q) {
        // The plain form's IEEE value, without its square root (a driver may compute both sides of a
        // small `if`): −inf when one operand is −inf and the other below +inf, else NaN.
        let inf = hf_inf();
        return select(hf_nan_v, -inf, (p == -inf && q < inf) || (q == -inf && p < inf));
    }
    let s = p + q;
    let h = hf_rhyp(p, q);
    if s <= 0.0 {
        return s - h;
    }
    return 2.0 * p * q / (s + h);
}
// @end

// @helper hf_lib_pow
// f32/WGSL: C `pow` for a base >= 0. WGSL's pow is undefined for a zero base with an exponent <= 0, and
// a driver may lose a NaN in it; C gives pow(x, 0) = 1 and pow(1, y) = 1 (any x, y, NaN included),
// NaN for any other NaN, pow(0, e > 0) = 0 and pow(0, e < 0) = +inf.
fn hf_lib_pow(b: f32, e: f32) -> f32 {
    if e == 0.0 || b == 1.0 {
        return 1.0;
    }
    if hf_is_nan(b) || hf_is_nan(e) {
        return hf_nan_v;
    }
    if b == 0.0 {
        if e > 0.0 {
            return 0.0;
        }
        return hf_inf();
    }
    return pow(b, e);
}
// @end

// @helper hf_lib_vertex
// The 0-based index of vertex number `num` (1-based, truncated) of a mesh: 3·(trunc(num) − 1), or
// 0x80000000 (out of range, and still so after adding 1 or 2) for a number below 1, above 2^24, or NaN.
fn hf_lib_vertex(num: f32) -> u32 {
    let k = trunc(num);
    if !(k >= 1.0) || !(k <= 16777216.0) {
        return 0x80000000u;
    }
    return (u32(k) - 1u) * 3u;
}
// @end

// @helper hf_lib_powi
// f32/WGSL: pow(b, n) for an integer exponent 0 <= n <= 20, as a product (WGSL's pow is undefined for a
// negative base, which C handles for integer exponents; pow(b, 0) = 1 for any b, NaN included).
fn hf_lib_powi(b: f32, n: u32) -> f32 {
    var r = 1.0;
    for (var i = 0u; i < min(n, 32u); i++) {
        r = r * b;
    }
    return r;
}
// @end
