// hypercast: exact-root mode, after common.wgsl and raycast.wgsl (its spec: src/render/modes.rs).
//
// Exact-root mode: the first hit comes from the CPU, one t per pixel: t >= 0 a hit, -1 a miss, and
// -(t + 2) a hit on the box face (the solid clipped by the box). Normals and shading are the general mode's.
@group(0) @binding(1) var exact_t: texture_2d<f32>;

@fragment
fn fs_exact(@builtin(position) pos: vec4<f32>) -> FsOut {
    return ex_trace(pos);
}

// Exact mode's pass with the shading pass's work in it, for a frame with no texture, view or attributes
// (`render::uniforms::ShadeKey::PLAIN`): on lavapipe the shading pass, with its reads of two targets,
// cost more than its lights (the torus's frame at 256²: 3.4–4.6 ms in two passes, 2.8–3.0 in one). The
// colour is the one the shading pass would give, from the same values.
struct FsShaded {
    @location(0) surface: vec4<u32>,
    @location(1) stats: vec4<u32>,
    @location(2) colour: vec4<f32>,
}

@fragment
fn fs_exact_shaded(@builtin(position) pos: vec4<f32>) -> FsShaded {
    let out = ex_trace(pos);
    let n = bitcast<vec3<f32>>(out.surface.xyz);
    let colour = sh_colour(pos, out.stats, n, bitcast<f32>(out.surface.w), vec4<f32>(0.0));
    return FsShaded(out.surface, out.stats, colour);
}

fn ex_trace(pos: vec4<f32>) -> FsOut {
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
