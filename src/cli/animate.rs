//! `hypercast animate`: frames of a morph's time or of `a[]` entries swept over ranges, from one compiled
//! shader (each frame only sets uniforms), to numbered PNGs, a GIF or an APNG.

use super::render::{model_pipeline, panes, prepare, Prepared};
use super::RenderArgs;
use crate::render::Gpu;
use crate::shot;
use anyhow::{anyhow, bail, Context, Result};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct AnimateArgs {
    /// What `render` takes, with `-o` the frames' destination: a pattern such as `frames/%04d.png`
    /// (one PNG per frame, numbered from 0), `anim.gif`, or `anim.png` (an animated PNG). Each frame is
    /// drawn once (`--frames` is not read).
    #[command(flatten)]
    pub render: RenderArgs,
    /// What to animate, `NAME=FROM..TO`: `t` (the morph's time, 0..1 by default with --morph) or an
    /// entry of a[], `a1`, `a2`, ... (1-based). May be repeated.
    #[arg(long, value_name = "NAME=FROM..TO", allow_hyphen_values = true)]
    pub sweep: Vec<String>,
    /// How many frames; the first is at FROM and the last at TO.
    #[arg(long, default_value_t = 60, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub count: u32,
    /// Frames per second of a GIF or an APNG.
    #[arg(long, default_value_t = 24, value_parser = clap::value_parser!(u16).range(1..=100))]
    pub fps: u16,
}

/// What one `--sweep` animates.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Target {
    Time,
    /// A 0-based entry of `a`.
    Param(usize),
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Sweep {
    target: Target,
    from: f64,
    to: f64,
}

impl Sweep {
    fn at(&self, k: u32, count: u32) -> f64 {
        match count {
            1 => self.from,
            n => self.from + (self.to - self.from) * f64::from(k) / f64::from(n - 1),
        }
    }
}

fn parse_sweep(spec: &str) -> Result<Sweep> {
    let bad =
        || anyhow!("--sweep: expected NAME=FROM..TO such as `a1=0..2` or `t=0..1`, found `{spec}`");
    let (name, range) = spec.split_once('=').ok_or_else(bad)?;
    let (from, to) = range.split_once("..").ok_or_else(bad)?;
    let num = |v: &str| {
        v.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| anyhow!("--sweep {spec}: `{}` is not a number", v.trim()))
    };
    let target = match name.trim() {
        "t" => Target::Time,
        n => match n.strip_prefix('a').map(str::parse::<usize>) {
            Some(Ok(i)) if i >= 1 => Target::Param(i - 1),
            _ => {
                bail!("--sweep {spec}: `{n}` is neither `t` nor an entry of a[] (`a1`, `a2`, ...)")
            }
        },
    };
    Ok(Sweep {
        target,
        from: num(from)?,
        to: num(to)?,
    })
}

/// Where the frames go.
#[derive(Debug, PartialEq)]
enum Output {
    /// One PNG per frame, named by the pattern's `%d` or `%0Nd`.
    Numbered {
        before: String,
        width: usize,
        after: String,
    },
    Gif,
    Apng,
}

fn parse_output(path: &Path) -> Result<Output> {
    let text = path.to_string_lossy();
    if let Some(i) = text.find('%') {
        let rest = &text[i + 1..];
        let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
        let after = rest[digits.len()..].strip_prefix('d').ok_or_else(|| {
            anyhow!("-o {text}: a frame pattern holds `%d` or `%0Nd`, such as `frames/%04d.png`")
        })?;
        if after.contains('%') {
            bail!("-o {text}: a frame pattern holds one `%d`");
        }
        if !after.ends_with(".png") {
            bail!("-o {text}: numbered frames are PNGs; end the pattern with `.png`");
        }
        return Ok(Output::Numbered {
            before: text[..i].to_string(),
            width: digits.parse().unwrap_or(0).min(12),
            after: after.to_string(),
        });
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("gif") => Ok(Output::Gif),
        Some("png") => Ok(Output::Apng),
        _ => bail!("-o {text}: expected a frame pattern such as `frames/%04d.png`, a `.gif` or a `.png` (animated)"),
    }
}

/// Frame `k`'s file name from a numbered pattern.
fn numbered(before: &str, width: usize, after: &str, k: u32) -> PathBuf {
    PathBuf::from(format!("{before}{k:0width$}{after}"))
}

/// The GIF or APNG being written, a frame at a time.
enum Sink {
    Files {
        before: String,
        width: usize,
        after: String,
    },
    Gif(image::codecs::gif::GifEncoder<std::io::BufWriter<std::fs::File>>),
    Apng(png::Writer<std::io::BufWriter<std::fs::File>>),
}

pub fn run(args: &AnimateArgs) -> Result<ExitCode> {
    let r = &args.render;
    if r.cpu || r.depth.is_some() || r.stats.is_some() {
        bail!("animate draws images on the GPU only: --cpu, --depth and --stats are `render`'s");
    }
    let output = parse_output(&r.output)?;
    let mut sweeps = args
        .sweep
        .iter()
        .map(|s| parse_sweep(s))
        .collect::<Result<Vec<_>>>()?;
    let Prepared {
        text,
        program,
        settings: s,
        morph_slot,
    } = prepare(r)?;
    let name = r.file.display().to_string();
    let read = morph_slot.unwrap_or(program.root().a_dim as usize);
    for w in &sweeps {
        match w.target {
            Target::Time if morph_slot.is_none() => {
                bail!("--sweep t=..: only a morph has a time; give --morph B.hf")
            }
            Target::Time if !(0.0..=1.0).contains(&w.from) || !(0.0..=1.0).contains(&w.to) => {
                bail!("--sweep t=..: the morph's time runs from 0 to 1")
            }
            Target::Param(i) if i >= read => bail!(
                "--sweep a{}=..: `{name}` has {}",
                i + 1,
                match read {
                    0 => "no a[] entries".to_string(),
                    1 => "a[1] only".to_string(),
                    n => format!("a[1] to a[{n}] only"),
                }
            ),
            _ => {}
        }
    }
    if morph_slot.is_some() && r.time.is_none() && !sweeps.iter().any(|w| w.target == Target::Time)
    {
        sweeps.push(Sweep {
            target: Target::Time,
            from: 0.0,
            to: 1.0,
        });
    }
    if sweeps.is_empty() {
        bail!("nothing to animate: give --morph B.hf, or --sweep a1=FROM..TO");
    }
    let panes = panes(r, &s, &program, morph_slot.is_some(), &name, &text)?;
    let gpu = Gpu::new()?;
    let pipeline = model_pipeline(&gpu, &program, &name, &text)?;
    // A pattern's folder is made, as a user who names `frames/%04d.png` means it to be.
    if let Output::Numbered {
        before,
        width,
        after,
    } = &output
    {
        let first = numbered(before, *width, after, 0);
        if let Some(dir) = first.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("can't create `{}`", dir.display()))?;
        }
    }
    let (w, h) = (s.width * panes.len() as u32, s.height);
    let create = || {
        std::fs::File::create(&r.output)
            .map(std::io::BufWriter::new)
            .with_context(|| format!("can't write `{}`", r.output.display()))
    };
    let mut sink = match output {
        Output::Numbered {
            before,
            width,
            after,
        } => Sink::Files {
            before,
            width,
            after,
        },
        Output::Gif => {
            let mut g = image::codecs::gif::GifEncoder::new_with_speed(create()?, 10);
            g.set_repeat(image::codecs::gif::Repeat::Infinite)?;
            Sink::Gif(g)
        }
        Output::Apng => {
            let mut e = png::Encoder::new(create()?, w, h);
            e.set_color(png::ColorType::Rgba);
            e.set_depth(png::BitDepth::Eight);
            e.set_animated(args.count, 0)?;
            e.set_frame_delay(1, args.fps)?;
            Sink::Apng(e.write_header()?)
        }
    };
    let bar = indicatif::ProgressBar::new(u64::from(args.count));
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} frames {elapsed}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(name.clone());
    let base_params = s.params.clone();
    for k in 0..args.count {
        let mut params = base_params.clone();
        for w in &sweeps {
            let v = w.at(k, args.count);
            match (w.target, morph_slot) {
                (Target::Time, Some(slot)) => params[slot] = v,
                (Target::Param(i), _) => {
                    if params.len() <= i {
                        params.resize(i + 1, 0.0);
                    }
                    params[i] = v;
                }
                // Refused above: only a morph has a time.
                (Target::Time, None) => {}
            }
        }
        let mut drawn = Vec::new();
        for (m, ps) in &panes {
            let mut ps = crate::scene::Settings {
                params: params.clone(),
                ..ps.clone()
            };
            // The target's texture blends in with the time.
            if let Some(slot) = morph_slot {
                ps.material.target_weight = params[slot];
            }
            let pane = shot::render_mode(&gpu, &pipeline, &program, &ps, *m, 1)
                .map_err(|e| anyhow!("{name}: frame {k}: {e}"))?;
            drawn.push(pane.frame);
        }
        let frames: Vec<&crate::render::Frame> = drawn.iter().collect();
        let (_, _, rgba) = shot::side_by_side(&frames);
        match &mut sink {
            Sink::Files {
                before,
                width,
                after,
            } => {
                let path = numbered(before, *width, after, k);
                image::save_buffer(&path, &rgba, w, h, image::ExtendedColorType::Rgba8)
                    .with_context(|| format!("can't write `{}`", path.display()))?;
            }
            Sink::Gif(g) => {
                let img = image::RgbaImage::from_raw(w, h, rgba).expect("the frame's size");
                let delay = image::Delay::from_numer_denom_ms(1000, u32::from(args.fps));
                g.encode_frame(image::Frame::from_parts(img, 0, 0, delay))
                    .with_context(|| format!("can't write `{}`", r.output.display()))?;
            }
            Sink::Apng(a) => a
                .write_image_data(&rgba)
                .with_context(|| format!("can't write `{}`", r.output.display()))?,
        }
        bar.inc(1);
    }
    if let Sink::Apng(a) = sink {
        a.finish()
            .with_context(|| format!("can't write `{}`", r.output.display()))?;
    }
    bar.finish_and_clear();
    eprintln!(
        "{name}: {} frames of {w}x{h} to `{}`",
        args.count,
        r.output.display()
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweeps_and_outputs_parse_or_say_why_not() {
        let s = parse_sweep("a2=-1..3").unwrap();
        assert_eq!(s.target, Target::Param(1));
        assert_eq!((s.at(0, 5), s.at(2, 5), s.at(4, 5)), (-1.0, 1.0, 3.0));
        assert_eq!(parse_sweep("t=0..1").unwrap().at(0, 1), 0.0);
        for bad in ["a0=0..1", "b1=0..1", "a1=0-1", "a1", "a1=x..1", "a1=0..inf"] {
            assert!(parse_sweep(bad).is_err(), "{bad}");
        }
        assert_eq!(
            parse_output(Path::new("out/f%04d.png")).unwrap(),
            Output::Numbered {
                before: "out/f".into(),
                width: 4,
                after: ".png".into()
            }
        );
        assert_eq!(
            numbered("out/f", 4, ".png", 7),
            PathBuf::from("out/f0007.png")
        );
        assert_eq!(parse_output(Path::new("a.gif")).unwrap(), Output::Gif);
        assert_eq!(parse_output(Path::new("a.png")).unwrap(), Output::Apng);
        for bad in ["a.jpg", "f%4x.png", "f%d%d.png", "f%d.gif"] {
            assert!(parse_output(Path::new(bad)).is_err(), "{bad}");
        }
    }
}
