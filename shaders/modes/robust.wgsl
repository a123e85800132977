// hypercast: robust mode, after common.wgsl and raycast.wgsl (its spec: src/render/modes.rs).
//
// The clipped ray [t0, t1] is cut into dyadic segments, nearest first: segment i of level k is
// [t0 + i·w/2^k, t0 + (i + 1)·w/2^k]. The model's slope form (`hfd_model`, dual.wgsl) bounds F over the
// box around a segment, and F's slope along the ray: entirely < 0 (or NaN for certain) skips it, entirely
// >= 0 is a hit at its start. A slope that excludes 0 makes F monotone there, and F's value at the end
// where it is greatest decides the segment: below 0, it is skipped; else F rises through its one root
// there. Anything else splits it, down to the final length, where it counts as a hit. The walk is
// stackless: after a skipped segment, climb while it is the second half of its parent, then step to the
// next one. Every segment before a hit was proven outside, so no inside run of at least the final length
// is missed, and a hit is never behind the first inside point. Newton on the dual's slope then places a
// rising segment's root, with the normal from the slopes; point samples place the hit inside a last
// segment, by bisection, as general mode's Newton does inside its bracket.

// Interval evaluations of this pixel (the statistics' w).
var<private> rb_ievals: u32;

// What the next turn of fs_robust's loop evaluates.
const RB_SEGMENT: u32 = 0u;
// F at the segment's end (rising) or start (falling, or rising from the ray's entry).
const RB_END: u32 = 1u;
const RB_START: u32 = 2u;
const RB_NEWTON: u32 = 3u;
// The slopes across the ray at the root, for the normal.
const RB_ACROSS1: u32 = 4u;
const RB_ACROSS2: u32 = 5u;
const RB_DONE: u32 = 6u;

// Robust mode: the walk over dyadic segments, Newton where F is proven monotone, the normal from the
// slopes; else bisection inside the last segment and central differences.
@fragment
fn fs_robust(@builtin(position) pos: vec4<f32>) -> FsOut {
    let r = rc_begin(pos);
    let o = r.o;
    let d = r.d;
    rb_ievals = 0u;
    var hit = Hit(0.0, vec3<f32>(0.0), false);
    // The gradient at the hit where Newton found it, else a NaN: then central differences.
    var grad = vec3<f32>(hf_nan_v);
    let clip = rc_clip(o, d);
    let t0 = clip.x;
    let t1 = clip.y;
    // The hit is proven (F >= 0 over its whole segment), or placed by Newton: no bisection after.
    var placed = false;
    var ta = t0;
    var tb = t1;
    if t0 <= t1 {
        // Rows of culled folds that can't reach the ray are left out: F keeps its sign along the ray,
        // and the interval over each segment's box still holds F on the segment.
        hf_cull(o, d, t0, t1, 2.0 * P.light0_pos.w);
        let span = t1 - t0;
        // The final length, and the deepest level: no deeper than the final length needs, nor than
        // f32 and the u32 index can tell apart.
        let final_len = max(bitcast<f32>(P.flags.z), span * 1e-7);
        let deepest = min(u32(ceil(log2(max(span / final_len, 1.0)))), 24u);
        let h = P.light0_pos.w;
        var level = 0u;
        var index = 0u;
        var state = RB_SEGMENT;
        // Whether the segment rises (else it falls, at RB_START), and its mean slope.
        var rising = false;
        var slope = 0.0;
        // Newton's bracket, iterate and turns; the root's point and slope along the ray.
        var a = 0.0;
        var b = 0.0;
        var t = 0.0;
        var turns = 0u;
        var p = vec3<f32>(0.0);
        var along = 0.0;
        var across = 0.0;
        let frame = rc_ray_frame(d);
        // One evaluation of the slope form a turn, at its one call site: a software driver inlines F's
        // code at every site, and its compile time grows with them (six sites took lavapipe 60 s for
        // the stand, against 2.7 s for the interval walk).
        // A segment takes at most three turns (itself, and F at its start and end), Newton its own.
        for (var turn = 0u; turn < 3u * P.flags.y + P.counts.x + 3u && state != RB_DONE; turn++) {
            if state == RB_SEGMENT && rc_steps >= P.flags.y {
                // Out of steps before the walk was done: the rest of the ray may hold the surface, and
                // robust mode does not miss. The hit is the next segment, the first not proven empty;
                // the pixel is flagged.
                rc_flags = rc_flags | RC_ROBUST_CAP;
                let seg = rc_segment(t0, t1, level, index);
                ta = seg.x;
                tb = seg.y;
                hit = Hit(ta, vec3<f32>(0.0), true);
                break;
            }
            var lo_t = ta;
            var hi_t = tb;
            var seed = d;
            if state == RB_SEGMENT {
                let seg = rc_segment(t0, t1, level, index);
                ta = seg.x;
                tb = seg.y;
                lo_t = ta;
                hi_t = tb;
            } else if state == RB_END {
                lo_t = tb;
            } else if state == RB_START {
                hi_t = ta;
            } else if state == RB_NEWTON {
                lo_t = t;
                hi_t = t;
            } else {
                seed = select(frame.e2, frame.e1, state == RB_ACROSS1);
            }
            // The box around the ray from o + d·lo_t to o + d·hi_t, widened for the rounding of those
            // two points (a few ulps of their size); a point of its own for the slopes across the ray.
            var lo = o + d * lo_t;
            var hi = o + d * hi_t;
            if state >= RB_ACROSS1 {
                lo = p;
                hi = p;
            }
            let e = (max(abs(lo), abs(hi)) + abs(o)) * (4.0 * HFI_ULP) + HFI_TINY;
            let f = hfd_model(min(lo, hi) - e, max(lo, hi) + e, seed);
            rc_evals = rc_evals + 1u;
            var outside = false;
            if state == RB_SEGMENT {
                rb_ievals = rb_ievals + 1u;
                rc_steps = rc_steps + 1u;
                outside = hfi_is_nan(f.xy) || f.y < 0.0;
                let known = !outside && hfi_finite(f.xy) && hfd_known(f.zw);
                if !outside && f.x >= 0.0 {
                    hit = Hit(ta, vec3<f32>(0.0), true);
                    placed = true;
                    state = RB_DONE;
                } else if known && (f.z - f.w > 0.0 || f.z + f.w < 0.0) {
                    // A slope that excludes 0 proves F monotone along the segment, so its values lie
                    // between those at its ends: one more sample at the end where F is greatest
                    // decides it, where halving would go on down to the final length. Falling, that is
                    // ta, which the segment before this one proved outside (its box holds o + d·ta,
                    // rounding and all), unless ta is where the ray enters the box. Rising from the
                    // entry, F there is needed too: the solid may be clipped by the box.
                    rising = f.z - f.w > 0.0;
                    slope = f.z;
                    if ta > t0 {
                        outside = !rising;
                        state = RB_END;
                    } else {
                        state = RB_START;
                    }
                } else if !outside {
                    if level >= deepest {
                        hit = Hit(ta, vec3<f32>(0.0), true);
                        state = RB_DONE;
                    } else {
                        level = level + 1u;
                        index = index * 2u;
                    }
                }
            } else if state == RB_START {
                rb_ievals = rb_ievals + 1u;
                if f.y < 0.0 {
                    // Outside at ta: falling, the whole segment is; rising, its end decides.
                    outside = !rising;
                    state = RB_END;
                } else {
                    // Inside, or within rounding of the surface, where the ray enters the box.
                    hit = Hit(ta, vec3<f32>(0.0), true);
                    placed = f.x >= 0.0;
                    state = RB_DONE;
                }
            } else if state == RB_END {
                rb_ievals = rb_ievals + 1u;
                if f.y < 0.0 {
                    outside = true;
                } else {
                    // F rises through its one root in the segment: Newton's iteration on the dual's
                    // own slope, kept inside the bracket (bisecting where a step would leave it), from
                    // the line through F(tb) with the segment's mean slope.
                    a = ta;
                    b = tb;
                    t = clamp(tb - 0.5 * (f.x + f.y) / slope, a, b);
                    if hf_is_nan(t) {
                        t = 0.5 * (a + b);
                    }
                    state = RB_NEWTON;
                }
            } else if state == RB_NEWTON {
                rc_iters = rc_iters + 1u;
                turns = turns + 1u;
                let ft = 0.5 * (f.x + f.y);
                along = f.z;
                if rc_inside(ft) {
                    b = t;
                } else {
                    a = t;
                }
                let tn = t - ft / along;
                // It stops as general mode's Newton does.
                let done = abs(tn - t) < rc_newton_tol(t, h) || abs(ft) < P.box_max.w;
                if done || turns >= P.counts.x {
                    let at = t;
                    t = clamp(tn, a, b);
                    if hf_is_nan(t) || !done {
                        t = at;
                    }
                    hit = Hit(t, vec3<f32>(0.0), true);
                    placed = true;
                    // The slopes across the ray, at the root; along it, Newton's last (t moved by
                    // under its tolerance). The curvature view takes central differences instead.
                    p = o + d * t;
                    state = select(RB_ACROSS1, RB_DONE, P.texture.x == TX_CURVATURE || !done);
                } else {
                    t = select(0.5 * (a + b), tn, tn > a && tn < b);
                }
            } else if state == RB_ACROSS1 {
                across = f.z;
                state = RB_ACROSS2;
            } else {
                grad = frame.e0 * along + frame.e1 * across + frame.e2 * f.z;
                state = RB_DONE;
            }
            if outside {
                // Outside for certain: on to the next segment.
                state = RB_SEGMENT;
                if !rc_segment_next(&level, &index) {
                    state = RB_DONE;
                }
            }
        }
        if hit.found && !placed {
            if hit.t == t0 && rc_inside(rc_f(o + d * t0)) {
                // Inside where the ray enters: the solid is clipped by the box.
                hit.face = rc_entry_face(o, d);
            } else {
                // The first inside sample of the last segment, then bisection between it and the
                // outside before it. No inside sample: the segment's start, where the intervals put it.
                var a = ta;
                var b = tb;
                var inside = false;
                for (var k = 0u; k <= 8u; k++) {
                    rc_iters = rc_iters + 1u;
                    let t = ta + (tb - ta) * f32(k) / 8.0;
                    if rc_inside(rc_f(o + d * t)) {
                        b = t;
                        inside = true;
                        break;
                    }
                    a = t;
                }
                if inside {
                    // Down to Newton's tolerance in general mode (a thousandth of the normal's step, or
                    // about 8 ulps of t): halving further moved t by less than f32 can show.
                    for (var k = 0u; k < P.counts.x && b - a >= rc_newton_tol(b, P.light0_pos.w); k++) {
                        rc_iters = rc_iters + 1u;
                        let m = 0.5 * (a + b);
                        if rc_inside(rc_f(o + d * m)) {
                            b = m;
                        } else {
                            a = m;
                        }
                    }
                    hit.t = b;
                }
            }
        } else if hit.found && hit.t == t0 && hf_is_nan(grad.x) {
            // Proven inside where the ray enters (F >= 0 over the first segment or at the entry).
            hit.face = rc_entry_face(o, d);
        }
    }
    var n = rc_gradient_normal(grad, d);
    if !hit.found || dot(hit.face, hit.face) != 0.0 || hf_is_nan(grad.x + grad.y + grad.z) {
        n = rc_hit_normal(r, hit);
    }
    var out = rc_finish(hit, n);
    out.stats.w = rb_ievals;
    return out;
}
