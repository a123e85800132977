//! The one builtins table: every built-in math function and library function of HyperFun, with its
//! argument kinds.
//!
//! The parser reserves these names and checks argument kinds against [`FUNCS`], sema lowers calls to
//! [`Func`], and every backend (CPU eval, WGSL) implements each [`Func`]; tests check that each entry exists
//! in all of them. Names and kinds follow `functions_info[]` of the original interpreter (LANGUAGE.md §8,
//! LIBRARY.md).

/// The kind of one argument (LIBRARY.md §0): an array name passed by reference, a real expression, or a
/// string literal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Array,
    Real,
    Str,
}

/// What a function is, for documentation, the IDE's highlighting and the exact-root analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Language built-ins (`sqrt`, `max`, ...), LANGUAGE.md §8.
    Math,
    Primitive,
    Convolution,
    Blend,
    /// Rewrites its first (array) argument in place and returns 1.
    SpaceMap,
    Distance,
    /// The attribute library (`hfA_*`, ATTRIBUTES.md): colours and other attributes of points.
    Attribute,
    Other,
}

macro_rules! funcs {
    ($($variant:ident $name:literal $snake:ident $group:ident [$($p:ident $arg:ident),*] $(mut [$($m:literal)*])?
        $doc:literal;)*) => {
        /// A built-in or library function, one variant per row of [`FUNCS`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Func { $($variant,)* }

        /// The table, in the order of [`Func`]'s variants.
        pub static FUNCS: &[FuncInfo] = &[
            $(FuncInfo {
                func: Func::$variant,
                name: $name,
                snake: stringify!($snake),
                group: Group::$group,
                params: &[$(Param::$p),*],
                args: &[$(stringify!($arg)),*],
                doc: $doc,
                mutates: &[$($($m),*)?],
            },)*
        ];
    };
}

#[derive(Debug)]
pub struct FuncInfo {
    pub func: Func,
    /// The name as LIBRARY.md spells it; lookups ignore case.
    pub name: &'static str,
    /// The snake-case name of its implementations: `eval::library::{snake}`, WGSL `hf_{snake}`.
    pub snake: &'static str,
    pub group: Group,
    pub params: &'static [Param],
    /// The arguments' names, as LIBRARY.md's calls name them, for signatures in messages and the IDE.
    pub args: &'static [&'static str],
    /// One line on what it gives, for the IDE's hover and library list.
    pub doc: &'static str,
    /// Indices of the array parameters the function writes to.
    pub mutates: &'static [usize],
}

funcs! {
    Sqrt "sqrt" sqrt Math [Real v]
        "square root of v (v must be >= 0)";
    Exp "exp" exp Math [Real v]
        "e raised to the power v";
    Log "log" log Math [Real v]
        "natural logarithm of v (v > 0)";
    Logd "logd" logd Math [Real v]
        "base-10 logarithm of v (v > 0)";
    Sin "sin" sin Math [Real v]
        "sine of v, v in radians";
    Cos "cos" cos Math [Real v]
        "cosine of v, v in radians";
    Tan "tan" tan Math [Real v]
        "tangent of v, v in radians";
    Asin "asin" asin Math [Real v]
        "arc sine of v (|v| <= 1), result in radians";
    Acos "acos" acos Math [Real v]
        "arc cosine of v (|v| <= 1), result in radians";
    Atan "atan" atan Math [Real v]
        "arc tangent of v, result in radians";
    Abs "abs" abs Math [Real v]
        "absolute value of v";
    Sinh "sinh" sinh Math [Real v]
        "hyperbolic sine of v";
    Cosh "cosh" cosh Math [Real v]
        "hyperbolic cosine of v";
    Tanh "tanh" tanh Math [Real v]
        "hyperbolic tangent of v";
    Sign "sign" sign Math [Real v]
        "sign of v: -1, 0 or 1";
    Ceil "ceil" ceil Math [Real v]
        "smallest integer >= v";
    Floor "floor" floor Math [Real v]
        "largest integer <= v";
    Int "int" int Math [Real v]
        "integer part of v, truncated toward zero";
    Frac "frac" frac Math [Real v]
        "fractional part of v, v - int(v), with the sign of v";
    Mod "mod" mod Math [Real a, Real b]
        "remainder of a divided by b, both first rounded to integers";
    Max "max" max Math [Real a, Real b]
        "larger of a and b";
    Min "min" min Math [Real a, Real b]
        "smaller of a and b";
    Atan2 "atan2" atan2 Math [Real y, Real x]
        "angle of the point (x, y) in radians, C atan2(y, x)";

    Sphere "hfSphere" sphere Primitive [Array x, Array center, Real R]

        "sphere of radius R at center: R^2 - squared distance";
    Ellipsoid "hfEllipsoid" ellipsoid Primitive [Array x, Array center, Real a, Real b, Real c3]
        "ellipsoid at center with semi-axes a, b, c3 along x, y, z";
    CylinderX "hfCylinderX" cylinder_x Primitive [Array x, Array center, Real R]
        "infinite cylinder of radius R along the x axis through center";
    CylinderY "hfCylinderY" cylinder_y Primitive [Array x, Array center, Real R]
        "infinite cylinder of radius R along the y axis through center";
    CylinderZ "hfCylinderZ" cylinder_z Primitive [Array x, Array center, Real R]
        "infinite cylinder of radius R along the z axis through center";
    EllCylX "hfEllCylX" ell_cyl_x Primitive [Array x, Array center, Real a, Real b]
        "infinite elliptic cylinder along x through center, semi-axes a (y), b (z)";
    EllCylY "hfEllCylY" ell_cyl_y Primitive [Array x, Array center, Real a, Real b]
        "infinite elliptic cylinder along y through center, semi-axes a (x), b (z)";
    EllCylZ "hfEllCylZ" ell_cyl_z Primitive [Array x, Array center, Real a, Real b]
        "infinite elliptic cylinder along z through center, semi-axes a (x), b (y)";
    TorusX "hfTorusX" torus_x Primitive [Array x, Array center, Real R, Real r0]
        "torus around the x axis: major radius R, tube radius r0, at center";
    TorusY "hfTorusY" torus_y Primitive [Array x, Array center, Real R, Real r0]
        "torus around the y axis: major radius R, tube radius r0, at center";
    TorusZ "hfTorusZ" torus_z Primitive [Array x, Array center, Real R, Real r0]
        "torus around the z axis: major radius R, tube radius r0, at center";
    ConeX "hfConeX" cone_x Primitive [Array x, Array center, Real R]
        "double cone along x with apex at center, radius R at unit distance";
    ConeY "hfConeY" cone_y Primitive [Array x, Array center, Real R]
        "double cone along y with apex at center, radius R at unit distance";
    ConeZ "hfConeZ" cone_z Primitive [Array x, Array center, Real R]
        "double cone along z with apex at center, radius R at unit distance";
    EllConeX "hfEllConeX" ell_cone_x Primitive [Array x, Array center, Real a, Real b]
        "elliptic double cone along x, apex at center, semi-axes a (y), b (z)";
    EllConeY "hfEllConeY" ell_cone_y Primitive [Array x, Array center, Real a, Real b]
        "elliptic double cone along y, apex at center, semi-axes a (x), b (z)";
    EllConeZ "hfEllConeZ" ell_cone_z Primitive [Array x, Array center, Real a, Real b]
        "elliptic double cone along z, apex at center, semi-axes a (x), b (y)";
    Block "hfBlock" block Primitive [Array x, Array v, Real dx, Real dy, Real dz]
        "axis-aligned box with min corner v and edge lengths dx, dy, dz";
    Superell "hfSuperell" superell Primitive [Array x, Array center, Real a, Real b, Real c3, Real s1, Real s2]
        "superellipsoid at center: semi-axes a, b, c3, shape exponents s1, s2";
    Blobby "hfBlobby" blobby Primitive [Array x, Array x0, Array y0, Array z0, Array a, Array b, Real T]
        "sum of Gaussian blobs at (x0,y0,z0), decay a, strength b, minus T";
    Metaball "hfMetaball" metaball Primitive [Array x, Array x0, Array y0, Array z0, Array b, Array d, Real T]
        "metaballs at (x0,y0,z0), strength b, radius d, minus threshold T";
    Soft "hfSoft" soft Primitive [Array x, Array x0, Array y0, Array z0, Array d, Real T]
        "Wyvill soft objects at (x0,y0,z0) with radius d, minus threshold T";
    NoiseG "hfNoiseG" noise_g Primitive [Array x, Real amp, Real freq, Real phase]
        "Gardner sine-series noise (amplitude, frequency, phase), add to a shape";

    ConvPoint "hfConvPoint" conv_point Convolution [Array x, Array vect, Array S, Real T]

        "convolution surface of points in vect, kernel widths S, threshold T";
    ConvLine "hfConvLine" conv_line Convolution [Array x, Array begin, Array end, Array S, Real T]
        "convolution of segments begin->end, kernel widths S, threshold T";
    ConvArc "hfConvArc" conv_arc Convolution [Array x, Array center, Array radius, Array theta, Array axis, Array angle, Array S, Real T] mut [3 5]
        "convolution arcs: arc and axis rotation angles in degrees; edits angle,theta";
    ConvTriangle "hfConvTriangle" conv_triangle Convolution [Array x, Array vect, Array S, Real T]
        "convolution of triangles (9 coords each) in vect, widths S, threshold T";
    ConvCurve "hfConvCurve" conv_curve Convolution [Array x, Array vect, Array S, Real T]
        "convolution of the polyline through the points vect, widths S, threshold T";
    ConvMesh "hfConvMesh" conv_mesh Convolution [Array x, Array vect, Array tri, Array S, Real T]
        "convolution of a mesh: vertices vect, 1-based index triples tri, widths S";
    ConvLineR "hfConvLineR" conv_line_r Convolution [Array x, Array begin, Array end, Real R]
        "convolution segments begin->end of radius R, automatic threshold";

    BlendUni "hfBlendUni" blend_uni Blend [Real f1, Real f2, Real a0, Real a1, Real a2]

        "blended union of f1 and f2: bump height a0, spreads a1 and a2";
    BlendInt "hfBlendInt" blend_int Blend [Real f1, Real f2, Real a0, Real a1, Real a2]
        "blended intersection of f1 and f2: bump height a0, spreads a1 and a2";

    Scale3D "hfScale3D" scale3d SpaceMap [Array xt, Real sx, Real sy, Real sz] mut [0]

        "scale by sx, sy, sz: moves the point array xt in place, returns 1";
    Shift3D "hfShift3D" shift3d SpaceMap [Array xt, Real dx, Real dy, Real dz] mut [0]
        "translate by (dx,dy,dz): moves the point array xt in place, returns 1";
    Rotate3DX "hfRotate3DX" rotate3d_x SpaceMap [Array xt, Real theta] mut [0]
        "rotate about x by theta radians: moves xt in place, returns 1";
    Rotate3DY "hfRotate3DY" rotate3d_y SpaceMap [Array xt, Real theta] mut [0]
        "rotate about y by theta radians: moves xt in place, returns 1";
    Rotate3DZ "hfRotate3DZ" rotate3d_z SpaceMap [Array xt, Real theta] mut [0]
        "rotate about z by theta radians: moves xt in place, returns 1";
    Stretch3D "hfStretch3D" stretch3d SpaceMap [Array xt, Array x0, Real sx, Real sy, Real sz] mut [0]
        "stretch about point x0 by sx, sy, sz: moves xt in place, returns 1";
    TwistX "hfTwistX" twist_x SpaceMap [Array xt, Real x1, Real x2, Real theta1, Real theta2] mut [0]
        "twist about x, angle theta1 at x1 to theta2 at x2 (radians); xt in place";
    TwistY "hfTwistY" twist_y SpaceMap [Array xt, Real y1, Real y2, Real theta1, Real theta2] mut [0]
        "twist about y, angle theta1 at y1 to theta2 at y2 (radians); xt in place";
    TwistZ "hfTwistZ" twist_z SpaceMap [Array xt, Real z1, Real z2, Real theta1, Real theta2] mut [0]
        "twist about z, angle theta1 at z1 to theta2 at z2 (radians); xt in place";
    TaperX "hfTaperX" taper_x SpaceMap [Array xt, Real x1, Real x2, Real s1, Real s2] mut [0]
        "taper along x, scale s1 at x1 to s2 at x2: moves xt in place, returns 1";
    TaperY "hfTaperY" taper_y SpaceMap [Array xt, Real y1, Real y2, Real s1, Real s2] mut [0]
        "taper along y, scale s1 at y1 to s2 at y2: moves xt in place, returns 1";
    TaperZ "hfTaperZ" taper_z SpaceMap [Array xt, Real z1, Real z2, Real s1, Real s2] mut [0]
        "taper along z, scale s1 at z1 to s2 at z2: moves xt in place, returns 1";
    SpaceMapCubic "hfSpaceMapCubic" space_map_cubic SpaceMap [Array xt, Array source, Array target, Array b] mut [0]
        "cubic warp of source points to target, sizes b: moves xt, returns 1";
    SpaceMapExp "hfSpaceMapExp" space_map_exp SpaceMap [Array xt, Array source, Array target, Array b] mut [0]
        "Gaussian warp of source points to target, sizes b: moves xt, returns 1";

    BezierVolume "hfBezierVolume" bezier_volume Other [Array x, Real l, Real m, Real n, Array bbox, Array w]

        "Bezier volume field in box bbox: l, m, n control point counts, weights w";
    DConeX "hfDConeX" dcone_x Distance [Array x, Array center, Real R]
        "signed distance to a double cone along x, apex at center, radius R at distance 1";
    DConeY "hfDConeY" dcone_y Distance [Array x, Array center, Real R]
        "signed distance to a double cone along y, apex at center, radius R at distance 1";
    DConeZ "hfDConeZ" dcone_z Distance [Array x, Array center, Real R]
        "signed distance to a double cone along z, apex at center, radius R at distance 1";
    DCylinder "hfDCylinder" dcylinder Distance [Array x, Array center, Array u, Real R]
        "signed distance to a cylinder of radius R, axis through center along u";
    DEllipsoid "hfDEllipsoid" dellipsoid Distance [Array x, Array center, Real a, Real b, Real c3]
        "signed distance to an ellipsoid at center with semi-axes a, b, c3";
    DTorusX "hfDTorusX" dtorus_x Distance [Array x, Array center, Real R, Real r0]
        "signed distance to a torus around x: major radius R, tube radius r0";
    DTorusY "hfDTorusY" dtorus_y Distance [Array x, Array center, Real R, Real r0]
        "signed distance to a torus around y: major radius R, tube radius r0";
    DTorusZ "hfDTorusZ" dtorus_z Distance [Array x, Array center, Real R, Real r0]
        "signed distance to a torus around z: major radius R, tube radius r0";
    DUni "hfDUni" d_uni Distance [Real f1, Real f2, Real r, Real alpha]
        "distance-preserving union of f1, f2: rounding r, angle alpha in radians";
    DInt "hfDInt" d_int Distance [Real f1, Real f2, Real r, Real alpha]
        "distance-preserving intersection of f1, f2: rounding r, angle alpha (rad)";
    DSub "hfDSub" d_sub Distance [Real f1, Real f2, Real r, Real alpha]
        "distance-preserving difference f1 minus f2: rounding r, angle alpha (rad)";
    DBlendUni "hfDBlendUni" d_blend_uni Distance [Real f1, Real f2, Real r]
        "distance-based blended union of f1 and f2 within a band of width r";
    DBlendInt "hfDBlendInt" d_blend_int Distance [Real f1, Real f2, Real r]
        "distance-based blended intersection of f1 and f2 within a band of width r";
    Sawtooth "hfSawtooth" sawtooth Other [Real t, Real n, Real a, Real f]
        "Fourier sawtooth at t: n-1 sine terms, frequency f, scaled by 2/(a*pi)";

    AWave "hfA_Wave" a_wave Attribute [Real t, Real b1, Real b2, Real freq]
        "wave between b1 and b2: (1 + sin(freq*t))/2 mapped onto the two bounds";
    ACheckerBoard "hfA_CheckerBoard" a_checker_board Attribute [Array x, Array block, Array gap, Array out, Array cblock, Array cgap] mut [3]
        "3-D checkerboard: out = cblock in a block, cgap in a gap; returns 1";
    AUnion "hfA_Union" a_union Attribute [Real f1, Real f2, Array out, Array c1, Array c2, Real op] mut [2]
        "R-union of f1, f2 (returned); out = c1, c2 or op (0..4) of both where inside";
    ACrackles "hfA_Crackles" a_crackles Attribute [Array x, Array out, Real freq, Array cin, Array table] mut [1 3]
        "crackle noise looked up in table: out = the matching colour of cin; returns 1";
    ACircles "hfA_Circles" a_circles Attribute [Array x, Array out, Array cin, Array table] mut [1 2]
        "concentric shells of width 1 looked up in table: out = colour of cin; returns 1";
    ANoiseG "hfA_NoiseG" a_noise_g Attribute [Array x, Real freq, Real phase]
        "Gardner noise in [0, 1] at x, frequency freq, phase phase";
    ANoiseP "hfA_NoiseP" a_noise_p Attribute [Array x]
        "Perlin gradient noise at x, about -1 to 1";
    ATurbulence "hfA_Turbulence" a_turbulence Attribute [Array x, Real freq]
        "turbulence: sum of |2*noise - 1|/f over octaves f = freq, freq/2, ... >= 1";
    ASetColor "hfA_SetColor" a_set_color Attribute [Real f, Array s, Real r, Real g, Real b] mut [1]
        "where f >= 0, s[1..3] = r, g, b; returns 1";
    ASetAttributes "hfA_SetAttributes" a_set_attributes Attribute [Real f, Array s, Array src] mut [1]
        "where f >= 0, s = src (as many elements as both have); returns 1";
    ALerp "hfA_Lerp" a_lerp Attribute [Array out, Array c1, Array c2, Real f, Real fmin, Real fmax] mut [0]
        "out = c1 to c2 as f goes from fmin to fmax (clamped); returns t";
    ACerp "hfA_Cerp" a_cerp Attribute [Array out, Array c1, Array c2, Real f, Real fmin, Real fmax] mut [0]
        "the same as hfA_Lerp (as in the original); returns t";
    AClamp "hfA_Clamp" a_clamp Attribute [Real f, Real a, Real b]
        "f clamped to [a, b]";
    AFloor "hfA_Floor" a_floor Attribute [Real v]
        "v truncated toward zero (not floor: hfA_Floor(-1.5) = -1)";
    APulse "hfA_Pulse" a_pulse Attribute [Real f, Real hi, Real lo]
        "1 where lo <= f <= hi, else 0 (the upper bound comes first)";
    ALookUpTable "hfA_LookUpTable" a_look_up_table Attribute [Real t, Array out, Array cm, Array e] mut [1]
        "out = colour k of cm where e[k] <= t < e[k+1], else the last; returns 1";
    ASmoothLookUpTable "hfA_SmoothLookUpTable" a_smooth_look_up_table Attribute [Real t, Array out, Array cm, Array e] mut [1]
        "out = colours k, k+1 of cm blended over e[k] <= t < e[k+1], else the last";
    AStep "hfA_Step" a_step Attribute [Real f, Real a]
        "0 where f < a, else 1";
    ASmoothStep "hfA_SmoothStep" a_smooth_step Attribute [Real u1, Real u2, Real u3, Real f, Real a, Real b]
        "smooth step of f from a to b (u1..u3 are ignored, as in the original)";
    AModulo "hfA_Modulo" a_modulo Attribute [Real a, Real b]
        "a modulo b, in [0, b) for b > 0";
    ASpline "hfA_Spline" a_spline Attribute [Array out, Array knots, Real t, Real tmin, Real tmax] mut [0]
        "Catmull-Rom spline through the knots (len(out) each) as t goes tmin to tmax";
    ARGBToHSV "hfA_RGBToHSV" a_rgb_to_hsv Attribute [Array rgb, Array hsv] mut [1]
        "hsv = rgb as hue (degrees), saturation, value; returns 1";
    AHSVToRGB "hfA_HSVToRGB" a_hsv_to_rgb Attribute [Array hsv, Array rgb] mut [1]
        "rgb = hsv (hue in degrees, saturation, value) as red, green, blue; returns 1";
}

/// Names the original interpreter reserves for functions hypercast does not implement: the R package's
/// callback.
pub static UNSUPPORTED: &[&str] = &["hfR"];

impl FuncInfo {
    /// The call as users write it, with the arguments' names: `hfTorusZ(x, center, R, r0)`.
    pub fn signature(&self) -> String {
        format!("{}({})", self.name, self.args.join(", "))
    }
}

impl Func {
    pub fn info(self) -> &'static FuncInfo {
        &FUNCS[self as usize]
    }

    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// For a sum of terms that each vanish outside a ball, which arguments give the balls.
    pub fn terms(self) -> Option<Terms> {
        match self {
            Func::Soft => Some(Terms {
                centre: [1, 2, 3],
                radius: 4,
            }),
            Func::Metaball => Some(Terms {
                centre: [1, 2, 3],
                radius: 5,
            }),
            _ => None,
        }
    }

    /// The parameters whose elements a term list copies, in its rows' order: every array but x (the
    /// first parameter).
    pub fn term_columns(self) -> Vec<usize> {
        let params = self.info().params;
        (1..params.len())
            .filter(|&k| params[k] == Param::Array)
            .collect()
    }
}

/// A library function that sums one term per entry of its centre arrays, where term `i` leaves the sum
/// exactly as it is (it takes the branch that adds nothing) at every point farther than `radius[i]` from
/// `(centre[0][i], centre[1][i], centre[2][i])`, and everywhere when `radius[i] < 0`. The terms are
/// the function's first loop, in index order. A ray may then skip the terms whose balls it misses, and F
/// stays the same bit for bit (`codegen::wgsl`'s term lists; a test checks the claim on the CPU).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Terms {
    /// The argument indices of the centres' x, y and z arrays.
    pub centre: [usize; 3],
    /// The argument index of the radii's array.
    pub radius: usize,
}

/// Finds a function by name, ignoring case as the original does.
pub fn lookup(name: &str) -> Option<&'static FuncInfo> {
    FUNCS.iter().find(|f| f.name.eq_ignore_ascii_case(name))
}

/// The canonical spelling of a reserved but unimplemented function name.
pub fn lookup_unsupported(name: &str) -> Option<&'static str> {
    UNSUPPORTED
        .iter()
        .copied()
        .find(|n| n.eq_ignore_ascii_case(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_indexed_by_variant_and_names_are_unique() {
        for (i, f) in FUNCS.iter().enumerate() {
            assert_eq!(f.func as usize, i, "{}", f.name);
            assert_eq!(lookup(&f.name.to_uppercase()).map(|g| g.func), Some(f.func));
            for &m in f.mutates {
                assert_eq!(f.params[m], Param::Array, "{} mutates a non-array", f.name);
            }
            assert!(lookup_unsupported(f.name).is_none());
        }
        let mut names: Vec<String> = FUNCS.iter().map(|f| f.name.to_lowercase()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), FUNCS.len());
    }

    #[test]
    fn space_maps_mutate_their_first_argument() {
        for f in FUNCS.iter().filter(|f| f.group == Group::SpaceMap) {
            assert_eq!(f.mutates, &[0], "{}", f.name);
        }
    }
}
