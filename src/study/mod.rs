//! Speed against accuracy (`hypercast bench`): every method, through its settings, timed on the GPU or
//! the CPU and measured against one reference image of the same model, camera and size.
//!
//! - [`Method`] and [`variants`]: what is swept (general mode's interval count and Newton iterations,
//!   robust mode's final length, the tile pass on and off);
//! - [`reference`]: the reference image (exact roots where the model qualifies, else the f64 CPU
//!   renderer far finer than any setting swept), cached on disk;
//! - [`run_model`]: one model at one size, every method, into [`Row`]s;
//! - [`report`]: `results.csv`, `results.json`, `table.md`, `stability.md`; [`chart`]: the charts.
//!
//! The IDE's chart runs the same [`run_model`] on a thread of its own.

pub mod chart;
pub mod reference;
pub mod report;

use crate::accuracy::{self, Errors};
use crate::eval::{EvalOptions, Tape};
use crate::ir::Program;
use crate::render::{Gpu, ModelPipeline};
use crate::scene::{Mode, Sampling, Settings};
use crate::shot::{self, ShotError};
use glam::DVec3;
use std::time::Instant;

/// A way to make the image: a GPU mode, or the CPU reference renderer at the settings' own sampling
/// (the paper's "CPU, general" column).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    General,
    Robust,
    Exact,
    Procedural,
    Cpu,
}

impl Method {
    pub const ALL: [Method; 5] = [
        Method::General,
        Method::Robust,
        Method::Exact,
        Method::Procedural,
        Method::Cpu,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Method::General => "general",
            Method::Robust => "robust",
            Method::Exact => "exact",
            Method::Procedural => "procedural",
            Method::Cpu => "cpu",
        }
    }

    pub fn parse(s: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == s.trim())
    }

    /// The GPU mode, for all but the CPU renderer.
    pub fn mode(self) -> Option<Mode> {
        match self {
            Method::General => Some(Mode::General),
            Method::Robust => Some(Mode::Robust),
            Method::Exact => Some(Mode::Exact),
            Method::Procedural => Some(Mode::Procedural),
            Method::Cpu => None,
        }
    }

    /// The method that draws a pane of `mode`.
    pub fn of(mode: Mode) -> Method {
        match mode {
            Mode::General => Method::General,
            Mode::Robust => Method::Robust,
            Mode::Exact => Method::Exact,
            Mode::Procedural => Method::Procedural,
        }
    }
}

/// General mode's interval counts swept (intervals per box diagonal).
pub const INTERVALS: [u32; 7] = [16, 32, 64, 128, 256, 512, 1024];
/// General mode's Newton iterations swept, at [`NEWTON_AT`] intervals.
pub const NEWTON: [u32; 5] = [0, 1, 2, 4, 8];
/// The interval count of the Newton sweep: coarse enough that the refinement has work to do.
pub const NEWTON_AT: u32 = 64;
/// Robust mode's final segment lengths swept, in pixel footprints (the default is 1/100).
pub const FINAL_LENGTHS: [f64; 4] = [1.0, 0.1, 0.01, 0.001];

/// One setting of one method: what a row of the results is about.
#[derive(Clone, Debug)]
pub struct Variant {
    pub method: Method,
    /// The setting, as `intervals=64`, `newton=2`, `final=0.01px`, `prune=on` or `default`.
    pub setting: String,
    /// The sweep this variant lies on, one chart curve each (`intervals`, `newton`, `final`), or
    /// `None` for a method's single point.
    pub sweep: Option<&'static str>,
    pub settings: Settings,
}

/// Every variant of `method` on `base` (the model's own settings at one size). The first is the
/// method's default, which the paper-shaped table and the stability suite use.
pub fn variants(method: Method, base: &Settings) -> Vec<Variant> {
    let v = |setting: String, sweep, settings| Variant {
        method,
        setting,
        sweep,
        settings,
    };
    let mut out = vec![v("default".into(), None, base.clone())];
    match method {
        Method::General => {
            for n in INTERVALS {
                let s = Settings {
                    sampling: Sampling::Steps(n),
                    ..base.clone()
                };
                out.push(v(format!("intervals={n}"), Some("intervals"), s));
            }
            for k in NEWTON {
                let s = Settings {
                    sampling: Sampling::Steps(NEWTON_AT),
                    newton_iterations: k,
                    ..base.clone()
                };
                out.push(v(
                    format!("intervals={NEWTON_AT},newton={k}"),
                    Some("newton"),
                    s,
                ));
            }
            let s = Settings {
                prune: true,
                ..base.clone()
            };
            out.push(v("prune=on".into(), None, s));
        }
        Method::Robust => {
            let footprint = base.camera.pixel_footprint(&base.bbox, base.height);
            for f in FINAL_LENGTHS {
                let s = Settings {
                    final_length: Some(footprint * f),
                    ..base.clone()
                };
                out.push(v(format!("final={f}px"), Some("final"), s));
            }
        }
        Method::Exact | Method::Procedural | Method::Cpu => {}
    }
    out
}

/// What the benchmark measured of one variant.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Row {
    pub model: String,
    pub method: Method,
    pub setting: String,
    pub sweep: Option<String>,
    pub size: u32,
    /// Building what the method runs: the shader module and the method's pipeline (shared by every
    /// setting of the method), exact mode's analysis, the CPU evaluator's tape.
    pub compile_ms: f64,
    /// The median frame after a warm-up one (the GPU's part, for exact mode).
    pub frame_ms: f64,
    /// Work on the CPU per frame: exact mode's roots, or the whole CPU render.
    pub cpu_ms: f64,
    /// `gpu` (timestamp queries) or `wall` (submit to completion).
    pub timer: String,
    pub evals_per_pixel: f64,
    pub evals_p99: f64,
    pub interval_evals_per_pixel: f64,
    #[serde(flatten)]
    pub errors: Errors,
}

impl Row {
    /// A frame's whole cost: GPU and CPU.
    pub fn total_ms(&self) -> f64 {
        match self.method {
            // The CPU renderer's frame is its CPU time.
            Method::Cpu => self.cpu_ms,
            _ => self.frame_ms + self.cpu_ms,
        }
    }
}

/// A method the model can't be drawn with, and why.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Skipped {
    pub model: String,
    pub method: Method,
    pub size: u32,
    pub reason: String,
}

/// One model to measure.
#[derive(Debug)]
pub struct Model<'a> {
    /// The name in the results (the file's stem).
    pub name: String,
    /// The model's text, which keys the reference cache.
    pub text: &'a str,
    pub program: &'a Program,
    /// The model's own settings (box, camera, parameters) at the size measured.
    pub settings: Settings,
}

/// What the benchmark needs besides the models.
#[derive(Clone, Debug)]
pub struct Options {
    pub methods: Vec<Method>,
    /// Frames timed after the warm-up frame (the median is reported).
    pub frames: u32,
    /// Only each method's default setting (the stability suite).
    pub defaults_only: bool,
    /// Where references are cached; `None` computes each one afresh.
    pub cache: Option<std::path::PathBuf>,
    /// Settings measured besides the methods' own (the IDE's panes, marked on its chart).
    pub extra: Vec<Variant>,
}

/// A step of a run, for a progress bar.
#[derive(Clone, Debug)]
pub enum Progress<'a> {
    Reference,
    Variant(&'a Variant),
}

/// How many steps [`run_model`] reports through its `progress`: the reference, then every variant.
pub fn steps(model: &Model, options: &Options) -> usize {
    1 + plan(&model.settings, options).len()
}

/// Every variant measured: each method's, then the extra ones.
fn plan(base: &Settings, options: &Options) -> Vec<Variant> {
    let mut out = Vec::new();
    for &m in &options.methods {
        let mut v = variants(m, base);
        if options.defaults_only {
            v.truncate(1);
        }
        out.extend(v);
    }
    out.extend(options.extra.iter().cloned());
    out
}

/// Measures `model` with every method of `options`: the reference row first, then a row per variant;
/// methods the model can't be drawn with are skipped with their reason. `progress` hears of each step
/// before it runs.
pub fn run_model(
    gpu: &Gpu,
    model: &Model,
    options: &Options,
    progress: &mut dyn FnMut(Progress),
) -> Result<(Vec<Row>, Vec<Skipped>), crate::render::RenderError> {
    let base = &model.settings;
    let size = base.width;
    let diagonal = base.bbox.diagonal();
    progress(Progress::Reference);
    let r = reference::get(model, options.cache.as_deref());
    let against = |depth: &[f64], normals: &[DVec3]| {
        accuracy::compare(
            r.image.image(),
            accuracy::Image { depth, normals },
            diagonal,
        )
    };
    let row = |v: &Variant, compile_ms, frame_ms, cpu_ms, evals: &[u32], intervals: f64, e| Row {
        model: model.name.clone(),
        method: v.method,
        setting: v.setting.clone(),
        sweep: v.sweep.map(str::to_string),
        size,
        compile_ms,
        frame_ms,
        cpu_ms,
        timer: "wall".into(),
        evals_per_pixel: mean(evals),
        evals_p99: accuracy::percentile_u32(evals, 0.99),
        interval_evals_per_pixel: intervals,
        errors: e,
    };
    let mut rows = vec![Row {
        model: model.name.clone(),
        method: Method::Cpu,
        setting: format!("reference ({})", r.kind),
        sweep: None,
        size,
        compile_ms: 0.0,
        frame_ms: 0.0,
        cpu_ms: r.ms,
        timer: "wall".into(),
        evals_per_pixel: 0.0,
        evals_p99: 0.0,
        interval_evals_per_pixel: 0.0,
        errors: against(&r.image.depth, &r.image.normals),
    }];
    let mut skipped = Vec::new();
    let start = Instant::now();
    let pipeline: ModelPipeline = gpu.pipeline(&crate::codegen::wgsl::generate(model.program))?;
    let module_ms = ms(start);
    let plan = plan(base, options);
    let mut methods: Vec<Method> = Vec::new();
    for v in &plan {
        if !methods.contains(&v.method) {
            methods.push(v.method);
        }
    }
    for method in methods {
        let variants: Vec<&Variant> = plan.iter().filter(|v| v.method == method).collect();
        let Some(mode) = method.mode() else {
            let start = Instant::now();
            let tape = Tape::new(
                model.program,
                &EvalOptions {
                    loop_cap: base.loop_cap,
                },
            );
            let compile = ms(start);
            for v in &variants {
                progress(Progress::Variant(v));
                let start = Instant::now();
                let f = crate::cpu_render::render(&tape, &v.settings, 1);
                let cpu = ms(start);
                let e = against(&f.depth, &f.normals);
                rows.push(row(v, compile, 0.0, cpu, &f.evals, 0.0, e));
            }
            continue;
        };
        let start = Instant::now();
        let available = match method {
            Method::Exact | Method::Procedural => {
                crate::roots::analyze(model.program, &base.params)
                    .map(|_| ())
                    .map_err(|e| e.reason)
            }
            _ => Ok(()),
        };
        if let Err(reason) = available {
            skipped.push(Skipped {
                model: model.name.clone(),
                method,
                size,
                reason,
            });
            continue;
        }
        for v in &variants {
            gpu.prepare(&pipeline, mode, &v.settings)?;
        }
        let compile = module_ms + ms(start);
        for v in &variants {
            progress(Progress::Variant(v));
            let pane = match shot::render_mode(
                gpu,
                &pipeline,
                model.program,
                &v.settings,
                mode,
                options.frames.max(1) + 1,
            ) {
                Ok(p) => p,
                Err(ShotError::Unavailable { reason, .. }) => {
                    skipped.push(Skipped {
                        model: model.name.clone(),
                        method,
                        size,
                        reason,
                    });
                    break;
                }
                Err(ShotError::Render(e)) => return Err(e),
            };
            let f = &pane.frame;
            let normals: Vec<DVec3> = gpu
                .normals(f)?
                .unwrap_or_default()
                .iter()
                .map(|n| DVec3::from(n.map(f64::from)))
                .collect();
            let depth: Vec<f64> = f.depth.iter().map(|&d| f64::from(d)).collect();
            let e = against(&depth, &normals);
            // The GPU's own clock where it has one, else wall time; the first frame is the warm-up.
            let (times, timer) = if f.gpu_ms.is_empty() {
                (&f.frame_ms, "wall")
            } else {
                (&f.gpu_ms, "gpu")
            };
            let mut timed = times[1.min(times.len() - 1)..].to_vec();
            let frame_ms = accuracy::percentile(&mut timed, 0.5);
            let cpu = pane.cpu_roots_ms.unwrap_or(0.0);
            let intervals = f.mean_interval_evals();
            let mut r = row(v, compile, frame_ms, cpu, &f.evals, intervals, e);
            r.timer = timer.into();
            rows.push(r);
        }
    }
    Ok((rows, skipped))
}

fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

fn mean(v: &[u32]) -> f64 {
    v.iter().map(|&e| f64::from(e)).sum::<f64>() / v.len().max(1) as f64
}

/// What machine a run was on: the adapter and its backend, the CPU and its cores.
pub fn machine(gpu: &Gpu) -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!(
        "{} ({}, {}) on {cpu}, {cores} cores",
        gpu.info.name,
        gpu.backend(),
        gpu.info.driver_info
    )
}
