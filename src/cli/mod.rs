//! The command line: arguments in, files and text out.
//!
//! `hypercast check`, `eval` and `bench` are thin shells over the library. Every failure becomes a message
//! with the file and, where there is one, the line and column; nothing here panics on bad input.

mod animate;
mod mesh;
mod mesh_bench;
mod peers;
mod render;
mod study;

use crate::diag;
use crate::eval::{EvalOptions, Evaluator, Status, Tape};
use crate::hyperfun::{self, Options};
use crate::ir::Program;
use anyhow::{anyhow, bail, Context, Result};
use clap::{Parser, Subcommand};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    name = "hypercast",
    version,
    about = "Ray cast HyperFun (FRep) models",
    long_about = None,
    after_help = "Examples:
  hypercast                                    open the IDE on the last file, or the bundled torus
  hypercast edit model.hf                      open the IDE on model.hf (a new file is created on save)
  hypercast check model.hf --modes --bounds    diagnostics, the modes it takes, its bounds
  hypercast render model.hf -o out.png --size 256x256 --panes general,exact+marble
  hypercast mesh model.hf -o out.stl --max-depth 8   a closed mesh for printing
  echo '0 0 0' | hypercast eval model.hf       F at a point
  hypercast bench examples/torus.hf examples/cup.hf -o bench   speed against accuracy"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Open the IDE on a model (with no command at all, on the bundled example).
    Edit {
        /// The model to edit; one that does not exist yet is created on the first save.
        file: PathBuf,
    },
    /// Check models and print their diagnostics; exits with 1 if any has an error.
    Check {
        /// The models (.hf) to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// The object to check as the rendered one (default: my_model, else the first object).
        #[arg(long)]
        object: Option<String>,
        /// Print the lowered IR of each model that compiles.
        #[arg(long)]
        dump_ir: bool,
        /// One line per diagnostic instead of source excerpts.
        #[arg(long)]
        short: bool,
        /// Also say which render modes each model supports, and why not.
        #[arg(long)]
        modes: bool,
        /// Also print each model's bounds, in `--bbox` syntax: the smallest box (within its `-- @bbox`,
        /// else hfp's [-10,10]³) that holds every point where F may be >= 0.
        #[arg(long)]
        bounds: bool,
    },
    /// Evaluate F at points read as lines `x y z` (coordinates past the model's dimension are ignored).
    Eval {
        /// The model (.hf) to evaluate.
        file: PathBuf,
        /// The object to evaluate (default: my_model, else the file's first object).
        #[arg(long)]
        object: Option<String>,
        /// Values of the a[] array, comma separated; missing entries are 0.
        #[arg(short = 'a', long = "params", value_name = "V1,V2,...")]
        params: Option<String>,
        /// The file of points, or `-` for standard input (the default).
        #[arg(long, value_name = "FILE|-")]
        points: Option<String>,
        /// Read boxes as lines `x0 y0 z0 x1 y1 z1` and print an interval `lo hi` holding F over each
        /// (`-inf`/`inf` where unbounded; NaN anywhere in the box gives `-inf inf`).
        #[arg(long)]
        interval: bool,
        /// Print `F s1 s2 s3` per point: F and the object's attributes (its `s` array, 0 where the
        /// model leaves an element unassigned or has fewer).
        #[arg(long, conflicts_with = "interval")]
        attributes: bool,
    },
    /// Ray cast a model to a PNG (on the GPU, or with --cpu on the CPU reference renderer).
    Render(Box<RenderArgs>),
    /// Render frames of a morph (`--morph B.hf`) or of a[] entries swept over ranges, to numbered
    /// PNGs, a GIF or an animated PNG, from one compiled shader.
    Animate(Box<animate::AnimateArgs>),
    /// Mesh a model's solid (dual contouring) to STL, OBJ, PLY or VRML, by the output's extension.
    Mesh(Box<mesh::MeshArgs>),
    /// Measure speed against accuracy: every method through its settings, timed and compared with a
    /// reference image, into results, tables and charts in `-o DIR` (or, with `--eval`, `--modes` or
    /// `--mesh`, the narrower benchmarks).
    Bench(Box<BenchArgs>),
    /// Write a machine-generated model to standard output: a union of SPHERES spheres of radius 0.3
    /// with centres uniform in [-5,5]³, as a converter writes one (for benchmarks of big models).
    Generate {
        /// How many spheres (at least 1).
        #[arg(value_parser = clap::value_parser!(u32).range(1..))]
        spheres: u32,
        /// The random generator's seed: the same seed gives the same model everywhere.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Give each sphere its own variable, so that the run does not fold into a table (slow: the
        /// shader grows with the count).
        #[arg(long)]
        distinct: bool,
        /// Join the spheres with `max` instead of `|` (whose value overflows over a few hundred terms).
        #[arg(long)]
        max: bool,
    },
}

#[derive(clap::Args, Debug)]
struct BenchArgs {
    /// The models (.hf) to measure.
    #[arg(required_unless_present_any = ["mesh", "stability", "peers"])]
    files: Vec<PathBuf>,
    /// The folder the results go to: results.csv and .json, table.md, a chart per model and size
    /// (PNG and SVG), stability.md, and the references' cache.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    output: Option<PathBuf>,
    /// Image sides to measure at.
    #[arg(long, value_name = "N,N,...", default_value = "256")]
    sizes: String,
    /// The methods to measure: general, robust, exact, procedural (GPU modes) and cpu (the CPU
    /// reference renderer at the GPU's sampling).
    #[arg(
        long,
        value_name = "M,M,...",
        default_value = "general,robust,exact,procedural,cpu"
    )]
    methods: String,
    /// Frames timed after a warm-up frame (the median is reported).
    #[arg(long, default_value_t = 3)]
    frames: u32,
    /// The stability suite's models (files, or folders of .hf files; alone, examples/stress): each
    /// method at its default setting, with a verdict, into stability.md.
    #[arg(long, value_name = "FILES", num_args = 0.., default_missing_value = "examples/stress")]
    stability: Vec<PathBuf>,
    /// The image side of the stability suite.
    #[arg(long, default_value_t = 128)]
    stability_size: u32,
    /// The front end and evaluator micro-benchmark instead: parse plus sema, and F at random points.
    #[arg(long)]
    eval: bool,
    /// With --eval: the object to measure (default: my_model, else the file's first object).
    #[arg(long)]
    object: Option<String>,
    /// With --eval: points to evaluate on one thread.
    #[arg(long, default_value_t = 1_000_000)]
    points: usize,
    /// With --eval: repetitions of parse + sema; the median is reported.
    #[arg(long, default_value_t = 200)]
    runs: usize,
    /// Render the models in these modes instead (e.g. `general,robust`) and print a Markdown table of
    /// frame time and evaluations per pixel, each mode beside the first. `general:prune=on` is
    /// general mode after the tile pass (`render --prune`).
    #[arg(long)]
    modes: Option<String>,
    /// Render the models plain and with each texture and view instead, and print a Markdown table of
    /// each one's cost: the frame time with it beside the plain frame, and its shading pass alone.
    #[arg(long, conflicts_with = "modes")]
    textures: bool,
    /// The rendered image's side, with `--modes` (a list, e.g. `256,512,1024`, for a row per model and
    /// side) or `--textures`.
    #[arg(long, value_name = "N[,N...]", default_value = "256")]
    size: String,
    /// Time the mesher on its benchmark torus and CSG part at these octree depths (beside
    /// Fidget's mesher in a build with `--features fidget`), instead of the models.
    #[arg(long, value_name = "DEPTHS", num_args = 0..=1, default_missing_value = "6,7,8")]
    mesh: Option<String>,
    /// Render the mesh benchmark's torus and CSG part at these sides in general mode, plain and
    /// pruned, beside Fidget's JIT rasteriser in a build with `--features fidget`, with each one's
    /// error against the CPU reference, instead of the models.
    #[arg(long, value_name = "SIZES", num_args = 0..=1, default_missing_value = "256,1024")]
    peers: Option<String>,
}

#[derive(clap::Args, Debug, Clone)]
#[command(allow_negative_numbers = true)]
pub struct RenderArgs {
    /// The HyperFun model (.hf) to render.
    pub file: PathBuf,
    /// The PNG to write.
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// Image size in pixels, WxH.
    #[arg(long, default_value = "512x512")]
    pub size: String,
    /// The object to render (case-insensitive; default: my_model, else the file's first object).
    #[arg(long)]
    pub object: Option<String>,
    /// Values of the a[] array, comma separated.
    #[arg(short = 'a', long = "params", value_name = "V1,V2,...")]
    pub params: Option<String>,
    /// The bounding box: xmin,ymin,zmin,xmax,ymax,zmax (or hfp's 1-, 2- and 3-value forms). Default: the
    /// model's `-- @bbox`, else the model's bounds (`check --bounds`), else [-10,10]³.
    #[arg(long, allow_hyphen_values = true)]
    pub bbox: Option<String>,
    /// The camera's position, in model units (default: the model's `-- @camera`, else a view from
    /// azimuth 30°, elevation 25° at the distance where the model fits).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z")]
    pub eye: Option<String>,
    /// The point the camera looks at (default: the middle of the model's image).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z")]
    pub target: Option<String>,
    /// The direction that is up in the image (default: 0,0,1, z up).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z")]
    pub up: Option<String>,
    /// Camera on a sphere around the box centre: azimuth, elevation (degrees), distance.
    #[arg(long, allow_hyphen_values = true, value_name = "AZ,EL,DIST")]
    pub orbit: Option<String>,
    /// Orthographic (parallel) rays with this half height of the view.
    #[arg(long, conflicts_with = "fov")]
    pub ortho: Option<f64>,
    /// Perspective with this vertical field of view in degrees (default 35).
    #[arg(long)]
    pub fov: Option<f64>,
    /// Number of intervals across the box diagonal (default: one pixel footprint at the box centre
    /// per interval).
    #[arg(long, conflicts_with = "step")]
    pub steps: Option<u32>,
    /// Interval length along rays, in model units.
    #[arg(long)]
    pub step: Option<f64>,
    /// Newton iterations after the first bracket (default 8).
    #[arg(long)]
    pub newton: Option<u32>,
    /// Newton stops when |F| is below this (default 1e-7).
    #[arg(long)]
    pub tol: Option<f64>,
    /// Central-difference step for normals, in model units (default: a thousandth of the box
    /// diagonal).
    #[arg(long)]
    pub eps: Option<f64>,
    /// Background colour r,g,b in [0,1] (default 0.12,0.13,0.15).
    #[arg(long, value_name = "R,G,B")]
    pub background: Option<String>,
    /// Misses get alpha 0.
    #[arg(long)]
    pub transparent: bool,
    /// The key light's position and colour: x,y,z[,r,g,b] (default: above and right of the eye,
    /// 0.85 grey).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z[,R,G,B]")]
    pub light0: Option<String>,
    /// The fill light's position and colour: x,y,z[,r,g,b] (default: left of the eye, 0.35 grey).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y,Z[,R,G,B]")]
    pub light1: Option<String>,
    /// Surface colour r,g,b in [0,1] (default 0.86,0.62,0.38).
    #[arg(long, value_name = "R,G,B")]
    pub color: Option<String>,
    /// Phong ambient weight (default 0.18).
    #[arg(long)]
    pub ambient: Option<f64>,
    /// Phong diffuse weight (default 0.75).
    #[arg(long)]
    pub diffuse: Option<f64>,
    /// Phong specular weight (default 0.35).
    #[arg(long)]
    pub specular: Option<f64>,
    /// Phong shininess exponent (default 32).
    #[arg(long)]
    pub shininess: Option<f64>,
    /// Iterations a `while` loop may run per evaluation.
    #[arg(long, default_value_t = 100_000)]
    pub loop_cap: u32,
    /// Robust mode's final segment length (default: a hundredth of the pixel footprint): no inside run
    /// this long is missed.
    #[arg(long)]
    pub final_length: Option<f64>,
    /// `on`: general mode starts each ray where a pass over 4×4-pixel tiles proved it empty up to,
    /// with interval arithmetic (the same image, for fewer evaluations and one more shader compile);
    /// `off`: every ray walks from the box, as in the paper.
    #[arg(long, default_value = "off", value_parser = ["on", "off"])]
    pub prune: String,
    /// Write depth as a float32 PFM (+inf for a miss).
    #[arg(long)]
    pub depth: Option<PathBuf>,
    /// Write timings and counts as JSON.
    #[arg(long)]
    pub stats: Option<PathBuf>,
    /// Frames to time; the median is reported.
    #[arg(long, default_value_t = 5)]
    pub frames: u32,
    /// Use the CPU reference renderer (f64, fine sampling and bisection) instead of the GPU.
    #[arg(long)]
    pub cpu: bool,
    /// `general` (interval walk and Newton on the GPU), `exact` (roots on the CPU, for CSG of polynomial
    /// primitives; shading on the GPU), `procedural` (the same leaves solved per pixel on the GPU) or
    /// `robust` (interval arithmetic over ray segments: no thin feature missed).
    #[arg(long, default_value = "general", value_parser = ["general", "exact", "procedural", "robust"])]
    pub mode: String,
    /// Draw these modes side by side in one image (each at --size), e.g. `general,exact`; overrides
    /// --mode.
    /// Each pane may carry its own texture and parameters: `general,exact+marble:scale=2,turbulence=0.6`.
    #[arg(
        long,
        value_name = "MODE[+TEXTURE[:K=V,...]],...",
        conflicts_with = "cpu"
    )]
    pub panes: Option<String>,
    /// A solid texture in place of the material's colour (checker, stripes, rings, marble, wood,
    /// granite, ramp) or a diagnostic view drawn unlit (normal, depth, evals: F evaluations per pixel
    /// as a heat map, its legend along the bottom).
    #[arg(long, value_name = "NAME")]
    pub texture: Option<String>,
    /// The texture's parameters: scale, turbulence, octaves (1-8), axis (x, y, z), color1 and color2
    /// (rrggbb), max (the evals view's top), e.g. `scale=2,turbulence=0.6`.
    #[arg(long, value_name = "K=V,...", requires = "texture")]
    pub texture_param: Option<String>,
    /// Metamorphosis: blend the model into this one, F = (1 − t)·F_A + t·F_B, both compiled into one
    /// shader (general and robust mode). The box is both models' unless --bbox is given.
    #[arg(long, value_name = "B.hf")]
    pub morph: Option<PathBuf>,
    /// The morph's time t in [0, 1]: 0 is the model alone, 1 the --morph target alone (default 0.5).
    #[arg(long, value_name = "T", requires = "morph")]
    pub time: Option<f64>,
    /// The --morph target's own solid texture, `NAME[:K=V,...]`, blended with the model's (--texture,
    /// else its colour) by the time.
    #[arg(long, value_name = "NAME[:K=V,...]", requires = "morph")]
    pub morph_texture: Option<String>,
}

pub fn main() -> ExitCode {
    quiet_device_select();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Mesa's Vulkan device-selection layer connects to Wayland while it orders the adapters, and
/// libwayland prints "error: XDG_RUNTIME_DIR is invalid or not set in the environment." twice when there
/// is no runtime directory (a headless render, a shell over ssh): not our error, and not one at all, as
/// the layer then orders the adapters without Wayland. So where that directory is missing, the layer is
/// switched off (its manifest's `NODEVICE_SELECT`), unless the user set that already. Called first
/// thing, while the process has no other thread to read the environment.
fn quiet_device_select() {
    let runtime_dir = std::env::var_os("XDG_RUNTIME_DIR").map(std::path::PathBuf::from);
    let usable = runtime_dir.is_some_and(|d| d.is_absolute() && d.is_dir());
    if !usable && std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}

fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        None => ide(None),
        Some(Command::Edit { file }) => ide(Some(file)),
        Some(Command::Check {
            files,
            object,
            dump_ir,
            short,
            modes,
            bounds,
        }) => {
            let mut failed = false;
            for f in &files {
                let text = read_model(f)?;
                let name = f.display().to_string();
                let (ok, program) = check_text(&name, &text, object.clone(), short, dump_ir);
                failed |= !ok;
                let Some(p) = program else { continue };
                if modes {
                    println!("{name}: {}", modes_line(&text, &p));
                }
                if bounds {
                    println!("{name}: bounds {}", bounds_line(&text, &p));
                }
            }
            Ok(if failed {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
        Some(Command::Eval {
            file,
            object,
            params,
            points,
            interval,
            attributes,
        }) => {
            let program = load_program(&file, object)?;
            let params = parse_list(params.as_deref().unwrap_or(""), "-a")?;
            let tape = Tape::new(&program, &EvalOptions::default());
            let mut ev = Evaluator::new(&tape);
            ev.set_params(&params);
            let boxes = crate::eval::interval::IntervalEval::new(
                &program,
                &params,
                EvalOptions::default().loop_cap,
            );
            let source = points.unwrap_or_else(|| "-".to_string());
            let reader: Box<dyn BufRead> = if source == "-" {
                Box::new(std::io::stdin().lock())
            } else {
                let f = std::fs::File::open(&source)
                    .with_context(|| format!("can't read the points file `{source}`"))?;
                Box::new(std::io::BufReader::new(f))
            };
            let out = std::io::stdout();
            let mut out = std::io::BufWriter::new(out.lock());
            let label = if source == "-" { "<stdin>" } else { &source };
            let mut point = Vec::with_capacity(4);
            for (n, line) in reader.lines().enumerate() {
                let line = line.with_context(|| format!("can't read `{label}`"))?;
                point.clear();
                if !parse_point(&line, &mut point).map_err(|col| {
                    anyhow!(
                        "{label}:{}:{col}: expected a number, found `{}`",
                        n + 1,
                        line[col - 1..].split_whitespace().next().unwrap_or("")
                    )
                })? {
                    continue;
                }
                if interval {
                    let [x0, y0, z0, x1, y1, z1] = point[..] else {
                        bail!(
                            "{label}:{}:1: expected a box `x0 y0 z0 x1 y1 z1`, found {} numbers",
                            n + 1,
                            point.len()
                        );
                    };
                    let i = boxes.eval([x0, y0, z0], [x1, y1, z1]);
                    writeln!(out, "{} {}", i.lo, i.hi)?;
                    continue;
                }
                let v = ev.eval(&point);
                if ev.status() == Status::LoopCap {
                    eprintln!(
                        "warning: {label}:{}: a while loop ran past {} iterations; F is NaN",
                        n + 1,
                        EvalOptions::default().loop_cap
                    );
                }
                if attributes {
                    let s = ev.attributes();
                    let at = |i: usize| s.get(i).copied().unwrap_or(0.0);
                    writeln!(out, "{v} {} {} {}", at(0), at(1), at(2))?;
                } else {
                    writeln!(out, "{v}")?;
                }
            }
            out.flush()?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Render(args)) => render::render(&args),
        Some(Command::Animate(args)) => animate::run(&args),
        Some(Command::Mesh(args)) => mesh::run(&args),
        Some(Command::Generate {
            spheres,
            seed,
            distinct,
            max,
        }) => {
            use crate::generate::{sphere_union, Join, Spelling};
            let spelling = if distinct {
                Spelling::Distinct
            } else {
                Spelling::Run
            };
            let join = if max { Join::Max } else { Join::RUnion };
            let text = sphere_union(spheres as usize, 0.3, seed, join, spelling);
            // A reader that stops early (`| head`) is not an error; print! would panic on it.
            match std::io::stdout().lock().write_all(text.as_bytes()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    Err(anyhow!("can't write the model: {e}"))
                }
                _ => Ok(ExitCode::SUCCESS),
            }
        }
        Some(Command::Bench(b)) => {
            if let Some(depths) = &b.mesh {
                let depths = whole_numbers(depths, "--mesh", "a depth", 2, crate::mesh::MAX_DEPTH)?;
                return mesh_bench::run(&depths);
            }
            if let Some(sizes) = &b.peers {
                let sizes = whole_numbers(
                    sizes,
                    "--peers",
                    "an image side",
                    16,
                    crate::render::MAX_SIZE,
                )?;
                return peers::run(&sizes);
            }
            let sides = || {
                whole_numbers(
                    &b.size,
                    "--size",
                    "an image side",
                    1,
                    crate::render::MAX_SIZE,
                )
            };
            if let Some(modes) = &b.modes {
                return render::bench(&b.files, modes, &sides()?, b.frames);
            }
            if b.textures {
                let [side] = sides()?[..] else {
                    bail!("--size: --textures takes one side");
                };
                return render::bench_textures(&b.files, side, b.frames);
            }
            if !b.eval {
                return study::run(&study::Args {
                    files: &b.files,
                    output: b.output.as_deref(),
                    sizes: &b.sizes,
                    methods: &b.methods,
                    frames: b.frames,
                    stability: &b.stability,
                    stability_size: b.stability_size,
                });
            }
            let mut code = ExitCode::SUCCESS;
            for file in &b.files {
                let text = read_model(file)?;
                let options = Options {
                    object: b.object.clone(),
                };
                code = bench(
                    &file.display().to_string(),
                    &text,
                    &options,
                    b.points,
                    b.runs.max(1),
                )?;
            }
            Ok(code)
        }
    }
}

/// `x0,y0,z0,x1,y1,z1` (or why there are none), for `check --bounds`.
fn bounds_line(text: &str, program: &Program) -> String {
    let within = crate::scene::directives(text)
        .ok()
        .and_then(|d| d.bbox)
        .unwrap_or_default();
    match crate::eval::bounds::of(program, &[], &within) {
        Some(b) => {
            let v = [b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z];
            v.map(|c| c.to_string()).join(",")
        }
        None => "none (nothing in the box may be inside)".into(),
    }
}

/// `general: yes; exact: no (reason at line:col)`, for `check --modes`.
pub(crate) fn modes_line(text: &str, program: &Program) -> String {
    let exact = match crate::roots::analyze(program, &[]) {
        Ok(solver) => {
            let (leaves, degree) = solver.shape();
            let noun = if leaves == 1 { "leaf" } else { "leaves" };
            format!("yes ({leaves} {noun}, degree up to {degree})")
        }
        Err(e) => {
            let lc = diag::LineIndex::new(text).line_col(text, e.span.start);
            format!("no: {} at {lc}", e.reason)
        }
    };
    let robust = match crate::eval::interval::without_interval_form(program) {
        None => "yes".to_string(),
        Some((f, span)) => {
            let lc = diag::LineIndex::new(text).line_col(text, span.start);
            format!(
                "unbounded: {} has no interval form at {lc} (drawn as solid where it is evaluated)",
                f.name()
            )
        }
    };
    format!("general: yes; robust: {robust}; exact: {exact}")
}

fn ide(file: Option<PathBuf>) -> Result<ExitCode> {
    if let Some(f) = &file {
        // A file that does not exist yet opens as a new, empty one (the IDE says so and creates it on
        // the first save), as in other editors; one that can't be read, or is not text, is an error.
        match std::fs::metadata(f) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let dir = f.parent().filter(|d| !d.as_os_str().is_empty());
                if let Some(d) = dir.filter(|d| !d.is_dir()) {
                    bail!(
                        "can't create `{}`: the directory `{}` does not exist",
                        f.display(),
                        d.display()
                    );
                }
            }
            _ => {
                read_model(f)?;
            }
        }
    }
    crate::ide::window::run(file).map_err(|e| {
        anyhow!(
            "can't open the IDE window: {e}\n(no display? `hypercast render`, `check` and `eval` work without one)"
        )
    })?;
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn read_model(path: &Path) -> Result<String> {
    let bytes = std::fs::read(path).with_context(|| format!("can't read `{}`", path.display()))?;
    String::from_utf8(bytes).map_err(|e| {
        let text = String::from_utf8_lossy(e.as_bytes());
        let at = e.utf8_error().valid_up_to();
        let lc = diag::LineIndex::new(&text).line_col(&text, at as u32);
        anyhow!("{}:{lc}: the file is not UTF-8 text", path.display())
    })
}

/// Compiles and prints diagnostics. Returns whether it compiled without errors, and the program.
fn check_text(
    name: &str,
    text: &str,
    object: Option<String>,
    short: bool,
    dump_ir: bool,
) -> (bool, Option<Program>) {
    let compiled = hyperfun::compile(text, &Options { object });
    let rendered = if short {
        diag::render_short(name, text, &compiled.diagnostics)
    } else {
        diag::render(name, text, &compiled.diagnostics)
    };
    eprint!("{rendered}");
    let ok = !compiled.has_errors();
    if let (true, Some(p)) = (dump_ir, &compiled.program) {
        print!("{}", p.dump());
    }
    (ok, compiled.program)
}

pub(crate) fn load_program(path: &Path, object: Option<String>) -> Result<Program> {
    let text = read_model(path)?;
    let name = path.display().to_string();
    let (ok, program) = check_text(&name, &text, object, false, false);
    match program {
        Some(p) if ok => Ok(p),
        _ => bail!("`{name}` has errors"),
    }
}

/// Parses a comma-separated list of whole numbers from `lo` to `hi`, each `what` (`--mesh 6,7,8`).
fn whole_numbers(list: &str, flag: &str, what: &str, lo: u32, hi: u32) -> Result<Vec<u32>> {
    list.split(',')
        .map(|v| match v.trim().parse::<u32>() {
            Ok(n) if (lo..=hi).contains(&n) => Ok(n),
            _ => Err(anyhow!("{flag}: `{v}` is not {what} from {lo} to {hi}")),
        })
        .collect()
}

/// Parses `1,2.5,-3` (the `-a` list). An empty string is an empty list.
pub(crate) fn parse_list(s: &str, flag: &str) -> Result<Vec<f64>> {
    if s.trim().is_empty() {
        return Ok(Vec::new());
    }
    s.split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| anyhow!("{flag}: `{v}` is not a number (expected a comma-separated list such as 1,0.5,2)"))
        })
        .collect()
}

/// Reads whitespace-separated numbers into `out`. Blank lines and lines starting with `#` yield `Ok(false)`;
/// a bad number yields its 1-based column.
fn parse_point(line: &str, out: &mut Vec<f64>) -> Result<bool, usize> {
    let t = line.trim_start();
    if t.is_empty() || t.starts_with('#') {
        return Ok(false);
    }
    let mut col = 0;
    for word in line.split_inclusive(char::is_whitespace) {
        let w = word.trim_end();
        if !w.is_empty() {
            let v = w
                .parse::<f64>()
                .map_err(|_| line[..col].chars().count() + 1)?;
            out.push(v);
        }
        col += word.len();
    }
    Ok(true)
}

fn bench(
    name: &str,
    text: &str,
    options: &Options,
    points: usize,
    runs: usize,
) -> Result<ExitCode> {
    let mut times = Vec::with_capacity(runs);
    let mut program = None;
    for _ in 0..runs {
        let t = Instant::now();
        let c = hyperfun::compile(text, options);
        times.push(t.elapsed().as_secs_f64() * 1e3);
        program = c.program;
    }
    let Some(program) = program else {
        let c = hyperfun::compile(text, options);
        eprint!("{}", diag::render(name, text, &c.diagnostics));
        bail!("`{name}` has errors");
    };
    times.sort_by(f64::total_cmp);
    let parse_ms = times[times.len() / 2];

    let t = Instant::now();
    let tape = Tape::new(&program, &EvalOptions::default());
    let tape_ms = t.elapsed().as_secs_f64() * 1e3;
    let mut ev = Evaluator::new(&tape);
    // A fixed pseudo-random cloud in [-2, 2]^3: the same work on every run.
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    let cloud: Vec<[f64; 3]> = (0..points).map(|_| [next(), next(), next()]).collect();
    let mut out = vec![0.0; points];
    let t = Instant::now();
    ev.eval_batch(&cloud, &mut out);
    let eval_s = t.elapsed().as_secs_f64();
    let checksum: f64 = out.iter().filter(|v| v.is_finite()).sum();

    println!("model            {name} (object `{}`)", program.root().name);
    println!("parse + sema     {parse_ms:.3} ms (median of {runs})");
    println!(
        "tape             {} instructions, built in {tape_ms:.3} ms",
        tape.len()
    );
    println!(
        "eval             {points} points in {eval_s:.3} s on one thread ({:.1} ns/point; checksum {checksum:.6e})",
        eval_s * 1e9 / points.max(1) as f64
    );
    // What `render` and the IDE compute for a model without a box (goal: 50 ms for an example).
    let within = crate::scene::directives(text)
        .ok()
        .and_then(|d| d.bbox)
        .unwrap_or_default();
    let t = Instant::now();
    let b = crate::eval::bounds::of(&program, &[], &within);
    let bounds_ms = t.elapsed().as_secs_f64() * 1e3;
    println!(
        "bounds           {bounds_ms:.1} ms ({})",
        b.map_or("no solid found".to_string(), |b| format!("{b:?}"))
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every argument of every subcommand says what it is (the help of `hypercast render --help` left
    /// nine flags and the file without a word).
    #[test]
    fn every_argument_has_help() {
        use clap::CommandFactory;
        fn walk(c: &clap::Command, path: &str, missing: &mut Vec<String>) {
            for a in c.get_arguments() {
                let id = a.get_id().as_str();
                if id != "help" && id != "version" && a.get_help().is_none() {
                    missing.push(format!("{path} {id}"));
                }
            }
            for sub in c.get_subcommands() {
                walk(sub, &format!("{path} {}", sub.get_name()), missing);
            }
        }
        let cli = Cli::command();
        let mut missing = Vec::new();
        walk(&cli, "hypercast", &mut missing);
        assert!(missing.is_empty(), "without help: {missing:?}");
        // Subcommands too, and the examples at the end of `hypercast --help`.
        assert!(cli.get_subcommands().all(|s| s.get_about().is_some()));
        let help = cli.clone().render_help().to_string();
        assert!(
            help.contains("Examples:") && help.contains("hypercast render"),
            "{help}"
        );
    }

    #[test]
    fn points_and_lists() {
        let mut p = Vec::new();
        assert_eq!(parse_point("1 2.5\t-3", &mut p), Ok(true));
        assert_eq!(p, vec![1.0, 2.5, -3.0]);
        p.clear();
        assert_eq!(parse_point("   ", &mut p), Ok(false));
        assert_eq!(parse_point("1 zz 3", &mut p), Err(3));
        assert_eq!(parse_list("1, 2,3", "-a").unwrap(), vec![1.0, 2.0, 3.0]);
        assert!(parse_list("1,,3", "-a").is_err());
    }
}
