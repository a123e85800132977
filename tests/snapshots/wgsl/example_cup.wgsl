const HF_MEM_SIZE: u32 = 14u;
// (shaders/prelude.wgsl)
// hfEllipsoid (printed from src/library)
fn hf_ellipsoid(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32, p3: f32, p4: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = abs(p2);
    let v6 = v5 < 1e-6;
    let v7 = abs(p3);
    let v8 = v7 < 1e-6;
    let v9 = v6 || v8;
    let v10 = abs(p4);
    let v11 = v10 < 1e-6;
    let v12 = v9 || v11;
    let v13 = !v12;
    let v14 = v1 && v13;
    let v15 = hf_at(p1, p1_len, 0u);
    let v16 = hf_at(p1, p1_len, 1u);
    let v17 = hf_at(p1, p1_len, 2u);
    let v18 = v2 - v15;
    let v19 = v3 - v16;
    let v20 = v4 - v17;
    let v21 = v18 / p2;
    let v22 = v19 / p3;
    let v23 = v20 / p4;
    let v24 = v21 * v21;
    let v25 = 1.0 - v24;
    let v26 = v22 * v22;
    let v27 = v25 - v26;
    let v28 = v23 * v23;
    let v29 = v27 - v28;
    let v30 = select((-1111111100000.0), v29, v14);
    return v30;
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
// hfConeZ (printed from src/library)
fn hf_cone_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32) -> f32 {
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
    let v11 = v8 / p2;
    let v12 = v9 / p2;
    let v13 = v10 * v10;
    let v14 = v11 * v11;
    let v15 = v13 - v14;
    let v16 = v12 * v12;
    let v17 = v15 - v16;
    let v18 = select((-1111111100000.0), v17, v1);
    return v18;
}
// object cup
fn hf_obj0() -> f32 {
    for (var i = 5u; i < 14u; i++) { hf_mem[i] = hf_nan(); }
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 3.0;
    hf_mem[8u] = 0.0;
    hf_mem[9u] = 0.0;
    hf_mem[10u] = 0.0;
    hf_mem[11u] = 0.0;
    hf_mem[12u] = 0.0;
    hf_mem[13u] = 8.0;
    let t0: f32 = hf_ellipsoid(0u, 3u, 5u, 3u, 3.0, 3.0, 2.6);
    let v0_outer: f32 = t0;
    let t1: f32 = hf_ellipsoid(0u, 3u, 5u, 3u, 2.82, 2.82, 2.42);
    let v1_inner: f32 = t1;
    let t2: f32 = hf_mem[2u];
    let t3: f32 = 3.25 - t2;
    let v2_lip: f32 = t3;
    let t4: f32 = hf_inter(v0_outer, v2_lip);
    let t5: f32 = hf_diff(t4, v1_inner);
    let v3_bowl: f32 = t5;
    let t6: f32 = hf_mem[2u];
    let t7: f32 = t6 - 3.05;
    let t8: f32 = hf_cylinder_z(0u, 3u, 8u, 3u, 2.84);
    let t9: f32 = hf_cylinder_z(0u, 3u, 8u, 3u, 3.04);
    let t10: f32 = hf_diff(t9, t8);
    let t11: f32 = hf_inter(t10, t7);
    let t12: f32 = hf_inter(t11, v2_lip);
    let v4_band: f32 = t12;
    let t13: f32 = hf_mem[2u];
    let t14: f32 = 0.85 - t13;
    let t15: f32 = hf_mem[2u];
    let t16: f32 = hf_cylinder_z(0u, 3u, 8u, 3u, 1.25);
    let t17: f32 = hf_cone_z(0u, 3u, 11u, 3u, 0.2);
    let t18: f32 = hf_diff(t17, t16);
    let t19: f32 = hf_inter(t18, t15);
    let t20: f32 = hf_inter(t19, t14);
    let v5_foot: f32 = t20;
    let t21: f32 = hf_union(v3_bowl, v4_band);
    let t22: f32 = hf_union(t21, v5_foot);
    let t23: f32 = hf_diff(t22, v1_inner);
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

