//! The tile pass (`shaders/tiles.wgsl`): general mode's rays start where intervals over 4×4-pixel tiles
//! proved them outside, and the image stays the image of the paper's plain walk.

use crate::common;
use hypercast::codegen::wgsl;
use hypercast::generate::{sphere_union, Join, Spelling};
use hypercast::hyperfun::{compile, Options};
use hypercast::render::Frame;
use hypercast::scene::{self, Mode, Settings};
use hypercast::shot;

/// A model's general-mode frames with the tile pass on and off, on one device.
fn both(gpu: &hypercast::render::Gpu, text: &str, size: u32) -> (Frame, Frame, Settings) {
    let c = compile(text, &Options::default());
    let program = c.program.expect("the model compiles");
    let bbox = scene::directives(text).unwrap().bbox.expect("a -- @bbox");
    let s = common::view(text, bbox, size);
    let pipeline = gpu.pipeline(&wgsl::generate(&program)).unwrap();
    let frame = |prune| {
        let s = Settings { prune, ..s.clone() };
        shot::render_mode(gpu, &pipeline, &program, &s, Mode::General, 1)
            .unwrap()
            .frame
    };
    (frame(true), frame(false), s)
}

fn total(evals: &[u32]) -> u64 {
    evals.iter().map(|&e| u64::from(e)).sum()
}

/// Without culled folds, F is the same function along every ray, and a pruned ray takes the plain
/// walk's samples from its last one known to be outside: the same depths, normals and colours, bit for
/// bit, for fewer evaluations, the tile pass's own counted in.
#[test]
fn the_tile_pass_leaves_the_image_as_it_was_for_fewer_evaluations() {
    let gpus = common::gpus();
    for name in ["torus", "cup", "rabbit", "flange"] {
        let text =
            std::fs::read_to_string(common::examples_dir().join(format!("{name}.hf"))).unwrap();
        for (backend, gpu) in &gpus {
            let (pruned, plain, _) = both(gpu, &text, 64);
            let hits = plain.depth.iter().filter(|d| d.is_finite()).count();
            assert!(hits > 64 * 64 / 10, "{name}: {hits} hits");
            assert!(pruned.depth == plain.depth, "{name} on {backend}: depths");
            assert!(pruned.rgba == plain.rgba, "{name} on {backend}: shading");
            let (a, b) = (total(&pruned.evals), total(&plain.evals));
            // At 64² a tile is an eighth of the image across; at 256² the torus takes a quarter.
            assert!(
                a * 5 < b * 4,
                "{name} on {backend}: {a} evaluations pruned, {b} plain"
            );
            // The tile pass's interval evaluations are reported, once per tile.
            let tiles = total(&pruned.interval_evals);
            assert!(
                tiles >= 64,
                "{name} on {backend}: {tiles} interval evaluations"
            );
            assert_eq!(total(&plain.interval_evals), 0);
        }
    }
}

/// A culled union's F differs along the ray with the stretch it was culled for, in value, not in sign:
/// the same pixels hit, at depths within Newton's reach.
#[test]
fn a_culled_union_hits_the_same_pixels_with_the_tile_pass() {
    let text = sphere_union(300, 0.3, 5, Join::Max, Spelling::Run);
    for (backend, gpu) in &common::gpus() {
        let (pruned, plain, s) = both(gpu, &text, 64);
        let hits = plain.depth.iter().filter(|d| d.is_finite()).count();
        assert!(hits > 64 * 64 / 10, "{hits} hits");
        let (class, worst) = common::depth_gap(&pruned.depth, &plain.depth);
        assert_eq!(class, 0, "on {backend}: pixels hit in one only");
        assert!(
            f64::from(worst) < 1e-3 * s.bbox.diagonal(),
            "on {backend}: depths {worst} apart"
        );
        assert!(total(&pruned.evals) < total(&plain.evals), "on {backend}");
    }
}
