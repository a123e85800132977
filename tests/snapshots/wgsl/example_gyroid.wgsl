const HF_MEM_SIZE: u32 = 8u;
// (shaders/prelude.wgsl)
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
// object gyroid
fn hf_obj0() -> f32 {
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = 2.0 * 3.1415927;
    let t1: f32 = t0 / 2.5;
    let v0_k: f32 = t1;
    let t2: f32 = hf_mem[0u];
    let t3: f32 = v0_k * t2;
    let v1_gx: f32 = t3;
    let t4: f32 = hf_mem[1u];
    let t5: f32 = v0_k * t4;
    let v2_gy: f32 = t5;
    let t6: f32 = hf_mem[2u];
    let t7: f32 = v0_k * t6;
    let v3_gz: f32 = t7;
    let t8: f32 = cos(v1_gx);
    let t9: f32 = sin(v3_gz);
    let t10: f32 = t9 * t8;
    let t11: f32 = cos(v3_gz);
    let t12: f32 = sin(v2_gy);
    let t13: f32 = t12 * t11;
    let t14: f32 = cos(v2_gy);
    let t15: f32 = sin(v1_gx);
    let t16: f32 = t15 * t14;
    let t17: f32 = t16 + t13;
    let t18: f32 = t17 + t10;
    let v4_g: f32 = t18;
    let t19: f32 = abs(v4_g);
    let t20: f32 = 0.6 - t19;
    let v5_sheet: f32 = t20;
    let t21: f32 = hf_sphere(0u, 3u, 5u, 3u, 3.0);
    let t22: f32 = t21 / 6.0;
    let t23: f32 = hf_inter(v5_sheet, t22);
    return t23;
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
// object gyroid
fn hfi_obj0() -> vec2<f32> {
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_mul(vec2<f32>(2.0, 2.0), vec2<f32>(3.1415925, 3.1415927));
    let t1: vec2<f32> = hfi_div(t0, vec2<f32>(2.5, 2.5));
    let v0_k: vec2<f32> = t1;
    let t2: vec2<f32> = hfi_mem[0u];
    let t3: vec2<f32> = hfi_mul(v0_k, t2);
    let v1_gx: vec2<f32> = t3;
    let t4: vec2<f32> = hfi_mem[1u];
    let t5: vec2<f32> = hfi_mul(v0_k, t4);
    let v2_gy: vec2<f32> = t5;
    let t6: vec2<f32> = hfi_mem[2u];
    let t7: vec2<f32> = hfi_mul(v0_k, t6);
    let v3_gz: vec2<f32> = t7;
    let t8: vec2<f32> = hfi_cos(v1_gx);
    let t9: vec2<f32> = hfi_sin(v3_gz);
    let t10: vec2<f32> = hfi_mul(t9, t8);
    let t11: vec2<f32> = hfi_cos(v3_gz);
    let t12: vec2<f32> = hfi_sin(v2_gy);
    let t13: vec2<f32> = hfi_mul(t12, t11);
    let t14: vec2<f32> = hfi_cos(v2_gy);
    let t15: vec2<f32> = hfi_sin(v1_gx);
    let t16: vec2<f32> = hfi_mul(t15, t14);
    let t17: vec2<f32> = hfi_add(t16, t13);
    let t18: vec2<f32> = hfi_add(t17, t10);
    let v4_g: vec2<f32> = t18;
    let t19: vec2<f32> = hfi_abs(v4_g);
    let t20: vec2<f32> = hfi_sub(vec2<f32>(0.59999996, 0.6), t19);
    let v5_sheet: vec2<f32> = t20;
    let t21: vec2<f32> = hfi_sphere(0u, 3u, 5u, 3u, vec2<f32>(3.0, 3.0));
    let t22: vec2<f32> = hfi_div(t21, vec2<f32>(6.0, 6.0));
    let t23: vec2<f32> = hfi_inter(v5_sheet, t22);
    return t23;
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
// object gyroid
fn hfd_obj0() -> vec4<f32> {
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_mul(hfd_lit(2.0, 2.0), hfd_lit(3.1415925, 3.1415927));
    let t1: vec4<f32> = hfd_div(t0, hfd_lit(2.5, 2.5));
    let v0_k: vec4<f32> = t1;
    let t2: vec4<f32> = hfd_mem[0u];
    let t3: vec4<f32> = hfd_mul(v0_k, t2);
    let v1_gx: vec4<f32> = t3;
    let t4: vec4<f32> = hfd_mem[1u];
    let t5: vec4<f32> = hfd_mul(v0_k, t4);
    let v2_gy: vec4<f32> = t5;
    let t6: vec4<f32> = hfd_mem[2u];
    let t7: vec4<f32> = hfd_mul(v0_k, t6);
    let v3_gz: vec4<f32> = t7;
    let t8: vec4<f32> = hfd_cos(v1_gx);
    let t9: vec4<f32> = hfd_sin(v3_gz);
    let t10: vec4<f32> = hfd_mul(t9, t8);
    let t11: vec4<f32> = hfd_cos(v3_gz);
    let t12: vec4<f32> = hfd_sin(v2_gy);
    let t13: vec4<f32> = hfd_mul(t12, t11);
    let t14: vec4<f32> = hfd_cos(v2_gy);
    let t15: vec4<f32> = hfd_sin(v1_gx);
    let t16: vec4<f32> = hfd_mul(t15, t14);
    let t17: vec4<f32> = hfd_add(t16, t13);
    let t18: vec4<f32> = hfd_add(t17, t10);
    let v4_g: vec4<f32> = t18;
    let t19: vec4<f32> = hfd_abs(v4_g);
    let t20: vec4<f32> = hfd_sub(hfd_lit(0.59999996, 0.6), t19);
    let v5_sheet: vec4<f32> = t20;
    let t21: vec4<f32> = hfd_sphere(0u, 3u, 5u, 3u, hfd_lit(3.0, 3.0));
    let t22: vec4<f32> = hfd_div(t21, hfd_lit(6.0, 6.0));
    let t23: vec4<f32> = hfd_inter(v5_sheet, t22);
    return t23;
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

