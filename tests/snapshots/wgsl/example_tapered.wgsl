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

