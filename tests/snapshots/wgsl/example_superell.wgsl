const HF_MEM_SIZE: u32 = 8u;
// (shaders/prelude.wgsl)
// f32/WGSL: C `pow` for a base >= 0. WGSL's pow is undefined for a zero base with an exponent <= 0, and
// a driver may lose a NaN in it; C gives pow(x, 0) = 1 and pow(1, y) = 1 (any x, y, NaN included),
// NaN for any other NaN, pow(0, e > 0) = 0 and pow(0, e < 0) = +inf.
fn hf_lib_pow(b: f32, e: f32) -> f32 {
    if e == 0.0 || b == 1.0 {
        return 1.0;
    }
    if hf_is_nan(b) || hf_is_nan(e) {
        return hf_nan_v;
    }
    if b == 0.0 {
        if e > 0.0 {
            return 0.0;
        }
        return hf_inf();
    }
    return pow(b, e);
}
// hfSuperell (printed from src/library)
fn hf_superell(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: f32, p3: f32, p4: f32, p5: f32, p6: f32) -> f32 {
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
    let v13 = abs(p5);
    let v14 = v13 < 1e-6;
    let v15 = v12 || v14;
    let v16 = abs(p6);
    let v17 = v16 < 1e-6;
    let v18 = v15 || v17;
    let v19 = !v18;
    let v20 = v1 && v19;
    let v21 = hf_at(p1, p1_len, 0u);
    let v22 = hf_at(p1, p1_len, 1u);
    let v23 = hf_at(p1, p1_len, 2u);
    let v24 = v2 - v21;
    let v25 = v3 - v22;
    let v26 = v4 - v23;
    let v27 = v24 / p2;
    let v28 = v25 / p3;
    let v29 = v26 / p4;
    let v30 = 2.0 / p6;
    let v31 = abs(v27);
    let v32 = hf_lib_pow(v31, v30);
    let v33 = abs(v28);
    let v34 = hf_lib_pow(v33, v30);
    let v35 = v32 + v34;
    let v36 = p6 / p5;
    let v37 = hf_lib_pow(v35, v36);
    let v38 = 1.0 - v37;
    let v39 = abs(v29);
    let v40 = 2.0 / p5;
    let v41 = hf_lib_pow(v39, v40);
    let v42 = v38 - v41;
    let v43 = select((-1111111100000.0), v42, v20);
    return v43;
}
// object superell
fn hf_obj0() -> f32 {
    hf_mem[5u] = (-6.0);
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t0: f32 = hf_superell(0u, 3u, 5u, 3u, 1.2, 1.2, 1.2, 0.2, 0.2);
    let v0_box: f32 = t0;
    hf_mem[5u] = (-3.0);
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t1: f32 = hf_superell(0u, 3u, 5u, 3u, 1.2, 1.2, 0.8, 1.0, 0.2);
    let v1_cushion: f32 = t1;
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t2: f32 = hf_superell(0u, 3u, 5u, 3u, 1.2, 1.0, 1.3, 1.0, 1.0);
    let v2_egg: f32 = t2;
    hf_mem[5u] = 3.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t3: f32 = hf_superell(0u, 3u, 5u, 3u, 1.3, 1.3, 1.3, 2.0, 2.0);
    let v3_octa: f32 = t3;
    hf_mem[5u] = 6.0;
    hf_mem[6u] = 0.0;
    hf_mem[7u] = 0.0;
    let t4: f32 = hf_superell(0u, 3u, 5u, 3u, 1.3, 1.3, 1.3, 3.0, 3.0);
    let v4_star: f32 = t4;
    let t5: f32 = hf_union(v0_box, v1_cushion);
    let t6: f32 = hf_union(t5, v2_egg);
    let t7: f32 = hf_union(t6, v3_octa);
    let t8: f32 = hf_union(t7, v4_star);
    return t8;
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
// hfSuperell (printed from src/library)
fn hfi_superell(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>, p4: vec2<f32>, p5: vec2<f32>, p6: vec2<f32>) -> vec2<f32> {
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
    let v13 = hfi_abs(p5);
    let v14 = hfi_lt(v13, vec2<f32>(1e-6, 1.0000001e-6));
    let v15 = hfi_or(v12, v14);
    let v16 = hfi_abs(p6);
    let v17 = hfi_lt(v16, vec2<f32>(1e-6, 1.0000001e-6));
    let v18 = hfi_or(v15, v17);
    let v19 = hfi_not(v18);
    let v20 = hfi_and(v1, v19);
    let v21 = hfi_at(p1, p1_len, 0u);
    let v22 = hfi_at(p1, p1_len, 1u);
    let v23 = hfi_at(p1, p1_len, 2u);
    let v24 = hfi_sub(v2, v21);
    let v25 = hfi_sub(v3, v22);
    let v26 = hfi_sub(v4, v23);
    let v27 = hfi_div(v24, p2);
    let v28 = hfi_div(v25, p3);
    let v29 = hfi_div(v26, p4);
    let v30 = hfi_div(vec2<f32>(2.0, 2.0), p6);
    let v31 = hfi_abs(v27);
    let v32 = hfi_powf(v31, v30);
    let v33 = hfi_abs(v28);
    let v34 = hfi_powf(v33, v30);
    let v35 = hfi_add(v32, v34);
    let v36 = hfi_div(p6, p5);
    let v37 = hfi_powf(v35, v36);
    let v38 = hfi_sub(vec2<f32>(1.0, 1.0), v37);
    let v39 = hfi_abs(v29);
    let v40 = hfi_div(vec2<f32>(2.0, 2.0), p5);
    let v41 = hfi_powf(v39, v40);
    let v42 = hfi_sub(v38, v41);
    let v43 = hfi_select(v20, v42, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v43;
}
// object superell
fn hfi_obj0() -> vec2<f32> {
    hfi_mem[5u] = vec2<f32>((-6.0), (-6.0));
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_superell(0u, 3u, 5u, 3u, vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2), vec2<f32>(0.19999999, 0.2), vec2<f32>(0.19999999, 0.2));
    let v0_box: vec2<f32> = t0;
    hfi_mem[5u] = vec2<f32>((-3.0), (-3.0));
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t1: vec2<f32> = hfi_superell(0u, 3u, 5u, 3u, vec2<f32>(1.1999999, 1.2), vec2<f32>(1.1999999, 1.2), vec2<f32>(0.79999995, 0.8), vec2<f32>(1.0, 1.0), vec2<f32>(0.19999999, 0.2));
    let v1_cushion: vec2<f32> = t1;
    hfi_mem[5u] = vec2<f32>(0.0, 0.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t2: vec2<f32> = hfi_superell(0u, 3u, 5u, 3u, vec2<f32>(1.1999999, 1.2), vec2<f32>(1.0, 1.0), vec2<f32>(1.3, 1.3000001), vec2<f32>(1.0, 1.0), vec2<f32>(1.0, 1.0));
    let v2_egg: vec2<f32> = t2;
    hfi_mem[5u] = vec2<f32>(3.0, 3.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t3: vec2<f32> = hfi_superell(0u, 3u, 5u, 3u, vec2<f32>(1.3, 1.3000001), vec2<f32>(1.3, 1.3000001), vec2<f32>(1.3, 1.3000001), vec2<f32>(2.0, 2.0), vec2<f32>(2.0, 2.0));
    let v3_octa: vec2<f32> = t3;
    hfi_mem[5u] = vec2<f32>(6.0, 6.0);
    hfi_mem[6u] = vec2<f32>(0.0, 0.0);
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    let t4: vec2<f32> = hfi_superell(0u, 3u, 5u, 3u, vec2<f32>(1.3, 1.3000001), vec2<f32>(1.3, 1.3000001), vec2<f32>(1.3, 1.3000001), vec2<f32>(3.0, 3.0), vec2<f32>(3.0, 3.0));
    let v4_star: vec2<f32> = t4;
    let t5: vec2<f32> = hfi_union(v0_box, v1_cushion);
    let t6: vec2<f32> = hfi_union(t5, v2_egg);
    let t7: vec2<f32> = hfi_union(t6, v3_octa);
    let t8: vec2<f32> = hfi_union(t7, v4_star);
    return t8;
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
// hfSuperell (printed from src/library)
fn hfd_superell(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>, p4: vec4<f32>, p5: vec4<f32>, p6: vec4<f32>) -> vec4<f32> {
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
    let v13 = hfd_abs(p5);
    let v14 = hfd_lt(v13, hfd_lit(1e-6, 1.0000001e-6));
    let v15 = hfd_or(v12, v14);
    let v16 = hfd_abs(p6);
    let v17 = hfd_lt(v16, hfd_lit(1e-6, 1.0000001e-6));
    let v18 = hfd_or(v15, v17);
    let v19 = hfd_not(v18);
    let v20 = hfd_and(v1, v19);
    let v21 = hfd_at(p1, p1_len, 0u);
    let v22 = hfd_at(p1, p1_len, 1u);
    let v23 = hfd_at(p1, p1_len, 2u);
    let v24 = hfd_sub(v2, v21);
    let v25 = hfd_sub(v3, v22);
    let v26 = hfd_sub(v4, v23);
    let v27 = hfd_div(v24, p2);
    let v28 = hfd_div(v25, p3);
    let v29 = hfd_div(v26, p4);
    let v30 = hfd_div(hfd_lit(2.0, 2.0), p6);
    let v31 = hfd_abs(v27);
    let v32 = hfd_powf(v31, v30);
    let v33 = hfd_abs(v28);
    let v34 = hfd_powf(v33, v30);
    let v35 = hfd_add(v32, v34);
    let v36 = hfd_div(p6, p5);
    let v37 = hfd_powf(v35, v36);
    let v38 = hfd_sub(hfd_lit(1.0, 1.0), v37);
    let v39 = hfd_abs(v29);
    let v40 = hfd_div(hfd_lit(2.0, 2.0), p5);
    let v41 = hfd_powf(v39, v40);
    let v42 = hfd_sub(v38, v41);
    let v43 = hfd_select(v20, v42, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v43;
}
// object superell
fn hfd_obj0() -> vec4<f32> {
    hfd_mem[5u] = hfd_lit((-6.0), (-6.0));
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_superell(0u, 3u, 5u, 3u, hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2), hfd_lit(0.19999999, 0.2), hfd_lit(0.19999999, 0.2));
    let v0_box: vec4<f32> = t0;
    hfd_mem[5u] = hfd_lit((-3.0), (-3.0));
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t1: vec4<f32> = hfd_superell(0u, 3u, 5u, 3u, hfd_lit(1.1999999, 1.2), hfd_lit(1.1999999, 1.2), hfd_lit(0.79999995, 0.8), hfd_lit(1.0, 1.0), hfd_lit(0.19999999, 0.2));
    let v1_cushion: vec4<f32> = t1;
    hfd_mem[5u] = hfd_lit(0.0, 0.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t2: vec4<f32> = hfd_superell(0u, 3u, 5u, 3u, hfd_lit(1.1999999, 1.2), hfd_lit(1.0, 1.0), hfd_lit(1.3, 1.3000001), hfd_lit(1.0, 1.0), hfd_lit(1.0, 1.0));
    let v2_egg: vec4<f32> = t2;
    hfd_mem[5u] = hfd_lit(3.0, 3.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t3: vec4<f32> = hfd_superell(0u, 3u, 5u, 3u, hfd_lit(1.3, 1.3000001), hfd_lit(1.3, 1.3000001), hfd_lit(1.3, 1.3000001), hfd_lit(2.0, 2.0), hfd_lit(2.0, 2.0));
    let v3_octa: vec4<f32> = t3;
    hfd_mem[5u] = hfd_lit(6.0, 6.0);
    hfd_mem[6u] = hfd_lit(0.0, 0.0);
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    let t4: vec4<f32> = hfd_superell(0u, 3u, 5u, 3u, hfd_lit(1.3, 1.3000001), hfd_lit(1.3, 1.3000001), hfd_lit(1.3, 1.3000001), hfd_lit(3.0, 3.0), hfd_lit(3.0, 3.0));
    let v4_star: vec4<f32> = t4;
    let t5: vec4<f32> = hfd_union(v0_box, v1_cushion);
    let t6: vec4<f32> = hfd_union(t5, v2_egg);
    let t7: vec4<f32> = hfd_union(t6, v3_octa);
    let t8: vec4<f32> = hfd_union(t7, v4_star);
    return t8;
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

