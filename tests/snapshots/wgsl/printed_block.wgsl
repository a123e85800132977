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
