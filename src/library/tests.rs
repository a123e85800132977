//! The library's bodies in f64 at hand-computed points, edge cases and short arrays (the twins of
//! `eval::library` beside them where a test mixes both).

use super::testing::{lib, Arg::*};
use super::{EPS, S11, S11B, S13};
use crate::builtins::Func;
use crate::eval::library::{bezier_volume, d_int, d_sub, d_uni};

const C0: [f64; 3] = [0.0, 0.0, 0.0];

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn quadrics_at_hand_computed_points() {
    let c = [0.2, -0.1, 0.3];
    assert_eq!(lib(Func::Sphere, &mut [A(&c), A(&c), R(1.1)]), 1.1 * 1.1);
    assert!(close(
        lib(Func::Sphere, &mut [A(&[1.2, -0.1, 0.3]), A(&c), R(1.1)]),
        0.21
    ));
    // Point on the ellipsoid's x semi-axis end, and at its centre.
    assert!(close(
        lib(
            Func::Ellipsoid,
            &mut [A(&[1.7, -0.1, 0.3]), A(&c), R(1.5), R(0.8), R(1.2)]
        ),
        0.0
    ));
    assert_eq!(
        lib(Func::Ellipsoid, &mut [A(&c), A(&c), R(1.5), R(0.8), R(1.2)]),
        1.0
    );
    assert_eq!(
        lib(
            Func::Ellipsoid,
            &mut [A(&c), A(&c), R(1e-7), R(0.8), R(1.2)]
        ),
        S13
    );
    // Cylinders ignore their axis coordinate.
    assert!(close(
        lib(Func::CylinderX, &mut [A(&[5.0, 0.3, 0.4]), A(&C0), R(1.0)]),
        0.75
    ));
    assert!(close(
        lib(Func::CylinderY, &mut [A(&[0.3, 5.0, 0.4]), A(&C0), R(1.0)]),
        0.75
    ));
    assert!(close(
        lib(Func::CylinderZ, &mut [A(&[0.3, 0.4, 5.0]), A(&C0), R(1.0)]),
        0.75
    ));
    assert!(close(
        lib(
            Func::EllCylX,
            &mut [A(&[9.0, 1.0, 1.0]), A(&C0), R(2.0), R(4.0)]
        ),
        1.0 - 0.25 - 0.0625
    ));
    assert!(close(
        lib(
            Func::EllCylY,
            &mut [A(&[1.0, 9.0, 1.0]), A(&C0), R(2.0), R(4.0)]
        ),
        1.0 - 0.25 - 0.0625
    ));
    assert!(close(
        lib(
            Func::EllCylZ,
            &mut [A(&[1.0, 1.0, 9.0]), A(&C0), R(2.0), R(4.0)]
        ),
        1.0 - 0.25 - 0.0625
    ));
    assert_eq!(
        lib(
            Func::EllCylZ,
            &mut [A(&[1.0, 1.0, 9.0]), A(&C0), R(0.0), R(4.0)]
        ),
        S13
    );
    // Cones: radius R at distance 1 from the apex is on the surface.
    assert!(close(
        lib(Func::ConeX, &mut [A(&[1.0, 0.5, 0.0]), A(&C0), R(0.5)]),
        0.0
    ));
    assert!(close(
        lib(Func::ConeY, &mut [A(&[0.0, 2.0, 0.6]), A(&C0), R(0.5)]),
        4.0 - 1.44
    ));
    assert!(close(
        lib(Func::ConeZ, &mut [A(&[0.3, 0.4, 1.0]), A(&C0), R(0.5)]),
        0.0
    ));
    assert!(close(
        lib(
            Func::EllConeX,
            &mut [A(&[2.0, 1.0, 1.0]), A(&C0), R(0.5), R(2.0)]
        ),
        4.0 - 4.0 - 0.25
    ));
    assert!(close(
        lib(
            Func::EllConeY,
            &mut [A(&[1.0, 2.0, 1.0]), A(&C0), R(0.5), R(2.0)]
        ),
        4.0 - 4.0 - 0.25
    ));
    assert!(close(
        lib(
            Func::EllConeZ,
            &mut [A(&[1.0, 1.0, 2.0]), A(&C0), R(0.5), R(2.0)]
        ),
        4.0 - 4.0 - 0.25
    ));
}

#[test]
fn wrong_point_length_gives_the_sentinels() {
    let x4 = [0.0; 4];
    assert_eq!(lib(Func::Sphere, &mut [A(&x4), A(&C0), R(1.0)]), S13);
    assert_eq!(
        lib(
            Func::ConvPoint,
            &mut [A(&[0.0, 0.0]), A(&C0), A(&[1.0]), R(0.0)]
        ),
        S13
    );
    assert_eq!(lib(Func::DConeX, &mut [A(&x4), A(&C0), R(1.0)]), S11);
    assert_eq!(lib(Func::DConeZ, &mut [A(&[]), A(&C0), R(1.0)]), S11);
    assert_eq!(
        lib(
            Func::DCylinder,
            &mut [A(&x4), A(&C0), A(&[1.0, 0.0, 0.0]), R(1.0)]
        ),
        S11B
    );
}

#[test]
fn tori_on_their_core_circle() {
    let c = [0.1, 0.2, 0.3];
    assert!(close(
        lib(
            Func::TorusX,
            &mut [A(&[0.1, 1.2, 0.3]), A(&c), R(1.0), R(0.25)]
        ),
        0.0625
    ));
    assert!(close(
        lib(
            Func::TorusY,
            &mut [A(&[0.1, 0.2, -0.7]), A(&c), R(1.0), R(0.25)]
        ),
        0.0625
    ));
    assert!(close(
        lib(
            Func::TorusZ,
            &mut [A(&[1.1, 0.2, 0.3]), A(&c), R(1.0), R(0.25)]
        ),
        0.0625
    ));
    // The exact-distance tori are r0 there, and 0 on the surface.
    assert!(close(
        lib(
            Func::DTorusZ,
            &mut [A(&[1.1, 0.2, 0.3]), A(&c), R(1.0), R(0.25)]
        ),
        0.25
    ));
    assert!(close(
        lib(
            Func::DTorusX,
            &mut [A(&[0.1, 1.45, 0.3]), A(&c), R(1.0), R(0.25)]
        ),
        0.0
    ));
    assert!(close(
        lib(
            Func::DTorusY,
            &mut [A(&[0.1, 0.2, 0.3]), A(&c), R(1.0), R(0.25)]
        ),
        -(1.0 - 0.25)
    ));
}

#[test]
fn block_signs() {
    let v = [-0.6, -0.4, -0.8];
    assert!(
        lib(
            Func::Block,
            &mut [A(&[0.0, 0.0, 0.0]), A(&v), R(1.2), R(0.8), R(1.6)]
        ) > 0.0
    );
    assert!(
        lib(
            Func::Block,
            &mut [A(&[0.7, 0.0, 0.0]), A(&v), R(1.2), R(0.8), R(1.6)]
        ) < 0.0
    );
    assert!(
        lib(
            Func::Block,
            &mut [A(&[0.0, 0.0, -0.9]), A(&v), R(1.2), R(0.8), R(1.6)]
        ) < 0.0
    );
    assert_eq!(
        lib(
            Func::Block,
            &mut [A(&[0.0, 0.0, 0.0]), A(&v), R(1.2), R(-0.1), R(1.6)]
        ),
        S13
    );
    // On a face the R-intersection is exactly 0.
    assert_eq!(
        lib(
            Func::Block,
            &mut [A(&[0.6, 0.0, 0.0]), A(&v), R(1.2), R(0.8), R(1.6)]
        ),
        0.0
    );
}

#[test]
fn superellipsoid_with_exponents_one_is_the_ellipsoid() {
    let p = [0.3, -0.2, 0.1];
    let e = lib(
        Func::Ellipsoid,
        &mut [A(&p), A(&C0), R(1.0), R(0.8), R(0.6)],
    );
    assert!(close(
        lib(
            Func::Superell,
            &mut [A(&p), A(&C0), R(1.0), R(0.8), R(0.6), R(1.0), R(1.0)]
        ),
        e
    ));
    assert_eq!(
        lib(
            Func::Superell,
            &mut [A(&p), A(&C0), R(1.0), R(0.8), R(0.6), R(0.0), R(1.0)]
        ),
        S13
    );
}

#[test]
fn blobs() {
    let x0 = [0.0, 10.0];
    let y0 = [0.0, 0.0];
    let z0 = [0.0, 0.0];
    // At a blob centre the far blob contributes ~0.
    assert!(close(
        lib(
            Func::Blobby,
            &mut [
                A(&C0),
                A(&x0),
                A(&y0),
                A(&z0),
                A(&[2.0, 2.0]),
                A(&[1.5, 1.0]),
                R(0.5)
            ]
        ),
        1.0
    ));
    assert_eq!(
        lib(
            Func::Blobby,
            &mut [A(&C0), A(&[]), A(&[]), A(&[]), A(&[]), A(&[]), R(0.5)]
        ),
        S13
    );
    // Metaball: centre gives b; at r = d/2 the second piece 1.5·b·(1/2)².
    let mb = lib(
        Func::Metaball,
        &mut [
            A(&C0),
            A(&x0),
            A(&y0),
            A(&z0),
            A(&[2.0, 1.0]),
            A(&[1.0, 1.0]),
            R(0.0),
        ],
    );
    assert!(close(mb, 2.0));
    let mb = lib(
        Func::Metaball,
        &mut [
            A(&[0.5, 0.0, 0.0]),
            A(&[0.0]),
            A(&[0.0]),
            A(&[0.0]),
            A(&[2.0]),
            A(&[1.0]),
            R(0.0),
        ],
    );
    assert!(close(mb, 1.5 * 2.0 * 0.25));
    // Soft: 1 at the centre, 0 at r = d.
    assert!(close(
        lib(
            Func::Soft,
            &mut [A(&C0), A(&[0.0]), A(&[0.0]), A(&[0.0]), A(&[1.0]), R(0.25)]
        ),
        0.75
    ));
    assert!(close(
        lib(
            Func::Soft,
            &mut [
                A(&[1.0, 0.0, 0.0]),
                A(&[0.0]),
                A(&[0.0]),
                A(&[0.0]),
                A(&[1.0]),
                R(0.0)
            ]
        ),
        0.0
    ));
}

#[test]
fn noise_is_zero_at_origin() {
    assert_eq!(
        lib(Func::NoiseG, &mut [A(&C0), R(0.4), R(3.0), R(0.7)]),
        0.0
    );
    assert!(
        lib(
            Func::NoiseG,
            &mut [A(&[0.1, 0.2, 0.3]), R(0.4), R(3.0), R(0.7)]
        ) != 0.0
    );
}

#[test]
fn convolution() {
    // A point primitive at distance 0 gives 1.
    assert!(close(
        lib(Func::ConvPoint, &mut [A(&C0), A(&C0), A(&[1.3]), R(0.25)]),
        0.75
    ));
    // Line: zero length is the run-time error, here NaN.
    assert!(lib(
        Func::ConvLine,
        &mut [
            A(&C0),
            A(&[1.0, 1.0, 1.0]),
            A(&[1.0, 1.0, 1.0]),
            A(&[1.0]),
            R(0.0)
        ]
    )
    .is_nan());
    assert!(lib(
        Func::ConvCurve,
        &mut [
            A(&C0),
            A(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            A(&[1.0]),
            R(0.0)
        ]
    )
    .is_nan());
    // A segment's field is symmetric about its middle, and a curve of one segment equals the line.
    let b = [-1.0, 0.0, 0.0];
    let e = [1.0, 0.0, 0.0];
    let f1 = lib(
        Func::ConvLine,
        &mut [A(&[0.3, 0.5, 0.0]), A(&b), A(&e), A(&[1.1]), R(0.0)],
    );
    let f2 = lib(
        Func::ConvLine,
        &mut [A(&[-0.3, 0.5, 0.0]), A(&b), A(&e), A(&[1.1]), R(0.0)],
    );
    assert!(f1 > 0.0 && (f1 - f2).abs() < 1e-12);
    let cv = lib(
        Func::ConvCurve,
        &mut [
            A(&[0.3, 0.5, 0.0]),
            A(&[-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]),
            A(&[1.1]),
            R(0.0),
        ],
    );
    assert_eq!(cv, f1);
    // On its segment LineR's field is clamped at 1, so the value is 1 − T with 0 < T < 1.
    let lr = lib(
        Func::ConvLineR,
        &mut [A(&C0), A(&[0.0, -0.7, 0.0]), A(&[0.0, 0.7, 0.1]), R(0.3)],
    );
    assert!(lr > 0.0 && lr < 1.0);
    assert_eq!(
        lib(Func::ConvLineR, &mut [A(&C0), A(&[]), A(&[]), R(0.3)]),
        0.0
    );
    // The mesh of one triangle equals the triangle.
    let v = [0.0, 0.0, -0.5, 1.0, 0.0, -0.5, 0.0, 1.0, -0.5];
    let p = [0.2, 0.3, 0.1];
    let t1 = lib(Func::ConvTriangle, &mut [A(&p), A(&v), A(&[1.2]), R(0.0)]);
    let t2 = lib(
        Func::ConvMesh,
        &mut [A(&p), A(&v), A(&[1.0, 2.0, 3.0]), A(&[1.2]), R(0.0)],
    );
    assert!(t1 > 0.0 && t1.is_finite());
    assert_eq!(t1, t2);
    assert!(lib(
        Func::ConvMesh,
        &mut [A(&p), A(&v), A(&[0.0, 2.0, 3.0]), A(&[1.2]), R(0.0)]
    )
    .is_nan());
    assert!(lib(
        Func::ConvMesh,
        &mut [A(&p), A(&v), A(&[1.0, 2.0, 4.0]), A(&[1.2]), R(0.0)]
    )
    .is_nan());
}

#[test]
fn conv_arc_mutates_its_arrays() {
    let p = [0.5, 0.4, 0.1];
    let mut th = [200.0];
    let mut ang = [0.0];
    let f = lib(
        Func::ConvArc,
        &mut [
            A(&p),
            A(&C0),
            A(&[0.9]),
            M(&mut th),
            A(&[0.0, 0.0, 1.0]),
            M(&mut ang),
            A(&[1.5]),
            R(0.3),
        ],
    );
    assert!(f.is_finite());
    assert_eq!(th[0], 180.0);
    assert_eq!(ang[0], EPS);
    let g = lib(
        Func::ConvArc,
        &mut [
            A(&p),
            A(&C0),
            A(&[0.9]),
            M(&mut th),
            A(&[0.0, 0.0, 1.0]),
            M(&mut ang),
            A(&[1.5]),
            R(0.3),
        ],
    );
    assert!(g.is_finite() && g != f);
    assert_eq!(ang[0], EPS + EPS);
    let mut th = [400.0];
    lib(
        Func::ConvArc,
        &mut [
            A(&p),
            A(&C0),
            A(&[0.9]),
            M(&mut th),
            A(&[0.0, 0.0, 1.0]),
            M(&mut ang),
            A(&[1.5]),
            R(0.3),
        ],
    );
    assert_eq!(th[0], 180.0);
}

#[test]
fn blends() {
    // With a0 = 0 the blends are the plain R-functions.
    assert!(close(
        lib(
            Func::BlendUni,
            &mut [R(3.0), R(4.0), R(0.0), R(1.0), R(1.0)]
        ),
        12.0
    ));
    assert!(close(
        lib(
            Func::BlendInt,
            &mut [R(3.0), R(4.0), R(0.0), R(1.0), R(1.0)]
        ),
        2.0
    ));
    assert!(close(
        lib(
            Func::BlendUni,
            &mut [R(0.0), R(0.0), R(0.5), R(1.0), R(1.0)]
        ),
        0.5
    ));
}

#[test]
fn space_mappings_move_the_point() {
    let mut p = [1.0, 2.0, 3.0];
    assert_eq!(
        lib(Func::Shift3D, &mut [M(&mut p), R(0.5), R(-1.0), R(2.0)]),
        1.0
    );
    assert_eq!(p, [0.5, 3.0, 1.0]);
    assert_eq!(
        lib(Func::Scale3D, &mut [M(&mut p), R(0.5), R(3.0), R(-1.0)]),
        1.0
    );
    assert_eq!(p, [1.0, 1.0, -1.0]);
    assert_eq!(
        lib(
            Func::Stretch3D,
            &mut [M(&mut p), A(&[1.0, 0.0, 1.0]), R(2.0), R(4.0), R(2.0)]
        ),
        1.0
    );
    assert_eq!(p, [1.0, 0.25, 0.0]);

    let q = [0.3, -0.7, 1.1];
    for rot in [Func::Rotate3DX, Func::Rotate3DY, Func::Rotate3DZ] {
        let mut p = q;
        assert_eq!(lib(rot, &mut [M(&mut p), R(0.9)]), 1.0);
        assert!(p != q);
        assert_eq!(lib(rot, &mut [M(&mut p), R(-0.9)]), 1.0);
        for (a, b) in p.iter().zip(q) {
            assert!((a - b).abs() < 1e-14);
        }
    }
    let mut p = [1.0, 0.0, 5.0];
    lib(
        Func::Rotate3DZ,
        &mut [M(&mut p), R(std::f64::consts::FRAC_PI_2)],
    );
    assert!(p[0].abs() < 1e-15 && (p[1] + 1.0).abs() < 1e-15 && p[2] == 5.0);

    // Twist at the start of the range is a rotation by θ1; taper scales the cross coordinates.
    let mut p = [-1.0, 0.3, 0.4];
    assert_eq!(
        lib(
            Func::TwistX,
            &mut [M(&mut p), R(-1.0), R(1.0), R(0.5), R(1.2)]
        ),
        1.0
    );
    let mut r = [-1.0, 0.3, 0.4];
    lib(Func::Rotate3DX, &mut [M(&mut r), R(0.5)]);
    assert_eq!(p, r);
    let mut p = [0.4, 0.0, 0.3];
    assert_eq!(
        lib(
            Func::TwistY,
            &mut [M(&mut p), R(-1.0), R(1.0), R(0.0), R(0.0)]
        ),
        1.0
    );
    assert_eq!(p, [0.4, 0.0, 0.3]);
    let mut p = [0.4, 0.2, 1.0];
    assert_eq!(
        lib(
            Func::TwistZ,
            &mut [M(&mut p), R(-1.0), R(1.0), R(0.0), R(1.0)]
        ),
        1.0
    );
    let mut r = [0.4, 0.2, 1.0];
    lib(Func::Rotate3DZ, &mut [M(&mut r), R(1.0)]);
    assert_eq!(p, r);

    let mut p = [0.0, 1.0, 2.0];
    assert_eq!(
        lib(
            Func::TaperX,
            &mut [M(&mut p), R(-1.0), R(1.0), R(1.0), R(0.5)]
        ),
        1.0
    );
    assert!(close(p[1], 1.0 / 0.75) && close(p[2], 2.0 / 0.75) && p[0] == 0.0);
    let mut p = [1.0, 5.0, 2.0];
    assert_eq!(
        lib(
            Func::TaperY,
            &mut [M(&mut p), R(-1.0), R(1.0), R(1.0), R(0.5)]
        ),
        1.0
    );
    assert_eq!(p, [2.0, 5.0, 4.0]);
    let mut p = [1.0, 2.0, -5.0];
    assert_eq!(
        lib(
            Func::TaperZ,
            &mut [M(&mut p), R(-1.0), R(1.0), R(1e-9), R(0.5)]
        ),
        1.0
    );
    assert_eq!(p, [1.0, 2.0, -5.0]);

    // At the target the cubic map moves the point back to the source.
    let mut p = [0.2, 1.2, 0.0];
    let (s, t, b) = ([0.0, 0.8, 0.0], [0.2, 1.2, 0.0], [0.7, 0.7, 0.7]);
    assert_eq!(
        lib(Func::SpaceMapCubic, &mut [M(&mut p), A(&s), A(&t), A(&b)]),
        1.0
    );
    assert!(close(p[0], 0.0) && close(p[1], 0.8) && p[2] == 0.0);
    let mut p = [0.2, 1.2, 0.0];
    assert_eq!(
        lib(Func::SpaceMapExp, &mut [M(&mut p), A(&s), A(&t), A(&b)]),
        1.0
    );
    assert!(close(p[0], 0.0) && close(p[1], 0.8));
    // Far away the cubic map does nothing, the exponential one a little.
    let mut p = [9.0, 9.0, 9.0];
    lib(Func::SpaceMapCubic, &mut [M(&mut p), A(&s), A(&t), A(&b)]);
    assert_eq!(p, [9.0, 9.0, 9.0]);

    // Short point arrays: the existing components are written, nothing panics.
    let mut p = [1.0];
    lib(Func::Shift3D, &mut [M(&mut p), R(0.5), R(0.0), R(0.0)]);
    assert_eq!(p, [0.5]);
}

#[test]
fn sardf_operations() {
    for &(a, b) in &[
        (0.3, 0.5),
        (-0.2, 0.4),
        (-0.3, -0.25),
        (0.6, -0.1),
        (0.05, 0.07),
        (-0.01, -0.02),
    ] {
        assert_eq!(d_sub(a, b, 0.3, 0.5), d_int(a, -b, 0.3, 0.5));
    }
    // Opposite signs: union takes the positive one, intersection the negative one.
    assert_eq!(d_uni(-0.2, 0.4, 0.3, 0.5), 0.4);
    assert_eq!(d_int(-0.2, 0.4, 0.3, 0.5), -0.2);
    // Far from each other (outside the band) the bounded approach is max/min.
    assert_eq!(d_uni(-5.0, -0.5, 0.3, 0.5), -0.5);
    assert_eq!(d_int(5.0, 0.5, 0.3, 0.5), 0.5);
    // Inside the bounded region the quartic branch is used and lies between the two and the min/max.
    let u = d_uni(-0.05, -0.06, 0.3, 0.5);
    assert!(u.is_finite() && u > -0.05, "{u}");
    let i = d_int(0.05, 0.06, 0.3, 0.5);
    assert!(i.is_finite() && i < 0.05, "{i}");
    assert_eq!(d_uni(0.0, 0.0, 0.3, 0.5), 0.0);
    assert_eq!(d_int(f64::NAN, 1.0, 0.3, 0.5), 0.0);
    // Blends: outside the band max/min, inside a smooth value above max (union) / below min (int).
    assert_eq!(lib(Func::DBlendUni, &mut [R(1.0), R(-1.0), R(0.2)]), 1.0);
    assert_eq!(lib(Func::DBlendInt, &mut [R(1.0), R(-1.0), R(0.2)]), -1.0);
    assert!(lib(Func::DBlendUni, &mut [R(0.1), R(0.1), R(0.2)]) > 0.1);
    assert!(lib(Func::DBlendInt, &mut [R(0.1), R(0.1), R(0.2)]) < 0.1);
    assert_eq!(
        lib(Func::DBlendUni, &mut [R(f64::NAN), R(0.0), R(0.2)]),
        0.0
    );
}

#[test]
fn distance_primitives() {
    // Cone: on the axis the distance is |w|·sin(atan R) inside.
    let d = lib(Func::DConeZ, &mut [A(&[0.0, 0.0, 2.0]), A(&C0), R(1.0)]);
    assert!(close(d, 2.0 * std::f64::consts::FRAC_1_SQRT_2));
    assert!(close(
        lib(Func::DConeX, &mut [A(&[1.0, 1.0, 0.0]), A(&C0), R(1.0)]),
        0.0
    ));
    assert!(lib(Func::DConeY, &mut [A(&[3.0, 0.1, 0.0]), A(&C0), R(1.0)]) < 0.0);
    // Cylinder along x of radius 0.4.
    assert!(close(
        lib(
            Func::DCylinder,
            &mut [A(&[5.0, 0.3, 0.0]), A(&C0), A(&[2.0, 0.0, 0.0]), R(0.4)]
        ),
        0.1
    ));
    // Ellipsoid: on the minor axis the nearest point is the minor vertex (Newton stops at |s| < 1e-6,
    // hence the tolerance); outside on the major axis the gap, negative.
    assert!(
        (lib(
            Func::DEllipsoid,
            &mut [A(&[0.0, 0.3, 0.0]), A(&C0), R(1.2), R(0.7), R(0.9)]
        ) - 0.4)
            .abs()
            < 1e-5
    );
    assert!(
        (lib(
            Func::DEllipsoid,
            &mut [A(&[2.0, 0.0, 0.0]), A(&C0), R(1.2), R(0.7), R(0.9)]
        ) + 0.8)
            .abs()
            < 1e-6
    );
    assert_eq!(
        lib(
            Func::DEllipsoid,
            &mut [A(&C0), A(&C0), R(1.2), R(0.0), R(0.9)]
        ),
        S13
    );
}

#[test]
fn short_slices_never_panic() {
    let e: [f64; 0] = [];
    let mut m: [f64; 0] = [];
    let one = [1.0];
    let p = [0.1, 0.2, 0.3];
    let mut results = vec![
        lib(Func::Sphere, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::Ellipsoid, &mut [A(&p), A(&e), R(1.0), R(1.0), R(1.0)]),
        lib(Func::CylinderX, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::CylinderY, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::CylinderZ, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::EllCylX, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::EllCylY, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::EllCylZ, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::TorusX, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
        lib(Func::TorusY, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
        lib(Func::TorusZ, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
        lib(Func::ConeX, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::ConeY, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::ConeZ, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::EllConeX, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::EllConeY, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::EllConeZ, &mut [A(&p), A(&e), R(1.0), R(1.0)]),
        lib(Func::Block, &mut [A(&p), A(&e), R(1.0), R(1.0), R(1.0)]),
        lib(
            Func::Superell,
            &mut [A(&p), A(&e), R(1.0), R(1.0), R(1.0), R(1.0), R(1.0)],
        ),
        lib(
            Func::Blobby,
            &mut [A(&e), A(&one), A(&e), A(&e), A(&e), A(&e), R(0.1)],
        ),
        lib(
            Func::Metaball,
            &mut [A(&e), A(&one), A(&e), A(&e), A(&e), A(&one), R(0.1)],
        ),
        lib(
            Func::Soft,
            &mut [A(&e), A(&one), A(&e), A(&e), A(&e), R(0.1)],
        ),
        lib(Func::NoiseG, &mut [A(&e), R(1.0), R(1.0), R(1.0)]),
        lib(Func::ConvPoint, &mut [A(&p), A(&e), A(&one), R(0.1)]),
        lib(Func::ConvLine, &mut [A(&p), A(&e), A(&e), A(&one), R(0.1)]),
        lib(Func::ConvCurve, &mut [A(&p), A(&e), A(&one), R(0.1)]),
        lib(
            Func::ConvLineR,
            &mut [A(&p), A(&e), A(&[1.0, 2.0, 3.0]), R(0.5)],
        ),
        lib(Func::ConvTriangle, &mut [A(&p), A(&e), A(&one), R(0.1)]),
        lib(Func::ConvMesh, &mut [A(&p), A(&e), A(&e), A(&one), R(0.1)]),
        lib(
            Func::ConvMesh,
            &mut [A(&p), A(&e), A(&[1e300, -1e300, f64::NAN]), A(&one), R(0.1)],
        ),
        lib(
            Func::ConvArc,
            &mut [
                A(&p),
                A(&e),
                A(&e),
                M(&mut m),
                A(&e),
                M(&mut []),
                A(&one),
                R(0.1),
            ],
        ),
        bezier_volume(&p, 2.0, 2.0, 2.0, &e, &e),
        lib(Func::DConeX, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::DConeY, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::DConeZ, &mut [A(&p), A(&e), R(1.0)]),
        lib(Func::DCylinder, &mut [A(&p), A(&e), A(&e), R(1.0)]),
        lib(
            Func::DEllipsoid,
            &mut [A(&p), A(&e), R(1.0), R(1.0), R(1.0)],
        ),
        lib(Func::DTorusX, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
        lib(Func::DTorusY, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
        lib(Func::DTorusZ, &mut [A(&p), A(&e), R(1.0), R(0.5)]),
    ];
    results.push(lib(Func::Scale3D, &mut [M(&mut m), R(1.0), R(1.0), R(1.0)]));
    results.push(lib(Func::Shift3D, &mut [M(&mut m), R(1.0), R(1.0), R(1.0)]));
    results.push(lib(Func::Rotate3DX, &mut [M(&mut m), R(1.0)]));
    results.push(lib(Func::Rotate3DY, &mut [M(&mut m), R(1.0)]));
    results.push(lib(Func::Rotate3DZ, &mut [M(&mut m), R(1.0)]));
    results.push(lib(
        Func::Stretch3D,
        &mut [M(&mut m), A(&e), R(1.0), R(1.0), R(1.0)],
    ));
    results.push(lib(
        Func::TwistX,
        &mut [M(&mut m), R(0.0), R(1.0), R(0.0), R(1.0)],
    ));
    results.push(lib(
        Func::TwistY,
        &mut [M(&mut m), R(0.0), R(1.0), R(0.0), R(1.0)],
    ));
    results.push(lib(
        Func::TwistZ,
        &mut [M(&mut m), R(0.0), R(1.0), R(0.0), R(1.0)],
    ));
    results.push(lib(
        Func::TaperX,
        &mut [M(&mut m), R(0.0), R(1.0), R(1.0), R(2.0)],
    ));
    results.push(lib(
        Func::TaperY,
        &mut [M(&mut m), R(0.0), R(1.0), R(1.0), R(2.0)],
    ));
    results.push(lib(
        Func::TaperZ,
        &mut [M(&mut m), R(0.0), R(1.0), R(1.0), R(2.0)],
    ));
    results.push(lib(
        Func::SpaceMapCubic,
        &mut [M(&mut m), A(&[1.0, 2.0, 3.0, 4.0]), A(&e), A(&e)],
    ));
    results.push(lib(
        Func::SpaceMapExp,
        &mut [M(&mut m), A(&[1.0, 2.0]), A(&e), A(&e)],
    ));
    let mut two = [0.5, 0.5];
    results.push(lib(
        Func::SpaceMapExp,
        &mut [
            M(&mut two),
            A(&[0.0, 0.0, 0.0]),
            A(&[0.1, 0.1, 0.1]),
            A(&one),
        ],
    ));
    assert!(two[0].is_nan() && two[1].is_nan());
    assert_eq!(results.len(), 55);
    // Missing centre coordinates read NaN; every space mapping still returns 1.
    assert!(results[0].is_nan() && results[17].is_nan() && results[39].is_nan());
    assert!(results[40..].iter().all(|&v| v == 1.0));
    // Empty point arrays are "wrong length" for every chk function.
    assert_eq!(lib(Func::Sphere, &mut [A(&e), A(&e), R(1.0)]), S13);
    assert_eq!(
        lib(
            Func::ConvArc,
            &mut [
                A(&e),
                A(&e),
                A(&e),
                M(&mut m),
                A(&e),
                M(&mut []),
                A(&one),
                R(0.1)
            ]
        ),
        S13
    );
    assert_eq!(bezier_volume(&e, 1.0, 1.0, 1.0, &e, &e), S13);
}

/// `Func::terms`' claim, which lets a ray skip terms: leaving out a term whose ball is farther from
/// the point than its radius (or whose radius is below 0) gives the same F, bit for bit.
#[test]
fn a_term_outside_its_ball_changes_nothing() {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for f in [Func::Soft, Func::Metaball] {
        let terms = f.terms().expect("a sum of terms");
        let params = f.info().params;
        let n = 7;
        // One column per array argument but x; radii from -0.5 to 1.5, and one exactly 0.
        let mut cols: Vec<Vec<f64>> = (0..params.len())
            .map(|_| (0..n).map(|_| 4.0 * next() - 2.0).collect())
            .collect();
        cols[terms.radius] = (0..n).map(|_| 2.0 * next() - 0.5).collect();
        cols[terms.radius][3] = 0.0;
        let value = |cols: &[Vec<f64>], p: &[f64; 3]| {
            let mut args: Vec<_> = params
                .iter()
                .enumerate()
                .map(|(k, p)| match p {
                    _ if k == 0 => A(&[]),
                    crate::builtins::Param::Array => A(&cols[k]),
                    _ => R(0.3),
                })
                .collect();
            args[0] = A(p);
            lib(f, &mut args)
        };
        let (mut outside, mut inside_changed) = (0, 0);
        for _ in 0..400 {
            let p = [4.0 * next() - 2.0, 4.0 * next() - 2.0, 4.0 * next() - 2.0];
            let all = value(&cols, &p);
            for i in 0..n {
                let c = terms.centre.map(|k| cols[k][i]);
                let dist =
                    ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)).sqrt();
                let without: Vec<Vec<f64>> = cols
                    .iter()
                    .map(|col| {
                        let mut col = col.clone();
                        col.remove(i);
                        col
                    })
                    .collect();
                let rest = value(&without, &p);
                if dist > cols[terms.radius][i] || cols[terms.radius][i] < 0.0 {
                    outside += 1;
                    assert_eq!(all.to_bits(), rest.to_bits(), "{f:?}, term {i} at {p:?}");
                } else if all != rest {
                    inside_changed += 1;
                }
            }
        }
        assert!(
            outside > 1000 && inside_changed > 50,
            "{f:?}: {outside}, {inside_changed}"
        );
    }
}
