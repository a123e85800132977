//! F at a list of points, and its interval over a list of boxes, in f32 on the GPU: the conformance
//! tests' way into WGSL.

use super::device::{wait, Gpu, RenderError};
use super::uniforms::PointParams;
use super::POINTS;
use crate::codegen::{self, trace::interval_ends, wgsl::ModelWgsl};

impl Gpu {
    /// F at each point, in f32 on the GPU, with the model's `a` values and loop cap.
    pub fn eval_points(
        &self,
        model: &ModelWgsl,
        params: &[f64],
        loop_cap: u32,
        points: &[[f64; 3]],
    ) -> Result<Vec<f32>, RenderError> {
        let pts: Vec<[f32; 4]> = points
            .iter()
            .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32, 0.0])
            .collect();
        self.dispatch(model, params, loop_cap, "eval_points", &pts, (1, 1))
    }

    /// An interval (lo, hi) that holds F over each box `(lo, hi)`, from the model's interval form on
    /// the GPU. Each box is rounded outward to f32 first.
    pub fn eval_boxes(
        &self,
        model: &ModelWgsl,
        params: &[f64],
        loop_cap: u32,
        boxes: &[([f64; 3], [f64; 3])],
    ) -> Result<Vec<(f32, f32)>, RenderError> {
        let (down, up) = (|v| interval_ends(v).0, |v| interval_ends(v).1);
        let words: Vec<[f32; 4]> = boxes
            .iter()
            .flat_map(|(lo, hi)| {
                [
                    [down(lo[0]), down(lo[1]), down(lo[2]), 0.0],
                    [up(hi[0]), up(hi[1]), up(hi[2]), 0.0],
                ]
            })
            .collect();
        let v = self.dispatch(model, params, loop_cap, "eval_boxes", &words, (2, 2))?;
        Ok(v.chunks_exact(2).map(|c| (c[0], c[1])).collect())
    }

    /// From the model's slope form on the GPU, for each segment `(lo, hi, d)`: an interval `[0, 1]`
    /// that holds F over the box `(lo, hi)` (rounded outward to f32), and a ball `[2] ± [3]` that holds
    /// F's slope along `d` there (not finite where the form claims none).
    pub fn eval_segments(
        &self,
        model: &ModelWgsl,
        params: &[f64],
        loop_cap: u32,
        segments: &[([f64; 3], [f64; 3], [f32; 3])],
    ) -> Result<Vec<[f32; 4]>, RenderError> {
        let (down, up) = (|v| interval_ends(v).0, |v| interval_ends(v).1);
        let words: Vec<[f32; 4]> = segments
            .iter()
            .flat_map(|(lo, hi, d)| {
                [
                    [down(lo[0]), down(lo[1]), down(lo[2]), 0.0],
                    [up(hi[0]), up(hi[1]), up(hi[2]), 0.0],
                    [d[0], d[1], d[2], 0.0],
                ]
            })
            .collect();
        let v = self.dispatch(model, params, loop_cap, "eval_segments", &words, (3, 4))?;
        Ok(v.chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect())
    }

    /// Runs `entry` of `points.wgsl` over `input`; `(words, per_item)`: the vec4 words each item takes
    /// (one for a point, two for a box, three for a segment) and the f32 results it gives.
    fn dispatch(
        &self,
        model: &ModelWgsl,
        params: &[f64],
        loop_cap: u32,
        entry: &str,
        input: &[[f32; 4]],
        (words, per_item): (usize, usize),
    ) -> Result<Vec<f32>, RenderError> {
        use wgpu::util::DeviceExt;
        if input.is_empty() {
            return Ok(Vec::new());
        }
        let items = input.len() / words;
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
                entry_point: Some(entry),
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
                    count: items as u32,
                    loop_cap,
                    nan_bits: f32::NAN.to_bits(),
                    zero: 0,
                    params: a,
                }),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let input = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("hypercast points"),
                contents: bytemuck::cast_slice(input),
                usage: wgpu::BufferUsages::STORAGE,
            });
        let size = (items * per_item * 4) as u64;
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
        let tables = self.tables_buffer(&model.tables);
        let mut entries = vec![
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
        ];
        if let Some(t) = &tables {
            entries.push(wgpu::BindGroupEntry {
                binding: super::modes::TABLES.index,
                resource: t.as_entire_binding(),
            });
        }
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hypercast points"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        let mut enc = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups((items as u32).div_ceil(64), 1, 1);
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
}
