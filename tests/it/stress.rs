//! The stability suite (`examples/stress/`): thin and tiny features, and F of extreme scale. Robust mode
//! must find every ray whose first inside run is at least its final length, no later than that length
//! past the run's start; general mode's misses on the same rays are its documented failures (printed,
//! and in docs/robust.md). The reference is F in f64 sampled at a thousandth of the pixel footprint
//! (`cpu_render::first_runs`).

use crate::common;
use hypercast::codegen::wgsl;
use hypercast::cpu_render;
use hypercast::eval::{EvalOptions, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::scene::{self, Mode, Settings};
use hypercast::shot;

fn settings(text: &str, size: u32) -> Settings {
    let bbox = scene::directives(text).unwrap().bbox;
    common::view(text, bbox.expect("stress models carry their box"), size)
}

#[test]
fn robust_mode_misses_no_run_of_its_final_length() {
    let gpus = common::gpus();
    if gpus.is_empty() {
        return;
    }
    let dir = common::examples_dir().join("stress");
    let files = common::hf_files(&dir);
    assert!(files.len() >= 15, "{}", files.len());
    let mut failures = Vec::new();
    let mut shell_general_misses = 0;
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        // Its reference walks 1,000 leaves' intervals at a thousandth of a pixel: two minutes of this
        // build's CPU. Folds are held to the unfolded run in tables.rs, and `bench --stability` checks
        // this model against its exact roots.
        if name == "deep_csg.hf" {
            continue;
        }
        let text = std::fs::read_to_string(path).unwrap();
        let program = compile(&text, &Options::default()).program.unwrap();
        let s = settings(&text, 64);
        let final_len = s.final_length();
        let step = final_len / 10.0;
        let tape = Tape::new(&program, &EvalOptions::default());
        let runs = cpu_render::first_runs(&tape, &program, &s, step);
        let model = wgsl::generate(&program);
        for (backend, gpu) in &gpus {
            let pipeline = gpu.pipeline(&model).unwrap();
            let frame = |mode| {
                shot::render_mode(gpu, &pipeline, &program, &s, mode, 1)
                    .unwrap_or_else(|e| panic!("{name} {mode:?} on {backend}: {e}"))
                    .frame
            };
            let (robust, general) = (frame(Mode::Robust), frame(Mode::General));
            let (mut long, mut general_misses, mut false_hits) = (0, 0, 0);
            for (k, run) in runs.iter().enumerate() {
                let (d, g) = (f64::from(robust.depth[k]), general.depth[k]);
                match run {
                    Some((a, b)) if b - a >= final_len => {
                        long += 1;
                        general_misses += usize::from(!g.is_finite());
                        // Found (a miss is +inf), and never behind the run's start by more than the final
                        // length (and rounding).
                        let late = d.is_nan() || d > a + final_len + 2.0 * step + 1e-5;
                        if late && failures.len() < 12 {
                            failures.push(format!(
                                "{name} on {backend}: pixel {k}: inside from {a} to {b}, robust depth {d}"
                            ));
                        }
                    }
                    None => false_hits += usize::from(d.is_finite()),
                    _ => {}
                }
            }
            eprintln!(
                "{name} on {backend}: {long} rays with an inside run of at least {final_len:.2e}; general mode missed {general_misses}; robust mode drew {false_hits} rays the reference misses; {:.1} interval evaluations per pixel",
                robust.mean_interval_evals()
            );
            assert!(long > 20, "{name}: the view shows too little of the model");
            if name == "shell.hf" {
                shell_general_misses = general_misses;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The suite is worth running: it holds what general mode's fixed steps miss.
    assert!(shell_general_misses > 0);
}
