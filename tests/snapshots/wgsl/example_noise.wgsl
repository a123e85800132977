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
// hfNoiseG (printed from src/library)
fn hf_noise_g(p0: u32, p0_len: u32, p1: f32, p2: f32, p3: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = p2 * v2;
    let v6 = p2 * v3;
    let v7 = p2 * v4;
    let v8 = sin(v5);
    let v9 = sin(v6);
    let v10 = sin(v7);
    let v11 = p1 / 1.17;
    let v12 = p1 * v8;
    let v13 = v5 / 1.35;
    let v14 = p3 * v10;
    let v15 = v13 + v14;
    let v16 = sin(v15);
    let v17 = v11 * v16;
    let v18 = v12 + v17;
    let v19 = p1 * v9;
    let v20 = v6 / 1.35;
    let v21 = p3 * v8;
    let v22 = v20 + v21;
    let v23 = sin(v22);
    let v24 = v11 * v23;
    let v25 = v19 + v24;
    let v26 = p1 * v10;
    let v27 = v7 / 1.35;
    let v28 = p3 * v9;
    let v29 = v27 + v28;
    let v30 = sin(v29);
    let v31 = v11 * v30;
    let v32 = v26 + v31;
    let v33 = v18 * v25;
    let v34 = v33 * v32;
    let v35 = select((-1111111100000.0), v34, v1);
    return v35;
}
// object noise
fn hf_obj0() -> f32 {
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = hf_sphere(0u, 3u, 5u, 3u, 2.0);
    let v0_ball: f32 = t0;
    let t1: f32 = hf_noise_g(0u, 3u, 0.6, 2.2, 0.8);
    let v1_bumps: f32 = t1;
    let t2: f32 = hf_noise_g(0u, 3u, 0.25, 6.0, 1.3);
    let v2_grain: f32 = t2;
    let t3: f32 = v0_ball + v1_bumps;
    let t4: f32 = t3 + v2_grain;
    return t4;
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
// hfNoiseG (printed from src/library)
fn hfi_noise_g(p0: u32, p0_len: u32, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_mul(p2, v2);
    let v6 = hfi_mul(p2, v3);
    let v7 = hfi_mul(p2, v4);
    let v8 = hfi_sin(v5);
    let v9 = hfi_sin(v6);
    let v10 = hfi_sin(v7);
    let v11 = hfi_div(p1, vec2<f32>(1.17, 1.1700001));
    let v12 = hfi_mul(p1, v8);
    let v13 = hfi_div(v5, vec2<f32>(1.3499999, 1.35));
    let v14 = hfi_mul(p3, v10);
    let v15 = hfi_add(v13, v14);
    let v16 = hfi_sin(v15);
    let v17 = hfi_mul(v11, v16);
    let v18 = hfi_add(v12, v17);
    let v19 = hfi_mul(p1, v9);
    let v20 = hfi_div(v6, vec2<f32>(1.3499999, 1.35));
    let v21 = hfi_mul(p3, v8);
    let v22 = hfi_add(v20, v21);
    let v23 = hfi_sin(v22);
    let v24 = hfi_mul(v11, v23);
    let v25 = hfi_add(v19, v24);
    let v26 = hfi_mul(p1, v10);
    let v27 = hfi_div(v7, vec2<f32>(1.3499999, 1.35));
    let v28 = hfi_mul(p3, v9);
    let v29 = hfi_add(v27, v28);
    let v30 = hfi_sin(v29);
    let v31 = hfi_mul(v11, v30);
    let v32 = hfi_add(v26, v31);
    let v33 = hfi_mul(v18, v25);
    let v34 = hfi_mul(v33, v32);
    let v35 = hfi_select(v1, v34, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v35;
}
// object noise
fn hfi_obj0() -> vec2<f32> {
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_sphere(0u, 3u, 5u, 3u, vec2<f32>(2.0, 2.0));
    let v0_ball: vec2<f32> = t0;
    let t1: vec2<f32> = hfi_noise_g(0u, 3u, vec2<f32>(0.59999996, 0.6), vec2<f32>(2.1999998, 2.2), vec2<f32>(0.79999995, 0.8));
    let v1_bumps: vec2<f32> = t1;
    let t2: vec2<f32> = hfi_noise_g(0u, 3u, vec2<f32>(0.25, 0.25), vec2<f32>(6.0, 6.0), vec2<f32>(1.3, 1.3000001));
    let v2_grain: vec2<f32> = t2;
    let t3: vec2<f32> = hfi_add(v0_ball, v1_bumps);
    let t4: vec2<f32> = hfi_add(t3, v2_grain);
    return t4;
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
// hfNoiseG (printed from src/library)
fn hfd_noise_g(p0: u32, p0_len: u32, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_mul(p2, v2);
    let v6 = hfd_mul(p2, v3);
    let v7 = hfd_mul(p2, v4);
    let v8 = hfd_sin(v5);
    let v9 = hfd_sin(v6);
    let v10 = hfd_sin(v7);
    let v11 = hfd_div(p1, hfd_lit(1.17, 1.1700001));
    let v12 = hfd_mul(p1, v8);
    let v13 = hfd_div(v5, hfd_lit(1.3499999, 1.35));
    let v14 = hfd_mul(p3, v10);
    let v15 = hfd_add(v13, v14);
    let v16 = hfd_sin(v15);
    let v17 = hfd_mul(v11, v16);
    let v18 = hfd_add(v12, v17);
    let v19 = hfd_mul(p1, v9);
    let v20 = hfd_div(v6, hfd_lit(1.3499999, 1.35));
    let v21 = hfd_mul(p3, v8);
    let v22 = hfd_add(v20, v21);
    let v23 = hfd_sin(v22);
    let v24 = hfd_mul(v11, v23);
    let v25 = hfd_add(v19, v24);
    let v26 = hfd_mul(p1, v10);
    let v27 = hfd_div(v7, hfd_lit(1.3499999, 1.35));
    let v28 = hfd_mul(p3, v9);
    let v29 = hfd_add(v27, v28);
    let v30 = hfd_sin(v29);
    let v31 = hfd_mul(v11, v30);
    let v32 = hfd_add(v26, v31);
    let v33 = hfd_mul(v18, v25);
    let v34 = hfd_mul(v33, v32);
    let v35 = hfd_select(v1, v34, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v35;
}
// object noise
fn hfd_obj0() -> vec4<f32> {
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_sphere(0u, 3u, 5u, 3u, hfd_lit(2.0, 2.0));
    let v0_ball: vec4<f32> = t0;
    let t1: vec4<f32> = hfd_noise_g(0u, 3u, hfd_lit(0.59999996, 0.6), hfd_lit(2.1999998, 2.2), hfd_lit(0.79999995, 0.8));
    let v1_bumps: vec4<f32> = t1;
    let t2: vec4<f32> = hfd_noise_g(0u, 3u, hfd_lit(0.25, 0.25), hfd_lit(6.0, 6.0), hfd_lit(1.3, 1.3000001));
    let v2_grain: vec4<f32> = t2;
    let t3: vec4<f32> = hfd_add(v0_ball, v1_bumps);
    let t4: vec4<f32> = hfd_add(t3, v2_grain);
    return t4;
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

