//! The reference image of a model at one camera and size, and its cache.
//!
//! Where the model is a CSG of polynomials, the reference is its exact roots (f64, on the CPU); else
//! it is the f64 CPU renderer sampling at 1/16 of the finest interval any setting sweeps, followed by
//! bisection ([`crate::cpu_render::reference`]). Normals are central differences in f64 with a step a
//! thousand times smaller than the GPU's, so that they are F's own gradient to many digits.
//!
//! A reference is costly and depends only on the model's text and settings, so it is kept in the
//! cache folder under a hash of both, in a small binary file of our own; a file that doesn't read back
//! whole is computed again.

use super::{Model, INTERVALS};
use crate::accuracy::Image;
use crate::cpu_render;
use crate::eval::{EvalOptions, Tape};
use crate::scene::{Sampling, Settings};
use glam::DVec3;
use std::path::Path;
use std::time::Instant;

/// The sampling of the CPU reference, in intervals per box diagonal: 16 times the finest swept.
pub const INTERVALS_PER_DIAGONAL: u32 = 16 * INTERVALS[INTERVALS.len() - 1];

/// The reference's normals' central-difference step, relative to the box diagonal.
const NORMAL_STEP: f64 = 1e-6;

/// A bump whenever what a reference holds or how it is made changes: old files are then not read.
const VERSION: u64 = 1;

#[derive(Clone, Debug)]
pub struct Reference {
    /// `exact` or `cpu`.
    pub kind: String,
    /// How long it took to compute (when it was computed, for a cached one).
    pub ms: f64,
    pub image: RefImage,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RefImage {
    pub depth: Vec<f64>,
    pub normals: Vec<DVec3>,
}

impl RefImage {
    pub fn image(&self) -> Image<'_> {
        Image {
            depth: &self.depth,
            normals: &self.normals,
        }
    }
}

/// The settings a reference is made with: the model's, with the reference's normal step.
fn settings(s: &Settings) -> Settings {
    Settings {
        normal_eps: Some(s.bbox.diagonal() * NORMAL_STEP),
        sampling: Sampling::Steps(INTERVALS_PER_DIAGONAL),
        ..s.clone()
    }
}

/// Computes the reference of `model`.
pub fn compute(model: &Model) -> Reference {
    let s = settings(&model.settings);
    let start = Instant::now();
    let tape = Tape::new(
        model.program,
        &EvalOptions {
            loop_cap: s.loop_cap,
        },
    );
    let (kind, f) = match crate::roots::analyze(model.program, &s.params) {
        Ok(solver) => (
            "exact",
            cpu_render::at_hits(&tape, &s, &crate::roots::depths(&solver, &s)),
        ),
        Err(_) => (
            "cpu",
            cpu_render::reference(&tape, model.program, &s, s.step()),
        ),
    };
    Reference {
        kind: kind.into(),
        ms: start.elapsed().as_secs_f64() * 1e3,
        image: RefImage {
            depth: f.depth,
            normals: f.normals,
        },
    }
}

/// The reference of `model`, from `cache` where it holds one, else computed (and stored there; a
/// cache that can't be written is only a slower next run).
pub fn get(model: &Model, cache: Option<&Path>) -> Reference {
    let Some(dir) = cache else {
        return compute(model);
    };
    let s = &model.settings;
    let path = dir.join(format!(
        "{}-{}x{}-{:016x}.ref",
        model.name,
        s.width,
        s.height,
        key(model)
    ));
    let n = (s.width * s.height) as usize;
    if let Some(r) = std::fs::read(&path).ok().and_then(|b| decode(&b, n)) {
        return r;
    }
    let r = compute(model);
    if std::fs::create_dir_all(dir).is_ok() {
        let _ = std::fs::write(&path, encode(&r));
    }
    r
}

/// FNV-1a over the model's text and every setting: stable across runs and Rust versions, unlike the
/// standard library's hasher.
fn key(model: &Model) -> u64 {
    let mut text = format!("{VERSION}\n{}\n", model.text);
    text.push_str(&settings(&model.settings).to_args().join(" "));
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

const MAGIC: &[u8; 8] = b"HCREF01\n";

fn encode(r: &Reference) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    out.extend((r.kind.len() as u32).to_le_bytes());
    out.extend(r.kind.as_bytes());
    out.extend(r.ms.to_le_bytes());
    for (d, n) in r.image.depth.iter().zip(&r.image.normals) {
        for v in [*d, n.x, n.y, n.z] {
            out.extend(v.to_le_bytes());
        }
    }
    out
}

/// A cached reference of `n` pixels, or `None` for anything else.
fn decode(b: &[u8], n: usize) -> Option<Reference> {
    let rest = b.strip_prefix(MAGIC)?;
    let len = u32::from_le_bytes(rest.get(..4)?.try_into().ok()?) as usize;
    let kind = std::str::from_utf8(rest.get(4..4 + len)?).ok()?.to_string();
    let rest = rest.get(4 + len..)?;
    let ms = f64::from_le_bytes(rest.get(..8)?.try_into().ok()?);
    let words: Vec<f64> = rest
        .get(8..)?
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap_or_default()))
        .collect();
    if words.len() != 4 * n || rest.len() != 8 + 32 * n {
        return None;
    }
    let depth = words.chunks_exact(4).map(|w| w[0]).collect();
    let normals = words
        .chunks_exact(4)
        .map(|w| DVec3::new(w[1], w[2], w[3]))
        .collect();
    Some(Reference {
        kind,
        ms,
        image: RefImage { depth, normals },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cached_reference_reads_back_whole_and_nothing_else_does() {
        let r = Reference {
            kind: "cpu".into(),
            ms: 12.5,
            image: RefImage {
                depth: vec![1.0, f64::INFINITY, 0.25],
                normals: vec![DVec3::X, DVec3::ZERO, DVec3::new(0.0, 0.6, 0.8)],
            },
        };
        let b = encode(&r);
        let back = decode(&b, 3).unwrap();
        assert_eq!((back.kind.as_str(), back.ms), ("cpu", 12.5));
        assert_eq!(back.image, r.image);
        // Another size, a cut file, another format.
        assert!(decode(&b, 4).is_none());
        assert!(decode(&b[..b.len() - 1], 3).is_none());
        assert!(decode(b"HCREF00\n", 0).is_none());
    }
}
