//! The front end never panics, never hangs and always explains itself: 100,000 inputs from a fixed seed,
//! random token streams and mutated real models, each compiled (and evaluated, when it compiles).
//!
//! The parser's fuel counter panics in debug builds if it stops advancing, so a hang shows up here as a
//! failure rather than a stuck CI run. For longer runs there is a `cargo fuzz` target in `fuzz/`.

use crate::common;

use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use std::time::{Duration, Instant};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const VOCAB: &[&str] = &[
    "my_model",
    "m",
    "n",
    "v",
    "w",
    "i",
    "c",
    "d",
    "x",
    "a",
    "s",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ",",
    ";",
    "=",
    "+",
    "-",
    "*",
    "/",
    "^",
    "|",
    "&",
    "\\",
    "~",
    "@",
    "<",
    ">",
    "<=",
    ">=",
    "/=",
    "if",
    "then",
    "else",
    "endif",
    "while",
    "loop",
    "endloop",
    "array",
    "and",
    "or",
    "not",
    "xor",
    "1",
    "0.5",
    "3",
    "1e-12",
    "007",
    "1.5e",
    ".",
    "\"str\"",
    "\"open",
    "#",
    "_",
    "\r",
    "\n",
    "\t",
    "hfSphere",
    "sqrt",
    "max",
    "hfShift3D",
    "hfBlock",
    "hfConvArc",
    "hfR",
    "-- comment\n",
    "é",
    "\u{0}",
    "1e308",
    "1e400",
];

/// Checks what must hold for any input, and returns whether it compiled.
fn check_one(text: &str) -> bool {
    let compiled = compile(text, &Options::default());
    for d in &compiled.diagnostics {
        let (s, e) = (d.span.start as usize, d.span.end as usize);
        assert!(
            s <= e && e <= text.len(),
            "span {s}..{e} outside a text of {} bytes: {text:?}",
            text.len()
        );
        assert!(
            text.is_char_boundary(s) && text.is_char_boundary(e),
            "span {s}..{e} splits a character: {text:?}"
        );
        assert!(!d.message.is_empty());
    }
    assert_eq!(
        compiled.program.is_some(),
        !compiled.has_errors(),
        "a program must come out exactly when there is no error: {text:?}"
    );
    // A text with no object compiles to nothing, and must say so.
    if compiled.program.is_none() {
        assert!(compiled.has_errors(), "no program and no error: {text:?}");
    }
    match compiled.program {
        Some(p) => {
            let _ = p.dump();
            let tape = Tape::new(&p, &EvalOptions { loop_cap: 1000 });
            let mut ev = Evaluator::new(&tape);
            let _ = ev.eval(&[0.25, -0.5, 0.75]);
            true
        }
        None => false,
    }
}

fn random_stream(rng: &mut Rng) -> String {
    let mut t = String::new();
    // Half of the streams sit inside an object, to get past the header into statements and expressions.
    let inside = rng.below(2) == 0;
    if inside {
        t.push_str("my_model(x[3], a[1])\n{\n");
    }
    for _ in 0..1 + rng.below(40) {
        t.push_str(VOCAB[rng.below(VOCAB.len())]);
        t.push(' ');
    }
    if inside {
        t.push_str("\nmy_model = 1;\n}\n");
    }
    t
}

/// A char-boundary position in `t`.
fn boundary(t: &str, rng: &mut Rng) -> usize {
    let mut i = rng.below(t.len() + 1);
    while !t.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn mutate(src: &str, rng: &mut Rng) -> String {
    let mut t = src.to_string();
    for _ in 0..1 + rng.below(4) {
        let a = boundary(&t, rng);
        let b = boundary(&t, rng);
        let (a, b) = (a.min(b), a.max(b).min(a + 64));
        let b = (b..=t.len())
            .find(|&i| t.is_char_boundary(i))
            .unwrap_or(t.len());
        match rng.below(5) {
            0 => t.replace_range(a..b, ""),
            // Change one digit: the model usually still compiles, with other numbers to evaluate.
            4 => {
                if let Some(i) = t[a..].find(|c: char| c.is_ascii_digit()) {
                    let d = char::from(b'0' + rng.below(10) as u8);
                    t.replace_range(a + i..a + i + 1, d.encode_utf8(&mut [0; 4]));
                }
            }
            1 => {
                let piece = t[a..b].to_string();
                t.insert_str(a, &piece);
            }
            2 => t.insert_str(a, VOCAB[rng.below(VOCAB.len())]),
            _ => {
                let piece = VOCAB[rng.below(VOCAB.len())];
                t.replace_range(a..b, piece);
            }
        }
    }
    t
}

#[test]
fn hundred_thousand_inputs_never_panic_or_hang() {
    let mut sources: Vec<String> = common::hf_files(&common::examples_dir())
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    if let Some(shared) = common::shared_dir() {
        for dir in ["hyperfun/models", "hyperfun/tour"] {
            for p in common::hf_files(&shared.join(dir)) {
                sources.push(std::fs::read_to_string(p).unwrap());
            }
        }
    }
    let mut rng = Rng(0x5EED_CAFE_F00D_1234);
    let start = Instant::now();
    let (mut compiled, mut total) = (0, 0);
    for i in 0..100_000 {
        let text = if i % 10 < 7 {
            random_stream(&mut rng)
        } else {
            let src = &sources[rng.below(sources.len())];
            mutate(src, &mut rng)
        };
        compiled += usize::from(check_one(&text));
        total += 1;
    }
    let elapsed = start.elapsed();
    eprintln!("{total} inputs, {compiled} compiled, in {elapsed:?}");
    // Both outcomes must be exercised, or the generator is broken.
    assert!(compiled > 1000, "only {compiled} inputs compiled");
    assert!(total - compiled > 10_000);
    // Generous for a debug build on 2 cores; a parser that went quadratic would blow through it.
    assert!(elapsed < Duration::from_secs(240), "took {elapsed:?}");
}
