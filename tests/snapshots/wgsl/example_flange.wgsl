const HF_MEM_SIZE: u32 = 14u;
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
// object flange
fn hf_obj0() -> f32 {
    for (var i = 8u; i < 14u; i++) { hf_mem[i] = hf_nan(); }
    var v5_holes: f32 = hf_nan();
    var v6_i: f32 = hf_nan();
    var v7_t: f32 = hf_nan();
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = hf_mem[2u];
    let t1: f32 = 0.5 - t0;
    let t2: f32 = hf_mem[2u];
    let t3: f32 = hf_cylinder_z(0u, 3u, 5u, 3u, 3.2);
    let t4: f32 = hf_inter(t3, t2);
    let t5: f32 = hf_inter(t4, t1);
    let v0_disc: f32 = t5;
    let t6: f32 = hf_mem[2u];
    let t7: f32 = 1.6 - t6;
    let t8: f32 = hf_mem[2u];
    let t9: f32 = hf_cylinder_z(0u, 3u, 5u, 3u, 1.4);
    let t10: f32 = hf_inter(t9, t8);
    let t11: f32 = hf_inter(t10, t7);
    let v1_hub: f32 = t11;
    let t12: f32 = hf_cylinder_z(0u, 3u, 5u, 3u, 0.7);
    let v2_bore: f32 = t12;
    hf_mem[11u] = 0.5;
    hf_mem[12u] = (-0.18);
    hf_mem[13u] = (-1.0);
    let t13: f32 = hf_block(0u, 3u, 11u, 3u, 0.4, 0.36, 4.0);
    let v3_key: f32 = t13;
    let v4_n: f32 = 8.0;
    hf_mem[8u] = 2.35;
    hf_mem[9u] = 0.0;
    hf_mem[10u] = 0.0;
    let t14: f32 = hf_cylinder_z(0u, 3u, 8u, 3u, 0.28);
    v5_holes = t14;
    v6_i = 1.0;
    var hf_iter0 = 0u;
    loop {
        let t15: f32 = hf_bool(v6_i < v4_n);
        if !hf_truth(t15) { break; }
        hf_iter0 = hf_iter0 + 1u;
        if hf_iter0 > hf_loop_cap() { hf_status = hf_status | 1u; return hf_nan(); }
        let t16: f32 = 2.0 * 3.1415927;
        let t17: f32 = t16 * v6_i;
        let t18: f32 = t17 / v4_n;
        v7_t = t18;
        let t19: f32 = cos(v7_t);
        let t20: f32 = 2.35 * t19;
        hf_mem[8u] = t20;
        let t21: f32 = sin(v7_t);
        let t22: f32 = 2.35 * t21;
        hf_mem[9u] = t22;
        let t23: f32 = hf_cylinder_z(0u, 3u, 8u, 3u, 0.28);
        let t24: f32 = hf_union(v5_holes, t23);
        v5_holes = t24;
        let t25: f32 = v6_i + 1.0;
        v6_i = t25;
    }
    let t26: f32 = hf_union(v0_disc, v1_hub);
    let t27: f32 = hf_diff(t26, v2_bore);
    let t28: f32 = hf_diff(t27, v3_key);
    let t29: f32 = hf_diff(t28, v5_holes);
    return t29;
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
// object flange
fn hfi_obj0() -> vec2<f32> {
    for (var i = 8u; i < 14u; i++) { hfi_mem[i] = hfi_nan(); }
    var v5_holes: vec2<f32> = hfi_nan();
    var v6_i: vec2<f32> = hfi_nan();
    var v7_t: vec2<f32> = hfi_nan();
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_mem[2u];
    let t1: vec2<f32> = hfi_sub(vec2<f32>(0.5, 0.5), t0);
    let t2: vec2<f32> = hfi_mem[2u];
    let t3: vec2<f32> = hfi_cylinder_z(0u, 3u, 5u, 3u, vec2<f32>(3.1999998, 3.2));
    let t4: vec2<f32> = hfi_inter(t3, t2);
    let t5: vec2<f32> = hfi_inter(t4, t1);
    let v0_disc: vec2<f32> = t5;
    let t6: vec2<f32> = hfi_mem[2u];
    let t7: vec2<f32> = hfi_sub(vec2<f32>(1.5999999, 1.6), t6);
    let t8: vec2<f32> = hfi_mem[2u];
    let t9: vec2<f32> = hfi_cylinder_z(0u, 3u, 5u, 3u, vec2<f32>(1.4, 1.4000001));
    let t10: vec2<f32> = hfi_inter(t9, t8);
    let t11: vec2<f32> = hfi_inter(t10, t7);
    let v1_hub: vec2<f32> = t11;
    let t12: vec2<f32> = hfi_cylinder_z(0u, 3u, 5u, 3u, vec2<f32>(0.7, 0.70000005));
    let v2_bore: vec2<f32> = t12;
    hfi_mem[11u] = vec2<f32>(0.5, 0.5);
    hfi_mem[12u] = vec2<f32>((-0.18), (-0.17999999));
    hfi_mem[13u] = vec2<f32>((-1.0), (-1.0));
    let t13: vec2<f32> = hfi_block(0u, 3u, 11u, 3u, vec2<f32>(0.39999998, 0.4), vec2<f32>(0.35999998, 0.36), vec2<f32>(4.0, 4.0));
    let v3_key: vec2<f32> = t13;
    let v4_n: vec2<f32> = vec2<f32>(8.0, 8.0);
    hfi_mem[8u] = vec2<f32>(2.35, 2.3500001);
    hfi_mem[9u] = vec2<f32>(0.0, 0.0);
    hfi_mem[10u] = vec2<f32>(0.0, 0.0);
    let t14: vec2<f32> = hfi_cylinder_z(0u, 3u, 8u, 3u, vec2<f32>(0.27999997, 0.28));
    v5_holes = t14;
    v6_i = vec2<f32>(1.0, 1.0);
    var hf_iter0 = 0u;
    loop {
        let t15: vec2<f32> = hfi_value(hfi_cmp(hfi_lt(v6_i, v4_n), v6_i, v4_n));
        let hf_exit0 = hfi_truth(t15);
        if hf_exit0 == 0u { break; }
        if hf_exit0 == 2u { return hfi_give_up(); }
        hf_iter0 = hf_iter0 + 1u;
        if hf_iter0 > hf_loop_cap() { return hfi_give_up(); }
        let t16: vec2<f32> = hfi_mul(vec2<f32>(2.0, 2.0), vec2<f32>(3.1415925, 3.1415927));
        let t17: vec2<f32> = hfi_mul(t16, v6_i);
        let t18: vec2<f32> = hfi_div(t17, v4_n);
        v7_t = t18;
        let t19: vec2<f32> = hfi_cos(v7_t);
        let t20: vec2<f32> = hfi_mul(vec2<f32>(2.35, 2.3500001), t19);
        hfi_mem[8u] = t20;
        let t21: vec2<f32> = hfi_sin(v7_t);
        let t22: vec2<f32> = hfi_mul(vec2<f32>(2.35, 2.3500001), t21);
        hfi_mem[9u] = t22;
        let t23: vec2<f32> = hfi_cylinder_z(0u, 3u, 8u, 3u, vec2<f32>(0.27999997, 0.28));
        let t24: vec2<f32> = hfi_union(v5_holes, t23);
        v5_holes = t24;
        let t25: vec2<f32> = hfi_add(v6_i, vec2<f32>(1.0, 1.0));
        v6_i = t25;
    }
    let t26: vec2<f32> = hfi_union(v0_disc, v1_hub);
    let t27: vec2<f32> = hfi_diff(t26, v2_bore);
    let t28: vec2<f32> = hfi_diff(t27, v3_key);
    let t29: vec2<f32> = hfi_diff(t28, v5_holes);
    return t29;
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
// object flange
fn hfd_obj0() -> vec4<f32> {
    for (var i = 8u; i < 14u; i++) { hfd_mem[i] = hfd_nan(); }
    var v5_holes: vec4<f32> = hfd_nan();
    var v6_i: vec4<f32> = hfd_nan();
    var v7_t: vec4<f32> = hfd_nan();
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_mem[2u];
    let t1: vec4<f32> = hfd_sub(hfd_lit(0.5, 0.5), t0);
    let t2: vec4<f32> = hfd_mem[2u];
    let t3: vec4<f32> = hfd_cylinder_z(0u, 3u, 5u, 3u, hfd_lit(3.1999998, 3.2));
    let t4: vec4<f32> = hfd_inter(t3, t2);
    let t5: vec4<f32> = hfd_inter(t4, t1);
    let v0_disc: vec4<f32> = t5;
    let t6: vec4<f32> = hfd_mem[2u];
    let t7: vec4<f32> = hfd_sub(hfd_lit(1.5999999, 1.6), t6);
    let t8: vec4<f32> = hfd_mem[2u];
    let t9: vec4<f32> = hfd_cylinder_z(0u, 3u, 5u, 3u, hfd_lit(1.4, 1.4000001));
    let t10: vec4<f32> = hfd_inter(t9, t8);
    let t11: vec4<f32> = hfd_inter(t10, t7);
    let v1_hub: vec4<f32> = t11;
    let t12: vec4<f32> = hfd_cylinder_z(0u, 3u, 5u, 3u, hfd_lit(0.7, 0.70000005));
    let v2_bore: vec4<f32> = t12;
    hfd_mem[11u] = hfd_lit(0.5, 0.5);
    hfd_mem[12u] = hfd_lit((-0.18), (-0.17999999));
    hfd_mem[13u] = hfd_lit((-1.0), (-1.0));
    let t13: vec4<f32> = hfd_block(0u, 3u, 11u, 3u, hfd_lit(0.39999998, 0.4), hfd_lit(0.35999998, 0.36), hfd_lit(4.0, 4.0));
    let v3_key: vec4<f32> = t13;
    let v4_n: vec4<f32> = hfd_lit(8.0, 8.0);
    hfd_mem[8u] = hfd_lit(2.35, 2.3500001);
    hfd_mem[9u] = hfd_lit(0.0, 0.0);
    hfd_mem[10u] = hfd_lit(0.0, 0.0);
    let t14: vec4<f32> = hfd_cylinder_z(0u, 3u, 8u, 3u, hfd_lit(0.27999997, 0.28));
    v5_holes = t14;
    v6_i = hfd_lit(1.0, 1.0);
    var hf_iter0 = 0u;
    loop {
        let t15: vec4<f32> = hfd_value(hfd_cmp(hfd_lt(v6_i, v4_n), v6_i, v4_n));
        let hf_exit0 = hfd_truth(t15);
        if hf_exit0 == 0u { break; }
        if hf_exit0 == 2u { return hfd_give_up(); }
        hf_iter0 = hf_iter0 + 1u;
        if hf_iter0 > hf_loop_cap() { return hfd_give_up(); }
        let t16: vec4<f32> = hfd_mul(hfd_lit(2.0, 2.0), hfd_lit(3.1415925, 3.1415927));
        let t17: vec4<f32> = hfd_mul(t16, v6_i);
        let t18: vec4<f32> = hfd_div(t17, v4_n);
        v7_t = t18;
        let t19: vec4<f32> = hfd_cos(v7_t);
        let t20: vec4<f32> = hfd_mul(hfd_lit(2.35, 2.3500001), t19);
        hfd_mem[8u] = t20;
        let t21: vec4<f32> = hfd_sin(v7_t);
        let t22: vec4<f32> = hfd_mul(hfd_lit(2.35, 2.3500001), t21);
        hfd_mem[9u] = t22;
        let t23: vec4<f32> = hfd_cylinder_z(0u, 3u, 8u, 3u, hfd_lit(0.27999997, 0.28));
        let t24: vec4<f32> = hfd_union(v5_holes, t23);
        v5_holes = t24;
        let t25: vec4<f32> = hfd_add(v6_i, hfd_lit(1.0, 1.0));
        v6_i = t25;
    }
    let t26: vec4<f32> = hfd_union(v0_disc, v1_hub);
    let t27: vec4<f32> = hfd_diff(t26, v2_bore);
    let t28: vec4<f32> = hfd_diff(t27, v3_key);
    let t29: vec4<f32> = hfd_diff(t28, v5_holes);
    return t29;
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

