//! `hypercast bench MODELS... -o DIR`: the speed-against-accuracy study ([`crate::study`]) with a
//! progress bar, and its files.

use super::render::model_settings;
use super::{load_program, read_model};
use crate::ir::Program;
use crate::render::{Gpu, MAX_SIZE};
use crate::study::{self, chart, report, Method, Model, Options, Progress};
use anyhow::{anyhow, bail, Context, Result};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Debug)]
pub struct Args<'a> {
    pub files: &'a [PathBuf],
    pub output: Option<&'a Path>,
    pub sizes: &'a str,
    pub methods: &'a str,
    pub frames: u32,
    pub stability: &'a [PathBuf],
    pub stability_size: u32,
}

/// A model read and compiled, with its name in the results.
struct Loaded {
    name: String,
    text: String,
    program: Program,
    file: PathBuf,
}

fn side(v: &str, flag: &str) -> Result<u32> {
    match v.trim().parse::<u32>() {
        Ok(n) if (1..=MAX_SIZE).contains(&n) => Ok(n),
        _ => bail!(
            "{flag}: `{}` is not an image side from 1 to {MAX_SIZE}",
            v.trim()
        ),
    }
}

/// Files as given, and the .hf files of folders (sorted).
fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut hf: Vec<PathBuf> = std::fs::read_dir(p)
                .with_context(|| format!("can't read the folder `{}`", p.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.extension().is_some_and(|x| x == "hf"))
                .collect();
            hf.sort();
            if hf.is_empty() {
                bail!("`{}` holds no .hf models", p.display());
            }
            out.extend(hf);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

fn load(files: &[PathBuf], names: &mut Vec<String>) -> Result<Vec<Loaded>> {
    files
        .iter()
        .map(|f| {
            let text = read_model(f)?;
            let program = load_program(f, None)?;
            let stem = f
                .file_stem()
                .map_or("model".into(), |s| s.to_string_lossy().into_owned());
            // Two files of one name in different folders stay apart in the results.
            let mut name = stem.clone();
            let mut k = 2;
            while names.contains(&name) {
                name = format!("{stem}-{k}");
                k += 1;
            }
            names.push(name.clone());
            Ok(Loaded {
                name,
                text,
                program,
                file: f.clone(),
            })
        })
        .collect()
}

pub fn run(a: &Args) -> Result<ExitCode> {
    let dir = a.output.ok_or_else(|| {
        anyhow!("bench: give the results' folder with -o DIR (or use --eval, --modes or --mesh)")
    })?;
    let sizes = a
        .sizes
        .split(',')
        .map(|v| side(v, "--sizes"))
        .collect::<Result<Vec<u32>>>()?;
    let stability_size = side(&a.stability_size.to_string(), "--stability-size")?;
    let methods = a
        .methods
        .split(',')
        .map(|m| {
            Method::parse(m).ok_or_else(|| {
                anyhow!(
                    "--methods: `{}` is not a method (general, robust, exact, procedural, cpu)",
                    m.trim()
                )
            })
        })
        .collect::<Result<Vec<Method>>>()?;
    if a.frames == 0 {
        bail!("--frames: at least one frame is timed");
    }
    // Every model is read and compiled before the GPU is opened: a broken one costs nothing.
    // The sweep and the stability suite name their models apart: a model may be in both.
    let models = load(a.files, &mut Vec::new())?;
    let stress = load(&expand(a.stability)?, &mut Vec::new())?;
    std::fs::create_dir_all(dir)
        .with_context(|| format!("can't make the folder `{}`", dir.display()))?;
    let gpu = Gpu::new()?;
    let machine = study::machine(&gpu);
    println!("{machine}");
    let options = Options {
        methods: methods.clone(),
        frames: a.frames,
        defaults_only: false,
        cache: Some(dir.join("cache")),
        extra: Vec::new(),
    };
    let stress_options = Options {
        defaults_only: true,
        ..options.clone()
    };
    // Every (model, settings, options) measured, in order.
    let mut plan: Vec<(&Loaded, u32, &Options)> = Vec::new();
    for &size in &sizes {
        plan.extend(models.iter().map(|m| (m, size, &options)));
    }
    plan.extend(stress.iter().map(|m| (m, stability_size, &stress_options)));
    let prepared = plan
        .iter()
        .map(|(m, size, o)| {
            let settings = model_settings(&m.file, &m.text, &m.program, *size)?;
            Ok((
                Model {
                    name: m.name.clone(),
                    text: &m.text,
                    program: &m.program,
                    settings,
                },
                *o,
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    let total: usize = prepared.iter().map(|(m, o)| study::steps(m, o)).sum();
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:48} [{bar:30}] {pos}/{len} {elapsed}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut rows = Vec::new();
    let mut stability_rows = Vec::new();
    let (mut main_skipped, mut stress_skipped) = (Vec::new(), Vec::new());
    for (model, o) in &prepared {
        let size = model.settings.width;
        let (r, s) = study::run_model(&gpu, model, o, &mut |p| {
            bar.set_message(match p {
                Progress::Reference => format!("{} {size}²: reference", model.name),
                Progress::Variant(v) => {
                    format!("{} {size}²: {} {}", model.name, v.method.name(), v.setting)
                }
            });
            bar.inc(1);
        })
        .map_err(|e| anyhow!("{}: {e}", model.name))?;
        if o.defaults_only {
            stability_rows.extend(r);
            stress_skipped.extend(s);
        } else {
            rows.extend(r);
            main_skipped.extend(s);
        }
    }
    bar.finish_and_clear();
    let main = report::Results {
        machine: machine.clone(),
        rows,
        skipped: main_skipped,
    };
    let stab = report::Results {
        machine,
        rows: stability_rows,
        skipped: stress_skipped,
    };
    let write = |name: &str, bytes: &[u8]| -> Result<PathBuf> {
        let path = dir.join(name);
        std::fs::write(&path, bytes)
            .with_context(|| format!("can't write `{}`", path.display()))?;
        Ok(path)
    };
    let mut written = Vec::new();
    // The results hold every row, the stability suite's too.
    let all = report::Results {
        machine: main.machine.clone(),
        rows: main.rows.iter().chain(&stab.rows).cloned().collect(),
        skipped: main.skipped.iter().chain(&stab.skipped).cloned().collect(),
    };
    written.push(write("results.csv", report::csv(&all.rows).as_bytes())?);
    written.push(write("results.json", report::json(&all).as_bytes())?);
    if !models.is_empty() {
        let size = if sizes.contains(&256) { 256 } else { sizes[0] };
        written.push(write(
            "table.md",
            report::table(&main, size, &methods).as_bytes(),
        )?);
    }
    for m in &models {
        for &size in &sizes {
            let curves = chart::curves(&main.rows, &m.name, size);
            let title = format!("{} at {size}×{size}", m.name);
            let pixels = size * size;
            let svg = chart::svg(&title, &curves, pixels).map_err(|e| anyhow!("chart: {e}"))?;
            written.push(write(&format!("{}-{size}.svg", m.name), svg.as_bytes())?);
            let (w, h, rgb) =
                chart::bitmap(&title, &curves, pixels).map_err(|e| anyhow!("chart: {e}"))?;
            let path = dir.join(format!("{}-{size}.png", m.name));
            image::save_buffer(&path, &rgb, w, h, image::ExtendedColorType::Rgb8)
                .with_context(|| format!("can't write `{}`", path.display()))?;
            written.push(path);
        }
    }
    if !stress.is_empty() {
        let about: Vec<(String, String)> = stress
            .iter()
            .map(|m| {
                let about = report::header(&m.text);
                let about = if about.is_empty() {
                    format!("`{}`, read in place", m.file.display())
                } else {
                    about
                };
                (m.name.clone(), about)
            })
            .collect();
        let text = report::stability(&stab, &about, &methods);
        written.push(write("stability.md", text.as_bytes())?);
    }
    for p in written {
        println!("wrote {}", p.display());
    }
    Ok(ExitCode::SUCCESS)
}
