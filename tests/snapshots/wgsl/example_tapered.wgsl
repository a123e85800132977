const HF_MEM_SIZE: u32 = 11u;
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
// hfTaperZ (printed from src/library)
fn hf_taper_z(p0: u32, p0_len: u32, p1: f32, p2: f32, p3: f32, p4: f32) -> f32 {
    let v1 = hf_at(p0, p0_len, 0u);
    let v2 = hf_at(p0, p0_len, 1u);
    let v3 = hf_at(p0, p0_len, 2u);
    let v4 = v3 - p1;
    let v5 = p2 - p1;
    let v6 = v4 / v5;
    let v7 = 1.0 - v6;
    let v8 = v7 * p3;
    let v9 = v6 * p4;
    let v10 = v8 + v9;
    let v11 = v3 < p1;
    let v12 = v3 > p2;
    let v13 = select(v10, p4, v12);
    let v14 = select(v13, p3, v11);
    let v15 = abs(v14);
    let v16 = v15 < 1e-6;
    let v17 = select(v14, 1.0, v16);
    let v18 = v1 / v17;
    let v19 = v2 / v17;
    hf_set(p0, p0_len, 0u, v18);
    hf_set(p0, p0_len, 1u, v19);
    hf_set(p0, p0_len, 2u, v3);
    return 1.0;
}
// object tapered
fn hf_obj0() -> f32 {
    for (var i = 5u; i < 11u; i++) { hf_mem[i] = hf_nan(); }
    var v2_pyr: f32 = hf_nan();
    let t0: f32 = hf_mem[0u];
    hf_mem[5u] = t0;
    let t1: f32 = hf_mem[1u];
    hf_mem[6u] = t1;
    let t2: f32 = hf_mem[2u];
    hf_mem[7u] = t2;
    let t3: f32 = hf_taper_z(5u, 3u, 0.8, 6.5, 1.0, 0.55);
    let v0_q: f32 = t3;
    hf_mem[8u] = (-0.8);
    hf_mem[9u] = (-0.8);
    hf_mem[10u] = 0.7;
    let t4: f32 = hf_block(5u, 3u, 8u, 3u, 1.6, 1.6, 5.8);
    let v1_shaft: f32 = t4;
    let t5: f32 = hf_mem[1u];
    let t6: f32 = 2.2727 * t5;
    let t7: f32 = hf_mem[2u];
    let t8: f32 = 7.5 - t7;
    let t9: f32 = t8 + t6;
    let t10: f32 = hf_mem[1u];
    let t11: f32 = 2.2727 * t10;
    let t12: f32 = hf_mem[2u];
    let t13: f32 = 7.5 - t12;
    let t14: f32 = t13 - t11;
    let t15: f32 = hf_mem[0u];
    let t16: f32 = 2.2727 * t15;
    let t17: f32 = hf_mem[2u];
    let t18: f32 = 7.5 - t17;
    let t19: f32 = t18 + t16;
    let t20: f32 = hf_mem[0u];
    let t21: f32 = 2.2727 * t20;
    let t22: f32 = hf_mem[2u];
    let t23: f32 = 7.5 - t22;
    let t24: f32 = t23 - t21;
    let t25: f32 = hf_inter(t24, t19);
    let t26: f32 = hf_inter(t25, t14);
    let t27: f32 = hf_inter(t26, t9);
    v2_pyr = t27;
    let t28: f32 = hf_mem[2u];
    let t29: f32 = t28 - 6.4;
    let t30: f32 = hf_inter(v2_pyr, t29);
    v2_pyr = t30;
    hf_mem[8u] = (-1.6);
    hf_mem[9u] = (-1.6);
    hf_mem[10u] = 0.0;
    let t31: f32 = hf_block(0u, 3u, 8u, 3u, 3.2, 3.2, 0.4);
    let v3_step1: f32 = t31;
    hf_mem[8u] = (-1.2);
    hf_mem[9u] = (-1.2);
    hf_mem[10u] = 0.35;
    let t32: f32 = hf_block(0u, 3u, 8u, 3u, 2.4, 2.4, 0.4);
    let v4_step2: f32 = t32;
    let t33: f32 = hf_union(v3_step1, v4_step2);
    let t34: f32 = hf_union(t33, v1_shaft);
    let t35: f32 = hf_union(t34, v2_pyr);
    return t35;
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
// hfTaperZ (printed from src/library)
fn hfi_taper_z(p0: u32, p0_len: u32, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_at(p0, p0_len, 0u);
    let v2 = hfi_at(p0, p0_len, 1u);
    let v3 = hfi_at(p0, p0_len, 2u);
    let v4 = hfi_sub(v3, p1);
    let v5 = hfi_sub(p2, p1);
    let v6 = hfi_div(v4, v5);
    let v7 = hfi_sub(vec2<f32>(1.0, 1.0), v6);
    let v8 = hfi_mul(v7, p3);
    let v9 = hfi_mul(v6, p4);
    let v10 = hfi_add(v8, v9);
    let v11 = hfi_lt(v3, p1);
    let v12 = hfi_lt(p2, v3);
    let v13 = hfi_select(v12, p4, v10);
    let v14 = hfi_select(v11, p3, v13);
    let v15 = hfi_abs(v14);
    let v16 = hfi_lt(v15, vec2<f32>(1e-6, 1.0000001e-6));
    let v17 = hfi_select(v16, vec2<f32>(1.0, 1.0), v14);
    let v18 = hfi_div(v1, v17);
    let v19 = hfi_div(v2, v17);
    hfi_set(p0, p0_len, 0u, v18);
    hfi_set(p0, p0_len, 1u, v19);
    hfi_set(p0, p0_len, 2u, v3);
    return vec2<f32>(1.0, 1.0);
}
// object tapered
fn hfi_obj0() -> vec2<f32> {
    for (var i = 5u; i < 11u; i++) { hfi_mem[i] = hfi_nan(); }
    var v2_pyr: vec2<f32> = hfi_nan();
    let t0: vec2<f32> = hfi_mem[0u];
    hfi_mem[5u] = t0;
    let t1: vec2<f32> = hfi_mem[1u];
    hfi_mem[6u] = t1;
    let t2: vec2<f32> = hfi_mem[2u];
    hfi_mem[7u] = t2;
    let t3: vec2<f32> = hfi_taper_z(5u, 3u, vec2<f32>(0.79999995, 0.8), vec2<f32>(6.5, 6.5), vec2<f32>(1.0, 1.0), vec2<f32>(0.54999995, 0.55));
    let v0_q: vec2<f32> = t3;
    hfi_mem[8u] = vec2<f32>((-0.8), (-0.79999995));
    hfi_mem[9u] = vec2<f32>((-0.8), (-0.79999995));
    hfi_mem[10u] = vec2<f32>(0.7, 0.70000005);
    let t4: vec2<f32> = hfi_block(5u, 3u, 8u, 3u, vec2<f32>(1.5999999, 1.6), vec2<f32>(1.5999999, 1.6), vec2<f32>(5.7999997, 5.8));
    let v1_shaft: vec2<f32> = t4;
    let t5: vec2<f32> = hfi_mem[1u];
    let t6: vec2<f32> = hfi_mul(vec2<f32>(2.2726998, 2.2727), t5);
    let t7: vec2<f32> = hfi_mem[2u];
    let t8: vec2<f32> = hfi_sub(vec2<f32>(7.5, 7.5), t7);
    let t9: vec2<f32> = hfi_add(t8, t6);
    let t10: vec2<f32> = hfi_mem[1u];
    let t11: vec2<f32> = hfi_mul(vec2<f32>(2.2726998, 2.2727), t10);
    let t12: vec2<f32> = hfi_mem[2u];
    let t13: vec2<f32> = hfi_sub(vec2<f32>(7.5, 7.5), t12);
    let t14: vec2<f32> = hfi_sub(t13, t11);
    let t15: vec2<f32> = hfi_mem[0u];
    let t16: vec2<f32> = hfi_mul(vec2<f32>(2.2726998, 2.2727), t15);
    let t17: vec2<f32> = hfi_mem[2u];
    let t18: vec2<f32> = hfi_sub(vec2<f32>(7.5, 7.5), t17);
    let t19: vec2<f32> = hfi_add(t18, t16);
    let t20: vec2<f32> = hfi_mem[0u];
    let t21: vec2<f32> = hfi_mul(vec2<f32>(2.2726998, 2.2727), t20);
    let t22: vec2<f32> = hfi_mem[2u];
    let t23: vec2<f32> = hfi_sub(vec2<f32>(7.5, 7.5), t22);
    let t24: vec2<f32> = hfi_sub(t23, t21);
    let t25: vec2<f32> = hfi_inter(t24, t19);
    let t26: vec2<f32> = hfi_inter(t25, t14);
    let t27: vec2<f32> = hfi_inter(t26, t9);
    v2_pyr = t27;
    let t28: vec2<f32> = hfi_mem[2u];
    let t29: vec2<f32> = hfi_sub(t28, vec2<f32>(6.3999996, 6.4));
    let t30: vec2<f32> = hfi_inter(v2_pyr, t29);
    v2_pyr = t30;
    hfi_mem[8u] = vec2<f32>((-1.6), (-1.5999999));
    hfi_mem[9u] = vec2<f32>((-1.6), (-1.5999999));
    hfi_mem[10u] = vec2<f32>(0.0, 0.0);
    let t31: vec2<f32> = hfi_block(0u, 3u, 8u, 3u, vec2<f32>(3.1999998, 3.2), vec2<f32>(3.1999998, 3.2), vec2<f32>(0.39999998, 0.4));
    let v3_step1: vec2<f32> = t31;
    hfi_mem[8u] = vec2<f32>((-1.2), (-1.1999999));
    hfi_mem[9u] = vec2<f32>((-1.2), (-1.1999999));
    hfi_mem[10u] = vec2<f32>(0.35, 0.35000002);
    let t32: vec2<f32> = hfi_block(0u, 3u, 8u, 3u, vec2<f32>(2.3999999, 2.4), vec2<f32>(2.3999999, 2.4), vec2<f32>(0.39999998, 0.4));
    let v4_step2: vec2<f32> = t32;
    let t33: vec2<f32> = hfi_union(v3_step1, v4_step2);
    let t34: vec2<f32> = hfi_union(t33, v1_shaft);
    let t35: vec2<f32> = hfi_union(t34, v2_pyr);
    return t35;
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
// hfTaperZ (printed from src/library)
fn hfd_taper_z(p0: u32, p0_len: u32, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_at(p0, p0_len, 0u);
    let v2 = hfd_at(p0, p0_len, 1u);
    let v3 = hfd_at(p0, p0_len, 2u);
    let v4 = hfd_sub(v3, p1);
    let v5 = hfd_sub(p2, p1);
    let v6 = hfd_div(v4, v5);
    let v7 = hfd_sub(hfd_lit(1.0, 1.0), v6);
    let v8 = hfd_mul(v7, p3);
    let v9 = hfd_mul(v6, p4);
    let v10 = hfd_add(v8, v9);
    let v11 = hfd_lt(v3, p1);
    let v12 = hfd_lt(p2, v3);
    let v13 = hfd_select(v12, p4, v10);
    let v14 = hfd_select(v11, p3, v13);
    let v15 = hfd_abs(v14);
    let v16 = hfd_lt(v15, hfd_lit(1e-6, 1.0000001e-6));
    let v17 = hfd_select(v16, hfd_lit(1.0, 1.0), v14);
    let v18 = hfd_div(v1, v17);
    let v19 = hfd_div(v2, v17);
    hfd_set(p0, p0_len, 0u, v18);
    hfd_set(p0, p0_len, 1u, v19);
    hfd_set(p0, p0_len, 2u, v3);
    return hfd_lit(1.0, 1.0);
}
// object tapered
fn hfd_obj0() -> vec4<f32> {
    for (var i = 5u; i < 11u; i++) { hfd_mem[i] = hfd_nan(); }
    var v2_pyr: vec4<f32> = hfd_nan();
    let t0: vec4<f32> = hfd_mem[0u];
    hfd_mem[5u] = t0;
    let t1: vec4<f32> = hfd_mem[1u];
    hfd_mem[6u] = t1;
    let t2: vec4<f32> = hfd_mem[2u];
    hfd_mem[7u] = t2;
    let t3: vec4<f32> = hfd_taper_z(5u, 3u, hfd_lit(0.79999995, 0.8), hfd_lit(6.5, 6.5), hfd_lit(1.0, 1.0), hfd_lit(0.54999995, 0.55));
    let v0_q: vec4<f32> = t3;
    hfd_mem[8u] = hfd_lit((-0.8), (-0.79999995));
    hfd_mem[9u] = hfd_lit((-0.8), (-0.79999995));
    hfd_mem[10u] = hfd_lit(0.7, 0.70000005);
    let t4: vec4<f32> = hfd_block(5u, 3u, 8u, 3u, hfd_lit(1.5999999, 1.6), hfd_lit(1.5999999, 1.6), hfd_lit(5.7999997, 5.8));
    let v1_shaft: vec4<f32> = t4;
    let t5: vec4<f32> = hfd_mem[1u];
    let t6: vec4<f32> = hfd_mul(hfd_lit(2.2726998, 2.2727), t5);
    let t7: vec4<f32> = hfd_mem[2u];
    let t8: vec4<f32> = hfd_sub(hfd_lit(7.5, 7.5), t7);
    let t9: vec4<f32> = hfd_add(t8, t6);
    let t10: vec4<f32> = hfd_mem[1u];
    let t11: vec4<f32> = hfd_mul(hfd_lit(2.2726998, 2.2727), t10);
    let t12: vec4<f32> = hfd_mem[2u];
    let t13: vec4<f32> = hfd_sub(hfd_lit(7.5, 7.5), t12);
    let t14: vec4<f32> = hfd_sub(t13, t11);
    let t15: vec4<f32> = hfd_mem[0u];
    let t16: vec4<f32> = hfd_mul(hfd_lit(2.2726998, 2.2727), t15);
    let t17: vec4<f32> = hfd_mem[2u];
    let t18: vec4<f32> = hfd_sub(hfd_lit(7.5, 7.5), t17);
    let t19: vec4<f32> = hfd_add(t18, t16);
    let t20: vec4<f32> = hfd_mem[0u];
    let t21: vec4<f32> = hfd_mul(hfd_lit(2.2726998, 2.2727), t20);
    let t22: vec4<f32> = hfd_mem[2u];
    let t23: vec4<f32> = hfd_sub(hfd_lit(7.5, 7.5), t22);
    let t24: vec4<f32> = hfd_sub(t23, t21);
    let t25: vec4<f32> = hfd_inter(t24, t19);
    let t26: vec4<f32> = hfd_inter(t25, t14);
    let t27: vec4<f32> = hfd_inter(t26, t9);
    v2_pyr = t27;
    let t28: vec4<f32> = hfd_mem[2u];
    let t29: vec4<f32> = hfd_sub(t28, hfd_lit(6.3999996, 6.4));
    let t30: vec4<f32> = hfd_inter(v2_pyr, t29);
    v2_pyr = t30;
    hfd_mem[8u] = hfd_lit((-1.6), (-1.5999999));
    hfd_mem[9u] = hfd_lit((-1.6), (-1.5999999));
    hfd_mem[10u] = hfd_lit(0.0, 0.0);
    let t31: vec4<f32> = hfd_block(0u, 3u, 8u, 3u, hfd_lit(3.1999998, 3.2), hfd_lit(3.1999998, 3.2), hfd_lit(0.39999998, 0.4));
    let v3_step1: vec4<f32> = t31;
    hfd_mem[8u] = hfd_lit((-1.2), (-1.1999999));
    hfd_mem[9u] = hfd_lit((-1.2), (-1.1999999));
    hfd_mem[10u] = hfd_lit(0.35, 0.35000002);
    let t32: vec4<f32> = hfd_block(0u, 3u, 8u, 3u, hfd_lit(2.3999999, 2.4), hfd_lit(2.3999999, 2.4), hfd_lit(0.39999998, 0.4));
    let v4_step2: vec4<f32> = t32;
    let t33: vec4<f32> = hfd_union(v3_step1, v4_step2);
    let t34: vec4<f32> = hfd_union(t33, v1_shaft);
    let t35: vec4<f32> = hfd_union(t34, v2_pyr);
    return t35;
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

