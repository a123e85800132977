const HF_MEM_SIZE: u32 = 14u;
// (shaders/prelude.wgsl)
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
// object nut
fn hf_obj0() -> f32 {
    for (var i = 5u; i < 14u; i++) { hf_mem[i] = hf_nan(); }
    var v0_w: f32 = hf_nan();
    var v1_h: f32 = hf_nan();
    v0_w = 3.5;
    let t0: f32 = hf_mem[3u];
    let t1: f32 = hf_bool(t0 > 0.0);
    if hf_truth(t1) {
        let t2: f32 = hf_mem[3u];
        v0_w = t2;
    }
    let t3: f32 = 0.45 * v0_w;
    v1_h = t3;
    let t4: f32 = hf_nan();
    let t5: f32 = hf_bool(t4 > 0.0);
    if hf_truth(t5) {
        let t6: f32 = hf_nan();
        v1_h = t6;
    }
    let t7: f32 = v0_w / 2.0;
    let v2_f: f32 = t7;
    let t8: f32 = hf_mem[0u];
    let v3_u: f32 = t8;
    let t9: f32 = hf_mem[1u];
    let t10: f32 = 0.8660254 * t9;
    let t11: f32 = hf_mem[0u];
    let t12: f32 = 0.5 * t11;
    let t13: f32 = t12 + t10;
    let v4_v: f32 = t13;
    let t14: f32 = hf_mem[1u];
    let t15: f32 = 0.8660254 * t14;
    let t16: f32 = hf_mem[0u];
    let t17: f32 = 0.5 * t16;
    let t18: f32 = t17 - t15;
    let v5_q: f32 = t18;
    let t19: f32 = hf_mem[2u];
    let t20: f32 = v1_h - t19;
    let t21: f32 = hf_mem[2u];
    let t22: f32 = hf_inter(t21, t20);
    let t23: f32 = v5_q * v5_q;
    let t24: f32 = v2_f * v2_f;
    let t25: f32 = t24 - t23;
    let t26: f32 = v4_v * v4_v;
    let t27: f32 = v2_f * v2_f;
    let t28: f32 = t27 - t26;
    let t29: f32 = v3_u * v3_u;
    let t30: f32 = v2_f * v2_f;
    let t31: f32 = t30 - t29;
    let t32: f32 = hf_inter(t31, t28);
    let t33: f32 = hf_inter(t32, t25);
    let t34: f32 = hf_inter(t33, t22);
    let v6_hex: f32 = t34;
    hf_mem[8u] = 0.0;
    hf_mem[9u] = 0.0;
    hf_mem[10u] = 0.0;
    let t35: f32 = v1_h + v2_f;
    hf_mem[10u] = t35;
    hf_mem[11u] = 0.0;
    hf_mem[12u] = 0.0;
    hf_mem[13u] = 0.0;
    let t36: f32 = 0.0 - v2_f;
    hf_mem[13u] = t36;
    let t37: f32 = hf_mem[2u];
    let t38: f32 = hf_cone_z(0u, 3u, 11u, 3u, 1.0);
    let t39: f32 = hf_inter(t38, t37);
    let t40: f32 = hf_mem[2u];
    let t41: f32 = v1_h - t40;
    let t42: f32 = hf_cone_z(0u, 3u, 8u, 3u, 1.0);
    let t43: f32 = hf_inter(t42, t41);
    let t44: f32 = hf_inter(t43, t39);
    let v7_cham: f32 = t44;
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t45: f32 = 0.12 * v0_w;
    let v8_p: f32 = t45;
    let t46: f32 = hf_mem[0u];
    let t47: f32 = hf_mem[1u];
    let t48: f32 = hf_atan2(t47, t46);
    let t49: f32 = hf_mem[2u];
    let t50: f32 = 2.0 * 3.1415927;
    let t51: f32 = t50 * t49;
    let t52: f32 = t51 / v8_p;
    let t53: f32 = t52 + t48;
    let t54: f32 = sin(t53);
    let t55: f32 = 0.025 * v0_w;
    let t56: f32 = t55 * t54;
    let t57: f32 = 0.3 * v0_w;
    let t58: f32 = t57 + t56;
    let v9_r: f32 = t58;
    let t59: f32 = hf_mem[1u];
    let t60: f32 = hf_mem[1u];
    let t61: f32 = t60 * t59;
    let t62: f32 = hf_mem[0u];
    let t63: f32 = hf_mem[0u];
    let t64: f32 = t63 * t62;
    let t65: f32 = v9_r * v9_r;
    let t66: f32 = t65 - t64;
    let t67: f32 = t66 - t61;
    let v10_hole: f32 = t67;
    let t68: f32 = 0.35 * v0_w;
    let t69: f32 = v1_h - t68;
    hf_mem[10u] = t69;
    let t70: f32 = 0.35 * v0_w;
    hf_mem[13u] = t70;
    let t71: f32 = hf_mem[2u];
    let t72: f32 = 0.35 * v0_w;
    let t73: f32 = t72 - t71;
    let t74: f32 = hf_cone_z(0u, 3u, 11u, 3u, 1.0);
    let t75: f32 = hf_inter(t74, t73);
    let t76: f32 = 0.35 * v0_w;
    let t77: f32 = v1_h - t76;
    let t78: f32 = hf_mem[2u];
    let t79: f32 = t78 - t77;
    let t80: f32 = hf_cone_z(0u, 3u, 8u, 3u, 1.0);
    let t81: f32 = hf_inter(t80, t79);
    let t82: f32 = hf_union(t81, t75);
    let v11_sink: f32 = t82;
    let t83: f32 = hf_union(v10_hole, v11_sink);
    let t84: f32 = hf_inter(v6_hex, v7_cham);
    let t85: f32 = hf_diff(t84, t83);
    return t85;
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
// object nut
fn hfi_obj0() -> vec2<f32> {
    for (var i = 5u; i < 14u; i++) { hfi_mem[i] = hfi_nan(); }
    var v0_w: vec2<f32> = hfi_nan();
    var v1_h: vec2<f32> = hfi_nan();
    v0_w = vec2<f32>(3.5, 3.5);
    let t0: vec2<f32> = hfi_mem[3u];
    let t1: vec2<f32> = hfi_value(hfi_cmp(hfi_lt(vec2<f32>(0.0, 0.0), t0), t0, vec2<f32>(0.0, 0.0)));
    let hf_c0 = hfi_truth(t1);
    let hf_s0_0 = v0_w;
    if hf_c0 != 0u {
        let t2: vec2<f32> = hfi_mem[3u];
        v0_w = t2;
    }
    if hf_c0 == 2u { v0_w = hfi_hull(v0_w, hf_s0_0); }
    let t3: vec2<f32> = hfi_mul(vec2<f32>(0.45, 0.45000002), v0_w);
    v1_h = t3;
    let t4: vec2<f32> = hfi_nan();
    let t5: vec2<f32> = hfi_value(hfi_cmp(hfi_lt(vec2<f32>(0.0, 0.0), t4), t4, vec2<f32>(0.0, 0.0)));
    let hf_c1 = hfi_truth(t5);
    let hf_s1_1 = v1_h;
    if hf_c1 != 0u {
        let t6: vec2<f32> = hfi_nan();
        v1_h = t6;
    }
    if hf_c1 == 2u { v1_h = hfi_hull(v1_h, hf_s1_1); }
    let t7: vec2<f32> = hfi_div(v0_w, vec2<f32>(2.0, 2.0));
    let v2_f: vec2<f32> = t7;
    let t8: vec2<f32> = hfi_mem[0u];
    let v3_u: vec2<f32> = t8;
    let t9: vec2<f32> = hfi_mem[1u];
    let t10: vec2<f32> = hfi_mul(vec2<f32>(0.8660254, 0.86602545), t9);
    let t11: vec2<f32> = hfi_mem[0u];
    let t12: vec2<f32> = hfi_mul(vec2<f32>(0.5, 0.5), t11);
    let t13: vec2<f32> = hfi_add(t12, t10);
    let v4_v: vec2<f32> = t13;
    let t14: vec2<f32> = hfi_mem[1u];
    let t15: vec2<f32> = hfi_mul(vec2<f32>(0.8660254, 0.86602545), t14);
    let t16: vec2<f32> = hfi_mem[0u];
    let t17: vec2<f32> = hfi_mul(vec2<f32>(0.5, 0.5), t16);
    let t18: vec2<f32> = hfi_sub(t17, t15);
    let v5_q: vec2<f32> = t18;
    let t19: vec2<f32> = hfi_mem[2u];
    let t20: vec2<f32> = hfi_sub(v1_h, t19);
    let t21: vec2<f32> = hfi_mem[2u];
    let t22: vec2<f32> = hfi_inter(t21, t20);
    let t23: vec2<f32> = hfi_sqr(v5_q);
    let t24: vec2<f32> = hfi_sqr(v2_f);
    let t25: vec2<f32> = hfi_sub(t24, t23);
    let t26: vec2<f32> = hfi_sqr(v4_v);
    let t27: vec2<f32> = hfi_sqr(v2_f);
    let t28: vec2<f32> = hfi_sub(t27, t26);
    let t29: vec2<f32> = hfi_sqr(v3_u);
    let t30: vec2<f32> = hfi_sqr(v2_f);
    let t31: vec2<f32> = hfi_sub(t30, t29);
    let t32: vec2<f32> = hfi_inter(t31, t28);
    let t33: vec2<f32> = hfi_inter(t32, t25);
    let t34: vec2<f32> = hfi_inter(t33, t22);
    let v6_hex: vec2<f32> = t34;
    hfi_mem[8u] = vec2<f32>(0.0, 0.0);
    hfi_mem[9u] = vec2<f32>(0.0, 0.0);
    hfi_mem[10u] = vec2<f32>(0.0, 0.0);
    let t35: vec2<f32> = hfi_add(v1_h, v2_f);
    hfi_mem[10u] = t35;
    hfi_mem[11u] = vec2<f32>(0.0, 0.0);
    hfi_mem[12u] = vec2<f32>(0.0, 0.0);
    hfi_mem[13u] = vec2<f32>(0.0, 0.0);
    let t36: vec2<f32> = hfi_sub(vec2<f32>(0.0, 0.0), v2_f);
    hfi_mem[13u] = t36;
    let t37: vec2<f32> = hfi_mem[2u];
    let t38: vec2<f32> = hfi_cone_z(0u, 3u, 11u, 3u, vec2<f32>(1.0, 1.0));
    let t39: vec2<f32> = hfi_inter(t38, t37);
    let t40: vec2<f32> = hfi_mem[2u];
    let t41: vec2<f32> = hfi_sub(v1_h, t40);
    let t42: vec2<f32> = hfi_cone_z(0u, 3u, 8u, 3u, vec2<f32>(1.0, 1.0));
    let t43: vec2<f32> = hfi_inter(t42, t41);
    let t44: vec2<f32> = hfi_inter(t43, t39);
    let v7_cham: vec2<f32> = t44;
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t45: vec2<f32> = hfi_mul(vec2<f32>(0.12, 0.120000005), v0_w);
    let v8_p: vec2<f32> = t45;
    let t46: vec2<f32> = hfi_mem[0u];
    let t47: vec2<f32> = hfi_mem[1u];
    let t48: vec2<f32> = hfi_atan2(t47, t46);
    let t49: vec2<f32> = hfi_mem[2u];
    let t50: vec2<f32> = hfi_mul(vec2<f32>(2.0, 2.0), vec2<f32>(3.1415925, 3.1415927));
    let t51: vec2<f32> = hfi_mul(t50, t49);
    let t52: vec2<f32> = hfi_div(t51, v8_p);
    let t53: vec2<f32> = hfi_add(t52, t48);
    let t54: vec2<f32> = hfi_sin(t53);
    let t55: vec2<f32> = hfi_mul(vec2<f32>(0.024999999, 0.025), v0_w);
    let t56: vec2<f32> = hfi_mul(t55, t54);
    let t57: vec2<f32> = hfi_mul(vec2<f32>(0.29999998, 0.3), v0_w);
    let t58: vec2<f32> = hfi_add(t57, t56);
    let v9_r: vec2<f32> = t58;
    let t59: vec2<f32> = hfi_mem[1u];
    let t60: vec2<f32> = hfi_mem[1u];
    let t61: vec2<f32> = hfi_mul(t60, t59);
    let t62: vec2<f32> = hfi_mem[0u];
    let t63: vec2<f32> = hfi_mem[0u];
    let t64: vec2<f32> = hfi_mul(t63, t62);
    let t65: vec2<f32> = hfi_sqr(v9_r);
    let t66: vec2<f32> = hfi_sub(t65, t64);
    let t67: vec2<f32> = hfi_sub(t66, t61);
    let v10_hole: vec2<f32> = t67;
    let t68: vec2<f32> = hfi_mul(vec2<f32>(0.35, 0.35000002), v0_w);
    let t69: vec2<f32> = hfi_sub(v1_h, t68);
    hfi_mem[10u] = t69;
    let t70: vec2<f32> = hfi_mul(vec2<f32>(0.35, 0.35000002), v0_w);
    hfi_mem[13u] = t70;
    let t71: vec2<f32> = hfi_mem[2u];
    let t72: vec2<f32> = hfi_mul(vec2<f32>(0.35, 0.35000002), v0_w);
    let t73: vec2<f32> = hfi_sub(t72, t71);
    let t74: vec2<f32> = hfi_cone_z(0u, 3u, 11u, 3u, vec2<f32>(1.0, 1.0));
    let t75: vec2<f32> = hfi_inter(t74, t73);
    let t76: vec2<f32> = hfi_mul(vec2<f32>(0.35, 0.35000002), v0_w);
    let t77: vec2<f32> = hfi_sub(v1_h, t76);
    let t78: vec2<f32> = hfi_mem[2u];
    let t79: vec2<f32> = hfi_sub(t78, t77);
    let t80: vec2<f32> = hfi_cone_z(0u, 3u, 8u, 3u, vec2<f32>(1.0, 1.0));
    let t81: vec2<f32> = hfi_inter(t80, t79);
    let t82: vec2<f32> = hfi_union(t81, t75);
    let v11_sink: vec2<f32> = t82;
    let t83: vec2<f32> = hfi_union(v10_hole, v11_sink);
    let t84: vec2<f32> = hfi_inter(v6_hex, v7_cham);
    let t85: vec2<f32> = hfi_diff(t84, t83);
    return t85;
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
// object nut
fn hfd_obj0() -> vec4<f32> {
    for (var i = 5u; i < 14u; i++) { hfd_mem[i] = hfd_nan(); }
    var v0_w: vec4<f32> = hfd_nan();
    var v1_h: vec4<f32> = hfd_nan();
    v0_w = hfd_lit(3.5, 3.5);
    let t0: vec4<f32> = hfd_mem[3u];
    let t1: vec4<f32> = hfd_value(hfd_cmp(hfd_lt(hfd_lit(0.0, 0.0), t0), t0, hfd_lit(0.0, 0.0)));
    let hf_c0 = hfd_truth(t1);
    let hf_s0_0 = v0_w;
    if hf_c0 != 0u {
        let t2: vec4<f32> = hfd_mem[3u];
        v0_w = t2;
    }
    if hf_c0 == 2u { v0_w = hfd_hull(v0_w, hf_s0_0); }
    let t3: vec4<f32> = hfd_mul(hfd_lit(0.45, 0.45000002), v0_w);
    v1_h = t3;
    let t4: vec4<f32> = hfd_nan();
    let t5: vec4<f32> = hfd_value(hfd_cmp(hfd_lt(hfd_lit(0.0, 0.0), t4), t4, hfd_lit(0.0, 0.0)));
    let hf_c1 = hfd_truth(t5);
    let hf_s1_1 = v1_h;
    if hf_c1 != 0u {
        let t6: vec4<f32> = hfd_nan();
        v1_h = t6;
    }
    if hf_c1 == 2u { v1_h = hfd_hull(v1_h, hf_s1_1); }
    let t7: vec4<f32> = hfd_div(v0_w, hfd_lit(2.0, 2.0));
    let v2_f: vec4<f32> = t7;
    let t8: vec4<f32> = hfd_mem[0u];
    let v3_u: vec4<f32> = t8;
    let t9: vec4<f32> = hfd_mem[1u];
    let t10: vec4<f32> = hfd_mul(hfd_lit(0.8660254, 0.86602545), t9);
    let t11: vec4<f32> = hfd_mem[0u];
    let t12: vec4<f32> = hfd_mul(hfd_lit(0.5, 0.5), t11);
    let t13: vec4<f32> = hfd_add(t12, t10);
    let v4_v: vec4<f32> = t13;
    let t14: vec4<f32> = hfd_mem[1u];
    let t15: vec4<f32> = hfd_mul(hfd_lit(0.8660254, 0.86602545), t14);
    let t16: vec4<f32> = hfd_mem[0u];
    let t17: vec4<f32> = hfd_mul(hfd_lit(0.5, 0.5), t16);
    let t18: vec4<f32> = hfd_sub(t17, t15);
    let v5_q: vec4<f32> = t18;
    let t19: vec4<f32> = hfd_mem[2u];
    let t20: vec4<f32> = hfd_sub(v1_h, t19);
    let t21: vec4<f32> = hfd_mem[2u];
    let t22: vec4<f32> = hfd_inter(t21, t20);
    let t23: vec4<f32> = hfd_sqr(v5_q);
    let t24: vec4<f32> = hfd_sqr(v2_f);
    let t25: vec4<f32> = hfd_sub(t24, t23);
    let t26: vec4<f32> = hfd_sqr(v4_v);
    let t27: vec4<f32> = hfd_sqr(v2_f);
    let t28: vec4<f32> = hfd_sub(t27, t26);
    let t29: vec4<f32> = hfd_sqr(v3_u);
    let t30: vec4<f32> = hfd_sqr(v2_f);
    let t31: vec4<f32> = hfd_sub(t30, t29);
    let t32: vec4<f32> = hfd_inter(t31, t28);
    let t33: vec4<f32> = hfd_inter(t32, t25);
    let t34: vec4<f32> = hfd_inter(t33, t22);
    let v6_hex: vec4<f32> = t34;
    hfd_mem[8u] = hfd_lit(0.0, 0.0);
    hfd_mem[9u] = hfd_lit(0.0, 0.0);
    hfd_mem[10u] = hfd_lit(0.0, 0.0);
    let t35: vec4<f32> = hfd_add(v1_h, v2_f);
    hfd_mem[10u] = t35;
    hfd_mem[11u] = hfd_lit(0.0, 0.0);
    hfd_mem[12u] = hfd_lit(0.0, 0.0);
    hfd_mem[13u] = hfd_lit(0.0, 0.0);
    let t36: vec4<f32> = hfd_sub(hfd_lit(0.0, 0.0), v2_f);
    hfd_mem[13u] = t36;
    let t37: vec4<f32> = hfd_mem[2u];
    let t38: vec4<f32> = hfd_cone_z(0u, 3u, 11u, 3u, hfd_lit(1.0, 1.0));
    let t39: vec4<f32> = hfd_inter(t38, t37);
    let t40: vec4<f32> = hfd_mem[2u];
    let t41: vec4<f32> = hfd_sub(v1_h, t40);
    let t42: vec4<f32> = hfd_cone_z(0u, 3u, 8u, 3u, hfd_lit(1.0, 1.0));
    let t43: vec4<f32> = hfd_inter(t42, t41);
    let t44: vec4<f32> = hfd_inter(t43, t39);
    let v7_cham: vec4<f32> = t44;
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t45: vec4<f32> = hfd_mul(hfd_lit(0.12, 0.120000005), v0_w);
    let v8_p: vec4<f32> = t45;
    let t46: vec4<f32> = hfd_mem[0u];
    let t47: vec4<f32> = hfd_mem[1u];
    let t48: vec4<f32> = hfd_atan2(t47, t46);
    let t49: vec4<f32> = hfd_mem[2u];
    let t50: vec4<f32> = hfd_mul(hfd_lit(2.0, 2.0), hfd_lit(3.1415925, 3.1415927));
    let t51: vec4<f32> = hfd_mul(t50, t49);
    let t52: vec4<f32> = hfd_div(t51, v8_p);
    let t53: vec4<f32> = hfd_add(t52, t48);
    let t54: vec4<f32> = hfd_sin(t53);
    let t55: vec4<f32> = hfd_mul(hfd_lit(0.024999999, 0.025), v0_w);
    let t56: vec4<f32> = hfd_mul(t55, t54);
    let t57: vec4<f32> = hfd_mul(hfd_lit(0.29999998, 0.3), v0_w);
    let t58: vec4<f32> = hfd_add(t57, t56);
    let v9_r: vec4<f32> = t58;
    let t59: vec4<f32> = hfd_mem[1u];
    let t60: vec4<f32> = hfd_mem[1u];
    let t61: vec4<f32> = hfd_mul(t60, t59);
    let t62: vec4<f32> = hfd_mem[0u];
    let t63: vec4<f32> = hfd_mem[0u];
    let t64: vec4<f32> = hfd_mul(t63, t62);
    let t65: vec4<f32> = hfd_sqr(v9_r);
    let t66: vec4<f32> = hfd_sub(t65, t64);
    let t67: vec4<f32> = hfd_sub(t66, t61);
    let v10_hole: vec4<f32> = t67;
    let t68: vec4<f32> = hfd_mul(hfd_lit(0.35, 0.35000002), v0_w);
    let t69: vec4<f32> = hfd_sub(v1_h, t68);
    hfd_mem[10u] = t69;
    let t70: vec4<f32> = hfd_mul(hfd_lit(0.35, 0.35000002), v0_w);
    hfd_mem[13u] = t70;
    let t71: vec4<f32> = hfd_mem[2u];
    let t72: vec4<f32> = hfd_mul(hfd_lit(0.35, 0.35000002), v0_w);
    let t73: vec4<f32> = hfd_sub(t72, t71);
    let t74: vec4<f32> = hfd_cone_z(0u, 3u, 11u, 3u, hfd_lit(1.0, 1.0));
    let t75: vec4<f32> = hfd_inter(t74, t73);
    let t76: vec4<f32> = hfd_mul(hfd_lit(0.35, 0.35000002), v0_w);
    let t77: vec4<f32> = hfd_sub(v1_h, t76);
    let t78: vec4<f32> = hfd_mem[2u];
    let t79: vec4<f32> = hfd_sub(t78, t77);
    let t80: vec4<f32> = hfd_cone_z(0u, 3u, 8u, 3u, hfd_lit(1.0, 1.0));
    let t81: vec4<f32> = hfd_inter(t80, t79);
    let t82: vec4<f32> = hfd_union(t81, t75);
    let v11_sink: vec4<f32> = t82;
    let t83: vec4<f32> = hfd_union(v10_hole, v11_sink);
    let t84: vec4<f32> = hfd_inter(v6_hex, v7_cham);
    let t85: vec4<f32> = hfd_diff(t84, t83);
    return t85;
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

