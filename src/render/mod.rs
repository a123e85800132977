//! The GPU side: a model's WGSL and [`Settings`] in, pixels, depths and per-pixel statistics out.
//!
//! [`Gpu`] owns the wgpu device; [`Gpu::pipeline`] builds the ray-casting pipeline for one model (the
//! generated WGSL before `shaders/raycast.wgsl`); [`Gpu::render`] draws offscreen into three targets (colour,
//! depth, statistics) and reads them back. Nothing here panics on a GPU error: errors are captured with
//! error scopes and returned, and the device's uncaptured-error handler only logs.

use crate::codegen::{self, wgsl::ModelWgsl};
use crate::diag::Diagnostic;
use crate::scene::Mode;
use crate::scene::{Projection, Settings, MAX_STEPS};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

/// What follows a model's WGSL in its shader: the shared declarations, then the modes' entry points.
pub const RAYCAST: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/raycast.wgsl")
);
/// The shading pass's shader, the same for every model.
pub const SHADE: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/shade.wgsl")
);
pub const POINTS: &str = include_str!("../../shaders/points.wgsl");

/// The largest image side we render; the device may allow less.
pub const MAX_SIZE: u32 = 8192;

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("no GPU adapter was found ({0}); on Linux without a GPU, install Mesa's software drivers (lavapipe: `mesa-vulkan-drivers`, or llvmpipe through EGL)")]
    NoAdapter(String),
    #[error("the GPU device could not be opened: {0}")]
    Device(String),
    #[error("the generated shader was rejected: {}", .0.message)]
    Shader(Box<Diagnostic>),
    #[error("GPU error: {0}")]
    Gpu(String),
    #[error("{0}")]
    Settings(String),
}

/// An opened GPU.
#[derive(Debug)]
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
    /// The shading pass, built on the first frame.
    shade: OnceLock<Shade>,
    building_shade: Mutex<()>,
}

/// The second pass of every frame: colour from the model pass's surface and statistics targets.
#[derive(Debug)]
struct Shade {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

/// A model's compiled ray-casting pipeline.
///
/// The general-mode pipeline is built with the module; the exact and procedural ones on their first use,
/// because each costs a full shader compile on a software driver and most edits
/// are looked at in one or two modes only.
///
/// A model generated with its numbers lifted ([`codegen::wgsl::generate_lifted`]) reads them from a
/// uniform buffer; [`Gpu::with_constants`] gives the same shader another model's numbers, sharing the
/// module and the lazily built pipelines.
#[derive(Clone, Debug)]
pub struct ModelPipeline {
    module: wgpu::ShaderModule,
    /// General mode (`fs_main`).
    general: wgpu::RenderPipeline,
    /// Exact-root mode (`fs_exact`, which reads t from a texture).
    exact: Arc<OnceLock<wgpu::RenderPipeline>>,
    /// Procedural exact roots (`fs_procedural`, which solves the leaves per pixel).
    procedural: Arc<OnceLock<wgpu::RenderPipeline>>,
    /// Held while a lazy pipeline is built, so that a second thread waits for it instead of compiling
    /// the same shader again.
    building: Arc<Mutex<()>>,
    /// The lifted numbers (binding 4), for a model generated with them lifted.
    constants: Option<wgpu::Buffer>,
    layout: wgpu::BindGroupLayout,
    exact_layout: wgpu::BindGroupLayout,
    procedural_layout: wgpu::BindGroupLayout,
    /// The model's WGSL, to tell whether a new version of the model needs a new pipeline at all.
    model_source: String,
    /// Size of the whole shader text.
    pub wgsl_bytes: usize,
    /// Shader module and general pipeline creation.
    pub create_ms: f64,
}

impl ModelPipeline {
    /// Whether `model` compiles to this very shader (an edit to comments or layout, or one that sema
    /// lowers to the same program), so that this pipeline can be kept.
    pub fn same_shader(&self, model: &ModelWgsl) -> bool {
        self.model_source == model.source
    }

    /// Whether this pipeline reads the model's numbers from a uniform buffer.
    pub fn lifted(&self) -> bool {
        self.constants.is_some()
    }
}

/// What one render produced, row by row from the top.
#[derive(Clone, Debug)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
    /// Distance to the first hit along the unit direction; +inf for a miss.
    pub depth: Vec<f32>,
    /// F evaluations per pixel.
    pub evals: Vec<u32>,
    /// Per pixel: bit 0 hit, bit 1 a non-finite F was seen, bit 2 a loop hit its cap.
    pub flags: Vec<u32>,
    /// Wall time of each frame, submission to completion (of a frame shaded again: those of its trace).
    pub frame_ms: Vec<f64>,
    /// For a frame shaded again ([`Gpu::reshade`]), the wall time of that shading pass.
    pub reshaded_ms: Option<f64>,
    /// What the model's pass left on the GPU, for [`Gpu::reshade`]; `None` for frames made elsewhere.
    pub traced: Option<Arc<Traced>>,
}

/// The model pass's targets of a frame, and the settings it was traced with.
#[derive(Debug)]
pub struct Traced {
    surface: wgpu::Texture,
    stats: wgpu::Texture,
    settings: Settings,
}

impl Frame {
    /// Whether [`Gpu::reshade`] can give this frame the look of `s`.
    pub fn can_reshade(&self, s: &Settings) -> bool {
        self.traced
            .as_ref()
            .is_some_and(|t| t.settings.same_geometry(s))
    }

    pub fn count(&self, bit: u32) -> usize {
        self.flags.iter().filter(|f| *f & bit != 0).count()
    }

    pub fn median_frame_ms(&self) -> f64 {
        let mut v = self.frame_ms.clone();
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
    }

    pub fn mean_evals(&self) -> f64 {
        self.evals.iter().map(|&e| f64::from(e)).sum::<f64>() / self.evals.len().max(1) as f64
    }
}

pub const HIT: u32 = 1;
pub const NON_FINITE: u32 = 2;
pub const LOOP_CAP: u32 = 4;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct PointParams {
    count: u32,
    loop_cap: u32,
    nan_bits: u32,
    pad: u32,
    params: [[f32; 4]; 16],
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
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
    params: [[f32; 4]; 16],
}

fn v4(v: glam::DVec3, w: f64) -> [f32; 4] {
    [v.x as f32, v.y as f32, v.z as f32, w as f32]
}

fn params(s: &Settings) -> Params {
    let b = s.camera.basis();
    let (ortho, tan) = match s.camera.projection {
        Projection::Ortho(h) => (h, 0.0),
        Projection::Perspective(fov) => (0.0, (fov.to_radians() * 0.5).tan()),
    };
    let mut a = [[0.0f32; 4]; 16];
    for (i, v) in s.params.iter().take(64).enumerate() {
        a[i / 4][i % 4] = *v as f32;
    }
    let m = &s.material;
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
        flags: [u32::from(s.transparent), 0, 0, 0],
        params: a,
    }
}

/// What a mode adds to the general pipeline's inputs.
enum Extra<'a> {
    None,
    Exact(&'a [f32]),
    Procedural(&'a [[f32; 4]]),
}

const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const STATS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Uint;

/// The value in `cell`, built at most once however many threads ask for it at the same time: `build` runs
/// under `lock`, and a failed build leaves the cell empty for the next caller.
fn build_once<'a, T>(
    cell: &'a OnceLock<T>,
    lock: &Mutex<()>,
    build: impl FnOnce() -> Result<T, RenderError>,
) -> Result<&'a T, RenderError> {
    if let Some(done) = cell.get() {
        return Ok(done);
    }
    let _guard = lock.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(done) = cell.get() {
        return Ok(done);
    }
    let made = build()?;
    Ok(cell.get_or_init(|| made))
}

/// The uniform block's entry in a bind group layout.
fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A colour attachment cleared at the start of its pass.
fn attach(view: &wgpu::TextureView) -> Option<wgpu::RenderPassColorAttachment<'_>> {
    Some(wgpu::RenderPassColorAttachment {
        view,
        depth_slice: None,
        resolve_target: None,
        ops: wgpu::Operations {
            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
            store: wgpu::StoreOp::Store,
        },
    })
}

/// Records one pass of the full-screen triangle.
fn full_screen_pass(
    enc: &mut wgpu::CommandEncoder,
    label: &str,
    attachments: &[Option<wgpu::RenderPassColorAttachment>],
    pipeline: &wgpu::RenderPipeline,
    bind: &wgpu::BindGroup,
) {
    let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: attachments,
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, bind, &[]);
    pass.draw(0..3, 0..1);
}

/// Waits for the GPU. On the GL backend a long frame makes a blocking poll time out: keep waiting.
fn wait(device: &wgpu::Device) -> Result<(), RenderError> {
    for _ in 0..1000 {
        match device.poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: None,
        }) {
            Ok(_) => return Ok(()),
            Err(wgpu::PollError::Timeout) => continue,
            Err(e) => return Err(RenderError::Gpu(e.to_string())),
        }
    }
    Err(RenderError::Gpu("the GPU did not finish the frame".into()))
}

/// Which wgpu backend to open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// Whatever `WGPU_BACKEND` names, else Vulkan or GL.
    Any,
    Vulkan,
    Gl,
}

impl Gpu {
    /// Opens the first adapter wgpu finds, on the backends `WGPU_BACKEND` names (default: Vulkan and GL).
    pub fn new() -> Result<Gpu, RenderError> {
        Gpu::open(Backend::Any)
    }

    pub fn open(backend: Backend) -> Result<Gpu, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = match backend {
            Backend::Any => {
                wgpu::Backends::from_env().unwrap_or(wgpu::Backends::VULKAN | wgpu::Backends::GL)
            }
            Backend::Vulkan => wgpu::Backends::VULKAN,
            Backend::Gl => wgpu::Backends::GL,
        };
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let info = adapter.get_info();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("hypercast"),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Gpu::shared(device, queue, info))
    }

    /// A device someone else opened (the IDE's window, so that the panes and egui share one device).
    pub fn shared(device: wgpu::Device, queue: wgpu::Queue, info: wgpu::AdapterInfo) -> Gpu {
        // The default handler panics; a GPU error must never take the process down.
        device.on_uncaptured_error(Arc::new(|e: wgpu::Error| {
            eprintln!("hypercast: uncaptured GPU error: {e}");
        }));
        Gpu {
            device,
            queue,
            info,
            shade: OnceLock::new(),
            building_shade: Mutex::new(()),
        }
    }

    /// `vulkan` or `gl`, as wgpu names its backends.
    pub fn backend(&self) -> String {
        self.info.backend.to_string().to_lowercase()
    }

    /// F at each point, in f32 on the GPU, with the model's `a` values and loop cap.
    pub fn eval_points(
        &self,
        model: &ModelWgsl,
        params: &[f64],
        loop_cap: u32,
        points: &[[f64; 3]],
    ) -> Result<Vec<f32>, RenderError> {
        use wgpu::util::DeviceExt;
        if points.is_empty() {
            return Ok(Vec::new());
        }
        let source = format!("{}{POINTS}", model.source);
        if let Err(e) = codegen::validate(&source) {
            return Err(RenderError::Shader(Box::new(codegen::diagnostic(
                model, &e,
            ))));
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("hypercast points"),
                source: wgpu::ShaderSource::Wgsl(source.as_str().into()),
            });
        let pipeline = self
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some("hypercast points"),
                layout: None,
                module: &module,
                entry_point: Some("eval_points"),
                compilation_options: Default::default(),
                cache: None,
            });
        let mut a = [[0.0f32; 4]; 16];
        for (i, v) in params.iter().take(64).enumerate() {
            a[i / 4][i % 4] = *v as f32;
        }
        let uniform = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("hypercast point params"),
                contents: bytemuck::bytes_of(&PointParams {
                    count: points.len() as u32,
                    loop_cap,
                    nan_bits: f32::NAN.to_bits(),
                    pad: 0,
                    params: a,
                }),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let pts: Vec<[f32; 4]> = points
            .iter()
            .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32, 0.0])
            .collect();
        let input = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("hypercast points"),
                contents: bytemuck::cast_slice(&pts),
                usage: wgpu::BufferUsages::STORAGE,
            });
        let size = (points.len() * 4) as u64;
        let output = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("hypercast values"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("hypercast values readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercast points"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: input.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: output.as_entire_binding(),
                },
            ],
        });
        let mut enc = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups((points.len() as u32).div_ceil(64), 1, 1);
        }
        enc.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
        self.queue.submit([enc.finish()]);
        readback.slice(..).map_async(wgpu::MapMode::Read, |_| {});
        wait(&self.device)?;
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        let data = readback
            .slice(..)
            .get_mapped_range()
            .map_err(|e| RenderError::Gpu(format!("reading values back failed: {e}")))?;
        Ok(data
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect())
    }

    /// Creates the model's shader module and general pipeline; a shader naga rejects comes back as a
    /// diagnostic at the HyperFun span its error maps to.
    pub fn pipeline(&self, model: &ModelWgsl) -> Result<ModelPipeline, RenderError> {
        let source = format!("{}{RAYCAST}", model.source);
        let lifted = !model.constants.is_empty();
        let start = Instant::now();
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        // SAFETY: naga's loop bounding is off because every loop in our shaders is bounded already: the
        // ray caster's by uniforms, the model's `while` loops by an iteration cap (codegen), the library's
        // by array lengths or clamped counts. Bounds checks stay on.
        #[allow(unsafe_code)]
        let module = unsafe {
            self.device.create_shader_module_trusted(
                wgpu::ShaderModuleDescriptor {
                    label: Some("hypercast model"),
                    source: wgpu::ShaderSource::Wgsl(source.as_str().into()),
                },
                wgpu::ShaderRuntimeChecks {
                    force_loop_bounding: false,
                    ..wgpu::ShaderRuntimeChecks::checked()
                },
            )
        };
        // A lifted model's numbers are one more uniform block in every mode.
        let with_constants = |entries: &[wgpu::BindGroupLayoutEntry]| {
            let mut v = entries.to_vec();
            if lifted {
                v.push(uniform_entry(4));
            }
            v
        };
        let layout = self
            .device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("hypercast params"),
                entries: &with_constants(&[uniform_entry(0)]),
            });
        let exact_layout = self
            .device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("hypercast exact"),
                entries: &with_constants(&[
                    uniform_entry(0),
                    wgpu::BindGroupLayoutEntry {
                        binding: 1,
                        visibility: wgpu::ShaderStages::FRAGMENT,
                        ty: wgpu::BindingType::Texture {
                            sample_type: wgpu::TextureSampleType::Float { filterable: false },
                            view_dimension: wgpu::TextureViewDimension::D2,
                            multisampled: false,
                        },
                        count: None,
                    },
                ]),
            });
        let procedural_layout =
            self.device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("hypercast procedural"),
                    entries: &with_constants(&[uniform_entry(0), uniform_entry(2)]),
                });
        let general = self.entry_pipeline(&module, &layout, "fs_main");
        if let Some(e) = pollster::block_on(scope.pop()) {
            // wgpu validated the shader with naga already; only a rejected one is validated again, for
            // naga's error with its offset, which the source map turns into a HyperFun span (validating
            // each shader twice cost 7 ms per edit of fdb_c1_gear.hf).
            return Err(match codegen::validate(&source) {
                Err(invalid) => RenderError::Shader(Box::new(codegen::diagnostic(model, &invalid))),
                Ok(()) => RenderError::Gpu(e.to_string()),
            });
        }
        Ok(ModelPipeline {
            module,
            general,
            exact: Arc::new(OnceLock::new()),
            procedural: Arc::new(OnceLock::new()),
            building: Arc::new(Mutex::new(())),
            constants: lifted.then(|| self.constants_buffer(&model.constants)),
            model_source: model.source.clone(),
            layout,
            exact_layout,
            procedural_layout,
            wgsl_bytes: source.len(),
            create_ms: start.elapsed().as_secs_f64() * 1e3,
        })
    }

    /// The pipeline of a lifted model with another model's numbers: `model` must have the same shape (the
    /// same lifted WGSL). Only a small buffer is made; no shader is compiled.
    pub fn with_constants(
        &self,
        p: &ModelPipeline,
        model: &ModelWgsl,
    ) -> Result<ModelPipeline, RenderError> {
        if !p.lifted() || !p.same_shader(model) {
            return Err(RenderError::Settings(
                "new numbers need a lifted pipeline of the same shape".into(),
            ));
        }
        Ok(ModelPipeline {
            constants: Some(self.constants_buffer(&model.constants)),
            create_ms: 0.0,
            ..p.clone()
        })
    }

    fn constants_buffer(&self, constants: &[f32]) -> wgpu::Buffer {
        let mut block = vec![0.0f32; codegen::wgsl::MAX_CONSTANTS];
        let n = constants.len().min(block.len());
        block[..n].copy_from_slice(&constants[..n]);
        wgpu::util::DeviceExt::create_buffer_init(
            &self.device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("hypercast constants"),
                contents: bytemuck::cast_slice(&block),
                usage: wgpu::BufferUsages::UNIFORM,
            },
        )
    }

    /// The model pass of one mode: it writes the surface and statistics targets.
    fn entry_pipeline(
        &self,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        entry: &str,
    ) -> wgpu::RenderPipeline {
        self.full_screen_pipeline(module, layout, entry, &[STATS_FORMAT, STATS_FORMAT])
    }

    /// The shading pass, built once per device (on its first frame).
    fn shade(&self) -> Result<&Shade, RenderError> {
        build_once(&self.shade, &self.building_shade, || {
            let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
            let module = self
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("hypercast shade"),
                    source: wgpu::ShaderSource::Wgsl(SHADE.into()),
                });
            let texture = |binding| wgpu::BindGroupLayoutEntry {
                binding,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Uint,
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            };
            let layout = self
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("hypercast shade"),
                    entries: &[uniform_entry(0), texture(1), texture(2)],
                });
            let pipeline = self.full_screen_pipeline(&module, &layout, "fs_shade", &[COLOR_FORMAT]);
            match pollster::block_on(scope.pop()) {
                Some(e) => Err(RenderError::Gpu(format!("the shading pass: {e}"))),
                None => Ok(Shade { pipeline, layout }),
            }
        })
    }

    /// Records the shading pass: `inputs` (surface, statistics) in, `colour` out.
    fn shade_pass(
        &self,
        enc: &mut wgpu::CommandEncoder,
        shade: &Shade,
        uniform: &wgpu::Buffer,
        inputs: [&wgpu::TextureView; 2],
        colour: &wgpu::TextureView,
    ) {
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercast shade"),
            layout: &shade.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(inputs[0]),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::TextureView(inputs[1]),
                },
            ],
        });
        full_screen_pass(
            enc,
            "hypercast shade",
            &[attach(colour)],
            &shade.pipeline,
            &bind,
        );
    }

    fn full_screen_pipeline(
        &self,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        entry: &str,
        formats: &[wgpu::TextureFormat],
    ) -> wgpu::RenderPipeline {
        let target = |format: wgpu::TextureFormat| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        };
        let pl = self
            .device
            .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("hypercast"),
                bind_group_layouts: &[Some(layout)],
                immediate_size: 0,
            });
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(entry),
                layout: Some(&pl),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &formats.iter().map(|f| target(*f)).collect::<Vec<_>>(),
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    /// The pipeline of one mode, built on first use (in the IDE, on its render thread).
    fn mode_pipeline<'p>(
        &self,
        p: &'p ModelPipeline,
        mode: Mode,
    ) -> Result<&'p wgpu::RenderPipeline, RenderError> {
        let (cell, layout, entry) = match mode {
            Mode::General => return Ok(&p.general),
            Mode::Exact => (&p.exact, &p.exact_layout, "fs_exact"),
            Mode::Procedural => (&p.procedural, &p.procedural_layout, "fs_procedural"),
        };
        build_once(cell, &p.building, || {
            let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
            let made = self.entry_pipeline(&p.module, layout, entry);
            match pollster::block_on(scope.pop()) {
                Some(e) => Err(RenderError::Gpu(e.to_string())),
                None => Ok(made),
            }
        })
    }

    /// Renders `frames` frames (at least one) in general mode and reads the last one back.
    pub fn render(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        frames: u32,
    ) -> Result<Frame, RenderError> {
        self.draw(p, s, frames, Extra::None)
    }

    /// Renders with the procedural exact solution: `words` is the model packed by
    /// [`crate::roots::Solver::pack`]; each pixel solves the leaves on the GPU.
    pub fn render_procedural(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        words: &[[f32; 4]],
        frames: u32,
    ) -> Result<Frame, RenderError> {
        if words.len() > crate::roots::solve::PROCEDURAL_WORDS {
            return Err(RenderError::Settings(
                "the model is too large for the procedural solver".into(),
            ));
        }
        self.draw(p, s, frames, Extra::Procedural(words))
    }

    /// Renders in exact-root mode: `t` holds each pixel's first hit from the CPU (row by row from the top;
    /// see [`crate::roots::encode`]), and the GPU computes normals and shading as in general mode.
    pub fn render_exact(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        t: &[f32],
        frames: u32,
    ) -> Result<Frame, RenderError> {
        if t.len() != (s.width * s.height) as usize {
            return Err(RenderError::Settings(format!(
                "{} depths for a {}x{} image",
                t.len(),
                s.width,
                s.height
            )));
        }
        self.draw(p, s, frames, Extra::Exact(t))
    }

    fn draw(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        frames: u32,
        extra: Extra,
    ) -> Result<Frame, RenderError> {
        let max = self.device.limits().max_texture_dimension_2d.min(MAX_SIZE);
        if s.width == 0 || s.height == 0 || s.width > max || s.height > max {
            return Err(RenderError::Settings(format!(
                "the image size {}x{} is out of range: each side must be 1 to {max}",
                s.width, s.height
            )));
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let uniform = self.params_buffer(s);
        let size = wgpu::Extent3d {
            width: s.width,
            height: s.height,
            depth_or_array_layers: 1,
        };
        // A lifted model's numbers go with every mode's own bindings.
        let bind_group = |layout: &wgpu::BindGroupLayout, entries: &[wgpu::BindGroupEntry]| {
            let mut entries = entries.to_vec();
            if let Some(c) = &p.constants {
                entries.push(wgpu::BindGroupEntry {
                    binding: 4,
                    resource: c.as_entire_binding(),
                });
            }
            self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("hypercast"),
                layout,
                entries: &entries,
            })
        };
        let (pipeline, bind) = match extra {
            Extra::Procedural(words) => {
                let mut block = vec![[0.0f32; 4]; crate::roots::solve::PROCEDURAL_WORDS];
                block[..words.len()].copy_from_slice(words);
                let data = wgpu::util::DeviceExt::create_buffer_init(
                    &self.device,
                    &wgpu::util::BufferInitDescriptor {
                        label: Some("hypercast procedural"),
                        contents: bytemuck::cast_slice(&block),
                        usage: wgpu::BufferUsages::UNIFORM,
                    },
                );
                (
                    self.mode_pipeline(p, Mode::Procedural)?,
                    bind_group(
                        &p.procedural_layout,
                        &[
                            wgpu::BindGroupEntry {
                                binding: 0,
                                resource: uniform.as_entire_binding(),
                            },
                            wgpu::BindGroupEntry {
                                binding: 2,
                                resource: data.as_entire_binding(),
                            },
                        ],
                    ),
                )
            }
            Extra::None => (
                &p.general,
                bind_group(
                    &p.layout,
                    &[wgpu::BindGroupEntry {
                        binding: 0,
                        resource: uniform.as_entire_binding(),
                    }],
                ),
            ),
            Extra::Exact(t) => {
                let tex = wgpu::util::DeviceExt::create_texture_with_data(
                    &self.device,
                    &self.queue,
                    &wgpu::TextureDescriptor {
                        label: Some("hypercast exact t"),
                        size,
                        mip_level_count: 1,
                        sample_count: 1,
                        dimension: wgpu::TextureDimension::D2,
                        format: wgpu::TextureFormat::R32Float,
                        usage: wgpu::TextureUsages::TEXTURE_BINDING,
                        view_formats: &[],
                    },
                    wgpu::util::TextureDataOrder::LayerMajor,
                    bytemuck::cast_slice(t),
                );
                let view = tex.create_view(&Default::default());
                (
                    self.mode_pipeline(p, Mode::Exact)?,
                    bind_group(
                        &p.exact_layout,
                        &[
                            wgpu::BindGroupEntry {
                                binding: 0,
                                resource: uniform.as_entire_binding(),
                            },
                            wgpu::BindGroupEntry {
                                binding: 1,
                                resource: wgpu::BindingResource::TextureView(&view),
                            },
                        ],
                    ),
                )
            }
        };
        let shade = self.shade()?;
        let texture = |format, label, usage| self.target(size, format, label, usage);
        let read_back = wgpu::TextureUsages::COPY_SRC;
        let shaded = wgpu::TextureUsages::TEXTURE_BINDING;
        let surface = texture(STATS_FORMAT, "surface", shaded);
        // Read back: the colour and the statistics.
        let targets = [
            (texture(COLOR_FORMAT, "colour", read_back), 4u32),
            (texture(STATS_FORMAT, "stats", read_back | shaded), 16),
        ];
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let (surface_view, colour_view, stats_view) =
            (view(&surface), view(&targets[0].0), view(&targets[1].0));
        let mut frame_ms = Vec::new();
        for _ in 0..frames.max(1) {
            let start = Instant::now();
            let mut enc = self.device.create_command_encoder(&Default::default());
            full_screen_pass(
                &mut enc,
                "hypercast raycast",
                &[attach(&surface_view), attach(&stats_view)],
                pipeline,
                &bind,
            );
            self.shade_pass(
                &mut enc,
                shade,
                &uniform,
                [&surface_view, &stats_view],
                &colour_view,
            );
            self.queue.submit([enc.finish()]);
            wait(&self.device)?;
            frame_ms.push(start.elapsed().as_secs_f64() * 1e3);
        }
        let mut read = self.read_back(&targets, s.width, s.height)?.into_iter();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        let (rgba, stats) = (
            read.next().unwrap_or_default(),
            read.next().unwrap_or_default(),
        );
        // Byte vectors need not be 4-aligned, so decode rather than cast.
        let words = |b: Vec<u8>| -> Vec<u32> {
            b.chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect()
        };
        let stats = words(stats);
        let depth: Vec<f32> = stats
            .chunks_exact(4)
            .map(|p| f32::from_bits(p[2]))
            .map(|d| if d < 0.0 { f32::INFINITY } else { d })
            .collect();
        Ok(Frame {
            width: s.width,
            height: s.height,
            rgba,
            depth,
            evals: stats.iter().step_by(4).copied().collect(),
            flags: stats.iter().skip(1).step_by(4).copied().collect(),
            frame_ms,
            reshaded_ms: None,
            traced: Some(Arc::new(Traced {
                surface,
                stats: targets[1].0.clone(),
                settings: s.clone(),
            })),
        })
    }

    /// Shades a frame again with other lights, material or background, without tracing it again: the
    /// shading pass alone, over the surface and statistics that `frame`'s render left on the GPU. Every
    /// other setting must be the one the frame was traced with ([`Settings::same_geometry`]).
    pub fn reshade(&self, frame: Frame, s: &Settings) -> Result<Frame, RenderError> {
        let traced = frame
            .traced
            .as_ref()
            .filter(|_| frame.can_reshade(s))
            .ok_or_else(|| {
                RenderError::Settings("the frame was traced with other settings".into())
            })?;
        let shade = self.shade()?;
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let uniform = self.params_buffer(s);
        let colour = self.target(
            traced.surface.size(),
            COLOR_FORMAT,
            "colour",
            wgpu::TextureUsages::COPY_SRC,
        );
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let start = Instant::now();
        let mut enc = self.device.create_command_encoder(&Default::default());
        self.shade_pass(
            &mut enc,
            shade,
            &uniform,
            [&view(&traced.surface), &view(&traced.stats)],
            &view(&colour),
        );
        self.queue.submit([enc.finish()]);
        wait(&self.device)?;
        let reshaded_ms = Some(start.elapsed().as_secs_f64() * 1e3);
        let rgba = self
            .read_back(&[(colour, 4)], s.width, s.height)?
            .pop()
            .unwrap_or_default();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        Ok(Frame {
            rgba,
            reshaded_ms,
            ..frame
        })
    }

    /// The uniform block of a frame's settings.
    fn params_buffer(&self, s: &Settings) -> wgpu::Buffer {
        wgpu::util::DeviceExt::create_buffer_init(
            &self.device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("hypercast params"),
                contents: bytemuck::bytes_of(&params(s)),
                usage: wgpu::BufferUsages::UNIFORM,
            },
        )
    }

    /// A render target, with whatever else it is used for.
    fn target(
        &self,
        size: wgpu::Extent3d,
        format: wgpu::TextureFormat,
        label: &str,
        usage: wgpu::TextureUsages,
    ) -> wgpu::Texture {
        self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | usage,
            view_formats: &[],
        })
    }

    /// Copies textures (each with its bytes per pixel) back to the CPU, row by row from the top.
    fn read_back(
        &self,
        textures: &[(wgpu::Texture, u32)],
        width: u32,
        height: u32,
    ) -> Result<Vec<Vec<u8>>, RenderError> {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        // Rows are padded to 256 bytes for the copy.
        let mut enc = self.device.create_command_encoder(&Default::default());
        let mut buffers = Vec::new();
        for (t, bpp) in textures {
            let row = (width * bpp).div_ceil(256) * 256;
            let buf = self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("hypercast readback"),
                size: u64::from(row) * u64::from(height),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            enc.copy_texture_to_buffer(
                t.as_image_copy(),
                wgpu::TexelCopyBufferInfo {
                    buffer: &buf,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(row),
                        rows_per_image: None,
                    },
                },
                size,
            );
            buffers.push((buf, row, *bpp));
        }
        self.queue.submit([enc.finish()]);
        for (b, _, _) in &buffers {
            b.slice(..).map_async(wgpu::MapMode::Read, |_| {});
        }
        wait(&self.device)?;
        let read = |i: usize| -> Result<Vec<u8>, RenderError> {
            let (b, row, bpp) = &buffers[i];
            let data = b
                .slice(..)
                .get_mapped_range()
                .map_err(|e| RenderError::Gpu(format!("reading the image back failed: {e}")))?;
            let mut out = Vec::with_capacity((width * height * bpp) as usize);
            for y in 0..height as usize {
                let start = y * *row as usize;
                out.extend_from_slice(&data[start..start + (width * bpp) as usize]);
            }
            Ok(out)
        };
        (0..buffers.len()).map(read).collect()
    }
}
