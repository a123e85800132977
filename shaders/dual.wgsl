// hypercast's dual intervals: the inclusion functions of the model's slope form (`hfd_` names, see
// src/codegen/wgsl.rs, `dual_form`). It follows interval.wgsl, whose functions it builds on.
//
// A dual interval is a vec4<f32>: xy an interval that holds a value over a box (the interval form's
// own), zw a ball (m, r) that holds its slope along the ray through the box, d/dt of F(o + t·d), in
// [m − r, m + r]. The values take the interval prelude's functions; the slopes are balls, whose
// arithmetic is a few multiply-adds with no branch (a software driver's compile time and frame time grow
// with the branches of a form: the first slope form, intervals with the prelude's own checks, made
// lavapipe compile the cup for 32 s instead of 1 s and draw it 6 times slower). Every ball's radius
// takes the rounding of its own arithmetic, a few ulps, so that it holds in exact arithmetic too.
//
// An unknown slope is NaN (hf_nan_v, which the driver can't fold), and every operation carries it on:
// where a function may jump within the box (an undecided branch or comparison, a step function over
// more than one step, an array index that may name several elements) or its slope is unbounded there.
// Robust mode takes a known slope that excludes 0 as proof that F is monotone along the segment
// (shaders/modes/robust.wgsl).

var<private> hfd_mem: array<vec4<f32>, HF_MEM_SIZE>;
var<private> hfd_whole: bool;

fn hfd_unknown() -> vec2<f32> {
    return vec2<f32>(hf_nan_v, hf_nan_v);
}

// Whether a slope ball is known: both numbers finite.
fn hfd_known(s: vec2<f32>) -> bool {
    return !hf_is_nan(s.x) && !hf_is_nan(s.y) && !hf_is_inf(s.x) && !hf_is_inf(s.y);
}

// The ball that holds an interval; unknown for one with an infinite end or NaN for certain.
fn hfd_ball(v: vec2<f32>) -> vec2<f32> {
    let m = 0.5 * v.x + 0.5 * v.y;
    return vec2<f32>(m, (0.5 * v.y - 0.5 * v.x) * (1.0 + 4.0 * HFI_ULP) + abs(m) * (2.0 * HFI_ULP) + HFI_TINY);
}

fn hfd_sadd(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let m = a.x + b.x;
    return vec2<f32>(m, (a.y + b.y) * (1.0 + 4.0 * HFI_ULP) + abs(m) * HFI_ULP + HFI_TINY);
}

fn hfd_sneg(a: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(-a.x, a.y);
}

// The product of two balls: |m_a|·r_b + r_a·|m_b| + r_a·r_b holds every product's distance from m_a·m_b.
fn hfd_smul(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let m = a.x * b.x;
    let r = abs(a.x) * b.y + a.y * abs(b.x) + a.y * b.y;
    return vec2<f32>(m, r * (1.0 + 8.0 * HFI_ULP) + abs(m) * HFI_ULP + HFI_TINY);
}

// Both balls: the one that holds either.
fn hfd_shull(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let h = hfd_ball(vec2<f32>(min(a.x - a.y, b.x - b.y), max(a.x + a.y, b.x + b.y)));
    return select(h, hfd_unknown(), !hfd_known(a) || !hfd_known(b));
}

fn hfd_of(v: vec2<f32>, s: vec2<f32>) -> vec4<f32> {
    return vec4<f32>(v, s);
}

// A value whose slope is unknown.
fn hfd_rough(v: vec2<f32>) -> vec4<f32> {
    return vec4<f32>(v, hfd_unknown());
}

// A value constant over the box.
fn hfd_flat(v: vec2<f32>) -> vec4<f32> {
    return vec4<f32>(v, 0.0, 0.0);
}

// The interval form's literal `vec2<f32>(lo, hi)`: a number of the model.
fn hfd_lit(lo: f32, hi: f32) -> vec4<f32> {
    return vec4<f32>(lo, hi, 0.0, 0.0);
}

fn hfd_entire() -> vec4<f32> {
    return hfd_rough(hfi_entire());
}

fn hfd_nan() -> vec4<f32> {
    return hfd_rough(hfi_nan());
}

fn hfd_c(v: f32) -> vec4<f32> {
    return hfd_flat(hfi_c(v));
}

fn hfd_k(v: f32) -> vec4<f32> {
    return hfd_flat(hfi_k(v));
}

fn hfd_give_up() -> vec4<f32> {
    hfd_whole = true;
    return hfd_entire();
}

// Either value, as where a branch is undecided: nothing is known of the slope across the switch.
fn hfd_hull(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_hull(a.xy, b.xy));
}

fn hfd_and(a: u32, b: u32) -> u32 {
    return hfi_and(a, b);
}

fn hfd_or(a: u32, b: u32) -> u32 {
    return hfi_or(a, b);
}

fn hfd_not(a: u32) -> u32 {
    return hfi_not(a);
}

fn hfd_select(c: u32, t: vec4<f32>, f: vec4<f32>) -> vec4<f32> {
    if c == HFI_YES {
        return t;
    }
    if c == HFI_NO {
        return f;
    }
    return hfd_hull(t, f);
}

fn hfd_value(t: u32) -> vec4<f32> {
    if t == HFI_MAYBE {
        return hfd_rough(hfi_value(t));
    }
    return hfd_flat(hfi_value(t));
}

fn hfd_truth(v: vec4<f32>) -> u32 {
    return hfi_truth(v.xy);
}

fn hfd_lt(a: vec4<f32>, b: vec4<f32>) -> u32 {
    return hfi_lt(a.xy, b.xy);
}

fn hfd_le(a: vec4<f32>, b: vec4<f32>) -> u32 {
    return hfi_le(a.xy, b.xy);
}

fn hfd_eq(a: vec4<f32>, b: vec4<f32>) -> u32 {
    return hfi_eq(a.xy, b.xy);
}

fn hfd_near(a: vec4<f32>, b: vec4<f32>) -> u32 {
    return hfi_near(a.xy, b.xy);
}

fn hfd_cmp(c: u32, a: vec4<f32>, b: vec4<f32>) -> u32 {
    return hfi_cmp(c, a.xy, b.xy);
}

fn hfd_add(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_of(hfi_add(a.xy, b.xy), hfd_sadd(a.zw, b.zw));
}

fn hfd_neg(a: vec4<f32>) -> vec4<f32> {
    return hfd_of(hfi_neg(a.xy), hfd_sneg(a.zw));
}

fn hfd_sub(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_add(a, hfd_neg(b));
}

// (ab)' = a'b + ab'. The slopes take no branch: where a factor is constant its term is 0 (its slope
// is), and where a factor's value is unbounded, so is the product's, which then keeps no slope.
fn hfd_mul(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    let v = hfi_mul(a.xy, b.xy);
    return hfd_of(v, hfd_sadd(hfd_smul(a.zw, hfd_ball(b.xy)), hfd_smul(b.zw, hfd_ball(a.xy))));
}

// (a²)' = 2aa'.
fn hfd_sqr(a: vec4<f32>) -> vec4<f32> {
    return hfd_of(hfi_sqr(a.xy), 2.0 * hfd_smul(a.zw, hfd_ball(a.xy)));
}

// 1/b as a ball, with no branch: unknown where b may be 0 (or is NaN for certain).
fn hfd_recip(b: vec2<f32>) -> vec2<f32> {
    let r = vec2<f32>(hfi_dn(1.0 / b.y, 3.0), hfi_up(1.0 / b.x, 3.0));
    return select(hfd_ball(r), hfd_unknown(), !(b.x > 0.0 || b.y < 0.0) || hfi_is_nan(b));
}

// (a/b)' = (a' − (a/b)·b') / b; a divisor that may be 0 makes both the whole line.
fn hfd_div(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    let v = hfi_div(a.xy, b.xy);
    return hfd_of(v, hfd_smul(hfd_sadd(a.zw, hfd_sneg(hfd_smul(b.zw, hfd_ball(v)))), hfd_recip(b.xy)));
}

// |a| is a or −a where a keeps its sign; across 0 its slopes are those of both.
fn hfd_abs(a: vec4<f32>) -> vec4<f32> {
    let across = vec2<f32>(0.0, (abs(a.z) + a.w) * (1.0 + HFI_ULP));
    let s = select(select(across, hfd_sneg(a.zw), a.y <= 0.0), a.zw, a.x >= 0.0);
    return hfd_of(hfi_abs(a.xy), s);
}

// The value v = f(a), with f' over a's interval: the chain rule.
fn hfd_chain(v: vec2<f32>, fp: vec2<f32>, a: vec4<f32>) -> vec4<f32> {
    return hfd_of(v, hfd_smul(a.zw, hfd_ball(fp)));
}

// (√a)' = 1 / (2√a): unbounded where a may reach 0, where hfi_div gives the whole line.
fn hfd_sqrt(a: vec4<f32>) -> vec4<f32> {
    let v = hfi_sqrt(a.xy);
    return hfd_of(v, hfd_smul(a.zw, 0.5 * hfd_recip(v)));
}

fn hfd_within(v: vec4<f32>, lo: vec4<f32>, hi: vec4<f32>) -> vec4<f32> {
    // The same function, its enclosure cut: its slope is the same.
    return hfd_of(hfi_within(v.xy, lo.xy, hi.xy), v.zw);
}

// An end of an interval is not a function of the point: its slope is unknown.
fn hfd_lo_end(a: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_lo_end(a.xy));
}

fn hfd_hi_end(a: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_hi_end(a.xy));
}

fn hfd_nonneg(a: vec4<f32>) -> vec4<f32> {
    return hfd_of(hfi_nonneg(a.xy), a.zw);
}

fn hfd_exp(a: vec4<f32>) -> vec4<f32> {
    let v = hfi_exp(a.xy);
    return hfd_chain(v, v, a);
}

fn hfd_log(a: vec4<f32>) -> vec4<f32> {
    return hfd_of(hfi_log(a.xy), hfd_smul(a.zw, hfd_recip(a.xy)));
}

fn hfd_sin(a: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_sin(a.xy), hfi_cos(a.xy), a);
}

fn hfd_cos(a: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_cos(a.xy), hfi_neg(hfi_sin(a.xy)), a);
}

// tan' = 1 + tan²; an interval that may hold a pole is the whole line already.
fn hfd_tan(a: vec4<f32>) -> vec4<f32> {
    let v = hfi_tan(a.xy);
    return hfd_chain(v, hfi_add(hfi_c(1.0), hfi_sqr(v)), a);
}

fn hfd_atan(a: vec4<f32>) -> vec4<f32> {
    let fp = hfi_div(hfi_c(1.0), hfi_add(hfi_c(1.0), hfi_sqr(a.xy)));
    return hfd_chain(hfi_atan(a.xy), fp, a);
}

// (C pow b^e)' = e·b^(e−1)·b' for an exponent constant over the box; else unknown.
fn hfd_powf(b: vec4<f32>, e: vec4<f32>) -> vec4<f32> {
    let v = hfi_powf(b.xy, e.xy);
    if e.z == 0.0 && e.w == 0.0 {
        return hfd_chain(v, hfi_mul(e.xy, hfi_powf(b.xy, hfi_sub(e.xy, hfi_c(1.0)))), b);
    }
    return hfd_rough(v);
}

// a/√(a² + b²) at a point, as sign(a)/√(1 + (b/a)²), which neither overflows nor underflows to a wrong
// end; NaN at a = b = 0, where it has no value.
fn hfd_cosine(a: f32, b: f32) -> f32 {
    if a == 0.0 {
        return select(0.0, hf_nan_v, b == 0.0);
    }
    let q = b / a;
    return sign(a) / sqrt(1.0 + q * q);
}

// a/√(a² + b²) over the box a × b, within [-1, 1]: it grows with a, and at either end of a it is
// farthest from 0 where |b| is least and nearest 0 where |b| is most. Each end is good to a few ulps of
// its own size (two divisions and a square root). A cheaper bound from how far each side dominates
// (|a|/|b| and 1 − (|b|/|a|)²) took the cup from 11.2 to 14.1 evaluations a pixel in robust mode, and
// no time off its frames.
fn hfd_ratio(a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let b_lo = select(min(abs(b.x), abs(b.y)), 0.0, b.x <= 0.0 && b.y >= 0.0);
    let b_hi = max(abs(b.x), abs(b.y));
    let lo = hfd_cosine(a.x, select(b_hi, b_lo, a.x < 0.0));
    let hi = hfd_cosine(a.y, select(b_hi, b_lo, a.y > 0.0));
    // An end with no value leaves that end unknown: -1 or 1 there.
    let l = select(hfi_dn(lo, 10.0), -1.0, hf_is_nan(lo));
    let h = select(hfi_up(hi, 10.0), 1.0, hf_is_nan(hi));
    return vec2<f32>(max(l, -1.0), min(h, 1.0));
}

// The language's R-functions. l & r = l + r − √(l² + r²): its partial slopes are the weights 1 − u and
// 1 − w, where (u, w) = (l, r)/ρ, ρ = √(l² + r²), each in [0, 2]; at l = r = 0, where it has none,
// those bounds hold for every difference quotient. Bounding the two weights apart loses that (u, w) is a
// unit vector: where l and r are 0 together (a solid subtracted twice) each may be 0 alone, but not
// both. With slopes a and b of l and r, the slope is a + b − (a·u + b·w), and Cauchy–Schwarz puts it
// between a + b − √(a² + b²) and a + b + √(a² + b²), which grow with a and b, so their least and most
// are at the balls' ends. The slope is in both bounds.
fn hfd_inter(l: vec4<f32>, r: vec4<f32>) -> vec4<f32> {
    let v = hfi_inter(l.xy, r.xy);
    // 1 − u, exact but for the last rounding: 2^-22 covers it in [0, 2].
    let u = hfd_ratio(l.xy, r.xy);
    let w = hfd_ratio(r.xy, l.xy);
    let e = 2.0 * HFI_ULP;
    let wl = hfd_ball(vec2<f32>(1.0 - u.y - e, 1.0 - u.x + e));
    let wr = hfd_ball(vec2<f32>(1.0 - w.y - e, 1.0 - w.x + e));
    let weighed = hfd_sadd(hfd_smul(l.zw, wl), hfd_smul(r.zw, wr));
    let a = vec2<f32>(l.z - l.w, l.z + l.w);
    let b = vec2<f32>(r.z - r.w, r.z + r.w);
    // Each bound's rounding, a few ulps of the terms' size.
    let lo = a.x + b.x - sqrt(a.x * a.x + b.x * b.x) - (abs(a.x) + abs(b.x)) * (8.0 * HFI_ULP);
    let hi = a.y + b.y + sqrt(a.y * a.y + b.y * b.y) + (abs(a.y) + abs(b.y)) * (8.0 * HFI_ULP);
    let cut = vec2<f32>(max(weighed.x - weighed.y, lo), min(weighed.x + weighed.y, hi));
    let s = select(hfd_ball(cut), hfd_unknown(), !hfd_known(weighed) || !hfd_known(l.zw) || !hfd_known(r.zw));
    return hfd_of(v, s);
}

fn hfd_union(l: vec4<f32>, r: vec4<f32>) -> vec4<f32> {
    return hfd_neg(hfd_inter(hfd_neg(l), hfd_neg(r)));
}

fn hfd_diff(l: vec4<f32>, r: vec4<f32>) -> vec4<f32> {
    return hfd_inter(l, hfd_neg(r));
}

// (b^n)' = n·b^(n−1)·b'.
fn hfd_powi(b: vec4<f32>, n: u32) -> vec4<f32> {
    let v = hfi_powi(b.xy, n);
    if n == 0u {
        return hfd_flat(v);
    }
    return hfd_chain(v, hfi_mul(hfi_c(f32(n)), hfi_powi(b.xy, n - 1u)), b);
}

// The language's `^`: for an exponent constant over the box, e·b^(e−1)·b' (hfi_pow's own cases, down
// to the whole line where it gives up); else unknown.
fn hfd_pow(b: vec4<f32>, e: vec4<f32>) -> vec4<f32> {
    let v = hfi_pow(b.xy, e.xy);
    if e.z == 0.0 && e.w == 0.0 && e.x == e.y {
        if e.x == 0.0 {
            return hfd_flat(v);
        }
        return hfd_chain(v, hfi_mul(e.xy, hfi_pow(b.xy, hfi_sub(e.xy, hfi_c(1.0)))), b);
    }
    return hfd_rough(v);
}

fn hfd_mod(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_mod(a.xy, b.xy));
}

// max and min: the side the intervals decide, else the slopes of both (they are continuous).
fn hfd_max(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    let s = select(select(hfd_shull(a.zw, b.zw), a.zw, a.x > b.y), b.zw, b.x >= a.y);
    return select(hfd_of(hfi_max(a.xy, b.xy), s), b, hfi_gives_b(a.xy, b.xy));
}

fn hfd_min(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    let s = select(select(hfd_shull(a.zw, b.zw), a.zw, a.y < b.x), b.zw, b.y <= a.x);
    return select(hfd_of(hfi_min(a.xy, b.xy), s), b, hfi_gives_b(a.xy, b.xy));
}

fn hfd_atan2(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_atan2(a.xy, b.xy));
}

fn hfd_logd(v: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_logd(v.xy), hfi_div(hfi_k(0.4342945), v.xy), v);
}

// asin' = 1/√(1 − v²), acos' its negative: unbounded where v may reach ±1.
fn hfd_arc_slope(v: vec2<f32>) -> vec2<f32> {
    return hfi_div(hfi_c(1.0), hfi_sqrt(hfi_sub(hfi_c(1.0), hfi_sqr(v))));
}

fn hfd_asin(v: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_asin(v.xy), hfd_arc_slope(v.xy), v);
}

fn hfd_acos(v: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_acos(v.xy), hfi_neg(hfd_arc_slope(v.xy)), v);
}

fn hfd_sinh(v: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_sinh(v.xy), hfi_cosh(v.xy), v);
}

fn hfd_cosh(v: vec4<f32>) -> vec4<f32> {
    return hfd_chain(hfi_cosh(v.xy), hfi_sinh(v.xy), v);
}

fn hfd_tanh(v: vec4<f32>) -> vec4<f32> {
    let t = hfi_tanh(v.xy);
    return hfd_chain(t, hfi_sub(hfi_c(1.0), hfi_sqr(t)), v);
}

// A step function: flat where the box stays on one step, else unknown.
fn hfd_step(v: vec2<f32>) -> vec4<f32> {
    if v.x == v.y {
        return hfd_flat(v);
    }
    return hfd_rough(v);
}

fn hfd_sign(v: vec4<f32>) -> vec4<f32> {
    return hfd_step(hfi_sign(v.xy));
}

fn hfd_ceil(v: vec4<f32>) -> vec4<f32> {
    return hfd_step(hfi_ceil(v.xy));
}

fn hfd_floor(v: vec4<f32>) -> vec4<f32> {
    return hfd_step(hfi_floor(v.xy));
}

fn hfd_trunc(v: vec4<f32>) -> vec4<f32> {
    return hfd_step(hfi_trunc(v.xy));
}

fn hfd_cint(v: vec4<f32>) -> vec4<f32> {
    return hfd_step(hfi_cint(v.xy));
}

fn hfd_fmod(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return hfd_rough(hfi_fmod(a.xy, b.xy));
}

// frac is v − trunc(v): v's slope within one step.
fn hfd_frac(v: vec4<f32>) -> vec4<f32> {
    let f = hfi_frac(v.xy);
    if !hfi_is_nan(v.xy) && trunc(v.x) == trunc(v.y) && hfi_finite(v.xy) {
        return hfd_of(f, v.zw);
    }
    return hfd_rough(f);
}

fn hfd_at(base: u32, len: u32, i: u32) -> vec4<f32> {
    if i < len {
        return hfd_mem[base + i];
    }
    return hfd_nan();
}

fn hfd_set(base: u32, len: u32, i: u32, v: vec4<f32>) {
    if i < len {
        hfd_mem[base + i] = v;
    }
}

// One element where the index is one number, else the hull of those it may name (hfi_elem's).
fn hfd_elem(base: u32, len: u32, i: vec4<f32>) -> vec4<f32> {
    let rl = hf_round(i.x);
    if !hfi_is_nan(i.xy) && rl == hf_round(i.y) && rl >= 1.0 && rl <= f32(len) {
        return hfd_mem[base + u32(rl) - 1u];
    }
    let lo = max(rl, 1.0);
    let hi = min(hf_round(i.y), f32(len));
    if hfi_is_nan(i.xy) || !(lo <= hi) {
        return hfd_rough(hfi_elem(base, len, i.xy));
    }
    var v = hfd_mem[base + u32(lo) - 1u].xy;
    for (var k = u32(lo); k < u32(hi); k++) {
        v = hfi_hull(v, hfd_mem[base + k].xy);
    }
    if !(rl >= 1.0) || !(hf_round(i.y) <= f32(len)) {
        v = hfi_hull(v, hfi_nan());
    }
    return hfd_rough(v);
}

// hfi_set_elem's: where the index may name several elements, their slopes are unknown after.
fn hfd_set_elem(base: u32, len: u32, i: vec4<f32>, v: vec4<f32>) {
    let k = hfi_elem_range(len, i.xy);
    if k.z == 1u {
        hfd_mem[base + k.x] = v;
        return;
    }
    for (var j = k.x; j < k.y; j++) {
        hfd_mem[base + j] = hfd_hull(hfd_mem[base + j], v);
    }
}

fn hfd_vertex(v: vec4<f32>) -> u32 {
    if v.x != v.y {
        hfd_whole = true;
        return 0x80000000u;
    }
    return hfi_vertex(v.xy);
}
