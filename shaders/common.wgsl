// What both passes of a frame share (placed first in both shaders): the uniform block, the camera's rays
// and the full-screen triangle. A frame is two passes: the model's (raycast.wgsl, compiled for every
// model) finds each pixel's hit, normal and statistics; the shading pass (shade.wgsl, compiled once) turns
// them into colour. Shading is not in general mode's pass because a software driver compiles that shader
// again after every edit, and the lights alone took about a fifth of that compile on lavapipe; exact
// mode's small pass shades its own pixels where the frame has no texture (`fs_exact_shaded`).

struct Params {
    eye: vec4<f32>,          // w: orthographic half height, 0 for perspective
    right: vec4<f32>,        // w: tan(fov / 2)
    up: vec4<f32>,           // w: image width
    fwd: vec4<f32>,          // w: image height
    box_min: vec4<f32>,      // w: interval length
    box_max: vec4<f32>,      // w: Newton tolerance on |F|
    light0_pos: vec4<f32>,   // w: normal epsilon
    light0_color: vec4<f32>, // w: shininess
    light1_pos: vec4<f32>,   // w: ambient
    light1_color: vec4<f32>, // w: diffuse
    color: vec4<f32>,        // w: specular
    background: vec4<f32>,
    counts: vec4<u32>,       // x: Newton iterations, y: loop cap, z: NaN bits, w: max intervals
    flags: vec4<u32>,        // x: transparent misses, y: robust mode's most segments, z: bits of its final length, w: 0 (hf_zero)
    texture: vec4<u32>,      // x: texture or view (TX_* in shade.wgsl, 0 none), y: octaves, z: axis, w: 1 for a view
    texture_f: vec4<f32>,    // x: scale, y: turbulence, z: evaluations at the top of the evals view
    texture_c0: vec4<f32>,
    texture_c1: vec4<f32>,
    target_texture: vec4<u32>,   // a morph target's pattern (x: TX_*, 0 none; y: octaves, z: axis)
    target_texture_f: vec4<f32>, // x: scale, y: turbulence, z: its weight, the morph's time
    target_c0: vec4<f32>,
    target_c1: vec4<f32>,
    params: array<vec4<f32>, 16>,
}

// Bound as a read-only storage buffer, not `var<uniform>`: lavapipe re-optimises a shader at every draw
// for the uniform values that steer its loops (render::uniforms::storage_entry).
@group(0) @binding(0) var<storage, read> P: Params;

struct Ray {
    o: vec3<f32>,
    d: vec3<f32>,
}

// The ray through a pixel centre, by the camera convention (scene.rs).
fn rc_ray(pos: vec4<f32>) -> Ray {
    let w = P.up.w;
    let h = P.fwd.w;
    // pos.xy is the pixel centre (i + 0.5, j + 0.5), j from the top.
    let u = (2.0 * pos.x / w - 1.0) * w / h;
    let v = 1.0 - 2.0 * pos.y / h;
    let offset = u * P.right.xyz + v * P.up.xyz;
    var o = P.eye.xyz;
    var d = P.fwd.xyz;
    if P.eye.w > 0.0 {
        o = o + P.eye.w * offset;
    } else {
        d = normalize(P.fwd.xyz + P.right.w * offset);
    }
    return Ray(o, d);
}

struct VsOut {
    @builtin(position) pos: vec4<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    // One triangle that covers the viewport.
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return VsOut(vec4<f32>(x, y, 0.0, 1.0));
}

// Per-pixel statistics, as the model's pass writes them: x: F evaluations; y: bit 0 hit, bit 1 non-finite F
// seen, bit 2 loop cap hit; z: the bits of the depth, t of the first hit along the unit direction (-1 for a
// miss). Integer targets are renderable everywhere, where R32Float is not (GL without
// EXT_color_buffer_float); the surface target holds the normal's bits the same way.
const RC_HIT: u32 = 1u;
const RC_LOOP_CAP: u32 = 4u;
// Bit 3: robust mode's walk ran out of segments (P.flags.y) and took the first unproven one as the hit.
const RC_ROBUST_CAP: u32 = 8u;
// Bits 8 to 23 of y: the intervals the root finder walked or split (to 65,535); bits 24 to 31: its
// refining iterations (to 255). The `work` and `iterations` views show them.
const RC_STEPS_SHIFT: u32 = 8u;
const RC_ITERS_SHIFT: u32 = 24u;

// Solid textures and diagnostic views, drawn by shade.wgsl (src/texture.rs holds their parameters and
// the CPU twin of the patterns, in the same f32 operations). TX_* are TextureKind's codes; they are here
// because the model's pass computes the curvature view's curvature.
const TX_CHECKER: u32 = 1u;
const TX_STRIPES: u32 = 2u;
const TX_RINGS: u32 = 3u;
const TX_MARBLE: u32 = 4u;
const TX_WOOD: u32 = 5u;
const TX_GRANITE: u32 = 6u;
const TX_RAMP: u32 = 7u;
const TX_NORMAL: u32 = 8u;
const TX_DEPTH: u32 = 9u;
const TX_EVALS: u32 = 10u;
const TX_WORK: u32 = 11u;
const TX_ITERATIONS: u32 = 12u;
const TX_CURVATURE: u32 = 13u;

