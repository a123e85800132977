//! Calls of library functions from evaluator code: argument slots in, the function's value out.
//!
//! Array arguments are ranges of the evaluator's memory. Functions that write to an array (the space
//! mappings and hfConvArc) get a copy, written back afterwards, so that the other arguments can be borrowed
//! from the same memory at the same time.

use super::library as lib;
use super::LibArg;
use crate::builtins::Func;

/// The number of point components a space mapping reads and writes, whatever its array's length.
const MAP_COMPONENTS: usize = 3;

fn range(arg: LibArg) -> std::ops::Range<usize> {
    match arg {
        LibArg::Array { base, len } => base as usize..(base + len) as usize,
        LibArg::Real(_) => 0..0,
    }
}

fn real(m: &[f64], args: &[LibArg], k: usize) -> f64 {
    match args.get(k) {
        Some(LibArg::Real(s)) => m[*s as usize],
        _ => f64::NAN,
    }
}

/// Runs a space mapping on a copy of its point array (its first argument) and writes the copy back.
fn map(m: &mut [f64], args: &[LibArg], f: impl FnOnce(&mut [f64], &[f64]) -> f64) -> f64 {
    let r = range(args[0]);
    let n = r.len().min(MAP_COMPONENTS);
    let mut xt = [f64::NAN; MAP_COMPONENTS];
    xt[..n].copy_from_slice(&m[r.start..r.start + n]);
    let v = f(&mut xt[..n], m);
    m[r.start..r.start + n].copy_from_slice(&xt[..n]);
    v
}

/// hfConvArc writes to its `theta` and `angle` arrays (arguments 4 and 6).
fn conv_arc(m: &mut [f64], args: &[LibArg]) -> f64 {
    let mut theta = m[range(args[3])].to_vec();
    let mut angle = m[range(args[5])].to_vec();
    let a = |k: usize| &m[range(args[k])];
    let v = lib::conv_arc(
        a(0),
        a(1),
        a(2),
        &mut theta,
        a(4),
        &mut angle,
        a(6),
        real(m, args, 7),
    );
    m[range(args[3])].copy_from_slice(&theta);
    m[range(args[5])].copy_from_slice(&angle);
    v
}

/// Calls `f`. The match is exhaustive on purpose: a function added to the builtins table does not
/// compile until the evaluator implements it.
pub(super) fn call_library(f: Func, m: &mut [f64], args: &[LibArg]) -> f64 {
    let r = |m: &[f64], k: usize| real(m, args, k);
    let a = |k: usize| range(args[k]);
    match f {
        // Language built-ins normally have instructions of their own.
        Func::Sqrt
        | Func::Exp
        | Func::Log
        | Func::Logd
        | Func::Sin
        | Func::Cos
        | Func::Tan
        | Func::Asin
        | Func::Acos
        | Func::Atan
        | Func::Abs
        | Func::Sinh
        | Func::Cosh
        | Func::Tanh
        | Func::Sign
        | Func::Ceil
        | Func::Floor
        | Func::Int
        | Func::Frac => super::math::call1(f, r(m, 0)),
        Func::Mod | Func::Max | Func::Min | Func::Atan2 => super::math::call2(f, r(m, 0), r(m, 1)),

        Func::Scale3D => map(m, args, |xt, m| lib::scale3d(xt, r(m, 1), r(m, 2), r(m, 3))),
        Func::Shift3D => map(m, args, |xt, m| lib::shift3d(xt, r(m, 1), r(m, 2), r(m, 3))),
        Func::Rotate3DX => map(m, args, |xt, m| lib::rotate3d_x(xt, r(m, 1))),
        Func::Rotate3DY => map(m, args, |xt, m| lib::rotate3d_y(xt, r(m, 1))),
        Func::Rotate3DZ => map(m, args, |xt, m| lib::rotate3d_z(xt, r(m, 1))),
        Func::Stretch3D => map(m, args, |xt, m| {
            lib::stretch3d(xt, &m[a(1)], r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TwistX => map(m, args, |xt, m| {
            lib::twist_x(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TwistY => map(m, args, |xt, m| {
            lib::twist_y(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TwistZ => map(m, args, |xt, m| {
            lib::twist_z(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TaperX => map(m, args, |xt, m| {
            lib::taper_x(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TaperY => map(m, args, |xt, m| {
            lib::taper_y(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::TaperZ => map(m, args, |xt, m| {
            lib::taper_z(xt, r(m, 1), r(m, 2), r(m, 3), r(m, 4))
        }),
        Func::SpaceMapCubic => map(m, args, |xt, m| {
            lib::space_map_cubic(xt, &m[a(1)], &m[a(2)], &m[a(3)])
        }),
        Func::SpaceMapExp => map(m, args, |xt, m| {
            lib::space_map_exp(xt, &m[a(1)], &m[a(2)], &m[a(3)])
        }),
        Func::ConvArc => conv_arc(m, args),
        Func::Sphere => lib::sphere(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::Ellipsoid => lib::ellipsoid(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3), r(m, 4)),
        Func::CylinderX => lib::cylinder_x(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::CylinderY => lib::cylinder_y(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::CylinderZ => lib::cylinder_z(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::EllCylX => lib::ell_cyl_x(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::EllCylY => lib::ell_cyl_y(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::EllCylZ => lib::ell_cyl_z(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::TorusX => lib::torus_x(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::TorusY => lib::torus_y(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::TorusZ => lib::torus_z(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::ConeX => lib::cone_x(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::ConeY => lib::cone_y(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::ConeZ => lib::cone_z(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::EllConeX => lib::ell_cone_x(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::EllConeY => lib::ell_cone_y(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::EllConeZ => lib::ell_cone_z(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::Block => lib::block(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3), r(m, 4)),
        Func::Superell => lib::superell(
            &m[a(0)],
            &m[a(1)],
            r(m, 2),
            r(m, 3),
            r(m, 4),
            r(m, 5),
            r(m, 6),
        ),
        Func::Blobby => lib::blobby(
            &m[a(0)],
            &m[a(1)],
            &m[a(2)],
            &m[a(3)],
            &m[a(4)],
            &m[a(5)],
            r(m, 6),
        ),
        Func::Metaball => lib::metaball(
            &m[a(0)],
            &m[a(1)],
            &m[a(2)],
            &m[a(3)],
            &m[a(4)],
            &m[a(5)],
            r(m, 6),
        ),
        Func::Soft => lib::soft(&m[a(0)], &m[a(1)], &m[a(2)], &m[a(3)], &m[a(4)], r(m, 5)),
        Func::NoiseG => lib::noise_g(&m[a(0)], r(m, 1), r(m, 2), r(m, 3)),
        Func::ConvPoint => lib::conv_point(&m[a(0)], &m[a(1)], &m[a(2)], r(m, 3)),
        Func::ConvLine => lib::conv_line(&m[a(0)], &m[a(1)], &m[a(2)], &m[a(3)], r(m, 4)),
        Func::ConvTriangle => lib::conv_triangle(&m[a(0)], &m[a(1)], &m[a(2)], r(m, 3)),
        Func::ConvCurve => lib::conv_curve(&m[a(0)], &m[a(1)], &m[a(2)], r(m, 3)),
        Func::ConvMesh => lib::conv_mesh(&m[a(0)], &m[a(1)], &m[a(2)], &m[a(3)], r(m, 4)),
        Func::ConvLineR => lib::conv_line_r(&m[a(0)], &m[a(1)], &m[a(2)], r(m, 3)),
        Func::BlendUni => lib::blend_uni(r(m, 0), r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::BlendInt => lib::blend_int(r(m, 0), r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::BezierVolume => {
            lib::bezier_volume(&m[a(0)], r(m, 1), r(m, 2), r(m, 3), &m[a(4)], &m[a(5)])
        }
        Func::DConeX => lib::dcone_x(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::DConeY => lib::dcone_y(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::DConeZ => lib::dcone_z(&m[a(0)], &m[a(1)], r(m, 2)),
        Func::DCylinder => lib::dcylinder(&m[a(0)], &m[a(1)], &m[a(2)], r(m, 3)),
        Func::DEllipsoid => lib::dellipsoid(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3), r(m, 4)),
        Func::DTorusX => lib::dtorus_x(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::DTorusY => lib::dtorus_y(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::DTorusZ => lib::dtorus_z(&m[a(0)], &m[a(1)], r(m, 2), r(m, 3)),
        Func::DUni => lib::d_uni(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::DInt => lib::d_int(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::DSub => lib::d_sub(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::DBlendUni => lib::d_blend_uni(r(m, 0), r(m, 1), r(m, 2)),
        Func::DBlendInt => lib::d_blend_int(r(m, 0), r(m, 1), r(m, 2)),
        Func::Sawtooth => lib::sawtooth(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
    }
}
