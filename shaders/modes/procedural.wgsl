// hypercast: procedural exact roots, after common.wgsl and raycast.wgsl (its spec: src/render/modes.rs).
//
// Procedural exact roots: the leaves' polynomials come from the CPU once per model (about the box centre),
// and every pixel solves them here. Layout of PR (see roots::Solver::pack): v[0] = (leaves, ops, leaf table,
// ops start), v[1] = box centre; leaf i at v[v[0].z + i] = (first term, terms, degree, 0); a term is
// (coefficient, ex, ey, ez); an op is (0 = leaf, 1 = union, 2 = intersection, 3 = not; leaf index).
struct ProcData {
    v: array<vec4<f32>, 1000>,
}

@group(0) @binding(2) var<storage, read> PR: ProcData;

fn pr_leaf(i: u32, p: vec3<f32>) -> f32 {
    let q = p - PR.v[1].xyz;
    let l = PR.v[u32(PR.v[0].z) + i];
    var px = array<f32, 9>(1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    var py = px;
    var pz = px;
    for (var k = 1u; k < 9u; k++) {
        px[k] = px[k - 1u] * q.x;
        py[k] = py[k - 1u] * q.y;
        pz[k] = pz[k - 1u] * q.z;
    }
    var s = 0.0;
    let start = u32(l.x);
    let n = min(u32(l.y), 200u);
    for (var k = 0u; k < n; k++) {
        let t = PR.v[start + k];
        s = s + t.x * px[min(u32(t.y), 8u)] * py[min(u32(t.z), 8u)] * pz[min(u32(t.w), 8u)];
    }
    return s;
}

// Whether p is inside the set program.
fn pr_member(p: vec3<f32>) -> bool {
    var stack: array<bool, 17>;
    var sp = 0u;
    let start = u32(PR.v[0].w);
    let n = min(u32(PR.v[0].y), 1000u);
    for (var k = 0u; k < n; k++) {
        let op = PR.v[start + k];
        let code = u32(op.x);
        if code == 0u {
            let v = pr_leaf(u32(op.y), p);
            stack[min(sp, 16u)] = rc_inside(v);
            sp = min(sp + 1u, 16u);
        } else if code == 3u {
            stack[sp - 1u] = !stack[sp - 1u];
        } else {
            let b = stack[sp - 1u];
            let a = stack[sp - 2u];
            sp = sp - 1u;
            stack[sp - 1u] = select(a && b, a || b, code == 1u);
        }
    }
    return sp > 0u && stack[0];
}

fn pr_horner(c: array<f32, 9>, n: u32, s: f32) -> f32 {
    var acc = 0.0;
    for (var k = 0u; k <= n; k++) {
        acc = acc * s + c[n - k];
    }
    return acc;
}

struct PrRoots {
    v: array<f32, 9>,
    n: u32,
}

// Real roots in [-1, 1] of the degree-n polynomial c, without recursion: the roots of each derivative,
// from the linear one up, split the next one's domain into monotone pieces holding at most one root each.
fn pr_roots(c: array<f32, 9>, n: u32) -> PrRoots {
    var out: PrRoots;
    out.n = 0u;
    if n == 0u {
        return out;
    }
    var crit: array<f32, 9>;
    var nc = 0u;
    for (var lv = 0u; lv < n; lv++) {
        let level = n - 1u - lv;
        // q = the level-th derivative, of degree m = n - level.
        let m = n - level;
        var q: array<f32, 9>;
        var scale = 0.0;
        for (var j = 0u; j <= m; j++) {
            var f = 1.0;
            for (var k = 0u; k < level; k++) {
                f = f * f32(j + level - k);
            }
            q[j] = c[j + level] * f;
            scale = max(scale, abs(q[j]));
        }
        var found: array<f32, 9>;
        var nf = 0u;
        if m == 1u {
            if q[1] != 0.0 {
                let r = -q[0] / q[1];
                if r >= -1.0 && r <= 1.0 {
                    found[0] = r;
                    nf = 1u;
                }
            }
        } else {
            var a = -1.0;
            var fa = pr_horner(q, m, a);
            for (var k = 0u; k <= nc; k++) {
                rc_steps = rc_steps + 1u;
                let b = select(1.0, crit[min(k, 8u)], k < nc);
                let fb = pr_horner(q, m, b);
                if fa == 0.0 {
                    found[min(nf, 8u)] = a;
                    nf = min(nf + 1u, 8u);
                } else if (fa < 0.0) != (fb < 0.0) && fb != 0.0 {
                    var lo = a;
                    var hi = b;
                    for (var it = 0u; it < 40u; it++) {
                        rc_iters = rc_iters + 1u;
                        let mid = 0.5 * (lo + hi);
                        if (pr_horner(q, m, mid) < 0.0) == (fa < 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    found[min(nf, 8u)] = 0.5 * (lo + hi);
                    nf = min(nf + 1u, 8u);
                } else if k < nc && abs(fb) <= 1e-6 * scale {
                    // A critical point where q touches zero: a double root.
                    found[min(nf, 8u)] = b;
                    nf = min(nf + 1u, 8u);
                }
                a = b;
                fa = fb;
            }
        }
        crit = found;
        nc = nf;
    }
    out.v = crit;
    out.n = nc;
    return out;
}

// The first hit along the ray from the procedural solution.
fn pr_march(o: vec3<f32>, d: vec3<f32>) -> Hit {
    var hit = Hit(0.0, vec3<f32>(0.0), false);
    let clip = rc_clip(o, d);
    let t0 = clip.x;
    let t1 = clip.y;
    if !(t0 <= t1) {
        return hit;
    }
    let tm = 0.5 * (t0 + t1);
    let hw = 0.5 * (t1 - t0);
    // Candidates: the clip entry and every leaf root, in increasing order.
    var cand: array<f32, 128>;
    cand[0] = t0;
    var nc = 1u;
    let leaves = min(u32(PR.v[0].x), 200u);
    for (var i = 0u; i < leaves; i++) {
        let n = min(u32(PR.v[u32(PR.v[0].z) + i].z), 8u);
        if n == 0u {
            continue;
        }
        // Interpolate at Chebyshev points, then convert Chebyshev coefficients to monomials in s.
        let m = f32(n + 1u);
        var vals: array<f32, 9>;
        for (var j = 0u; j <= n; j++) {
            let s = cos(HF_PI * (f32(j) + 0.5) / m);
            vals[j] = pr_leaf(i, o + d * (tm + s * hw));
        }
        var mono: array<f32, 9>;
        var tprev: array<f32, 9>;
        var tcur: array<f32, 9>;
        tprev[0] = 1.0;
        tcur[1] = 1.0;
        for (var k = 0u; k <= n; k++) {
            var ck = 0.0;
            for (var j = 0u; j <= n; j++) {
                ck = ck + vals[j] * cos(HF_PI * f32(k) * (f32(j) + 0.5) / m);
            }
            ck = ck * 2.0 / m;
            if k == 0u {
                ck = ck * 0.5;
                for (var q = 0u; q <= n; q++) {
                    mono[q] = mono[q] + ck * tprev[q];
                }
            } else {
                for (var q = 0u; q <= n; q++) {
                    mono[q] = mono[q] + ck * tcur[q];
                }
                var next: array<f32, 9>;
                for (var q = 0u; q < 8u; q++) {
                    next[q + 1u] = 2.0 * tcur[q];
                }
                for (var q = 0u; q < 9u; q++) {
                    next[q] = next[q] - tprev[q];
                }
                tprev = tcur;
                tcur = next;
            }
        }
        let r = pr_roots(mono, n);
        for (var k = 0u; k < r.n; k++) {
            if nc < 127u {
                cand[nc] = tm + r.v[k] * hw;
                nc = nc + 1u;
            }
        }
    }
    // Insertion sort of the candidates after the entry point. (Written with `for` and `break`: the same
    // sort as a `while` with a compound condition came out wrong on the GL backend with llvmpipe.)
    for (var k = 2u; k < nc; k++) {
        for (var j = k; j > 1u; j--) {
            let a = cand[j - 1u];
            let b = cand[j];
            if a <= b {
                break;
            }
            cand[j - 1u] = b;
            cand[j] = a;
        }
    }
    cand[nc] = t1;
    // The first gap between candidates whose middle is inside starts the solid.
    for (var k = 0u; k < nc; k++) {
        let ta = max(cand[k], t0);
        let tb = min(cand[k + 1u], t1);
        if tb <= ta {
            continue;
        }
        if pr_member(o + d * (0.5 * (ta + tb))) {
            hit.found = true;
            hit.t = ta;
            if k == 0u {
                hit.face = rc_entry_face(o, d);
            }
            return hit;
        }
    }
    return hit;
}

@fragment
fn fs_procedural(@builtin(position) pos: vec4<f32>) -> FsOut {
    let r = rc_begin(pos);
    let hit = pr_march(r.o, r.d);
    return rc_finish(hit, rc_hit_normal(r, hit));
}
