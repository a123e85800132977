// hypercast: exact-root mode, after common.wgsl and raycast.wgsl (its spec: src/render/modes.rs).
//
// Exact-root mode: the first hit comes from the CPU, one t per pixel: t >= 0 a hit, -1 a miss, and
// -(t + 2) a hit on the box face (the solid clipped by the box). Normals and shading are the general mode's.
@group(0) @binding(1) var exact_t: texture_2d<f32>;

@fragment
fn fs_exact(@builtin(position) pos: vec4<f32>) -> FsOut {
    let r = rc_begin(pos);
    let t = textureLoad(exact_t, vec2<i32>(pos.xy), 0).x;
    var hit = Hit(0.0, vec3<f32>(0.0), false);
    if t >= 0.0 {
        hit = Hit(t, vec3<f32>(0.0), true);
    } else if t <= -2.0 {
        hit = Hit(-t - 2.0, rc_entry_face(r.o, r.d), true);
    }
    // The normal's samples lie within its step of the hit: only the rows of culled folds near it count.
    hf_cull(r.o, r.d, hit.t, hit.t, 2.0 * P.light0_pos.w);
    return rc_finish(hit, rc_hit_normal(r, hit));
}
