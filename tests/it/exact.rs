//! Exact-root mode against analytic answers, in f64: the first hit must be within 1e-9 of the box
//! diagonal, including near-tangent rays and double roots.

use glam::DVec3;
use hypercast::hyperfun::{compile, Options};
use hypercast::roots::{self, Solver};
use hypercast::scene::Aabb;

fn solver(text: &str) -> Solver {
    let p = compile(text, &Options::default())
        .program
        .expect("compiles");
    roots::analyze(&p, &[]).unwrap_or_else(|e| panic!("does not qualify: {e:?}"))
}

fn first(s: &Solver, b: &Aabb, o: DVec3, d: DVec3) -> Option<f64> {
    let d = d.normalize();
    let (t0, t1) = b.clip(o, d)?;
    s.first_hit(o, d, t0, t1)
}

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn v(&mut self, s: f64) -> DVec3 {
        DVec3::new(self.f() - 0.5, self.f() - 0.5, self.f() - 0.5) * 2.0 * s
    }
}

/// The smaller root t >= 0 of |o + t d - c|² = r², by the stable quadratic formula.
fn sphere_hit(o: DVec3, d: DVec3, c: DVec3, r: f64) -> Option<f64> {
    let d = d.normalize();
    let oc = o - c;
    let b = oc.dot(d);
    let disc = b * b - (oc.dot(oc) - r * r);
    if disc < 0.0 {
        return None;
    }
    let q = -b - disc.sqrt().copysign(b);
    let (t1, t2) = ((oc.dot(oc) - r * r) / q, q);
    let (lo, hi) = (t1.min(t2), t1.max(t2));
    if lo >= 0.0 {
        Some(lo)
    } else if hi >= 0.0 {
        Some(0.0)
    } else {
        None
    }
}

fn big_box() -> Aabb {
    Aabb {
        min: DVec3::splat(-10.0),
        max: DVec3::splat(10.0),
    }
}

#[test]
fn spheres_and_ellipsoids_under_affine_maps() {
    let s = solver("m(x[3], a[1]) { array c[3]; c = [0.5, -0.25, 0.1]; m = hfSphere(x, c, 2); }");
    let b = big_box();
    let diag = b.diagonal();
    let c = DVec3::new(0.5, -0.25, 0.1);
    let mut rng = Rng(7);
    let mut hits = 0;
    for _ in 0..2000 {
        let o = rng.v(1.0).normalize() * 9.0;
        let target = c + rng.v(2.6);
        let d = target - o;
        let want = sphere_hit(o, d, c, 2.0);
        let got = first(&s, &b, o, d);
        match (got, want) {
            (Some(g), Some(w)) => {
                hits += 1;
                assert!((g - w).abs() <= 1e-9 * diag, "{o} {d}: {g} vs {w}");
            }
            (None, None) => {}
            // Only rays that graze within rounding may disagree on hit or miss.
            (g, w) => {
                let dd = d.normalize();
                let miss_distance = ((o - c) - (o - c).dot(dd) * dd).length() - 2.0;
                assert!(miss_distance.abs() < 1e-9, "{o} {d}: {g:?} vs {w:?}");
            }
        }
    }
    assert!(hits > 500, "{hits}");

    // The same sphere moved and scaled by space mappings is an ellipsoid: compare with its analytic form.
    let s = solver(
        "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; q = hfShift3D(x, 1, 2, 0); q = hfScale3D(x, 2, 1, 0.5); m = hfSphere(x, c, 1); }",
    );
    for _ in 0..500 {
        let o = rng.v(1.0).normalize() * 9.0;
        let d = DVec3::new(1.0, 2.0, 0.0) + rng.v(2.0) - o;
        // Map to the unit sphere's space: p' = ((x-1)/2, y-2, z/0.5).
        let m = |p: DVec3| DVec3::new((p.x - 1.0) / 2.0, p.y - 2.0, p.z / 0.5);
        let (om, dm) = (m(o), m(o + d.normalize()) - m(o));
        // t along the mapped direction is the same t, because the map is affine.
        let want = {
            let b2 = om.dot(dm);
            let a2 = dm.dot(dm);
            let c2 = om.dot(om) - 1.0;
            let disc = b2 * b2 - a2 * c2;
            (disc >= 0.0)
                .then(|| (-b2 - disc.sqrt()) / a2)
                .filter(|t| *t >= 0.0)
        };
        let got = first(&s, &b, o, d);
        if let (Some(g), Some(w)) = (got, want) {
            assert!((g - w).abs() <= 1e-9 * diag, "{g} vs {w}");
        } else {
            assert_eq!(got.is_some(), want.is_some(), "{o} {d}");
        }
    }
}

#[test]
fn near_tangent_rays_and_double_roots() {
    let s = solver("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 1); }");
    let b = big_box();
    let diag = b.diagonal();
    for delta in [1e-3, 1e-6, 1e-9] {
        let o = DVec3::new(-5.0, 1.0 - delta, 0.0);
        let want = sphere_hit(o, DVec3::X, DVec3::ZERO, 1.0).unwrap();
        let got = first(&s, &b, o, DVec3::X).expect("a near-tangent ray hits");
        assert!(
            (got - want).abs() <= 1e-9 * diag.max(1.0) + 1e-5 * delta.sqrt(),
            "δ={delta}: {got} vs {want}"
        );
    }
    // Exactly tangent: a double root at x = 0, which touches the solid (F = 0 there).
    let got =
        first(&s, &b, DVec3::new(-5.0, 1.0, 0.0), DVec3::X).expect("the tangent point is a hit");
    assert!((got - 5.0).abs() <= 1e-9 * diag, "{got}");
    assert_eq!(
        first(&s, &b, DVec3::new(-5.0, 1.0 + 1e-6, 0.0), DVec3::X),
        None
    );

    // A quartic double root: the ray z = 1 along x grazes the top of the torus tube at x = ±2.
    let t = solver("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfTorusZ(x, c, 2, 1); }");
    let got = first(&t, &b, DVec3::new(-6.0, 0.0, 1.0), DVec3::X).expect("grazes the tube");
    assert!((got - 4.0).abs() <= 1e-6, "{got}");
    // Just below, it crosses the tube: compare with the quartic's real roots.
    let z: f64 = 1.0 - 1e-4;
    // (x² + z² + 3)² = 16x²  ⇒  x² - 4|x| + z² + 3 = 0  ⇒  |x| = 2 ± sqrt(1 - z²); the first hit is at
    // x = -(2 + sqrt(1 - z²)), that is t = 6 - 2 - sqrt(1 - z²).
    let want = 4.0 - (1.0 - z * z).sqrt();
    let got = first(&t, &b, DVec3::new(-6.0, 0.0, z), DVec3::X).unwrap();
    assert!((got - want).abs() <= 1e-9 * diag, "{got} vs {want}");
}

#[test]
fn cylinders_blocks_tori_and_csg() {
    let b = big_box();
    let diag = b.diagonal();
    // A block is three slabs: against the slab method.
    let s =
        solver("m(x[3], a[1]) { array v[3]; v = [-1, -2, -0.5]; m = hfBlock(x, v, 2, 3, 1.5); }");
    let bx = Aabb {
        min: DVec3::new(-1.0, -2.0, -0.5),
        max: DVec3::new(1.0, 1.0, 1.0),
    };
    let mut rng = Rng(11);
    for _ in 0..1000 {
        let o = rng.v(1.0).normalize() * 9.0;
        let d = (rng.v(1.5) - o).normalize();
        let want = bx.clip(o, d).map(|r| r.0);
        match (first(&s, &b, o, d), want) {
            (Some(g), Some(w)) => assert!((g - w).abs() <= 1e-9 * diag, "{g} vs {w}"),
            (g, w) => assert_eq!(g.is_some(), w.is_some(), "{o} {d}"),
        }
    }
    // A capped cylinder: hfCylinderZ & slabs, against the analytic side and caps.
    let s = solver("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfCylinderZ(x, c, 1) & (x[3] + 1) & (1 - x[3]); }");
    for _ in 0..1000 {
        let o = rng.v(1.0).normalize() * 9.0;
        let d = (rng.v(1.5) - o).normalize();
        // Side: x² + y² = 1 with |z| <= 1; caps: z = ±1 with x² + y² <= 1.
        let mut cands = Vec::new();
        let (a2, b2, c2) = (
            d.x * d.x + d.y * d.y,
            o.x * d.x + o.y * d.y,
            o.x * o.x + o.y * o.y - 1.0,
        );
        let disc = b2 * b2 - a2 * c2;
        if disc >= 0.0 && a2 > 0.0 {
            for t in [(-b2 - disc.sqrt()) / a2, (-b2 + disc.sqrt()) / a2] {
                if (o.z + t * d.z).abs() <= 1.0 {
                    cands.push(t);
                }
            }
        }
        for zc in [-1.0, 1.0] {
            let t = (zc - o.z) / d.z;
            let p = o + t * d;
            if p.x * p.x + p.y * p.y <= 1.0 {
                cands.push(t);
            }
        }
        let want = cands
            .into_iter()
            .filter(|t| *t >= 0.0)
            .min_by(f64::total_cmp);
        match (first(&s, &b, o, d), want) {
            (Some(g), Some(w)) => assert!((g - w).abs() <= 1e-9 * diag, "{g} vs {w}"),
            (g, w) => assert_eq!(g.is_some(), w.is_some(), "{o} {d}"),
        }
    }
    // Block minus sphere, and the torus: against the CPU reference renderer sampled very finely.
    for text in [
        "m(x[3], a[1]) { array v[3], c[3]; v = [-1, -1, -1]; c = [1, 1, 1]; m = hfBlock(x, v, 2, 2, 2) \\ hfSphere(x, c, 1.2); }",
        "m(x[3], a[1]) { array c[3]; c = [0.2, 0, 0]; q = hfRotate3DX(x, 0.7); m = hfTorusY(x, c, 1.5, 0.5); }",
        // A soft object (piecewise polynomial along rays), cut by a plane.
        "m(x[3], a[1]) { array a0[4], b0[4], c0[4], d[4]; a0 = [0, 0.9, -0.6, 0.2]; b0 = [0, 0.3, 0.5, -0.8]; \
         c0 = [0, 0.2, -0.4, 0.6]; d = [1.2, 0.9, 1, 0.8]; q = hfShift3D(x, 0.1, 0, 0); m = hfSoft(x, a0, b0, c0, d, 0.3) & (x[3] + 0.5); }",
    ] {
        let s = solver(text);
        let program = compile(text, &Options::default()).program.unwrap();
        let tape = hypercast::eval::Tape::new(&program, &Default::default());
        let bb = Aabb { min: DVec3::splat(-2.5), max: DVec3::splat(2.5) };
        let cam = hypercast::scene::Camera::orbit(DVec3::ZERO, 30.0, 20.0, 9.0, hypercast::scene::Projection::Perspective(40.0));
        let mut st = hypercast::scene::Settings::new(24, 24, bb, cam);
        st.sampling = hypercast::scene::Sampling::Steps(64);
        let reference = hypercast::cpu_render::render(&tape, &st, 64);
        let exact = roots::depths(&s, &st);
        let mut both = 0;
        for (r, e) in reference.depth.iter().zip(&exact) {
            if let (true, Some((t, _))) = (r.is_finite(), e) {
                both += 1;
                assert!((r - t).abs() <= 1e-9 * bb.diagonal(), "{text}: {r} vs {t}");
            }
        }
        assert!(both > 30, "{text}: {both}");
    }
}

/// What `depths` takes from the neighbouring pixel (Newton from its hit, a Bernstein proof that the
/// root it reaches is the first, a proof of a miss, the Taylor form at the eye) must not change what
/// is found: every pixel against the solver asked about that ray alone, from a near and a far eye.
#[test]
fn a_whole_image_finds_what_each_ray_alone_finds() {
    for text in [
        // A lone quartic (the Taylor form at the eye), a lone quadric (interpolated), and a cubic.
        "m(x[3], a[1]) { array c[3]; c = [0.3, -0.2, 0.1]; q = hfRotate3DX(x, 0.5); m = hfTorusY(x, c, 2.5, 0.8); }",
        "m(x[3], a[1]) { array c[3]; c = [0.2, 0.1, 0]; m = hfEllipsoid(x, c, 3, 2, 1.5); }",
        "m(x[3], a[1]) { m = 4 - x[1]*x[1]*x[1]/3 - x[2]*x[2] - x[3]*x[3] - x[1]*x[2]; }",
        // A soft object alone and cut by a plane (its pieces composed from the terms' Taylor forms).
        "m(x[3], a[1]) { array a0[4], b0[4], c0[4], d[4]; a0 = [0, 1.8, -1.2, 0.4]; b0 = [0, 0.6, 1, -1.6]; \
         c0 = [0, 0.4, -0.8, 1.2]; d = [2.4, 1.8, 2, 1.6]; m = hfSoft(x, a0, b0, c0, d, 0.3); }",
        "m(x[3], a[1]) { array a0[4], b0[4], c0[4], d[4]; a0 = [0, 1.8, -1.2, 0.4]; b0 = [0, 0.6, 1, -1.6]; \
         c0 = [0, 0.4, -0.8, 1.2]; d = [2.4, 1.8, 2, 1.6]; m = hfSoft(x, a0, b0, c0, d, 0.3) & (x[3] + 0.5); }",
    ] {
        let s = solver(text);
        let bbox = Aabb {
            min: DVec3::splat(-4.0),
            max: DVec3::splat(4.0),
        };
        for distance in [11.0, 60.0] {
            let cam = hypercast::scene::Camera::orbit(
                DVec3::ZERO,
                30.0,
                35.0,
                distance,
                hypercast::scene::Projection::Perspective(if distance > 20.0 { 8.0 } else { 45.0 }),
            );
            let st = hypercast::scene::Settings::new(64, 48, bbox, cam);
            let image = roots::depths(&s, &st);
            let (mut hits, mut misses) = (0, 0);
            for (k, got) in image.iter().enumerate() {
                let (o, d) = st.camera.ray(k as u32 % 64, k as u32 / 64, 64, 48);
                let want = bbox.clip(o, d).and_then(|(t0, t1)| s.first_hit(o, d, t0, t1));
                match (got.map(|(t, _)| t), want) {
                    (Some(g), Some(w)) => {
                        assert!((g - w).abs() <= 1e-9 * bbox.diagonal(), "{text}: pixel {k}: {g} vs {w}");
                        hits += 1;
                    }
                    (None, None) => misses += 1,
                    (g, w) => panic!("{text}, distance {distance}: pixel {k}: {g:?} vs {w:?}"),
                }
            }
            assert!(hits > 300 && misses > 300, "{text}: {hits} hits, {misses} misses");
        }
    }
}
