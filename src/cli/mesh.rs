//! `hypercast mesh`: a model's solid to a mesh file, its format from the output's extension.

use super::{load_program, parse_list, read_model};
use crate::mesh::{self, check, write::Format, Grid};
use crate::scene::{self, bbox_from, numbers};
use anyhow::{anyhow, bail, Context, Result};
use std::io::BufWriter;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(clap::Args, Debug, Clone)]
#[command(allow_negative_numbers = true)]
pub struct MeshArgs {
    /// The HyperFun model (.hf) to mesh.
    pub file: PathBuf,
    /// The mesh to write: .stl (binary), .obj, .ply (with the model's s[] colours when it has them)
    /// or .wrl (VRML 2, as hfp writes it).
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// The octree's depth: 2^N cells along the box's longest side (default 7; 2 to 12).
    #[arg(long, value_name = "N", conflicts_with = "cell",
          value_parser = clap::value_parser!(u32).range(2..=mesh::MAX_DEPTH as i64))]
    pub max_depth: Option<u32>,
    /// The finest cell's side, in model units, instead of --max-depth.
    #[arg(long, value_name = "SIZE")]
    pub cell: Option<f64>,
    /// hfp's iso value: the surface is F = V.
    #[arg(long, value_name = "V", default_value_t = 0.0)]
    pub iso: f64,
    /// The object to mesh (case-insensitive; default: my_model, else the file's first object).
    #[arg(long)]
    pub object: Option<String>,
    /// Values of the a[] array, comma separated.
    #[arg(short = 'a', long = "params", value_name = "V1,V2,...")]
    pub params: Option<String>,
    /// The box the mesh is cut by: xmin,ymin,zmin,xmax,ymax,zmax (or hfp's 1-, 2- and 3-value forms).
    /// Default: the model's `-- @bbox`, else the model's bounds with 2% to spare, else [-10,10]³.
    #[arg(long, allow_hyphen_values = true)]
    pub bbox: Option<String>,
}

pub fn run(args: &MeshArgs) -> Result<ExitCode> {
    let file = args.file.display().to_string();
    let format = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .and_then(Format::from_extension)
        .ok_or_else(|| {
            anyhow!(
                "-o {}: unknown mesh format (expected .stl, .obj, .ply or .wrl)",
                args.output.display()
            )
        })?;
    if !args.iso.is_finite() {
        bail!("--iso must be a finite number");
    }
    let text = read_model(&args.file)?;
    let program = load_program(&args.file, args.object.clone())?;
    let params = parse_list(args.params.as_deref().unwrap_or(""), "-a")?;
    let d = scene::directives(&text).map_err(|(line, e)| anyhow!("{file}:{line}:1: {e}"))?;
    let bbox = match &args.bbox {
        Some(b) => bbox_from(&numbers(b).map_err(|e| anyhow!("--bbox: {e}"))?)
            .map_err(|e| anyhow!("--bbox: {e}"))?,
        None => mesh::default_box(&program, &params, d.bbox),
    };
    if !(bbox.min.cmplt(bbox.max).all()) {
        bail!("the box is empty: every side must be longer than 0");
    }
    let grid = match args.cell {
        Some(c) if !(c.is_finite() && c > 0.0) => bail!("--cell must be a positive number"),
        Some(c) => Grid::with_cell(bbox, c).ok_or_else(|| {
            anyhow!(
                "--cell {c}: the box's longest side, {}, needs more than 2^{} cells",
                (bbox.max - bbox.min).max_element(),
                mesh::MAX_DEPTH
            )
        })?,
        None => Grid::new(bbox, args.max_depth.unwrap_or(mesh::DEFAULT_DEPTH)),
    };
    let options = mesh::Options {
        bbox,
        depth: grid.depth,
        iso: args.iso,
        params,
    };
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} octants")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(format!("meshing at depth {}", grid.depth));
    let start = Instant::now();
    let m = mesh::build(&program, &options, &|done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    });
    bar.finish_and_clear();
    let elapsed = start.elapsed();
    let out = std::fs::File::create(&args.output)
        .with_context(|| format!("can't write `{}`", args.output.display()))?;
    let mut w = BufWriter::new(out);
    mesh::write::write(&m, format, &mut w)
        .and_then(|()| std::io::Write::flush(&mut w))
        .with_context(|| format!("can't write `{}`", args.output.display()))?;
    let (line, sound) = check::summary(&m, elapsed.as_secs_f64());
    println!("{}: {line}", args.output.display());
    Ok(if sound {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
