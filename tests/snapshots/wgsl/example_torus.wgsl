const HF_MEM_SIZE: u32 = 8u;
// (shaders/prelude.wgsl)
// hfTorusZ (printed from src/library)
fn hf_torus_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32, p3: f32) -> f32 {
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
    let v11 = p3 * p3;
    let v12 = v8 * v8;
    let v13 = v11 - v12;
    let v14 = v9 * v9;
    let v15 = v13 - v14;
    let v16 = v10 * v10;
    let v17 = v15 - v16;
    let v18 = p2 * p2;
    let v19 = v17 - v18;
    let v20 = 2.0 * p2;
    let v21 = v12 + v14;
    let v22 = hf_sqrt(v21);
    let v23 = v20 * v22;
    let v24 = v19 + v23;
    let v25 = select((-1111111100000.0), v24, v1);
    return v25;
}
// object torus
fn hf_obj0() -> f32 {
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = hf_torus_z(0u, 3u, 5u, 3u, 2.5, 1.0);
    return t0;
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
// hfTorusZ (printed from src/library)
fn hfi_torus_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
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
    let v11 = hfi_sqr(p3);
    let v12 = hfi_sqr(v8);
    let v13 = hfi_sub(v11, v12);
    let v14 = hfi_sqr(v9);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_sqr(v10);
    let v17 = hfi_sub(v15, v16);
    let v18 = hfi_sqr(p2);
    let v19 = hfi_sub(v17, v18);
    let v20 = hfi_mul(vec2<f32>(2.0, 2.0), p2);
    let v21 = hfi_add(v12, v14);
    let v22 = hfi_sqrt(v21);
    let v23 = hfi_mul(v20, v22);
    let v24 = hfi_add(v19, v23);
    let v25 = hfi_sub(v11, v16);
    let v26 = hfi_sub(v22, p2);
    let v27 = hfi_sqr(v26);
    let v28 = hfi_sub(v25, v27);
    let v29 = hfi_within(v24, v28, v28);
    let v30 = hfi_select(v1, v29, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v30;
}
// object torus
fn hfi_obj0() -> vec2<f32> {
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_torus_z(0u, 3u, 5u, 3u, vec2<f32>(2.5, 2.5), vec2<f32>(1.0, 1.0));
    return t0;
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
// hfTorusZ (printed from src/library)
fn hfd_torus_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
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
    let v11 = hfd_sqr(p3);
    let v12 = hfd_sqr(v8);
    let v13 = hfd_sub(v11, v12);
    let v14 = hfd_sqr(v9);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_sqr(v10);
    let v17 = hfd_sub(v15, v16);
    let v18 = hfd_sqr(p2);
    let v19 = hfd_sub(v17, v18);
    let v20 = hfd_mul(hfd_lit(2.0, 2.0), p2);
    let v21 = hfd_add(v12, v14);
    let v22 = hfd_sqrt(v21);
    let v23 = hfd_mul(v20, v22);
    let v24 = hfd_add(v19, v23);
    let v25 = hfd_sub(v11, v16);
    let v26 = hfd_sub(v22, p2);
    let v27 = hfd_sqr(v26);
    let v28 = hfd_sub(v25, v27);
    let v29 = hfd_within(v24, v28, v28);
    let v30 = hfd_select(v1, v29, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v30;
}
// object torus
fn hfd_obj0() -> vec4<f32> {
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_torus_z(0u, 3u, 5u, 3u, hfd_lit(2.5, 2.5), hfd_lit(1.0, 1.0));
    return t0;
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

