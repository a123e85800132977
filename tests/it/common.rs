//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses its own subset

use std::path::PathBuf;

/// `../shared` beside the project, if it is there. When `CI` is set and it is missing, the test fails;
/// elsewhere it is skipped with a message.
pub fn shared_dir() -> Option<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared");
    if dir.join("hyperfun").is_dir() {
        return Some(dir);
    }
    if std::env::var_os("CI").is_some() {
        panic!("../shared/hyperfun is missing, and CI is set: the corpus tests must run in CI");
    }
    eprintln!("skipped: ../shared/hyperfun is not here");
    None
}

pub fn examples_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples")
}

/// The `.hf` files of a directory, sorted by name.
pub fn hf_files(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hf"))
        .collect();
    v.sort();
    v
}

/// Both wgpu backends the project supports, opened. When `CI` is set a missing adapter fails the test;
/// elsewhere the backend is skipped with a message.
pub fn gpus() -> Vec<(&'static str, hypercast::render::Gpu)> {
    use hypercast::render::{Backend, Gpu};
    let mut out = Vec::new();
    for (name, b) in [("vulkan", Backend::Vulkan), ("gl", Backend::Gl)] {
        match Gpu::open(b) {
            Ok(g) => out.push((name, g)),
            Err(e) if std::env::var_os("CI").is_some() => panic!("{name}: {e}"),
            Err(e) => eprintln!("skipped the {name} backend: {e}"),
        }
    }
    out
}

/// The text of a PNG's tEXt chunk `key`; panics, listing the chunks, when there is none.
pub fn png_text(bytes: &[u8], key: &str) -> String {
    let text = hypercast::shot::read_png_text(bytes).expect("a readable PNG");
    text.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.clone())
        .unwrap_or_else(|| panic!("no {key} chunk in {text:?}"))
}

/// Compares `actual` with the snapshot file `tests/snapshots/{rel}`, or rewrites the file when
/// `UPDATE_SNAPSHOTS` is set (then review the diff). The one snapshot helper of every text snapshot.
pub fn snapshot(rel: &str, actual: &str) -> Result<(), String> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(rel);
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).unwrap();
        }
        std::fs::write(&path, actual).unwrap();
        return Ok(());
    }
    let expected = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "{rel}: no snapshot at {} ({e}); run with UPDATE_SNAPSHOTS=1",
            path.display()
        )
    })?;
    if expected != actual {
        return Err(format!(
            "{rel} differs from {}\n--- expected\n{expected}\n--- actual\n{actual}",
            path.display()
        ));
    }
    Ok(())
}

/// `n` points scattered uniformly over the cube [-half, half]³, the same for a seed on every machine.
pub fn scattered(n: usize, seed: u64, half: f64) -> Vec<[f64; 3]> {
    let mut state = seed;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * half
    };
    (0..n).map(|_| [next(), next(), next()]).collect()
}

/// A `size`² view of `bbox` as the model's text asks for it: its `-- @camera orbit`, else framing
/// the box.
pub fn view(text: &str, bbox: hypercast::scene::Aabb, size: u32) -> hypercast::scene::Settings {
    use hypercast::scene::{self, Camera, Settings};
    let d = scene::directives(text).unwrap();
    let mut camera = Camera::framing(&bbox);
    if let Some((az, el, dist)) = d.orbit {
        camera = Camera::orbit(bbox.center(), az, el, dist, camera.projection);
    }
    Settings::new(size, size, bbox, camera)
}

/// How two frames' depths differ: the pixels hit in one only, and the largest gap where both hit.
pub fn depth_gap(a: &[f32], b: &[f32]) -> (usize, f32) {
    let class = a
        .iter()
        .zip(b)
        .filter(|(x, y)| x.is_finite() != y.is_finite())
        .count();
    let worst = a
        .iter()
        .zip(b)
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0f32, f32::max);
    (class, worst)
}
