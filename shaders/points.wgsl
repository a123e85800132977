// Point evaluation on the GPU: F at a list of points, its interval over a list of boxes (two words
// each, lo and hi), and its slope form over segments, for conformance tests and throughput benchmarks.
// The generated model is placed before this file, as for the ray caster.

struct PointParams {
    count: u32,
    loop_cap: u32,
    nan_bits: u32,
    zero: u32,
    params: array<vec4<f32>, 16>,
}

@group(0) @binding(0) var<uniform> Q: PointParams;
@group(0) @binding(1) var<storage, read> points: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> values: array<f32>;

fn hf_param(i: u32) -> f32 {
    if i < 64u {
        return Q.params[i / 4u][i % 4u];
    }
    return 0.0;
}

fn hf_loop_cap() -> u32 {
    return Q.loop_cap;
}

fn hf_zero() -> u32 {
    return Q.zero;
}

@compute @workgroup_size(64)
fn eval_points(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= Q.count {
        return;
    }
    hf_nan_v = bitcast<f32>(Q.nan_bits);
    values[i] = hf_model(points[i].xyz);
}

@compute @workgroup_size(64)
fn eval_boxes(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= Q.count {
        return;
    }
    hf_nan_v = bitcast<f32>(Q.nan_bits);
    let r = hfi_model(points[2u * i].xyz, points[2u * i + 1u].xyz);
    values[2u * i] = r.x;
    values[2u * i + 1u] = r.y;
}

// The slope form over segments (three words each: the box's lo and hi, and the direction): F's
// interval over the box and the ball (m, r) of its slope along the direction.
@compute @workgroup_size(64)
fn eval_segments(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= Q.count {
        return;
    }
    hf_nan_v = bitcast<f32>(Q.nan_bits);
    let r = hfd_model(points[3u * i].xyz, points[3u * i + 1u].xyz, points[3u * i + 2u].xyz);
    for (var k = 0u; k < 4u; k++) {
        values[4u * i + k] = r[k];
    }
}
