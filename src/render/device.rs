//! Opening a GPU: the adapter, the device, and the errors every GPU call can return.

use crate::diag::Diagnostic;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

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
    /// The shading pass's module and layout, made on the first frame, and its pipelines by
    /// specialisation, each built on its first use.
    pub(super) shade_module: OnceLock<super::pipelines::ShadeModule>,
    pub(super) building_shade: Mutex<()>,
    pub(super) shades: Mutex<HashMap<super::uniforms::ShadeKey, wgpu::RenderPipeline>>,
    /// The tile starts of frames without the tile pass (one texel of zero), made on the first.
    pub(super) no_tiles: OnceLock<wgpu::TextureView>,
    /// The attributes of frames whose model has none ([`ATTRIBUTES`](super::frame)).
    pub(super) no_attributes: OnceLock<wgpu::TextureView>,
    /// How long one submission of a frame's model pass may take ([`Gpu::in_pieces`]); `None`: the
    /// whole frame at once.
    pub(super) piece: Option<std::time::Duration>,
}

/// The value in `cell`, built at most once however many threads ask for it at the same time: `build` runs
/// under `lock`, and a failed build leaves the cell empty for the next caller.
pub(super) fn build_once<'a, T>(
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

/// Waits for the GPU. On the GL backend a long frame makes a blocking poll time out: keep waiting.
pub(super) fn wait(device: &wgpu::Device) -> Result<(), RenderError> {
    wait_for(device, None)
}

/// Waits for the submission `index` (and those before it), or for every submission.
pub(super) fn wait_for(
    device: &wgpu::Device,
    index: Option<wgpu::SubmissionIndex>,
) -> Result<(), RenderError> {
    for _ in 0..1000 {
        match device.poll(wgpu::PollType::Wait {
            submission_index: index.clone(),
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
        // Not even in debug builds: naga's SPIR-V debug information places each statement by scanning
        // the WGSL from its start, which is quadratic in the length of machine-written models.
        desc.flags.remove(wgpu::InstanceFlags::DEBUG);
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
        let limits = adapter.limits();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("hypercast"),
            // Timestamps where the adapter has them: the benchmark's frame times are then the GPU's.
            required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
            required_limits: wgpu::Limits {
                // A pass reads up to five storage blocks (uniforms::storage_entry); the downlevel
                // default is four.
                max_storage_buffers_per_shader_stage:
                    limits.max_storage_buffers_per_shader_stage.min(8),
                // A pass that shades its own pixels writes three targets, 40 bytes a pixel
                // (`modes::ModeSpec::shaded`); the downlevel default is 32. Where the adapter has
                // less, such frames take the shading pass instead.
                max_color_attachment_bytes_per_sample:
                    limits.max_color_attachment_bytes_per_sample.clamp(32, 64),
                ..wgpu::Limits::downlevel_defaults().using_resolution(limits)
            },
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Gpu::with_device(device, queue, info))
    }

    /// The renderer over an opened device.
    fn with_device(device: wgpu::Device, queue: wgpu::Queue, info: wgpu::AdapterInfo) -> Gpu {
        // The default handler panics; a GPU error must never take the process down.
        device.on_uncaptured_error(Arc::new(|e: wgpu::Error| {
            eprintln!("hypercast: uncaptured GPU error: {e}");
        }));
        Gpu {
            device,
            queue,
            info,
            shade_module: OnceLock::new(),
            building_shade: Mutex::new(()),
            shades: Mutex::new(HashMap::new()),
            no_tiles: OnceLock::new(),
            no_attributes: OnceLock::new(),
            piece: None,
        }
    }

    /// Draws each frame's model pass in bands of rows, one submission each, sized to take about
    /// `piece`. A device that also paints a UI runs the UI's frames between the bands instead of behind
    /// a ray cast of seconds, and on a software adapter the bands also leave room for another device's
    /// work (the IDE's window). The image is the same.
    pub fn in_pieces(mut self, piece: std::time::Duration) -> Gpu {
        self.piece = Some(piece);
        self
    }

    /// `vulkan` or `gl`, as wgpu names its backends.
    pub fn backend(&self) -> String {
        self.info.backend.to_string().to_lowercase()
    }
}
