//! Rules of the code base that a reader can't be trusted to keep by hand (rust-analyzer keeps its own as
//! tidy tests too).

use std::path::{Path, PathBuf};

/// The modules that read the IR and must not know the front end: they import `ir`, `builtins`,
/// `library`, `span` and `diag`, never `hyperfun` (ARCHITECTURE.md, invariants).
const BACKENDS: &[&str] = &[
    "eval",
    "codegen",
    "roots",
    "render",
    "cpu_render.rs",
    "library",
    "interval.rs",
    "ir",
];

fn rust_files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            rust_files(&p, out);
        }
    } else if path.extension().is_some_and(|e| e == "rs") {
        out.push(path.to_path_buf());
    }
}

#[test]
fn backends_never_use_the_front_end() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    for b in BACKENDS {
        let p = src.join(b);
        assert!(p.exists(), "{} is gone: update BACKENDS", p.display());
        rust_files(&p, &mut files);
    }
    assert!(files.len() > 10, "only {} files found", files.len());
    let mut offences = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            let imports = code.contains("use ") && code.contains("hyperfun");
            if imports || code.contains("hyperfun::") {
                offences.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        offences.is_empty(),
        "backends must import ir, builtins, library, span and diag, never hyperfun:\n{}",
        offences.join("\n")
    );
}
