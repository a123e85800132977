const HF_MEM_SIZE: u32 = 8u;
// (shaders/prelude.wgsl)
// R-intersection with ALPHA = 0: p + q − sqrt(p² + q²), in the prelude's cancellation-free form (see
// hf_inter: a block's slab products span many orders of magnitude far from the block). The library drops
// ALPHA exactly, so unlike the language's `&` an infinite operand gives the IEEE value of the plain form
// (−inf for a −inf operand), as the f64 library does.
fn hf_lib_r_int(p: f32, q: f32) -> f32 {
    if !hf_rfinite(p, q) {
        // The plain form's IEEE value, without its square root (a driver may compute both sides of a
        // small `if`): −inf when one operand is −inf and the other below +inf, else NaN.
        let inf = hf_inf();
        return select(hf_nan_v, -inf, (p == -inf && q < inf) || (q == -inf && p < inf));
    }
    let s = p + q;
    let h = hf_rhyp(p, q);
    if s <= 0.0 {
        return s - h;
    }
    return 2.0 * p * q / (s + h);
}
// hfSphere (printed from src/library)
fn hf_sphere(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = hf_at(p1, p1_len, 0u);
    let v6 = hf_at(p1, p1_len, 1u);
    let v7 = hf_at(p1, p1_len, 2u);
    let v8 = v2 - v5;
    let v9 = v3 - v6;
    let v10 = v4 - v7;
    let v11 = p2 * p2;
    let v12 = v8 * v8;
    let v13 = v11 - v12;
    let v14 = v9 * v9;
    let v15 = v13 - v14;
    let v16 = v10 * v10;
    let v17 = v15 - v16;
    let v18 = select((-1111111100000.0), v17, v1);
    return v18;
}
// hfCylinderX (printed from src/library)
fn hf_cylinder_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = hf_at(p1, p1_len, 0u);
    let v6 = hf_at(p1, p1_len, 1u);
    let v7 = hf_at(p1, p1_len, 2u);
    let v8 = v2 - v5;
    let v9 = v3 - v6;
    let v10 = v4 - v7;
    let v11 = p2 * p2;
    let v12 = v9 * v9;
    let v13 = v11 - v12;
    let v14 = v10 * v10;
    let v15 = v13 - v14;
    let v16 = select((-1111111100000.0), v15, v1);
    return v16;
}
// hfCylinderY (printed from src/library)
fn hf_cylinder_y(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = hf_at(p1, p1_len, 0u);
    let v6 = hf_at(p1, p1_len, 1u);
    let v7 = hf_at(p1, p1_len, 2u);
    let v8 = v2 - v5;
    let v9 = v3 - v6;
    let v10 = v4 - v7;
    let v11 = p2 * p2;
    let v12 = v8 * v8;
    let v13 = v11 - v12;
    let v14 = v10 * v10;
    let v15 = v13 - v14;
    let v16 = select((-1111111100000.0), v15, v1);
    return v16;
}
// hfCylinderZ (printed from src/library)
fn hf_cylinder_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = hf_at(p1, p1_len, 0u);
    let v6 = hf_at(p1, p1_len, 1u);
    let v7 = hf_at(p1, p1_len, 2u);
    let v8 = v2 - v5;
    let v9 = v3 - v6;
    let v10 = v4 - v7;
    let v11 = p2 * p2;
    let v12 = v8 * v8;
    let v13 = v11 - v12;
    let v14 = v9 * v9;
    let v15 = v13 - v14;
    let v16 = select((-1111111100000.0), v15, v1);
    return v16;
}
// hfBlendUni (printed from src/library)
fn hf_blend_uni(p0: f32, p1: f32, p2: f32, p3: f32, p4: f32) -> f32 {
    let v1 = p0 / p3;
    let v2 = v1 * v1;
    let v3 = 1.0 + v2;
    let v4 = p1 / p4;
    let v5 = v4 * v4;
    let v6 = v3 + v5;
    let v7 = p2 / v6;
    let v8 = -p1;
    let v9 = -p0;
    let v10 = hf_lib_r_int(v8, v9);
    let v11 = -v10;
    let v12 = v11 + v7;
    return v12;
}
// object blend
fn hf_obj0() -> f32 {
    var v3_cross: f32 = hf_nan();
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = hf_mem[0u];
    let t1: f32 = hf_mem[0u];
    let t2: f32 = t1 * t0;
    let t3: f32 = 6.25 - t2;
    let t4: f32 = hf_cylinder_x(0u, 3u, 5u, 3u, 0.5);
    let t5: f32 = hf_inter(t4, t3);
    let v0_px: f32 = t5;
    let t6: f32 = hf_mem[1u];
    let t7: f32 = hf_mem[1u];
    let t8: f32 = t7 * t6;
    let t9: f32 = 6.25 - t8;
    let t10: f32 = hf_cylinder_y(0u, 3u, 5u, 3u, 0.5);
    let t11: f32 = hf_inter(t10, t9);
    let v1_py: f32 = t11;
    let t12: f32 = hf_mem[2u];
    let t13: f32 = hf_mem[2u];
    let t14: f32 = t13 * t12;
    let t15: f32 = 6.25 - t14;
    let t16: f32 = hf_cylinder_z(0u, 3u, 5u, 3u, 0.5);
    let t17: f32 = hf_inter(t16, t15);
    let v2_pz: f32 = t17;
    let t18: f32 = hf_blend_uni(v0_px, v1_py, 0.6, 0.8, 0.8);
    v3_cross = t18;
    let t19: f32 = hf_blend_uni(v3_cross, v2_pz, 0.6, 0.8, 0.8);
    v3_cross = t19;
    let t20: f32 = hf_sphere(0u, 3u, 5u, 3u, 1.1);
    let v4_ball: f32 = t20;
    let t21: f32 = hf_blend_uni(v3_cross, v4_ball, 1.0, 1.2, 1.2);
    return t21;
}

fn hf_model(p: vec3<f32>) -> f32 {
    hf_status = 0u;
    hf_mem[0u] = p[0];
    hf_mem[1u] = p[1];
    hf_mem[2u] = p[2];
    hf_mem[3u] = hf_param(0u);
    hf_mem[4u] = 0.0;
    return hf_obj0();
}
fn hf_attributes() -> vec4<f32> {
    return vec4<f32>(hf_at(4u, 1u, 0u), hf_at(4u, 1u, 1u), hf_at(4u, 1u, 2u), 1.0);
}
fn hf_cull(o: vec3<f32>, d: vec3<f32>, t0: f32, t1: f32, margin: f32) -> bool {
    return true;
}
// (shaders/interval.wgsl)
// hfSphere (printed from src/library)
fn hfi_sphere(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_at(p1, p1_len, 0u);
    let v6 = hfi_at(p1, p1_len, 1u);
    let v7 = hfi_at(p1, p1_len, 2u);
    let v8 = hfi_sub(v2, v5);
    let v9 = hfi_sub(v3, v6);
    let v10 = hfi_sub(v4, v7);
    let v11 = hfi_sqr(p2);
    let v12 = hfi_sqr(v8);
    let v13 = hfi_sub(v11, v12);
    let v14 = hfi_sqr(v9);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_sqr(v10);
    let v17 = hfi_sub(v15, v16);
    let v18 = hfi_select(v1, v17, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v18;
}
// hfCylinderX (printed from src/library)
fn hfi_cylinder_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_at(p1, p1_len, 0u);
    let v6 = hfi_at(p1, p1_len, 1u);
    let v7 = hfi_at(p1, p1_len, 2u);
    let v8 = hfi_sub(v2, v5);
    let v9 = hfi_sub(v3, v6);
    let v10 = hfi_sub(v4, v7);
    let v11 = hfi_sqr(p2);
    let v12 = hfi_sqr(v9);
    let v13 = hfi_sub(v11, v12);
    let v14 = hfi_sqr(v10);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_select(v1, v15, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfCylinderY (printed from src/library)
fn hfi_cylinder_y(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_at(p1, p1_len, 0u);
    let v6 = hfi_at(p1, p1_len, 1u);
    let v7 = hfi_at(p1, p1_len, 2u);
    let v8 = hfi_sub(v2, v5);
    let v9 = hfi_sub(v3, v6);
    let v10 = hfi_sub(v4, v7);
    let v11 = hfi_sqr(p2);
    let v12 = hfi_sqr(v8);
    let v13 = hfi_sub(v11, v12);
    let v14 = hfi_sqr(v10);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_select(v1, v15, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfCylinderZ (printed from src/library)
fn hfi_cylinder_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_at(p1, p1_len, 0u);
    let v6 = hfi_at(p1, p1_len, 1u);
    let v7 = hfi_at(p1, p1_len, 2u);
    let v8 = hfi_sub(v2, v5);
    let v9 = hfi_sub(v3, v6);
    let v10 = hfi_sub(v4, v7);
    let v11 = hfi_sqr(p2);
    let v12 = hfi_sqr(v8);
    let v13 = hfi_sub(v11, v12);
    let v14 = hfi_sqr(v9);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_select(v1, v15, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfBlendUni (printed from src/library)
fn hfi_blend_uni(p0: vec2<f32>, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_div(p0, p3);
    let v2 = hfi_sqr(v1);
    let v3 = hfi_add(vec2<f32>(1.0, 1.0), v2);
    let v4 = hfi_div(p1, p4);
    let v5 = hfi_sqr(v4);
    let v6 = hfi_add(v3, v5);
    let v7 = hfi_div(p2, v6);
    let v8 = hfi_neg(p1);
    let v9 = hfi_neg(p0);
    let v10 = hfi_inter(v8, v9);
    let v11 = hfi_neg(v10);
    let v12 = hfi_add(v11, v7);
    return v12;
}
// object blend
fn hfi_obj0() -> vec2<f32> {
    var v3_cross: vec2<f32> = hfi_nan();
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_mem[0u];
    let t1: vec2<f32> = hfi_mem[0u];
    let t2: vec2<f32> = hfi_mul(t1, t0);
    let t3: vec2<f32> = hfi_sub(vec2<f32>(6.25, 6.25), t2);
    let t4: vec2<f32> = hfi_cylinder_x(0u, 3u, 5u, 3u, vec2<f32>(0.5, 0.5));
    let t5: vec2<f32> = hfi_inter(t4, t3);
    let v0_px: vec2<f32> = t5;
    let t6: vec2<f32> = hfi_mem[1u];
    let t7: vec2<f32> = hfi_mem[1u];
    let t8: vec2<f32> = hfi_mul(t7, t6);
    let t9: vec2<f32> = hfi_sub(vec2<f32>(6.25, 6.25), t8);
    let t10: vec2<f32> = hfi_cylinder_y(0u, 3u, 5u, 3u, vec2<f32>(0.5, 0.5));
    let t11: vec2<f32> = hfi_inter(t10, t9);
    let v1_py: vec2<f32> = t11;
    let t12: vec2<f32> = hfi_mem[2u];
    let t13: vec2<f32> = hfi_mem[2u];
    let t14: vec2<f32> = hfi_mul(t13, t12);
    let t15: vec2<f32> = hfi_sub(vec2<f32>(6.25, 6.25), t14);
    let t16: vec2<f32> = hfi_cylinder_z(0u, 3u, 5u, 3u, vec2<f32>(0.5, 0.5));
    let t17: vec2<f32> = hfi_inter(t16, t15);
    let v2_pz: vec2<f32> = t17;
    let t18: vec2<f32> = hfi_blend_uni(v0_px, v1_py, vec2<f32>(0.59999996, 0.6), vec2<f32>(0.79999995, 0.8), vec2<f32>(0.79999995, 0.8));
    v3_cross = t18;
    let t19: vec2<f32> = hfi_blend_uni(v3_cross, v2_pz, vec2<f32>(0.59999996, 0.6), vec2<f32>(0.79999995, 0.8), vec2<f32>(0.79999995, 0.8));
    v3_cross = t19;
    let t20: vec2<f32> = hfi_sphere(0u, 3u, 5u, 3u, vec2<f32>(1.0999999, 1.1));
    let v4_ball: vec2<f32> = t20;
    let t21: vec2<f32> = hfi_blend_uni(v3_cross, v4_ball, vec2<f32>(1.0, 1.0), vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2));
    return t21;
}

fn hfi_model(lo: vec3<f32>, hi: vec3<f32>) -> vec2<f32> {
    hfi_whole = false;
    hfi_mem[0u] = vec2<f32>(min(lo[0], hi[0]), max(lo[0], hi[0]));
    hfi_mem[1u] = vec2<f32>(min(lo[1], hi[1]), max(lo[1], hi[1]));
    hfi_mem[2u] = vec2<f32>(min(lo[2], hi[2]), max(lo[2], hi[2]));
    hfi_mem[3u] = hfi_c(hf_param(0u));
    hfi_mem[4u] = hfi_c(0.0);
    let r = hfi_obj0();
    return select(r, hfi_entire(), hfi_whole);
}
// (shaders/dual.wgsl)
// hfSphere (printed from src/library)
fn hfd_sphere(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_at(p1, p1_len, 0u);
    let v6 = hfd_at(p1, p1_len, 1u);
    let v7 = hfd_at(p1, p1_len, 2u);
    let v8 = hfd_sub(v2, v5);
    let v9 = hfd_sub(v3, v6);
    let v10 = hfd_sub(v4, v7);
    let v11 = hfd_sqr(p2);
    let v12 = hfd_sqr(v8);
    let v13 = hfd_sub(v11, v12);
    let v14 = hfd_sqr(v9);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_sqr(v10);
    let v17 = hfd_sub(v15, v16);
    let v18 = hfd_select(v1, v17, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v18;
}
// hfCylinderX (printed from src/library)
fn hfd_cylinder_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_at(p1, p1_len, 0u);
    let v6 = hfd_at(p1, p1_len, 1u);
    let v7 = hfd_at(p1, p1_len, 2u);
    let v8 = hfd_sub(v2, v5);
    let v9 = hfd_sub(v3, v6);
    let v10 = hfd_sub(v4, v7);
    let v11 = hfd_sqr(p2);
    let v12 = hfd_sqr(v9);
    let v13 = hfd_sub(v11, v12);
    let v14 = hfd_sqr(v10);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_select(v1, v15, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfCylinderY (printed from src/library)
fn hfd_cylinder_y(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_at(p1, p1_len, 0u);
    let v6 = hfd_at(p1, p1_len, 1u);
    let v7 = hfd_at(p1, p1_len, 2u);
    let v8 = hfd_sub(v2, v5);
    let v9 = hfd_sub(v3, v6);
    let v10 = hfd_sub(v4, v7);
    let v11 = hfd_sqr(p2);
    let v12 = hfd_sqr(v8);
    let v13 = hfd_sub(v11, v12);
    let v14 = hfd_sqr(v10);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_select(v1, v15, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfCylinderZ (printed from src/library)
fn hfd_cylinder_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_at(p1, p1_len, 0u);
    let v6 = hfd_at(p1, p1_len, 1u);
    let v7 = hfd_at(p1, p1_len, 2u);
    let v8 = hfd_sub(v2, v5);
    let v9 = hfd_sub(v3, v6);
    let v10 = hfd_sub(v4, v7);
    let v11 = hfd_sqr(p2);
    let v12 = hfd_sqr(v8);
    let v13 = hfd_sub(v11, v12);
    let v14 = hfd_sqr(v9);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_select(v1, v15, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v16;
}
// hfBlendUni (printed from src/library)
fn hfd_blend_uni(p0: vec4<f32>, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_div(p0, p3);
    let v2 = hfd_sqr(v1);
    let v3 = hfd_add(hfd_lit(1.0, 1.0), v2);
    let v4 = hfd_div(p1, p4);
    let v5 = hfd_sqr(v4);
    let v6 = hfd_add(v3, v5);
    let v7 = hfd_div(p2, v6);
    let v8 = hfd_neg(p1);
    let v9 = hfd_neg(p0);
    let v10 = hfd_inter(v8, v9);
    let v11 = hfd_neg(v10);
    let v12 = hfd_add(v11, v7);
    return v12;
}
// object blend
fn hfd_obj0() -> vec4<f32> {
    var v3_cross: vec4<f32> = hfd_nan();
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_mem[0u];
    let t1: vec4<f32> = hfd_mem[0u];
    let t2: vec4<f32> = hfd_mul(t1, t0);
    let t3: vec4<f32> = hfd_sub(hfd_lit(6.25, 6.25), t2);
    let t4: vec4<f32> = hfd_cylinder_x(0u, 3u, 5u, 3u, hfd_lit(0.5, 0.5));
    let t5: vec4<f32> = hfd_inter(t4, t3);
    let v0_px: vec4<f32> = t5;
    let t6: vec4<f32> = hfd_mem[1u];
    let t7: vec4<f32> = hfd_mem[1u];
    let t8: vec4<f32> = hfd_mul(t7, t6);
    let t9: vec4<f32> = hfd_sub(hfd_lit(6.25, 6.25), t8);
    let t10: vec4<f32> = hfd_cylinder_y(0u, 3u, 5u, 3u, hfd_lit(0.5, 0.5));
    let t11: vec4<f32> = hfd_inter(t10, t9);
    let v1_py: vec4<f32> = t11;
    let t12: vec4<f32> = hfd_mem[2u];
    let t13: vec4<f32> = hfd_mem[2u];
    let t14: vec4<f32> = hfd_mul(t13, t12);
    let t15: vec4<f32> = hfd_sub(hfd_lit(6.25, 6.25), t14);
    let t16: vec4<f32> = hfd_cylinder_z(0u, 3u, 5u, 3u, hfd_lit(0.5, 0.5));
    let t17: vec4<f32> = hfd_inter(t16, t15);
    let v2_pz: vec4<f32> = t17;
    let t18: vec4<f32> = hfd_blend_uni(v0_px, v1_py, hfd_lit(0.59999996, 0.6), hfd_lit(0.79999995, 0.8), hfd_lit(0.79999995, 0.8));
    v3_cross = t18;
    let t19: vec4<f32> = hfd_blend_uni(v3_cross, v2_pz, hfd_lit(0.59999996, 0.6), hfd_lit(0.79999995, 0.8), hfd_lit(0.79999995, 0.8));
    v3_cross = t19;
    let t20: vec4<f32> = hfd_sphere(0u, 3u, 5u, 3u, hfd_lit(1.0999999, 1.1));
    let v4_ball: vec4<f32> = t20;
    let t21: vec4<f32> = hfd_blend_uni(v3_cross, v4_ball, hfd_lit(1.0, 1.0), hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2));
    return t21;
}

fn hfd_model(lo: vec3<f32>, hi: vec3<f32>, d: vec3<f32>) -> vec4<f32> {
    hfd_whole = false;
    hfd_mem[0u] = vec4<f32>(min(lo[0], hi[0]), max(lo[0], hi[0]), d[0], 0.0);
    hfd_mem[1u] = vec4<f32>(min(lo[1], hi[1]), max(lo[1], hi[1]), d[1], 0.0);
    hfd_mem[2u] = vec4<f32>(min(lo[2], hi[2]), max(lo[2], hi[2]), d[2], 0.0);
    hfd_mem[3u] = hfd_c(hf_param(0u));
    hfd_mem[4u] = hfd_c(0.0);
    let r = hfd_obj0();
    return select(r, hfd_entire(), hfd_whole);
}

