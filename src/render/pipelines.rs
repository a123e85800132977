//! A model's pipelines, one per render mode ([`super::modes::SPECS`]), and the shading pass's, one per
//! device and texture ([`ShadeKey`]).

use super::device::{build_once, Gpu, RenderError};
use super::frame::{ATTRIBUTES, COLOUR, SHADE_INPUTS, STATS, SURFACE, TILE_STARTS};
use super::modes::{
    Input, ModeSpec, ATTRIBUTES_ENTRY, ATTR_STATS, BOXES, CONSTANTS, PARAMS, SPECS, TABLES, TILES,
    TILES_ENTRY,
};
use super::uniforms::{float_texture_entry, storage_entry, uint_texture_entry, ShadeKey};
use crate::codegen::{self, trace::interval_ends, wgsl::ModelWgsl};
use crate::scene::{Mode, Settings};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

/// The second pass of every frame: colour from the model pass's surface and statistics targets, its
/// pipeline specialised for one [`ShadeKey`].
#[derive(Clone, Debug)]
pub(super) struct Shade {
    pub pipeline: wgpu::RenderPipeline,
    pub layout: wgpu::BindGroupLayout,
}

/// What every specialisation of the shading pass shares, made once per device: its module and layout.
#[derive(Debug)]
pub(super) struct ShadeModule {
    module: wgpu::ShaderModule,
    layout: wgpu::BindGroupLayout,
}

/// The row boxes' buffer, and the bits of the box and `a` values it was made for.
type RowBoxes = (Vec<u64>, wgpu::Buffer);

/// The targets of a mode's pass, at locations 0 and 1 (`FsOut` in shaders/raycast.wgsl).
const MODEL_FORMATS: [wgpu::TextureFormat; 2] = [SURFACE.format, STATS.format];

/// The targets of a model pass that shades its own pixels ([`ModeSpec::shaded`]), at locations 0 to 2
/// (`FsShaded` in shaders/modes/exact.wgsl).
const SHADED_FORMATS: [wgpu::TextureFormat; 3] = [SURFACE.format, STATS.format, COLOUR.format];

/// A model's compiled ray-casting pipelines.
///
/// The eager modes' pipelines (general mode) are built with the module; the others on their first use,
/// because each costs a full shader compile on a software driver and most edits are looked at in one
/// or two modes only.
///
/// A model generated with its numbers lifted ([`codegen::wgsl::generate_lifted`]) reads them from a
/// storage buffer; [`Gpu::with_constants`] gives the same shader another model's numbers, sharing the
/// module and the lazily built pipelines.
#[derive(Clone, Debug)]
pub struct ModelPipeline {
    module: wgpu::ShaderModule,
    /// Per mode, in [`SPECS`] order: its bind group layout.
    pub(super) layouts: Arc<Vec<wgpu::BindGroupLayout>>,
    /// Per mode: its pipeline, once built.
    modes: Arc<Vec<OnceLock<wgpu::RenderPipeline>>>,
    /// Per mode with a [`ModeSpec::shaded`] entry: that pass's pipeline, once built, for the frames
    /// of [`ShadeKey::PLAIN`].
    shaded: Arc<Vec<OnceLock<wgpu::RenderPipeline>>>,
    /// The tile pass's pipeline (`fs_tiles`), once built: for the first frame that prunes, as it costs
    /// a driver compile of the model's interval form.
    tiles: Arc<OnceLock<wgpu::RenderPipeline>>,
    /// Its bind group layout: what every mode binds, and no mode's own input.
    tiles_layout: Arc<wgpu::BindGroupLayout>,
    /// The attribute pass's pipeline (`fs_attributes`), once built, for a model that assigns its
    /// attributes ([`ModelPipeline::attributes`]); and its layout: the tile pass's and the statistics.
    attr: Arc<OnceLock<wgpu::RenderPipeline>>,
    attr_layout: Arc<wgpu::BindGroupLayout>,
    /// Whether the model's object assigns its `s` array, so that its frames colour hits by it.
    pub attributes: bool,
    /// Held while a lazy pipeline is built, so that a second thread waits for it instead of compiling
    /// the same shader again.
    building: Arc<Mutex<()>>,
    /// The lifted numbers ([`CONSTANTS`]), for a model generated with them lifted.
    pub(super) constants: Option<wgpu::Buffer>,
    /// The folded runs' tables ([`TABLES`]), for a model that has any.
    pub(super) tables: Option<wgpu::Buffer>,
    /// Their values, which are not in the WGSL text: a model of the same text with other tables
    /// needs only a new buffer.
    table_values: Vec<f32>,
    /// The program, for a model whose folds rays cull: their rows' boxes depend on the scene's box
    /// and the `a` values, so they are made for a frame's settings, and kept for the next.
    pub(super) cull: Option<Arc<crate::ir::Program>>,
    pub(super) boxes: Arc<Mutex<Option<RowBoxes>>>,
    /// The model's WGSL, to tell whether a new version of the model needs a new pipeline at all.
    model_source: String,
    /// Size of the whole shader text.
    pub wgsl_bytes: usize,
    /// Shader module and eager pipeline creation.
    pub create_ms: f64,
}

impl ModelPipeline {
    /// Whether `model` compiles to this very shader (an edit to comments or layout, or one that sema
    /// lowers to the same program), so that this pipeline can be kept.
    pub fn same_shader(&self, model: &ModelWgsl) -> bool {
        self.model_source == model.source && self.table_values == model.tables
    }

    /// Whether this pipeline reads the model's numbers from a storage buffer.
    pub fn lifted(&self) -> bool {
        self.constants.is_some()
    }
}

impl Gpu {
    /// Creates the model's shader module and its eager modes' pipelines; a shader naga rejects comes
    /// back as a diagnostic at the HyperFun span its error maps to.
    pub fn pipeline(&self, model: &ModelWgsl) -> Result<ModelPipeline, RenderError> {
        let source = format!("{}{}", model.source, super::raycast());
        let lifted = !model.constants.is_empty();
        let tabled = !model.tables.is_empty();
        let culled = model.cull.is_some();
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
        let layouts: Vec<wgpu::BindGroupLayout> = SPECS
            .iter()
            .map(|spec| {
                let of = (spec.entry, spec.input, spec.tiled);
                self.mode_layout(of, lifted, tabled, culled)
            })
            .collect();
        let tiles_layout = self.mode_layout((TILES_ENTRY, None, false), lifted, tabled, culled);
        let attr_layout = self.mode_layout((ATTRIBUTES_ENTRY, None, false), lifted, tabled, culled);
        let modes: Vec<OnceLock<wgpu::RenderPipeline>> =
            SPECS.iter().map(|_| OnceLock::new()).collect();
        for (spec, cell) in SPECS.iter().zip(&modes).filter(|(s, _)| s.eager) {
            let _ = cell.set(self.model_pass(&module, &layouts[spec.mode as usize], spec.entry));
        }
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
            layouts: Arc::new(layouts),
            modes: Arc::new(modes),
            shaded: Arc::new(SPECS.iter().map(|_| OnceLock::new()).collect()),
            tiles: Arc::default(),
            tiles_layout: Arc::new(tiles_layout),
            attr: Arc::default(),
            attr_layout: Arc::new(attr_layout),
            attributes: model.attributes,
            building: Arc::new(Mutex::new(())),
            constants: lifted.then(|| self.constants_buffer(&model.constants)),
            tables: self.tables_buffer(&model.tables),
            table_values: model.tables.clone(),
            cull: model.cull.clone(),
            boxes: Arc::default(),
            model_source: model.source.clone(),
            wgsl_bytes: source.len(),
            create_ms: start.elapsed().as_secs_f64() * 1e3,
        })
    }

    /// A mode's bind group layout: the uniform block, the mode's own input, a lifted model's numbers, and
    /// the model's tables.
    fn mode_layout(
        &self,
        (label, input, tiled): (&str, Option<Input>, bool),
        lifted: bool,
        tabled: bool,
        culled: bool,
    ) -> wgpu::BindGroupLayout {
        let mut entries = vec![storage_entry(PARAMS)];
        match input {
            Some(Input::PixelDepths(b)) => entries.push(float_texture_entry(b)),
            Some(Input::Words(b, _)) => entries.push(storage_entry(b)),
            None => {}
        }
        if tiled {
            entries.push(uint_texture_entry(TILES));
        }
        if lifted {
            entries.push(storage_entry(CONSTANTS));
        }
        if tabled {
            entries.push(storage_entry(TABLES));
        }
        if culled {
            entries.push(storage_entry(BOXES));
        }
        if label == ATTRIBUTES_ENTRY {
            entries.push(uint_texture_entry(ATTR_STATS));
        }
        self.device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries: &entries,
            })
    }

    /// The pipeline of a lifted model with another model's numbers: `model` must have the same shape (the
    /// same lifted WGSL). Only a small buffer is made; no shader is compiled.
    pub fn with_constants(
        &self,
        p: &ModelPipeline,
        model: &ModelWgsl,
    ) -> Result<ModelPipeline, RenderError> {
        if !p.lifted() || p.model_source != model.source {
            return Err(RenderError::Settings(
                "new numbers need a lifted pipeline of the same shape".into(),
            ));
        }
        Ok(ModelPipeline {
            constants: Some(self.constants_buffer(&model.constants)),
            tables: self.tables_buffer(&model.tables),
            table_values: model.tables.clone(),
            cull: model.cull.clone(),
            boxes: Arc::default(),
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
                usage: wgpu::BufferUsages::STORAGE,
            },
        )
    }

    /// The storage buffer of a model's tables; `None` when it has none.
    pub(super) fn tables_buffer(&self, tables: &[f32]) -> Option<wgpu::Buffer> {
        (!tables.is_empty()).then(|| {
            wgpu::util::DeviceExt::create_buffer_init(
                &self.device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("hypercast tables"),
                    contents: bytemuck::cast_slice(tables),
                    usage: wgpu::BufferUsages::STORAGE,
                },
            )
        })
    }

    /// The buffer of the culled folds' row boxes for these settings, made on the first frame that
    /// needs it and kept while the box and the `a` values stay.
    pub(super) fn boxes_buffer(
        &self,
        p: &ModelPipeline,
        s: &crate::scene::Settings,
    ) -> Option<wgpu::Buffer> {
        let program = p.cull.as_ref()?;
        let key: Vec<u64> = [s.bbox.min.to_array(), s.bbox.max.to_array()]
            .iter()
            .flatten()
            .chain(&s.params)
            .map(|v| v.to_bits())
            .collect();
        let mut cache = p.boxes.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((k, buf)) = cache.as_ref() {
            if *k == key {
                return Some(buf.clone());
            }
        }
        let mut words: Vec<[f32; 4]> = Vec::new();
        for fold in crate::eval::cull::row_boxes(program, &s.params, &s.bbox) {
            for b in fold {
                // Rounded outward to f32; a row that matters nowhere is marked in w, for no ray.
                let (lo, hi, nowhere) = match b {
                    Some(b) => (
                        b.min.to_array().map(|v| interval_ends(v).0),
                        b.max.to_array().map(|v| interval_ends(v).1),
                        0.0,
                    ),
                    None => ([0.0; 3], [0.0; 3], 1.0),
                };
                words.push([lo[0], lo[1], lo[2], nowhere]);
                words.push([hi[0], hi[1], hi[2], 0.0]);
            }
        }
        let buf = wgpu::util::DeviceExt::create_buffer_init(
            &self.device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("hypercast row boxes"),
                contents: bytemuck::cast_slice(&words),
                usage: wgpu::BufferUsages::STORAGE,
            },
        );
        *cache = Some((key, buf.clone()));
        Some(buf)
    }

    /// The model pass of one mode: it writes the surface and statistics targets, at locations 0 and 1
    /// (`FsOut` in raycast.wgsl).
    fn model_pass(
        &self,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        entry: &str,
    ) -> wgpu::RenderPipeline {
        self.full_screen_pipeline(module, layout, entry, &MODEL_FORMATS, &[])
    }

    /// Builds what a frame of `mode` with the settings `s` needs and has not built yet (its pipeline, the
    /// tile pass's when `s` prunes, the shading pass for its texture), so that a benchmark can time
    /// compiling apart from frames.
    pub fn prepare(&self, p: &ModelPipeline, mode: Mode, s: &Settings) -> Result<(), RenderError> {
        self.frame_pipeline(p, mode, ShadeKey::of(s, p.attributes))?;
        if s.prune && ModeSpec::of(mode).tiled {
            self.tiles_pipeline(p)?;
        }
        if p.attributes {
            self.attributes_pipeline(p)?;
        }
        self.shade(ShadeKey::of(s, p.attributes)).map(|_| ())
    }

    /// The tile pass's pipeline, built on first use, and its bind group layout.
    pub(super) fn tiles_pipeline<'p>(
        &self,
        p: &'p ModelPipeline,
    ) -> Result<(&'p wgpu::RenderPipeline, &'p wgpu::BindGroupLayout), RenderError> {
        let pipeline = self.lazy_pass(
            p,
            &p.tiles,
            &p.tiles_layout,
            TILES_ENTRY,
            &[TILE_STARTS.format],
        )?;
        Ok((pipeline, &p.tiles_layout))
    }

    /// The attribute pass's pipeline, built on first use, and its bind group layout.
    pub(super) fn attributes_pipeline<'p>(
        &self,
        p: &'p ModelPipeline,
    ) -> Result<(&'p wgpu::RenderPipeline, &'p wgpu::BindGroupLayout), RenderError> {
        let pipeline = self.lazy_pass(
            p,
            &p.attr,
            &p.attr_layout,
            ATTRIBUTES_ENTRY,
            &[ATTRIBUTES.format],
        )?;
        Ok((pipeline, &p.attr_layout))
    }

    /// A pass of the model's module writing `formats`, built in `cell` on first use.
    fn lazy_pass<'p>(
        &self,
        p: &'p ModelPipeline,
        cell: &'p OnceLock<wgpu::RenderPipeline>,
        layout: &wgpu::BindGroupLayout,
        entry: &str,
        formats: &[wgpu::TextureFormat],
    ) -> Result<&'p wgpu::RenderPipeline, RenderError> {
        build_once(cell, &p.building, || {
            let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
            let made = self.full_screen_pipeline(&p.module, layout, entry, formats, &[]);
            match pollster::block_on(scope.pop()) {
                Some(e) => Err(RenderError::Gpu(e.to_string())),
                None => Ok(made),
            }
        })
    }

    /// The pipeline of `mode`, built on first use (in the IDE, on its render thread).
    pub(super) fn mode_pipeline<'p>(
        &self,
        p: &'p ModelPipeline,
        mode: Mode,
    ) -> Result<&'p wgpu::RenderPipeline, RenderError> {
        let i = mode as usize;
        let entry = ModeSpec::of(mode).entry;
        self.lazy_pass(p, &p.modes[i], &p.layouts[i], entry, &MODEL_FORMATS)
    }

    /// The pipeline a frame of `mode` with the shading `key` draws its model pass with, built on first
    /// use, and whether that pass shades the pixels itself ([`ModeSpec::shaded`]), so that the frame
    /// needs no shading pass.
    pub(super) fn frame_pipeline<'p>(
        &self,
        p: &'p ModelPipeline,
        mode: Mode,
        key: ShadeKey,
    ) -> Result<(&'p wgpu::RenderPipeline, bool), RenderError> {
        let i = mode as usize;
        let Some(entry) = self.shaded_entry(mode, key) else {
            return Ok((self.mode_pipeline(p, mode)?, false));
        };
        // Built without constants: the `override`s keep their defaults, which are the plain key's.
        let pipeline = self.lazy_pass(p, &p.shaded[i], &p.layouts[i], entry, &SHADED_FORMATS)?;
        Ok((pipeline, true))
    }

    /// Whether a frame of `mode` with the settings `s` is shaded in its model pass, with no shading
    /// pass ([`ModeSpec::shaded`]): with no texture, view or attributes, where the device takes the
    /// three targets' bytes.
    pub fn shades_in_its_pass(&self, p: &ModelPipeline, mode: Mode, s: &Settings) -> bool {
        self.shaded_entry(mode, ShadeKey::of(s, p.attributes))
            .is_some()
    }

    fn shaded_entry(&self, mode: Mode, key: ShadeKey) -> Option<&'static str> {
        let limit = self.device.limits().max_color_attachment_bytes_per_sample;
        let fits = bytes_per_sample(&SHADED_FORMATS) <= limit;
        ModeSpec::of(mode)
            .shaded
            .filter(|_| fits && key == ShadeKey::PLAIN)
    }

    /// The shading pass for `key`, built on its first use and kept for the device's life: a small
    /// shader beside a model's, and a session uses a handful of keys.
    pub(super) fn shade(&self, key: ShadeKey) -> Result<Shade, RenderError> {
        let shared = build_once(&self.shade_module, &self.building_shade, || {
            let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
            let module = self
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("hypercast shade"),
                    source: wgpu::ShaderSource::Wgsl(super::SHADE.into()),
                });
            let layout = self
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("hypercast shade"),
                    entries: &[
                        storage_entry(PARAMS),
                        uint_texture_entry(SHADE_INPUTS[0].1),
                        uint_texture_entry(SHADE_INPUTS[1].1),
                        float_texture_entry(SHADE_INPUTS[2].1),
                    ],
                });
            match pollster::block_on(scope.pop()) {
                Some(e) => Err(RenderError::Gpu(format!("the shading pass: {e}"))),
                None => Ok(ShadeModule { module, layout }),
            }
        })?;
        let mut built = self.shades.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(pipeline) = built.get(&key) {
            return Ok(Shade {
                pipeline: pipeline.clone(),
                layout: shared.layout.clone(),
            });
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = self.full_screen_pipeline(
            &shared.module,
            &shared.layout,
            "fs_shade",
            &[COLOUR.format],
            &key.constants(),
        );
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(format!("the shading pass: {e}")));
        }
        built.insert(key, pipeline.clone());
        Ok(Shade {
            pipeline,
            layout: shared.layout.clone(),
        })
    }

    fn full_screen_pipeline(
        &self,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        entry: &str,
        formats: &[wgpu::TextureFormat],
        constants: &[(&str, f64)],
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
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants,
                        ..Default::default()
                    },
                    targets: &formats.iter().map(|f| target(*f)).collect::<Vec<_>>(),
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

/// What a pass writing `formats` takes of the device's `max_color_attachment_bytes_per_sample`, as
/// wgpu counts it: each target's cost, aligned to its components.
fn bytes_per_sample(formats: &[wgpu::TextureFormat]) -> u32 {
    formats.iter().fold(0, |total, f| {
        total.next_multiple_of(f.target_component_alignment().unwrap_or(1))
            + f.target_pixel_byte_cost().unwrap_or(0)
    })
}
