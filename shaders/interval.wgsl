// hypercast's interval prelude: the inclusion functions that the interval form of a model calls (see
// src/codegen/wgsl.rs, `hfi_` names). It follows prelude.wgsl, and mirrors the CPU's intervals
// (src/interval.rs, src/eval/interval.rs) case by case.
//
// An interval is a vec2<f32> (lo, hi). The whole line is (-inf, inf): NaN or any number. NaN for certain
// (an unassigned value, a read past an array's end) is (inf, -inf), which no test of a number can mistake
// for one, and which compares false as NaN does. A truth value is a u32: HFI_NO, HFI_YES or HFI_MAYBE.
//
// WGSL has no directed rounding, so every rounded end is widened outward by bit-free arithmetic: `n` ulps
// of its own size (n · 2^-23 · |v|) plus the least normal f32 (a driver may flush anything smaller to 0).
// The ulps per operation are WGSL's accuracy bounds for f32: + - * correctly rounded (1), / 2.5 (3), sqrt
// and inverseSqrt 2 to 4 (4), exp 3 + 2|x|, log 3 (plus 2^-21 absolute in [0.5, 2]), sin and cos 2^-11
// absolute in [-π, π], after our own reduction into it (which costs |x| · 2^-21 more). Our own atan and
// its kin are a few ulps (8, plus 2^-20 absolute). docs/robust.md lists them.
//
// Something that can't be bounded at all (an undecided or capped `while`, a twin without an interval
// form, a vertex number that is not one number) sets `hfi_whole`, and the model's interval is then the
// whole line, whatever the rest computed.

var<private> hfi_mem: array<vec2<f32>, HF_MEM_SIZE>;
var<private> hfi_whole: bool;

const HFI_NO: u32 = 0u;
const HFI_YES: u32 = 1u;
const HFI_MAYBE: u32 = 2u;
const HFI_ULP: f32 = 1.1920929e-7;
const HFI_TINY: f32 = 1.1754944e-38;

fn hfi_entire() -> vec2<f32> {
    let inf = hf_inf();
    return vec2<f32>(-inf, inf);
}

fn hfi_nan() -> vec2<f32> {
    let inf = hf_inf();
    return vec2<f32>(inf, -inf);
}

fn hfi_is_nan(a: vec2<f32>) -> bool {
    return a.x > a.y;
}

fn hfi_is_entire(a: vec2<f32>) -> bool {
    return hf_is_inf(a.x) && hf_is_inf(a.y) && a.x < a.y;
}

fn hfi_finite(a: vec2<f32>) -> bool {
    return !hf_is_inf(a.x) && !hf_is_inf(a.y);
}

// A number that f32 holds exactly (or NaN).
fn hfi_c(v: f32) -> vec2<f32> {
    if hf_is_nan(v) {
        return hfi_nan();
    }
    return vec2<f32>(v, v);
}

// A number of the model that f32 rounded: one ulp each way.
fn hfi_k(v: f32) -> vec2<f32> {
    return hfi_out(v, v, 1.0);
}

// What can't be bounded: the whole evaluation is the whole line.
fn hfi_give_up() -> vec2<f32> {
    hfi_whole = true;
    return hfi_entire();
}

fn hfi_dn(v: f32, n: f32) -> f32 {
    if hf_is_inf(v) {
        return v;
    }
    return v - (abs(v) * (n * HFI_ULP) + HFI_TINY);
}

fn hfi_up(v: f32, n: f32) -> f32 {
    if hf_is_inf(v) {
        return v;
    }
    return v + (abs(v) * (n * HFI_ULP) + HFI_TINY);
}

// [lo, hi] widened by n ulps; a NaN end (inf − inf, 0 · inf) makes it the whole line.
fn hfi_out(lo: f32, hi: f32, n: f32) -> vec2<f32> {
    if hf_is_nan(lo) || hf_is_nan(hi) {
        return hfi_entire();
    }
    return vec2<f32>(hfi_dn(lo, n), hfi_up(hi, n));
}

// hfi_out, then `e` more each way, absolute.
fn hfi_out_abs(lo: f32, hi: f32, n: f32, e: f32) -> vec2<f32> {
    let r = hfi_out(lo, hi, n);
    return vec2<f32>(r.x - e, r.y + e);
}

fn hfi_hull(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let na = hfi_is_nan(a);
    let nb = hfi_is_nan(b);
    if na && nb {
        return a;
    }
    if na || nb {
        return hfi_entire();
    }
    return vec2<f32>(min(a.x, b.x), max(a.y, b.y));
}

// Truth values.
fn hfi_tri(always: bool, never: bool) -> u32 {
    if always {
        return HFI_YES;
    }
    return select(HFI_MAYBE, HFI_NO, never);
}

fn hfi_and(a: u32, b: u32) -> u32 {
    if a == HFI_NO || b == HFI_NO {
        return HFI_NO;
    }
    return select(HFI_MAYBE, HFI_YES, a == HFI_YES && b == HFI_YES);
}

fn hfi_or(a: u32, b: u32) -> u32 {
    if a == HFI_YES || b == HFI_YES {
        return HFI_YES;
    }
    return select(HFI_MAYBE, HFI_NO, a == HFI_NO && b == HFI_NO);
}

fn hfi_not(a: u32) -> u32 {
    return select(select(HFI_MAYBE, HFI_YES, a == HFI_NO), HFI_NO, a == HFI_YES);
}

fn hfi_select(c: u32, t: vec2<f32>, f: vec2<f32>) -> vec2<f32> {
    if c == HFI_YES {
        return t;
    }
    if c == HFI_NO {
        return f;
    }
    return hfi_hull(t, f);
}

// The language's 1 or 0 for a truth value.
fn hfi_value(t: u32) -> vec2<f32> {
    if t == HFI_MAYBE {
        return vec2<f32>(0.0, 1.0);
    }
    return hfi_c(select(0.0, 1.0, t == HFI_YES));
}

// `|v| >= EPS`; NaN is false.
fn hfi_truth(v: vec2<f32>) -> u32 {
    if hfi_is_nan(v) {
        return HFI_NO;
    }
    let a = hfi_abs(v);
    return hfi_tri((a.x >= HF_EPS), (a.y < HF_EPS));
}

// Comparisons: every comparison with NaN is false.
fn hfi_lt(a: vec2<f32>, b: vec2<f32>) -> u32 {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return HFI_NO;
    }
    return hfi_tri((a.y < b.x), (a.x >= b.y));
}

fn hfi_le(a: vec2<f32>, b: vec2<f32>) -> u32 {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return HFI_NO;
    }
    return hfi_tri((a.y <= b.x), (a.x > b.y));
}

fn hfi_eq(a: vec2<f32>, b: vec2<f32>) -> u32 {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return HFI_NO;
    }
    let point = a.x == a.y && b.x == b.y;
    return hfi_tri((point && a.x == b.x), (a.y < b.x) || (b.y < a.x));
}

// The language's `=` and `/=`: |a − b| < EPS; an operand that may be NaN can't decide.
fn hfi_near(a: vec2<f32>, b: vec2<f32>) -> u32 {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return HFI_NO;
    }
    if hfi_is_entire(a) || hfi_is_entire(b) {
        return HFI_MAYBE;
    }
    return hfi_lt(hfi_abs(hfi_sub(a, b)), hfi_c(HF_EPS));
}

fn hfi_cmp(c: u32, a: vec2<f32>, b: vec2<f32>) -> u32 {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return HFI_NO;
    }
    if hfi_is_entire(a) || hfi_is_entire(b) {
        return HFI_MAYBE;
    }
    return c;
}

// An end of a sum: exact when both operands are integers below 2^23 (a loop counter stays one number, so
// that its `while` stays decided), else one ulp outward. Not TwoSum: a driver's algebraic optimiser may
// fold its error term to 0, as lavapipe's does.
fn hfi_sum_end(a: f32, b: f32, up: bool) -> f32 {
    let s = a + b;
    if floor(a) == a && floor(b) == b && abs(a) < 8388608.0 && abs(b) < 8388608.0 {
        return s;
    }
    if hf_is_nan(s) {
        return s;
    }
    return select(hfi_dn(s, 1.0), hfi_up(s, 1.0), up);
}

fn hfi_add(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    let lo = hfi_sum_end(a.x, b.x, false);
    let hi = hfi_sum_end(a.y, b.y, true);
    if hf_is_nan(lo) || hf_is_nan(hi) {
        return hfi_entire();
    }
    return vec2<f32>(lo, hi);
}

fn hfi_neg(a: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(-a.y, -a.x);
}

fn hfi_sub(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    return hfi_add(a, hfi_neg(b));
}

fn hfi_hull4(p: vec4<f32>, n: f32) -> vec2<f32> {
    if hf_is_nan(p.x) || hf_is_nan(p.y) || hf_is_nan(p.z) || hf_is_nan(p.w) {
        return hfi_entire();
    }
    return hfi_out(min(min(p.x, p.y), min(p.z, p.w)), max(max(p.x, p.y), max(p.z, p.w)), n);
}

fn hfi_mul(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    return hfi_hull4(vec4<f32>(a.x * b.x, a.x * b.y, a.y * b.x, a.y * b.y), 1.0);
}

// `a * a` of one value: never below 0.
fn hfi_sqr(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) {
        return a;
    }
    let l = a.x * a.x;
    let h = a.y * a.y;
    if a.x >= 0.0 {
        return vec2<f32>(max(hfi_dn(l, 1.0), 0.0), hfi_up(h, 1.0));
    }
    if a.y <= 0.0 {
        return vec2<f32>(max(hfi_dn(h, 1.0), 0.0), hfi_up(l, 1.0));
    }
    return vec2<f32>(0.0, hfi_up(max(l, h), 1.0));
}

fn hfi_div(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    if b.x <= 0.0 && b.y >= 0.0 {
        return hfi_entire();
    }
    return hfi_hull4(vec4<f32>(a.x / b.x, a.x / b.y, a.y / b.x, a.y / b.y), 3.0);
}

fn hfi_abs(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || a.x >= 0.0 {
        return a;
    }
    if a.y <= 0.0 {
        return hfi_neg(a);
    }
    return vec2<f32>(0.0, max(a.y, -a.x));
}

fn hfi_sqrt(a: vec2<f32>) -> vec2<f32> {
    // Entirely below 0: NaN at every point (robust mode skips it), not the whole line.
    if hfi_is_nan(a) || a.y < 0.0 {
        return hfi_nan();
    }
    if a.x < 0.0 {
        return hfi_entire();
    }
    let r = hfi_out(sqrt(a.x), sqrt(a.y), 4.0);
    return vec2<f32>(max(r.x, 0.0), r.y);
}

// A value known to lie between lo and hi in exact arithmetic (Num::within): its enclosure cut to them.
fn hfi_within(v: vec2<f32>, lo: vec2<f32>, hi: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) || hfi_is_nan(lo) || hfi_is_nan(hi) {
        return v;
    }
    let l = max(v.x, lo.x);
    let h = min(v.y, hi.y);
    return select(vec2<f32>(l, h), v, l > h);
}

// An interval's ends as intervals of their own (Num::ends), for the bounds of a function monotone in
// it (NaN for certain stays NaN).
fn hfi_lo_end(a: vec2<f32>) -> vec2<f32> {
    return select(a.xx, a, hfi_is_nan(a));
}

fn hfi_hi_end(a: vec2<f32>) -> vec2<f32> {
    return select(a.yy, a, hfi_is_nan(a));
}

// A value >= 0 in exact arithmetic (Num::nonneg): the part below 0 is the dependency problem's.
fn hfi_nonneg(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || a.y < 0.0 {
        return a;
    }
    return vec2<f32>(max(a.x, 0.0), a.y);
}

fn hfi_exp(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) {
        return a;
    }
    let n = 3.0 + 2.0 * min(max(abs(a.x), abs(a.y)), 1e6);
    let r = hfi_out(exp(a.x), exp(a.y), n);
    return vec2<f32>(max(r.x, 0.0), r.y);
}

fn hfi_log(a: vec2<f32>) -> vec2<f32> {
    // Entirely below 0: NaN at every point (robust mode skips it), not the whole line.
    if hfi_is_nan(a) || a.y < 0.0 {
        return hfi_nan();
    }
    if a.x < 0.0 {
        return hfi_entire();
    }
    let inf = hf_inf();
    let lo = select(log(a.x), -inf, a.x == 0.0);
    return hfi_out_abs(lo, log(a.y), 4.0, 4.8e-7);
}

// v − 2π·round(v / 2π), in [-π, π] up to rounding.
fn hfi_reduce(v: f32) -> f32 {
    let two_pi = 6.28318530718;
    return v - two_pi * round(v / two_pi);
}

// Whether [lo, hi] may hold `at` + 2kπ for some integer k; near misses count as holding it.
fn hfi_holds(lo: f32, hi: f32, at: f32) -> bool {
    let two_pi = 6.28318530718;
    let tol = 1e-3 + 1e-6 * max(abs(lo), abs(hi));
    let k = ceil((lo - at - tol) / two_pi);
    return at + k * two_pi <= hi + tol;
}

// sin (`cosine` false) or cos over an interval: the ends' values, or ±1 where the interval holds a peak.
fn hfi_wave(a: vec2<f32>, cosine: bool) -> vec2<f32> {
    if hfi_is_nan(a) {
        return a;
    }
    let m = max(abs(a.x), abs(a.y));
    if !(a.y - a.x < 6.2) || !(m < 1e6) {
        return vec2<f32>(-1.0, 1.0);
    }
    let shift = select(0.0, 1.57079632679, cosine);
    let peak = select(1.57079632679, 0.0, cosine);
    let fl = sin(hfi_reduce(a.x + shift));
    let fh = sin(hfi_reduce(a.y + shift));
    let e = 4.9e-4 + m * 4.8e-7;
    var lo = min(fl, fh) - e;
    var hi = max(fl, fh) + e;
    if hfi_holds(a.x, a.y, peak) {
        hi = 1.0;
    }
    if hfi_holds(a.x, a.y, peak + 3.14159265359) {
        lo = -1.0;
    }
    return vec2<f32>(max(lo, -1.0), min(hi, 1.0));
}

fn hfi_sin(a: vec2<f32>) -> vec2<f32> {
    return hfi_wave(a, false);
}

fn hfi_cos(a: vec2<f32>) -> vec2<f32> {
    return hfi_wave(a, true);
}

// Monotone between two poles (π/2 + kπ); an interval that may hold one is the whole line. WGSL's tan is
// sin/cos, whose absolute error 2^-11 is an angle error of about that much: (1 + tan²) · 2^-9 covers it.
fn hfi_tan(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) {
        return a;
    }
    let pi = 3.14159265359;
    let m = max(abs(a.x), abs(a.y));
    if !(a.y - a.x < 3.1) || !(m < 1e6) || hfi_holds(a.x, a.y, 0.5 * pi) || hfi_holds(a.x, a.y, -0.5 * pi) {
        return hfi_entire();
    }
    let tl = tan(hfi_reduce(a.x));
    let th = tan(hfi_reduce(a.y));
    let el = (1.0 + tl * tl) * 1.95e-3 + m * 4.8e-7;
    let eh = (1.0 + th * th) * 1.95e-3 + m * 4.8e-7;
    return vec2<f32>(tl - el, th + eh);
}

// A non-decreasing function's ends, for our own atan and its kin.
fn hfi_rising(lo: f32, hi: f32) -> vec2<f32> {
    return hfi_out_abs(lo, hi, 8.0, 9.6e-7);
}

fn hfi_atan(a: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) {
        return a;
    }
    return hfi_rising(hf_atan(a.x), hf_atan(a.y));
}

// WGSL's pow(b, e) is exp2(e · log2 b): exp2's 3 + 2|z| ulps at z = e · log2 b, plus log2's error
// carried through (3 ulps of it, or 2^-21 absolute for b in [0.5, 2]): 8 + 8|z| + 3|e| ulps covers both.
fn hfi_pow_ulps(e: f32, b: f32) -> f32 {
    let z = min(abs(e) * abs(log2(b)), 150.0);
    return 8.0 + 8.0 * z + 3.0 * min(abs(e), 1e6);
}

// C pow for a base >= 0 (the library's), over intervals: exp(e·ln b) is bilinear in e and ln b, so its
// extremes are at the corners.
fn hfi_powf(b: vec2<f32>, e: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(b) || hfi_is_nan(e) {
        return hfi_nan();
    }
    if !hfi_finite(b) || !hfi_finite(e) {
        return hfi_entire();
    }
    let em = max(abs(e.x), abs(e.y));
    let n_hi = hfi_pow_ulps(em, b.y);
    if b.x > 0.0 {
        let p = vec4<f32>(pow(b.x, e.x), pow(b.x, e.y), pow(b.y, e.x), pow(b.y, e.y));
        let r = hfi_hull4(p, max(n_hi, hfi_pow_ulps(em, b.x)));
        return vec2<f32>(max(r.x, 0.0), r.y);
    }
    // A base down to 0 with a positive exponent: 0 is the least value, and exact.
    if b.x == 0.0 && e.x > 0.0 {
        let h = select(max(pow(b.y, e.x), pow(b.y, e.y)), 0.0, b.y == 0.0);
        return vec2<f32>(0.0, hfi_up(h, n_hi));
    }
    return hfi_entire();
}

// The language's `&`, `|` and `\`, and the library's R-intersection with ALPHA = 0 (trace's `r_int`).
// The cancellation-free R-functions of the prelude (hf_inter) are monotone in both arguments: the range is
// the value at the two corners. All their terms have one sign, so each end is good to 10 of its own ulps.
// An infinite operand gives the whole line: NaN for the language's `&`, and a superset of the f64
// library's IEEE values for its R-intersection.
fn hfi_inter(l: vec2<f32>, r: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(l) || hfi_is_nan(r) {
        return hfi_nan();
    }
    if !hfi_finite(l) || !hfi_finite(r) {
        return hfi_entire();
    }
    return hfi_out(hf_inter(l.x, r.x), hf_inter(l.y, r.y), 10.0);
}

fn hfi_union(l: vec2<f32>, r: vec2<f32>) -> vec2<f32> {
    return hfi_neg(hfi_inter(hfi_neg(l), hfi_neg(r)));
}

fn hfi_diff(l: vec2<f32>, r: vec2<f32>) -> vec2<f32> {
    return hfi_inter(l, hfi_neg(r));
}

// b^n for an integer n >= 0, as the prelude's product, with the sign cases of even and odd powers.
fn hfi_powi(b: vec2<f32>, n: u32) -> vec2<f32> {
    if n == 0u {
        return hfi_c(1.0);
    }
    var pl = 1.0;
    var ph = 1.0;
    for (var i = 0u; i < n; i++) {
        pl = pl * b.x;
        ph = ph * b.y;
    }
    let k = f32(n) + 1.0;
    if (n & 1u) == 1u || b.x >= 0.0 {
        return hfi_out(pl, ph, k);
    }
    if b.y <= 0.0 {
        return hfi_out(ph, pl, k);
    }
    return vec2<f32>(0.0, hfi_up(max(pl, ph), k));
}

// `b ^ e` as the original computes it (prelude's hf_pow, eval::interval::pow).
fn hfi_pow(b: vec2<f32>, e: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(b) || hfi_is_nan(e) {
        return hfi_nan();
    }
    if !hfi_finite(b) || !hfi_finite(e) {
        return hfi_entire();
    }
    let near_zero = b.x < HF_EPS && b.y > -HF_EPS;
    if near_zero && !(e.x > HF_EPS) {
        return hfi_entire();
    }
    var r = hfi_entire();
    if e.x == e.y {
        let v = e.x;
        if v - floor(v) < HF_EPS {
            let n = hf_round(abs(v));
            if n > 64.0 {
                let m = hfi_powf(hfi_abs(b), hfi_c(n));
                r = hfi_hull(m, hfi_neg(m));
            } else {
                r = hfi_powi(b, u32(n));
            }
            if v < 0.0 {
                r = hfi_div(hfi_c(1.0), r);
            }
        } else {
            r = hfi_exp(hfi_mul(hfi_c(v), hfi_log(b)));
        }
    } else if b.x > 0.0 {
        r = hfi_exp(hfi_mul(e, hfi_log(b)));
        // Integral exponents in the range are products, not exp(e·ln b): a little more slack.
        r = hfi_out(r.x, r.y, 16.0);
    }
    if near_zero {
        r = hfi_hull(r, hfi_c(0.0));
    }
    return r;
}

fn hfi_mod(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    if !hfi_finite(a) || !hfi_finite(b) {
        return hfi_entire();
    }
    let x = vec2<f32>(hf_round(a.x), hf_round(a.y));
    let y = vec2<f32>(hf_round(b.x), hf_round(b.y));
    if x.x == x.y && y.x == y.y {
        return hfi_c(hf_mod(a.x, b.x));
    }
    if y.x <= 0.0 && y.y >= 0.0 {
        return hfi_entire();
    }
    let m = max(abs(y.x), abs(y.y));
    return vec2<f32>(select(-m, 0.0, x.x >= 0.0), select(m, 0.0, x.y <= 0.0));
}

// `a > b ? a : b` (and `<` for min) gives b where either is NaN: b, where a or b is NaN for certain or
// b may be NaN.
fn hfi_gives_b(a: vec2<f32>, b: vec2<f32>) -> bool {
    return hfi_is_nan(a) || hfi_is_nan(b) || hfi_is_entire(b);
}

fn hfi_max(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(max(a.x, b.x), max(a.y, b.y)), b, hfi_gives_b(a, b));
}

fn hfi_min(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(min(a.x, b.x), min(a.y, b.y)), b, hfi_gives_b(a, b));
}

fn hfi_atan2(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    if hfi_is_entire(a) || hfi_is_entire(b) {
        return hfi_entire();
    }
    return vec2<f32>(-3.1415930, 3.1415930);
}

// The other one-argument built-ins (eval::interval::math1). Each is its own function: a driver inlines
// every call, and a switch over the function would be inlined whole at each.
fn hfi_logd(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) || v.y < 0.0 {
        return hfi_nan();
    }
    if v.x < 0.0 {
        return hfi_entire();
    }
    let l = hfi_log(v);
    return hfi_out(l.x * 0.4342944819, l.y * 0.4342944819, 2.0);
}

fn hfi_asin(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    if !(v.x >= -1.0 && v.y <= 1.0) {
        return hfi_entire();
    }
    return hfi_rising(hf_asin(v.x), hf_asin(v.y));
}

// acos falls.
fn hfi_acos(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    if !(v.x >= -1.0 && v.y <= 1.0) {
        return hfi_entire();
    }
    return hfi_rising(hf_acos(v.y), hf_acos(v.x));
}

// sinh, cosh and tanh are exp's: its 3 + 2|x| ulps, and a little more.
fn hfi_hyp_ulps(v: vec2<f32>) -> f32 {
    return 8.0 + 2.0 * min(max(abs(v.x), abs(v.y)), 1e6);
}

fn hfi_sinh(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    return hfi_out_abs(sinh(v.x), sinh(v.y), hfi_hyp_ulps(v), 1e-6);
}

fn hfi_cosh(v: vec2<f32>) -> vec2<f32> {
    let a = hfi_abs(v);
    if hfi_is_nan(a) {
        return a;
    }
    return hfi_out_abs(cosh(a.x), cosh(a.y), hfi_hyp_ulps(v), 1e-6);
}

fn hfi_tanh(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    let r = hfi_out_abs(tanh(v.x), tanh(v.y), hfi_hyp_ulps(v), 1e-6);
    return vec2<f32>(max(r.x, -1.0), min(r.y, 1.0));
}

// sign, ceil, floor and trunc are steps: non-decreasing and exact.
fn hfi_sign(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    return vec2<f32>(sign(v.x), sign(v.y));
}

fn hfi_ceil(v: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(ceil(v.x), ceil(v.y)), v, hfi_is_nan(v));
}

fn hfi_floor(v: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(floor(v.x), floor(v.y)), v, hfi_is_nan(v));
}

fn hfi_trunc(v: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(trunc(v.x), trunc(v.y)), v, hfi_is_nan(v));
}

// C's (int)v as a real: non-decreasing within int's range; NaN and values outside it give INT_MIN.
fn hfi_cint(v: vec2<f32>) -> vec2<f32> {
    let int_min = -2147483648.0;
    if hfi_is_nan(v) {
        return vec2<f32>(int_min, int_min);
    }
    if v.x >= int_min && v.y < 2147483648.0 {
        return vec2<f32>(trunc(v.x), trunc(v.y));
    }
    return vec2<f32>(int_min, max(trunc(min(v.y, 2147483520.0)), int_min));
}

// C fmod: |fmod(a, b)| < |b|, with the sign of a; NaN for an infinite a or a zero b.
fn hfi_fmod(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(a) || hfi_is_nan(b) {
        return hfi_nan();
    }
    if !hfi_finite(a) || !hfi_finite(b) || (b.x <= 0.0 && b.y >= 0.0) {
        return hfi_entire();
    }
    let m = max(abs(b.x), abs(b.y));
    return vec2<f32>(select(-m, 0.0, a.x >= 0.0), select(m, 0.0, a.y <= 0.0));
}

fn hfi_frac(v: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(v) {
        return v;
    }
    if trunc(v.x) == trunc(v.y) && hfi_finite(v) {
        return vec2<f32>(v.x - trunc(v.x), v.y - trunc(v.y));
    }
    return vec2<f32>(-1.0, 1.0);
}

// Element i (0-based) of the array at `base`, for the library; NaN past the end.
fn hfi_at(base: u32, len: u32, i: u32) -> vec2<f32> {
    if i < len {
        return hfi_mem[base + i];
    }
    return hfi_nan();
}

fn hfi_set(base: u32, len: u32, i: u32, v: vec2<f32>) {
    if i < len {
        hfi_mem[base + i] = v;
    }
}

// The elements a 1-based index interval may name (rounded half up): their hull, with NaN's where it may
// fall past either end.
fn hfi_elem(base: u32, len: u32, i: vec2<f32>) -> vec2<f32> {
    if hfi_is_nan(i) {
        return hfi_nan();
    }
    let rl = hf_round(i.x);
    let rh = hf_round(i.y);
    let lo = max(rl, 1.0);
    let hi = min(rh, f32(len));
    if lo > hi {
        return select(hfi_nan(), hfi_entire(), hf_is_nan(rl) || hf_is_nan(rh));
    }
    var v = hfi_mem[base + u32(lo) - 1u];
    for (var k = u32(lo); k < u32(hi); k++) {
        v = hfi_hull(v, hfi_mem[base + k]);
    }
    if !(rl >= 1.0) || !(rh <= f32(len)) {
        v = hfi_hull(v, hfi_nan());
    }
    return v;
}

// The elements, 0-based, that an element assignment at the 1-based index interval i may name: [x, y),
// and z = 1 where i names one for certain; x = y where it names none.
fn hfi_elem_range(len: u32, i: vec2<f32>) -> vec3<u32> {
    if hfi_is_nan(i) {
        return vec3<u32>(0u);
    }
    let rl = hf_round(i.x);
    let rh = hf_round(i.y);
    let lo = max(rl, 1.0);
    let hi = min(rh, f32(len));
    if !(lo <= hi) {
        return vec3<u32>(0u);
    }
    return vec3<u32>(u32(lo) - 1u, u32(hi), select(0u, 1u, rl == rh));
}

// An element assignment: a single index takes the value; any element a wider index may name either takes
// it or keeps its own.
fn hfi_set_elem(base: u32, len: u32, i: vec2<f32>, v: vec2<f32>) {
    let k = hfi_elem_range(len, i);
    if k.z == 1u {
        hfi_mem[base + k.x] = v;
        return;
    }
    for (var j = k.x; j < k.y; j++) {
        hfi_mem[base + j] = hfi_hull(hfi_mem[base + j], v);
    }
}

// The library's vertex index (prelude's hf_lib_vertex): only one number names a vertex.
fn hfi_vertex(v: vec2<f32>) -> u32 {
    if v.x != v.y {
        hfi_whole = true;
        return 0x80000000u;
    }
    let k = trunc(v.x);
    if !(k >= 1.0) || !(k <= 16777216.0) {
        return 0x80000000u;
    }
    return (u32(k) - 1u) * 3u;
}
