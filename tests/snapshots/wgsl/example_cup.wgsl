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
fn hf_attributes() -> vec4<f32> {
    return vec4<f32>(hf_at(4u, 1u, 0u), hf_at(4u, 1u, 1u), hf_at(4u, 1u, 2u), 1.0);
}
fn hf_cull(o: vec3<f32>, d: vec3<f32>, t0: f32, t1: f32, margin: f32) -> bool {
    return true;
}
// (shaders/interval.wgsl)
// hfEllipsoid (printed from src/library)
fn hfi_ellipsoid(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_abs(p2);
    let v6 = hfi_lt(v5, vec2<f32>(1e-6, 1.0000001e-6));
    let v7 = hfi_abs(p3);
    let v8 = hfi_lt(v7, vec2<f32>(1e-6, 1.0000001e-6));
    let v9 = hfi_or(v6, v8);
    let v10 = hfi_abs(p4);
    let v11 = hfi_lt(v10, vec2<f32>(1e-6, 1.0000001e-6));
    let v12 = hfi_or(v9, v11);
    let v13 = hfi_not(v12);
    let v14 = hfi_and(v1, v13);
    let v15 = hfi_at(p1, p1_len, 0u);
    let v16 = hfi_at(p1, p1_len, 1u);
    let v17 = hfi_at(p1, p1_len, 2u);
    let v18 = hfi_sub(v2, v15);
    let v19 = hfi_sub(v3, v16);
    let v20 = hfi_sub(v4, v17);
    let v21 = hfi_div(v18, p2);
    let v22 = hfi_div(v19, p3);
    let v23 = hfi_div(v20, p4);
    let v24 = hfi_sqr(v21);
    let v25 = hfi_sub(vec2<f32>(1.0, 1.0), v24);
    let v26 = hfi_sqr(v22);
    let v27 = hfi_sub(v25, v26);
    let v28 = hfi_sqr(v23);
    let v29 = hfi_sub(v27, v28);
    let v30 = hfi_select(v14, v29, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v30;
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
// hfConeZ (printed from src/library)
fn hfi_cone_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>) -> vec2<f32> {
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
    let v11 = hfi_div(v8, p2);
    let v12 = hfi_div(v9, p2);
    let v13 = hfi_sqr(v10);
    let v14 = hfi_sqr(v11);
    let v15 = hfi_sub(v13, v14);
    let v16 = hfi_sqr(v12);
    let v17 = hfi_sub(v15, v16);
    let v18 = hfi_select(v1, v17, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v18;
}
// object cup
fn hfi_obj0() -> vec2<f32> {
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(3.0, 3.0);
    hfi_mem[8u] = vec2<f32>(0.0, 0.0);
    hfi_mem[9u] = vec2<f32>(0.0, 0.0);
    hfi_mem[10u] = vec2<f32>(0.0, 0.0);
    hfi_mem[11u] = vec2<f32>(0.0, 0.0);
    hfi_mem[12u] = vec2<f32>(0.0, 0.0);
    hfi_mem[13u] = vec2<f32>(8.0, 8.0);
    let t0: vec2<f32> = hfi_ellipsoid(0u, 3u, 5u, 3u, vec2<f32>(3.0, 3.0), vec2<f32>(3.0, 3.0), vec2<f32>(2.6, 2.6000001));
    let v0_outer: vec2<f32> = t0;
    let t1: vec2<f32> = hfi_ellipsoid(0u, 3u, 5u, 3u, vec2<f32>(2.82, 2.8200002), vec2<f32>(2.82, 2.8200002), vec2<f32>(2.4199998, 2.42));
    let v1_inner: vec2<f32> = t1;
    let t2: vec2<f32> = hfi_mem[2u];
    let t3: vec2<f32> = hfi_sub(vec2<f32>(3.25, 3.25), t2);
    let v2_lip: vec2<f32> = t3;
    let t4: vec2<f32> = hfi_inter(v0_outer, v2_lip);
    let t5: vec2<f32> = hfi_diff(t4, v1_inner);
    let v3_bowl: vec2<f32> = t5;
    let t6: vec2<f32> = hfi_mem[2u];
    let t7: vec2<f32> = hfi_sub(t6, vec2<f32>(3.05, 3.0500002));
    let t8: vec2<f32> = hfi_cylinder_z(0u, 3u, 8u, 3u, vec2<f32>(2.84, 2.8400002));
    let t9: vec2<f32> = hfi_cylinder_z(0u, 3u, 8u, 3u, vec2<f32>(3.04, 3.0400002));
    let t10: vec2<f32> = hfi_diff(t9, t8);
    let t11: vec2<f32> = hfi_inter(t10, t7);
    let t12: vec2<f32> = hfi_inter(t11, v2_lip);
    let v4_band: vec2<f32> = t12;
    let t13: vec2<f32> = hfi_mem[2u];
    let t14: vec2<f32> = hfi_sub(vec2<f32>(0.84999996, 0.85), t13);
    let t15: vec2<f32> = hfi_mem[2u];
    let t16: vec2<f32> = hfi_cylinder_z(0u, 3u, 8u, 3u, vec2<f32>(1.25, 1.25));
    let t17: vec2<f32> = hfi_cone_z(0u, 3u, 11u, 3u, vec2<f32>(0.19999999, 0.2));
    let t18: vec2<f32> = hfi_diff(t17, t16);
    let t19: vec2<f32> = hfi_inter(t18, t15);
    let t20: vec2<f32> = hfi_inter(t19, t14);
    let v5_foot: vec2<f32> = t20;
    let t21: vec2<f32> = hfi_union(v3_bowl, v4_band);
    let t22: vec2<f32> = hfi_union(t21, v5_foot);
    let t23: vec2<f32> = hfi_diff(t22, v1_inner);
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
// hfEllipsoid (printed from src/library)
fn hfd_ellipsoid(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_abs(p2);
    let v6 = hfd_lt(v5, hfd_lit(1e-6, 1.0000001e-6));
    let v7 = hfd_abs(p3);
    let v8 = hfd_lt(v7, hfd_lit(1e-6, 1.0000001e-6));
    let v9 = hfd_or(v6, v8);
    let v10 = hfd_abs(p4);
    let v11 = hfd_lt(v10, hfd_lit(1e-6, 1.0000001e-6));
    let v12 = hfd_or(v9, v11);
    let v13 = hfd_not(v12);
    let v14 = hfd_and(v1, v13);
    let v15 = hfd_at(p1, p1_len, 0u);
    let v16 = hfd_at(p1, p1_len, 1u);
    let v17 = hfd_at(p1, p1_len, 2u);
    let v18 = hfd_sub(v2, v15);
    let v19 = hfd_sub(v3, v16);
    let v20 = hfd_sub(v4, v17);
    let v21 = hfd_div(v18, p2);
    let v22 = hfd_div(v19, p3);
    let v23 = hfd_div(v20, p4);
    let v24 = hfd_sqr(v21);
    let v25 = hfd_sub(hfd_lit(1.0, 1.0), v24);
    let v26 = hfd_sqr(v22);
    let v27 = hfd_sub(v25, v26);
    let v28 = hfd_sqr(v23);
    let v29 = hfd_sub(v27, v28);
    let v30 = hfd_select(v14, v29, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v30;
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
// hfConeZ (printed from src/library)
fn hfd_cone_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>) -> vec4<f32> {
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
    let v11 = hfd_div(v8, p2);
    let v12 = hfd_div(v9, p2);
    let v13 = hfd_sqr(v10);
    let v14 = hfd_sqr(v11);
    let v15 = hfd_sub(v13, v14);
    let v16 = hfd_sqr(v12);
    let v17 = hfd_sub(v15, v16);
    let v18 = hfd_select(v1, v17, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v18;
}
// object cup
fn hfd_obj0() -> vec4<f32> {
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(3.0, 3.0);
    hfd_mem[8u] = hfd_lit(0.0, 0.0);
    hfd_mem[9u] = hfd_lit(0.0, 0.0);
    hfd_mem[10u] = hfd_lit(0.0, 0.0);
    hfd_mem[11u] = hfd_lit(0.0, 0.0);
    hfd_mem[12u] = hfd_lit(0.0, 0.0);
    hfd_mem[13u] = hfd_lit(8.0, 8.0);
    let t0: vec4<f32> = hfd_ellipsoid(0u, 3u, 5u, 3u, hfd_lit(3.0, 3.0), hfd_lit(3.0, 3.0), hfd_lit(2.6, 2.6000001));
    let v0_outer: vec4<f32> = t0;
    let t1: vec4<f32> = hfd_ellipsoid(0u, 3u, 5u, 3u, hfd_lit(2.82, 2.8200002), hfd_lit(2.82, 2.8200002), hfd_lit(2.4199998, 2.42));
    let v1_inner: vec4<f32> = t1;
    let t2: vec4<f32> = hfd_mem[2u];
    let t3: vec4<f32> = hfd_sub(hfd_lit(3.25, 3.25), t2);
    let v2_lip: vec4<f32> = t3;
    let t4: vec4<f32> = hfd_inter(v0_outer, v2_lip);
    let t5: vec4<f32> = hfd_diff(t4, v1_inner);
    let v3_bowl: vec4<f32> = t5;
    let t6: vec4<f32> = hfd_mem[2u];
    let t7: vec4<f32> = hfd_sub(t6, hfd_lit(3.05, 3.0500002));
    let t8: vec4<f32> = hfd_cylinder_z(0u, 3u, 8u, 3u, hfd_lit(2.84, 2.8400002));
    let t9: vec4<f32> = hfd_cylinder_z(0u, 3u, 8u, 3u, hfd_lit(3.04, 3.0400002));
    let t10: vec4<f32> = hfd_diff(t9, t8);
    let t11: vec4<f32> = hfd_inter(t10, t7);
    let t12: vec4<f32> = hfd_inter(t11, v2_lip);
    let v4_band: vec4<f32> = t12;
    let t13: vec4<f32> = hfd_mem[2u];
    let t14: vec4<f32> = hfd_sub(hfd_lit(0.84999996, 0.85), t13);
    let t15: vec4<f32> = hfd_mem[2u];
    let t16: vec4<f32> = hfd_cylinder_z(0u, 3u, 8u, 3u, hfd_lit(1.25, 1.25));
    let t17: vec4<f32> = hfd_cone_z(0u, 3u, 11u, 3u, hfd_lit(0.19999999, 0.2));
    let t18: vec4<f32> = hfd_diff(t17, t16);
    let t19: vec4<f32> = hfd_inter(t18, t15);
    let t20: vec4<f32> = hfd_inter(t19, t14);
    let v5_foot: vec4<f32> = t20;
    let t21: vec4<f32> = hfd_union(v3_bowl, v4_band);
    let t22: vec4<f32> = hfd_union(t21, v5_foot);
    let t23: vec4<f32> = hfd_diff(t22, v1_inner);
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

