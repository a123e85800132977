//! Any text through the whole front end and, when it compiles, the evaluator:
//! `cargo fuzz run compile` (from the project root; needs cargo-fuzz and a nightly toolchain).
#![no_main]

use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let compiled = compile(text, &Options::default());
    for d in &compiled.diagnostics {
        assert!(d.span.end as usize <= text.len());
        assert!(text.is_char_boundary(d.span.start as usize));
    }
    assert_eq!(compiled.program.is_some(), !compiled.has_errors());
    if let Some(p) = compiled.program {
        let tape = Tape::new(&p, &EvalOptions { loop_cap: 1000 });
        let mut ev = Evaluator::new(&tape);
        let _ = ev.eval(&[0.25, -0.5, 0.75]);
    }
});
