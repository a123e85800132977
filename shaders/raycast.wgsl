// hypercast's general mode: GPU ray casting of an FRep model F >= 0 (the paper's §3.2–3.3).
//
// The generated model (prelude, library, `fn hf_model(p: vec3<f32>) -> f32`) and common.wgsl are placed
// before this file. Per pixel: clip the ray to the box, walk it in uniform intervals until F changes sign,
// refine the root with safeguarded Newton and take the normal from central differences; the shading pass
// (shade.wgsl) lights it with two Phong lights. Every loop is bounded by a uniform; the model's own `while`
// loops are capped by `hf_loop_cap()`. The other modes' shaders (shaders/modes/*.wgsl, listed by their
// specs in src/render/modes.rs) follow this file, reuse its helpers and leave the same outputs (`FsOut`).

fn hf_param(i: u32) -> f32 {
    if i < 64u {
        return P.params[i / 4u][i % 4u];
    }
    return 0.0;
}

fn hf_loop_cap() -> u32 {
    return P.counts.y;
}

// 0, from the uniform block: the bound of codegen's chain barriers, loops the driver can't prove empty.
fn hf_zero() -> u32 {
    return P.flags.w;
}

// Where general mode starts along each ray, per tile of RC_TILE² pixels (tiles.wgsl): one texel of
// zero where the tile pass is off.
@group(0) @binding(7) var rc_tiles: texture_2d<u32>;

// The tile texel of a pixel.
fn rc_tile_of(pos: vec4<f32>) -> vec2<u32> {
    return min(vec2<u32>(pos.xy) / RC_TILE, textureDimensions(rc_tiles) - 1u);
}

// The interval evaluations of the pixel's tile in the tile pass, at the tile's first pixel (so that
// each is counted once), else 0.
fn rc_tile_evals(pos: vec4<f32>) -> u32 {
    if all(vec2<u32>(pos.xy) % RC_TILE == vec2<u32>(0u)) {
        return textureLoad(rc_tiles, rc_tile_of(pos), 0).y;
    }
    return 0u;
}

// Dyadic cuts of [lo, hi], nearest first, as robust mode cuts a ray and the tile pass a tile's depth:
// segment `index` of `level` starts at lo + index·w, w = (hi - lo) / 2^level, and the last one ends at
// hi exactly.
fn rc_segment(lo: f32, hi: f32, level: u32, index: u32) -> vec2<f32> {
    let w = (hi - lo) / f32(1u << level);
    let a = lo + f32(index) * w;
    return vec2<f32>(a, select(a + w, hi, index + 1u == (1u << level)));
}

// After a segment proven empty: on to the next one, climbing out of finished second halves; false when
// none is left.
fn rc_segment_next(level: ptr<function, u32>, index: ptr<function, u32>) -> bool {
    while (*index & 1u) == 1u {
        *index = *index >> 1u;
        *level = *level - 1u;
    }
    if *level == 0u {
        return false;
    }
    *index = *index + 1u;
    return true;
}

// Per-pixel counters: F evaluations, and flags (bit 1: a non-finite F was seen, bit 2: a loop hit its cap).
var<private> rc_evals: u32;
var<private> rc_flags: u32;
// The root finder's work: the intervals it walked or split, and its refining iterations (RC_STEPS_SHIFT).
var<private> rc_steps: u32;
var<private> rc_iters: u32;

fn rc_f(p: vec3<f32>) -> f32 {
    rc_evals = rc_evals + 1u;
    let v = hf_model(p);
    if (hf_status & 1u) != 0u {
        rc_flags = rc_flags | RC_LOOP_CAP;
    }
    if (bitcast<u32>(v) & 0x7f800000u) == 0x7f800000u {
        rc_flags = rc_flags | 2u;
    }
    return v;
}

// Inside means F >= 0 and finite: NaN and ±inf count as outside.
fn rc_inside(v: f32) -> bool {
    return (bitcast<u32>(v) & 0x7f800000u) != 0x7f800000u && v >= 0.0;
}

struct Hit {
    t: f32,
    // The box face normal when the solid is clipped by the box, else zero.
    face: vec3<f32>,
    found: bool,
}

// The ray's parameter range inside the box (slab method); empty when x > y.
fn rc_clip(o: vec3<f32>, d: vec3<f32>) -> vec2<f32> {
    let inv = 1.0 / d;
    let a = (P.box_min.xyz - o) * inv;
    let b = (P.box_max.xyz - o) * inv;
    let lo = min(a, b);
    let hi = max(a, b);
    return vec2<f32>(max(max(max(lo.x, lo.y), lo.z), 0.0), min(min(hi.x, hi.y), hi.z));
}

// A hit and the outward normal to shade it with (the box face's when the solid is clipped by the box).
struct Traced {
    hit: Hit,
    n: vec3<f32>,
}

// General mode, with F called from two sites: the walk, and a loop whose turns take Newton's samples and
// then the normal's. Drivers inline the model at every call site, and on a software driver the shader's
// compile time, which the user waits for after every edit, grows with the copies; a single site for the
// walk too made cheap models' frames up to 1.7 times slower on lavapipe (a SIMD rasterizer runs every
// stage's code at every turn, and the walk takes most turns), so the walk keeps its own loop.
fn rc_trace(o: vec3<f32>, d: vec3<f32>, pos: vec4<f32>) -> Traced {
    var out = Traced(Hit(0.0, vec3<f32>(0.0), false), vec3<f32>(0.0));
    let clip = rc_clip(o, d);
    let t0 = clip.x;
    let t1 = clip.y;
    if !(t0 <= t1) {
        return out;
    }
    let step = P.box_min.w;
    // Where the tile pass (tiles.wgsl) proved the ray outside up to: the walk starts at its last sample
    // before that depth, whose F is known to be negative, so it takes the samples it would have taken
    // from the box's entry on. s is the depth along the view direction, t = s / (d · fwd).
    let start = textureLoad(rc_tiles, rc_tile_of(pos), 0).x;
    if start == RC_TILE_NONE {
        return out;
    }
    let t_start = bitcast<f32>(start) / dot(d, P.fwd.xyz);
    var k = u32(max(floor((t_start - t0) / step) - 1.0, 0.0));
    let n = min(u32(ceil((t1 - t0) / step)), P.counts.w);
    if k > n {
        return out;
    }
    // The rows of the model's culled folds that the stretch [wa, wb] of the ray can meet, within the
    // reach of Newton's and the normal's samples (twice the normal's step); the walk culls the next
    // stretch when it passes wb.
    var wa = t0 + f32(k) * step;
    var wb = rc_window(o, d, wa, t1, t1, step);
    // The sample before the first, outside for certain but not taken: should the first be inside,
    // Newton starts in the middle of the bracket (rc_start, with F(ta) unknown).
    var ta = select(t0, wa - step, k > 0u);
    var fa = select(0.0, hf_nan_v, k > 0u);
    var tb = t0;
    var fb = 0.0;
    var found = false;
    // k = 0 is the entry point into the box.
    for (; k <= n; k++) {
        tb = min(t0 + f32(k) * step, t1);
        if tb > wb {
            // From the last sample outside, up to twice as long as the stretch before.
            let span = wb - wa;
            wa = ta;
            wb = rc_window(o, d, wa, min(wa + 2.0 * span, t1), t1, step);
        }
        fb = rc_f(o + d * tb);
        rc_steps = rc_steps + 1u;
        if rc_inside(fb) {
            found = true;
            break;
        }
        ta = tb;
        fa = fb;
    }
    if !found {
        return out;
    }
    out.hit.found = true;
    if k == 0u {
        // Inside where the ray enters: the solid is clipped by the box.
        out.hit.t = t0;
        out.hit.face = rc_entry_face(o, d);
        out.n = out.hit.face;
        return out;
    }
    let h = P.light0_pos.w;
    let iterations = P.counts.x;
    // Safeguarded Newton on [a, b], F(a) outside, F(b) inside: each iteration takes F(t), F(t + h) and
    // F(t - h) (phases 0, 1, 2), at most 3 samples per iteration and one more; at a kink, secants of one
    // sample each. Then the normal's central differences, and the curvature view's samples while it is
    // on (rc_sample_offset): once Newton has converged, in the ray's frame, where Newton's last three
    // samples are three of them; else along the axes, those of `rc_normal`.
    var a = ta;
    var b = tb;
    // F at the bracket's ends (unknown at a while fa is NaN) and, for the Illinois rule, which end the
    // last turn moved (1: a, 2: b).
    var f_lo = fa;
    var f_hi = fb;
    var moved = 0u;
    var t = rc_start(ta, fa, tb, fb);
    var ft = 0.0;
    var fp = 0.0;
    var phase = 0u;
    var i = 0u;
    var guard = 0u;
    var newton = true;
    // Whether secants have taken over from Newton (see below).
    var bracketing = false;
    // Whether the normal shares Newton's last samples along the ray, and the frame its samples are
    // taken in: the axes, or then d and two directions across it (`rc_ray_frame`).
    var sharing = false;
    var frame = rc_axes();
    // The sample before at phase 0.
    var tq = 0.0;
    var fq = 0.0;
    var p = vec3<f32>(0.0);
    var g = vec3<f32>(0.0);
    k = 0u;
    for (var turn = 0u; turn < 3u * iterations + 1u + rc_sample_count(); turn++) {
        var q = p;
        if newton {
            var s = t;
            if phase == 1u {
                s = t + h;
            } else if phase == 2u {
                s = t - h;
            }
            q = o + d * s;
        } else {
            q = p + rc_sample_offset(rc_shared_index(k, sharing), h, frame);
        }
        let v = rc_f(q);
        if !newton {
            let j = rc_shared_index(k, sharing);
            rc_keep_sample(j, v);
            if j < 6u {
                g[j >> 1u] += select(-v, v, (j & 1u) == 0u);
            }
            k++;
            if k == rc_shared_count(sharing) {
                break;
            }
            continue;
        }
        var done = false;
        if phase == 0u {
            rc_iters = rc_iters + 1u;
            ft = v;
            if i >= iterations || abs(ft) < P.box_max.w {
                done = true;
            } else {
                // The Illinois rule: an end kept twice in a row has its F halved, so that the next
                // secant moves it too.
                if rc_inside(ft) {
                    b = t;
                    f_hi = ft;
                    if moved == 2u {
                        f_lo *= 0.5;
                    }
                    moved = 2u;
                } else {
                    a = t;
                    f_lo = ft;
                    if moved == 1u {
                        f_hi *= 0.5;
                    }
                    moved = 1u;
                }
                if bracketing {
                    // The secant through this sample and the one before where it falls inside the
                    // bracket (exact on a kink's straight sides, when both lie on one), else the
                    // Illinois secant through the bracket's ends.
                    var next = rc_start(a, f_lo, b, f_hi);
                    let secant = rc_line_root(t, ft, tq, fq);
                    if secant > a && secant < b {
                        next = secant;
                    }
                    // Only a secant through two samples within h tells how far the root is: one
                    // through far samples averages F's slope over them, and near a tangent its
                    // short step stopped short of the root.
                    done = abs(next - t) < rc_newton_tol(t, h) && abs(t - tq) <= h;
                    tq = t;
                    fq = ft;
                    t = next;
                    i++;
                } else {
                    tq = t;
                    fq = ft;
                    phase = 1u;
                }
            }
        } else if phase == 1u {
            fp = v;
            phase = 2u;
        } else {
            var step = rc_newton_step(t, ft, fp, v, h, a, b);
            // Where F has a kink at the root, as where one solid is subtracted twice (R-functions of
            // two zeros), central differences average the slopes of its sides, and Newton converges
            // only linearly, three samples a turn: then secants take over, one sample a turn (below,
            // at phase 0). A kink within h of t shows as one-sided slopes that disagree: the line
            // through t and its neighbour on the same side of the root is that side's own, and its
            // root is near.
            let s_plus = fp - ft;
            let s_minus = ft - v;
            if !step.done && abs(s_plus - s_minus) > 0.25 * max(abs(s_plus), abs(s_minus)) {
                let inside = rc_inside(ft);
                let tn = select(t - h, t + h, rc_inside(fp) == inside);
                let fn_ = select(v, fp, rc_inside(fp) == inside);
                let kink = rc_line_root(t, ft, tn, fn_);
                if kink > a && kink < b {
                    step = NewtonStep(kink, false);
                    bracketing = true;
                }
            }
            done = step.done;
            if done {
                // Converged: the normal is taken around this t, in the ray's frame, where F(t) and
                // F(t ± h·d) are its samples 6, 0 and 1 already (t moves by under a thousandth of h,
                // far less than the differences' own error), so only those across the ray are taken.
                sharing = true;
                p = o + d * t;
                frame = rc_ray_frame(d);
                g.x = fp - v;
                rc_samples[0] = fp;
                rc_samples[1] = v;
                rc_samples[6] = ft;
            }
            t = step.t;
            i++;
            phase = 0u;
        }
        guard++;
        if done || guard > 3u * iterations {
            out.hit.t = t;
            if !sharing {
                p = o + d * t;
            }
            newton = false;
        }
    }
    out.n = rc_gradient_normal(frame.e0 * g.x + frame.e1 * g.y + frame.e2 * g.z, d);
    return out;
}

// An orthonormal frame the normal's and curvature's samples are taken in (rc_sample_offset).
struct Frame3 {
    e0: vec3<f32>,
    e1: vec3<f32>,
    e2: vec3<f32>,
}

fn rc_axes() -> Frame3 {
    return Frame3(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), vec3<f32>(0.0, 0.0, 1.0));
}

// The unit vector d and two across it (Duff et al., "Building an Orthonormal Basis, Revisited", 2017:
// no division by a vanishing component). Central differences in it are as exact, to second order, as
// along the axes, and the mean curvature does not depend on the frame.
fn rc_ray_frame(d: vec3<f32>) -> Frame3 {
    let sign = select(-1.0, 1.0, d.z >= 0.0);
    let a = -1.0 / (sign + d.z);
    let b = d.x * d.y * a;
    return Frame3(
        d,
        vec3<f32>(1.0 + sign * d.x * d.x * a, sign * b, -sign * d.x),
        vec3<f32>(b, sign + d.y * d.y * a, -d.y),
    );
}

fn rc_frame_axis(f: Frame3, i: u32) -> vec3<f32> {
    return select(select(f.e2, f.e1, i == 1u), f.e0, i == 0u);
}

// The k-th sample the normal's loop takes: all of `rc_sample_offset`'s in turn, or, sharing Newton's
// samples 0, 1 and 6, the others (2 to 5, then 7 on).
fn rc_shared_index(k: u32, sharing: bool) -> u32 {
    if !sharing {
        return k;
    }
    return select(k + 3u, k + 2u, k < 4u);
}

// How many samples the normal's loop takes: 4 or 16 of the 6 or 19 when it shares Newton's 3.
fn rc_shared_count(sharing: bool) -> u32 {
    let all = rc_sample_count();
    return select(all, all - select(2u, 3u, all > 6u), sharing);
}

// Culls the model's folds for the stretch [a, b] of the ray, halving it (down to two steps) while a
// list overflows: a fold whose list overflows runs every row, and a software driver ends all of an
// invocation's loops after 65,535 turns in all. Returns the stretch's end. Where the solid is dense
// the first hit is near, and a short stretch holds it.
fn rc_window(o: vec3<f32>, d: vec3<f32>, a: f32, b: f32, t1: f32, step: f32) -> f32 {
    var e = b;
    loop {
        if hf_cull(o, d, a, e, 2.0 * P.light0_pos.w) || e - a <= 2.0 * step {
            break;
        }
        e = a + 0.5 * (e - a);
    }
    return min(e, t1);
}

// Newton's first iterate on [ta, tb]: the secant through the bracket when both ends are finite, else the
// middle.
fn rc_start(ta: f32, fa: f32, tb: f32, fb: f32) -> f32 {
    var t = 0.5 * (ta + tb);
    if rc_inside(fb) && (bitcast<u32>(fa) & 0x7f800000u) != 0x7f800000u && fb != fa {
        t = clamp(rc_line_root(ta, fa, tb, fb), ta, tb);
    }
    return t;
}

// Where the line through (ta, fa) and (tb, fb) crosses zero.
fn rc_line_root(ta: f32, fa: f32, tb: f32, fb: f32) -> f32 {
    return ta - fa * (tb - ta) / (fb - fa);
}

// The next iterate, and whether the iteration has converged.
struct NewtonStep {
    t: f32,
    done: bool,
}

// A step short enough to stop after: under a thousandth of the normal's step (a millionth of the box's
// diagonal by default) or about 8 ulps of t. |F| rarely falls below the tolerance in f32, and without
// this every hit took all its iterations.
fn rc_newton_tol(t: f32, h: f32) -> f32 {
    return max(1e-3 * h, 1e-6 * abs(t));
}

// One safeguarded Newton step from t with F(t), F(t + h) and F(t - h) in the bracket [a, b]. A converged
// step may land just past an end of the bracket, where t itself was a turn ago: rounding, so it is
// clamped into it (bisecting there instead sent t back to the bracket's middle, and took 43% of the
// cup's hits through all their iterations). A longer step that leaves the bracket, or a vanishing
// derivative, bisects.
fn rc_newton_step(t: f32, ft: f32, fp: f32, fm: f32, h: f32, a: f32, b: f32) -> NewtonStep {
    let df = (fp - fm) / (2.0 * h);
    let tn = t - ft / df;
    if df != 0.0 && abs(tn - t) < rc_newton_tol(t, h) {
        return NewtonStep(clamp(tn, a, b), true);
    }
    if !(df != 0.0) || !(tn > a && tn < b) {
        return NewtonStep(0.5 * (a + b), false);
    }
    return NewtonStep(tn, false);
}

// The outward normal at p from central differences, for the modes whose hit comes from elsewhere (general
// mode takes the same samples inside `rc_trace`).
fn rc_normal(p: vec3<f32>, d: vec3<f32>) -> vec3<f32> {
    let e = P.light0_pos.w;
    // Central differences, in the order x+, x-, y+, y-, z+, z-.
    var g = vec3<f32>(0.0);
    for (var k = 0u; k < rc_sample_count(); k++) {
        let v = rc_f(p + rc_sample_offset(k, e, rc_axes()));
        rc_keep_sample(k, v);
        if k < 6u {
            g[k >> 1u] += select(-v, v, (k & 1u) == 0u);
        }
    }
    return rc_gradient_normal(g, d);
}

// F grows inwards, so the outward normal is -grad F; a vanishing or non-finite gradient faces the ray.
fn rc_gradient_normal(g: vec3<f32>, d: vec3<f32>) -> vec3<f32> {
    let l = length(g);
    if !(l > 0.0) || (bitcast<u32>(l) & 0x7f800000u) == 0x7f800000u {
        return -d;
    }
    return -g / l;
}

// The normal to shade a hit with: the box face's when the solid is clipped by the box, else F's.
fn rc_hit_normal(r: Ray, hit: Hit) -> vec3<f32> {
    if !hit.found || dot(hit.face, hit.face) != 0.0 {
        return hit.face;
    }
    return rc_normal(r.o + r.d * hit.t, r.d);
}

// What the model's pass leaves for the shading pass (shade.wgsl): the normal's bits, and the statistics
// (common.wgsl).
struct FsOut {
    @location(0) surface: vec4<u32>,
    @location(1) stats: vec4<u32>,
}

// The outward normal of the box face a ray enters through.
fn rc_entry_face(o: vec3<f32>, d: vec3<f32>) -> vec3<f32> {
    let inv = 1.0 / d;
    let lo = min((P.box_min.xyz - o) * inv, (P.box_max.xyz - o) * inv);
    if lo.x >= lo.y && lo.x >= lo.z {
        return vec3<f32>(-sign(d.x), 0.0, 0.0);
    }
    if lo.y >= lo.z {
        return vec3<f32>(0.0, -sign(d.y), 0.0);
    }
    return vec3<f32>(0.0, 0.0, -sign(d.z));
}

// What a pixel leaves once its hit (or miss) and the normal there are known: the same for every mode, so
// that their images compare pixel for pixel.
fn rc_finish(hit: Hit, n: vec3<f32>) -> FsOut {
    var out: FsOut;
    var depth = -1.0;
    if hit.found {
        depth = hit.t;
        rc_flags = rc_flags | RC_HIT;
        out.surface = vec4<u32>(bitcast<vec3<u32>>(n), 0u);
    }
    if hit.found && P.texture.x == TX_CURVATURE {
        out.surface.w = bitcast<u32>(rc_curvature(P.light0_pos.w));
    }
    let work = (min(rc_steps, 0xffffu) << RC_STEPS_SHIFT) | (min(rc_iters, 0xffu) << RC_ITERS_SHIFT);
    out.stats = vec4<u32>(rc_evals, rc_flags | work, bitcast<u32>(depth), 0u);
    return out;
}

// The samples around a hit that the normal takes (k < 6: +e0, -e0, +e1, -e1, +e2, -e2 of its frame,
// the axes x, y, z or the ray's) and, while the curvature view is on, the Hessian's too (k = 6: the
// hit; 7 to 18: the mixed pairs e0e1, e0e2, e1e2, each at ++, +-, -+, --). They are taken in the loops
// that take the normal's, so that F's code is not inlined at one more site, which a software driver's
// compile time grows with.
var<private> rc_samples: array<f32, 19>;

fn rc_sample_count() -> u32 {
    return select(6u, 19u, P.texture.x == TX_CURVATURE);
}

fn rc_sample_offset(k: u32, h: f32, f: Frame3) -> vec3<f32> {
    if k < 6u {
        return select(-h, h, (k & 1u) == 0u) * rc_frame_axis(f, k >> 1u);
    }
    if k == 6u {
        return vec3<f32>(0.0);
    }
    let m = (k - 7u) >> 2u;
    let i = select(0u, 1u, m == 2u);
    let j = select(2u, 1u, m == 0u);
    return select(h, -h, ((k - 7u) & 2u) != 0u) * rc_frame_axis(f, i)
        + select(h, -h, ((k - 7u) & 1u) != 0u) * rc_frame_axis(f, j);
}

// Keeps sample k's value; the Hessian's samples are the view's, not the method's, and are not counted.
fn rc_keep_sample(k: u32, v: f32) {
    rc_samples[k] = v;
    if k >= 6u {
        rc_evals = rc_evals - 1u;
    }
}

// Mean curvature from the samples at step h: (g·H·g − |g|² tr H) / (2|g|³), positive where the solid
// is convex (F grows inwards); 0 where the gradient vanishes or no samples were taken (a box face).
fn rc_curvature(h: f32) -> f32 {
    let f = rc_samples;
    let g = vec3<f32>(f[0] - f[1], f[2] - f[3], f[4] - f[5]) / (2.0 * h);
    let d = vec3<f32>(f[0] + f[1], f[2] + f[3], f[4] + f[5]) - 2.0 * f[6];
    let hd = d / (h * h);
    let q = 1.0 / (4.0 * h * h);
    let hxy = (f[7] - f[8] - f[9] + f[10]) * q;
    let hxz = (f[11] - f[12] - f[13] + f[14]) * q;
    let hyz = (f[15] - f[16] - f[17] + f[18]) * q;
    let hg = vec3<f32>(
        hd.x * g.x + hxy * g.y + hxz * g.z,
        hxy * g.x + hd.y * g.y + hyz * g.z,
        hxz * g.x + hyz * g.y + hd.z * g.z,
    );
    let l = length(g);
    let k = (dot(g, hg) - l * l * (hd.x + hd.y + hd.z)) / (2.0 * l * l * l);
    return select(0.0, k, l > 0.0 && k == k);
}

// What every entry point does first: the per-invocation state, and the pixel's ray.
fn rc_begin(pos: vec4<f32>) -> Ray {
    hf_nan_v = bitcast<f32>(P.counts.z);
    rc_evals = 0u;
    rc_flags = 0u;
    rc_steps = 0u;
    rc_iters = 0u;
    return rc_ray(pos);
}

// General mode: interval walk, Newton, central differences.
@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> FsOut {
    let r = rc_begin(pos);
    let traced = rc_trace(r.o, r.d, pos);
    let tile = rc_tile_evals(pos);
    rc_evals = rc_evals + tile;
    var out = rc_finish(traced.hit, traced.n);
    out.stats.w = tile;
    return out;
}
