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
// hfRotate3DZ (printed from src/library)
fn hf_rotate3d_z(p0: u32, p0_len: u32, p1: f32) -> f32 {
    let v1 = hf_at(p0, p0_len, 0u);
    let v2 = hf_at(p0, p0_len, 1u);
    let v3 = hf_at(p0, p0_len, 2u);
    let v4 = cos(p1);
    let v5 = sin(p1);
    let v6 = v1 * v4;
    let v7 = v2 * v5;
    let v8 = v6 + v7;
    let v9 = -v1;
    let v10 = v9 * v5;
    let v11 = v2 * v4;
    let v12 = v10 + v11;
    hf_set(p0, p0_len, 0u, v8);
    hf_set(p0, p0_len, 1u, v12);
    hf_set(p0, p0_len, 2u, v3);
    return 1.0;
}
// hfTwistZ (printed from src/library)
fn hf_twist_z(p0: u32, p0_len: u32, p1: f32, p2: f32, p3: f32, p4: f32) -> f32 {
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
    let v11 = cos(v10);
    let v12 = sin(v10);
    let v13 = v1 * v11;
    let v14 = v2 * v12;
    let v15 = v13 + v14;
    let v16 = -v1;
    let v17 = v16 * v12;
    let v18 = v2 * v11;
    let v19 = v17 + v18;
    hf_set(p0, p0_len, 0u, v15);
    hf_set(p0, p0_len, 1u, v19);
    hf_set(p0, p0_len, 2u, v3);
    return 1.0;
}
// object twisted
fn hf_obj0() -> f32 {
    for (var i = 5u; i < 14u; i++) { hf_mem[i] = hf_nan(); }
    var v0_q: f32 = hf_nan();
    let t0: f32 = hf_mem[0u];
    hf_mem[5u] = t0;
    let t1: f32 = hf_mem[1u];
    hf_mem[6u] = t1;
    let t2: f32 = hf_mem[2u];
    hf_mem[7u] = t2;
    let t3: f32 = hf_twist_z(5u, 3u, 0.5, 5.5, 0.0, 3.141593);
    v0_q = t3;
    let t4: f32 = hf_mem[5u];
    hf_mem[8u] = t4;
    let t5: f32 = hf_mem[6u];
    hf_mem[9u] = t5;
    let t6: f32 = hf_mem[7u];
    hf_mem[10u] = t6;
    let t7: f32 = hf_rotate3d_z(8u, 3u, 0.785398);
    v0_q = t7;
    hf_mem[11u] = (-0.6);
    hf_mem[12u] = (-0.6);
    hf_mem[13u] = 0.4;
    let t8: f32 = hf_block(8u, 3u, 11u, 3u, 1.2, 1.2, 5.2);
    let t9: f32 = hf_block(5u, 3u, 11u, 3u, 1.2, 1.2, 5.2);
    let t10: f32 = hf_union(t9, t8);
    let v1_shaft: f32 = t10;
    hf_mem[11u] = (-1.3);
    hf_mem[12u] = (-1.3);
    hf_mem[13u] = 0.0;
    let t11: f32 = hf_block(0u, 3u, 11u, 3u, 2.6, 2.6, 0.5);
    let v2_plinth: f32 = t11;
    hf_mem[11u] = (-1.1);
    hf_mem[12u] = (-1.1);
    hf_mem[13u] = 5.5;
    let t12: f32 = hf_block(0u, 3u, 11u, 3u, 2.2, 2.2, 0.5);
    let v3_capital: f32 = t12;
    let t13: f32 = hf_union(v2_plinth, v1_shaft);
    let t14: f32 = hf_union(t13, v3_capital);
    return t14;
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
// hfRotate3DZ (printed from src/library)
fn hfi_rotate3d_z(p0: u32, p0_len: u32, p1: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_at(p0, p0_len, 0u);
    let v2 = hfi_at(p0, p0_len, 1u);
    let v3 = hfi_at(p0, p0_len, 2u);
    let v4 = hfi_cos(p1);
    let v5 = hfi_sin(p1);
    let v6 = hfi_mul(v1, v4);
    let v7 = hfi_mul(v2, v5);
    let v8 = hfi_add(v6, v7);
    let v9 = hfi_neg(v1);
    let v10 = hfi_mul(v9, v5);
    let v11 = hfi_mul(v2, v4);
    let v12 = hfi_add(v10, v11);
    hfi_set(p0, p0_len, 0u, v8);
    hfi_set(p0, p0_len, 1u, v12);
    hfi_set(p0, p0_len, 2u, v3);
    return vec2<f32>(1.0, 1.0);
}
// hfTwistZ (printed from src/library)
fn hfi_twist_z(p0: u32, p0_len: u32, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>) -> vec2<f32> {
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
    let v11 = hfi_cos(v10);
    let v12 = hfi_sin(v10);
    let v13 = hfi_mul(v1, v11);
    let v14 = hfi_mul(v2, v12);
    let v15 = hfi_add(v13, v14);
    let v16 = hfi_neg(v1);
    let v17 = hfi_mul(v16, v12);
    let v18 = hfi_mul(v2, v11);
    let v19 = hfi_add(v17, v18);
    hfi_set(p0, p0_len, 0u, v15);
    hfi_set(p0, p0_len, 1u, v19);
    hfi_set(p0, p0_len, 2u, v3);
    return vec2<f32>(1.0, 1.0);
}
// object twisted
fn hfi_obj0() -> vec2<f32> {
    for (var i = 5u; i < 14u; i++) { hfi_mem[i] = hfi_nan(); }
    var v0_q: vec2<f32> = hfi_nan();
    let t0: vec2<f32> = hfi_mem[0u];
    hfi_mem[5u] = t0;
    let t1: vec2<f32> = hfi_mem[1u];
    hfi_mem[6u] = t1;
    let t2: vec2<f32> = hfi_mem[2u];
    hfi_mem[7u] = t2;
    let t3: vec2<f32> = hfi_twist_z(5u, 3u, vec2<f32>(0.5, 0.5), vec2<f32>(5.5, 5.5), vec2<f32>(0.0, 0.0), vec2<f32>(3.141593, 3.1415932));
    v0_q = t3;
    let t4: vec2<f32> = hfi_mem[5u];
    hfi_mem[8u] = t4;
    let t5: vec2<f32> = hfi_mem[6u];
    hfi_mem[9u] = t5;
    let t6: vec2<f32> = hfi_mem[7u];
    hfi_mem[10u] = t6;
    let t7: vec2<f32> = hfi_rotate3d_z(8u, 3u, vec2<f32>(0.78539795, 0.785398));
    v0_q = t7;
    hfi_mem[11u] = vec2<f32>((-0.6), (-0.59999996));
    hfi_mem[12u] = vec2<f32>((-0.6), (-0.59999996));
    hfi_mem[13u] = vec2<f32>(0.39999998, 0.4);
    let t8: vec2<f32> = hfi_block(8u, 3u, 11u, 3u, vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2), vec2<f32>(5.2, 5.2000003));
    let t9: vec2<f32> = hfi_block(5u, 3u, 11u, 3u, vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2), vec2<f32>(5.2, 5.2000003));
    let t10: vec2<f32> = hfi_union(t9, t8);
    let v1_shaft: vec2<f32> = t10;
    hfi_mem[11u] = vec2<f32>((-1.3000001), (-1.3));
    hfi_mem[12u] = vec2<f32>((-1.3000001), (-1.3));
    hfi_mem[13u] = vec2<f32>(0.0, 0.0);
    let t11: vec2<f32> = hfi_block(0u, 3u, 11u, 3u, vec2<f32>(2.6, 2.6000001), vec2<f32>(2.6, 2.6000001), vec2<f32>(0.5, 0.5));
    let v2_plinth: vec2<f32> = t11;
    hfi_mem[11u] = vec2<f32>((-1.1), (-1.0999999));
    hfi_mem[12u] = vec2<f32>((-1.1), (-1.0999999));
    hfi_mem[13u] = vec2<f32>(5.5, 5.5);
    let t12: vec2<f32> = hfi_block(0u, 3u, 11u, 3u, vec2<f32>(2.1999998, 2.2), vec2<f32>(2.1999998, 2.2), vec2<f32>(0.5, 0.5));
    let v3_capital: vec2<f32> = t12;
    let t13: vec2<f32> = hfi_union(v2_plinth, v1_shaft);
    let t14: vec2<f32> = hfi_union(t13, v3_capital);
    return t14;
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
// hfRotate3DZ (printed from src/library)
fn hfd_rotate3d_z(p0: u32, p0_len: u32, p1: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_at(p0, p0_len, 0u);
    let v2 = hfd_at(p0, p0_len, 1u);
    let v3 = hfd_at(p0, p0_len, 2u);
    let v4 = hfd_cos(p1);
    let v5 = hfd_sin(p1);
    let v6 = hfd_mul(v1, v4);
    let v7 = hfd_mul(v2, v5);
    let v8 = hfd_add(v6, v7);
    let v9 = hfd_neg(v1);
    let v10 = hfd_mul(v9, v5);
    let v11 = hfd_mul(v2, v4);
    let v12 = hfd_add(v10, v11);
    hfd_set(p0, p0_len, 0u, v8);
    hfd_set(p0, p0_len, 1u, v12);
    hfd_set(p0, p0_len, 2u, v3);
    return hfd_lit(1.0, 1.0);
}
// hfTwistZ (printed from src/library)
fn hfd_twist_z(p0: u32, p0_len: u32, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>) -> vec4<f32> {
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
    let v11 = hfd_cos(v10);
    let v12 = hfd_sin(v10);
    let v13 = hfd_mul(v1, v11);
    let v14 = hfd_mul(v2, v12);
    let v15 = hfd_add(v13, v14);
    let v16 = hfd_neg(v1);
    let v17 = hfd_mul(v16, v12);
    let v18 = hfd_mul(v2, v11);
    let v19 = hfd_add(v17, v18);
    hfd_set(p0, p0_len, 0u, v15);
    hfd_set(p0, p0_len, 1u, v19);
    hfd_set(p0, p0_len, 2u, v3);
    return hfd_lit(1.0, 1.0);
}
// object twisted
fn hfd_obj0() -> vec4<f32> {
    for (var i = 5u; i < 14u; i++) { hfd_mem[i] = hfd_nan(); }
    var v0_q: vec4<f32> = hfd_nan();
    let t0: vec4<f32> = hfd_mem[0u];
    hfd_mem[5u] = t0;
    let t1: vec4<f32> = hfd_mem[1u];
    hfd_mem[6u] = t1;
    let t2: vec4<f32> = hfd_mem[2u];
    hfd_mem[7u] = t2;
    let t3: vec4<f32> = hfd_twist_z(5u, 3u, hfd_lit(0.5, 0.5), hfd_lit(5.5, 5.5), hfd_lit(0.0, 0.0), hfd_lit(3.141593, 3.1415932));
    v0_q = t3;
    let t4: vec4<f32> = hfd_mem[5u];
    hfd_mem[8u] = t4;
    let t5: vec4<f32> = hfd_mem[6u];
    hfd_mem[9u] = t5;
    let t6: vec4<f32> = hfd_mem[7u];
    hfd_mem[10u] = t6;
    let t7: vec4<f32> = hfd_rotate3d_z(8u, 3u, hfd_lit(0.78539795, 0.785398));
    v0_q = t7;
    hfd_mem[11u] = hfd_lit((-0.6), (-0.59999996));
    hfd_mem[12u] = hfd_lit((-0.6), (-0.59999996));
    hfd_mem[13u] = hfd_lit(0.39999998, 0.4);
    let t8: vec4<f32> = hfd_block(8u, 3u, 11u, 3u, hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2), hfd_lit(5.2, 5.2000003));
    let t9: vec4<f32> = hfd_block(5u, 3u, 11u, 3u, hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2), hfd_lit(5.2, 5.2000003));
    let t10: vec4<f32> = hfd_union(t9, t8);
    let v1_shaft: vec4<f32> = t10;
    hfd_mem[11u] = hfd_lit((-1.3000001), (-1.3));
    hfd_mem[12u] = hfd_lit((-1.3000001), (-1.3));
    hfd_mem[13u] = hfd_lit(0.0, 0.0);
    let t11: vec4<f32> = hfd_block(0u, 3u, 11u, 3u, hfd_lit(2.6, 2.6000001), hfd_lit(2.6, 2.6000001), hfd_lit(0.5, 0.5));
    let v2_plinth: vec4<f32> = t11;
    hfd_mem[11u] = hfd_lit((-1.1), (-1.0999999));
    hfd_mem[12u] = hfd_lit((-1.1), (-1.0999999));
    hfd_mem[13u] = hfd_lit(5.5, 5.5);
    let t12: vec4<f32> = hfd_block(0u, 3u, 11u, 3u, hfd_lit(2.1999998, 2.2), hfd_lit(2.1999998, 2.2), hfd_lit(0.5, 0.5));
    let v3_capital: vec4<f32> = t12;
    let t13: vec4<f32> = hfd_union(v2_plinth, v1_shaft);
    let t14: vec4<f32> = hfd_union(t13, v3_capital);
    return t14;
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

