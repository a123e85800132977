//! `hypercast render`: settings from flags and the model's `-- @` directives, then a GPU or CPU render to
//! PNG, with optional depth (PFM) and statistics (JSON).

use super::{load_program, parse_list, read_model, RenderArgs};
use crate::codegen::wgsl;
use crate::cpu_render;
use crate::eval::{EvalOptions, Tape};
use crate::render::{self, Gpu, RenderError};
use crate::roots;
use crate::scene::{self, bbox_from, numbers, Camera, Light, Projection, Sampling, Settings};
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

/// The settings a render of `text` uses: flags first, then the model's directives, then defaults.
pub fn settings(args: &RenderArgs, text: &str) -> Result<Settings> {
    let file = args.file.display();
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
    let bbox = match &args.bbox {
        Some(b) => bbox_from(&numbers(b).map_err(|e| anyhow!("--bbox: {e}"))?)
            .map_err(|e| anyhow!("--bbox: {e}"))?,
        None => d.bbox.unwrap_or_default(),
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
    let mut camera = Camera::framing(&bbox);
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
    s.params = parse_list(args.params.as_deref().unwrap_or(""), "-a")?;
    s.loop_cap = args.loop_cap;
    Ok(s)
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

pub fn render(args: &RenderArgs) -> Result<ExitCode> {
    let text = read_model(&args.file)?;
    let s = settings(args, &text)?;
    let program = load_program(&args.file, args.object.clone())?;
    let name = args.file.display().to_string();
    if args.cpu {
        let tape = Tape::new(
            &program,
            &EvalOptions {
                loop_cap: s.loop_cap,
            },
        );
        let start = Instant::now();
        let f = cpu_render::render(&tape, &s, 4);
        let ms = start.elapsed().as_secs_f64() * 1e3;
        write_png(&args.output, s.width, s.height, &cpu_render::shade(&s, &f))?;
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
    let model = wgsl::generate(&program);
    // Exact mode's roots come first: a model that does not qualify is reported before any GPU work.
    let exact = if args.mode != "general" {
        let solver = roots::analyze(&program, &s.params).map_err(|e| {
            let lc = crate::hyperfun::diag::LineIndex::new(&text).line_col(&text, e.span.start);
            anyhow!(
                "{name}:{lc}: exact-root mode is not available: {}",
                e.reason
            )
        })?;
        Some(solver)
    } else {
        None
    };
    let gpu = Gpu::new()?;
    let start = Instant::now();
    let pipeline = match gpu.pipeline(&model) {
        Ok(p) => p,
        Err(RenderError::Shader(d)) => {
            eprint!("{}", crate::hyperfun::diag::render(&name, &text, &[*d]));
            bail!("`{name}` could not be compiled for the GPU");
        }
        Err(e) => return Err(e.into()),
    };
    let mut cpu_roots_ms = None;
    let words = match (&exact, args.mode.as_str()) {
        (Some(solver), "procedural") => Some(solver.pack(s.bbox.center()).ok_or_else(|| {
            anyhow!("{name}: the procedural solver takes polynomial leaves only (no soft objects), at most 1000 words of them; use --mode exact")
        })?),
        _ => None,
    };
    let t = exact.as_ref().filter(|_| words.is_none()).map(|solver| {
        let start = Instant::now();
        let t = roots::encode(&roots::depths(solver, &s));
        cpu_roots_ms = Some(start.elapsed().as_secs_f64() * 1e3);
        t
    });
    let draw = |frames: u32| match (&t, &words) {
        (Some(t), _) => gpu.render_exact(&pipeline, &s, t, frames),
        (None, Some(w)) => gpu.render_procedural(&pipeline, &s, w, frames),
        (None, None) => gpu.render(&pipeline, &s, frames),
    };
    // The first frame includes the driver's shader compilation (llvmpipe compiles at the first draw).
    let first = draw(1)?;
    let compile_ms = start.elapsed().as_secs_f64() * 1e3 - cpu_roots_ms.unwrap_or(0.0);
    let frame = if args.frames > 0 {
        draw(args.frames)?
    } else {
        first
    };
    write_png(&args.output, s.width, s.height, &frame.rgba)?;
    if let Some(d) = &args.depth {
        write_pfm(d, s.width, s.height, &frame.depth)?;
    }
    let hits = frame.count(render::HIT);
    let nan = frame.count(render::NON_FINITE);
    let capped = frame.count(render::LOOP_CAP);
    if capped > 0 {
        eprintln!("warning: {name}: on {capped} pixels a while loop ran past {} iterations (shown in magenta)", s.loop_cap);
    }
    if let Some(path) = &args.stats {
        let roots = cpu_roots_ms.map_or(String::new(), |ms| {
            format!("  \"cpu_roots_ms\": {ms:.3},\n")
        });
        let json = format!(
            "{{\n  \"mode\": {},\n{roots}  \"adapter\": {},\n  \"backend\": {},\n  \"wgsl_bytes\": {},\n  \"compile_ms\": {:.3},\n  \"frame_ms\": {:.3},\n  \"pixels\": {},\n  \"hits\": {hits},\n  \"nan_pixels\": {nan},\n  \"loop_cap_pixels\": {capped},\n  \"evals_per_pixel\": {:.3}\n}}\n",
            json_string(&args.mode),
            json_string(&gpu.info.name),
            json_string(&gpu.backend()),
            pipeline.wgsl_bytes,
            compile_ms,
            frame.median_frame_ms(),
            frame.rgba.len() / 4,
            frame.mean_evals(),
        );
        std::fs::write(path, json).with_context(|| format!("can't write `{}`", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}
