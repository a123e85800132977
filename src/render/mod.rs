//! The GPU side: a model's WGSL and [`Settings`](crate::scene::Settings) in, pixels, depths and per-pixel
//! statistics out.
//!
//! A frame is two passes. The model's pass, compiled for every model (the generated WGSL, then
//! `common.wgsl`, `raycast.wgsl` and each mode's own shader), writes each pixel's surface (normal, hit)
//! and statistics (evaluations, flags, depth) to two integer targets; the shading pass, compiled once per
//! device, lights them into the colour target. A model whose object assigns its attributes (`s`) has
//! the attribute pass between them (`fs_attributes`): its `s[1..3]` at each hit are the colour to light. Nothing here panics on a GPU error: errors are captured
//! with error scopes and returned, and the device's uncaptured-error handler only logs.
//!
//! - [`device`]: opening an adapter, [`Gpu`], errors;
//! - [`uniforms`]: the uniform block (`Params`, checked against naga's layout of `common.wgsl`);
//! - [`modes`]: one [`ModeSpec`] per render mode: entry point, shader, bindings, title;
//! - [`pipelines`]: a model's [`ModelPipeline`], one pipeline per mode, and the shading pass;
//! - [`frame`]: the targets, each declared once with its binding, [`Frame`], drawing and reading back;
//! - [`points`]: F at a list of points, for conformance tests.

pub mod device;
pub mod frame;
pub mod modes;
pub mod pipelines;
pub mod points;
pub mod uniforms;

pub use device::{Backend, Gpu, RenderError};
pub use frame::{Frame, Traced, HIT, LOOP_CAP, NON_FINITE, ROBUST_CAP, SHADE_INPUTS};
pub use modes::{ModeData, ModeSpec};
pub use pipelines::ModelPipeline;

use std::sync::OnceLock;

/// The `a` values the uniform block holds (`params` in `common.wgsl`); later ones read 0.
pub const MAX_PARAMS: usize = 64;

const COMMON: &str = include_str!("../../shaders/common.wgsl");

/// What follows a model's WGSL in its shader: the shared declarations, the general ray caster, the
/// shading functions, then the other modes' shaders, as their specs give them.
pub fn raycast() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        let mut t = format!(
            "{COMMON}{}{SHADING}",
            include_str!("../../shaders/raycast.wgsl")
        );
        for spec in &modes::SPECS {
            t.push_str(spec.shader);
        }
        t.push_str(include_str!("../../shaders/tiles.wgsl"));
        t.push_str(include_str!("../../shaders/attributes.wgsl"));
        t
    })
}

/// How a pixel is lit and textured: in the shading pass's shader, and in the model's for the modes that
/// shade their own pixels ([`modes::ModeSpec::shaded`]).
const SHADING: &str = include_str!("../../shaders/shading.wgsl");

/// The shading pass's shader, the same for every model.
pub const SHADE: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/shading.wgsl"),
    include_str!("../../shaders/shade.wgsl")
);
pub const POINTS: &str = include_str!("../../shaders/points.wgsl");

/// The largest image side we render; the device may allow less.
pub const MAX_SIZE: u32 = 8192;
