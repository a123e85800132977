// hypercast: the tile pass, before general mode's pass (after common.wgsl and raycast.wgsl).
//
// One invocation per tile of RC_TILE × RC_TILE pixels. The rays through the tile's pixel centres, cut at
// two depths s (along the view direction), form a slab of the tile's frustum. A point of that slab is
// multilinear in the pixel's (u, v) and in s, so its box is the box of the slab's eight corners: that
// box, within the model's box, is where the model's interval form (`hfi_model`) bounds F. The slab
// [s_lo, s_hi] that spans the model's box is cut dyadically, nearest first, as robust mode cuts a ray:
// a slab where F < 0 for certain is skipped, any other is split down to the last level. The start of
// the first slab left is the tile's start: every ray of the tile is outside before it, so general
// mode's walk begins there, at the same samples it would have taken, and draws the same image.

const RC_TILE: u32 = 4u;
// The last level's slabs: the span over 2^RC_TILE_LEVELS.
const RC_TILE_LEVELS: u32 = 10u;
// A bound on the slabs one tile tests.
const RC_TILE_STEPS: u32 = 384u;

// The point of the camera ray through the image point (u, v) (rc_ray's coordinates) at depth s.
fn rc_tile_point(u: f32, v: f32, s: f32) -> vec3<f32> {
    let offset = u * P.right.xyz + v * P.up.xyz;
    if P.eye.w > 0.0 {
        return P.eye.xyz + P.eye.w * offset + s * P.fwd.xyz;
    }
    return P.eye.xyz + s * (P.fwd.xyz + P.right.w * offset);
}

// F's interval over the tile's slab [sa, sb] within the model's box; empty for certain as (-1, -1).
fn rc_tile_fi(uv: vec4<f32>, sa: f32, sb: f32) -> vec2<f32> {
    var lo = vec3<f32>(3.4e38);
    var hi = vec3<f32>(-3.4e38);
    for (var c = 0u; c < 8u; c++) {
        let u = select(uv.x, uv.z, (c & 1u) != 0u);
        let v = select(uv.y, uv.w, (c & 2u) != 0u);
        let s = select(sa, sb, (c & 4u) != 0u);
        let p = rc_tile_point(u, v, s);
        lo = min(lo, p);
        hi = max(hi, p);
    }
    // Widened for the rounding of the corners and of the rays' own samples (a few ulps of their size).
    let e = (max(abs(lo), abs(hi)) + abs(P.eye.xyz)) * (16.0 * HFI_ULP) + HFI_TINY;
    lo = max(lo, P.box_min.xyz) - e;
    hi = min(hi, P.box_max.xyz) + e;
    if any(lo > hi) {
        return vec2<f32>(-1.0);
    }
    rc_evals = rc_evals + 1u;
    return hfi_model(lo, hi);
}

// Per tile: x, the bits of the depth s where its rays may first meet the surface (+inf: none of them
// does); y, the interval evaluations it took.
@fragment
fn fs_tiles(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<u32> {
    hf_nan_v = bitcast<f32>(P.counts.z);
    rc_evals = 0u;
    let w = P.up.w;
    let h = P.fwd.w;
    // The tile's first and last pixel centres, in rc_ray's (u, v).
    let first = floor(pos.xy) * f32(RC_TILE) + 0.5;
    let last = min(first + f32(RC_TILE - 1u), vec2<f32>(w, h) - 0.5);
    let u0 = (2.0 * first.x / w - 1.0) * w / h;
    let u1 = (2.0 * last.x / w - 1.0) * w / h;
    let v0 = 1.0 - 2.0 * last.y / h;
    let v1 = 1.0 - 2.0 * first.y / h;
    let uv = vec4<f32>(u0, v0, u1, v1);
    // The depths of the model's box along the view direction.
    var s_lo = 3.4e38;
    var s_hi = -3.4e38;
    for (var c = 0u; c < 8u; c++) {
        let at = vec3<bool>((c & 1u) != 0u, (c & 2u) != 0u, (c & 4u) != 0u);
        let corner = select(P.box_min.xyz, P.box_max.xyz, at);
        let s = dot(corner - P.eye.xyz, P.fwd.xyz);
        s_lo = min(s_lo, s);
        s_hi = max(s_hi, s);
    }
    s_lo = max(s_lo, 0.0);
    if !(s_lo < s_hi) {
        return rc_tile_start(RC_TILE_NONE);
    }
    var level = 0u;
    var index = 0u;
    for (var step = 0u; step < RC_TILE_STEPS; step++) {
        let slab = rc_segment(s_lo, s_hi, level, index);
        let f = rc_tile_fi(uv, slab.x, slab.y);
        if hfi_is_nan(f) || f.y < 0.0 {
            if !rc_segment_next(&level, &index) {
                return rc_tile_start(RC_TILE_NONE);
            }
        } else if level >= RC_TILE_LEVELS || f.x >= 0.0 {
            return rc_tile_start(bitcast<u32>(slab.x));
        } else {
            level = level + 1u;
            index = index * 2u;
        }
    }
    // Out of steps: the next slab is the first not proven empty.
    return rc_tile_start(bitcast<u32>(rc_segment(s_lo, s_hi, level, index).x));
}

// A tile's start where no slab may hold surface, as bits (+inf): its rays all miss.
const RC_TILE_NONE: u32 = 0x7f800000u;

// A tile's texel: the start's bits, and the interval evaluations so far.
fn rc_tile_start(bits: u32) -> vec4<u32> {
    return vec4<u32>(bits, rc_evals, 0u, 0u);
}
