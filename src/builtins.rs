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
    ($($variant:ident $name:literal $group:ident [$($p:ident)*] $(mut [$($m:literal)*])?;)*) => {
        /// A built-in or library function, one variant per row of [`FUNCS`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Func { $($variant,)* }

        /// The table, in the order of [`Func`]'s variants.
        pub static FUNCS: &[FuncInfo] = &[
            $(FuncInfo {
                func: Func::$variant,
                name: $name,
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
    pub group: Group,
    pub params: &'static [Param],
    /// Indices of the array parameters the function writes to.
    pub mutates: &'static [usize],
}

funcs! {
    Sqrt "sqrt" Math [Real];
    Exp "exp" Math [Real];
    Log "log" Math [Real];
    Logd "logd" Math [Real];
    Sin "sin" Math [Real];
    Cos "cos" Math [Real];
    Tan "tan" Math [Real];
    Asin "asin" Math [Real];
    Acos "acos" Math [Real];
    Atan "atan" Math [Real];
    Abs "abs" Math [Real];
    Sinh "sinh" Math [Real];
    Cosh "cosh" Math [Real];
    Tanh "tanh" Math [Real];
    Sign "sign" Math [Real];
    Ceil "ceil" Math [Real];
    Floor "floor" Math [Real];
    Int "int" Math [Real];
    Frac "frac" Math [Real];
    Mod "mod" Math [Real Real];
    Max "max" Math [Real Real];
    Min "min" Math [Real Real];
    Atan2 "atan2" Math [Real Real];

    Sphere "hfSphere" Primitive [Array Array Real];
    Ellipsoid "hfEllipsoid" Primitive [Array Array Real Real Real];
    CylinderX "hfCylinderX" Primitive [Array Array Real];
    CylinderY "hfCylinderY" Primitive [Array Array Real];
    CylinderZ "hfCylinderZ" Primitive [Array Array Real];
    EllCylX "hfEllCylX" Primitive [Array Array Real Real];
    EllCylY "hfEllCylY" Primitive [Array Array Real Real];
    EllCylZ "hfEllCylZ" Primitive [Array Array Real Real];
    TorusX "hfTorusX" Primitive [Array Array Real Real];
    TorusY "hfTorusY" Primitive [Array Array Real Real];
    TorusZ "hfTorusZ" Primitive [Array Array Real Real];
    ConeX "hfConeX" Primitive [Array Array Real];
    ConeY "hfConeY" Primitive [Array Array Real];
    ConeZ "hfConeZ" Primitive [Array Array Real];
    EllConeX "hfEllConeX" Primitive [Array Array Real Real];
    EllConeY "hfEllConeY" Primitive [Array Array Real Real];
    EllConeZ "hfEllConeZ" Primitive [Array Array Real Real];
    Block "hfBlock" Primitive [Array Array Real Real Real];
    Superell "hfSuperell" Primitive [Array Array Real Real Real Real Real];
    Blobby "hfBlobby" Primitive [Array Array Array Array Array Array Real];
    Metaball "hfMetaball" Primitive [Array Array Array Array Array Array Real];
    Soft "hfSoft" Primitive [Array Array Array Array Array Real];
    NoiseG "hfNoiseG" Primitive [Array Real Real Real];

    ConvPoint "hfConvPoint" Convolution [Array Array Array Real];
    ConvLine "hfConvLine" Convolution [Array Array Array Array Real];
    ConvArc "hfConvArc" Convolution [Array Array Array Array Array Array Array Real] mut [3 5];
    ConvTriangle "hfConvTriangle" Convolution [Array Array Array Real];
    ConvCurve "hfConvCurve" Convolution [Array Array Array Real];
    ConvMesh "hfConvMesh" Convolution [Array Array Array Array Real];
    ConvLineR "hfConvLineR" Convolution [Array Array Array Real];

    BlendUni "hfBlendUni" Blend [Real Real Real Real Real];
    BlendInt "hfBlendInt" Blend [Real Real Real Real Real];

    Scale3D "hfScale3D" SpaceMap [Array Real Real Real] mut [0];
    Shift3D "hfShift3D" SpaceMap [Array Real Real Real] mut [0];
    Rotate3DX "hfRotate3DX" SpaceMap [Array Real] mut [0];
    Rotate3DY "hfRotate3DY" SpaceMap [Array Real] mut [0];
    Rotate3DZ "hfRotate3DZ" SpaceMap [Array Real] mut [0];
    Stretch3D "hfStretch3D" SpaceMap [Array Array Real Real Real] mut [0];
    TwistX "hfTwistX" SpaceMap [Array Real Real Real Real] mut [0];
    TwistY "hfTwistY" SpaceMap [Array Real Real Real Real] mut [0];
    TwistZ "hfTwistZ" SpaceMap [Array Real Real Real Real] mut [0];
    TaperX "hfTaperX" SpaceMap [Array Real Real Real Real] mut [0];
    TaperY "hfTaperY" SpaceMap [Array Real Real Real Real] mut [0];
    TaperZ "hfTaperZ" SpaceMap [Array Real Real Real Real] mut [0];
    SpaceMapCubic "hfSpaceMapCubic" SpaceMap [Array Array Array Array] mut [0];
    SpaceMapExp "hfSpaceMapExp" SpaceMap [Array Array Array Array] mut [0];

    BezierVolume "hfBezierVolume" Other [Array Real Real Real Array Array];
    DConeX "hfDConeX" Distance [Array Array Real];
    DConeY "hfDConeY" Distance [Array Array Real];
    DConeZ "hfDConeZ" Distance [Array Array Real];
    DCylinder "hfDCylinder" Distance [Array Array Array Real];
    DEllipsoid "hfDEllipsoid" Distance [Array Array Real Real Real];
    DTorusX "hfDTorusX" Distance [Array Array Real Real];
    DTorusY "hfDTorusY" Distance [Array Array Real Real];
    DTorusZ "hfDTorusZ" Distance [Array Array Real Real];
    DUni "hfDUni" Distance [Real Real Real Real];
    DInt "hfDInt" Distance [Real Real Real Real];
    DSub "hfDSub" Distance [Real Real Real Real];
    DBlendUni "hfDBlendUni" Distance [Real Real Real];
    DBlendInt "hfDBlendInt" Distance [Real Real Real];
    Sawtooth "hfSawtooth" Other [Real Real Real Real];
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
