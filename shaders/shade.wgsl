// The shading pass, after common.wgsl and shading.wgsl: every pixel's colour from the hit, normal and flags
// the model's pass left in two integer textures. The same for every model and mode, so it is compiled once
// per device.

@group(0) @binding(1) var surface_t: texture_2d<u32>;
@group(0) @binding(2) var stats_t: texture_2d<u32>;
// The attribute pass's colours (alpha 1 at a hit of a model that assigns `s`), or one transparent texel.
@group(0) @binding(3) var attributes_t: texture_2d<f32>;

@fragment
fn fs_shade(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let at = vec2<i32>(pos.xy);
    let surface = textureLoad(surface_t, at, 0);
    var attr = vec4<f32>(0.0);
    if SH_ATTRIBUTES {
        let last = vec2<i32>(textureDimensions(attributes_t)) - vec2<i32>(1);
        attr = textureLoad(attributes_t, min(at, last), 0);
    }
    return sh_colour(pos, textureLoad(stats_t, at, 0), bitcast<vec3<f32>>(surface.xyz), bitcast<f32>(surface.w), attr);
}
