// hfConvPoint (printed from src/library)
fn hf_conv_point(p0: u32, p0_len: u32, p1: u32, p1_len: u32, p2: u32, p2_len: u32, p3: f32) -> f32 {
    let v1 = p0_len == 3u;
    let v2 = hf_at(p0, p0_len, 0u);
    let v3 = hf_at(p0, p0_len, 1u);
    let v4 = hf_at(p0, p0_len, 2u);
    var v5 = 0.0;
    for (var i6 = 0u; i6 < p2_len; i6++) {
        let v7 = hf_at(p2, p2_len, i6);
        let v8 = i6 * 3u;
        let v9 = v8 + 1u;
        let v10 = v8 + 2u;
        let v11 = hf_at(p1, p1_len, v8);
        let v12 = hf_at(p1, p1_len, v9);
        let v13 = hf_at(p1, p1_len, v10);
        let v14 = v11 - v2;
        let v15 = v14 * v14;
        let v16 = v12 - v3;
        let v17 = v16 * v16;
        let v18 = v15 + v17;
        let v19 = v13 - v4;
        let v20 = v19 * v19;
        let v21 = v18 + v20;
        let v22 = v7 * v7;
        let v23 = v22 * v21;
        let v24 = 1.0 + v23;
        let v25 = v24 * v24;
        let v26 = 1.0 / v25;
        let v27 = v5 + v26;
        v5 = v27;
    }
    let v28 = v5 - p3;
    let v29 = select((-1111111100000.0), v28, v1);
    return v29;
}
