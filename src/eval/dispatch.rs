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

pub(super) fn call_library(f: Func, m: &mut [f64], args: &[LibArg]) -> f64 {
    let real = |m: &[f64], k: usize| match args.get(k) {
        Some(LibArg::Real(s)) => m[*s as usize],
        _ => f64::NAN,
    };
    if f.info().group == crate::builtins::Group::SpaceMap {
        let xt_range = range(args[0]);
        let n = xt_range.len().min(MAP_COMPONENTS);
        let mut xt = [f64::NAN; MAP_COMPONENTS];
        xt[..n].copy_from_slice(&m[xt_range.start..xt_range.start + n]);
        let xt_mut = &mut xt[..n];
        let arr = |k: usize| &m[range(args[k])];
        let r = |k: usize| real(m, k);
        let v = match f {
            Func::Scale3D => lib::scale3d(xt_mut, r(1), r(2), r(3)),
            Func::Shift3D => lib::shift3d(xt_mut, r(1), r(2), r(3)),
            Func::Rotate3DX => lib::rotate3d_x(xt_mut, r(1)),
            Func::Rotate3DY => lib::rotate3d_y(xt_mut, r(1)),
            Func::Rotate3DZ => lib::rotate3d_z(xt_mut, r(1)),
            Func::Stretch3D => lib::stretch3d(xt_mut, arr(1), r(2), r(3), r(4)),
            Func::TwistX => lib::twist_x(xt_mut, r(1), r(2), r(3), r(4)),
            Func::TwistY => lib::twist_y(xt_mut, r(1), r(2), r(3), r(4)),
            Func::TwistZ => lib::twist_z(xt_mut, r(1), r(2), r(3), r(4)),
            Func::TaperX => lib::taper_x(xt_mut, r(1), r(2), r(3), r(4)),
            Func::TaperY => lib::taper_y(xt_mut, r(1), r(2), r(3), r(4)),
            Func::TaperZ => lib::taper_z(xt_mut, r(1), r(2), r(3), r(4)),
            Func::SpaceMapCubic => lib::space_map_cubic(xt_mut, arr(1), arr(2), arr(3)),
            Func::SpaceMapExp => lib::space_map_exp(xt_mut, arr(1), arr(2), arr(3)),
            _ => unreachable!("every space mapping is listed"),
        };
        m[xt_range.start..xt_range.start + n].copy_from_slice(&xt[..n]);
        return v;
    }
    if f == Func::ConvArc {
        let mut theta = m[range(args[3])].to_vec();
        let mut angle = m[range(args[5])].to_vec();
        let arr = |k: usize| &m[range(args[k])];
        let v = lib::conv_arc(
            arr(0),
            arr(1),
            arr(2),
            &mut theta,
            arr(4),
            &mut angle,
            arr(6),
            real(m, 7),
        );
        m[range(args[3])].copy_from_slice(&theta);
        m[range(args[5])].copy_from_slice(&angle);
        return v;
    }
    let m: &[f64] = m;
    let a = |k: usize| &m[range(args[k])];
    let r = |k: usize| real(m, k);
    match f {
        Func::Sphere => lib::sphere(a(0), a(1), r(2)),
        Func::Ellipsoid => lib::ellipsoid(a(0), a(1), r(2), r(3), r(4)),
        Func::CylinderX => lib::cylinder_x(a(0), a(1), r(2)),
        Func::CylinderY => lib::cylinder_y(a(0), a(1), r(2)),
        Func::CylinderZ => lib::cylinder_z(a(0), a(1), r(2)),
        Func::EllCylX => lib::ell_cyl_x(a(0), a(1), r(2), r(3)),
        Func::EllCylY => lib::ell_cyl_y(a(0), a(1), r(2), r(3)),
        Func::EllCylZ => lib::ell_cyl_z(a(0), a(1), r(2), r(3)),
        Func::TorusX => lib::torus_x(a(0), a(1), r(2), r(3)),
        Func::TorusY => lib::torus_y(a(0), a(1), r(2), r(3)),
        Func::TorusZ => lib::torus_z(a(0), a(1), r(2), r(3)),
        Func::ConeX => lib::cone_x(a(0), a(1), r(2)),
        Func::ConeY => lib::cone_y(a(0), a(1), r(2)),
        Func::ConeZ => lib::cone_z(a(0), a(1), r(2)),
        Func::EllConeX => lib::ell_cone_x(a(0), a(1), r(2), r(3)),
        Func::EllConeY => lib::ell_cone_y(a(0), a(1), r(2), r(3)),
        Func::EllConeZ => lib::ell_cone_z(a(0), a(1), r(2), r(3)),
        Func::Block => lib::block(a(0), a(1), r(2), r(3), r(4)),
        Func::Superell => lib::superell(a(0), a(1), r(2), r(3), r(4), r(5), r(6)),
        Func::Blobby => lib::blobby(a(0), a(1), a(2), a(3), a(4), a(5), r(6)),
        Func::Metaball => lib::metaball(a(0), a(1), a(2), a(3), a(4), a(5), r(6)),
        Func::Soft => lib::soft(a(0), a(1), a(2), a(3), a(4), r(5)),
        Func::NoiseG => lib::noise_g(a(0), r(1), r(2), r(3)),
        Func::ConvPoint => lib::conv_point(a(0), a(1), a(2), r(3)),
        Func::ConvLine => lib::conv_line(a(0), a(1), a(2), a(3), r(4)),
        Func::ConvTriangle => lib::conv_triangle(a(0), a(1), a(2), r(3)),
        Func::ConvCurve => lib::conv_curve(a(0), a(1), a(2), r(3)),
        Func::ConvMesh => lib::conv_mesh(a(0), a(1), a(2), a(3), r(4)),
        Func::ConvLineR => lib::conv_line_r(a(0), a(1), a(2), r(3)),
        Func::BlendUni => lib::blend_uni(r(0), r(1), r(2), r(3), r(4)),
        Func::BlendInt => lib::blend_int(r(0), r(1), r(2), r(3), r(4)),
        Func::BezierVolume => lib::bezier_volume(a(0), r(1), r(2), r(3), a(4), a(5)),
        Func::DConeX => lib::dcone_x(a(0), a(1), r(2)),
        Func::DConeY => lib::dcone_y(a(0), a(1), r(2)),
        Func::DConeZ => lib::dcone_z(a(0), a(1), r(2)),
        Func::DCylinder => lib::dcylinder(a(0), a(1), a(2), r(3)),
        Func::DEllipsoid => lib::dellipsoid(a(0), a(1), r(2), r(3), r(4)),
        Func::DTorusX => lib::dtorus_x(a(0), a(1), r(2), r(3)),
        Func::DTorusY => lib::dtorus_y(a(0), a(1), r(2), r(3)),
        Func::DTorusZ => lib::dtorus_z(a(0), a(1), r(2), r(3)),
        Func::DUni => lib::d_uni(r(0), r(1), r(2), r(3)),
        Func::DInt => lib::d_int(r(0), r(1), r(2), r(3)),
        Func::DSub => lib::d_sub(r(0), r(1), r(2), r(3)),
        Func::DBlendUni => lib::d_blend_uni(r(0), r(1), r(2)),
        Func::DBlendInt => lib::d_blend_int(r(0), r(1), r(2)),
        Func::Sawtooth => lib::sawtooth(r(0), r(1), r(2), r(3)),
        // Math built-ins have their own instructions; space maps and hfConvArc are handled above.
        _ => f64::NAN,
    }
}
