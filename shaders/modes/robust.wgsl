// hypercast: robust mode, after common.wgsl and raycast.wgsl (its spec: src/render/modes.rs).
//
// The clipped ray [t0, t1] is cut into dyadic segments, nearest first: segment i of level k is
// [t0 + i·w/2^k, t0 + (i + 1)·w/2^k]. The model's interval form (`hfi_model`) bounds F over the box
// around a segment: entirely < 0 (or NaN for certain) skips it, entirely >= 0 is a hit at its start,
// anything else splits it, down to the final length, where it counts as a hit. The walk is stackless:
// after a skipped segment, climb while it is the second half of its parent, then step to the next one.
// Every segment before a hit was proven outside, so no inside run of at least the final length is
// missed, and a hit is never behind the first inside point. Point samples then place the hit inside its
// last segment, by bisection, as general mode's Newton does inside its bracket.

// Interval evaluations of this pixel (the statistics' w).
var<private> rb_ievals: u32;

// F's interval over the box around the ray from o + d·ta to o + d·tb, widened for the rounding of those
// two points (a few ulps of their size).
fn rb_fi(o: vec3<f32>, d: vec3<f32>, ta: f32, tb: f32) -> vec2<f32> {
    rc_evals = rc_evals + 1u;
    rb_ievals = rb_ievals + 1u;
    let a = o + d * ta;
    let b = o + d * tb;
    let lo = min(a, b);
    let hi = max(a, b);
    let e = (max(abs(lo), abs(hi)) + abs(o)) * (4.0 * HFI_ULP) + HFI_TINY;
    return hfi_model(lo - e, hi + e);
}

struct Segment {
    ta: f32,
    tb: f32,
    // The hit is proven: F >= 0 over the whole segment.
    sure: bool,
    found: bool,
}

// The first segment that may hold surface, or none.
fn rb_walk(o: vec3<f32>, d: vec3<f32>, t0: f32, t1: f32) -> Segment {
    let span = t1 - t0;
    // The final length, and the deepest level: no deeper than the final length needs, nor than f32 and
    // the u32 index can tell apart.
    let final_len = max(bitcast<f32>(P.flags.z), span * 1e-7);
    let deepest = min(u32(ceil(log2(max(span / final_len, 1.0)))), 24u);
    var level = 0u;
    var index = 0u;
    for (var step = 0u; step < P.flags.y; step++) {
        rc_steps = rc_steps + 1u;
        let seg = rc_segment(t0, t1, level, index);
        let ta = seg.x;
        let tb = seg.y;
        let f = rb_fi(o, d, ta, tb);
        if hfi_is_nan(f) || f.y < 0.0 {
            // Outside for certain: on to the next segment.
            if !rc_segment_next(&level, &index) {
                return Segment(t0, t1, false, false);
            }
        } else if f.x >= 0.0 {
            return Segment(ta, tb, true, true);
        } else if level >= deepest {
            return Segment(ta, tb, false, true);
        } else {
            level = level + 1u;
            index = index * 2u;
        }
    }
    // Out of steps before the walk was done: the rest of the ray may hold the surface, and robust mode
    // does not miss. The hit is the next segment, the first not proven empty; the pixel is flagged.
    rc_flags = rc_flags | RC_ROBUST_CAP;
    let w = span / f32(1u << level);
    let ta = t0 + f32(index) * w;
    return Segment(ta, min(ta + w, t1), false, true);
}

// Robust mode: interval subdivision of the ray, bisection inside the last segment, central differences.
@fragment
fn fs_robust(@builtin(position) pos: vec4<f32>) -> FsOut {
    let r = rc_begin(pos);
    rb_ievals = 0u;
    var hit = Hit(0.0, vec3<f32>(0.0), false);
    let clip = rc_clip(r.o, r.d);
    if clip.x <= clip.y {
        // Rows of culled folds that can't reach the ray are left out: F keeps its sign along the ray,
        // and the interval over each segment's box still holds F on the segment.
        hf_cull(r.o, r.d, clip.x, clip.y, 2.0 * P.light0_pos.w);
        let s = rb_walk(r.o, r.d, clip.x, clip.y);
        if s.found {
            hit = Hit(s.ta, vec3<f32>(0.0), true);
            if s.ta == clip.x && rc_inside(rc_f(r.o + r.d * s.ta)) {
                // Inside where the ray enters: the solid is clipped by the box.
                hit.face = rc_entry_face(r.o, r.d);
            } else if !s.sure {
                // The first inside sample of the segment, then bisection between it and the outside
                // before it. No inside sample: the segment's start, where the intervals put it.
                var a = s.ta;
                var b = s.tb;
                var inside = false;
                for (var k = 0u; k <= 8u; k++) {
                    rc_iters = rc_iters + 1u;
                    let t = s.ta + (s.tb - s.ta) * f32(k) / 8.0;
                    if rc_inside(rc_f(r.o + r.d * t)) {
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
                        if rc_inside(rc_f(r.o + r.d * m)) {
                            b = m;
                        } else {
                            a = m;
                        }
                    }
                    hit.t = b;
                }
            }
        }
    }
    var out = rc_finish(hit, rc_hit_normal(r, hit));
    out.stats.w = rb_ievals;
    return out;
}
