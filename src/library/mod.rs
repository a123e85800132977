//! The HyperFun library (LIBRARY.md §1–§5), written once over [`num::Num`] and [`num::Mem`].
//!
//! Every backend instantiates these bodies: `eval` for `f64` (the reference: the same operations in the
//! same order as the original C code, so values agree with it to the bit), `codegen::trace` records them
//! and prints WGSL, and [`crate::interval`] bounds them over boxes. The formulas follow LIBRARY.md: the
//! same operations in the same order (left to right as written, `u²` = `u*u`, never a fused
//! multiply-add), the same C library functions, the same sentinels (`S13`, `S11`, `S11B`) and the same
//! guards. The deliberate deviations: a read past the end of an array gives NaN where the original read
//! neighbouring storage of the calling object, and a write past the end is dropped; the one library
//! run-time error (a zero-length segment in hfConvLine/hfConvCurve) gives NaN instead of aborting.
//!
//! Functions that can't be written over the trait are twins, one for the CPU in `eval::library` and
//! one in `shaders/library/`: see [`generic`] and ARCHITECTURE.md.

pub mod attributes;
pub mod convolution;
pub mod distance;
pub mod num;
pub mod operations;
pub mod primitives;
pub mod space_maps;

use crate::builtins::Func;
use num::{Mem, Num};

/// The usual "error / far outside" sentinel.
pub const S13: f64 = -1111111111111.0;
/// Sentinel of hfDConeX/Y/Z only (eleven 1s).
pub const S11: f64 = -11111111111.0;
/// Sentinel of hfDCylinder only.
pub const S11B: f64 = -11111111111.1;
pub use crate::ir::lang::EPS;

/// `u²`, always the product `u·u`.
#[inline]
pub(crate) fn sq<N: Num>(u: N) -> N {
    u.square()
}

/// `ok ? v : sentinel`.
#[inline]
fn guard<N: Num>(ok: N::Bool, v: N, sentinel: f64) -> N {
    N::select(ok, v, N::lit(sentinel))
}

/// Elements `i, i+1, i+2` of `a` (NaN past the end).
fn at3<N: Num, M: Mem<N>>(m: &mut M, a: M::Arr, i: M::Idx) -> [N; 3] {
    let i1 = m.idx_affine(i, 1, 1);
    let i2 = m.idx_affine(i, 1, 2);
    [m.at(a, i), m.at(a, i1), m.at(a, i2)]
}

/// Components 0..2 of a point array, NaN where missing (none of its callers checks its length).
fn get3<N: Num, M: Mem<N>>(m: &mut M, x: M::Arr) -> [N; 3] {
    let i0 = m.idx(0);
    at3(m, x, i0)
}

/// Stores components 0..2 of a point; those past the end are dropped.
fn put3<N: Num, M: Mem<N>>(m: &mut M, a: M::Arr, v: [N; 3]) {
    for (k, v) in v.into_iter().enumerate() {
        let i = m.idx(k);
        m.set(a, i, v);
    }
}

/// `(p − c)` per component, with `c` read from a centre array.
fn rel<N: Num, M: Mem<N>>(m: &mut M, p: [N; 3], c: M::Arr) -> [N; 3] {
    let i0 = m.idx(0);
    let cc = at3(m, c, i0);
    [p[0] - cc[0], p[1] - cc[1], p[2] - cc[2]]
}

/// Whether `f` is written over the trait (else it is a twin, or a language built-in with an instruction
/// of its own). [`call`] gives a value exactly for these.
pub fn generic(f: Func) -> bool {
    !matches!(
        f,
        Func::BezierVolume | Func::DUni | Func::DInt | Func::DSub | Func::Sawtooth
    ) && f.info().group != crate::builtins::Group::Math
}

/// Calls library function `f` with the arguments that `m` holds, or `None` when `f` is not
/// [`generic`]. The match is exhaustive on purpose: a function added to the builtins table does not
/// compile until it is written here or named a twin.
pub fn call<N: Num, M: Mem<N>>(f: Func, m: &mut M) -> Option<N> {
    use attributes as at;
    use convolution as cv;
    use distance as d;
    use operations as op;
    use primitives as p;
    use space_maps as sm;
    let a = |m: &M, k: usize| m.arr(k);
    let r = |m: &M, k: usize| m.real(k);
    let (x, a1) = (a(m, 0), a(m, 1));
    Some(match f {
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
        | Func::Frac
        | Func::Mod
        | Func::Max
        | Func::Min
        | Func::Atan2
        | Func::BezierVolume
        | Func::DUni
        | Func::DInt
        | Func::DSub
        | Func::Sawtooth => return None,

        Func::Sphere => p::sphere(m, x, a1, r(m, 2)),
        Func::Ellipsoid => p::ellipsoid(m, x, a1, r(m, 2), r(m, 3), r(m, 4)),
        Func::CylinderX => p::cylinder(m, 0, x, a1, r(m, 2)),
        Func::CylinderY => p::cylinder(m, 1, x, a1, r(m, 2)),
        Func::CylinderZ => p::cylinder(m, 2, x, a1, r(m, 2)),
        Func::EllCylX => p::ell_cyl(m, 0, x, a1, r(m, 2), r(m, 3)),
        Func::EllCylY => p::ell_cyl(m, 1, x, a1, r(m, 2), r(m, 3)),
        Func::EllCylZ => p::ell_cyl(m, 2, x, a1, r(m, 2), r(m, 3)),
        Func::TorusX => p::torus(m, 0, x, a1, r(m, 2), r(m, 3)),
        Func::TorusY => p::torus(m, 1, x, a1, r(m, 2), r(m, 3)),
        Func::TorusZ => p::torus(m, 2, x, a1, r(m, 2), r(m, 3)),
        Func::ConeX => p::ell_cone(m, 0, x, a1, r(m, 2), r(m, 2)),
        Func::ConeY => p::ell_cone(m, 1, x, a1, r(m, 2), r(m, 2)),
        Func::ConeZ => p::ell_cone(m, 2, x, a1, r(m, 2), r(m, 2)),
        Func::EllConeX => p::ell_cone(m, 0, x, a1, r(m, 2), r(m, 3)),
        Func::EllConeY => p::ell_cone(m, 1, x, a1, r(m, 2), r(m, 3)),
        Func::EllConeZ => p::ell_cone(m, 2, x, a1, r(m, 2), r(m, 3)),
        Func::Block => p::block(m, x, a1, r(m, 2), r(m, 3), r(m, 4)),
        Func::Superell => {
            let [aa, b, c, s1, s2] = [2, 3, 4, 5, 6].map(|k| r(m, k));
            p::superell(m, x, a1, aa, b, c, s1, s2)
        }
        Func::Blobby => {
            let [x0, y0, z0, aa, b] = [1, 2, 3, 4, 5].map(|k| a(m, k));
            p::blobby(m, x, x0, y0, z0, aa, b, r(m, 6))
        }
        Func::Metaball => {
            let [x0, y0, z0, b, dd] = [1, 2, 3, 4, 5].map(|k| a(m, k));
            p::metaball(m, x, x0, y0, z0, b, dd, r(m, 6))
        }
        Func::Soft => {
            let [x0, y0, z0, dd] = [1, 2, 3, 4].map(|k| a(m, k));
            p::soft(m, x, x0, y0, z0, dd, r(m, 5))
        }
        Func::NoiseG => p::noise_g(m, x, r(m, 1), r(m, 2), r(m, 3)),

        Func::ConvPoint => cv::conv_point(m, x, a1, a(m, 2), r(m, 3)),
        Func::ConvLine => cv::conv_line(m, x, a1, a(m, 2), a(m, 3), r(m, 4)),
        Func::ConvCurve => cv::conv_curve(m, x, a1, a(m, 2), r(m, 3)),
        Func::ConvLineR => cv::conv_line_r(m, x, a1, a(m, 2), r(m, 3)),
        Func::ConvTriangle => cv::conv_triangle(m, x, a1, a(m, 2), r(m, 3)),
        Func::ConvMesh => cv::conv_mesh(m, x, a1, a(m, 2), a(m, 3), r(m, 4)),
        Func::ConvArc => {
            let [c, rad, th, ax, ang, s] = [1, 2, 3, 4, 5, 6].map(|k| a(m, k));
            cv::conv_arc(m, x, c, rad, th, ax, ang, s, r(m, 7))
        }

        Func::BlendUni => op::blend_uni(r(m, 0), r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::BlendInt => op::blend_int(r(m, 0), r(m, 1), r(m, 2), r(m, 3), r(m, 4)),

        Func::Scale3D => sm::scale3d(m, x, r(m, 1), r(m, 2), r(m, 3)),
        Func::Shift3D => sm::shift3d(m, x, r(m, 1), r(m, 2), r(m, 3)),
        Func::Rotate3DX => sm::rotate3d(m, 0, x, r(m, 1)),
        Func::Rotate3DY => sm::rotate3d(m, 1, x, r(m, 1)),
        Func::Rotate3DZ => sm::rotate3d(m, 2, x, r(m, 1)),
        Func::Stretch3D => sm::stretch3d(m, x, a1, r(m, 2), r(m, 3), r(m, 4)),
        Func::TwistX => sm::twist(m, 0, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::TwistY => sm::twist(m, 1, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::TwistZ => sm::twist(m, 2, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::TaperX => sm::taper(m, 0, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::TaperY => sm::taper(m, 1, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::TaperZ => sm::taper(m, 2, x, r(m, 1), r(m, 2), r(m, 3), r(m, 4)),
        Func::SpaceMapCubic => sm::space_map(m, true, x, a1, a(m, 2), a(m, 3)),
        Func::SpaceMapExp => sm::space_map(m, false, x, a1, a(m, 2), a(m, 3)),

        Func::DConeX => d::dcone(m, 0, x, a1, r(m, 2)),
        Func::DConeY => d::dcone(m, 1, x, a1, r(m, 2)),
        Func::DConeZ => d::dcone(m, 2, x, a1, r(m, 2)),
        Func::DCylinder => d::dcylinder(m, x, a1, a(m, 2), r(m, 3)),
        Func::DEllipsoid => d::dellipsoid(m, x, a1, r(m, 2), r(m, 3), r(m, 4)),
        Func::DTorusX => d::dtorus(m, 0, x, a1, r(m, 2), r(m, 3)),
        Func::DTorusY => d::dtorus(m, 1, x, a1, r(m, 2), r(m, 3)),
        Func::DTorusZ => d::dtorus(m, 2, x, a1, r(m, 2), r(m, 3)),
        Func::DBlendUni => d::d_blend(true, r(m, 0), r(m, 1), r(m, 2)),
        Func::DBlendInt => d::d_blend(false, r(m, 0), r(m, 1), r(m, 2)),

        Func::AWave => at::wave(r(m, 0), r(m, 1), r(m, 2), r(m, 3)),
        Func::ACheckerBoard => {
            let [b, g, o, cb, cg] = [1, 2, 3, 4, 5].map(|k| a(m, k));
            at::checker_board(m, x, b, g, o, cb, cg)
        }
        Func::AUnion => {
            let [o, c1, c2] = [2, 3, 4].map(|k| a(m, k));
            at::union(m, r(m, 0), r(m, 1), o, c1, c2, r(m, 5))
        }
        Func::ACrackles => at::crackles(m, x, a1, r(m, 2), a(m, 3), a(m, 4)),
        Func::ACircles => at::circles(m, x, a1, a(m, 2), a(m, 3)),
        Func::ANoiseG => at::noise_g(m, x, r(m, 1), r(m, 2)),
        Func::ANoiseP => at::noise_p(m, x),
        Func::ATurbulence => at::turbulence(m, x, r(m, 1)),
        Func::ASetColor => at::set_color(m, r(m, 0), a1, [2, 3, 4].map(|k| r(m, k))),
        Func::ASetAttributes => at::set_attributes(m, r(m, 0), a1, a(m, 2)),
        Func::ALerp | Func::ACerp => at::lerp(m, x, a1, a(m, 2), r(m, 3), r(m, 4), r(m, 5)),
        Func::AClamp => at::clamp(r(m, 0), r(m, 1), r(m, 2)),
        Func::AFloor => r(m, 0).cint(),
        Func::APulse => at::pulse(r(m, 0), r(m, 1), r(m, 2)),
        Func::ALookUpTable => at::look_up_table(m, false, r(m, 0), a1, a(m, 2), a(m, 3)),
        Func::ASmoothLookUpTable => at::look_up_table(m, true, r(m, 0), a1, a(m, 2), a(m, 3)),
        Func::AStep => at::step(r(m, 0), r(m, 1)),
        Func::ASmoothStep => at::smooth_step(r(m, 3), r(m, 4), r(m, 5)),
        Func::AModulo => at::modulo(r(m, 0), r(m, 1)),
        Func::ASpline => at::spline(m, x, a1, r(m, 2), r(m, 3), r(m, 4)),
        Func::ARGBToHSV => at::rgb_to_hsv(m, x, a1),
        Func::AHSVToRGB => at::hsv_to_rgb(m, x, a1),
    })
}

/// Calling the library from tests with plain f64 arrays.
#[cfg(test)]
pub(crate) mod testing {
    use super::num::{CpuMem, Slot};
    use crate::builtins::Func;

    /// An argument: an array read, an array the call may write (copied back), or a real.
    #[derive(Debug)]
    pub enum Arg<'a> {
        A(&'a [f64]),
        M(&'a mut [f64]),
        R(f64),
    }

    /// `f` in f64, with each array laid out apart in one memory.
    pub fn lib(f: Func, args: &mut [Arg]) -> f64 {
        let mut mem = Vec::new();
        let mut slots = Vec::new();
        for a in args.iter() {
            let at = mem.len() as u32;
            match a {
                Arg::A(v) => {
                    slots.push(Slot::Array {
                        base: at,
                        len: v.len() as u32,
                    });
                    mem.extend_from_slice(v);
                }
                Arg::M(v) => {
                    slots.push(Slot::Array {
                        base: at,
                        len: v.len() as u32,
                    });
                    mem.extend_from_slice(v);
                }
                Arg::R(v) => {
                    slots.push(Slot::Real(at));
                    mem.push(*v);
                }
            }
        }
        let v = super::call(
            f,
            &mut CpuMem {
                mem: &mut mem,
                args: &slots,
            },
        )
        .unwrap_or_else(|| panic!("{} is not generic", f.name()));
        for (a, s) in args.iter_mut().zip(&slots) {
            if let (Arg::M(dst), Slot::Array { base, len }) = (a, s) {
                dst.copy_from_slice(&mem[*base as usize..(base + len) as usize]);
            }
        }
        v
    }
}

#[cfg(test)]
mod tests;
