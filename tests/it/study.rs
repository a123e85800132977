//! `hypercast bench -o DIR`, the speed-against-accuracy study, end to end on a small configuration: two
//! models at 64², general mode's sweeps and the CPU renderer, and one stress model in the stability
//! suite. The outputs exist, every number is finite, the reference against itself is exact, and more
//! intervals never make general mode miss more of the thin shell.

use crate::common;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn hypercast(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(args)
        .output()
        .unwrap()
}

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hypercast-study-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// RFC 4180 fields of one line (quotes around fields that hold commas).
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn a_small_study_writes_every_output_with_honest_numbers() {
    if common::gpus().is_empty() {
        return;
    }
    let ex = common::examples_dir();
    let (torus, shell) = (ex.join("torus.hf"), ex.join("stress/shell.hf"));
    let two_roots = ex.join("stress/two_roots.hf");
    let dir = out_dir("small");
    let o = hypercast(&[
        "bench",
        path(&torus),
        path(&shell),
        "--sizes",
        "64",
        "--methods",
        "general,cpu",
        "--frames",
        "1",
        "--stability",
        path(&two_roots),
        "--stability-size",
        "64",
        "-o",
        path(&dir),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    // The machine is named first.
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.lines().next().unwrap().contains("cores"), "{stdout}");
    for f in [
        "results.csv",
        "results.json",
        "table.md",
        "stability.md",
        "torus-64.png",
        "torus-64.svg",
        "shell-64.png",
        "shell-64.svg",
    ] {
        let p = dir.join(f);
        assert!(std::fs::metadata(&p).is_ok_and(|m| m.len() > 0), "{f}");
    }
    let chart = image::open(dir.join("shell-64.png")).unwrap();
    assert!(chart.width() > 600 && chart.height() > 300);
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "model,method,setting,size,compile_ms,frame_ms,cpu_ms,timer,evals_per_pixel,evals_p99,\
         interval_evals_per_pixel,misclassified_pct,depth_rms,depth_max,normal_mean_deg,normal_p99_deg"
    );
    let rows: Vec<Vec<String>> = lines.map(fields).collect();
    for r in &rows {
        assert_eq!(r.len(), 16, "{r:?}");
        assert!(r[7] == "wall" || r[7] == "gpu", "{r:?}");
        for (i, v) in r.iter().enumerate().skip(3).filter(|(i, _)| *i != 7) {
            let v: f64 = v.parse().unwrap_or_else(|_| panic!("column {i}: {r:?}"));
            assert!(v.is_finite() && v >= 0.0, "column {i}: {r:?}");
        }
    }
    // Three models, each with its reference row against itself: no error at all.
    let references: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| r[2].starts_with("reference"))
        .collect();
    assert_eq!(references.len(), 3, "{csv}");
    for r in references {
        assert!(r[11..].iter().all(|v| v == "0"), "{r:?}");
    }
    // The stability suite runs only the methods' defaults.
    let stress: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == "two_roots").collect();
    assert_eq!(stress.len(), 3, "{csv}");
    // The thin shell: misclassification never rises with the interval count, and is at least 10×
    // lower at 1024 than at 16.
    let miss = |n: u32| -> f64 {
        rows.iter()
            .find(|r| r[0] == "shell" && r[2] == format!("intervals={n}"))
            .unwrap_or_else(|| panic!("no shell row at {n} intervals"))[11]
            .parse()
            .unwrap()
    };
    let sweep: Vec<f64> = hypercast::study::INTERVALS
        .iter()
        .map(|&n| miss(n))
        .collect();
    assert!(sweep.windows(2).all(|w| w[1] <= w[0]), "{sweep:?}");
    assert!(
        sweep[0] > 1.0,
        "the shell is thin enough to miss: {sweep:?}"
    );
    assert!(sweep[6] * 10.0 <= sweep[0], "{sweep:?}");
    // The JSON holds the same rows, and the machine.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(json["rows"].as_array().unwrap().len(), rows.len());
    assert!(json["machine"].as_str().unwrap().contains("cores"));
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(table.contains("| model | general | cpu |"), "{table}");
    assert!(table.contains("| shell |"), "{table}");
    let stability = std::fs::read_to_string(dir.join("stability.md")).unwrap();
    assert!(
        stability.contains("| two_roots | general |") && stability.contains("missed geometry"),
        "general mode misses the quartic's thin shell: {stability}"
    );
    // A second run reads the references from the cache, and measures the same errors.
    let again = hypercast(&[
        "bench",
        path(&shell),
        "--sizes",
        "64",
        "--methods",
        "general",
        "--frames",
        "1",
        "-o",
        path(&dir),
    ]);
    assert!(again.status.success());
    let csv2 = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let errors = |text: &str, setting: &str| -> Vec<String> {
        text.lines()
            .map(fields)
            .find(|r| r[0] == "shell" && r[2] == setting)
            .unwrap()[11..]
            .to_vec()
    };
    assert_eq!(
        errors(&csv, "intervals=1024"),
        errors(&csv2, "intervals=1024")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_study_options_get_a_message_and_write_nothing() {
    let torus = common::examples_dir().join("torus.hf");
    let dir = out_dir("bad");
    let cases: [(&[&str], &str); 5] = [
        (&["--sizes", "0"], "--sizes: `0` is not an image side"),
        (&["--sizes", "64,big"], "`big` is not an image side"),
        (&["--methods", "general,fast"], "`fast` is not a method"),
        (&["--frames", "0"], "--frames: at least one frame"),
        (
            &["--stability", "/no/such/model.hf"],
            "can't read `/no/such/model.hf`",
        ),
    ];
    for (flags, message) in cases {
        let mut args = vec!["bench", path(&torus), "-o", path(&dir)];
        args.extend(flags);
        let o = hypercast(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{flags:?}: {stderr}");
        assert!(stderr.contains(message), "{flags:?}: {stderr}");
        assert!(!dir.exists(), "{flags:?} wrote {}", dir.display());
    }
    let o = hypercast(&["bench", path(&torus)]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("-o DIR"));
    // `--stability` alone means examples/stress, which a folder without it lacks.
    let elsewhere = std::env::temp_dir();
    let o = Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(["bench", "--stability", "-o", path(&dir)])
        .current_dir(&elsewhere)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("can't read `examples/stress`"), "{stderr}");
    assert!(!dir.exists());
    // A broken model is reported at its line and column, before anything runs.
    let broken = std::env::temp_dir().join(format!("hypercast-study-{}.hf", std::process::id()));
    std::fs::write(&broken, "m(x[3], a[1]) {\n  m = 1 +;\n}\n").unwrap();
    let o = hypercast(&["bench", path(&broken), "-o", path(&dir)]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains(":2:"), "{stderr}");
    assert!(!dir.exists());
    let _ = std::fs::remove_file(&broken);
}
