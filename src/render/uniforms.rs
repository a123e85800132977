//! The uniform block every pass reads: [`Params`], the Rust twin of `struct Params` in
//! `shaders/common.wgsl` (a test checks the two layouts against naga's), and the point evaluator's.
//! The passes bind it, like their other blocks, as a read-only storage buffer ([`storage_entry`] says why).

use super::device::Gpu;
use super::modes::Binding;
use crate::scene::{Projection, Settings, MAX_STEPS};

/// The most segments robust mode's walk visits per pixel: a bound on its work, like [`MAX_STEPS`].
/// A pixel that runs out is flagged and counts as a hit, so that robust mode never misses.
pub const ROBUST_STEPS: u32 = 1 << 14;

/// `struct PointParams` of `shaders/points.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct PointParams {
    pub count: u32,
    pub loop_cap: u32,
    pub nan_bits: u32,
    /// Always 0: `hf_zero()`, the bound of codegen's chain barriers.
    pub zero: u32,
    pub params: [[f32; 4]; 16],
}

/// `struct Params` of `shaders/common.wgsl`, member for member.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct Params {
    eye: [f32; 4],
    right: [f32; 4],
    up: [f32; 4],
    fwd: [f32; 4],
    box_min: [f32; 4],
    box_max: [f32; 4],
    light0_pos: [f32; 4],
    light0_color: [f32; 4],
    light1_pos: [f32; 4],
    light1_color: [f32; 4],
    color: [f32; 4],
    background: [f32; 4],
    counts: [u32; 4],
    flags: [u32; 4],
    texture: [u32; 4],
    texture_f: [f32; 4],
    texture_c0: [f32; 4],
    texture_c1: [f32; 4],
    target_texture: [u32; 4],
    target_texture_f: [f32; 4],
    target_c0: [f32; 4],
    target_c1: [f32; 4],
    params: [[f32; 4]; 16],
}

/// What the shading pipeline is specialised for (the `override`s of `shaders/shading.wgsl`): the model's
/// texture or view, the morph target's texture and whether the model has attributes. The parameter
/// block's `texture` words are made from the same key, so the two always agree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct ShadeKey {
    kind: u32,
    view: bool,
    target: u32,
    attributes: bool,
}

impl ShadeKey {
    /// No texture, view, morph target's texture or attributes: the `override`s' defaults, which a
    /// pass that shades its own pixels is built with ([`super::modes::ModeSpec::shaded`]).
    pub const PLAIN: ShadeKey = ShadeKey {
        kind: 0,
        view: false,
        target: 0,
        attributes: false,
    };

    pub fn of(s: &Settings, attributes: bool) -> ShadeKey {
        let m = &s.material;
        ShadeKey {
            kind: m.texture.kind.code(),
            view: m.texture.kind.is_view(),
            // A view never blends.
            target: if m.target_texture.kind.is_view() {
                0
            } else {
                m.target_texture.kind.code()
            },
            attributes,
        }
    }

    /// The values of the shader's `override`s.
    pub fn constants(&self) -> [(&'static str, f64); 4] {
        [
            ("SH_KIND", f64::from(self.kind)),
            ("SH_VIEW", f64::from(u8::from(self.view))),
            ("SH_TARGET", f64::from(self.target)),
            ("SH_ATTRIBUTES", f64::from(u8::from(self.attributes))),
        ]
    }
}

fn v4(v: glam::DVec3, w: f64) -> [f32; 4] {
    [v.x as f32, v.y as f32, v.z as f32, w as f32]
}

pub(super) fn params(s: &Settings) -> Params {
    let b = s.camera.basis();
    let (ortho, tan) = match s.camera.projection {
        Projection::Ortho(h) => (h, 0.0),
        Projection::Perspective(fov) => (0.0, (fov.to_radians() * 0.5).tan()),
    };
    let mut a = [[0.0f32; 4]; 16];
    for (i, v) in s.params.iter().take(super::MAX_PARAMS).enumerate() {
        a[i / 4][i % 4] = *v as f32;
    }
    let m = &s.material;
    let t = &m.texture;
    let g = &m.target_texture;
    let key = ShadeKey::of(s, false);
    Params {
        eye: v4(s.camera.eye, ortho),
        right: v4(b.r, tan),
        up: v4(b.u, f64::from(s.width)),
        fwd: v4(b.f, f64::from(s.height)),
        box_min: v4(s.bbox.min, s.step()),
        box_max: v4(s.bbox.max, s.tolerance),
        light0_pos: v4(s.lights[0].position, s.eps()),
        light0_color: v4(s.lights[0].color, m.shininess),
        light1_pos: v4(s.lights[1].position, m.ambient),
        light1_color: v4(s.lights[1].color, m.diffuse),
        color: v4(m.color, m.specular),
        background: v4(s.background, 1.0),
        counts: [
            s.newton_iterations.min(64),
            s.loop_cap,
            f32::NAN.to_bits(),
            MAX_STEPS,
        ],
        flags: [
            u32::from(s.transparent),
            ROBUST_STEPS,
            (s.final_length() as f32).to_bits(),
            0,
        ],
        texture: [
            key.kind,
            t.octaves.clamp(1, 8),
            t.axis.min(2),
            u32::from(key.view),
        ],
        texture_f: [t.scale as f32, t.turbulence as f32, t.max_evals as f32, 0.0],
        texture_c0: v4(t.colors[0], 0.0),
        texture_c1: v4(t.colors[1], 0.0),
        // A morph target's own pattern, and its weight (a view never blends).
        target_texture: [key.target, g.octaves.clamp(1, 8), g.axis.min(2), 0],
        target_texture_f: [
            g.scale as f32,
            g.turbulence as f32,
            m.target_weight.clamp(0.0, 1.0) as f32,
            0.0,
        ],
        target_c0: v4(g.colors[0], 0.0),
        target_c1: v4(g.colors[1], 0.0),
        params: a,
    }
}

/// A read-only storage buffer's entry in a bind group layout: the parameter block, a mode's input, a lifted
/// model's numbers, the model's tables and boxes. The blocks are storage rather than uniform buffers
/// because lavapipe (Mesa 22.3) inlines the values of uniform-buffer loads that steer loops and branches
/// into the shader at every draw whose buffers were bound: it cloned and re-optimised the model's shader
/// and fetched it from the shader cache at every frame, about 11 ms of fixed cost per frame (the torus at
/// 8x8: 11 ms a frame, 0.24 ms with storage buffers) and more for bigger shaders. Storage loads are not
/// inlined, and drivers read a small read-only block at the same speed either way.
pub(super) fn storage_entry(binding: Binding) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: binding.index,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// An integer texture's entry in a bind group layout (the targets the shading pass reads, the tile
/// starts), read with `textureLoad`.
pub(super) fn uint_texture_entry(binding: Binding) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: binding.index,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Uint,
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A float texture's entry in a bind group layout (exact mode's depths, the attributes the shading
/// pass reads), read with `textureLoad`.
pub(super) fn float_texture_entry(binding: Binding) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: binding.index,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

impl Gpu {
    /// The uniform block of a frame's settings.
    pub(super) fn params_buffer(&self, s: &Settings) -> wgpu::Buffer {
        wgpu::util::DeviceExt::create_buffer_init(
            &self.device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("hypercast params"),
                contents: bytemuck::bytes_of(&params(s)),
                usage: wgpu::BufferUsages::STORAGE,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::Params;

    /// The byte offset and size of each member of `struct Params` in common.wgsl, as naga lays it out.
    fn wgsl_layout() -> Vec<(String, u32, u32)> {
        let module = naga::front::wgsl::parse_str(super::super::SHADE).expect("common.wgsl parses");
        let (_, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("Params"))
            .expect("struct Params");
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("Params is a struct")
        };
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).unwrap();
        let mut out: Vec<(String, u32, u32)> = members
            .iter()
            .map(|m| {
                let size = layouter[m.ty].size;
                (m.name.clone().unwrap_or_default(), m.offset, size)
            })
            .collect();
        out.push(("(total)".into(), *span, 0));
        out
    }

    #[test]
    fn the_plain_shading_key_is_the_overrides_defaults() {
        // A pass that shades its own pixels is built without constants, so its overrides keep
        // the WGSL's defaults: they must be the plain key's values.
        let module = naga::front::wgsl::parse_str(super::super::SHADE).expect("the shader parses");
        let defaults: Vec<(String, f64)> = module
            .overrides
            .iter()
            .map(|(_, o)| {
                let init = o.init.expect("every override has a default");
                let value = match module.global_expressions[init] {
                    naga::Expression::Literal(naga::Literal::U32(v)) => f64::from(v),
                    naga::Expression::Literal(naga::Literal::Bool(b)) => f64::from(u8::from(b)),
                    ref e => panic!("{:?}: {e:?}", o.name),
                };
                (o.name.clone().unwrap_or_default(), value)
            })
            .collect();
        let plain: Vec<(String, f64)> = super::ShadeKey::PLAIN
            .constants()
            .iter()
            .map(|(n, v)| (n.to_string(), *v))
            .collect();
        assert_eq!(defaults, plain);
    }

    #[test]
    fn params_match_the_wgsl_uniform_block() {
        // Rust's side: the same members, in the same order, each a 16-byte vec4 or array of them.
        let p: Params = bytemuck::Zeroable::zeroed();
        let base = std::ptr::addr_of!(p) as usize;
        // Each member's name, offset and size.
        macro_rules! members {
            ($($m:ident: $size:expr),* $(,)?) => {
                vec![$((stringify!($m), std::ptr::addr_of!(p.$m) as usize - base, $size)),*]
            };
        }
        let rust: Vec<(&str, usize, usize)> = members![eye: 16, right: 16, up: 16, fwd: 16, box_min: 16, box_max: 16, light0_pos: 16, light0_color: 16, light1_pos: 16, light1_color: 16, color: 16, background: 16, counts: 16, flags: 16, texture: 16, texture_f: 16, texture_c0: 16, texture_c1: 16, target_texture: 16, target_texture_f: 16, target_c0: 16, target_c1: 16, params: 256];
        let wgsl = wgsl_layout();
        assert_eq!(wgsl.len(), rust.len() + 1, "{wgsl:?}");
        for ((name, off, size), (wn, woff, wsize)) in rust.iter().zip(&wgsl) {
            assert_eq!(
                (*name, *off as u32, *size as u32),
                (wn.as_str(), *woff, *wsize)
            );
        }
        assert_eq!(
            wgsl.last().unwrap().1 as usize,
            std::mem::size_of::<Params>()
        );
    }
}
