const HF_MEM_SIZE: u32 = 41u;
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
// hfTorusX (printed from src/library)
fn hf_torus_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32, p3: f32) -> f32 {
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
    let v21 = v16 + v14;
    let v22 = hf_sqrt(v21);
    let v23 = v20 * v22;
    let v24 = v19 + v23;
    let v25 = select((-1111111100000.0), v24, v1);
    return v25;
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
// hfBlock (printed from src/library)
fn hf_block(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32, p3: f32, p4: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    let v5 = p2 < 0.0;
    let v6 = p3 < 0.0;
    let v7 = v5 || v6;
    let v8 = p4 < 0.0;
    let v9 = v7 || v8;
    let v10 = !v9;
    let v11 = v1 && v10;
    let v12 = hf_at(p1, p1_len, 0u);
    let v13 = hf_at(p1, p1_len, 1u);
    let v14 = hf_at(p1, p1_len, 2u);
    let v15 = v2 - v12;
    let v16 = v12 + p2;
    let v17 = v16 - v2;
    let v18 = v15 * v17;
    let v19 = v3 - v13;
    let v20 = v13 + p3;
    let v21 = v20 - v3;
    let v22 = v19 * v21;
    let v23 = v4 - v14;
    let v24 = v14 + p4;
    let v25 = v24 - v4;
    let v26 = v23 * v25;
    let v27 = hf_lib_r_int(v18, v22);
    let v28 = hf_lib_r_int(v27, v26);
    let v29 = select((-1111111100000.0), v28, v11);
    return v29;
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
// hfShift3D (printed from src/library)
fn hf_shift3d(p0: u32, p0_len: u32, p1: f32, p2: f32, p3: f32) -> f32 {
    let v1 = hf_at(p0, p0_len, 0u);
    let v2 = hf_at(p0, p0_len, 1u);
    let v3 = hf_at(p0, p0_len, 2u);
    let v4 = v1 - p1;
    let v5 = v2 - p2;
    let v6 = v3 - p3;
    hf_set(p0, p0_len, 0u, v4);
    hf_set(p0, p0_len, 1u, v5);
    hf_set(p0, p0_len, 2u, v6);
    return 1.0;
}
// hfRotate3DY (printed from src/library)
fn hf_rotate3d_y(p0: u32, p0_len: u32, p1: f32) -> f32 {
    let v1 = hf_at(p0, p0_len, 0u);
    let v2 = hf_at(p0, p0_len, 1u);
    let v3 = hf_at(p0, p0_len, 2u);
    let v4 = cos(p1);
    let v5 = sin(p1);
    let v6 = v3 * v4;
    let v7 = v1 * v5;
    let v8 = v6 + v7;
    let v9 = -v3;
    let v10 = v9 * v5;
    let v11 = v1 * v4;
    let v12 = v10 + v11;
    hf_set(p0, p0_len, 0u, v12);
    hf_set(p0, p0_len, 1u, v2);
    hf_set(p0, p0_len, 2u, v8);
    return 1.0;
}
// object sandbox
fn hf_obj0() -> f32 {
    for (var i = 11u; i < 41u; i++) { hf_mem[i] = hf_nan(); }
    var v5_sand: f32 = hf_nan();
    var v7_bucket: f32 = hf_nan();
    var v9_q: f32 = hf_nan();
    hf_mem[5u] = (-4.0);
    hf_mem[6u] = (-3.0);
    hf_mem[7u] = 0.0;
    hf_mem[8u] = (-3.7);
    hf_mem[9u] = (-2.7);
    hf_mem[10u] = 0.3;
    let t0: f32 = hf_block(0u, 3u, 8u, 3u, 7.4, 5.4, 2.0);
    let t1: f32 = hf_block(0u, 3u, 5u, 3u, 8.0, 6.0, 1.4);
    let t2: f32 = hf_diff(t1, t0);
    let v0_box: f32 = t2;
    hf_mem[11u] = (-4.2);
    hf_mem[12u] = (-3.2);
    hf_mem[13u] = 1.4;
    let t3: f32 = hf_block(0u, 3u, 8u, 3u, 7.4, 5.4, 2.0);
    let t4: f32 = hf_block(0u, 3u, 11u, 3u, 8.4, 6.4, 0.15);
    let t5: f32 = hf_diff(t4, t3);
    let v1_seat: f32 = t5;
    let t6: f32 = hf_union(v0_box, v1_seat);
    let v2_tray: f32 = t6;
    hf_mem[14u] = 1.2;
    hf_mem[15u] = 0.4;
    hf_mem[16u] = 0.7;
    let t7: f32 = hf_mem[2u];
    let t8: f32 = 0.7 - t7;
    let v3_layer: f32 = t8;
    let t9: f32 = hf_ellipsoid(0u, 3u, 14u, 3u, 2.0, 1.6, 1.3);
    let t10: f32 = 0.6 * t9;
    let v4_heap: f32 = t10;
    let t11: f32 = hf_blend_uni(v3_layer, v4_heap, 0.4, 0.5, 0.5);
    v5_sand = t11;
    hf_mem[17u] = (-3.75);
    hf_mem[18u] = (-2.75);
    hf_mem[19u] = 0.25;
    let t12: f32 = hf_block(0u, 3u, 17u, 3u, 7.5, 5.5, 3.0);
    let t13: f32 = hf_inter(v5_sand, t12);
    v5_sand = t13;
    hf_mem[20u] = (-2.3);
    hf_mem[21u] = (-1.4);
    hf_mem[22u] = 1.15;
    let t14: f32 = hf_sphere(0u, 3u, 20u, 3u, 0.6);
    let v6_ball: f32 = t14;
    hf_mem[23u] = (-2.0);
    hf_mem[24u] = 1.4;
    hf_mem[25u] = (-1.55);
    hf_mem[26u] = (-2.0);
    hf_mem[27u] = 1.4;
    hf_mem[28u] = (-1.19);
    let t15: f32 = hf_mem[2u];
    let t16: f32 = t15 - 0.8;
    let t17: f32 = hf_cone_z(0u, 3u, 26u, 3u, 0.2222);
    let t18: f32 = hf_inter(t17, t16);
    let t19: f32 = hf_mem[2u];
    let t20: f32 = t19 - 0.6;
    let t21: f32 = hf_mem[2u];
    let t22: f32 = 1.6 - t21;
    let t23: f32 = hf_cone_z(0u, 3u, 23u, 3u, 0.2222);
    let t24: f32 = hf_inter(t23, t22);
    let t25: f32 = hf_inter(t24, t20);
    let t26: f32 = hf_diff(t25, t18);
    v7_bucket = t26;
    hf_mem[29u] = (-2.0);
    hf_mem[30u] = 1.4;
    hf_mem[31u] = 1.6;
    let t27: f32 = hf_mem[2u];
    let t28: f32 = t27 - 1.6;
    let t29: f32 = hf_torus_x(0u, 3u, 29u, 3u, 0.7, 0.04);
    let t30: f32 = hf_inter(t29, t28);
    let v8_handle: f32 = t30;
    let t31: f32 = hf_union(v7_bucket, v8_handle);
    v7_bucket = t31;
    let t32: f32 = hf_mem[0u];
    hf_mem[32u] = t32;
    let t33: f32 = hf_mem[1u];
    hf_mem[33u] = t33;
    let t34: f32 = hf_mem[2u];
    hf_mem[34u] = t34;
    let t35: f32 = -0.5;
    let t36: f32 = hf_shift3d(32u, 3u, 2.3, t35, 1.45);
    v9_q = t36;
    let t37: f32 = hf_rotate3d_y(32u, 3u, 0.45);
    v9_q = t37;
    hf_mem[29u] = 0.0;
    hf_mem[30u] = 0.0;
    hf_mem[31u] = 0.0;
    let t38: f32 = hf_mem[34u];
    let t39: f32 = 1.7 - t38;
    let t40: f32 = hf_mem[34u];
    let t41: f32 = t40 - 0.45;
    let t42: f32 = hf_cylinder_z(32u, 3u, 29u, 3u, 0.07);
    let t43: f32 = hf_inter(t42, t41);
    let t44: f32 = hf_inter(t43, t39);
    let v10_shaft: f32 = t44;
    hf_mem[38u] = 0.0;
    hf_mem[39u] = 0.0;
    hf_mem[40u] = 1.7;
    let t45: f32 = hf_mem[32u];
    let t46: f32 = t45 + 0.25;
    let t47: f32 = hf_mem[32u];
    let t48: f32 = 0.25 - t47;
    let t49: f32 = hf_cylinder_x(32u, 3u, 38u, 3u, 0.07);
    let t50: f32 = hf_inter(t49, t48);
    let t51: f32 = hf_inter(t50, t46);
    let v11_grip: f32 = t51;
    hf_mem[35u] = (-0.28);
    hf_mem[36u] = (-0.03);
    hf_mem[37u] = 0.0;
    let t52: f32 = hf_block(32u, 3u, 35u, 3u, 0.56, 0.06, 0.5);
    let v12_blade: f32 = t52;
    let t53: f32 = hf_union(v10_shaft, v11_grip);
    let t54: f32 = hf_union(t53, v12_blade);
    let v13_spade: f32 = t54;
    let t55: f32 = hf_union(v2_tray, v5_sand);
    let t56: f32 = hf_union(t55, v6_ball);
    let t57: f32 = hf_union(t56, v7_bucket);
    let t58: f32 = hf_union(t57, v13_spade);
    return t58;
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
// hfTorusX (printed from src/library)
fn hfi_torus_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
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
    let v21 = hfi_add(v16, v14);
    let v22 = hfi_sqrt(v21);
    let v23 = hfi_mul(v20, v22);
    let v24 = hfi_add(v19, v23);
    let v25 = hfi_sub(v22, p2);
    let v26 = hfi_sqr(v25);
    let v27 = hfi_sub(v13, v26);
    let v28 = hfi_within(v24, v27, v27);
    let v29 = hfi_select(v1, v28, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v29;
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
// hfBlock (printed from src/library)
fn hfi_block(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>) -> vec2<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfi_at(p0, p0_len, 0u);
    let v3 = hfi_at(p0, p0_len, 1u);
    let v4 = hfi_at(p0, p0_len, 2u);
    let v5 = hfi_lt(p2, vec2<f32>(0.0, 0.0));
    let v6 = hfi_lt(p3, vec2<f32>(0.0, 0.0));
    let v7 = hfi_or(v5, v6);
    let v8 = hfi_lt(p4, vec2<f32>(0.0, 0.0));
    let v9 = hfi_or(v7, v8);
    let v10 = hfi_not(v9);
    let v11 = hfi_and(v1, v10);
    let v12 = hfi_at(p1, p1_len, 0u);
    let v13 = hfi_at(p1, p1_len, 1u);
    let v14 = hfi_at(p1, p1_len, 2u);
    let v15 = hfi_sub(v2, v12);
    let v16 = hfi_add(v12, p2);
    let v17 = hfi_sub(v16, v2);
    let v18 = hfi_mul(v15, v17);
    let v19 = hfi_sub(v3, v13);
    let v20 = hfi_add(v13, p3);
    let v21 = hfi_sub(v20, v3);
    let v22 = hfi_mul(v19, v21);
    let v23 = hfi_sub(v4, v14);
    let v24 = hfi_add(v14, p4);
    let v25 = hfi_sub(v24, v4);
    let v26 = hfi_mul(v23, v25);
    let v27 = hfi_inter(v18, v22);
    let v28 = hfi_inter(v27, v26);
    let v29 = hfi_select(v11, v28, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v29;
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
// hfShift3D (printed from src/library)
fn hfi_shift3d(p0: u32, p0_len: u32, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_at(p0, p0_len, 0u);
    let v2 = hfi_at(p0, p0_len, 1u);
    let v3 = hfi_at(p0, p0_len, 2u);
    let v4 = hfi_sub(v1, p1);
    let v5 = hfi_sub(v2, p2);
    let v6 = hfi_sub(v3, p3);
    hfi_set(p0, p0_len, 0u, v4);
    hfi_set(p0, p0_len, 1u, v5);
    hfi_set(p0, p0_len, 2u, v6);
    return vec2<f32>(1.0, 1.0);
}
// hfRotate3DY (printed from src/library)
fn hfi_rotate3d_y(p0: u32, p0_len: u32, p1: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_at(p0, p0_len, 0u);
    let v2 = hfi_at(p0, p0_len, 1u);
    let v3 = hfi_at(p0, p0_len, 2u);
    let v4 = hfi_cos(p1);
    let v5 = hfi_sin(p1);
    let v6 = hfi_mul(v3, v4);
    let v7 = hfi_mul(v1, v5);
    let v8 = hfi_add(v6, v7);
    let v9 = hfi_neg(v3);
    let v10 = hfi_mul(v9, v5);
    let v11 = hfi_mul(v1, v4);
    let v12 = hfi_add(v10, v11);
    hfi_set(p0, p0_len, 0u, v12);
    hfi_set(p0, p0_len, 1u, v2);
    hfi_set(p0, p0_len, 2u, v8);
    return vec2<f32>(1.0, 1.0);
}
// object sandbox
fn hfi_obj0() -> vec2<f32> {
    for (var i = 11u; i < 41u; i++) { hfi_mem[i] = hfi_nan(); }
    var v5_sand: vec2<f32> = hfi_nan();
    var v7_bucket: vec2<f32> = hfi_nan();
    var v9_q: vec2<f32> = hfi_nan();
    hfi_mem[5u] = vec2<f32>((-4.0), (-4.0));
    hfi_mem[6u] = vec2<f32>((-3.0), (-3.0));
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    hfi_mem[8u] = vec2<f32>((-3.7), (-3.6999998));
    hfi_mem[9u] = vec2<f32>((-2.7), (-2.6999998));
    hfi_mem[10u] = vec2<f32>(0.29999998, 0.3);
    let t0: vec2<f32> = hfi_block(0u, 3u, 8u, 3u, vec2<f32>(7.3999996, 7.4), vec2<f32>(5.3999996, 5.4), vec2<f32>(2.0, 2.0));
    let t1: vec2<f32> = hfi_block(0u, 3u, 5u, 3u, vec2<f32>(8.0, 8.0), vec2<f32>(6.0, 6.0), vec2<f32>(1.4, 1.4000001));
    let t2: vec2<f32> = hfi_diff(t1, t0);
    let v0_box: vec2<f32> = t2;
    hfi_mem[11u] = vec2<f32>((-4.2000003), (-4.2));
    hfi_mem[12u] = vec2<f32>((-3.2), (-3.1999998));
    hfi_mem[13u] = vec2<f32>(1.4, 1.4000001);
    let t3: vec2<f32> = hfi_block(0u, 3u, 8u, 3u, vec2<f32>(7.3999996, 7.4), vec2<f32>(5.3999996, 5.4), vec2<f32>(2.0, 2.0));
    let t4: vec2<f32> = hfi_block(0u, 3u, 11u, 3u, vec2<f32>(8.4, 8.400001), vec2<f32>(6.3999996, 6.4), vec2<f32>(0.14999999, 0.15));
    let t5: vec2<f32> = hfi_diff(t4, t3);
    let v1_seat: vec2<f32> = t5;
    let t6: vec2<f32> = hfi_union(v0_box, v1_seat);
    let v2_tray: vec2<f32> = t6;
    hfi_mem[14u] = vec2<f32>(1.1999999, 1.2);
    hfi_mem[15u] = vec2<f32>(0.39999998, 0.4);
    hfi_mem[16u] = vec2<f32>(0.7, 0.70000005);
    let t7: vec2<f32> = hfi_mem[2u];
    let t8: vec2<f32> = hfi_sub(vec2<f32>(0.7, 0.70000005), t7);
    let v3_layer: vec2<f32> = t8;
    let t9: vec2<f32> = hfi_ellipsoid(0u, 3u, 14u, 3u, vec2<f32>(2.0, 2.0), vec2<f32>(1.5999999, 1.6), vec2<f32>(1.3, 1.3000001));
    let t10: vec2<f32> = hfi_mul(vec2<f32>(0.59999996, 0.6), t9);
    let v4_heap: vec2<f32> = t10;
    let t11: vec2<f32> = hfi_blend_uni(v3_layer, v4_heap, vec2<f32>(0.39999998, 0.4), vec2<f32>(0.5, 0.5), vec2<f32>(0.5, 0.5));
    v5_sand = t11;
    hfi_mem[17u] = vec2<f32>((-3.75), (-3.75));
    hfi_mem[18u] = vec2<f32>((-2.75), (-2.75));
    hfi_mem[19u] = vec2<f32>(0.25, 0.25);
    let t12: vec2<f32> = hfi_block(0u, 3u, 17u, 3u, vec2<f32>(7.5, 7.5), vec2<f32>(5.5, 5.5), vec2<f32>(3.0, 3.0));
    let t13: vec2<f32> = hfi_inter(v5_sand, t12);
    v5_sand = t13;
    hfi_mem[20u] = vec2<f32>((-2.3000002), (-2.3));
    hfi_mem[21u] = vec2<f32>((-1.4000001), (-1.4));
    hfi_mem[22u] = vec2<f32>(1.15, 1.1500001);
    let t14: vec2<f32> = hfi_sphere(0u, 3u, 20u, 3u, vec2<f32>(0.59999996, 0.6));
    let v6_ball: vec2<f32> = t14;
    hfi_mem[23u] = vec2<f32>((-2.0), (-2.0));
    hfi_mem[24u] = vec2<f32>(1.4, 1.4000001);
    hfi_mem[25u] = vec2<f32>((-1.5500001), (-1.55));
    hfi_mem[26u] = vec2<f32>((-2.0), (-2.0));
    hfi_mem[27u] = vec2<f32>(1.4, 1.4000001);
    hfi_mem[28u] = vec2<f32>((-1.19), (-1.1899999));
    let t15: vec2<f32> = hfi_mem[2u];
    let t16: vec2<f32> = hfi_sub(t15, vec2<f32>(0.79999995, 0.8));
    let t17: vec2<f32> = hfi_cone_z(0u, 3u, 26u, 3u, vec2<f32>(0.22219999, 0.2222));
    let t18: vec2<f32> = hfi_inter(t17, t16);
    let t19: vec2<f32> = hfi_mem[2u];
    let t20: vec2<f32> = hfi_sub(t19, vec2<f32>(0.59999996, 0.6));
    let t21: vec2<f32> = hfi_mem[2u];
    let t22: vec2<f32> = hfi_sub(vec2<f32>(1.5999999, 1.6), t21);
    let t23: vec2<f32> = hfi_cone_z(0u, 3u, 23u, 3u, vec2<f32>(0.22219999, 0.2222));
    let t24: vec2<f32> = hfi_inter(t23, t22);
    let t25: vec2<f32> = hfi_inter(t24, t20);
    let t26: vec2<f32> = hfi_diff(t25, t18);
    v7_bucket = t26;
    hfi_mem[29u] = vec2<f32>((-2.0), (-2.0));
    hfi_mem[30u] = vec2<f32>(1.4, 1.4000001);
    hfi_mem[31u] = vec2<f32>(1.5999999, 1.6);
    let t27: vec2<f32> = hfi_mem[2u];
    let t28: vec2<f32> = hfi_sub(t27, vec2<f32>(1.5999999, 1.6));
    let t29: vec2<f32> = hfi_torus_x(0u, 3u, 29u, 3u, vec2<f32>(0.7, 0.70000005), vec2<f32>(0.04, 0.040000003));
    let t30: vec2<f32> = hfi_inter(t29, t28);
    let v8_handle: vec2<f32> = t30;
    let t31: vec2<f32> = hfi_union(v7_bucket, v8_handle);
    v7_bucket = t31;
    let t32: vec2<f32> = hfi_mem[0u];
    hfi_mem[32u] = t32;
    let t33: vec2<f32> = hfi_mem[1u];
    hfi_mem[33u] = t33;
    let t34: vec2<f32> = hfi_mem[2u];
    hfi_mem[34u] = t34;
    let t35: vec2<f32> = hfi_neg(vec2<f32>(0.5, 0.5));
    let t36: vec2<f32> = hfi_shift3d(32u, 3u, vec2<f32>(2.3, 2.3000002), t35, vec2<f32>(1.4499999, 1.45));
    v9_q = t36;
    let t37: vec2<f32> = hfi_rotate3d_y(32u, 3u, vec2<f32>(0.45, 0.45000002));
    v9_q = t37;
    hfi_mem[29u] = vec2<f32>(0.0, 0.0);
    hfi_mem[30u] = vec2<f32>(0.0, 0.0);
    hfi_mem[31u] = vec2<f32>(0.0, 0.0);
    let t38: vec2<f32> = hfi_mem[34u];
    let t39: vec2<f32> = hfi_sub(vec2<f32>(1.6999999, 1.7), t38);
    let t40: vec2<f32> = hfi_mem[34u];
    let t41: vec2<f32> = hfi_sub(t40, vec2<f32>(0.45, 0.45000002));
    let t42: vec2<f32> = hfi_cylinder_z(32u, 3u, 29u, 3u, vec2<f32>(0.06999999, 0.07));
    let t43: vec2<f32> = hfi_inter(t42, t41);
    let t44: vec2<f32> = hfi_inter(t43, t39);
    let v10_shaft: vec2<f32> = t44;
    hfi_mem[38u] = vec2<f32>(0.0, 0.0);
    hfi_mem[39u] = vec2<f32>(0.0, 0.0);
    hfi_mem[40u] = vec2<f32>(1.6999999, 1.7);
    let t45: vec2<f32> = hfi_mem[32u];
    let t46: vec2<f32> = hfi_add(t45, vec2<f32>(0.25, 0.25));
    let t47: vec2<f32> = hfi_mem[32u];
    let t48: vec2<f32> = hfi_sub(vec2<f32>(0.25, 0.25), t47);
    let t49: vec2<f32> = hfi_cylinder_x(32u, 3u, 38u, 3u, vec2<f32>(0.06999999, 0.07));
    let t50: vec2<f32> = hfi_inter(t49, t48);
    let t51: vec2<f32> = hfi_inter(t50, t46);
    let v11_grip: vec2<f32> = t51;
    hfi_mem[35u] = vec2<f32>((-0.28), (-0.27999997));
    hfi_mem[36u] = vec2<f32>((-0.030000001), (-0.03));
    hfi_mem[37u] = vec2<f32>(0.0, 0.0);
    let t52: vec2<f32> = hfi_block(32u, 3u, 35u, 3u, vec2<f32>(0.55999994, 0.56), vec2<f32>(0.06, 0.060000002), vec2<f32>(0.5, 0.5));
    let v12_blade: vec2<f32> = t52;
    let t53: vec2<f32> = hfi_union(v10_shaft, v11_grip);
    let t54: vec2<f32> = hfi_union(t53, v12_blade);
    let v13_spade: vec2<f32> = t54;
    let t55: vec2<f32> = hfi_union(v2_tray, v5_sand);
    let t56: vec2<f32> = hfi_union(t55, v6_ball);
    let t57: vec2<f32> = hfi_union(t56, v7_bucket);
    let t58: vec2<f32> = hfi_union(t57, v13_spade);
    return t58;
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
// hfTorusX (printed from src/library)
fn hfd_torus_x(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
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
    let v21 = hfd_add(v16, v14);
    let v22 = hfd_sqrt(v21);
    let v23 = hfd_mul(v20, v22);
    let v24 = hfd_add(v19, v23);
    let v25 = hfd_sub(v22, p2);
    let v26 = hfd_sqr(v25);
    let v27 = hfd_sub(v13, v26);
    let v28 = hfd_within(v24, v27, v27);
    let v29 = hfd_select(v1, v28, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v29;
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
// hfBlock (printed from src/library)
fn hfd_block(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>) -> vec4<f32> {
    let v1 = select(0u, 1u, p0_len == 3u);
    let v2 = hfd_at(p0, p0_len, 0u);
    let v3 = hfd_at(p0, p0_len, 1u);
    let v4 = hfd_at(p0, p0_len, 2u);
    let v5 = hfd_lt(p2, hfd_lit(0.0, 0.0));
    let v6 = hfd_lt(p3, hfd_lit(0.0, 0.0));
    let v7 = hfd_or(v5, v6);
    let v8 = hfd_lt(p4, hfd_lit(0.0, 0.0));
    let v9 = hfd_or(v7, v8);
    let v10 = hfd_not(v9);
    let v11 = hfd_and(v1, v10);
    let v12 = hfd_at(p1, p1_len, 0u);
    let v13 = hfd_at(p1, p1_len, 1u);
    let v14 = hfd_at(p1, p1_len, 2u);
    let v15 = hfd_sub(v2, v12);
    let v16 = hfd_add(v12, p2);
    let v17 = hfd_sub(v16, v2);
    let v18 = hfd_mul(v15, v17);
    let v19 = hfd_sub(v3, v13);
    let v20 = hfd_add(v13, p3);
    let v21 = hfd_sub(v20, v3);
    let v22 = hfd_mul(v19, v21);
    let v23 = hfd_sub(v4, v14);
    let v24 = hfd_add(v14, p4);
    let v25 = hfd_sub(v24, v4);
    let v26 = hfd_mul(v23, v25);
    let v27 = hfd_inter(v18, v22);
    let v28 = hfd_inter(v27, v26);
    let v29 = hfd_select(v11, v28, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v29;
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
// hfShift3D (printed from src/library)
fn hfd_shift3d(p0: u32, p0_len: u32, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_at(p0, p0_len, 0u);
    let v2 = hfd_at(p0, p0_len, 1u);
    let v3 = hfd_at(p0, p0_len, 2u);
    let v4 = hfd_sub(v1, p1);
    let v5 = hfd_sub(v2, p2);
    let v6 = hfd_sub(v3, p3);
    hfd_set(p0, p0_len, 0u, v4);
    hfd_set(p0, p0_len, 1u, v5);
    hfd_set(p0, p0_len, 2u, v6);
    return hfd_lit(1.0, 1.0);
}
// hfRotate3DY (printed from src/library)
fn hfd_rotate3d_y(p0: u32, p0_len: u32, p1: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_at(p0, p0_len, 0u);
    let v2 = hfd_at(p0, p0_len, 1u);
    let v3 = hfd_at(p0, p0_len, 2u);
    let v4 = hfd_cos(p1);
    let v5 = hfd_sin(p1);
    let v6 = hfd_mul(v3, v4);
    let v7 = hfd_mul(v1, v5);
    let v8 = hfd_add(v6, v7);
    let v9 = hfd_neg(v3);
    let v10 = hfd_mul(v9, v5);
    let v11 = hfd_mul(v1, v4);
    let v12 = hfd_add(v10, v11);
    hfd_set(p0, p0_len, 0u, v12);
    hfd_set(p0, p0_len, 1u, v2);
    hfd_set(p0, p0_len, 2u, v8);
    return hfd_lit(1.0, 1.0);
}
// object sandbox
fn hfd_obj0() -> vec4<f32> {
    for (var i = 11u; i < 41u; i++) { hfd_mem[i] = hfd_nan(); }
    var v5_sand: vec4<f32> = hfd_nan();
    var v7_bucket: vec4<f32> = hfd_nan();
    var v9_q: vec4<f32> = hfd_nan();
    hfd_mem[5u] = hfd_lit((-4.0), (-4.0));
    hfd_mem[6u] = hfd_lit((-3.0), (-3.0));
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    hfd_mem[8u] = hfd_lit((-3.7), (-3.6999998));
    hfd_mem[9u] = hfd_lit((-2.7), (-2.6999998));
    hfd_mem[10u] = hfd_lit(0.29999998, 0.3);
    let t0: vec4<f32> = hfd_block(0u, 3u, 8u, 3u, hfd_lit(7.3999996, 7.4), hfd_lit(5.3999996, 5.4), hfd_lit(2.0, 2.0));
    let t1: vec4<f32> = hfd_block(0u, 3u, 5u, 3u, hfd_lit(8.0, 8.0), hfd_lit(6.0, 6.0), hfd_lit(1.4, 1.4000001));
    let t2: vec4<f32> = hfd_diff(t1, t0);
    let v0_box: vec4<f32> = t2;
    hfd_mem[11u] = hfd_lit((-4.2000003), (-4.2));
    hfd_mem[12u] = hfd_lit((-3.2), (-3.1999998));
    hfd_mem[13u] = hfd_lit(1.4, 1.4000001);
    let t3: vec4<f32> = hfd_block(0u, 3u, 8u, 3u, hfd_lit(7.3999996, 7.4), hfd_lit(5.3999996, 5.4), hfd_lit(2.0, 2.0));
    let t4: vec4<f32> = hfd_block(0u, 3u, 11u, 3u, hfd_lit(8.4, 8.400001), hfd_lit(6.3999996, 6.4), hfd_lit(0.14999999, 0.15));
    let t5: vec4<f32> = hfd_diff(t4, t3);
    let v1_seat: vec4<f32> = t5;
    let t6: vec4<f32> = hfd_union(v0_box, v1_seat);
    let v2_tray: vec4<f32> = t6;
    hfd_mem[14u] = hfd_lit(1.1999999, 1.2);
    hfd_mem[15u] = hfd_lit(0.39999998, 0.4);
    hfd_mem[16u] = hfd_lit(0.7, 0.70000005);
    let t7: vec4<f32> = hfd_mem[2u];
    let t8: vec4<f32> = hfd_sub(hfd_lit(0.7, 0.70000005), t7);
    let v3_layer: vec4<f32> = t8;
    let t9: vec4<f32> = hfd_ellipsoid(0u, 3u, 14u, 3u, hfd_lit(2.0, 2.0), hfd_lit(1.5999999, 1.6), hfd_lit(1.3, 1.3000001));
    let t10: vec4<f32> = hfd_mul(hfd_lit(0.59999996, 0.6), t9);
    let v4_heap: vec4<f32> = t10;
    let t11: vec4<f32> = hfd_blend_uni(v3_layer, v4_heap, hfd_lit(0.39999998, 0.4), hfd_lit(0.5, 0.5), hfd_lit(0.5, 0.5));
    v5_sand = t11;
    hfd_mem[17u] = hfd_lit((-3.75), (-3.75));
    hfd_mem[18u] = hfd_lit((-2.75), (-2.75));
    hfd_mem[19u] = hfd_lit(0.25, 0.25);
    let t12: vec4<f32> = hfd_block(0u, 3u, 17u, 3u, hfd_lit(7.5, 7.5), hfd_lit(5.5, 5.5), hfd_lit(3.0, 3.0));
    let t13: vec4<f32> = hfd_inter(v5_sand, t12);
    v5_sand = t13;
    hfd_mem[20u] = hfd_lit((-2.3000002), (-2.3));
    hfd_mem[21u] = hfd_lit((-1.4000001), (-1.4));
    hfd_mem[22u] = hfd_lit(1.15, 1.1500001);
    let t14: vec4<f32> = hfd_sphere(0u, 3u, 20u, 3u, hfd_lit(0.59999996, 0.6));
    let v6_ball: vec4<f32> = t14;
    hfd_mem[23u] = hfd_lit((-2.0), (-2.0));
    hfd_mem[24u] = hfd_lit(1.4, 1.4000001);
    hfd_mem[25u] = hfd_lit((-1.5500001), (-1.55));
    hfd_mem[26u] = hfd_lit((-2.0), (-2.0));
    hfd_mem[27u] = hfd_lit(1.4, 1.4000001);
    hfd_mem[28u] = hfd_lit((-1.19), (-1.1899999));
    let t15: vec4<f32> = hfd_mem[2u];
    let t16: vec4<f32> = hfd_sub(t15, hfd_lit(0.79999995, 0.8));
    let t17: vec4<f32> = hfd_cone_z(0u, 3u, 26u, 3u, hfd_lit(0.22219999, 0.2222));
    let t18: vec4<f32> = hfd_inter(t17, t16);
    let t19: vec4<f32> = hfd_mem[2u];
    let t20: vec4<f32> = hfd_sub(t19, hfd_lit(0.59999996, 0.6));
    let t21: vec4<f32> = hfd_mem[2u];
    let t22: vec4<f32> = hfd_sub(hfd_lit(1.5999999, 1.6), t21);
    let t23: vec4<f32> = hfd_cone_z(0u, 3u, 23u, 3u, hfd_lit(0.22219999, 0.2222));
    let t24: vec4<f32> = hfd_inter(t23, t22);
    let t25: vec4<f32> = hfd_inter(t24, t20);
    let t26: vec4<f32> = hfd_diff(t25, t18);
    v7_bucket = t26;
    hfd_mem[29u] = hfd_lit((-2.0), (-2.0));
    hfd_mem[30u] = hfd_lit(1.4, 1.4000001);
    hfd_mem[31u] = hfd_lit(1.5999999, 1.6);
    let t27: vec4<f32> = hfd_mem[2u];
    let t28: vec4<f32> = hfd_sub(t27, hfd_lit(1.5999999, 1.6));
    let t29: vec4<f32> = hfd_torus_x(0u, 3u, 29u, 3u, hfd_lit(0.7, 0.70000005), hfd_lit(0.04, 0.040000003));
    let t30: vec4<f32> = hfd_inter(t29, t28);
    let v8_handle: vec4<f32> = t30;
    let t31: vec4<f32> = hfd_union(v7_bucket, v8_handle);
    v7_bucket = t31;
    let t32: vec4<f32> = hfd_mem[0u];
    hfd_mem[32u] = t32;
    let t33: vec4<f32> = hfd_mem[1u];
    hfd_mem[33u] = t33;
    let t34: vec4<f32> = hfd_mem[2u];
    hfd_mem[34u] = t34;
    let t35: vec4<f32> = hfd_neg(hfd_lit(0.5, 0.5));
    let t36: vec4<f32> = hfd_shift3d(32u, 3u, hfd_lit(2.3, 2.3000002), t35, hfd_lit(1.4499999, 1.45));
    v9_q = t36;
    let t37: vec4<f32> = hfd_rotate3d_y(32u, 3u, hfd_lit(0.45, 0.45000002));
    v9_q = t37;
    hfd_mem[29u] = hfd_lit(0.0, 0.0);
    hfd_mem[30u] = hfd_lit(0.0, 0.0);
    hfd_mem[31u] = hfd_lit(0.0, 0.0);
    let t38: vec4<f32> = hfd_mem[34u];
    let t39: vec4<f32> = hfd_sub(hfd_lit(1.6999999, 1.7), t38);
    let t40: vec4<f32> = hfd_mem[34u];
    let t41: vec4<f32> = hfd_sub(t40, hfd_lit(0.45, 0.45000002));
    let t42: vec4<f32> = hfd_cylinder_z(32u, 3u, 29u, 3u, hfd_lit(0.06999999, 0.07));
    let t43: vec4<f32> = hfd_inter(t42, t41);
    let t44: vec4<f32> = hfd_inter(t43, t39);
    let v10_shaft: vec4<f32> = t44;
    hfd_mem[38u] = hfd_lit(0.0, 0.0);
    hfd_mem[39u] = hfd_lit(0.0, 0.0);
    hfd_mem[40u] = hfd_lit(1.6999999, 1.7);
    let t45: vec4<f32> = hfd_mem[32u];
    let t46: vec4<f32> = hfd_add(t45, hfd_lit(0.25, 0.25));
    let t47: vec4<f32> = hfd_mem[32u];
    let t48: vec4<f32> = hfd_sub(hfd_lit(0.25, 0.25), t47);
    let t49: vec4<f32> = hfd_cylinder_x(32u, 3u, 38u, 3u, hfd_lit(0.06999999, 0.07));
    let t50: vec4<f32> = hfd_inter(t49, t48);
    let t51: vec4<f32> = hfd_inter(t50, t46);
    let v11_grip: vec4<f32> = t51;
    hfd_mem[35u] = hfd_lit((-0.28), (-0.27999997));
    hfd_mem[36u] = hfd_lit((-0.030000001), (-0.03));
    hfd_mem[37u] = hfd_lit(0.0, 0.0);
    let t52: vec4<f32> = hfd_block(32u, 3u, 35u, 3u, hfd_lit(0.55999994, 0.56), hfd_lit(0.06, 0.060000002), hfd_lit(0.5, 0.5));
    let v12_blade: vec4<f32> = t52;
    let t53: vec4<f32> = hfd_union(v10_shaft, v11_grip);
    let t54: vec4<f32> = hfd_union(t53, v12_blade);
    let v13_spade: vec4<f32> = t54;
    let t55: vec4<f32> = hfd_union(v2_tray, v5_sand);
    let t56: vec4<f32> = hfd_union(t55, v6_ball);
    let t57: vec4<f32> = hfd_union(t56, v7_bucket);
    let t58: vec4<f32> = hfd_union(t57, v13_spade);
    return t58;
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

