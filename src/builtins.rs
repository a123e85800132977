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
    Other,
}

macro_rules! funcs {
    ($($variant:ident $name:literal $snake:ident $group:ident [$($p:ident)*] $(mut [$($m:literal)*])?;)*) => {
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
    /// Indices of the array parameters the function writes to.
    pub mutates: &'static [usize],
}

funcs! {
    Sqrt "sqrt" sqrt Math [Real];
    Exp "exp" exp Math [Real];
    Log "log" log Math [Real];
    Logd "logd" logd Math [Real];
    Sin "sin" sin Math [Real];
    Cos "cos" cos Math [Real];
    Tan "tan" tan Math [Real];
    Asin "asin" asin Math [Real];
    Acos "acos" acos Math [Real];
    Atan "atan" atan Math [Real];
    Abs "abs" abs Math [Real];
    Sinh "sinh" sinh Math [Real];
    Cosh "cosh" cosh Math [Real];
    Tanh "tanh" tanh Math [Real];
    Sign "sign" sign Math [Real];
    Ceil "ceil" ceil Math [Real];
    Floor "floor" floor Math [Real];
    Int "int" int Math [Real];
    Frac "frac" frac Math [Real];
    Mod "mod" mod Math [Real Real];
    Max "max" max Math [Real Real];
    Min "min" min Math [Real Real];
    Atan2 "atan2" atan2 Math [Real Real];

    Sphere "hfSphere" sphere Primitive [Array Array Real];
    Ellipsoid "hfEllipsoid" ellipsoid Primitive [Array Array Real Real Real];
    CylinderX "hfCylinderX" cylinder_x Primitive [Array Array Real];
    CylinderY "hfCylinderY" cylinder_y Primitive [Array Array Real];
    CylinderZ "hfCylinderZ" cylinder_z Primitive [Array Array Real];
    EllCylX "hfEllCylX" ell_cyl_x Primitive [Array Array Real Real];
    EllCylY "hfEllCylY" ell_cyl_y Primitive [Array Array Real Real];
    EllCylZ "hfEllCylZ" ell_cyl_z Primitive [Array Array Real Real];
    TorusX "hfTorusX" torus_x Primitive [Array Array Real Real];
    TorusY "hfTorusY" torus_y Primitive [Array Array Real Real];
    TorusZ "hfTorusZ" torus_z Primitive [Array Array Real Real];
    ConeX "hfConeX" cone_x Primitive [Array Array Real];
    ConeY "hfConeY" cone_y Primitive [Array Array Real];
    ConeZ "hfConeZ" cone_z Primitive [Array Array Real];
    EllConeX "hfEllConeX" ell_cone_x Primitive [Array Array Real Real];
    EllConeY "hfEllConeY" ell_cone_y Primitive [Array Array Real Real];
    EllConeZ "hfEllConeZ" ell_cone_z Primitive [Array Array Real Real];
    Block "hfBlock" block Primitive [Array Array Real Real Real];
    Superell "hfSuperell" superell Primitive [Array Array Real Real Real Real Real];
    Blobby "hfBlobby" blobby Primitive [Array Array Array Array Array Array Real];
    Metaball "hfMetaball" metaball Primitive [Array Array Array Array Array Array Real];
    Soft "hfSoft" soft Primitive [Array Array Array Array Array Real];
    NoiseG "hfNoiseG" noise_g Primitive [Array Real Real Real];

    ConvPoint "hfConvPoint" conv_point Convolution [Array Array Array Real];
    ConvLine "hfConvLine" conv_line Convolution [Array Array Array Array Real];
    ConvArc "hfConvArc" conv_arc Convolution [Array Array Array Array Array Array Array Real] mut [3 5];
    ConvTriangle "hfConvTriangle" conv_triangle Convolution [Array Array Array Real];
    ConvCurve "hfConvCurve" conv_curve Convolution [Array Array Array Real];
    ConvMesh "hfConvMesh" conv_mesh Convolution [Array Array Array Array Real];
    ConvLineR "hfConvLineR" conv_line_r Convolution [Array Array Array Real];

    BlendUni "hfBlendUni" blend_uni Blend [Real Real Real Real Real];
    BlendInt "hfBlendInt" blend_int Blend [Real Real Real Real Real];

    Scale3D "hfScale3D" scale3d SpaceMap [Array Real Real Real] mut [0];
    Shift3D "hfShift3D" shift3d SpaceMap [Array Real Real Real] mut [0];
    Rotate3DX "hfRotate3DX" rotate3d_x SpaceMap [Array Real] mut [0];
    Rotate3DY "hfRotate3DY" rotate3d_y SpaceMap [Array Real] mut [0];
    Rotate3DZ "hfRotate3DZ" rotate3d_z SpaceMap [Array Real] mut [0];
    Stretch3D "hfStretch3D" stretch3d SpaceMap [Array Array Real Real Real] mut [0];
    TwistX "hfTwistX" twist_x SpaceMap [Array Real Real Real Real] mut [0];
    TwistY "hfTwistY" twist_y SpaceMap [Array Real Real Real Real] mut [0];
    TwistZ "hfTwistZ" twist_z SpaceMap [Array Real Real Real Real] mut [0];
    TaperX "hfTaperX" taper_x SpaceMap [Array Real Real Real Real] mut [0];
    TaperY "hfTaperY" taper_y SpaceMap [Array Real Real Real Real] mut [0];
    TaperZ "hfTaperZ" taper_z SpaceMap [Array Real Real Real Real] mut [0];
    SpaceMapCubic "hfSpaceMapCubic" space_map_cubic SpaceMap [Array Array Array Array] mut [0];
    SpaceMapExp "hfSpaceMapExp" space_map_exp SpaceMap [Array Array Array Array] mut [0];

    BezierVolume "hfBezierVolume" bezier_volume Other [Array Real Real Real Array Array];
    DConeX "hfDConeX" dcone_x Distance [Array Array Real];
    DConeY "hfDConeY" dcone_y Distance [Array Array Real];
    DConeZ "hfDConeZ" dcone_z Distance [Array Array Real];
    DCylinder "hfDCylinder" dcylinder Distance [Array Array Array Real];
    DEllipsoid "hfDEllipsoid" dellipsoid Distance [Array Array Real Real Real];
    DTorusX "hfDTorusX" dtorus_x Distance [Array Array Real Real];
    DTorusY "hfDTorusY" dtorus_y Distance [Array Array Real Real];
    DTorusZ "hfDTorusZ" dtorus_z Distance [Array Array Real Real];
    DUni "hfDUni" d_uni Distance [Real Real Real Real];
    DInt "hfDInt" d_int Distance [Real Real Real Real];
    DSub "hfDSub" d_sub Distance [Real Real Real Real];
    DBlendUni "hfDBlendUni" d_blend_uni Distance [Real Real Real];
    DBlendInt "hfDBlendInt" d_blend_int Distance [Real Real Real];
    Sawtooth "hfSawtooth" sawtooth Other [Real Real Real Real];
}

/// Names the original interpreter reserves for functions hypercast does not implement yet: the attribute
/// library (it comes with procedural textures) and the R package's callback.
pub static UNSUPPORTED: &[&str] = &[
    "hfR",
    "hfA_Wave",
    "hfA_CheckerBoard",
    "hfA_Union",
    "hfA_Crackles",
    "hfA_Circles",
    "hfA_NoiseG",
    "hfA_NoiseP",
    "hfA_Turbulence",
    "hfA_SetColor",
    "hfA_SetAttributes",
    "hfA_Lerp",
    "hfA_Cerp",
    "hfA_Clamp",
    "hfA_Floor",
    "hfA_Pulse",
    "hfA_LookUpTable",
    "hfA_SmoothLookUpTable",
    "hfA_Step",
    "hfA_SmoothStep",
    "hfA_Modulo",
    "hfA_Spline",
    "hfA_RGBToHSV",
    "hfA_HSVToRGB",
];

impl Func {
    pub fn info(self) -> &'static FuncInfo {
        &FUNCS[self as usize]
    }

    pub fn name(self) -> &'static str {
        self.info().name
    }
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
