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
    for (var i = 5u; i < 8u; i++) { hf_mem[i] = hf_nan(); }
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

