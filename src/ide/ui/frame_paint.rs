//! A pane's frame drawn by wgpu in an egui_wgpu paint callback, opaque, rather than as an egui image.
//!
//! egui draws every mesh through one blended pipeline. On a software adapter every pixel of every layer
//! costs paint time in every frame, and the panes' images were the largest layer: 40 to 50 ms of
//! lavapipe's time a frame at 1280×760 (measured by leaving them out), which a keystroke waited behind.
//! This pipeline writes the frame without blending, and uploads it once per frame that arrives, not per
//! paint. The image is the same: the texture holds the frame's bytes as egui's did, sampled linearly,
//! and is viewed as sRGB only where the window's target is.

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use std::collections::HashMap;
use std::sync::Arc;

/// The pipeline and the panes' textures, kept among egui_wgpu's callback resources.
struct Painter {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    /// How the frames' textures are viewed: in the target's encoding, so that its bytes come out as the
    /// frame's.
    view_format: wgpu::TextureFormat,
    /// Each pane's uploaded frame, by the request id that drew it.
    panes: HashMap<usize, (u64, wgpu::BindGroup)>,
}

/// Makes the pipeline for the window's target. Called once, when the window's wgpu state is known.
pub fn install(rs: &egui_wgpu::RenderState) {
    let device = &rs.device;
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("hypercast pane"),
        source: wgpu::ShaderSource::Wgsl(include_str!("../../../shaders/pane.wgsl").into()),
    });
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("hypercast pane"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("hypercast pane"),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("hypercast pane"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: rs.target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    });
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("hypercast pane"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    });
    let view_format = if rs.target_format.is_srgb() {
        wgpu::TextureFormat::Rgba8UnormSrgb
    } else {
        wgpu::TextureFormat::Rgba8Unorm
    };
    rs.renderer.write().callback_resources.insert(Painter {
        pipeline,
        layout,
        sampler,
        view_format,
        panes: HashMap::new(),
    });
}

/// One pane's frame to draw this paint: its request id says whether the texture is up to date.
pub struct PaneFrame {
    pub pane: usize,
    pub id: u64,
    pub size: [u32; 2],
    pub rgba: Arc<[u8]>,
}

impl std::fmt::Debug for PaneFrame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PaneFrame")
            .field("pane", &self.pane)
            .field("id", &self.id)
            .field("size", &self.size)
            .finish_non_exhaustive()
    }
}

impl PaneFrame {
    /// The callback that draws it over `rect`.
    pub fn shape(self, rect: egui::Rect) -> egui::Shape {
        egui::Shape::Callback(egui_wgpu::Callback::new_paint_callback(rect, self))
    }
}

impl egui_wgpu::CallbackTrait for PaneFrame {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(p) = resources.get_mut::<Painter>() else {
            return Vec::new();
        };
        if p.panes.get(&self.pane).map(|(id, _)| *id) == Some(self.id) {
            return Vec::new();
        }
        let texture = wgpu::util::DeviceExt::create_texture_with_data(
            device,
            queue,
            &wgpu::TextureDescriptor {
                label: Some("hypercast pane frame"),
                size: wgpu::Extent3d {
                    width: self.size[0],
                    height: self.size[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[p.view_format],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &self.rgba,
        );
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(p.view_format),
            ..Default::default()
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercast pane frame"),
            layout: &p.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&p.sampler),
                },
            ],
        });
        p.panes.insert(self.pane, (self.id, bind));
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(p) = resources.get::<Painter>() else {
            return;
        };
        if let Some((_, bind)) = p.panes.get(&self.pane) {
            pass.set_pipeline(&p.pipeline);
            pass.set_bind_group(0, bind, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}
