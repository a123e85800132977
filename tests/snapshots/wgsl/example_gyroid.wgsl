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
    for (var i = 5u; i < 8u; i++) { hf_mem[i] = hf_nan(); }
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

