//! Screenshots: a model drawn in one or more modes with the same settings, side by side, as a PNG that
//! records how it was made.
//!
//! The IDE's export and `hypercast render` both come through here, so an image exported from the IDE and
//! one rendered headless with the flags in its `hypercast:command` chunk are the same pixels.

use crate::ir::Program;
use crate::render::{Frame, Gpu, ModeData, ModelPipeline, RenderError};
use crate::roots;
use crate::scene::{Mode, Settings};
use crate::span::Span;
use std::time::Instant;

/// One mode's render.
#[derive(Clone, Debug)]
pub struct Pane {
    pub mode: Mode,
    pub frame: Frame,
    /// Exact mode's root finding on the CPU, before the GPU draws.
    pub cpu_roots_ms: Option<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum ShotError {
    /// The model can't be drawn in this mode; `span` is where the analysis gave up.
    #[error("{} mode is not available: {reason}", .mode.name())]
    Unavailable {
        mode: Mode,
        span: Span,
        reason: String,
    },
    #[error(transparent)]
    Render(#[from] RenderError),
}

/// Draws `frames` frames of `program` in `mode` (at least one; the last is returned).
pub fn render_mode(
    gpu: &Gpu,
    pipeline: &ModelPipeline,
    program: &Program,
    s: &Settings,
    mode: Mode,
    frames: u32,
) -> Result<Pane, ShotError> {
    let (frame, cpu_roots_ms) = match mode {
        Mode::General => (gpu.render(pipeline, s, frames)?, None),
        Mode::Robust => (
            gpu.render_mode(pipeline, s, mode, ModeData::None, frames)?,
            None,
        ),
        Mode::Exact | Mode::Procedural => {
            let solver =
                roots::analyze(program, &s.params).map_err(|e| ShotError::Unavailable {
                    mode,
                    span: e.span,
                    reason: e.reason,
                })?;
            if mode == Mode::Exact {
                // Timed like the GPU's frames: the median of as many runs, so that neither side
                // counts the first run's start-up (the thread pool, cold caches).
                let mut times = Vec::new();
                let mut t = Vec::new();
                for _ in 0..frames.max(1) {
                    let start = Instant::now();
                    t = roots::encode(&roots::depths(&solver, s));
                    times.push(start.elapsed().as_secs_f64() * 1e3);
                }
                let ms = crate::render::frame::median(times);
                let data = ModeData::PixelDepths(&t);
                (gpu.render_mode(pipeline, s, mode, data, frames)?, Some(ms))
            } else {
                let words = solver.pack(s.bbox.center()).ok_or_else(|| ShotError::Unavailable {
                    mode,
                    span: program.root().span,
                    reason: format!(
                        "the procedural solver takes polynomial leaves only (no soft objects), at most {} words of them; exact mode can draw it",
                        roots::solve::PROCEDURAL_WORDS
                    ),
                })?;
                let data = ModeData::Words(&words);
                (gpu.render_mode(pipeline, s, mode, data, frames)?, None)
            }
        }
    };
    Ok(Pane {
        mode,
        frame,
        cpu_roots_ms,
    })
}

/// Frames of one height placed left to right: width, height and RGBA rows from the top.
pub fn side_by_side(frames: &[&Frame]) -> (u32, u32, Vec<u8>) {
    let h = frames.iter().map(|f| f.height).max().unwrap_or(0);
    let w: u32 = frames.iter().map(|f| f.width).sum();
    let mut out = vec![0u8; (w * h * 4) as usize];
    let mut x0 = 0usize;
    for f in frames {
        let row = f.width as usize * 4;
        for y in 0..f.height as usize {
            let dst = (y * w as usize) * 4 + x0 * 4;
            out[dst..dst + row].copy_from_slice(&f.rgba[y * row..(y + 1) * row]);
        }
        x0 += f.width as usize;
    }
    (w, h, out)
}

/// The tEXt chunks of a screenshot of `panes` (left to right): the model, the modes, every setting, and
/// the command that renders the same image again. Panes with settings of their own (an unlinked camera, a
/// material) get one command each.
pub fn metadata(model: &str, panes: &[(Mode, &Settings)]) -> Vec<(String, String)> {
    let names: Vec<&str> = panes.iter().map(|(m, _)| m.name()).collect();
    let command = |modes: &str, s: &Settings| {
        let mut c = vec![
            "hypercast".to_string(),
            "render".into(),
            model.to_string(),
            format!("--panes={modes}"),
        ];
        c.extend(s.to_args());
        c.join(" ")
    };
    let mut out = vec![
        (
            "Software".to_string(),
            concat!("hypercast ", env!("CARGO_PKG_VERSION")).to_string(),
        ),
        ("Source".into(), model.to_string()),
        ("hypercast:modes".into(), names.join(",")),
    ];
    match panes {
        [(_, first), rest @ ..] if rest.iter().all(|(_, s)| s == first) => {
            out.push(("hypercast:settings".into(), first.to_args().join(" ")));
            out.push(("hypercast:command".into(), command(&names.join(","), first)));
        }
        _ => {
            for (k, (m, s)) in panes.iter().enumerate() {
                out.push((format!("hypercast:command:{}", k + 1), command(m.name(), s)));
            }
        }
    }
    out
}

/// An RGBA PNG with tEXt chunks.
pub fn encode_png(
    w: u32,
    h: u32,
    rgba: &[u8],
    text: &[(String, String)],
) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        for (k, v) in text {
            enc.add_text_chunk(k.clone(), v.clone())?;
        }
        let mut writer = enc.write_header()?;
        writer.write_image_data(rgba)?;
        writer.finish()?;
    }
    Ok(out)
}

/// The tEXt chunks of a PNG, in order.
pub fn read_png_text(bytes: &[u8]) -> Result<Vec<(String, String)>, png::DecodingError> {
    let reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info()?;
    Ok(reader
        .info()
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(w: u32, h: u32, v: u8) -> Frame {
        Frame {
            width: w,
            height: h,
            rgba: vec![v; (w * h * 4) as usize],
            depth: vec![f32::INFINITY; (w * h) as usize],
            evals: vec![0; (w * h) as usize],
            interval_evals: vec![0; (w * h) as usize],
            flags: vec![0; (w * h) as usize],
            frame_ms: vec![1.0],
            gpu_ms: Vec::new(),
            reshaded_ms: None,
            traced: None,
        }
    }

    #[test]
    fn panes_go_left_to_right() {
        let (a, b) = (frame(2, 2, 10), frame(3, 2, 20));
        let (w, h, px) = side_by_side(&[&a, &b]);
        assert_eq!((w, h), (5, 2));
        let at = |x: usize, y: usize| px[(y * 5 + x) * 4];
        assert_eq!([at(0, 0), at(1, 1), at(2, 0), at(4, 1)], [10, 10, 20, 20]);
    }

    #[test]
    fn text_chunks_survive_the_round_trip() {
        let text = vec![
            ("Source".to_string(), "m.hf".to_string()),
            ("hypercast:modes".to_string(), "general,exact".to_string()),
        ];
        let png = encode_png(1, 1, &[1, 2, 3, 4], &text).unwrap();
        assert_eq!(read_png_text(&png).unwrap(), text);
        let img = image::load_from_memory(&png).unwrap().to_rgba8();
        assert_eq!(img.as_raw(), &[1, 2, 3, 4]);
    }
}
