// How a pixel is lit and textured, from what a mode's pass leaves for it (after common.wgsl). The shading
// pass (shade.wgsl) reads that from the model pass's targets; exact mode's pass without a texture, view or
// attributes shades its own pixels with the same functions (`fs_exact_shaded`), one pass instead of two.

// The pipeline is specialised per texture by these constants (`render::uniforms::ShadeKey`, from the same
// settings as the parameter block's `texture` words): a SIMD software rasterizer such as lavapipe runs
// both sides of every branch under a mask, so the textures' and views' code behind uniform branches cost
// a plain frame's shading more than its lights did (torus at 256²: 3.9 ms → 1.4 ms specialised).
// The model's texture or view (`TX_*`, 0 for none), whether that is a view, the morph target's texture,
// and whether the model's attribute pass ran.
override SH_KIND: u32 = 0u;
override SH_VIEW: bool = false;
override SH_TARGET: u32 = 0u;
override SH_ATTRIBUTES: bool = false;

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

const TX_PI: f32 = 3.14159265358979;

// A 32-bit hash of a lattice point.
fn tx_hash(c: vec3<i32>) -> u32 {
    var h = (u32(c.x) * 73856093u) ^ (u32(c.y) * 19349663u) ^ (u32(c.z) * 83492791u);
    h = (h ^ (h >> 16u)) * 0x7feb352du;
    h = (h ^ (h >> 15u)) * 0x846ca68bu;
    return h ^ (h >> 16u);
}

// The corner's gradient, each component in [-1, 1] from ten bits of its hash.
fn tx_gradient(h: u32) -> vec3<f32> {
    return vec3<f32>(f32(h & 1023u), f32((h >> 10u) & 1023u), f32((h >> 20u) & 1023u)) / 511.5 - 1.0;
}

fn tx_corner(i: vec3<i32>, f: vec3<f32>, d: vec3<i32>) -> f32 {
    return dot(tx_gradient(tx_hash(i + d)), f - vec3<f32>(d));
}

// Gradient noise: 0 at lattice points, smooth between.
fn tx_noise(p: vec3<f32>) -> f32 {
    let fl = floor(p);
    let f = p - fl;
    let u = f * f * (vec3<f32>(3.0) - 2.0 * f);
    let i = vec3<i32>(fl);
    let x00 = mix(tx_corner(i, f, vec3<i32>(0, 0, 0)), tx_corner(i, f, vec3<i32>(1, 0, 0)), u.x);
    let x10 = mix(tx_corner(i, f, vec3<i32>(0, 1, 0)), tx_corner(i, f, vec3<i32>(1, 1, 0)), u.x);
    let x01 = mix(tx_corner(i, f, vec3<i32>(0, 0, 1)), tx_corner(i, f, vec3<i32>(1, 0, 1)), u.x);
    let x11 = mix(tx_corner(i, f, vec3<i32>(0, 1, 1)), tx_corner(i, f, vec3<i32>(1, 1, 1)), u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

fn tx_turbulence(p: vec3<f32>, octaves: u32) -> f32 {
    var sum = 0.0;
    var f = 1.0;
    for (var k = 0u; k < octaves; k++) {
        sum = sum + abs(tx_noise(p * f)) / f;
        f = f * 2.0;
    }
    return sum;
}

// The pattern's blend from colour 1 (0) to colour 2 (1) at p.
// A pattern's parameters: the model's texture or a morph target's (tx_model, tx_target).
struct Tx {
    kind: u32,
    octaves: u32,
    axis: u32,
    scale: f32,
    turbulence: f32,
    c0: vec3<f32>,
    c1: vec3<f32>,
}

fn tx_model() -> Tx {
    return Tx(SH_KIND, P.texture.y, P.texture.z, P.texture_f.x, P.texture_f.y, P.texture_c0.xyz, P.texture_c1.xyz);
}

fn tx_target() -> Tx {
    let u = P.target_texture;
    let f = P.target_texture_f;
    return Tx(SH_TARGET, u.y, u.z, f.x, f.y, P.target_c0.xyz, P.target_c1.xyz);
}

// A pattern's colour at p, or `base` where the texture is none.
fn tx_colour(t: Tx, p: vec3<f32>, base: vec3<f32>) -> vec3<f32> {
    if t.kind == 0u {
        return base;
    }
    return mix(t.c0, t.c1, tx_pattern(t, p));
}

fn tx_pattern(t: Tx, p: vec3<f32>) -> f32 {
    let kind = t.kind;
    let s = t.scale;
    let axis = t.axis;
    let along = p[axis];
    var q = p;
    q[axis] = 0.0;
    let across = length(q);
    var turb = 0.0;
    if t.turbulence != 0.0 {
        turb = t.turbulence * tx_turbulence(p * s, t.octaves);
    }
    switch kind {
        case TX_CHECKER: {
            let c = floor(p * s);
            return step(0.25, fract((c.x + c.y + c.z) * 0.5));
        }
        case TX_STRIPES: {
            return step(0.5, fract(along * s + turb));
        }
        case TX_RINGS: {
            return step(0.5, fract(across * s + turb));
        }
        case TX_MARBLE: {
            return 0.5 + 0.5 * sin((along * s + 4.0 * turb) * TX_PI);
        }
        case TX_WOOD: {
            let g = fract(across * s + turb);
            return g * g;
        }
        case TX_GRANITE: {
            return smoothstep(0.35, 0.65, 2.5 * tx_turbulence(p * (4.0 * s), t.octaves));
        }
        default: {
            let lo = P.box_min[axis];
            let hi = P.box_max[axis];
            return clamp((along - lo) / (hi - lo), 0.0, 1.0);
        }
    }
}

// Blue, cyan, green, yellow, red as t goes from 0 to 1.
fn tx_heat(t: f32) -> vec3<f32> {
    let c = clamp(t, 0.0, 1.0) * 4.0;
    return clamp(vec3<f32>(c - 2.0, select(c, 4.0 - c, c > 2.0), 2.0 - c), vec3<f32>(0.0), vec3<f32>(1.0));
}

// A diagnostic view's colour at a hit, unlit.
fn tx_view(pos: vec4<f32>, stats: vec4<u32>, n: vec3<f32>, curvature: f32) -> vec3<f32> {
    switch SH_KIND {
        case TX_NORMAL: {
            return n * 0.5 + 0.5;
        }
        case TX_DEPTH: {
            // Near light, far dark, over the box's extent along the view.
            let centre = 0.5 * (P.box_min.xyz + P.box_max.xyz);
            let half = 0.5 * length(P.box_max.xyz - P.box_min.xyz);
            let mid = length(centre - P.eye.xyz);
            let t = (bitcast<f32>(stats.z) - (mid - half)) / (2.0 * half);
            return vec3<f32>(1.0 - 0.85 * clamp(t, 0.0, 1.0));
        }
        case TX_WORK: {
            return tx_heat(f32((stats.y >> RC_STEPS_SHIFT) & 0xffffu) / P.texture_f.z);
        }
        case TX_ITERATIONS: {
            return tx_heat(f32(stats.y >> RC_ITERS_SHIFT) / P.texture_f.z);
        }
        case TX_CURVATURE: {
            // Mean curvature against that of a sphere a tenth of the box's diagonal across, times the
            // scale: convex red, flat white, concave blue.
            let k = curvature;
            let unit = 20.0 / length(P.box_max.xyz - P.box_min.xyz);
            let c = clamp(k / unit * P.texture_f.x, -1.0, 1.0);
            let toward = select(vec3<f32>(0.2, 0.35, 0.9), vec3<f32>(0.9, 0.2, 0.15), c > 0.0);
            return mix(vec3<f32>(0.96), toward, abs(c));
        }
        default: {
            return tx_heat(f32(stats.x) / P.texture_f.z);
        }
    }
}

// The colour of the pixel at `pos` from its statistics (`RC_*` in common.wgsl), its normal, its mean
// curvature (the curvature view's, 0 without it) and its attributes' colour (transparent without them).
fn sh_colour(pos: vec4<f32>, stats: vec4<u32>, n: vec3<f32>, curvature: f32, attr: vec4<f32>) -> vec4<f32> {
    var color = P.background;
    let heat = SH_KIND == TX_EVALS || SH_KIND == TX_WORK || SH_KIND == TX_ITERATIONS;
    if SH_VIEW && heat && pos.y > P.fwd.w - 6.0 {
        // The heat map's legend along the bottom: 0 at the left, the scale's top at the right.
        return vec4<f32>(tx_heat(pos.x / P.up.w), 1.0);
    }
    if (stats.y & RC_HIT) == 0u {
        if P.flags.x != 0u {
            color = vec4<f32>(P.background.xyz, 0.0);
        }
    } else {
        let r = rc_ray(pos);
        let p = r.o + r.d * bitcast<f32>(stats.z);
        var base = P.color.xyz;
        if SH_ATTRIBUTES {
            // Alpha 0 keeps the material's colour, 1 takes the attributes', and a morph's weight
            // between mixes them.
            base = select(mix(P.color.xyz, attr.xyz, attr.w), attr.xyz, attr.w >= 1.0);
        }
        if SH_VIEW {
            color = vec4<f32>(tx_view(pos, stats, n, curvature), 1.0);
        } else {
            base = tx_colour(tx_model(), p, base);
            // A morph target's texture blends in by the morph's time; at 0 the model's alone.
            let w = P.target_texture_f.z;
            if SH_TARGET != 0u && w > 0.0 {
                let own = base;
                base = select(mix(own, tx_colour(tx_target(), p, own), w), tx_colour(tx_target(), p, own), w >= 1.0);
            }
            color = vec4<f32>(rc_shade(p, n, r.d, base), 1.0);
        }
    }
    if (stats.y & RC_LOOP_CAP) != 0u {
        // A pixel whose model loop hit the cap is shown as an error.
        color = vec4<f32>(1.0, 0.0, 1.0, 1.0);
    }
    return color;
}
