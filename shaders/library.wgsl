// hypercast's WGSL HyperFun library: the f32 twin of src/eval/library.rs (LIBRARY.md §1–§5).
//
// Codegen includes only the sections a model uses: `// @fn NAME` (a HyperFun name of the builtins table)
// or `// @helper NAME` opens a section, `// @needs A, B` lists the helpers it calls, `// @end` closes it.
// The prelude (prelude.wgsl) is always present: arrays are touched only through hf_at/hf_set.
//
// Calling convention: `hf_<snake>` with the Rust function's parameters in order, each array as two u32
// (`name`, `name_len`: base offset into hf_mem and declared length), each real as f32; returns f32.
// Formulas keep library.rs's operations and order; the f32 adaptations are marked "f32/WGSL:".

// ---------------------------------------------------------------------------------------------------
// Shared constants and small helpers

// @helper hf_lib_consts
// The sentinels are not exactly representable in f32: these are the nearest f32 values.
const HF_S13: f32 = -1111111111111.0;
const HF_S11: f32 = -11111111111.0;
const HF_S11B: f32 = -11111111111.1;
// Zero threshold of the SARDF operations.
const HF_LIB_T7: f32 = 1e-7;
// hfConvArc's own truncated π.
const HF_LIB_ARC_PI: f32 = 3.141592;
// LARGE of the SARDF polynomial solver.
const HF_LIB_LARGE: f32 = 1e10;
// 2^-53: half an f64 ulp relative to the value (see hf_lib_fdiv).
const HF_LIB_F64_HALF_ULP: f32 = 1.1102230246251565e-16;
// Largest number of hfSawtooth terms; more gives NaN.
const HF_LIB_SAW_MAX_TERMS: f32 = 1000000.0;
// @end

// @helper hf_lib_at3
// Elements i, i+1, i+2 of an array (NaN past the end).
fn hf_lib_at3(base: u32, len: u32, i: u32) -> vec3<f32> {
    return vec3<f32>(hf_at(base, len, i), hf_at(base, len, i + 1u), hf_at(base, len, i + 2u));
}
// @end

// @helper hf_lib_put3
// Stores components 0..2 of a space-mapped point; those past the end are dropped.
fn hf_lib_put3(base: u32, len: u32, v: vec3<f32>) {
    hf_set(base, len, 0u, v.x);
    hf_set(base, len, 1u, v.y);
    hf_set(base, len, 2u, v.z);
}
// @end

// @helper hf_lib_dist3
// |PQ|: sqrt of the squared differences, first point minus second, per component.
fn hf_lib_dist3(p: vec3<f32>, q: vec3<f32>) -> f32 {
    return sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}
// @end

// @helper hf_lib_r_int
// R-intersection with ALPHA = 0: p + q − sqrt(p² + q²), through the prelude's cancellation-free form (a
// block's slab products span many orders of magnitude far from the block).
fn hf_lib_r_int(p: f32, q: f32) -> f32 {
    return hf_inter(p, q);
}
// @end

// @helper hf_lib_pow
// f32/WGSL: C `pow` for a base >= 0 (NaN passes through). WGSL's pow is undefined for a zero base with
// an exponent <= 0; C gives pow(x, 0) = 1 (any x), pow(0, e > 0) = 0 and pow(0, e < 0) = +inf.
fn hf_lib_pow(b: f32, e: f32) -> f32 {
    if e == 0.0 {
        return 1.0;
    }
    if b == 0.0 {
        if e > 0.0 {
            return 0.0;
        }
        return hf_inf();
    }
    return pow(b, e);
}
// @end

// @helper hf_lib_powi
// f32/WGSL: pow(b, n) for an integer exponent 0 <= n <= 20, as a product (WGSL's pow is undefined for a
// negative base, which C handles for integer exponents; pow(b, 0) = 1 for any b, NaN included).
fn hf_lib_powi(b: f32, n: u32) -> f32 {
    var r = 1.0;
    for (var i = 0u; i < min(n, 32u); i++) {
        r = r * b;
    }
    return r;
}
// @end

// ---------------------------------------------------------------------------------------------------
// §1 Core primitives

// @fn hfSphere
// @needs hf_lib_consts, hf_lib_at3
fn hf_sphere(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return r * r - d.x * d.x - d.y * d.y - d.z * d.z;
}
// @end

// @fn hfEllipsoid
// @needs hf_lib_consts, hf_lib_at3
fn hf_ellipsoid(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32, c3: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    if abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c3) < HF_EPS {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    let u = d.x / a;
    let v = d.y / b;
    let w = d.z / c3;
    return 1.0 - u * u - v * v - w * w;
}
// @end

// @fn hfCylinderX
// @needs hf_lib_consts, hf_lib_at3
fn hf_cylinder_x(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return r * r - d.y * d.y - d.z * d.z;
}
// @end

// @fn hfCylinderY
// @needs hf_lib_consts, hf_lib_at3
fn hf_cylinder_y(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return r * r - d.x * d.x - d.z * d.z;
}
// @end

// @fn hfCylinderZ
// @needs hf_lib_consts, hf_lib_at3
fn hf_cylinder_z(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return r * r - d.x * d.x - d.y * d.y;
}
// @end

// @helper hf_lib_ell_cyl
// @needs hf_lib_consts
// 1 − (p/a)² − (q/b)² with the elliptic-cylinder guard.
fn hf_lib_ell_cyl(p: f32, q: f32, a: f32, b: f32) -> f32 {
    if abs(a) < HF_EPS || abs(b) < HF_EPS {
        return HF_S13;
    }
    let u = p / a;
    let v = q / b;
    return 1.0 - u * u - v * v;
}
// @end

// @fn hfEllCylX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cyl
fn hf_ell_cyl_x(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cyl(d.y, d.z, a, b);
}
// @end

// @fn hfEllCylY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cyl
fn hf_ell_cyl_y(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cyl(d.x, d.z, a, b);
}
// @end

// @fn hfEllCylZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cyl
fn hf_ell_cyl_z(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cyl(d.x, d.y, a, b);
}
// @end

// @helper hf_lib_torus
// Torus about an axis; (p, q) are the two coordinates across the axis, in the order the code sums them.
fn hf_lib_torus(d: vec3<f32>, p: f32, q: f32, big_r: f32, r0: f32) -> f32 {
    return r0 * r0 - d.x * d.x - d.y * d.y - d.z * d.z - big_r * big_r + 2.0 * big_r * sqrt(p * p + q * q);
}
// @end

// @fn hfTorusX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_torus
fn hf_torus_x(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_torus(d, d.z, d.y, big_r, r0);
}
// @end

// @fn hfTorusY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_torus
fn hf_torus_y(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_torus(d, d.z, d.x, big_r, r0);
}
// @end

// @fn hfTorusZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_torus
fn hf_torus_z(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_torus(d, d.x, d.y, big_r, r0);
}
// @end

// @helper hf_lib_ell_cone
// Double cone w² − (p/a)² − (q/b)² (no guard: a zero radius gives inf/NaN).
fn hf_lib_ell_cone(w: f32, p: f32, q: f32, a: f32, b: f32) -> f32 {
    let u = p / a;
    let v = q / b;
    return w * w - u * u - v * v;
}
// @end

// @fn hfConeX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_cone_x(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.x, d.y, d.z, r, r);
}
// @end

// @fn hfConeY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_cone_y(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.y, d.x, d.z, r, r);
}
// @end

// @fn hfConeZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_cone_z(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.z, d.x, d.y, r, r);
}
// @end

// @fn hfEllConeX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_ell_cone_x(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.x, d.y, d.z, a, b);
}
// @end

// @fn hfEllConeY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_ell_cone_y(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.y, d.x, d.z, a, b);
}
// @end

// @fn hfEllConeZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_ell_cone
fn hf_ell_cone_z(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_ell_cone(d.z, d.x, d.y, a, b);
}
// @end

// @fn hfBlock
// @needs hf_lib_consts, hf_lib_at3, hf_lib_r_int
// `v` is the min corner; zero edges are allowed, negative ones are not.
fn hf_block(x: u32, x_len: u32, v: u32, v_len: u32, dx: f32, dy: f32, dz: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    if dx < 0.0 || dy < 0.0 || dz < 0.0 {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let o = hf_lib_at3(v, v_len, 0u);
    let sx = (p.x - o.x) * ((o.x + dx) - p.x);
    let sy = (p.y - o.y) * ((o.y + dy) - p.y);
    let sz = (p.z - o.z) * ((o.z + dz) - p.z);
    let f = hf_lib_r_int(sx, sy);
    return hf_lib_r_int(f, sz);
}
// @end

// @fn hfSuperell
// @needs hf_lib_consts, hf_lib_at3, hf_lib_pow
fn hf_superell(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32, c3: f32, s1: f32, s2: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    if abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c3) < HF_EPS || abs(s1) < HF_EPS || abs(s2) < HF_EPS {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    let u = d.x / a;
    let v = d.y / b;
    let w = d.z / c3;
    let e = 2.0 / s2;
    return 1.0 - hf_lib_pow(hf_lib_pow(abs(u), e) + hf_lib_pow(abs(v), e), s2 / s1) - hf_lib_pow(abs(w), 2.0 / s1);
}
// @end

// @fn hfBlobby
// @needs hf_lib_consts, hf_lib_at3
// N = len(x0); no length check of `x`.
fn hf_blobby(x: u32, x_len: u32, x0: u32, x0_len: u32, y0: u32, y0_len: u32, z0: u32, z0_len: u32, a: u32, a_len: u32, b: u32, b_len: u32, t: f32) -> f32 {
    if x0_len == 0u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var i = 0u; i < x0_len; i++) {
        let dx = p.x - hf_at(x0, x0_len, i);
        let dy = p.y - hf_at(y0, y0_len, i);
        let dz = p.z - hf_at(z0, z0_len, i);
        f += hf_at(b, b_len, i) * exp(-hf_at(a, a_len, i) * (dx * dx + dy * dy + dz * dz));
    }
    return f - t;
}
// @end

// @fn hfMetaball
// @needs hf_lib_at3
// N = len(x0); terms with d[i] <= 0 are skipped.
fn hf_metaball(x: u32, x_len: u32, x0: u32, x0_len: u32, y0: u32, y0_len: u32, z0: u32, z0_len: u32, b: u32, b_len: u32, d: u32, d_len: u32, t: f32) -> f32 {
    let p = hf_lib_at3(x, x_len, 0u);
    var mb = 0.0;
    for (var i = 0u; i < x0_len; i++) {
        let di = hf_at(d, d_len, i);
        if di > 0.0 {
            let dx = p.x - hf_at(x0, x0_len, i);
            let dy = p.y - hf_at(y0, y0_len, i);
            let dz = p.z - hf_at(z0, z0_len, i);
            let r = sqrt(dx * dx + dy * dy + dz * dz);
            let rd = r / di;
            if r <= di / 3.0 {
                mb += hf_at(b, b_len, i) * (1.0 - 3.0 * rd * rd);
            } else if r < di {
                mb += 1.5 * hf_at(b, b_len, i) * (1.0 - rd) * (1.0 - rd);
            }
        }
    }
    return mb - t;
}
// @end

// @fn hfSoft
// @needs hf_lib_at3
// Wyvill's soft objects, N = len(x0).
fn hf_soft(x: u32, x_len: u32, x0: u32, x0_len: u32, y0: u32, y0_len: u32, z0: u32, z0_len: u32, d: u32, d_len: u32, t: f32) -> f32 {
    let p = hf_lib_at3(x, x_len, 0u);
    var s = 0.0;
    for (var i = 0u; i < x0_len; i++) {
        let dx = p.x - hf_at(x0, x0_len, i);
        let dy = p.y - hf_at(y0, y0_len, i);
        let dz = p.z - hf_at(z0, z0_len, i);
        let r2 = dx * dx + dy * dy + dz * dz;
        let r4 = r2 * r2;
        let di = hf_at(d, d_len, i);
        let d2 = di * di;
        let d4 = d2 * d2;
        if sqrt(r2) <= di {
            s = s + 1.0 - 22.0 * r2 / (9.0 * d2) + 17.0 * r4 / (9.0 * d4) - 4.0 * r4 * r2 / (9.0 * d4 * d2);
        }
    }
    return s - t;
}
// @end

// @fn hfNoiseG
// @needs hf_lib_consts, hf_lib_at3
// Gardner series (a perturbation to add to a shape, not a solid).
fn hf_noise_g(x: u32, x_len: u32, amp: f32, freq: f32, phase: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let ax = freq * p.x;
    let ay = freq * p.y;
    let az = freq * p.z;
    let sx = sin(ax);
    let sy = sin(ay);
    let sz = sin(az);
    let k = amp / 1.17;
    let nx = amp * sx + k * sin(ax / 1.35 + phase * sz);
    let ny = amp * sy + k * sin(ay / 1.35 + phase * sx);
    let nz = amp * sz + k * sin(az / 1.35 + phase * sy);
    return nx * ny * nz;
}
// @end

// ---------------------------------------------------------------------------------------------------
// §2 Convolution surfaces (Cauchy kernel 1/(1 + s²r²)²)

// @fn hfConvPoint
// @needs hf_lib_consts, hf_lib_at3
// Points vect[3n..3n+2], N = len(S).
fn hf_conv_point(x: u32, x_len: u32, vect: u32, vect_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let q = hf_lib_at3(vect, vect_len, n * 3u);
        let r2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) + (q.z - p.z) * (q.z - p.z);
        let k = 1.0 + sn * sn * r2;
        f += 1.0 / (k * k);
    }
    return f - t;
}
// @end

// @helper hf_lib_seg
// @needs hf_lib_dist3
// The closed-form line-segment integral seg(B, E, s); NaN for the zero-length run-time error.
fn hf_lib_seg(p: vec3<f32>, b: vec3<f32>, e: vec3<f32>, s: f32) -> f32 {
    let l = hf_lib_dist3(e, b);
    if l == 0.0 {
        return hf_nan();
    }
    let ax = (e.x - b.x) / l;
    let ay = (e.y - b.y) / l;
    let az = (e.z - b.z) / l;
    let dx = p.x - b.x;
    let dy = p.y - b.y;
    let dz = p.z - b.z;
    let xx = dx * ax + dy * ay + dz * az;
    let dd = dx * dx + dy * dy + dz * dz;
    let pp = sqrt(1.0 + s * s * (dd - xx * xx));
    let q = sqrt(1.0 + s * s * (dd + l * l - 2.0 * l * xx));
    return xx / (2.0 * pp * pp * (pp * pp + s * s * xx * xx))
        + (l - xx) / (2.0 * pp * pp * q * q)
        + (atan(s * xx / pp) + atan(s * (l - xx) / pp)) / (2.0 * s * pp * pp * pp);
}
// @end

// @fn hfConvLine
// @needs hf_lib_consts, hf_lib_at3, hf_lib_seg
// Segment n from begin[3n..] to end[3n..], N = len(S). A zero-length segment gives NaN (once the sum is
// NaN it stays NaN, so returning at the first NaN term gives the CPU's value).
fn hf_conv_line(x: u32, x_len: u32, begin: u32, begin_len: u32, end: u32, end_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let base = n * 3u;
        let v = hf_lib_seg(p, hf_lib_at3(begin, begin_len, base), hf_lib_at3(end, end_len, base), sn);
        if hf_is_nan(v) {
            return hf_nan();
        }
        f += v;
    }
    return f - t;
}
// @end

// @fn hfConvCurve
// @needs hf_lib_consts, hf_lib_at3, hf_lib_seg
// Polyline through the N+1 points of vect, N = len(S). A zero-length segment gives NaN.
fn hf_conv_curve(x: u32, x_len: u32, vect: u32, vect_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let base = n * 3u;
        let v = hf_lib_seg(p, hf_lib_at3(vect, vect_len, base), hf_lib_at3(vect, vect_len, base + 3u), sn);
        if hf_is_nan(v) {
            return hf_nan();
        }
        f += v;
    }
    return f - t;
}
// @end

// @fn hfConvLineR
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dist3
// Segments of radius R, automatic threshold (the last segment's), field clamped at 1;
// N = trunc(len(end)/3); no zero-length check (l = 0 gives NaN).
fn hf_conv_line_r(x: u32, x_len: u32, begin: u32, begin_len: u32, end: u32, end_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let pos = hf_lib_at3(x, x_len, 0u);
    var s = 1.0;
    if r < 1.0 {
        s = 1.0 / r;
    }
    let nseg = end_len / 3u;
    var thr = 0.0;
    var f = 0.0;
    for (var n = 0u; n < nseg; n++) {
        let b = hf_lib_at3(begin, begin_len, 3u * n);
        let e = hf_lib_at3(end, end_len, 3u * n);
        let l = hf_lib_dist3(e, b);
        let ax = (e.x - b.x) / l;
        let ay = (e.y - b.y) / l;
        let az = (e.z - b.z) / l;
        let dx = pos.x - b.x;
        let dy = pos.y - b.y;
        let dz = pos.z - b.z;
        let xx = dx * ax + dy * ay + dz * az;
        let pt = sqrt(1.0 + (s * s) * (r * r));
        let qt2 = 1.0 + (s * s) * (r * r + l * l);
        thr = l / (2.0 * (pt * pt) * qt2) + atan(s * l / pt) / (2.0 * s * (pt * pt) * pt);
        let p = sqrt(1.0 + (s * s) * (dx * dx + dy * dy + dz * dz - xx * xx));
        let q2 = 1.0 + (s * s) * (dx * dx + dy * dy + dz * dz + l * l - 2.0 * l * xx);
        let ft = xx / (2.0 * p * p * (p * p + s * s * xx * xx))
            + (l - xx) / (2.0 * p * p * q2)
            + (atan(s * xx / p) + atan(s * (l - xx) / p)) / (2.0 * s * p * p * p);
        if f < 1.0 {
            f += ft;
            if f > 1.0 {
                f = 1.0;
            }
        }
    }
    return f - thr;
}
// @end

// @helper hf_lib_tri
// @needs hf_lib_dist3
// The closed-form triangle integral tri(A1, A2, A3, s) (degenerate triangles give NaN/inf).
fn hf_lib_tri(p: vec3<f32>, a1_in: vec3<f32>, a2_in: vec3<f32>, a3_in: vec3<f32>, s: f32) -> f32 {
    let l0_in = hf_lib_dist3(a2_in, a1_in);
    let l1 = hf_lib_dist3(a3_in, a2_in);
    let l2 = hf_lib_dist3(a1_in, a3_in);
    // Relabel so that A1A2 is the longest edge.
    var a1 = a1_in;
    var a2 = a2_in;
    var a3 = a3_in;
    if l1 >= l2 && l1 > l0_in {
        a1 = a2_in;
        a2 = a3_in;
        a3 = a1_in;
    } else if l2 >= l1 && l2 > l0_in {
        a1 = a3_in;
        a2 = a1_in;
        a3 = a2_in;
    }
    let l0 = hf_lib_dist3(a2, a1);
    let e = vec3<f32>(a2.x - a1.x, a2.y - a1.y, a2.z - a1.z);
    let g = vec3<f32>(a1.x - a3.x, a1.y - a3.y, a1.z - a3.z);
    let t = -(e.x * g.x + e.y * g.y + e.z * g.z) / (l0 * l0);
    // Foot of the altitude from A3.
    let bf = vec3<f32>(a1.x + t * e.x, a1.y + t * e.y, a1.z + t * e.z);
    let d = vec3<f32>(p.x - bf.x, p.y - bf.y, p.z - bf.z);
    let uu0 = vec3<f32>(a2.x - bf.x, a2.y - bf.y, a2.z - bf.z);
    let un = sqrt(uu0.x * uu0.x + uu0.y * uu0.y + uu0.z * uu0.z);
    let uu = vec3<f32>(uu0.x / un, uu0.y / un, uu0.z / un);
    let vv0 = vec3<f32>(a3.x - bf.x, a3.y - bf.y, a3.z - bf.z);
    let vn = sqrt(vv0.x * vv0.x + vv0.y * vv0.y + vv0.z * vv0.z);
    let vv = vec3<f32>(vv0.x / vn, vv0.y / vn, vv0.z / vn);
    let d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    let u = d.x * uu.x + d.y * uu.y + d.z * uu.z;
    let v = d.x * vv.x + d.y * vv.y + d.z * vv.z;
    // The doc's a1, a2 (distances from the foot to A1, A2) are e1, e2 here.
    let h = hf_lib_dist3(a3, bf);
    let e1 = hf_lib_dist3(a1, bf);
    let e2 = hf_lib_dist3(a2, bf);
    let gg = v - h;
    let m = e2 * gg + u * h;
    let k = u * h - e1 * gg;
    let c2 = 1.0 / (s * s) + d2 - u * u;
    let c = sqrt(c2);
    let q = c2 - v * v;
    let w = c2 - 2.0 * v * h + h * h;
    let a2s = (e1 * e1) * w + (h * h) * (q + u * u) - 2.0 * e1 * h * u * gg;
    let aa = sqrt(a2s);
    let b2s = (e2 * e2) * w + (h * h) * (q + u * u) + 2.0 * e2 * h * u * gg;
    let bb = sqrt(b2s);
    let n1 = e1 + u;
    let n2 = e2 - u;
    let n3 = e1 * n1 + v * h;
    let n4 = -e1 * u - gg * h;
    let n5 = -e2 * n2 - v * h;
    let n6 = -e2 * u + gg * h;
    let arc1 = k * (atan(n3 / aa) + atan(n4 / aa)) / aa;
    let arc2 = m * (atan(n5 / bb) + atan(n6 / bb)) / bb;
    let arc3 = v * (atan(n1 / c) + atan(n2 / c)) / c;
    return (arc1 + arc2 + arc3) / (2.0 * q * s);
}
// @end

// @fn hfConvTriangle
// @needs hf_lib_consts, hf_lib_at3, hf_lib_tri
// Triangle n has vertices vect[9n..], vect[9n+3..], vect[9n+6..].
fn hf_conv_triangle(x: u32, x_len: u32, vect: u32, vect_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let base = n * 9u;
        let a1 = hf_lib_at3(vect, vect_len, base);
        let a2 = hf_lib_at3(vect, vect_len, base + 3u);
        let a3 = hf_lib_at3(vect, vect_len, base + 6u);
        f += hf_lib_tri(p, a1, a2, a3, sn);
    }
    return f - t;
}
// @end

// @helper hf_lib_mesh_vertex
// @needs hf_lib_at3
// Vertex number `num` (1-based, truncated) of a mesh; an out-of-range number (NaN included) reads NaN.
fn hf_lib_mesh_vertex(vect: u32, vect_len: u32, num: f32) -> vec3<f32> {
    let k = trunc(num);
    // A NaN fails both tests; k − 1 >= len would only read past the end (clamped so u32 cannot overflow).
    if !(k >= 1.0) || !(k - 1.0 < f32(vect_len)) {
        return vec3<f32>(hf_nan(), hf_nan(), hf_nan());
    }
    return hf_lib_at3(vect, vect_len, u32(k - 1.0) * 3u);
}
// @end

// @fn hfConvMesh
// @needs hf_lib_consts, hf_lib_at3, hf_lib_tri, hf_lib_mesh_vertex
// Triangle n uses the 1-based vertex numbers trunc(tri[3n..3n+2]).
fn hf_conv_mesh(x: u32, x_len: u32, vect: u32, vect_len: u32, tri_idx: u32, tri_idx_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let idx = hf_lib_at3(tri_idx, tri_idx_len, n * 3u);
        let a0 = hf_lib_mesh_vertex(vect, vect_len, idx.x);
        let a1 = hf_lib_mesh_vertex(vect, vect_len, idx.y);
        let a2 = hf_lib_mesh_vertex(vect, vect_len, idx.z);
        f += hf_lib_tri(p, a0, a1, a2, sn);
    }
    return f - t;
}
// @end

// @helper hf_lib_rot
// Rodrigues rotation about the unit axis (i, j, k) with cosine c and sine s, in the code's exact form.
fn hf_lib_rot(i: f32, j: f32, k: f32, c: f32, s: f32, p: vec3<f32>) -> vec3<f32> {
    let o = 1.0 - c;
    return vec3<f32>(
        (c + i * i * o) * p.x + (-(k * s) + (i * j) * o) * p.y + ((j * s) + (k * i) * o) * p.z,
        ((k * s) + (i * j) * o) * p.x + (c + (j * j) * o) * p.y + (-(i * s) + (j * k) * o) * p.z,
        (-(j * s) + (k * i) * o) * p.x + ((i * s) + (j * k) * o) * p.y + (c + (k * k) * o) * p.z,
    );
}
// @end

// @helper hf_lib_arc_at
// log((1+z)·sqrt(1/(1 − z²))) = atanh(z), written as the code computes it (NaN outside its domain).
fn hf_lib_arc_at(z: f32) -> f32 {
    return hf_log((1.0 + z) * hf_sqrt(1.0 / (1.0 - z * z)));
}
// @end

// @helper hf_lib_arcterm
// @needs hf_lib_arc_at
// Field of an arc of radius r and angle th (radians) in the local z = 0 plane, starting on +x.
fn hf_lib_arcterm(p: vec3<f32>, r: f32, s: f32, th: f32) -> f32 {
    let x = p.x;
    let y = p.y;
    let z = p.z;
    let a = 2.0 * r * s * s;
    let d2 = x * x + y * y + z * z;
    let b = 1.0 + (r * r) * (s * s) + (s * s) * d2;
    let r4 = (r * r) * (r * r);
    let s4 = (s * s) * (s * s);
    let e = 1.0 + (s * s) * d2;
    let p2 = -r4 * s4 + 2.0 * (r * r) * (s * s) * ((s * s) * (d2 - 2.0 * (z * z)) - 1.0) - e * e;
    let p1 = sqrt(abs(p2));
    let p3 = p1 * p2;
    let sn = sin(th);
    let cs = cos(th);
    let f1 = (b * y) / (x * p2 * (a * x - b))
        + (a * (x * x + y * y) * sn - b * y) / (x * p2 * (a * (x * cs + y * sn) - b));
    let th2 = tan(th / 2.0);
    // Mathematically p2 < 0 always; the second branch is only reached when p2 is NaN.
    var f2: f32;
    if p2 < 0.0 {
        f2 = 2.0 * b * (atan(-a * y / p1) + atan((a * y - (a * x + b) * th2) / p1)) / p3;
    } else {
        f2 = 2.0 * b * (hf_lib_arc_at(a * y / p1) + hf_lib_arc_at(((a * x + b) * th2 - a * y) / p1)) / p3;
    }
    return f1 + f2;
}
// @end

// @fn hfConvArc
// @needs hf_lib_consts, hf_lib_at3, hf_lib_rot, hf_lib_arcterm
// Arc n: centre center[3n..], radius radius[n], angle theta[n] degrees, rotation axis axis[3n..], rotation
// angle[n] degrees. Like the original it MUTATES angle (+EPS on every call) and theta (clamped to 360, then
// to 180 once its "over π" part has been added).
fn hf_conv_arc(x: u32, x_len: u32, center: u32, center_len: u32, radius: u32, radius_len: u32, theta: u32, theta_len: u32, axis: u32, axis_len: u32, angle: u32, angle_len: u32, s: u32, s_len: u32, t: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let pt = hf_lib_at3(x, x_len, 0u);
    // The original's PI = 3.141592 (sic), so rd·(−180) is not exactly −π.
    let rd = HF_LIB_ARC_PI / 180.0;
    var f = 0.0;
    for (var n = 0u; n < s_len; n++) {
        let sn = hf_at(s, s_len, n);
        let base = n * 3u;
        let ang = hf_at(angle, angle_len, n) + HF_EPS;
        hf_set(angle, angle_len, n, ang);
        // The +EPS nudges keep X away from exactly 0 (a division by X in arcterm).
        let ax = hf_lib_at3(axis, axis_len, base);
        var i = ax.x + HF_EPS;
        var j = ax.y + HF_EPS;
        var k = ax.z + HF_EPS;
        var ln = sqrt(i * i + j * j + k * k);
        if ln < HF_EPS {
            ln = HF_EPS;
        }
        i = i / ln;
        j = j / ln;
        k = k / ln;
        let ca = cos(rd * -ang);
        let sa = sin(rd * -ang);
        let cen = hf_lib_at3(center, center_len, base);
        let p = vec3<f32>(pt.x - cen.x, pt.y - cen.y, pt.z - cen.z);
        let r = hf_at(radius, radius_len, n);
        var th = hf_at(theta, theta_len, n);
        if th > 360.0 {
            th = 360.0;
            hf_set(theta, theta_len, n, th);
        }
        if th > 180.0 {
            // Arcs over 180° are split: the part beyond 180° is computed rotated by −180° about z.
            let over = (th - 180.0) * rd;
            th = 180.0;
            hf_set(theta, theta_len, n, th);
            let q = hf_lib_rot(i, j, k, ca, sa, p);
            let q2 = hf_lib_rot(0.0, 0.0, 1.0, cos(rd * -180.0), sin(rd * -180.0), q);
            f += hf_lib_arcterm(q2, r, sn, over);
        }
        f += hf_lib_arcterm(hf_lib_rot(i, j, k, ca, sa, p), r, sn, th * rd);
    }
    return f - t;
}
// @end

// ---------------------------------------------------------------------------------------------------
// §3 Operations on function values

// @helper hf_lib_blend_disp
// The blend displacement a0/(1 + (f1/a1)² + (f2/a2)²).
fn hf_lib_blend_disp(f1: f32, f2: f32, a0: f32, a1: f32, a2: f32) -> f32 {
    return a0 / (1.0 + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2));
}
// @end

// @fn hfBlendUni
// @needs hf_lib_blend_disp
fn hf_blend_uni(f1: f32, f2: f32, a0: f32, a1: f32, a2: f32) -> f32 {
    let d = hf_lib_blend_disp(f1, f2, a0, a1, a2);
    return f2 + f1 + sqrt(f1 * f1 + f2 * f2) + d;
}
// @end

// @fn hfBlendInt
// @needs hf_lib_blend_disp
fn hf_blend_int(f1: f32, f2: f32, a0: f32, a1: f32, a2: f32) -> f32 {
    let d = hf_lib_blend_disp(f1, f2, a0, a1, a2);
    return f2 + f1 - sqrt(f1 * f1 + f2 * f2) + d;
}
// @end

// ---------------------------------------------------------------------------------------------------
// §4 Space mappings: overwrite components 0..2 of `xt` and return 1.0; all new components are computed
// from the old ones before any is stored.

// @fn hfScale3D
// @needs hf_lib_at3, hf_lib_put3
fn hf_scale3d(xt: u32, xt_len: u32, sx: f32, sy: f32, sz: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x / sx, p.y / sy, p.z / sz));
    return 1.0;
}
// @end

// @fn hfShift3D
// @needs hf_lib_at3, hf_lib_put3
fn hf_shift3d(xt: u32, xt_len: u32, dx: f32, dy: f32, dz: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x - dx, p.y - dy, p.z - dz));
    return 1.0;
}
// @end

// @helper hf_lib_rot2
// (p, q) → (p·ct + q·st, −p·st + q·ct), shared by hfRotate3D* and hfTwist*.
fn hf_lib_rot2(p: f32, q: f32, theta: f32) -> vec2<f32> {
    let ct = cos(theta);
    let st = sin(theta);
    return vec2<f32>(p * ct + q * st, -p * st + q * ct);
}
// @end

// @fn hfRotate3DX
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2
fn hf_rotate3d_x(xt: u32, xt_len: u32, theta: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let yz = hf_lib_rot2(p.y, p.z, theta);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x, yz.x, yz.y));
    return 1.0;
}
// @end

// @fn hfRotate3DY
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2
fn hf_rotate3d_y(xt: u32, xt_len: u32, theta: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let zx = hf_lib_rot2(p.z, p.x, theta);
    hf_lib_put3(xt, xt_len, vec3<f32>(zx.y, p.y, zx.x));
    return 1.0;
}
// @end

// @fn hfRotate3DZ
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2
fn hf_rotate3d_z(xt: u32, xt_len: u32, theta: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let xy = hf_lib_rot2(p.x, p.y, theta);
    hf_lib_put3(xt, xt_len, vec3<f32>(xy.x, xy.y, p.z));
    return 1.0;
}
// @end

// @fn hfStretch3D
// @needs hf_lib_at3, hf_lib_put3
// Scaling about the point x0.
fn hf_stretch3d(xt: u32, xt_len: u32, x0: u32, x0_len: u32, sx: f32, sy: f32, sz: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let o = hf_lib_at3(x0, x0_len, 0u);
    hf_lib_put3(xt, xt_len, vec3<f32>(o.x + (p.x - o.x) / sx, o.y + (p.y - o.y) / sy, o.z + (p.z - o.z) / sz));
    return 1.0;
}
// @end

// @helper hf_lib_twist_angle
// The twist angle at axis coordinate u: linear from th1 at p1 to th2 at p2, not clamped.
fn hf_lib_twist_angle(u: f32, p1: f32, p2: f32, th1: f32, th2: f32) -> f32 {
    let t = (u - p1) / (p2 - p1);
    return (1.0 - t) * th1 + t * th2;
}
// @end

// @fn hfTwistX
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2, hf_lib_twist_angle
fn hf_twist_x(xt: u32, xt_len: u32, p1: f32, p2: f32, th1: f32, th2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let yz = hf_lib_rot2(p.y, p.z, hf_lib_twist_angle(p.x, p1, p2, th1, th2));
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x, yz.x, yz.y));
    return 1.0;
}
// @end

// @fn hfTwistY
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2, hf_lib_twist_angle
fn hf_twist_y(xt: u32, xt_len: u32, p1: f32, p2: f32, th1: f32, th2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let zx = hf_lib_rot2(p.z, p.x, hf_lib_twist_angle(p.y, p1, p2, th1, th2));
    hf_lib_put3(xt, xt_len, vec3<f32>(zx.y, p.y, zx.x));
    return 1.0;
}
// @end

// @fn hfTwistZ
// @needs hf_lib_at3, hf_lib_put3, hf_lib_rot2, hf_lib_twist_angle
fn hf_twist_z(xt: u32, xt_len: u32, p1: f32, p2: f32, th1: f32, th2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let xy = hf_lib_rot2(p.x, p.y, hf_lib_twist_angle(p.z, p1, p2, th1, th2));
    hf_lib_put3(xt, xt_len, vec3<f32>(xy.x, xy.y, p.z));
    return 1.0;
}
// @end

// @helper hf_lib_taper_scale
// The taper scale at axis coordinate u; a near-zero scale is replaced by 1 (as the original does).
fn hf_lib_taper_scale(u: f32, p1: f32, p2: f32, s1: f32, s2: f32) -> f32 {
    var scale: f32;
    if u < p1 {
        scale = s1;
    } else if u > p2 {
        scale = s2;
    } else {
        let t = (u - p1) / (p2 - p1);
        scale = (1.0 - t) * s1 + t * s2;
    }
    if abs(scale) < HF_EPS {
        return 1.0;
    }
    return scale;
}
// @end

// @fn hfTaperX
// @needs hf_lib_at3, hf_lib_put3, hf_lib_taper_scale
// Scales y and z.
fn hf_taper_x(xt: u32, xt_len: u32, p1: f32, p2: f32, s1: f32, s2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let sc = hf_lib_taper_scale(p.x, p1, p2, s1, s2);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x, p.y / sc, p.z / sc));
    return 1.0;
}
// @end

// @fn hfTaperY
// @needs hf_lib_at3, hf_lib_put3, hf_lib_taper_scale
// Scales z and x.
fn hf_taper_y(xt: u32, xt_len: u32, p1: f32, p2: f32, s1: f32, s2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let sc = hf_lib_taper_scale(p.y, p1, p2, s1, s2);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x / sc, p.y, p.z / sc));
    return 1.0;
}
// @end

// @fn hfTaperZ
// @needs hf_lib_at3, hf_lib_put3, hf_lib_taper_scale
// Scales x and y.
fn hf_taper_z(xt: u32, xt_len: u32, p1: f32, p2: f32, s1: f32, s2: f32) -> f32 {
    let p = hf_lib_at3(xt, xt_len, 0u);
    let sc = hf_lib_taper_scale(p.z, p1, p2, s1, s2);
    hf_lib_put3(xt, xt_len, vec3<f32>(p.x / sc, p.y / sc, p.z));
    return 1.0;
}
// @end

// @helper hf_lib_space_map
// @needs hf_lib_at3, hf_lib_put3
// Shared loop of hfSpaceMapCubic/Exp: groups i = 0, 3, 6, … < len(source) are applied one after the other,
// each to the point as already moved. `cubic` selects the weight: cubic fall-off cut at distance 1
// (in units of b), or the always-applied Gaussian.
fn hf_lib_space_map(xt: u32, xt_len: u32, source: u32, source_len: u32, tgt: u32, tgt_len: u32, b: u32, b_len: u32, cubic: bool) -> f32 {
    for (var i = 0u; i < source_len; i += 3u) {
        let p = hf_lib_at3(xt, xt_len, 0u);
        let tg = hf_lib_at3(tgt, tgt_len, i);
        let sr = hf_lib_at3(source, source_len, i);
        let bb = hf_lib_at3(b, b_len, i);
        let dt = vec3<f32>(tg.x - sr.x, tg.y - sr.y, tg.z - sr.z);
        let u = vec3<f32>(
            (p.x - tg.x) / (bb.x * (1.0 + sqrt(dt.x * dt.x))),
            (p.y - tg.y) / (bb.y * (1.0 + sqrt(dt.y * dt.y))),
            (p.z - tg.z) / (bb.z * (1.0 + sqrt(dt.z * dt.z))),
        );
        let w2 = u.x * u.x + u.y * u.y + u.z * u.z;
        var apply = true;
        var w: f32;
        if cubic {
            let r = sqrt(w2);
            apply = r <= 1.0;
            w = (1.0 - r) * (1.0 - r) * (1.0 - r) / (1.0 + r);
        } else {
            w = exp(-w2);
        }
        if apply {
            hf_lib_put3(xt, xt_len, vec3<f32>(p.x - w * dt.x, p.y - w * dt.y, p.z - w * dt.z));
        }
    }
    return 1.0;
}
// @end

// @fn hfSpaceMapCubic
// @needs hf_lib_space_map
fn hf_space_map_cubic(xt: u32, xt_len: u32, source: u32, source_len: u32, tgt: u32, tgt_len: u32, b: u32, b_len: u32) -> f32 {
    return hf_lib_space_map(xt, xt_len, source, source_len, tgt, tgt_len, b, b_len, true);
}
// @end

// @fn hfSpaceMapExp
// @needs hf_lib_space_map
fn hf_space_map_exp(xt: u32, xt_len: u32, source: u32, source_len: u32, tgt: u32, tgt_len: u32, b: u32, b_len: u32) -> f32 {
    return hf_lib_space_map(xt, xt_len, source, source_len, tgt, tgt_len, b, b_len, false);
}
// @end

// ---------------------------------------------------------------------------------------------------
// §5 Other registered functions

// @helper hf_lib_bernstein
// @needs hf_lib_powi
// The Bernstein basis of degree count − 1 at t, in elements 0..count−1 (count <= 21; the rest 0).
// The binomial coefficients C(d, i), d <= 20, are built multiplicatively: every intermediate is an
// integer below 2^24, so they are exact in f32 like the CPU's table.
fn hf_lib_bernstein(count: u32, t: f32) -> array<f32, 21> {
    var out: array<f32, 21>;
    let cnt = min(count, 21u);
    if cnt == 0u {
        return out;
    }
    let d = cnt - 1u;
    var binom = 1.0;
    for (var i = 0u; i < cnt; i++) {
        if i > 0u {
            binom = binom * f32(d - i + 1u) / f32(i);
        }
        out[i] = binom * hf_lib_powi(1.0 - t, d - i) * hf_lib_powi(t, i);
    }
    return out;
}
// @end

// @helper hf_lib_bez_count
// A control-point count trunc(v) of hfBezierVolume: 0 for NaN or <= 0, 0xffffffff (→ NaN) beyond 21.
fn hf_lib_bez_count(v: f32) -> u32 {
    if hf_is_nan(v) {
        return 0u;
    }
    let k = trunc(v);
    if k > 21.0 {
        return 0xffffffffu;
    }
    if k < 1.0 {
        return 0u;
    }
    return u32(k);
}
// @end

// @fn hfBezierVolume
// @needs hf_lib_consts, hf_lib_at3, hf_lib_r_int, hf_lib_bernstein, hf_lib_bez_count
// Trivariate Bézier field clipped to bbox = [xmin, ymin, zmin, xmax, ymax, zmax]; l, m, n are control-point
// COUNTS, m pairs with z and n with y. More than 21 points on an axis gives NaN.
fn hf_bezier_volume(x: u32, x_len: u32, l: f32, m: f32, n: f32, bbox: u32, bbox_len: u32, w: u32, w_len: u32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let cl = hf_lib_bez_count(l);
    let cm = hf_lib_bez_count(m);
    let ck = hf_lib_bez_count(n);
    if cl > 21u || cm > 21u || ck > 21u {
        return hf_nan();
    }
    let b0 = hf_lib_at3(bbox, bbox_len, 0u);
    let b1 = hf_lib_at3(bbox, bbox_len, 3u);
    let u = (p.x - b0.x) / (b1.x - b0.x);
    let vy = (p.y - b0.y) / (b1.y - b0.y);
    let vz = (p.z - b0.z) / (b1.z - b0.z);
    var bu = hf_lib_bernstein(cl, u);
    var bv = hf_lib_bernstein(cm, vz);
    var bw = hf_lib_bernstein(ck, vy);
    var sum = 0.0;
    for (var i = 0u; i < cl; i++) {
        for (var j = 0u; j < cm; j++) {
            for (var k = 0u; k < ck; k++) {
                sum += bu[i] * bv[j] * bw[k] * hf_at(w, w_len, i * cm * ck + j * ck + k);
            }
        }
    }
    let cx = (b1.x - p.x) * (p.x - b0.x);
    let cy = (b1.y - p.y) * (p.y - b0.y);
    let cz = (b1.z - p.z) * (p.z - b0.z);
    return hf_lib_r_int(hf_lib_r_int(hf_lib_r_int(cx, cy), cz), sum);
}
// @end

// @helper hf_lib_dcone
// Signed distance to a double cone: ρ·cos t − |w|·sin t, negated; t = atan(R).
fn hf_lib_dcone(rho: f32, w: f32, r: f32) -> f32 {
    let t = atan(r);
    return -(rho * cos(t) - abs(w) * sin(t));
}
// @end

// @fn hfDConeX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dcone
fn hf_dcone_x(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S11;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dcone(sqrt(d.z * d.z + d.y * d.y), d.x, r);
}
// @end

// @fn hfDConeY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dcone
fn hf_dcone_y(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S11;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dcone(sqrt(d.z * d.z + d.x * d.x), d.y, r);
}
// @end

// @fn hfDConeZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dcone
fn hf_dcone_z(x: u32, x_len: u32, c: u32, c_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S11;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dcone(sqrt(d.x * d.x + d.y * d.y), d.z, r);
}
// @end

// @fn hfDCylinder
// @needs hf_lib_consts, hf_lib_at3
// R minus the distance to the line through c with direction u.
fn hf_dcylinder(x: u32, x_len: u32, c: u32, c_len: u32, u: u32, u_len: u32, r: f32) -> f32 {
    if x_len != 3u {
        return HF_S11B;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let cc = hf_lib_at3(c, c_len, 0u);
    let uu = hf_lib_at3(u, u_len, 0u);
    // The code forms the direction as (c + u) − c, which is not exactly u in floating point.
    let e = vec3<f32>((cc.x + uu.x) - cc.x, (cc.y + uu.y) - cc.y, (cc.z + uu.z) - cc.z);
    let g = vec3<f32>(cc.x - p.x, cc.y - p.y, cc.z - p.z);
    let k0 = e.y * g.z - g.y * e.z;
    let k1 = e.z * g.x - e.x * g.z;
    let k2 = e.x * g.y - e.y * g.x;
    return r - sqrt((k0 * k0 + k1 * k1 + k2 * k2) / (e.x * e.x + e.y * e.y + e.z * e.z));
}
// @end

// @fn hfDEllipsoid
// @needs hf_lib_consts, hf_lib_at3
// Signed Euclidean distance (positive inside) by Newton iteration on the Lagrange parameter t of the
// closest point, at most 128 steps. f32/WGSL: the absolute stop |s| < 1e-6 is kept; in f32 it is often not
// reached (rounding noise in s), so the loop then runs to its cap from an already converged t.
fn hf_dellipsoid(x: u32, x_len: u32, c: u32, c_len: u32, a: f32, b: f32, c3: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    if abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c3) < HF_EPS {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let cc = hf_lib_at3(c, c_len, 0u);
    let xx = p.x - cc.x;
    let yy = p.y - cc.y;
    let zz = p.z - cc.z;
    let a2 = a * a;
    let b2 = b * b;
    let c2 = c3 * c3;
    let ca = a2 * (xx * xx);
    let cb = b2 * (yy * yy);
    let cc3 = c2 * (zz * zz);
    let ln = sqrt(xx * xx + yy * yy + zz * zz);
    let ux = xx / a;
    let uy = yy / b;
    let uz = zz / c3;
    let inside = ux * ux + uy * uy + uz * uz < 1.0;
    var t = 0.0;
    if !inside {
        // Signed comparison, as in the code (not of the absolute values).
        var mx = a;
        if b > mx {
            mx = b;
        }
        if c3 > mx {
            mx = c3;
        }
        t = mx * ln;
    }
    for (var it = 0u; it < 128u; it++) {
        let pp = t + a2;
        let q = t + b2;
        let r = t + c2;
        let bp = pp * pp;
        let bq = q * q;
        let br = r * r;
        let s = bp * bq * br - ca * bq * br - cb * bp * br - cc3 * bp * bq;
        // Absolute convergence test, made before updating t.
        if abs(s) < 1e-6 {
            break;
        }
        let pq = pp * q;
        let pr = pp * r;
        let qr = q * r;
        let pqr = pp * q * r;
        let ds = 2.0 * (pqr * (qr + pr + pq) - ca * qr * (q + r) - cb * pr * (pp + r) - cc3 * pq * (pp + q));
        t -= s / ds;
    }
    let cx = (a2 * p.x + t * cc.x) / (t + a2);
    let cy = (b2 * p.y + t * cc.y) / (t + b2);
    let cz = (c2 * p.z + t * cc.z) / (t + c2);
    let dist = sqrt((cx - p.x) * (cx - p.x) + (cy - p.y) * (cy - p.y) + (cz - p.z) * (cz - p.z));
    if inside {
        return dist;
    }
    return -dist;
}
// @end

// @helper hf_lib_dtorus
// Exact torus SDF in HyperFun sign: −(sqrt((ρ − R)² + w²) − r0).
fn hf_lib_dtorus(rho_in: f32, w: f32, big_r: f32, r0: f32) -> f32 {
    let rho = rho_in - big_r;
    let e = sqrt(rho * rho + w * w);
    return -(e - r0);
}
// @end

// @fn hfDTorusX
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dtorus
fn hf_dtorus_x(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dtorus(sqrt(d.y * d.y + d.z * d.z), d.x, big_r, r0);
}
// @end

// @fn hfDTorusY
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dtorus
fn hf_dtorus_y(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dtorus(sqrt(d.x * d.x + d.z * d.z), d.y, big_r, r0);
}
// @end

// @fn hfDTorusZ
// @needs hf_lib_consts, hf_lib_at3, hf_lib_dtorus
fn hf_dtorus_z(x: u32, x_len: u32, c: u32, c_len: u32, big_r: f32, r0: f32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let d = hf_lib_at3(x, x_len, 0u) - hf_lib_at3(c, c_len, 0u);
    return hf_lib_dtorus(sqrt(d.x * d.x + d.y * d.y), d.z, big_r, r0);
}
// @end

// @fn hfDBlendUni
// SARDF union blend: quadratic in the band |f1 − f2| <= r, max outside (NaN input gives 0).
fn hf_d_blend_uni(f1: f32, f2: f32, r: f32) -> f32 {
    let x = f1;
    let y = f2;
    var f = 0.0;
    if x - r <= y && y <= x + r {
        let b = -2.0 * x - 4.0 * r - 2.0 * y;
        let c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
        let d = b * b - 4.0 * 2.0 * c;
        if d >= 0.0 {
            f = (-b - sqrt(d)) / (2.0 * 2.0);
        }
    } else {
        // For r < 0 both tests may fire; the second wins, as in the code.
        if y < x - r {
            f = x;
        }
        if y > x + r {
            f = y;
        }
    }
    return f;
}
// @end

// @fn hfDBlendInt
// SARDF intersection blend: quadratic in the band |f1 − f2| <= r, min outside (NaN input gives 0).
fn hf_d_blend_int(f1: f32, f2: f32, r: f32) -> f32 {
    let x = f1;
    let y = f2;
    var f = 0.0;
    if x - r <= y && y <= x + r {
        let b = -2.0 * x + 4.0 * r - 2.0 * y;
        let c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
        let d = b * b - 4.0 * 2.0 * c;
        if d >= 0.0 {
            f = (-b + sqrt(d)) / (2.0 * 2.0);
        }
    } else {
        if y < x - r {
            f = y;
        }
        if y > x + r {
            f = x;
        }
    }
    return f;
}
// @end

// ---------------------------------------------------------------------------------------------------
// The SARDF polynomial solver (quartic.c): roots in production order, at most 4, no recursion
// (quartic → cubic → quadratic → linear).

// @helper hf_lib_roots_push
// A root list in production order; a push beyond 4 roots is dropped.
struct HfLibRoots {
    v: array<f32, 4>,
    n: u32,
}

fn hf_lib_roots_push(r: HfLibRoots, v: f32) -> HfLibRoots {
    var o = r;
    if o.n < 4u {
        o.v[o.n] = v;
        o.n = o.n + 1u;
    }
    return o;
}
// @end

// @helper hf_lib_roots_get
// @needs hf_lib_roots_push
// Root i in production order, NaN if there are fewer (the original read an uninitialised value).
fn hf_lib_roots_get(r: HfLibRoots, i: u32) -> f32 {
    var o = r;
    if i < o.n && i < 4u {
        return o.v[i];
    }
    return hf_nan();
}
// @end

// @helper hf_lib_sign
// sign(v): 0, −1 or 1 (NaN counts as positive, as in the C `else`).
fn hf_lib_sign(v: f32) -> f32 {
    if v == 0.0 {
        return 0.0;
    }
    if v < 0.0 {
        return -1.0;
    }
    return 1.0;
}
// @end

// @helper hf_lib_fdiv
// @needs hf_lib_consts, hf_lib_sign
// The solver's "safe" division: 0/0 = 0, a/0 = ±LARGE, and a quotient that would overflow is ±LARGE.
// f32/WGSL: the code's overflow test `a + b == a` is made as the f64 reference makes it, i.e. |b| at most
// half an f64 ulp of a (|b| <= |a|·2^-53, to within a factor < 2 of the exact ulp); the literal test in
// f32 would already fire for quotients above ~2^24 and give LARGE where the CPU gives the quotient.
fn hf_lib_fdiv(a: f32, b: f32) -> f32 {
    if b == 0.0 {
        if a == 0.0 {
            return 0.0;
        }
        return HF_LIB_LARGE * hf_lib_sign(a);
    }
    if a == 0.0 {
        return 0.0;
    }
    if abs(b) <= abs(a) * HF_LIB_F64_HALF_ULP {
        return HF_LIB_LARGE * hf_lib_sign(a) * hf_lib_sign(b);
    }
    return a / b;
}
// @end

// @helper hf_lib_cbrt
// f32/WGSL: C cbrt (WGSL has none): the real cube root, negative for a negative argument.
fn hf_lib_cbrt(v: f32) -> f32 {
    if v == 0.0 || hf_is_nan(v) {
        return v;
    }
    let r = pow(abs(v), 1.0 / 3.0);
    return select(r, -r, v < 0.0);
}
// @end

// @helper hf_lib_linear
// @needs hf_lib_roots_push, hf_lib_fdiv
fn hf_lib_linear(c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c1 == 0.0 {
        return out;
    }
    return hf_lib_roots_push(out, hf_lib_fdiv(-c0, c1));
}
// @end

// @helper hf_lib_quadratic
// @needs hf_lib_roots_push, hf_lib_fdiv, hf_lib_linear
fn hf_lib_quadratic(c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    if c2 == 0.0 {
        return hf_lib_linear(c1, c0);
    }
    let d = c1 * c1 - 4.0 * c2 * c0;
    var out: HfLibRoots;
    if d == 0.0 {
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1, 2.0 * c2));
    } else if d > 0.0 {
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1 + sqrt(d), 2.0 * c2));
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1 - sqrt(d), 2.0 * c2));
    }
    return out;
}
// @end

// @helper hf_lib_cubic
// @needs hf_lib_roots_push, hf_lib_fdiv, hf_lib_cbrt, hf_lib_quadratic
// f32/WGSL: acos is the prelude's hf_acos (NaN outside [-1, 1], as C; WGSL's acos is undefined there).
fn hf_lib_cubic(c3: f32, c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c3 == 0.0 {
        return hf_lib_quadratic(c2, c1, c0);
    }
    if c2 == 0.0 && c1 == 0.0 {
        return hf_lib_roots_push(out, hf_lib_cbrt(hf_lib_fdiv(-c0, c3)));
    }
    if c0 == 0.0 {
        out = hf_lib_roots_push(out, 0.0);
        var qr = hf_lib_quadratic(c3, c2, c1);
        for (var i = 0u; i < min(qr.n, 4u); i++) {
            if qr.v[i] != 0.0 {
                out = hf_lib_roots_push(out, qr.v[i]);
            }
        }
        return out;
    }
    var k: f32;
    var p: f32;
    var q: f32;
    if c2 != 0.0 {
        k = hf_lib_fdiv(-c2, 3.0 * c3);
        p = hf_lib_fdiv(3.0 * c3 * c1 - c2 * c2, -3.0 * c3 * c3);
        q = hf_lib_fdiv(2.0 * c2 * c2 * c2 - 9.0 * c3 * c2 * c1 + 27.0 * c3 * c3 * c0, -27.0 * c3 * c3 * c3);
    } else {
        k = 0.0;
        p = hf_lib_fdiv(-c1, c3);
        q = hf_lib_fdiv(-c0, c3);
    }
    let pp = p * p / 27.0 * p;
    let w = q / 4.0 * q - pp;
    if w < 0.0 {
        let a = hf_acos(hf_lib_fdiv(q, 2.0 * sqrt(pp))) / 3.0;
        // The code's literal, not 4/3.
        let t = hf_sqrt(p * 1.33333333333333);
        out = hf_lib_roots_push(out, t * cos(a) + k);
        out = hf_lib_roots_push(out, t * cos(a + (2.0 * HF_PI) / 3.0) + k);
        out = hf_lib_roots_push(out, t * cos(a + (4.0 * HF_PI) / 3.0) + k);
        return out;
    } else if w == 0.0 {
        return hf_lib_roots_push(out, 2.0 * hf_lib_cbrt(q / 2.0) + k);
    }
    return hf_lib_roots_push(out, hf_lib_cbrt(q / 2.0 + sqrt(w)) + hf_lib_cbrt(q / 2.0 - sqrt(w)) + k);
}
// @end

// @helper hf_lib_quartic
// @needs hf_lib_roots_push, hf_lib_roots_get, hf_lib_fdiv, hf_lib_cubic, hf_lib_quadratic
fn hf_lib_quartic(c4: f32, c3: f32, c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c0 == 0.0 {
        out = hf_lib_roots_push(out, 0.0);
        var cr = hf_lib_cubic(c4, c3, c2, c1);
        for (var i = 0u; i < min(cr.n, 4u); i++) {
            if cr.v[i] != 0.0 {
                out = hf_lib_roots_push(out, cr.v[i]);
            }
        }
        return out;
    }
    let a3 = hf_lib_fdiv(c3, c4);
    let a2 = hf_lib_fdiv(c2, c4);
    let a1 = hf_lib_fdiv(c1, c4);
    let a0 = hf_lib_fdiv(c0, c4);
    // Resolvent cubic; h is its largest root, chosen in the code's order of comparisons.
    var rc = hf_lib_cubic(-8.0, 4.0 * a2, 8.0 * a0 - 2.0 * a1 * a3, a1 * a1 - a0 * (4.0 * a2 - a3 * a3));
    var h = hf_lib_roots_get(rc, 0u);
    if rc.n == 2u {
        if rc.v[1] > h {
            h = rc.v[1];
        }
    } else if rc.n == 3u {
        if rc.v[1] > rc.v[2] {
            if rc.v[1] > h {
                h = rc.v[1];
            }
        } else if rc.v[2] > h {
            h = rc.v[2];
        }
    }
    if h * h > a0 {
        let bb = sqrt(h * h - a0);
        let m = hf_lib_fdiv(a3 * h - a1, 2.0 * bb);
        var q1 = hf_lib_quadratic(1.0, a3 / 2.0 + m, h + bb);
        for (var i = 0u; i < min(q1.n, 4u); i++) {
            out = hf_lib_roots_push(out, q1.v[i]);
        }
        var q2 = hf_lib_quadratic(1.0, a3 / 2.0 - m, h - bb);
        for (var i = 0u; i < min(q2.n, 4u); i++) {
            out = hf_lib_roots_push(out, q2.v[i]);
        }
    }
    return out;
}
// @end

// @fn hfDUni
// @needs hf_lib_consts, hf_lib_quartic, hf_lib_roots_get
// SARDF union (angle approach in quadrant I, bounded approach in quadrant III); falling through every
// test returns 0, as the original does. f32/WGSL: square roots that may be of a negative number use the
// prelude's hf_sqrt (NaN, as C; WGSL's sqrt is undefined there).
fn hf_d_uni(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    let x = f1;
    let y = f2;
    if abs(x) < HF_LIB_T7 && abs(y) < HF_LIB_T7 {
        return 0.0;
    }
    if abs(x) < HF_LIB_T7 && y > 0.0 {
        return y;
    }
    if abs(x) < HF_LIB_T7 && y < 0.0 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x > 0.0 {
        return x;
    }
    if abs(y) < HF_LIB_T7 && x < 0.0 {
        return 0.0;
    }
    if abs(y) > HF_LIB_T7 && abs(x) > HF_LIB_T7 {
        if y > 0.0 && x < 0.0 {
            return y;
        }
        if x > 0.0 && y < 0.0 {
            return x;
        }
        if x > 0.0 && y > 0.0 {
            let g = 1.0 / tan(alpha);
            let g2 = tan(alpha);
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = tan(alpha);
                let aa = t * t + 2.0 * t - 1.0;
                let b = -2.0 * t * (x + y);
                let c = x * x + y * y;
                return (-b - hf_sqrt(b * b - 4.0 * aa * c)) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
        let lim2 = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
        if x < 0.0 && y < 0.0 {
            if x >= -r || y >= -r || (x >= -2.0 * r && y >= -2.0 * r && lim2 >= r * r) {
                let xx = -(x * x) / (4.0 * r);
                let yy = -(y * y) / (4.0 * r);
                if x <= yy && y <= xx {
                    let sr = hf_sqrt(r);
                    let m = hf_lib_roots_get(hf_lib_quartic(1.0, -4.0 * sr, -4.0 * r, -4.0 * sr * (x + y), -(x * x + y * y)), 1u);
                    return -m * m;
                }
                if y > xx {
                    return y;
                }
                if yy < x {
                    return x;
                }
            } else if x - r <= y && y <= x + r {
                let b = -2.0 * x - 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b - sqrt(ds)) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return x;
                }
                if y > x + r {
                    return y;
                }
            }
        }
    }
    return 0.0;
}
// @end

// @helper hf_lib_d_int
// @needs hf_lib_consts, hf_lib_quartic, hf_lib_roots_get
// SARDF intersection (bounded approach in quadrant I, angle approach in quadrant III), shared by hfDInt
// and hfDSub; falling through every test returns 0. f32/WGSL: hf_sqrt as in hfDUni.
fn hf_lib_d_int(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    let x = f1;
    let y = f2;
    if abs(x) < HF_LIB_T7 && abs(y) < HF_LIB_T7 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x > 0.0 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x < 0.0 {
        return x;
    }
    if abs(x) < HF_LIB_T7 && y > 0.0 {
        return 0.0;
    }
    if abs(x) < HF_LIB_T7 && y < 0.0 {
        return y;
    }
    if abs(y) > HF_LIB_T7 && abs(x) > HF_LIB_T7 {
        if x < 0.0 && y > 0.0 {
            return x;
        }
        if y < 0.0 && x > 0.0 {
            return y;
        }
        if x > 0.0 && y > 0.0 {
            let lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
            if x <= r || y <= r || (x <= 2.0 * r && y <= 2.0 * r && lim >= r * r) {
                let xx = (x * x) / (4.0 * r);
                let yy = (y * y) / (4.0 * r);
                if xx <= y && yy <= x {
                    let sr = hf_sqrt(r);
                    // Note the association (4·(X+Y))·sR, unlike hfDUni's ((−4)·sR)·(X+Y).
                    let m = hf_lib_roots_get(hf_lib_quartic(1.0, -4.0 * sr, -4.0 * r, 4.0 * (x + y) * sr, -(x * x + y * y)), 1u);
                    return m * m;
                }
                if xx > y {
                    return y;
                }
                if yy > x {
                    return x;
                }
            } else if x - r <= y && y <= x + r {
                let b = -2.0 * x + 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b + sqrt(ds)) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return y;
                }
                if y > x + r {
                    return x;
                }
            }
        }
        if x < 0.0 && y < 0.0 {
            let g = 1.0 / tan(alpha);
            let g2 = tan(alpha);
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = tan(alpha);
                let aa = 1.0 - t * t - 2.0 * t;
                let b = 2.0 * t * (x + y);
                let c = -x * x - y * y;
                return (-b - hf_sqrt(b * b - 4.0 * aa * c)) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
    }
    return 0.0;
}
// @end

// @fn hfDInt
// @needs hf_lib_d_int
fn hf_d_int(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    return hf_lib_d_int(f1, f2, r, alpha);
}
// @end

// @fn hfDSub
// @needs hf_lib_d_int
// hfDSub(f1, f2, r, α) = hfDInt(f1, −f2, r, α).
fn hf_d_sub(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    return hf_lib_d_int(f1, -f2, r, alpha);
}
// @end

// @fn hfSawtooth
// @needs hf_lib_consts
// n − 1 terms of the Fourier series of a sawtooth; trunc(n) <= 1 (or NaN n) gives 0 and more than
// 1 000 000 terms gives NaN, as on the CPU.
fn hf_sawtooth(t: f32, n: f32, a: f32, f: f32) -> f32 {
    if hf_is_nan(n) {
        return 0.0;
    }
    let kf = trunc(n);
    if kf <= 1.0 {
        return 0.0;
    }
    if kf - 1.0 > HF_LIB_SAW_MAX_TERMS {
        return hf_nan();
    }
    let k = u32(kf);
    var res = 0.5;
    for (var i = 1u; i < k; i++) {
        let fi = f32(i);
        res -= sin(2.0 * HF_PI * fi * f * t) / fi;
    }
    return res * (2.0 / (a * HF_PI));
}
// @end
