//! `hypercast render`: settings from flags and the model's `-- @` directives, then a GPU or CPU render to
//! PNG, with optional depth (PFM) and statistics (JSON).

use super::{load_program, parse_list, read_model, RenderArgs};
use crate::codegen::wgsl;
use crate::cpu_render;
use crate::eval::{bounds, EvalOptions, Tape};
use crate::ir::morph;
use crate::ir::Program;
use crate::render::{self, Gpu, RenderError};
use crate::roots;
use crate::scene::{
    self, bbox_from, numbers, Aabb, Camera, Light, Mode, Projection, Sampling, Settings,
};
use crate::shot;
use crate::texture::Texture;
use anyhow::{anyhow, bail, Context, Result};
use glam::DVec3;
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

fn vec3(s: &str, flag: &str) -> Result<DVec3> {
    let v = numbers(s).map_err(|e| anyhow!("--{flag}: {e}"))?;
    match v[..] {
        [x, y, z] => Ok(DVec3::new(x, y, z)),
        _ => bail!("--{flag}: expected three numbers x,y,z, found {}", v.len()),
    }
}

fn light(s: &str, flag: &str, default: Light) -> Result<Light> {
    let v = numbers(s).map_err(|e| anyhow!("--{flag}: {e}"))?;
    match v[..] {
        [x, y, z] => Ok(Light {
            position: DVec3::new(x, y, z),
            ..default
        }),
        [x, y, z, r, g, b] => Ok(Light {
            position: DVec3::new(x, y, z),
            color: DVec3::new(r, g, b),
        }),
        _ => bail!("--{flag}: expected x,y,z or x,y,z,r,g,b"),
    }
}

fn positive(v: Option<f64>, flag: &str) -> Result<Option<f64>> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => {
            bail!("--{flag} must be a positive number, not {x}")
        }
        v => Ok(v),
    }
}

/// The settings a render of `text` uses: flags first, then the model's directives, then defaults. The
/// default box is the bounds of `program` (with the `-a` values) within hfp's [-10,10]³, where it has
/// any; without a program, or where the intervals find no solid, it is hfp's box.
pub fn settings(args: &RenderArgs, text: &str, program: Option<&Program>) -> Result<Settings> {
    let file = args.file.display();
    let params = parse_list(args.params.as_deref().unwrap_or(""), "-a")?;
    let d = scene::directives(text).map_err(|(line, e)| anyhow!("{file}:{line}:1: {e}"))?;
    let (w, h) = args
        .size
        .split_once(['x', 'X'])
        .and_then(|(w, h)| Some((w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?)))
        .ok_or_else(|| {
            anyhow!(
                "--size: expected WIDTHxHEIGHT such as 512x512, found `{}`",
                args.size
            )
        })?;
    if w == 0 || h == 0 || w > render::MAX_SIZE || h > render::MAX_SIZE {
        bail!(
            "--size: each side must be 1 to {}, found {w}x{h}",
            render::MAX_SIZE
        );
    }
    // The model's bounds, where neither the flags nor the model give a box.
    let auto = match (&args.bbox, d.bbox, program) {
        (None, None, Some(p)) => bounds::of(p, &params, &Aabb::default()).map(|b| (p, b)),
        _ => None,
    };
    let bbox = match &args.bbox {
        Some(b) => bbox_from(&numbers(b).map_err(|e| anyhow!("--bbox: {e}"))?)
            .map_err(|e| anyhow!("--bbox: {e}"))?,
        None => d.bbox.or(auto.map(|(_, b)| b)).unwrap_or_default(),
    };
    let fov = positive(args.fov, "fov")?;
    if fov.is_some_and(|f| f >= 179.0) {
        bail!("--fov must be below 179 degrees");
    }
    let projection = match (positive(args.ortho, "ortho")?, fov) {
        (Some(h), _) => Projection::Ortho(h),
        (None, Some(f)) => Projection::Perspective(f),
        (None, None) => Projection::Perspective(35.0),
    };
    let mut camera = match auto {
        Some((p, b)) => bounds::framing(p, &params, &b),
        None => Camera::framing(&bbox),
    };
    camera.projection = projection;
    if let Some((az, el, dist)) = d.orbit {
        camera = Camera::orbit(bbox.center(), az, el, dist, projection);
    }
    if let Some(o) = &args.orbit {
        let v = numbers(o).map_err(|e| anyhow!("--orbit: {e}"))?;
        let [az, el, dist] = v[..] else {
            bail!("--orbit: expected azimuth,elevation,distance");
        };
        if dist <= 0.0 {
            bail!("--orbit: the distance must be positive");
        }
        camera = Camera::orbit(bbox.center(), az, el, dist, projection);
    }
    if let Some(e) = &args.eye {
        camera.eye = vec3(e, "eye")?;
    }
    if let Some(t) = &args.target {
        camera.target = vec3(t, "target")?;
    }
    if let Some(u) = &args.up {
        camera.up = vec3(u, "up")?;
    }
    let b = camera.target - camera.eye;
    if b.length() < 1e-12 || b.cross(camera.up).length() < 1e-12 * b.length() * camera.up.length() {
        bail!("the camera is degenerate: the eye must differ from the target, and `up` must not be parallel to the view");
    }
    let mut s = Settings::new(w, h, bbox, camera);
    if let Some(n) = args.steps {
        if n == 0 {
            bail!("--steps must be at least 1");
        }
        s.sampling = Sampling::Steps(n);
    }
    if let Some(l) = positive(args.step, "step")? {
        s.sampling = Sampling::Length(l);
    }
    if let Some(n) = args.newton {
        s.newton_iterations = n;
    }
    if let Some(t) = positive(args.tol, "tol")? {
        s.tolerance = t;
    }
    s.normal_eps = positive(args.eps, "eps")?;
    s.final_length = positive(args.final_length, "final-length")?;
    s.prune = args.prune == "on";
    if let Some(bg) = &args.background {
        s.background = vec3(bg, "background")?;
    }
    s.transparent = args.transparent;
    if let Some(l) = &args.light0 {
        s.lights[0] = light(l, "light0", s.lights[0])?;
    }
    if let Some(l) = &args.light1 {
        s.lights[1] = light(l, "light1", s.lights[1])?;
    }
    if let Some(c) = &args.color {
        s.material.color = vec3(c, "color")?;
    }
    for (v, slot, flag) in [
        (args.ambient, &mut s.material.ambient, "ambient"),
        (args.diffuse, &mut s.material.diffuse, "diffuse"),
        (args.specular, &mut s.material.specular, "specular"),
        (args.shininess, &mut s.material.shininess, "shininess"),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v >= 0.0) {
                bail!("--{flag} must be a non-negative number");
            }
            *slot = v;
        }
    }
    if let Some(name) = &args.texture {
        let mut t = Texture::parse(name).map_err(|e| anyhow!("--texture: {e}"))?;
        if let Some(p) = &args.texture_param {
            t.set_params(p)
                .map_err(|e| anyhow!("--texture-param: {e}"))?;
        }
        s.material.texture = t;
    }
    s.params = params;
    s.loop_cap = args.loop_cap;
    Ok(s)
}

/// `--panes`: modes, each with its own texture where it names one (`exact+marble:scale=2,turbulence=0.6`;
/// a `key=value` after a comma belongs to the pane before it).
fn parse_panes(list: &str) -> Result<Vec<(Mode, Option<Texture>)>> {
    let mut specs: Vec<String> = Vec::new();
    for item in list.split(',') {
        match specs.last_mut() {
            Some(last) if item.contains('=') && last.contains(':') => {
                last.push(',');
                last.push_str(item);
            }
            _ => specs.push(item.to_string()),
        }
    }
    specs
        .iter()
        .map(|spec| {
            let (mode, texture) = spec.split_once('+').unwrap_or((spec, ""));
            let m = Mode::parse(mode).ok_or_else(|| {
                let all: Vec<&str> = Mode::ALL.iter().map(|m| m.name()).collect();
                anyhow!(
                    "--panes: `{}` is not a mode ({})",
                    mode.trim(),
                    all.join(", ")
                )
            })?;
            let t = (!texture.is_empty())
                .then(|| Texture::parse(texture).map_err(|e| anyhow!("--panes: {e}")))
                .transpose()?;
            Ok((m, t))
        })
        .collect()
}

/// Writes a float32 PFM: "Pf", little-endian (negative scale), rows bottom to top.
pub fn write_pfm(path: &Path, w: u32, h: u32, depth: &[f32]) -> Result<()> {
    let mut out = format!("Pf\n{w} {h}\n-1.0\n").into_bytes();
    for row in depth.chunks(w as usize).rev() {
        for v in row {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    std::fs::write(path, out).with_context(|| format!("can't write `{}`", path.display()))
}

fn write_png(path: &Path, w: u32, h: u32, rgba: &[u8]) -> Result<()> {
    image::save_buffer(path, rgba, w, h, image::ExtendedColorType::Rgba8)
        .with_context(|| format!("can't write `{}`", path.display()))
}

fn json_string(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// `hypercast bench --modes`: each model rendered at `size`² in every mode, as `render` would with no
/// other flags, and a Markdown table of the median frame time and the evaluations per pixel, each mode
/// beside the first (the ratio of frame times).
/// A model's own settings (its box, camera and parameters, as `render` with no flags takes them) at
/// `size`×`size`, for the benchmarks.
pub fn model_settings(file: &Path, text: &str, program: &Program, size: u32) -> Result<Settings> {
    #[derive(clap::Parser)]
    struct Flags {
        #[command(flatten)]
        args: RenderArgs,
    }
    use clap::Parser as _;
    let size_flag = format!("{size}x{size}");
    let flags = Flags::try_parse_from([
        std::ffi::OsStr::new("bench"),
        file.as_os_str(),
        "-o".as_ref(),
        "-".as_ref(),
        "--size".as_ref(),
        size_flag.as_ref(),
    ])?;
    settings(&flags.args, text, Some(program))
}

/// A benchmark's model: its name as given and its file name, program, settings at `size`², and
/// pipeline.
fn bench_model(
    gpu: &Gpu,
    file: &Path,
    size: u32,
) -> Result<(String, String, Program, Settings, render::ModelPipeline)> {
    let name = file.display().to_string();
    let text = read_model(file)?;
    let program = load_program(file, None)?;
    let s = model_settings(file, &text, &program, size)?;
    let pipeline = gpu
        .pipeline(&wgsl::generate(&program))
        .map_err(|e| anyhow!("{name}: {e}"))?;
    let short = file
        .file_name()
        .map_or(name.clone(), |n| n.to_string_lossy().into_owned());
    Ok((name, short, program, s, pipeline))
}

/// `bench --textures`: per model, the plain frame and each texture's (median of `frames` after a
/// warm-up), and each one's shading pass alone (a reshade of the same trace).
pub fn bench_textures(files: &[std::path::PathBuf], size: u32, frames: u32) -> Result<ExitCode> {
    use crate::texture::TextureKind;
    let gpu = Gpu::new()?;
    println!("| model | texture | frame ms | / plain | shading pass ms |");
    println!("|---|---|---|---|---|");
    for file in files {
        let (name, short, _, s, pipeline) = bench_model(&gpu, file, size)?;
        // The warm-up frame compiles the passes.
        gpu.render(&pipeline, &s, 1)
            .map_err(|e| anyhow!("{name}: {e}"))?;
        let mut plain_ms = None;
        for kind in TextureKind::ALL {
            let mut t = s.clone();
            t.material.texture = Texture::of(kind);
            let frame = gpu
                .render(&pipeline, &t, frames.max(1))
                .map_err(|e| anyhow!("{name}: {e}"))?;
            let ms = frame.median_frame_ms();
            let plain = *plain_ms.get_or_insert(ms);
            let mut shading: Vec<f64> = Vec::new();
            let mut last = frame;
            for _ in 0..frames.max(1) {
                last = gpu.reshade(last, &t).map_err(|e| anyhow!("{name}: {e}"))?;
                shading.extend(last.reshaded_ms);
            }
            shading.sort_by(f64::total_cmp);
            println!(
                "| {short} | {} | {ms:.1} | {:.2} | {:.2} |",
                kind.name(),
                ms / plain,
                shading[shading.len() / 2]
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `bench --modes`: each model rendered in each mode at each side, one Markdown row per model and side:
/// each mode's time, its evaluations per pixel and its ratio to the first mode. A mode with CPU work
/// (exact mode's roots) is timed in total, GPU frame plus CPU, and its GPU frame and GPU-only ratio are
/// given too: on a software adapter the two share the CPU, so only the GPU-only ratio says what a real GPU
/// would show.
pub fn bench(
    files: &[std::path::PathBuf],
    modes: &str,
    sides: &[u32],
    frames: u32,
) -> Result<ExitCode> {
    // Each a mode, with `:prune=on` or `:prune=off` after it (the tile pass; off by default).
    let methods = modes
        .split(',')
        .map(|m| {
            let (name, option) = m.trim().split_once(':').unwrap_or((m.trim(), ""));
            let mode =
                Mode::parse(name).ok_or_else(|| anyhow!("--modes: `{name}` is not a mode"))?;
            let prune = match option {
                "prune=on" => true,
                "" | "prune=off" => false,
                other => bail!("--modes: `{other}` is not a setting (`prune=off` or `prune=on`)"),
            };
            if prune && mode != Mode::General {
                bail!(
                    "--modes: `{}`: only general mode has the tile pass",
                    m.trim()
                );
            }
            Ok((mode, prune, m.trim().to_string()))
        })
        .collect::<Result<Vec<_>>>()?;
    let gpu = Gpu::new()?;
    let mut head = vec!["model".to_string()];
    if sides.len() > 1 {
        head.push("side".into());
    }
    // Interval evaluations are robust mode's, and the tile pass's.
    let intervals = |m: Mode, prune: bool| m == Mode::Robust || prune;
    let cpu_work = |m: Mode| m == Mode::Exact;
    let first = &methods[0].2;
    for (i, (m, prune, label)) in methods.iter().enumerate() {
        head.push(format!("{label} ms"));
        head.push(format!("{label} evals/px"));
        head.push("at hits".into());
        if intervals(*m, *prune) {
            head.push("of them interval".into());
        }
        if cpu_work(*m) {
            head.push(format!("{label} GPU ms"));
        }
        if i > 0 {
            head.push(format!("{label} / {first}"));
            if cpu_work(*m) {
                head.push(format!("{label} GPU / {first} GPU"));
            }
        }
    }
    println!("| {} |", head.join(" | "));
    println!("|{}", "---|".repeat(head.len()));
    for &side in sides {
        for file in files {
            let (name, short, program, s, pipeline) = bench_model(&gpu, file, side)?;
            let mut row = vec![short];
            if sides.len() > 1 {
                row.push(format!("{side}²"));
            }
            // The first mode's total and GPU times, the ratios' denominators.
            let mut base: Option<(f64, f64)> = None;
            for (m, prune, _) in &methods {
                let s = Settings {
                    prune: *prune,
                    ..s.clone()
                };
                let cells = 3
                    + usize::from(intervals(*m, *prune))
                    + usize::from(cpu_work(*m)) * (1 + usize::from(base.is_some()))
                    + usize::from(base.is_some());
                match shot::render_mode(&gpu, &pipeline, &program, &s, *m, frames.max(1)) {
                    Ok(p) => {
                        let gpu_ms = p.frame.median_frame_ms();
                        let ms = gpu_ms + p.cpu_roots_ms.unwrap_or(0.0);
                        row.push(format!("{ms:.1}"));
                        row.push(format!("{:.1}", p.frame.mean_evals()));
                        row.push(format!("{:.1}", p.frame.mean_hit_evals()));
                        if intervals(*m, *prune) {
                            row.push(format!("{:.1}", p.frame.mean_interval_evals()));
                        }
                        if cpu_work(*m) {
                            row.push(format!("{gpu_ms:.1}"));
                        }
                        match base {
                            None => base = Some((ms, gpu_ms)),
                            Some((f, g)) => {
                                row.push(format!("{:.2}", ms / f));
                                if cpu_work(*m) {
                                    row.push(format!("{:.2}", gpu_ms / g));
                                }
                            }
                        }
                    }
                    Err(e) => {
                        eprintln!("{name}: {} mode at {side}²: {e}", m.name());
                        row.extend(std::iter::repeat_n("–".to_string(), cells));
                        base.get_or_insert((f64::NAN, f64::NAN));
                    }
                }
            }
            println!("| {} |", row.join(" | "));
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// What a render draws: the model's text, the program (the model, or its blend with the `--morph`
/// target), the settings, and for a morph the entry of `settings.params` that holds its `t`.
pub struct Prepared {
    pub text: String,
    pub program: Program,
    pub settings: Settings,
    pub morph_slot: Option<usize>,
}

/// Reads, compiles and sets up what `args` ask for, the `--morph` target too. A morph's box is both
/// models' boxes (each as `render` would take it alone) unless `--bbox` is given, so that neither
/// leaves the frame at any time.
pub fn prepare(args: &RenderArgs) -> Result<Prepared> {
    let text = read_model(&args.file)?;
    let program = load_program(&args.file, args.object.clone())?;
    let Some(target) = &args.morph else {
        let settings = settings(args, &text, Some(&program))?;
        return Ok(Prepared {
            text,
            program,
            settings,
            morph_slot: None,
        });
    };
    let t = args.time.unwrap_or(0.5);
    if !(0.0..=1.0).contains(&t) {
        bail!("--time must be in [0, 1] (0 is the model, 1 the --morph target), not {t}");
    }
    let target_text = read_model(target)?;
    let target_program = load_program(target, None)?;
    let morph = morph::merge(&program, &target_program);
    let mut both = args.clone();
    // Each model's own view, which only a morph without --bbox needs (it may cost each model's
    // bounds).
    if args.bbox.is_none() {
        let own = settings(args, &text, Some(&program))?;
        let other = RenderArgs {
            file: target.clone(),
            ..args.clone()
        };
        let theirs = settings(&other, &target_text, Some(&target_program))?;
        let (lo, hi) = (
            own.bbox.min.min(theirs.bbox.min),
            own.bbox.max.max(theirs.bbox.max),
        );
        both.bbox = Some(format!(
            "{},{},{},{},{},{}",
            lo.x, lo.y, lo.z, hi.x, hi.y, hi.z
        ));
        // The model's `-- @camera orbit` angles, from as far as the farther of the two views, so that
        // the larger model fits too.
        let d = scene::directives(&text).unwrap_or_default();
        if let (Some((az, el, _)), None, None) = (d.orbit, &args.orbit, &args.eye) {
            let dist = |s: &Settings| (s.camera.eye - s.camera.target).length();
            both.orbit = Some(format!("{az},{el},{}", dist(&own).max(dist(&theirs))));
        }
    }
    let mut s = settings(&both, &text, Some(&morph.program))?;
    if morph.t_slot >= render::MAX_PARAMS {
        bail!(
            "--morph: the models read {} parameters, and a morph adds one; at most {} fit",
            morph.t_slot,
            render::MAX_PARAMS
        );
    }
    s.params = morph.params(&s.params, t);
    if let Some(spec) = &args.morph_texture {
        let g = Texture::parse(spec).map_err(|e| anyhow!("--morph-texture: {e}"))?;
        if g.kind.is_view() {
            bail!(
                "--morph-texture {}: a diagnostic view shows the frame as it is, and does not blend; give it with --texture",
                g.kind.name()
            );
        }
        s.material.target_texture = g;
    }
    s.material.target_weight = t;
    Ok(Prepared {
        text,
        settings: s,
        morph_slot: Some(morph.t_slot),
        program: morph.program,
    })
}

/// A mode's refusal at its place in the model's text.
fn located(name: &str, text: &str, e: shot::ShotError) -> anyhow::Error {
    match e {
        shot::ShotError::Unavailable { span, .. } => {
            let lc = crate::diag::LineIndex::new(text).line_col(text, span.start);
            anyhow!("{name}:{lc}: {e}")
        }
        e => e.into(),
    }
}

/// The panes `args` ask for (`--panes`, else `--mode`), each with its settings: its own texture, else
/// the command's. A mode the program can't be drawn in is refused here, before any GPU work.
pub fn panes(
    args: &RenderArgs,
    s: &Settings,
    program: &Program,
    morph: bool,
    name: &str,
    text: &str,
) -> Result<Vec<(Mode, Settings)>> {
    let spec = match &args.panes {
        Some(list) => parse_panes(list)?,
        None => vec![(Mode::parse(&args.mode).expect("clap checks the mode"), None)],
    };
    if s.prune && !spec.iter().any(|p| p.0 == Mode::General) {
        bail!("--prune on: only general mode has the tile pass, and nothing here is drawn in it");
    }
    for (m, _) in &spec {
        if !m.needs_roots() {
            continue;
        }
        if morph {
            bail!(
                "--morph: {} mode solves a CSG of polynomials, and a blend of two models is none; use general or robust mode",
                m.name()
            );
        }
        roots::analyze(program, &s.params).map_err(|e| {
            located(
                name,
                text,
                shot::ShotError::Unavailable {
                    mode: *m,
                    span: e.span,
                    reason: e.reason,
                },
            )
        })?;
    }
    Ok(spec
        .into_iter()
        .map(|(m, t)| {
            let mut ps = s.clone();
            if let Some(t) = t {
                ps.material.texture = t;
            }
            (m, ps)
        })
        .collect())
}

/// The program's pipeline, or its WGSL's error at its place in the model.
pub fn model_pipeline(
    gpu: &Gpu,
    program: &Program,
    name: &str,
    text: &str,
) -> Result<render::ModelPipeline> {
    match gpu.pipeline(&wgsl::generate(program)) {
        Ok(p) => Ok(p),
        Err(RenderError::Shader(d)) => {
            eprint!("{}", crate::diag::render(name, text, &[*d]));
            bail!("`{name}` could not be compiled for the GPU");
        }
        Err(e) => Err(e.into()),
    }
}

pub fn render(args: &RenderArgs) -> Result<ExitCode> {
    let Prepared {
        text,
        program,
        settings: s,
        morph_slot,
    } = prepare(args)?;
    let name = args.file.display().to_string();
    if args.cpu {
        if s.material.texture.kind.is_view() {
            bail!(
                "--texture {}: the diagnostic views are drawn by the GPU's shading pass only",
                s.material.texture.kind.name()
            );
        }
        let tape = Tape::new(
            &program,
            &EvalOptions {
                loop_cap: s.loop_cap,
            },
        );
        let start = Instant::now();
        let f = cpu_render::render(&tape, &s, 4);
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let colours = cpu_render::attributes(&tape, &s, &f);
        let rgba = cpu_render::shade(&s, &f, colours.as_deref());
        write_png(&args.output, s.width, s.height, &rgba)?;
        if let Some(d) = &args.depth {
            let depth: Vec<f32> = f.depth.iter().map(|&v| v as f32).collect();
            write_pfm(d, s.width, s.height, &depth)?;
        }
        let hits = f.depth.iter().filter(|d| d.is_finite()).count();
        eprintln!(
            "{name}: CPU reference, {}x{} in {ms:.0} ms, {hits} hits",
            s.width, s.height
        );
        return Ok(ExitCode::SUCCESS);
    }
    let (modes, pane_settings): (Vec<Mode>, Vec<Settings>) =
        panes(args, &s, &program, morph_slot.is_some(), &name, &text)?
            .into_iter()
            .unzip();
    let unavailable = |e| located(&name, &text, e);
    let gpu = Gpu::new()?;
    let start = Instant::now();
    let pipeline = model_pipeline(&gpu, &program, &name, &text)?;
    let mut panes = Vec::new();
    let mut compile_ms = Vec::new();
    for (&m, ps) in modes.iter().zip(&pane_settings) {
        // The first frame includes the driver's shader compilation (llvmpipe compiles at the first draw).
        let begin = Instant::now();
        let first = shot::render_mode(&gpu, &pipeline, &program, ps, m, 1).map_err(unavailable)?;
        let since = if panes.is_empty() { start } else { begin };
        compile_ms.push(since.elapsed().as_secs_f64() * 1e3 - first.cpu_roots_ms.unwrap_or(0.0));
        panes.push(if args.frames > 0 {
            shot::render_mode(&gpu, &pipeline, &program, ps, m, args.frames).map_err(unavailable)?
        } else {
            first
        });
    }
    let frames: Vec<&render::Frame> = panes.iter().map(|p| &p.frame).collect();
    let (w, h, rgba) = shot::side_by_side(&frames);
    let png = shot::encode_png(
        w,
        h,
        &rgba,
        &shot::metadata(
            &name,
            &modes
                .iter()
                .copied()
                .zip(&pane_settings)
                .collect::<Vec<_>>(),
        ),
    )
    .map_err(|e| anyhow!("can't encode the PNG: {e}"))?;
    std::fs::write(&args.output, png)
        .with_context(|| format!("can't write `{}`", args.output.display()))?;
    if let Some(d) = &args.depth {
        let depth: Vec<f32> = (0..h as usize)
            .flat_map(|y| {
                frames
                    .iter()
                    .flat_map(move |f| &f.depth[y * f.width as usize..(y + 1) * f.width as usize])
            })
            .copied()
            .collect();
        write_pfm(d, w, h, &depth)?;
    }
    let mut json = Vec::new();
    for (p, compile) in panes.iter().zip(&compile_ms) {
        let frame = &p.frame;
        let (hits, nan) = (frame.count(render::HIT), frame.count(render::NON_FINITE));
        let capped = frame.count(render::LOOP_CAP);
        if capped > 0 {
            eprintln!("warning: {name}: on {capped} pixels of the {} pane a while loop ran past {} iterations (shown in magenta)", p.mode.name(), s.loop_cap);
        }
        let robust_capped = frame.count(render::ROBUST_CAP);
        if robust_capped > 0 {
            eprintln!("note: {name}: on {robust_capped} pixels robust mode's walk ran out of segments and took the first one it could not prove empty as the hit");
        }
        let roots = p.cpu_roots_ms.map_or(String::new(), |ms| {
            format!("  \"cpu_roots_ms\": {ms:.3},\n")
        });
        json.push(format!(
            "{{\n  \"mode\": {},\n{roots}  \"adapter\": {},\n  \"backend\": {},\n  \"wgsl_bytes\": {},\n  \"compile_ms\": {compile:.3},\n  \"frame_ms\": {:.3},\n  \"pixels\": {},\n  \"hits\": {hits},\n  \"nan_pixels\": {nan},\n  \"loop_cap_pixels\": {capped},\n  \"robust_cap_pixels\": {robust_capped},\n  \"evals_per_pixel\": {:.3},\n  \"hit_evals_per_pixel\": {:.3},\n  \"interval_evals_per_pixel\": {:.3}\n}}",
            json_string(p.mode.name()),
            json_string(&gpu.info.name),
            json_string(&gpu.backend()),
            pipeline.wgsl_bytes,
            frame.median_frame_ms(),
            frame.rgba.len() / 4,
            frame.mean_evals(),
            frame.mean_hit_evals(),
            frame.mean_interval_evals(),
        ));
    }
    if let Some(path) = &args.stats {
        // One object for one mode (as before --panes existed), an array for several.
        let text = if json.len() == 1 {
            format!("{}\n", json[0])
        } else {
            format!("[\n{}\n]\n", json.join(",\n"))
        };
        std::fs::write(path, text).with_context(|| format!("can't write `{}`", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    /// A screenshot's `hypercast:settings` must give back exactly the settings it was rendered with.
    #[test]
    fn settings_survive_the_command_line() {
        let bbox = bbox_from(&[-1.5, -2.0, -0.25, 3.0, 2.0, 1.0 / 3.0]).unwrap();
        let camera = Camera::orbit(
            bbox.center(),
            37.3,
            -12.1,
            7.25,
            Projection::Perspective(41.0),
        );
        let mut want = Settings::new(96, 64, bbox, camera);
        want.sampling = Sampling::Length(0.0123);
        want.newton_iterations = 3;
        want.tolerance = 1e-5;
        want.normal_eps = Some(0.002);
        want.background = DVec3::new(0.1, 0.2, 0.3);
        want.transparent = true;
        want.lights[1].color = DVec3::new(0.5, 0.25, 0.0);
        want.material.color = DVec3::new(0.9, 0.1, 1.0 / 7.0);
        want.material.shininess = 12.5;
        want.params = vec![-1.5, 0.1, 2.0];
        want.loop_cap = 500;
        for projection in [Projection::Perspective(41.0), Projection::Ortho(2.5)] {
            want.camera.projection = projection;
            let mut argv = vec!["hypercast", "render", "m.hf", "-o", "m.png"]
                .into_iter()
                .map(String::from)
                .collect::<Vec<_>>();
            argv.extend(want.to_args());
            let cli = super::super::Cli::try_parse_from(&argv).unwrap();
            let Some(super::super::Command::Render(args)) = cli.command else {
                panic!("not a render command")
            };
            let got = settings(&args, "m(x[3], a[1]) { m = 1; }", None).unwrap();
            assert_eq!(got, want, "{argv:?}");
        }
    }
}
