const HF_MEM_SIZE: u32 = 29u;
// (shaders/prelude.wgsl)
@group(0) @binding(5) var<storage, read> hf_tables: array<f32>;
// C's conversion (int)v as a real (ATTRIBUTES.md §0): toward zero, and INT_MIN, what x86-64 gives, for
// NaN and out of range. WGSL's own conversion saturates instead.
fn hf_lib_cint(v: f32) -> f32 {
    if hf_is_nan(v) || !(v >= -2147483648.0 && v < 2147483648.0) {
        return -2147483648.0;
    }
    return trunc(v);
}
// Row trunc(v) mod 256 (two's complement) of the attribute library's Perlin tables, which lead hf_tables
// in a model that calls hfA_NoiseP or hfA_Turbulence (codegen puts them there): the unit gradient and, in
// w, the permutation.
fn hf_lib_perlin_row(v: f32) -> vec4<f32> {
    let r = 4u * (u32(i32(v)) & 255u);
    return vec4<f32>(hf_tables[r], hf_tables[r + 1u], hf_tables[r + 2u], hf_tables[r + 3u]);
}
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
// hfA_Wave (printed from src/library)
fn hf_a_wave(p0: f32, p1: f32, p2: f32, p3: f32) -> f32 {
    let v1 = p3 * p0;
    let v2 = sin(v1);
    let v3 = 1.0 + v2;
    let v4 = v3 / 2.0;
    let v5 = p1 > p2;
    let v6 = p1 - p2;
    let v7 = v4 * v6;
    let v8 = v7 + p2;
    let v9 = p2 - p1;
    let v10 = v4 * v9;
    let v11 = v10 + p1;
    let v12 = select(v11, v8, v5);
    return v12;
}
// hfA_Turbulence (printed from src/library)
fn hf_a_turbulence(p0: u32, p0_len: u32, p1: f32) -> f32 {
    let v1 = hf_at(p0, p0_len, 0u);
    let v2 = hf_at(p0, p0_len, 1u);
    let v3 = hf_at(p0, p0_len, 2u);
    var v4 = 0.0;
    var v5 = p1;
    for (var i6 = 0u; i6 < 1025u; i6++) {
        let v7 = v5 >= 1.0;
        let v8 = !v7;
        let v9 = v1 * v5;
        let v10 = v2 * v5;
        let v11 = v3 * v5;
        let v12 = v9 + 4096.0;
        let v13 = hf_lib_cint(v12);
        let v14 = v12 - v13;
        let v15 = v14 - 1.0;
        let v16 = v10 + 4096.0;
        let v17 = hf_lib_cint(v16);
        let v18 = v16 - v17;
        let v19 = v18 - 1.0;
        let v20 = v11 + 4096.0;
        let v21 = hf_lib_cint(v20);
        let v22 = v20 - v21;
        let v23 = v22 - 1.0;
        let v24 = hf_lib_perlin_row(v13).w;
        let v25 = v13 + 1.0;
        let v26 = hf_lib_perlin_row(v25).w;
        let v27 = v24 + v17;
        let v28 = hf_lib_perlin_row(v27).w;
        let v29 = v26 + v17;
        let v30 = hf_lib_perlin_row(v29).w;
        let v31 = v27 + 1.0;
        let v32 = hf_lib_perlin_row(v31).w;
        let v33 = v29 + 1.0;
        let v34 = hf_lib_perlin_row(v33).w;
        let v35 = v14 * v14;
        let v36 = 2.0 * v14;
        let v37 = 3.0 - v36;
        let v38 = v35 * v37;
        let v39 = v18 * v18;
        let v40 = 2.0 * v18;
        let v41 = 3.0 - v40;
        let v42 = v39 * v41;
        let v43 = v22 * v22;
        let v44 = 2.0 * v22;
        let v45 = 3.0 - v44;
        let v46 = v43 * v45;
        let v47 = v28 + v21;
        let v48 = hf_lib_perlin_row(v47)[0];
        let v49 = hf_lib_perlin_row(v47)[1];
        let v50 = hf_lib_perlin_row(v47)[2];
        let v51 = v14 * v48;
        let v52 = v18 * v49;
        let v53 = v51 + v52;
        let v54 = v22 * v50;
        let v55 = v53 + v54;
        let v56 = v30 + v21;
        let v57 = hf_lib_perlin_row(v56)[0];
        let v58 = hf_lib_perlin_row(v56)[1];
        let v59 = hf_lib_perlin_row(v56)[2];
        let v60 = v15 * v57;
        let v61 = v18 * v58;
        let v62 = v60 + v61;
        let v63 = v22 * v59;
        let v64 = v62 + v63;
        let v65 = v64 - v55;
        let v66 = v38 * v65;
        let v67 = v55 + v66;
        let v68 = v32 + v21;
        let v69 = hf_lib_perlin_row(v68)[0];
        let v70 = hf_lib_perlin_row(v68)[1];
        let v71 = hf_lib_perlin_row(v68)[2];
        let v72 = v14 * v69;
        let v73 = v19 * v70;
        let v74 = v72 + v73;
        let v75 = v22 * v71;
        let v76 = v74 + v75;
        let v77 = v34 + v21;
        let v78 = hf_lib_perlin_row(v77)[0];
        let v79 = hf_lib_perlin_row(v77)[1];
        let v80 = hf_lib_perlin_row(v77)[2];
        let v81 = v15 * v78;
        let v82 = v19 * v79;
        let v83 = v81 + v82;
        let v84 = v22 * v80;
        let v85 = v83 + v84;
        let v86 = v85 - v76;
        let v87 = v38 * v86;
        let v88 = v76 + v87;
        let v89 = v88 - v67;
        let v90 = v42 * v89;
        let v91 = v67 + v90;
        let v92 = v21 + 1.0;
        let v93 = v28 + v92;
        let v94 = hf_lib_perlin_row(v93)[0];
        let v95 = hf_lib_perlin_row(v93)[1];
        let v96 = hf_lib_perlin_row(v93)[2];
        let v97 = v14 * v94;
        let v98 = v18 * v95;
        let v99 = v97 + v98;
        let v100 = v23 * v96;
        let v101 = v99 + v100;
        let v102 = v30 + v92;
        let v103 = hf_lib_perlin_row(v102)[0];
        let v104 = hf_lib_perlin_row(v102)[1];
        let v105 = hf_lib_perlin_row(v102)[2];
        let v106 = v15 * v103;
        let v107 = v18 * v104;
        let v108 = v106 + v107;
        let v109 = v23 * v105;
        let v110 = v108 + v109;
        let v111 = v110 - v101;
        let v112 = v38 * v111;
        let v113 = v101 + v112;
        let v114 = v32 + v92;
        let v115 = hf_lib_perlin_row(v114)[0];
        let v116 = hf_lib_perlin_row(v114)[1];
        let v117 = hf_lib_perlin_row(v114)[2];
        let v118 = v14 * v115;
        let v119 = v19 * v116;
        let v120 = v118 + v119;
        let v121 = v23 * v117;
        let v122 = v120 + v121;
        let v123 = v34 + v92;
        let v124 = hf_lib_perlin_row(v123)[0];
        let v125 = hf_lib_perlin_row(v123)[1];
        let v126 = hf_lib_perlin_row(v123)[2];
        let v127 = v15 * v124;
        let v128 = v19 * v125;
        let v129 = v127 + v128;
        let v130 = v23 * v126;
        let v131 = v129 + v130;
        let v132 = v131 - v122;
        let v133 = v38 * v132;
        let v134 = v122 + v133;
        let v135 = v134 - v113;
        let v136 = v42 * v135;
        let v137 = v113 + v136;
        let v138 = v137 - v91;
        let v139 = v46 * v138;
        let v140 = v91 + v139;
        let v141 = 2.0 * v140;
        let v142 = v141 - 1.0;
        let v143 = abs(v142);
        let v144 = v143 / v5;
        let v145 = v4 + v144;
        let v146 = v5 / 2.0;
        if v8 { break; }
        v4 = v145;
        v5 = v146;
    }
    return v4;
}
// hfA_SmoothLookUpTable (printed from src/library)
fn hf_a_smooth_look_up_table(p0: f32, p1: u32, p1_len: u32, p2: u32, p2_len: u32, p3: u32, p3_len: u32) -> f32 {
    let v1 = hf_at(p3, p3_len, 0u);
    let v2 = p0 < v1;
    let v3 = !v2;
    let v4 = select(0u, p3_len - 1u, p3_len >= 1u);
    var v5 = 0.0;
    for (var i6 = 0u; i6 < v4; i6++) {
        let v7 = i6 + 1u;
        let v8 = hf_at(p3, p3_len, i6);
        let v9 = hf_at(p3, p3_len, v7);
        let v10 = v5 == 0.0;
        let v11 = v3 && v10;
        let v12 = v8 <= p0;
        let v13 = p0 < v9;
        let v14 = v12 && v13;
        let v15 = v11 && v14;
        let v16 = p0 - v8;
        let v17 = v9 - v8;
        let v18 = v16 / v17;
        for (var i19 = 0u; i19 < p1_len; i19++) {
            let v20 = i6 * p1_len + i19;
            let v21 = hf_at(p2, p2_len, v20);
            let v22 = v7 * p1_len + i19;
            let v23 = hf_at(p2, p2_len, v22);
            let v24 = 1.0 - v18;
            let v25 = v24 * v21;
            let v26 = v18 * v23;
            let v27 = v25 + v26;
            let v28 = hf_at(p1, p1_len, i19);
            let v29 = select(v28, v27, v15);
            hf_set(p1, p1_len, i19, v29);
        }
        let v30 = select(v5, 1.0, v15);
        v5 = v30;
    }
    let v31 = v5 == 0.0;
    for (var i32 = 0u; i32 < p1_len; i32++) {
        let v33 = v4 * p1_len + i32;
        let v34 = hf_at(p2, p2_len, v33);
        let v35 = hf_at(p1, p1_len, i32);
        let v36 = select(v35, v34, v31);
        hf_set(p1, p1_len, i32, v36);
    }
    return 1.0;
}
// object painted
fn hf_obj0() -> f32 {
    for (var i = 10u; i < 29u; i++) { hf_mem[i] = hf_nan(); }
    hf_mem[7u] = 0.0;
    hf_mem[8u] = 0.0;
    hf_mem[9u] = 0.0;
    let t0: f32 = hf_torus_z(0u, 3u, 7u, 3u, 1.5, 0.55);
    let v0_torus: f32 = t0;
    hf_mem[10u] = 0.85;
    hf_mem[11u] = 0.2;
    hf_mem[12u] = 0.15;
    hf_mem[13u] = 0.95;
    hf_mem[14u] = 0.75;
    hf_mem[15u] = 0.2;
    hf_mem[16u] = 0.1;
    hf_mem[17u] = 0.6;
    hf_mem[18u] = 0.6;
    hf_mem[19u] = 0.5;
    hf_mem[20u] = 0.3;
    hf_mem[21u] = 0.8;
    hf_mem[22u] = (-3.1416);
    hf_mem[23u] = (-1.5708);
    hf_mem[24u] = 0.0;
    hf_mem[25u] = 1.5708;
    hf_mem[26u] = 0.0;
    hf_mem[27u] = 0.0;
    hf_mem[28u] = 0.0;
    let t1: f32 = hf_mem[0u];
    let t2: f32 = hf_mem[1u];
    let t3: f32 = hf_atan2(t2, t1);
    let t4: f32 = hf_a_smooth_look_up_table(t3, 26u, 3u, 10u, 12u, 22u, 4u);
    let v1_d: f32 = t4;
    let t5: f32 = hf_mem[2u];
    let t6: f32 = hf_a_wave(t5, 0.55, 1.0, 9.0);
    let v2_w: f32 = t6;
    let t7: f32 = hf_a_turbulence(0u, 3u, 8.0);
    let v3_n: f32 = t7;
    let t8: f32 = hf_mem[26u];
    let t9: f32 = t8 * v2_w;
    hf_mem[4u] = t9;
    let t10: f32 = 0.1 * v3_n;
    let t11: f32 = hf_mem[27u];
    let t12: f32 = t11 * v2_w;
    let t13: f32 = t12 + t10;
    hf_mem[5u] = t13;
    let t14: f32 = hf_mem[28u];
    let t15: f32 = t14 * v2_w;
    hf_mem[6u] = t15;
    return v0_torus;
}

fn hf_model(p: vec3<f32>) -> f32 {
    hf_status = 0u;
    hf_mem[0u] = p[0];
    hf_mem[1u] = p[1];
    hf_mem[2u] = p[2];
    hf_mem[3u] = hf_param(0u);
    hf_mem[4u] = 0.0;
    hf_mem[5u] = 0.0;
    hf_mem[6u] = 0.0;
    return hf_obj0();
}
fn hf_attributes() -> vec4<f32> {
    return vec4<f32>(hf_at(4u, 3u, 0u), hf_at(4u, 3u, 1u), hf_at(4u, 3u, 2u), 1.0);
}
fn hf_cull(o: vec3<f32>, d: vec3<f32>, t0: f32, t1: f32, margin: f32) -> bool {
    return true;
}
// (shaders/interval.wgsl)
// A Perlin table read at an interval: the row where the interval is one value, else the tables' range
// (a gradient's f32 one ulp each way, for the f64 it stands for).
fn hfi_perm(v: vec2<f32>) -> vec2<f32> {
    if v.x == v.y {
        return hfi_c(hf_lib_perlin_row(v.x).w);
    }
    return vec2<f32>(0.0, 255.0);
}

fn hfi_grad(v: vec2<f32>, k: u32) -> vec2<f32> {
    if v.x == v.y {
        return hfi_k(hf_lib_perlin_row(v.x)[k]);
    }
    return vec2<f32>(-1.0, 1.0);
}
// hfTorusZ (printed from src/library)
fn hfi_torus_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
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
    let v21 = hfi_add(v12, v14);
    let v22 = hfi_sqrt(v21);
    let v23 = hfi_mul(v20, v22);
    let v24 = hfi_add(v19, v23);
    let v25 = hfi_sub(v11, v16);
    let v26 = hfi_sub(v22, p2);
    let v27 = hfi_sqr(v26);
    let v28 = hfi_sub(v25, v27);
    let v29 = hfi_within(v24, v28, v28);
    let v30 = hfi_select(v1, v29, vec2<f32>((-1111111200000.0), (-1111111100000.0)));
    return v30;
}
// hfA_Wave (printed from src/library)
fn hfi_a_wave(p0: vec2<f32>, p1: vec2<f32>, p2: vec2<f32>, p3: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_mul(p3, p0);
    let v2 = hfi_sin(v1);
    let v3 = hfi_add(vec2<f32>(1.0, 1.0), v2);
    let v4 = hfi_div(v3, vec2<f32>(2.0, 2.0));
    let v5 = hfi_lt(p2, p1);
    let v6 = hfi_sub(p1, p2);
    let v7 = hfi_mul(v4, v6);
    let v8 = hfi_add(v7, p2);
    let v9 = hfi_sub(p2, p1);
    let v10 = hfi_mul(v4, v9);
    let v11 = hfi_add(v10, p1);
    let v12 = hfi_select(v5, v8, v11);
    return v12;
}
// hfA_Turbulence (printed from src/library)
fn hfi_a_turbulence(p0: u32, p0_len: u32, p1: vec2<f32>) -> vec2<f32> {
    let v1 = hfi_at(p0, p0_len, 0u);
    let v2 = hfi_at(p0, p0_len, 1u);
    let v3 = hfi_at(p0, p0_len, 2u);
    var v4 = vec2<f32>(0.0, 0.0);
    var v5 = p1;
    for (var i6 = 0u; i6 < 1025u; i6++) {
        let v7 = hfi_le(vec2<f32>(1.0, 1.0), v5);
        let v8 = hfi_not(v7);
        let v9 = hfi_mul(v1, v5);
        let v10 = hfi_mul(v2, v5);
        let v11 = hfi_mul(v3, v5);
        let v12 = hfi_add(v9, vec2<f32>(4096.0, 4096.0));
        let v13 = hfi_cint(v12);
        let v14 = hfi_sub(v12, v13);
        let v15 = hfi_sub(v14, vec2<f32>(1.0, 1.0));
        let v16 = hfi_add(v10, vec2<f32>(4096.0, 4096.0));
        let v17 = hfi_cint(v16);
        let v18 = hfi_sub(v16, v17);
        let v19 = hfi_sub(v18, vec2<f32>(1.0, 1.0));
        let v20 = hfi_add(v11, vec2<f32>(4096.0, 4096.0));
        let v21 = hfi_cint(v20);
        let v22 = hfi_sub(v20, v21);
        let v23 = hfi_sub(v22, vec2<f32>(1.0, 1.0));
        let v24 = hfi_perm(v13);
        let v25 = hfi_add(v13, vec2<f32>(1.0, 1.0));
        let v26 = hfi_perm(v25);
        let v27 = hfi_add(v24, v17);
        let v28 = hfi_perm(v27);
        let v29 = hfi_add(v26, v17);
        let v30 = hfi_perm(v29);
        let v31 = hfi_add(v27, vec2<f32>(1.0, 1.0));
        let v32 = hfi_perm(v31);
        let v33 = hfi_add(v29, vec2<f32>(1.0, 1.0));
        let v34 = hfi_perm(v33);
        let v35 = hfi_sqr(v14);
        let v36 = hfi_mul(vec2<f32>(2.0, 2.0), v14);
        let v37 = hfi_sub(vec2<f32>(3.0, 3.0), v36);
        let v38 = hfi_mul(v35, v37);
        let v39 = hfi_sqr(v18);
        let v40 = hfi_mul(vec2<f32>(2.0, 2.0), v18);
        let v41 = hfi_sub(vec2<f32>(3.0, 3.0), v40);
        let v42 = hfi_mul(v39, v41);
        let v43 = hfi_sqr(v22);
        let v44 = hfi_mul(vec2<f32>(2.0, 2.0), v22);
        let v45 = hfi_sub(vec2<f32>(3.0, 3.0), v44);
        let v46 = hfi_mul(v43, v45);
        let v47 = hfi_add(v28, v21);
        let v48 = hfi_grad(v47, 0u);
        let v49 = hfi_grad(v47, 1u);
        let v50 = hfi_grad(v47, 2u);
        let v51 = hfi_mul(v14, v48);
        let v52 = hfi_mul(v18, v49);
        let v53 = hfi_add(v51, v52);
        let v54 = hfi_mul(v22, v50);
        let v55 = hfi_add(v53, v54);
        let v56 = hfi_add(v30, v21);
        let v57 = hfi_grad(v56, 0u);
        let v58 = hfi_grad(v56, 1u);
        let v59 = hfi_grad(v56, 2u);
        let v60 = hfi_mul(v15, v57);
        let v61 = hfi_mul(v18, v58);
        let v62 = hfi_add(v60, v61);
        let v63 = hfi_mul(v22, v59);
        let v64 = hfi_add(v62, v63);
        let v65 = hfi_sub(v64, v55);
        let v66 = hfi_mul(v38, v65);
        let v67 = hfi_add(v55, v66);
        let v68 = hfi_add(v32, v21);
        let v69 = hfi_grad(v68, 0u);
        let v70 = hfi_grad(v68, 1u);
        let v71 = hfi_grad(v68, 2u);
        let v72 = hfi_mul(v14, v69);
        let v73 = hfi_mul(v19, v70);
        let v74 = hfi_add(v72, v73);
        let v75 = hfi_mul(v22, v71);
        let v76 = hfi_add(v74, v75);
        let v77 = hfi_add(v34, v21);
        let v78 = hfi_grad(v77, 0u);
        let v79 = hfi_grad(v77, 1u);
        let v80 = hfi_grad(v77, 2u);
        let v81 = hfi_mul(v15, v78);
        let v82 = hfi_mul(v19, v79);
        let v83 = hfi_add(v81, v82);
        let v84 = hfi_mul(v22, v80);
        let v85 = hfi_add(v83, v84);
        let v86 = hfi_sub(v85, v76);
        let v87 = hfi_mul(v38, v86);
        let v88 = hfi_add(v76, v87);
        let v89 = hfi_sub(v88, v67);
        let v90 = hfi_mul(v42, v89);
        let v91 = hfi_add(v67, v90);
        let v92 = hfi_add(v21, vec2<f32>(1.0, 1.0));
        let v93 = hfi_add(v28, v92);
        let v94 = hfi_grad(v93, 0u);
        let v95 = hfi_grad(v93, 1u);
        let v96 = hfi_grad(v93, 2u);
        let v97 = hfi_mul(v14, v94);
        let v98 = hfi_mul(v18, v95);
        let v99 = hfi_add(v97, v98);
        let v100 = hfi_mul(v23, v96);
        let v101 = hfi_add(v99, v100);
        let v102 = hfi_add(v30, v92);
        let v103 = hfi_grad(v102, 0u);
        let v104 = hfi_grad(v102, 1u);
        let v105 = hfi_grad(v102, 2u);
        let v106 = hfi_mul(v15, v103);
        let v107 = hfi_mul(v18, v104);
        let v108 = hfi_add(v106, v107);
        let v109 = hfi_mul(v23, v105);
        let v110 = hfi_add(v108, v109);
        let v111 = hfi_sub(v110, v101);
        let v112 = hfi_mul(v38, v111);
        let v113 = hfi_add(v101, v112);
        let v114 = hfi_add(v32, v92);
        let v115 = hfi_grad(v114, 0u);
        let v116 = hfi_grad(v114, 1u);
        let v117 = hfi_grad(v114, 2u);
        let v118 = hfi_mul(v14, v115);
        let v119 = hfi_mul(v19, v116);
        let v120 = hfi_add(v118, v119);
        let v121 = hfi_mul(v23, v117);
        let v122 = hfi_add(v120, v121);
        let v123 = hfi_add(v34, v92);
        let v124 = hfi_grad(v123, 0u);
        let v125 = hfi_grad(v123, 1u);
        let v126 = hfi_grad(v123, 2u);
        let v127 = hfi_mul(v15, v124);
        let v128 = hfi_mul(v19, v125);
        let v129 = hfi_add(v127, v128);
        let v130 = hfi_mul(v23, v126);
        let v131 = hfi_add(v129, v130);
        let v132 = hfi_sub(v131, v122);
        let v133 = hfi_mul(v38, v132);
        let v134 = hfi_add(v122, v133);
        let v135 = hfi_sub(v134, v113);
        let v136 = hfi_mul(v42, v135);
        let v137 = hfi_add(v113, v136);
        let v138 = hfi_sub(v137, v91);
        let v139 = hfi_mul(v46, v138);
        let v140 = hfi_add(v91, v139);
        let v141 = hfi_mul(vec2<f32>(2.0, 2.0), v140);
        let v142 = hfi_sub(v141, vec2<f32>(1.0, 1.0));
        let v143 = hfi_abs(v142);
        let v144 = hfi_div(v143, v5);
        let v145 = hfi_add(v4, v144);
        let v146 = hfi_div(v5, vec2<f32>(2.0, 2.0));
        if v8 == 2u {
            v4 = hfi_entire();
            v5 = hfi_entire();
        }
        if v8 != 0u { break; }
        v4 = v145;
        v5 = v146;
    }
    return v4;
}
// hfA_SmoothLookUpTable (printed from src/library)
fn hfi_a_smooth_look_up_table(p0: vec2<f32>, p1: u32, p1_len: u32, p2: u32, p2_len: u32, p3: u32, p3_len: u32) -> vec2<f32> {
    let v1 = hfi_at(p3, p3_len, 0u);
    let v2 = hfi_lt(p0, v1);
    let v3 = hfi_not(v2);
    let v4 = select(0u, p3_len - 1u, p3_len >= 1u);
    var v5 = vec2<f32>(0.0, 0.0);
    for (var i6 = 0u; i6 < v4; i6++) {
        let v7 = i6 + 1u;
        let v8 = hfi_at(p3, p3_len, i6);
        let v9 = hfi_at(p3, p3_len, v7);
        let v10 = hfi_eq(v5, vec2<f32>(0.0, 0.0));
        let v11 = hfi_and(v3, v10);
        let v12 = hfi_le(v8, p0);
        let v13 = hfi_lt(p0, v9);
        let v14 = hfi_and(v12, v13);
        let v15 = hfi_and(v11, v14);
        let v16 = hfi_sub(p0, v8);
        let v17 = hfi_sub(v9, v8);
        let v18 = hfi_div(v16, v17);
        for (var i19 = 0u; i19 < p1_len; i19++) {
            let v20 = i6 * p1_len + i19;
            let v21 = hfi_at(p2, p2_len, v20);
            let v22 = v7 * p1_len + i19;
            let v23 = hfi_at(p2, p2_len, v22);
            let v24 = hfi_sub(vec2<f32>(1.0, 1.0), v18);
            let v25 = hfi_mul(v24, v21);
            let v26 = hfi_mul(v18, v23);
            let v27 = hfi_add(v25, v26);
            let v28 = hfi_at(p1, p1_len, i19);
            let v29 = hfi_select(v15, v27, v28);
            hfi_set(p1, p1_len, i19, v29);
        }
        let v30 = hfi_select(v15, vec2<f32>(1.0, 1.0), v5);
        v5 = v30;
    }
    let v31 = hfi_eq(v5, vec2<f32>(0.0, 0.0));
    for (var i32 = 0u; i32 < p1_len; i32++) {
        let v33 = v4 * p1_len + i32;
        let v34 = hfi_at(p2, p2_len, v33);
        let v35 = hfi_at(p1, p1_len, i32);
        let v36 = hfi_select(v31, v34, v35);
        hfi_set(p1, p1_len, i32, v36);
    }
    return vec2<f32>(1.0, 1.0);
}
// object painted
fn hfi_obj0() -> vec2<f32> {
    for (var i = 10u; i < 29u; i++) { hfi_mem[i] = hfi_nan(); }
    hfi_mem[7u] = vec2<f32>(0.0, 0.0);
    hfi_mem[8u] = vec2<f32>(0.0, 0.0);
    hfi_mem[9u] = vec2<f32>(0.0, 0.0);
    let t0: vec2<f32> = hfi_torus_z(0u, 3u, 7u, 3u, vec2<f32>(1.5, 1.5), vec2<f32>(0.54999995, 0.55));
    let v0_torus: vec2<f32> = t0;
    hfi_mem[10u] = vec2<f32>(0.84999996, 0.85);
    hfi_mem[11u] = vec2<f32>(0.19999999, 0.2);
    hfi_mem[12u] = vec2<f32>(0.14999999, 0.15);
    hfi_mem[13u] = vec2<f32>(0.95, 0.95000005);
    hfi_mem[14u] = vec2<f32>(0.75, 0.75);
    hfi_mem[15u] = vec2<f32>(0.19999999, 0.2);
    hfi_mem[16u] = vec2<f32>(0.099999994, 0.1);
    hfi_mem[17u] = vec2<f32>(0.59999996, 0.6);
    hfi_mem[18u] = vec2<f32>(0.59999996, 0.6);
    hfi_mem[19u] = vec2<f32>(0.5, 0.5);
    hfi_mem[20u] = vec2<f32>(0.29999998, 0.3);
    hfi_mem[21u] = vec2<f32>(0.79999995, 0.8);
    hfi_mem[22u] = vec2<f32>((-3.1416001), (-3.1416));
    hfi_mem[23u] = vec2<f32>((-1.5708001), (-1.5708));
    hfi_mem[24u] = vec2<f32>(0.0, 0.0);
    hfi_mem[25u] = vec2<f32>(1.5708, 1.5708001);
    hfi_mem[26u] = vec2<f32>(0.0, 0.0);
    hfi_mem[27u] = vec2<f32>(0.0, 0.0);
    hfi_mem[28u] = vec2<f32>(0.0, 0.0);
    let t1: vec2<f32> = hfi_mem[0u];
    let t2: vec2<f32> = hfi_mem[1u];
    let t3: vec2<f32> = hfi_atan2(t2, t1);
    let t4: vec2<f32> = hfi_a_smooth_look_up_table(t3, 26u, 3u, 10u, 12u, 22u, 4u);
    let v1_d: vec2<f32> = t4;
    let t5: vec2<f32> = hfi_mem[2u];
    let t6: vec2<f32> = hfi_a_wave(t5, vec2<f32>(0.54999995, 0.55), vec2<f32>(1.0, 1.0), vec2<f32>(9.0, 9.0));
    let v2_w: vec2<f32> = t6;
    let t7: vec2<f32> = hfi_a_turbulence(0u, 3u, vec2<f32>(8.0, 8.0));
    let v3_n: vec2<f32> = t7;
    let t8: vec2<f32> = hfi_mem[26u];
    let t9: vec2<f32> = hfi_mul(t8, v2_w);
    hfi_mem[4u] = t9;
    let t10: vec2<f32> = hfi_mul(vec2<f32>(0.099999994, 0.1), v3_n);
    let t11: vec2<f32> = hfi_mem[27u];
    let t12: vec2<f32> = hfi_mul(t11, v2_w);
    let t13: vec2<f32> = hfi_add(t12, t10);
    hfi_mem[5u] = t13;
    let t14: vec2<f32> = hfi_mem[28u];
    let t15: vec2<f32> = hfi_mul(t14, v2_w);
    hfi_mem[6u] = t15;
    return v0_torus;
}

fn hfi_model(lo: vec3<f32>, hi: vec3<f32>) -> vec2<f32> {
    hfi_whole = false;
    hfi_mem[0u] = vec2<f32>(min(lo[0], hi[0]), max(lo[0], hi[0]));
    hfi_mem[1u] = vec2<f32>(min(lo[1], hi[1]), max(lo[1], hi[1]));
    hfi_mem[2u] = vec2<f32>(min(lo[2], hi[2]), max(lo[2], hi[2]));
    hfi_mem[3u] = hfi_c(hf_param(0u));
    hfi_mem[4u] = hfi_c(0.0);
    hfi_mem[5u] = hfi_c(0.0);
    hfi_mem[6u] = hfi_c(0.0);
    let r = hfi_obj0();
    return select(r, hfi_entire(), hfi_whole);
}
// (shaders/dual.wgsl)
// A Perlin table read at an interval: the row where the interval is one value, else the tables' range
// (a gradient's f32 one ulp each way, for the f64 it stands for).
fn hfd_perm(v: vec4<f32>) -> vec4<f32> {
    if v.x == v.y {
        return hfd_c(hf_lib_perlin_row(v.x).w);
    }
    return hfd_lit(0.0, 255.0);
}

fn hfd_grad(v: vec4<f32>, k: u32) -> vec4<f32> {
    if v.x == v.y {
        return hfd_k(hf_lib_perlin_row(v.x)[k]);
    }
    return hfd_lit(-1.0, 1.0);
}
// hfTorusZ (printed from src/library)
fn hfd_torus_z(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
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
    let v21 = hfd_add(v12, v14);
    let v22 = hfd_sqrt(v21);
    let v23 = hfd_mul(v20, v22);
    let v24 = hfd_add(v19, v23);
    let v25 = hfd_sub(v11, v16);
    let v26 = hfd_sub(v22, p2);
    let v27 = hfd_sqr(v26);
    let v28 = hfd_sub(v25, v27);
    let v29 = hfd_within(v24, v28, v28);
    let v30 = hfd_select(v1, v29, hfd_lit((-1111111200000.0), (-1111111100000.0)));
    return v30;
}
// hfA_Wave (printed from src/library)
fn hfd_a_wave(p0: vec4<f32>, p1: vec4<f32>, p2: vec4<f32>, p3: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_mul(p3, p0);
    let v2 = hfd_sin(v1);
    let v3 = hfd_add(hfd_lit(1.0, 1.0), v2);
    let v4 = hfd_div(v3, hfd_lit(2.0, 2.0));
    let v5 = hfd_lt(p2, p1);
    let v6 = hfd_sub(p1, p2);
    let v7 = hfd_mul(v4, v6);
    let v8 = hfd_add(v7, p2);
    let v9 = hfd_sub(p2, p1);
    let v10 = hfd_mul(v4, v9);
    let v11 = hfd_add(v10, p1);
    let v12 = hfd_select(v5, v8, v11);
    return v12;
}
// hfA_Turbulence (printed from src/library)
fn hfd_a_turbulence(p0: u32, p0_len: u32, p1: vec4<f32>) -> vec4<f32> {
    let v1 = hfd_at(p0, p0_len, 0u);
    let v2 = hfd_at(p0, p0_len, 1u);
    let v3 = hfd_at(p0, p0_len, 2u);
    var v4 = hfd_lit(0.0, 0.0);
    var v5 = p1;
    for (var i6 = 0u; i6 < 1025u; i6++) {
        let v7 = hfd_le(hfd_lit(1.0, 1.0), v5);
        let v8 = hfd_not(v7);
        let v9 = hfd_mul(v1, v5);
        let v10 = hfd_mul(v2, v5);
        let v11 = hfd_mul(v3, v5);
        let v12 = hfd_add(v9, hfd_lit(4096.0, 4096.0));
        let v13 = hfd_cint(v12);
        let v14 = hfd_sub(v12, v13);
        let v15 = hfd_sub(v14, hfd_lit(1.0, 1.0));
        let v16 = hfd_add(v10, hfd_lit(4096.0, 4096.0));
        let v17 = hfd_cint(v16);
        let v18 = hfd_sub(v16, v17);
        let v19 = hfd_sub(v18, hfd_lit(1.0, 1.0));
        let v20 = hfd_add(v11, hfd_lit(4096.0, 4096.0));
        let v21 = hfd_cint(v20);
        let v22 = hfd_sub(v20, v21);
        let v23 = hfd_sub(v22, hfd_lit(1.0, 1.0));
        let v24 = hfd_perm(v13);
        let v25 = hfd_add(v13, hfd_lit(1.0, 1.0));
        let v26 = hfd_perm(v25);
        let v27 = hfd_add(v24, v17);
        let v28 = hfd_perm(v27);
        let v29 = hfd_add(v26, v17);
        let v30 = hfd_perm(v29);
        let v31 = hfd_add(v27, hfd_lit(1.0, 1.0));
        let v32 = hfd_perm(v31);
        let v33 = hfd_add(v29, hfd_lit(1.0, 1.0));
        let v34 = hfd_perm(v33);
        let v35 = hfd_sqr(v14);
        let v36 = hfd_mul(hfd_lit(2.0, 2.0), v14);
        let v37 = hfd_sub(hfd_lit(3.0, 3.0), v36);
        let v38 = hfd_mul(v35, v37);
        let v39 = hfd_sqr(v18);
        let v40 = hfd_mul(hfd_lit(2.0, 2.0), v18);
        let v41 = hfd_sub(hfd_lit(3.0, 3.0), v40);
        let v42 = hfd_mul(v39, v41);
        let v43 = hfd_sqr(v22);
        let v44 = hfd_mul(hfd_lit(2.0, 2.0), v22);
        let v45 = hfd_sub(hfd_lit(3.0, 3.0), v44);
        let v46 = hfd_mul(v43, v45);
        let v47 = hfd_add(v28, v21);
        let v48 = hfd_grad(v47, 0u);
        let v49 = hfd_grad(v47, 1u);
        let v50 = hfd_grad(v47, 2u);
        let v51 = hfd_mul(v14, v48);
        let v52 = hfd_mul(v18, v49);
        let v53 = hfd_add(v51, v52);
        let v54 = hfd_mul(v22, v50);
        let v55 = hfd_add(v53, v54);
        let v56 = hfd_add(v30, v21);
        let v57 = hfd_grad(v56, 0u);
        let v58 = hfd_grad(v56, 1u);
        let v59 = hfd_grad(v56, 2u);
        let v60 = hfd_mul(v15, v57);
        let v61 = hfd_mul(v18, v58);
        let v62 = hfd_add(v60, v61);
        let v63 = hfd_mul(v22, v59);
        let v64 = hfd_add(v62, v63);
        let v65 = hfd_sub(v64, v55);
        let v66 = hfd_mul(v38, v65);
        let v67 = hfd_add(v55, v66);
        let v68 = hfd_add(v32, v21);
        let v69 = hfd_grad(v68, 0u);
        let v70 = hfd_grad(v68, 1u);
        let v71 = hfd_grad(v68, 2u);
        let v72 = hfd_mul(v14, v69);
        let v73 = hfd_mul(v19, v70);
        let v74 = hfd_add(v72, v73);
        let v75 = hfd_mul(v22, v71);
        let v76 = hfd_add(v74, v75);
        let v77 = hfd_add(v34, v21);
        let v78 = hfd_grad(v77, 0u);
        let v79 = hfd_grad(v77, 1u);
        let v80 = hfd_grad(v77, 2u);
        let v81 = hfd_mul(v15, v78);
        let v82 = hfd_mul(v19, v79);
        let v83 = hfd_add(v81, v82);
        let v84 = hfd_mul(v22, v80);
        let v85 = hfd_add(v83, v84);
        let v86 = hfd_sub(v85, v76);
        let v87 = hfd_mul(v38, v86);
        let v88 = hfd_add(v76, v87);
        let v89 = hfd_sub(v88, v67);
        let v90 = hfd_mul(v42, v89);
        let v91 = hfd_add(v67, v90);
        let v92 = hfd_add(v21, hfd_lit(1.0, 1.0));
        let v93 = hfd_add(v28, v92);
        let v94 = hfd_grad(v93, 0u);
        let v95 = hfd_grad(v93, 1u);
        let v96 = hfd_grad(v93, 2u);
        let v97 = hfd_mul(v14, v94);
        let v98 = hfd_mul(v18, v95);
        let v99 = hfd_add(v97, v98);
        let v100 = hfd_mul(v23, v96);
        let v101 = hfd_add(v99, v100);
        let v102 = hfd_add(v30, v92);
        let v103 = hfd_grad(v102, 0u);
        let v104 = hfd_grad(v102, 1u);
        let v105 = hfd_grad(v102, 2u);
        let v106 = hfd_mul(v15, v103);
        let v107 = hfd_mul(v18, v104);
        let v108 = hfd_add(v106, v107);
        let v109 = hfd_mul(v23, v105);
        let v110 = hfd_add(v108, v109);
        let v111 = hfd_sub(v110, v101);
        let v112 = hfd_mul(v38, v111);
        let v113 = hfd_add(v101, v112);
        let v114 = hfd_add(v32, v92);
        let v115 = hfd_grad(v114, 0u);
        let v116 = hfd_grad(v114, 1u);
        let v117 = hfd_grad(v114, 2u);
        let v118 = hfd_mul(v14, v115);
        let v119 = hfd_mul(v19, v116);
        let v120 = hfd_add(v118, v119);
        let v121 = hfd_mul(v23, v117);
        let v122 = hfd_add(v120, v121);
        let v123 = hfd_add(v34, v92);
        let v124 = hfd_grad(v123, 0u);
        let v125 = hfd_grad(v123, 1u);
        let v126 = hfd_grad(v123, 2u);
        let v127 = hfd_mul(v15, v124);
        let v128 = hfd_mul(v19, v125);
        let v129 = hfd_add(v127, v128);
        let v130 = hfd_mul(v23, v126);
        let v131 = hfd_add(v129, v130);
        let v132 = hfd_sub(v131, v122);
        let v133 = hfd_mul(v38, v132);
        let v134 = hfd_add(v122, v133);
        let v135 = hfd_sub(v134, v113);
        let v136 = hfd_mul(v42, v135);
        let v137 = hfd_add(v113, v136);
        let v138 = hfd_sub(v137, v91);
        let v139 = hfd_mul(v46, v138);
        let v140 = hfd_add(v91, v139);
        let v141 = hfd_mul(hfd_lit(2.0, 2.0), v140);
        let v142 = hfd_sub(v141, hfd_lit(1.0, 1.0));
        let v143 = hfd_abs(v142);
        let v144 = hfd_div(v143, v5);
        let v145 = hfd_add(v4, v144);
        let v146 = hfd_div(v5, hfd_lit(2.0, 2.0));
        if v8 == 2u {
            v4 = hfd_entire();
            v5 = hfd_entire();
        }
        if v8 != 0u { break; }
        v4 = v145;
        v5 = v146;
    }
    return v4;
}
// hfA_SmoothLookUpTable (printed from src/library)
fn hfd_a_smooth_look_up_table(p0: vec4<f32>, p1: u32, p1_len: u32, p2: u32, p2_len: u32, p3: u32, p3_len: u32) -> vec4<f32> {
    let v1 = hfd_at(p3, p3_len, 0u);
    let v2 = hfd_lt(p0, v1);
    let v3 = hfd_not(v2);
    let v4 = select(0u, p3_len - 1u, p3_len >= 1u);
    var v5 = hfd_lit(0.0, 0.0);
    for (var i6 = 0u; i6 < v4; i6++) {
        let v7 = i6 + 1u;
        let v8 = hfd_at(p3, p3_len, i6);
        let v9 = hfd_at(p3, p3_len, v7);
        let v10 = hfd_eq(v5, hfd_lit(0.0, 0.0));
        let v11 = hfd_and(v3, v10);
        let v12 = hfd_le(v8, p0);
        let v13 = hfd_lt(p0, v9);
        let v14 = hfd_and(v12, v13);
        let v15 = hfd_and(v11, v14);
        let v16 = hfd_sub(p0, v8);
        let v17 = hfd_sub(v9, v8);
        let v18 = hfd_div(v16, v17);
        for (var i19 = 0u; i19 < p1_len; i19++) {
            let v20 = i6 * p1_len + i19;
            let v21 = hfd_at(p2, p2_len, v20);
            let v22 = v7 * p1_len + i19;
            let v23 = hfd_at(p2, p2_len, v22);
            let v24 = hfd_sub(hfd_lit(1.0, 1.0), v18);
            let v25 = hfd_mul(v24, v21);
            let v26 = hfd_mul(v18, v23);
            let v27 = hfd_add(v25, v26);
            let v28 = hfd_at(p1, p1_len, i19);
            let v29 = hfd_select(v15, v27, v28);
            hfd_set(p1, p1_len, i19, v29);
        }
        let v30 = hfd_select(v15, hfd_lit(1.0, 1.0), v5);
        v5 = v30;
    }
    let v31 = hfd_eq(v5, hfd_lit(0.0, 0.0));
    for (var i32 = 0u; i32 < p1_len; i32++) {
        let v33 = v4 * p1_len + i32;
        let v34 = hfd_at(p2, p2_len, v33);
        let v35 = hfd_at(p1, p1_len, i32);
        let v36 = hfd_select(v31, v34, v35);
        hfd_set(p1, p1_len, i32, v36);
    }
    return hfd_lit(1.0, 1.0);
}
// object painted
fn hfd_obj0() -> vec4<f32> {
    for (var i = 10u; i < 29u; i++) { hfd_mem[i] = hfd_nan(); }
    hfd_mem[7u] = hfd_lit(0.0, 0.0);
    hfd_mem[8u] = hfd_lit(0.0, 0.0);
    hfd_mem[9u] = hfd_lit(0.0, 0.0);
    let t0: vec4<f32> = hfd_torus_z(0u, 3u, 7u, 3u, hfd_lit(1.5, 1.5), hfd_lit(0.54999995, 0.55));
    let v0_torus: vec4<f32> = t0;
    hfd_mem[10u] = hfd_lit(0.84999996, 0.85);
    hfd_mem[11u] = hfd_lit(0.19999999, 0.2);
    hfd_mem[12u] = hfd_lit(0.14999999, 0.15);
    hfd_mem[13u] = hfd_lit(0.95, 0.95000005);
    hfd_mem[14u] = hfd_lit(0.75, 0.75);
    hfd_mem[15u] = hfd_lit(0.19999999, 0.2);
    hfd_mem[16u] = hfd_lit(0.099999994, 0.1);
    hfd_mem[17u] = hfd_lit(0.59999996, 0.6);
    hfd_mem[18u] = hfd_lit(0.59999996, 0.6);
    hfd_mem[19u] = hfd_lit(0.5, 0.5);
    hfd_mem[20u] = hfd_lit(0.29999998, 0.3);
    hfd_mem[21u] = hfd_lit(0.79999995, 0.8);
    hfd_mem[22u] = hfd_lit((-3.1416001), (-3.1416));
    hfd_mem[23u] = hfd_lit((-1.5708001), (-1.5708));
    hfd_mem[24u] = hfd_lit(0.0, 0.0);
    hfd_mem[25u] = hfd_lit(1.5708, 1.5708001);
    hfd_mem[26u] = hfd_lit(0.0, 0.0);
    hfd_mem[27u] = hfd_lit(0.0, 0.0);
    hfd_mem[28u] = hfd_lit(0.0, 0.0);
    let t1: vec4<f32> = hfd_mem[0u];
    let t2: vec4<f32> = hfd_mem[1u];
    let t3: vec4<f32> = hfd_atan2(t2, t1);
    let t4: vec4<f32> = hfd_a_smooth_look_up_table(t3, 26u, 3u, 10u, 12u, 22u, 4u);
    let v1_d: vec4<f32> = t4;
    let t5: vec4<f32> = hfd_mem[2u];
    let t6: vec4<f32> = hfd_a_wave(t5, hfd_lit(0.54999995, 0.55), hfd_lit(1.0, 1.0), hfd_lit(9.0, 9.0));
    let v2_w: vec4<f32> = t6;
    let t7: vec4<f32> = hfd_a_turbulence(0u, 3u, hfd_lit(8.0, 8.0));
    let v3_n: vec4<f32> = t7;
    let t8: vec4<f32> = hfd_mem[26u];
    let t9: vec4<f32> = hfd_mul(t8, v2_w);
    hfd_mem[4u] = t9;
    let t10: vec4<f32> = hfd_mul(hfd_lit(0.099999994, 0.1), v3_n);
    let t11: vec4<f32> = hfd_mem[27u];
    let t12: vec4<f32> = hfd_mul(t11, v2_w);
    let t13: vec4<f32> = hfd_add(t12, t10);
    hfd_mem[5u] = t13;
    let t14: vec4<f32> = hfd_mem[28u];
    let t15: vec4<f32> = hfd_mul(t14, v2_w);
    hfd_mem[6u] = t15;
    return v0_torus;
}

fn hfd_model(lo: vec3<f32>, hi: vec3<f32>, d: vec3<f32>) -> vec4<f32> {
    hfd_whole = false;
    hfd_mem[0u] = vec4<f32>(min(lo[0], hi[0]), max(lo[0], hi[0]), d[0], 0.0);
    hfd_mem[1u] = vec4<f32>(min(lo[1], hi[1]), max(lo[1], hi[1]), d[1], 0.0);
    hfd_mem[2u] = vec4<f32>(min(lo[2], hi[2]), max(lo[2], hi[2]), d[2], 0.0);
    hfd_mem[3u] = hfd_c(hf_param(0u));
    hfd_mem[4u] = hfd_c(0.0);
    hfd_mem[5u] = hfd_c(0.0);
    hfd_mem[6u] = hfd_c(0.0);
    let r = hfd_obj0();
    return select(hfd_rough(r.xy), hfd_entire(), hfd_whole);
}

