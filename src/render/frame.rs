//! A frame: its targets, each declared once, drawing one mode's pass and the shading pass into them,
//! and reading them back.

use super::device::{wait, Gpu, RenderError};
use super::modes::{
    Binding, Input, ModeData, ModeSpec, ATTRIBUTES_ENTRY, ATTR_STATS, BOXES, CONSTANTS, PARAMS,
    TABLES, TILES, TILES_ENTRY,
};
use super::pipelines::{ModelPipeline, Shade};
use super::uniforms::ShadeKey;
use super::MAX_SIZE;
use crate::scene::{Mode, Settings};
use std::sync::Arc;
use std::time::Instant;

/// What one render produced, row by row from the top.
#[derive(Clone, Debug)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
    /// Distance to the first hit along the unit direction; +inf for a miss.
    pub depth: Vec<f32>,
    /// F evaluations per pixel (an interval evaluation counts as one).
    pub evals: Vec<u32>,
    /// Of those, interval evaluations (robust mode's).
    pub interval_evals: Vec<u32>,
    /// Per pixel: bit 0 hit, bit 1 a non-finite F was seen, bit 2 a loop hit its cap, bit 3 robust
    /// mode's walk ran out of segments.
    pub flags: Vec<u32>,
    /// Wall time of each frame, submission to completion (of a frame shaded again: those of its trace).
    pub frame_ms: Vec<f64>,
    /// Each frame's GPU time from timestamp queries, first pass's start to the last one's end;
    /// empty where the adapter has no timestamps (or the frame was drawn in bands).
    pub gpu_ms: Vec<f64>,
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
    /// The attribute pass's colours, for a model that has them.
    attributes: Option<wgpu::Texture>,
    settings: Settings,
}

/// The median of timings (the upper one of an even count), NaN for none: how frames, and exact mode's
/// CPU roots beside them, are reported.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

impl Frame {
    /// Whether [`Gpu::reshade`] can give this frame the look of `s`.
    /// The settings the frame was traced with (a frame read back from a trace keeps them).
    pub fn traced_with(&self) -> Option<&Settings> {
        self.traced.as_ref().map(|t| &t.settings)
    }

    pub fn can_reshade(&self, s: &Settings) -> bool {
        self.traced
            .as_ref()
            .is_some_and(|t| t.settings.same_geometry(s))
    }

    pub fn count(&self, bit: u32) -> usize {
        self.flags.iter().filter(|f| *f & bit != 0).count()
    }

    pub fn median_frame_ms(&self) -> f64 {
        median(self.frame_ms.clone())
    }

    pub fn mean_evals(&self) -> f64 {
        mean(&self.evals)
    }

    pub fn mean_interval_evals(&self) -> f64 {
        mean(&self.interval_evals)
    }

    /// The mean F evaluations of the pixels that hit (0 when none does).
    pub fn mean_hit_evals(&self) -> f64 {
        let hits: Vec<u32> = (self.evals.iter().zip(&self.flags))
            .filter(|(_, f)| *f & HIT != 0)
            .map(|(e, _)| *e)
            .collect();
        mean(&hits)
    }
}

fn mean(v: &[u32]) -> f64 {
    v.iter().map(|&e| f64::from(e)).sum::<f64>() / v.len().max(1) as f64
}

pub const HIT: u32 = 1;
pub const NON_FINITE: u32 = 2;
pub const LOOP_CAP: u32 = 4;
/// Robust mode's walk ran out of segments ([`super::uniforms::ROBUST_STEPS`]).
pub const ROBUST_CAP: u32 = 8;

/// A render target: its format and its bytes per pixel when read back.
#[derive(Clone, Copy, Debug)]
pub struct Target {
    pub label: &'static str,
    pub format: wgpu::TextureFormat,
    pub bytes_per_pixel: u32,
}

/// The model pass's first output (location 0): the normal's bits and the hit.
pub(super) const SURFACE: Target = Target {
    label: "surface",
    format: wgpu::TextureFormat::Rgba32Uint,
    bytes_per_pixel: 16,
};
/// The model pass's second output (location 1): evaluations, flags, depth; read back.
pub(super) const STATS: Target = Target {
    label: "stats",
    format: wgpu::TextureFormat::Rgba32Uint,
    bytes_per_pixel: 16,
};
/// The shading pass's output; read back.
pub(super) const COLOUR: Target = Target {
    label: "colour",
    format: wgpu::TextureFormat::Rgba8Unorm,
    bytes_per_pixel: 4,
};
/// The tile pass's output, one texel per tile of `TILE`² pixels: the bits of the depth where its rays
/// may first meet the surface, and the interval evaluations it took (`shaders/tiles.wgsl`).
pub(super) const TILE_STARTS: Target = Target {
    label: "tile starts",
    format: wgpu::TextureFormat::Rgba32Uint,
    bytes_per_pixel: 16,
};
/// The side of a tile in pixels (`RC_TILE` in tiles.wgsl).
pub const TILE: u32 = 4;

/// The attribute pass's output: `s[1..3]` at the hit, alpha 1 where there is one
/// (`shaders/attributes.wgsl`); for a model without attributes, one transparent texel.
pub(super) const ATTRIBUTES: Target = Target {
    label: "attributes",
    format: wgpu::TextureFormat::Rgba8Unorm,
    bytes_per_pixel: 4,
};

/// What the shading pass reads, and where (`shaders/shade.wgsl`).
pub const SHADE_INPUTS: [(Target, Binding); 3] = [
    (
        SURFACE,
        Binding {
            name: "surface_t",
            index: 1,
        },
    ),
    (
        STATS,
        Binding {
            name: "stats_t",
            index: 2,
        },
    ),
    (
        ATTRIBUTES,
        Binding {
            name: "attributes_t",
            index: 3,
        },
    ),
];

/// A mode's own input, made for one frame.
enum Owned {
    /// Exact mode's depths: written again before every timed frame, as a frame of a moving camera
    /// uploads its own, so that the upload is in the frame's time.
    Depths(wgpu::Texture, wgpu::TextureView),
    Buffer(wgpu::Buffer),
}

/// A colour attachment cleared at the start of its pass.
fn attach(view: &wgpu::TextureView) -> Option<wgpu::RenderPassColorAttachment<'_>> {
    attach_with(view, wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT))
}

fn attach_with(
    view: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
) -> Option<wgpu::RenderPassColorAttachment<'_>> {
    Some(wgpu::RenderPassColorAttachment {
        view,
        depth_slice: None,
        resolve_target: None,
        ops: wgpu::Operations {
            load,
            store: wgpu::StoreOp::Store,
        },
    })
}

/// Records one pass of the full-screen triangle, drawing only the rows `rows` (width, first row,
/// count) when given, and writing timestamps at its start or end where `timestamps` says.
fn full_screen_pass(
    enc: &mut wgpu::CommandEncoder,
    label: &str,
    attachments: &[Option<wgpu::RenderPassColorAttachment>],
    pipeline: &wgpu::RenderPipeline,
    bind: &wgpu::BindGroup,
    rows: Option<(u32, u32, u32)>,
    timestamps: Option<wgpu::RenderPassTimestampWrites>,
) {
    let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: attachments,
        depth_stencil_attachment: None,
        timestamp_writes: timestamps,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, bind, &[]);
    if let Some((width, y, h)) = rows {
        pass.set_scissor_rect(0, y, width, h);
    }
    pass.draw(0..3, 0..1);
}

impl Gpu {
    /// Renders `frames` frames (at least one) in general mode and reads the last one back.
    pub fn render(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        frames: u32,
    ) -> Result<Frame, RenderError> {
        self.render_mode(p, s, Mode::General, ModeData::None, frames)
    }

    /// Renders `frames` frames (at least one) in `mode`, with the data its [`Input`] needs, and reads the
    /// last one back.
    pub fn render_mode(
        &self,
        p: &ModelPipeline,
        s: &Settings,
        mode: Mode,
        data: ModeData,
        frames: u32,
    ) -> Result<Frame, RenderError> {
        let max = self.device.limits().max_texture_dimension_2d.min(MAX_SIZE);
        if s.width == 0 || s.height == 0 || s.width > max || s.height > max {
            return Err(RenderError::Settings(format!(
                "the image size {}x{} is out of range: each side must be 1 to {max}",
                s.width, s.height
            )));
        }
        let spec = ModeSpec::of(mode);
        let size = wgpu::Extent3d {
            width: s.width,
            height: s.height,
            depth_or_array_layers: 1,
        };
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let uniform = self.params_buffer(s);
        let input = self.mode_input(spec, data, size)?;
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: PARAMS.index,
            resource: uniform.as_entire_binding(),
        }];
        // A lifted model's numbers go with every mode's own bindings.
        if let Some(c) = &p.constants {
            entries.push(wgpu::BindGroupEntry {
                binding: CONSTANTS.index,
                resource: c.as_entire_binding(),
            });
        }
        if let Some(t) = &p.tables {
            entries.push(wgpu::BindGroupEntry {
                binding: TABLES.index,
                resource: t.as_entire_binding(),
            });
        }
        let boxes = self.boxes_buffer(p, s);
        if let Some(b) = &boxes {
            entries.push(wgpu::BindGroupEntry {
                binding: BOXES.index,
                resource: b.as_entire_binding(),
            });
        }
        // The tile pass, with what every pass binds, and the starts it leaves; where it is off, one
        // texel that starts every ray at the box.
        let (tiles_view, tile_pass) = match (spec.tiled, s.prune) {
            (true, true) => {
                let (pipeline, layout) = self.tiles_pipeline(p)?;
                let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(TILES_ENTRY),
                    layout,
                    entries: &entries,
                });
                let starts = self.target(
                    wgpu::Extent3d {
                        width: s.width.div_ceil(TILE),
                        height: s.height.div_ceil(TILE),
                        depth_or_array_layers: 1,
                    },
                    TILE_STARTS,
                    wgpu::TextureUsages::TEXTURE_BINDING,
                );
                (
                    Some(starts.create_view(&Default::default())),
                    Some((pipeline, bind)),
                )
            }
            (true, false) => (Some(self.no_tiles().clone()), None),
            (false, _) => (None, None),
        };
        if let Some(v) = &tiles_view {
            entries.push(wgpu::BindGroupEntry {
                binding: TILES.index,
                resource: wgpu::BindingResource::TextureView(v),
            });
        }
        if let Some((b, owned)) = &input {
            entries.push(wgpu::BindGroupEntry {
                binding: b.index,
                resource: match owned {
                    Owned::Depths(_, v) => wgpu::BindingResource::TextureView(v),
                    Owned::Buffer(buf) => buf.as_entire_binding(),
                },
            });
        }
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(spec.entry),
            layout: &p.layouts[mode as usize],
            entries: &entries,
        });
        let key = ShadeKey::of(s, p.attributes);
        let (pipeline, self_shaded) = self.frame_pipeline(p, mode, key)?;
        // A model pass that shades its own pixels leaves no work for the shading pass.
        let shade = if self_shaded {
            None
        } else {
            Some(self.shade(key)?)
        };
        let attr_pass = if p.attributes {
            Some(self.attributes_pipeline(p)?)
        } else {
            None
        };
        let texture = |t: Target, usage| self.target(size, t, usage);
        let read_back = wgpu::TextureUsages::COPY_SRC;
        let shaded = wgpu::TextureUsages::TEXTURE_BINDING;
        // Read back only on request ([`Gpu::normals`]); the shading pass reads them, here or in a
        // reshade.
        let surface = texture(SURFACE, read_back | shaded);
        let stats = texture(STATS, read_back | shaded);
        let colour = texture(COLOUR, read_back);
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let (surface_view, colour_view, stats_view) = (view(&surface), view(&colour), view(&stats));
        // The attribute pass binds what the model's pass does but its mode's own input and the tile
        // starts, and reads the statistics.
        let attributes = attr_pass.map(|(pipeline, layout)| {
            let mut e: Vec<wgpu::BindGroupEntry> = entries
                .iter()
                .filter(|e| {
                    [PARAMS, CONSTANTS, TABLES, BOXES]
                        .iter()
                        .any(|b| b.index == e.binding)
                })
                .cloned()
                .collect();
            e.push(wgpu::BindGroupEntry {
                binding: ATTR_STATS.index,
                resource: wgpu::BindingResource::TextureView(&stats_view),
            });
            let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(ATTRIBUTES_ENTRY),
                layout,
                entries: &e,
            });
            let target = texture(ATTRIBUTES, read_back | shaded);
            (pipeline, bind, target)
        });
        let attr_view = match &attributes {
            Some((_, _, t)) => view(t),
            None => self.no_attributes().clone(),
        };
        let mut frame_ms = Vec::new();
        // A frame drawn in one submission is timed on the GPU too where the adapter can.
        let clock = (self.piece.is_none()).then(|| self.clock()).flatten();
        let mut gpu_ms = Vec::new();
        for _ in 0..frames.max(1) {
            let start = Instant::now();
            if let (Some((_, Owned::Depths(tex, _))), ModeData::PixelDepths(t)) = (&input, data) {
                self.queue.write_texture(
                    tex.as_image_copy(),
                    bytemuck::cast_slice(t),
                    wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(4 * s.width),
                        rows_per_image: Some(s.height),
                    },
                    size,
                );
            }
            let mut enc = self.device.create_command_encoder(&Default::default());
            // The model pass's timestamps: the frame's first unless the tile pass went before it, and
            // its last where it shades its own pixels.
            let mut begins = true;
            if let (Some((pipeline, bind)), Some(view)) = (&tile_pass, &tiles_view) {
                full_screen_pass(
                    &mut enc,
                    "hypercast tiles",
                    &[attach(view)],
                    pipeline,
                    bind,
                    None,
                    clock.as_ref().map(|c| c.writes(true, false)),
                );
                begins = false;
            }
            let first = clock
                .as_ref()
                .filter(|_| begins || self_shaded)
                .map(|c| c.writes(begins, self_shaded));
            let mut targets = vec![&surface_view, &stats_view];
            if self_shaded {
                targets.push(&colour_view);
            }
            match self.piece {
                None => full_screen_pass(
                    &mut enc,
                    "hypercast raycast",
                    &targets.iter().map(|v| attach(v)).collect::<Vec<_>>(),
                    pipeline,
                    &bind,
                    None,
                    first,
                ),
                Some(piece) => enc = self.bands(enc, piece, s, pipeline, &bind, &targets)?,
            }
            if let Some((pipeline, bind, _)) = &attributes {
                full_screen_pass(
                    &mut enc,
                    "hypercast attributes",
                    &[attach(&attr_view)],
                    pipeline,
                    bind,
                    None,
                    None,
                );
            }
            if let Some(shade) = &shade {
                self.shade_pass(
                    &mut enc,
                    shade,
                    &uniform,
                    [&surface_view, &stats_view, &attr_view],
                    &colour_view,
                    clock.as_ref().map(|c| c.writes(false, true)),
                );
            }
            if let Some(c) = &clock {
                c.resolve(&mut enc);
            }
            self.queue.submit([enc.finish()]);
            wait(&self.device)?;
            frame_ms.push(start.elapsed().as_secs_f64() * 1e3);
            if let Some(c) = &clock {
                gpu_ms.push(c.read(self)?);
            }
        }
        let mut read = self
            .read_back(
                &[(colour, COLOUR), (stats.clone(), STATS)],
                s.width,
                s.height,
            )?
            .into_iter();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        let (rgba, stats_bytes) = (
            read.next().unwrap_or_default(),
            read.next().unwrap_or_default(),
        );
        // Byte vectors need not be 4-aligned, so decode rather than cast.
        let words: Vec<u32> = stats_bytes
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        let depth: Vec<f32> = words
            .chunks_exact(4)
            .map(|p| f32::from_bits(p[2]))
            .map(|d| if d < 0.0 { f32::INFINITY } else { d })
            .collect();
        Ok(Frame {
            width: s.width,
            height: s.height,
            rgba,
            depth,
            evals: words.iter().step_by(4).copied().collect(),
            flags: words.iter().skip(1).step_by(4).copied().collect(),
            interval_evals: words.iter().skip(3).step_by(4).copied().collect(),
            frame_ms,
            gpu_ms,
            reshaded_ms: None,
            traced: Some(Arc::new(Traced {
                surface,
                stats,
                attributes: attributes.map(|(_, _, t)| t),
                settings: s.clone(),
            })),
        })
    }

    /// The model pass in bands of rows, each submitted alone and waited for, sized from the last
    /// band's time to take about `piece` ([`Gpu::in_pieces`]); returns an encoder for what follows.
    /// The first band clears the targets, the others keep what the bands before them drew.
    fn bands(
        &self,
        mut enc: wgpu::CommandEncoder,
        piece: std::time::Duration,
        s: &Settings,
        pipeline: &wgpu::RenderPipeline,
        bind: &wgpu::BindGroup,
        targets: &[&wgpu::TextureView],
    ) -> Result<wgpu::CommandEncoder, RenderError> {
        // A band is never thinner than a software rasterizer's bins are tall.
        const MIN_ROWS: u32 = 16;
        let (mut y, mut rows) = (0, MIN_ROWS.min(s.height));
        while y < s.height {
            let load = if y == 0 {
                wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
            } else {
                wgpu::LoadOp::Load
            };
            let band = Instant::now();
            full_screen_pass(
                &mut enc,
                "hypercast raycast band",
                &targets
                    .iter()
                    .map(|v| attach_with(v, load))
                    .collect::<Vec<_>>(),
                pipeline,
                bind,
                Some((s.width, y, rows)),
                None,
            );
            let index = self.queue.submit([enc.finish()]);
            super::device::wait_for(&self.device, Some(index))?;
            y += rows;
            let per_row = band.elapsed().as_secs_f64() / f64::from(rows);
            let want = (piece.as_secs_f64() / per_row.max(1e-9)).clamp(1.0, f64::from(s.height));
            // At most twice as many rows as the last band: its rows may have been the cheap ones.
            rows = (want as u32)
                .clamp(MIN_ROWS, (2 * rows).max(MIN_ROWS))
                .min(s.height - y);
            enc = self.device.create_command_encoder(&Default::default());
        }
        Ok(enc)
    }

    /// The tile starts of a frame without the tile pass: one texel of zero, every ray from the box on,
    /// made once per device.
    fn no_tiles(&self) -> &wgpu::TextureView {
        self.no_tiles
            .get_or_init(|| self.one_texel("no tiles", TILE_STARTS))
    }

    /// The attributes of a frame whose model has none: one transparent texel, made once per device.
    fn no_attributes(&self) -> &wgpu::TextureView {
        self.no_attributes
            .get_or_init(|| self.one_texel("no attributes", ATTRIBUTES))
    }

    /// A 1×1 texture of target `t`'s format, all zero bytes, for a pass's input that a frame lacks.
    fn one_texel(&self, label: &str, t: Target) -> wgpu::TextureView {
        wgpu::util::DeviceExt::create_texture_with_data(
            &self.device,
            &self.queue,
            &wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: 1,
                    height: 1,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: t.format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &vec![0; t.bytes_per_pixel as usize],
        )
        .create_view(&Default::default())
    }

    /// The mode's own input for one frame, from `data`; an error when `data` is not what the mode reads.
    fn mode_input(
        &self,
        spec: &ModeSpec,
        data: ModeData,
        size: wgpu::Extent3d,
    ) -> Result<Option<(Binding, Owned)>, RenderError> {
        let mode = spec.mode.name();
        Ok(match (spec.input, data) {
            (None, ModeData::None) => None,
            (Some(Input::PixelDepths(b)), ModeData::PixelDepths(t)) => {
                if t.len() != (size.width * size.height) as usize {
                    return Err(RenderError::Settings(format!(
                        "{} depths for a {}x{} image",
                        t.len(),
                        size.width,
                        size.height
                    )));
                }
                let tex = self.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(b.name),
                    size,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::R32Float,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                let view = tex.create_view(&Default::default());
                Some((b, Owned::Depths(tex, view)))
            }
            (Some(Input::Words(b, max)), ModeData::Words(words)) => {
                if words.len() > max {
                    return Err(RenderError::Settings(format!(
                        "the model is too large for the {mode} solver"
                    )));
                }
                let mut block = vec![[0.0f32; 4]; max];
                block[..words.len()].copy_from_slice(words);
                let buf = wgpu::util::DeviceExt::create_buffer_init(
                    &self.device,
                    &wgpu::util::BufferInitDescriptor {
                        label: Some(b.name),
                        contents: bytemuck::cast_slice(&block),
                        usage: wgpu::BufferUsages::STORAGE,
                    },
                );
                Some((b, Owned::Buffer(buf)))
            }
            (_, data) => {
                return Err(RenderError::Settings(format!(
                    "{mode} mode reads {:?}, not {data:?}",
                    spec.input
                )))
            }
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
        let shade = self.shade(ShadeKey::of(s, traced.attributes.is_some()))?;
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let uniform = self.params_buffer(s);
        let colour = self.target(traced.surface.size(), COLOUR, wgpu::TextureUsages::COPY_SRC);
        let view = |t: &wgpu::Texture| t.create_view(&Default::default());
        let attr_view = match &traced.attributes {
            Some(t) => view(t),
            None => self.no_attributes().clone(),
        };
        let start = Instant::now();
        let mut enc = self.device.create_command_encoder(&Default::default());
        self.shade_pass(
            &mut enc,
            &shade,
            &uniform,
            [&view(&traced.surface), &view(&traced.stats), &attr_view],
            &view(&colour),
            None,
        );
        self.queue.submit([enc.finish()]);
        wait(&self.device)?;
        let reshaded_ms = Some(start.elapsed().as_secs_f64() * 1e3);
        let rgba = self
            .read_back(&[(colour, COLOUR)], s.width, s.height)?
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

    /// The unit normals the model pass found, row by row from the top (zero where a ray missed), for
    /// accuracy measurements; `None` for a frame that kept no trace on the GPU.
    pub fn normals(&self, frame: &Frame) -> Result<Option<Vec<[f32; 3]>>, RenderError> {
        let Some(traced) = &frame.traced else {
            return Ok(None);
        };
        let bytes = self.read_one(&traced.surface, SURFACE, frame)?;
        let word = |c: &[u8]| f32::from_le_bytes([c[0], c[1], c[2], c[3]]);
        Ok(Some(
            bytes
                .chunks_exact(16)
                .map(|p| [word(&p[0..4]), word(&p[4..8]), word(&p[8..12])])
                .collect(),
        ))
    }

    /// The mean curvatures the curvature view's model pass found ([`TextureKind::Curvature`]), row by
    /// row from the top (0 where a ray missed); `None` for a frame that kept no trace, or was traced
    /// without that view.
    ///
    /// [`TextureKind::Curvature`]: crate::texture::TextureKind::Curvature
    pub fn curvatures(&self, frame: &Frame) -> Result<Option<Vec<f32>>, RenderError> {
        let Some(traced) = frame
            .traced
            .as_ref()
            .filter(|t| t.settings.material.texture.kind == crate::texture::TextureKind::Curvature)
        else {
            return Ok(None);
        };
        let bytes = self.read_one(&traced.surface, SURFACE, frame)?;
        Ok(Some(
            bytes
                .chunks_exact(16)
                .map(|p| f32::from_le_bytes([p[12], p[13], p[14], p[15]]))
                .collect(),
        ))
    }

    /// The colours the attribute pass found (`s[1..3]` at each hit, RGBA with alpha 255 at a hit, row
    /// by row from the top); `None` for a model without attributes or a frame that kept no trace.
    pub fn attributes(&self, frame: &Frame) -> Result<Option<Vec<[u8; 4]>>, RenderError> {
        let Some(texture) = frame.traced.as_ref().and_then(|t| t.attributes.as_ref()) else {
            return Ok(None);
        };
        let bytes = self.read_one(texture, ATTRIBUTES, frame)?;
        Ok(Some(
            bytes
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect(),
        ))
    }

    /// One of a frame's kept targets read back, with the GPU's errors captured.
    fn read_one(
        &self,
        texture: &wgpu::Texture,
        t: Target,
        frame: &Frame,
    ) -> Result<Vec<u8>, RenderError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let bytes = self
            .read_back(&[(texture.clone(), t)], frame.width, frame.height)?
            .pop()
            .unwrap_or_default();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        Ok(bytes)
    }

    /// Records the shading pass: `inputs` (surface, statistics, attributes) in, `colour` out.
    fn shade_pass(
        &self,
        enc: &mut wgpu::CommandEncoder,
        shade: &Shade,
        uniform: &wgpu::Buffer,
        inputs: [&wgpu::TextureView; 3],
        colour: &wgpu::TextureView,
        timestamps: Option<wgpu::RenderPassTimestampWrites>,
    ) {
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercast shade"),
            layout: &shade.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: PARAMS.index,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: SHADE_INPUTS[0].1.index,
                    resource: wgpu::BindingResource::TextureView(inputs[0]),
                },
                wgpu::BindGroupEntry {
                    binding: SHADE_INPUTS[1].1.index,
                    resource: wgpu::BindingResource::TextureView(inputs[1]),
                },
                wgpu::BindGroupEntry {
                    binding: SHADE_INPUTS[2].1.index,
                    resource: wgpu::BindingResource::TextureView(inputs[2]),
                },
            ],
        });
        full_screen_pass(
            enc,
            "hypercast shade",
            &[attach(colour)],
            &shade.pipeline,
            &bind,
            None,
            timestamps,
        );
    }

    /// Two timestamps per frame, where the device has them ([`Gpu::open`] asks for the feature).
    fn clock(&self) -> Option<Clock> {
        if !self
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
        {
            return None;
        }
        let buffer = |usage| {
            self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("hypercast timestamps"),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Some(Clock {
            set: self.device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("hypercast frame"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolved: buffer(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC),
            read: buffer(wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ),
            period_ns: f64::from(self.queue.get_timestamp_period()),
        })
    }

    /// A render target, with whatever else it is used for.
    fn target(&self, size: wgpu::Extent3d, t: Target, usage: wgpu::TextureUsages) -> wgpu::Texture {
        self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(t.label),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: t.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | usage,
            view_formats: &[],
        })
    }

    /// Copies textures (each with its target) back to the CPU, row by row from the top.
    fn read_back(
        &self,
        textures: &[(wgpu::Texture, Target)],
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
        for (t, target) in textures {
            let bpp = target.bytes_per_pixel;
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
            buffers.push((buf, row, bpp));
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

/// A frame's timestamp queries: the first pass writes the start, the shading pass the end.
struct Clock {
    set: wgpu::QuerySet,
    resolved: wgpu::Buffer,
    read: wgpu::Buffer,
    period_ns: f64,
}

impl Clock {
    /// The writes of a pass that begins the frame's timing, ends it, or both.
    fn writes(&self, begins: bool, ends: bool) -> wgpu::RenderPassTimestampWrites<'_> {
        wgpu::RenderPassTimestampWrites {
            query_set: &self.set,
            beginning_of_pass_write_index: begins.then_some(0),
            end_of_pass_write_index: ends.then_some(1),
        }
    }

    fn resolve(&self, enc: &mut wgpu::CommandEncoder) {
        enc.resolve_query_set(&self.set, 0..2, &self.resolved, 0);
        enc.copy_buffer_to_buffer(&self.resolved, 0, &self.read, 0, 16);
    }

    /// The frame's GPU time in ms, once its submission is done.
    fn read(&self, gpu: &Gpu) -> Result<f64, RenderError> {
        let slice = self.read.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        wait(&gpu.device)?;
        let ticks = {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Gpu(format!("reading the timestamps failed: {e}")))?;
            let t = |i: usize| u64::from_le_bytes(data[i..i + 8].try_into().unwrap_or_default());
            t(8).saturating_sub(t(0))
        };
        self.read.unmap();
        Ok(ticks as f64 * self.period_ns / 1e6)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hit_mean_counts_only_the_pixels_that_hit() {
        let frame = Frame {
            width: 4,
            height: 1,
            rgba: vec![0; 16],
            depth: vec![1.0, f32::INFINITY, 2.0, f32::INFINITY],
            evals: vec![10, 3, 30, 5],
            interval_evals: vec![0; 4],
            flags: vec![HIT, 0, HIT | NON_FINITE, LOOP_CAP],
            frame_ms: vec![],
            gpu_ms: vec![],
            reshaded_ms: None,
            traced: None,
        };
        assert_eq!(frame.mean_evals(), 12.0);
        assert_eq!(frame.mean_hit_evals(), 20.0);
        let none = Frame {
            flags: vec![0; 4],
            ..frame
        };
        assert_eq!(none.mean_hit_evals(), 0.0);
    }
}
