// hypercast: the attribute pass, after common.wgsl and raycast.wgsl, for a model whose rendered object
// assigns its `s` array (HyperFun attributes, LANGUAGE.md §10): s[1..3] at each pixel's hit point is the
// colour the shading pass lights, as hfp's `-ct` colours a mesh's vertices. It runs between the model's
// pass and the shading pass, over the hit depths the model's pass left, so every mode gets it, and a
// model without attributes never compiles it.

@group(0) @binding(8) var attr_stats_t: texture_2d<u32>;

@fragment
fn fs_attributes(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let stats = textureLoad(attr_stats_t, vec2<i32>(pos.xy), 0);
    if (stats.y & RC_HIT) == 0u {
        // Alpha 0: the shading pass keeps the material's colour.
        return vec4<f32>(0.0);
    }
    let r = rc_begin(pos);
    let t = bitcast<f32>(stats.z);
    // The rows of culled folds that matter at the hit.
    hf_cull(r.o, r.d, t, t, 2.0 * P.light0_pos.w);
    _ = hf_model(r.o + r.d * t);
    // Colours are meant to lie in [0, 1]; a NaN attribute shows black. Alpha is their weight against
    // the material's colour: 1 but in a morph to a model without attributes.
    let s = hf_attributes();
    let c = select(s, vec4<f32>(0.0), s != s);
    return clamp(c, vec4<f32>(0.0), vec4<f32>(1.0));
}
