// hypercast: the WGSL twins of LIBRARY.md §5 (see helpers.wgsl for the section format).

// ---------------------------------------------------------------------------------------------------
// §5 Other registered functions

// @helper hf_lib_bernstein
// @needs hf_lib_powi
// The Bernstein basis of degree count − 1 at t, in elements 0..count−1 (count <= 21; the rest 0).
// The binomial coefficients C(d, i), d <= 20, are built multiplicatively: every intermediate is an
// integer below 2^24, so they are exact in f32 like the CPU's table.
fn hf_lib_bernstein(count: u32, t: f32) -> array<f32, 21> {
    var out: array<f32, 21>;
    let cnt = min(count, 21u);
    if cnt == 0u {
        return out;
    }
    let d = cnt - 1u;
    var binom = 1.0;
    for (var i = 0u; i < cnt; i++) {
        if i > 0u {
            binom = binom * f32(d - i + 1u) / f32(i);
        }
        out[i] = binom * hf_lib_powi(1.0 - t, d - i) * hf_lib_powi(t, i);
    }
    return out;
}
// @end

// @helper hf_lib_bez_count
// A control-point count trunc(v) of hfBezierVolume: 0 for NaN or <= 0, 0xffffffff (→ NaN) beyond 21.
fn hf_lib_bez_count(v: f32) -> u32 {
    if hf_is_nan(v) {
        return 0u;
    }
    let k = trunc(v);
    if k > 21.0 {
        return 0xffffffffu;
    }
    if k < 1.0 {
        return 0u;
    }
    return u32(k);
}
// @end

// @fn hfBezierVolume
// @needs hf_lib_consts, hf_lib_at3, hf_lib_r_int, hf_lib_bernstein, hf_lib_bez_count
// Trivariate Bézier field clipped to bbox = [xmin, ymin, zmin, xmax, ymax, zmax]; l, m, n are control-point
// COUNTS, m pairs with z and n with y. More than 21 points on an axis gives NaN.
fn hf_bezier_volume(x: u32, x_len: u32, l: f32, m: f32, n: f32, bbox: u32, bbox_len: u32, w: u32, w_len: u32) -> f32 {
    if x_len != 3u {
        return HF_S13;
    }
    let p = hf_lib_at3(x, x_len, 0u);
    let cl = hf_lib_bez_count(l);
    let cm = hf_lib_bez_count(m);
    let ck = hf_lib_bez_count(n);
    if cl > 21u || cm > 21u || ck > 21u {
        return hf_nan();
    }
    let b0 = hf_lib_at3(bbox, bbox_len, 0u);
    let b1 = hf_lib_at3(bbox, bbox_len, 3u);
    let u = (p.x - b0.x) / (b1.x - b0.x);
    let vy = (p.y - b0.y) / (b1.y - b0.y);
    let vz = (p.z - b0.z) / (b1.z - b0.z);
    var bu = hf_lib_bernstein(cl, u);
    var bv = hf_lib_bernstein(cm, vz);
    var bw = hf_lib_bernstein(ck, vy);
    var sum = 0.0;
    for (var i = 0u; i < cl; i++) {
        for (var j = 0u; j < cm; j++) {
            for (var k = 0u; k < ck; k++) {
                sum += bu[i] * bv[j] * bw[k] * hf_at(w, w_len, i * cm * ck + j * ck + k);
            }
        }
    }
    let cx = (b1.x - p.x) * (p.x - b0.x);
    let cy = (b1.y - p.y) * (p.y - b0.y);
    let cz = (b1.z - p.z) * (p.z - b0.z);
    return hf_lib_r_int(hf_lib_r_int(hf_lib_r_int(cx, cy), cz), sum);
}
// @end

// @helper hf_lib_roots_push
// A root list in production order; a push beyond 4 roots is dropped.
struct HfLibRoots {
    v: array<f32, 4>,
    n: u32,
}

fn hf_lib_roots_push(r: HfLibRoots, v: f32) -> HfLibRoots {
    var o = r;
    if o.n < 4u {
        o.v[o.n] = v;
        o.n = o.n + 1u;
    }
    return o;
}
// @end

// @helper hf_lib_roots_get
// @needs hf_lib_roots_push
// Root i in production order, NaN if there are fewer (the original read an uninitialised value).
fn hf_lib_roots_get(r: HfLibRoots, i: u32) -> f32 {
    var o = r;
    if i < o.n && i < 4u {
        return o.v[i];
    }
    return hf_nan();
}
// @end

// @helper hf_lib_sign
// sign(v): 0, −1 or 1 (NaN counts as positive, as in the C `else`).
fn hf_lib_sign(v: f32) -> f32 {
    if v == 0.0 {
        return 0.0;
    }
    if v < 0.0 {
        return -1.0;
    }
    return 1.0;
}
// @end

// @helper hf_lib_fdiv
// @needs hf_lib_consts, hf_lib_sign
// The solver's "safe" division: 0/0 = 0, a/0 = ±LARGE, and a quotient that would overflow is ±LARGE.
// f32/WGSL: the code's overflow test `a + b == a` is made as the f64 reference makes it, i.e. |b| at most
// half an f64 ulp of a (|b| <= |a|·2^-53, to within a factor < 2 of the exact ulp); the literal test in
// f32 would already fire for quotients above ~2^24 and give LARGE where the CPU gives the quotient.
fn hf_lib_fdiv(a: f32, b: f32) -> f32 {
    if b == 0.0 {
        if a == 0.0 {
            return 0.0;
        }
        return HF_LIB_LARGE * hf_lib_sign(a);
    }
    if a == 0.0 {
        return 0.0;
    }
    if abs(b) <= abs(a) * HF_LIB_F64_HALF_ULP {
        return HF_LIB_LARGE * hf_lib_sign(a) * hf_lib_sign(b);
    }
    return a / b;
}
// @end

// @helper hf_lib_cbrt
// f32/WGSL: C cbrt (WGSL has none): the real cube root, negative for a negative argument.
fn hf_lib_cbrt(v: f32) -> f32 {
    if v == 0.0 || hf_is_nan(v) {
        return v;
    }
    let r = pow(abs(v), 1.0 / 3.0);
    return select(r, -r, v < 0.0);
}
// @end

// @helper hf_lib_linear
// @needs hf_lib_roots_push, hf_lib_fdiv
fn hf_lib_linear(c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c1 == 0.0 {
        return out;
    }
    return hf_lib_roots_push(out, hf_lib_fdiv(-c0, c1));
}
// @end

// @helper hf_lib_quadratic
// @needs hf_lib_roots_push, hf_lib_fdiv, hf_lib_linear
fn hf_lib_quadratic(c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    if c2 == 0.0 {
        return hf_lib_linear(c1, c0);
    }
    let d = c1 * c1 - 4.0 * c2 * c0;
    var out: HfLibRoots;
    if d == 0.0 {
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1, 2.0 * c2));
    } else if d > 0.0 {
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1 + sqrt(d), 2.0 * c2));
        out = hf_lib_roots_push(out, hf_lib_fdiv(-c1 - sqrt(d), 2.0 * c2));
    }
    return out;
}
// @end

// @helper hf_lib_cubic
// @needs hf_lib_roots_push, hf_lib_fdiv, hf_lib_cbrt, hf_lib_quadratic
// f32/WGSL: acos is the prelude's hf_acos (NaN outside [-1, 1], as C; WGSL's acos is undefined there).
fn hf_lib_cubic(c3: f32, c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c3 == 0.0 {
        return hf_lib_quadratic(c2, c1, c0);
    }
    if c2 == 0.0 && c1 == 0.0 {
        return hf_lib_roots_push(out, hf_lib_cbrt(hf_lib_fdiv(-c0, c3)));
    }
    if c0 == 0.0 {
        out = hf_lib_roots_push(out, 0.0);
        var qr = hf_lib_quadratic(c3, c2, c1);
        for (var i = 0u; i < min(qr.n, 4u); i++) {
            if qr.v[i] != 0.0 {
                out = hf_lib_roots_push(out, qr.v[i]);
            }
        }
        return out;
    }
    var k: f32;
    var p: f32;
    var q: f32;
    if c2 != 0.0 {
        k = hf_lib_fdiv(-c2, 3.0 * c3);
        p = hf_lib_fdiv(3.0 * c3 * c1 - c2 * c2, -3.0 * c3 * c3);
        q = hf_lib_fdiv(2.0 * c2 * c2 * c2 - 9.0 * c3 * c2 * c1 + 27.0 * c3 * c3 * c0, -27.0 * c3 * c3 * c3);
    } else {
        k = 0.0;
        p = hf_lib_fdiv(-c1, c3);
        q = hf_lib_fdiv(-c0, c3);
    }
    let pp = p * p / 27.0 * p;
    let w = q / 4.0 * q - pp;
    if w < 0.0 {
        let a = hf_acos(hf_lib_fdiv(q, 2.0 * sqrt(pp))) / 3.0;
        // The code's literal, not 4/3.
        let t = hf_sqrt(p * 1.33333333333333);
        out = hf_lib_roots_push(out, t * cos(a) + k);
        out = hf_lib_roots_push(out, t * cos(a + (2.0 * HF_PI) / 3.0) + k);
        out = hf_lib_roots_push(out, t * cos(a + (4.0 * HF_PI) / 3.0) + k);
        return out;
    } else if w == 0.0 {
        return hf_lib_roots_push(out, 2.0 * hf_lib_cbrt(q / 2.0) + k);
    }
    return hf_lib_roots_push(out, hf_lib_cbrt(q / 2.0 + sqrt(w)) + hf_lib_cbrt(q / 2.0 - sqrt(w)) + k);
}
// @end

// @helper hf_lib_quartic
// @needs hf_lib_roots_push, hf_lib_roots_get, hf_lib_fdiv, hf_lib_cubic, hf_lib_quadratic
fn hf_lib_quartic(c4: f32, c3: f32, c2: f32, c1: f32, c0: f32) -> HfLibRoots {
    var out: HfLibRoots;
    if c0 == 0.0 {
        out = hf_lib_roots_push(out, 0.0);
        var cr = hf_lib_cubic(c4, c3, c2, c1);
        for (var i = 0u; i < min(cr.n, 4u); i++) {
            if cr.v[i] != 0.0 {
                out = hf_lib_roots_push(out, cr.v[i]);
            }
        }
        return out;
    }
    let a3 = hf_lib_fdiv(c3, c4);
    let a2 = hf_lib_fdiv(c2, c4);
    let a1 = hf_lib_fdiv(c1, c4);
    let a0 = hf_lib_fdiv(c0, c4);
    // Resolvent cubic; h is its largest root, chosen in the code's order of comparisons.
    var rc = hf_lib_cubic(-8.0, 4.0 * a2, 8.0 * a0 - 2.0 * a1 * a3, a1 * a1 - a0 * (4.0 * a2 - a3 * a3));
    var h = hf_lib_roots_get(rc, 0u);
    if rc.n == 2u {
        if rc.v[1] > h {
            h = rc.v[1];
        }
    } else if rc.n == 3u {
        if rc.v[1] > rc.v[2] {
            if rc.v[1] > h {
                h = rc.v[1];
            }
        } else if rc.v[2] > h {
            h = rc.v[2];
        }
    }
    if h * h > a0 {
        let bb = sqrt(h * h - a0);
        let m = hf_lib_fdiv(a3 * h - a1, 2.0 * bb);
        var q1 = hf_lib_quadratic(1.0, a3 / 2.0 + m, h + bb);
        for (var i = 0u; i < min(q1.n, 4u); i++) {
            out = hf_lib_roots_push(out, q1.v[i]);
        }
        var q2 = hf_lib_quadratic(1.0, a3 / 2.0 - m, h - bb);
        for (var i = 0u; i < min(q2.n, 4u); i++) {
            out = hf_lib_roots_push(out, q2.v[i]);
        }
    }
    return out;
}
// @end

// @fn hfDUni
// @needs hf_lib_consts, hf_lib_quartic, hf_lib_roots_get
// SARDF union (angle approach in quadrant I, bounded approach in quadrant III); falling through every
// test returns 0, as the original does. f32/WGSL: square roots that may be of a negative number use the
// prelude's hf_sqrt (NaN, as C; WGSL's sqrt is undefined there).
fn hf_d_uni(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    let x = f1;
    let y = f2;
    if abs(x) < HF_LIB_T7 && abs(y) < HF_LIB_T7 {
        return 0.0;
    }
    if abs(x) < HF_LIB_T7 && y > 0.0 {
        return y;
    }
    if abs(x) < HF_LIB_T7 && y < 0.0 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x > 0.0 {
        return x;
    }
    if abs(y) < HF_LIB_T7 && x < 0.0 {
        return 0.0;
    }
    if abs(y) > HF_LIB_T7 && abs(x) > HF_LIB_T7 {
        if y > 0.0 && x < 0.0 {
            return y;
        }
        if x > 0.0 && y < 0.0 {
            return x;
        }
        if x > 0.0 && y > 0.0 {
            let g = 1.0 / tan(alpha);
            let g2 = tan(alpha);
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = tan(alpha);
                let aa = t * t + 2.0 * t - 1.0;
                let b = -2.0 * t * (x + y);
                let c = x * x + y * y;
                return (-b - hf_sqrt(b * b - 4.0 * aa * c)) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
        let lim2 = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
        if x < 0.0 && y < 0.0 {
            if x >= -r || y >= -r || (x >= -2.0 * r && y >= -2.0 * r && lim2 >= r * r) {
                let xx = -(x * x) / (4.0 * r);
                let yy = -(y * y) / (4.0 * r);
                if x <= yy && y <= xx {
                    let sr = hf_sqrt(r);
                    let m = hf_lib_roots_get(hf_lib_quartic(1.0, -4.0 * sr, -4.0 * r, -4.0 * sr * (x + y), -(x * x + y * y)), 1u);
                    return -m * m;
                }
                if y > xx {
                    return y;
                }
                if yy < x {
                    return x;
                }
            } else if x - r <= y && y <= x + r {
                let b = -2.0 * x - 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b - sqrt(ds)) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return x;
                }
                if y > x + r {
                    return y;
                }
            }
        }
    }
    return 0.0;
}
// @end

// @helper hf_lib_d_int
// @needs hf_lib_consts, hf_lib_quartic, hf_lib_roots_get
// SARDF intersection (bounded approach in quadrant I, angle approach in quadrant III), shared by hfDInt
// and hfDSub; falling through every test returns 0. f32/WGSL: hf_sqrt as in hfDUni.
fn hf_lib_d_int(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    let x = f1;
    let y = f2;
    if abs(x) < HF_LIB_T7 && abs(y) < HF_LIB_T7 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x > 0.0 {
        return 0.0;
    }
    if abs(y) < HF_LIB_T7 && x < 0.0 {
        return x;
    }
    if abs(x) < HF_LIB_T7 && y > 0.0 {
        return 0.0;
    }
    if abs(x) < HF_LIB_T7 && y < 0.0 {
        return y;
    }
    if abs(y) > HF_LIB_T7 && abs(x) > HF_LIB_T7 {
        if x < 0.0 && y > 0.0 {
            return x;
        }
        if y < 0.0 && x > 0.0 {
            return y;
        }
        if x > 0.0 && y > 0.0 {
            let lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
            if x <= r || y <= r || (x <= 2.0 * r && y <= 2.0 * r && lim >= r * r) {
                let xx = (x * x) / (4.0 * r);
                let yy = (y * y) / (4.0 * r);
                if xx <= y && yy <= x {
                    let sr = hf_sqrt(r);
                    // Note the association (4·(X+Y))·sR, unlike hfDUni's ((−4)·sR)·(X+Y).
                    let m = hf_lib_roots_get(hf_lib_quartic(1.0, -4.0 * sr, -4.0 * r, 4.0 * (x + y) * sr, -(x * x + y * y)), 1u);
                    return m * m;
                }
                if xx > y {
                    return y;
                }
                if yy > x {
                    return x;
                }
            } else if x - r <= y && y <= x + r {
                let b = -2.0 * x + 4.0 * r - 2.0 * y;
                let c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
                let ds = b * b - 4.0 * 2.0 * c;
                if ds >= 0.0 {
                    return (-b + sqrt(ds)) / (2.0 * 2.0);
                }
            } else {
                if y < x - r {
                    return y;
                }
                if y > x + r {
                    return x;
                }
            }
        }
        if x < 0.0 && y < 0.0 {
            let g = 1.0 / tan(alpha);
            let g2 = tan(alpha);
            let gt = x / y;
            if gt < g && gt > g2 {
                let t = tan(alpha);
                let aa = 1.0 - t * t - 2.0 * t;
                let b = 2.0 * t * (x + y);
                let c = -x * x - y * y;
                return (-b - hf_sqrt(b * b - 4.0 * aa * c)) / (2.0 * aa);
            } else if gt >= g {
                return x;
            } else if gt <= g2 {
                return y;
            }
        }
    }
    return 0.0;
}
// @end

// @fn hfDInt
// @needs hf_lib_d_int
fn hf_d_int(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    return hf_lib_d_int(f1, f2, r, alpha);
}
// @end

// @fn hfDSub
// @needs hf_lib_d_int
// hfDSub(f1, f2, r, α) = hfDInt(f1, −f2, r, α).
fn hf_d_sub(f1: f32, f2: f32, r: f32, alpha: f32) -> f32 {
    return hf_lib_d_int(f1, -f2, r, alpha);
}
// @end

// @fn hfSawtooth
// @needs hf_lib_consts
// n − 1 terms of the Fourier series of a sawtooth; trunc(n) <= 1 (or NaN n) gives 0 and more than
// 1 000 000 terms gives NaN, as on the CPU.
fn hf_sawtooth(t: f32, n: f32, a: f32, f: f32) -> f32 {
    if hf_is_nan(n) {
        return 0.0;
    }
    let kf = trunc(n);
    if kf <= 1.0 {
        return 0.0;
    }
    if kf - 1.0 > HF_LIB_SAW_MAX_TERMS {
        return hf_nan();
    }
    let k = u32(kf);
    var res = 0.5;
    for (var i = 1u; i < k; i++) {
        let fi = f32(i);
        res -= sin(2.0 * HF_PI * fi * f * t) / fi;
    }
    return res * (2.0 / (a * HF_PI));
}
// @end
