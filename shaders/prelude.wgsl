// hypercast's WGSL prelude, shared by every generated model (see src/codegen/wgsl.rs).
//
// Storage: every array of every object lives in `hf_mem`, a private (per-invocation) array, at offsets fixed
// by codegen, as in the CPU evaluator. Library functions take an array as a (base, len) pair into it. The
// generated code declares `const HF_MEM_SIZE: u32` before this file, and the entry point sets `hf_nan_v`
// from a uniform once per invocation: WGSL has no NaN literal, and a constant NaN is a compile error.

var<private> hf_mem: array<f32, HF_MEM_SIZE>;
var<private> hf_nan_v: f32;
// Bit 0: a `while` loop hit its iteration cap during this evaluation.
var<private> hf_status: u32;

const HF_EPS: f32 = 1e-6;
const HF_PI: f32 = 3.14159265358979;

fn hf_nan() -> f32 {
    return hf_nan_v;
}

// +inf, made from the NaN's bits at run time (an infinite constant is a compile error too).
fn hf_inf() -> f32 {
    return bitcast<f32>(bitcast<u32>(hf_nan_v) & 0xff800000u);
}

// Infinity test on the bits.
fn hf_is_inf(v: f32) -> bool {
    return (bitcast<u32>(v) & 0x7fffffffu) == 0x7f800000u;
}

// NaN test on the bits: `v != v` may be folded away by an optimiser that assumes no NaNs.
fn hf_is_nan(v: f32) -> bool {
    return (bitcast<u32>(v) & 0x7fffffffu) > 0x7f800000u;
}

// Element i (0-based) of the array at `base` of length `len`; NaN past the end. Each place past an end
// reads a NaN of its own payload: were they one value, a driver that assumes no NaNs could fold the
// difference of two such reads to 0.
fn hf_at(base: u32, len: u32, i: u32) -> f32 {
    if i < len {
        return hf_mem[base + i];
    }
    return bitcast<f32>(bitcast<u32>(hf_nan_v) | ((base + i + 1u) & 0x3fffffu));
}

// Writes element i; a write past the end is dropped.
fn hf_set(base: u32, len: u32, i: u32, v: f32) {
    if i < len {
        hf_mem[base + i] = v;
    }
}

// The original's HF_round: round half up.
fn hf_round(v: f32) -> f32 {
    let c = ceil(v);
    return select(c, c - 1.0, c - v > 0.5);
}

// A 1-based HyperFun index as a 0-based one, or 0xffffffff when out of range (NaN included).
fn hf_index(v: f32, len: u32) -> u32 {
    let i = hf_round(v);
    if i >= 1.0 && i <= f32(len) {
        return u32(i) - 1u;
    }
    return 0xffffffffu;
}

fn hf_truth(v: f32) -> bool {
    return abs(v) >= HF_EPS;
}

fn hf_bool(b: bool) -> f32 {
    return select(0.0, 1.0, b);
}

// `b ^ e` as the original computes it (see eval::math::pow).
fn hf_pow(b: f32, e: f32) -> f32 {
    if abs(b) < HF_EPS {
        if e <= HF_EPS {
            return select(1.0 / b, 1.0, e == 0.0);
        }
        return 0.0;
    }
    if e - floor(e) < HF_EPS {
        let n = u32(min(hf_round(abs(e)), 64.0));
        var r = 1.0;
        for (var i = 0u; i < n; i++) {
            r = r * b;
        }
        if hf_round(abs(e)) > 64.0 {
            r = pow(abs(b), hf_round(abs(e)));
        }
        return select(r, 1.0 / r, e < 0.0);
    }
    if b < 0.0 {
        return hf_nan_v;
    }
    return exp(e * log(b));
}

// The R-functions with alpha = 0, rewritten for f32. The original's l + r ± sqrt(l² + r²) cancels
// catastrophically when one operand is far larger than the other (a union of a distant primitive, F ~ -1e10,
// with a near one): in f32 the rounding of the square root alone is then larger than the near value. The
// forms below are algebraically the same and add only terms of one sign. An infinite operand gives NaN, as
// the original's vanishing alpha term makes it on the CPU.
fn hf_rhyp(l: f32, r: f32) -> f32 {
    let m = max(abs(l), abs(r));
    if m == 0.0 {
        return 0.0;
    }
    let a = l / m;
    let b = r / m;
    return m * sqrt(a * a + b * b);
}

fn hf_rfinite(l: f32, r: f32) -> bool {
    return (bitcast<u32>(l) & 0x7f800000u) != 0x7f800000u && (bitcast<u32>(r) & 0x7f800000u) != 0x7f800000u;
}

fn hf_union(l: f32, r: f32) -> f32 {
    if !hf_rfinite(l, r) {
        return hf_nan_v;
    }
    let s = l + r;
    let h = hf_rhyp(l, r);
    if s >= 0.0 {
        return s + h;
    }
    // s + h = (h² - s²) / (h - s) = -2lr / (h - s)
    return -2.0 * l * r / (h - s);
}

fn hf_inter(l: f32, r: f32) -> f32 {
    if !hf_rfinite(l, r) {
        return hf_nan_v;
    }
    let s = l + r;
    let h = hf_rhyp(l, r);
    if s <= 0.0 {
        return s - h;
    }
    // s - h = (s² - h²) / (s + h) = 2lr / (s + h)
    return 2.0 * l * r / (s + h);
}

fn hf_diff(l: f32, r: f32) -> f32 {
    return hf_inter(l, -r);
}

fn hf_max(a: f32, b: f32) -> f32 {
    return select(b, a, a > b);
}

fn hf_min(a: f32, b: f32) -> f32 {
    return select(b, a, a < b);
}

fn hf_mod(a: f32, b: f32) -> f32 {
    let x = hf_round(a);
    let y = hf_round(b);
    if y == 0.0 {
        return hf_nan_v;
    }
    // C fmod(x, ±inf) is x for a finite x (the formula below would make inf·0).
    if hf_is_inf(y) {
        return select(x, hf_nan_v, hf_is_inf(x));
    }
    // C fmod: the remainder has the sign of x.
    return x - y * trunc(x / y);
}

fn hf_sign(v: f32) -> f32 {
    if hf_is_nan(v) {
        return v;
    }
    return sign(v);
}

fn hf_sqrt(v: f32) -> f32 {
    return select(sqrt(v), hf_nan_v, v < 0.0);
}

fn hf_log(v: f32) -> f32 {
    if v < 0.0 {
        return hf_nan_v;
    }
    return log(v);
}

fn hf_logd(v: f32) -> f32 {
    return hf_log(v) * 0.4342944819032518;
}

// The inverse trigonometric functions are our own: WGSL lets a driver's atan be off by thousands of ulps
// (llvmpipe's asin is off by 4e-4), and CPU and GPU values must agree.

// atan to a few f32 ulps. |x| > 1 folds to π/2 − atan(1/x), and [tan(π/12), 1] to π/6 + atan(w) with
// w = (√3·x − 1)/(√3 + x); what is left, |w| <= tan(π/12), is the odd Taylor series to w^11, whose next
// term is under 1e-8 of w. NaN passes through every select.
fn hf_atan(x: f32) -> f32 {
    let a = abs(x);
    let inv = a > 1.0;
    let z = select(a, 1.0 / a, inv);
    let big = z > 0.26794919243;
    let w = select(z, (z * 1.7320508076 - 1.0) / (1.7320508076 + z), big);
    let w2 = w * w;
    var r = w * (1.0 + w2 * (-0.33333333333 + w2 * (0.2 + w2 * (-0.14285714286 + w2 * (0.11111111111 - w2 * 0.09090909091)))));
    r = select(r, r + 0.52359877560, big);
    r = select(r, 1.57079632679 - r, inv);
    return select(r, -r, x < 0.0);
}

// C atan2, signed zeros and infinities included.
fn hf_atan2(y: f32, x: f32) -> f32 {
    let y_neg = (bitcast<u32>(y) & 0x80000000u) != 0u;
    let x_neg = (bitcast<u32>(x) & 0x80000000u) != 0u;
    var r: f32;
    if hf_is_inf(x) && hf_is_inf(y) {
        r = select(0.25 * HF_PI, 0.75 * HF_PI, x_neg);
    } else if x == 0.0 {
        r = select(select(0.0, HF_PI, x_neg), 0.5 * HF_PI, y != 0.0);
    } else {
        r = hf_atan(abs(y / x));
        r = select(r, HF_PI - r, x_neg);
    }
    r = select(r, -r, y_neg);
    return select(r, hf_nan_v, hf_is_nan(x) || hf_is_nan(y));
}

// asin(v) = atan(v / sqrt(1 − v²)), with 1 − v² as (1 − v)(1 + v), exact near ±1.
fn hf_asin(v: f32) -> f32 {
    return select(hf_atan(v / sqrt((1.0 - v) * (1.0 + v))), hf_nan_v, abs(v) > 1.0);
}

// acos(v) = 2·atan(sqrt((1 − v)/(1 + v))), which keeps its relative precision near v = 1.
fn hf_acos(v: f32) -> f32 {
    return select(2.0 * hf_atan(sqrt((1.0 - v) / (1.0 + v))), hf_nan_v, abs(v) > 1.0);
}
