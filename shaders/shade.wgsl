// The shading pass, after common.wgsl: every pixel's colour from the hit, normal and flags the model's pass
// left in two integer textures. The same for every model and mode, so it is compiled once per device.

@group(0) @binding(1) var surface_t: texture_2d<u32>;
@group(0) @binding(2) var stats_t: texture_2d<u32>;
// The attribute pass's colours (alpha 1 at a hit of a model that assigns `s`), or one transparent texel.
@group(0) @binding(3) var attributes_t: texture_2d<f32>;

fn rc_shade(p: vec3<f32>, n_in: vec3<f32>, d: vec3<f32>, base: vec3<f32>) -> vec3<f32> {
    // Two-sided: a surface seen from behind (inside a clipped solid) is lit like its front.
    var n = n_in;
    if dot(n, d) > 0.0 {
        n = -n;
    }
    var c = base * P.light1_pos.w;
    let lights = array<vec4<f32>, 4>(P.light0_pos, P.light0_color, P.light1_pos, P.light1_color);
    for (var k = 0u; k < 2u; k++) {
        let l = normalize(lights[2u * k].xyz - p);
        let lc = lights[2u * k + 1u].xyz;
        let ndl = max(dot(n, l), 0.0);
        c = c + lc * (P.light1_color.w * ndl) * base;
        if ndl > 0.0 {
            let r = reflect(-l, n);
            c = c + lc * (P.color.w * pow(max(dot(r, -d), 0.0), P.light0_color.w));
        }
    }
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}

@fragment
fn fs_shade(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let at = vec2<i32>(pos.xy);
    let stats = textureLoad(stats_t, at, 0);
    var color = P.background;
    if (stats.y & RC_HIT) == 0u {
        if P.flags.x != 0u {
            color = vec4<f32>(P.background.xyz, 0.0);
        }
    } else {
        let r = rc_ray(pos);
        let n = bitcast<vec3<f32>>(textureLoad(surface_t, at, 0).xyz);
        let last = vec2<i32>(textureDimensions(attributes_t)) - vec2<i32>(1);
        let attr = textureLoad(attributes_t, min(at, last), 0);
        let base = select(P.color.xyz, attr.xyz, attr.w > 0.5);
        color = vec4<f32>(rc_shade(r.o + r.d * bitcast<f32>(stats.z), n, r.d, base), 1.0);
    }
    if (stats.y & RC_LOOP_CAP) != 0u {
        // A pixel whose model loop hit the cap is shown as an error.
        color = vec4<f32>(1.0, 0.0, 1.0, 1.0);
    }
    return color;
}
