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
