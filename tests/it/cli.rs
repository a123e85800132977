//! The `hypercast` binary as a user runs it: exit codes, output formats and messages.

use std::io::Write;
use std::process::{Command, Output, Stdio};

pub(crate) fn hypercast(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn temp_model(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hypercast-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn eval_prints_shortest_round_trip_values_and_non_finite_names() {
    let m = temp_model(
        "nonfinite.hf",
        "m(x[3], a[1]) { if x[2] > 0 then v = 1/x[1]; else v = log(x[1]); endif; m = v + a[1]; }",
    );
    let out = hypercast(
        &["eval", m.to_str().unwrap(), "-a", "0"],
        "0.5 -1 0\n0 1 0\n0 -1 0\n-1 -1 0\n\n# a comment\n4 1 0 99\n",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(
        text(&out.stdout),
        "-0.6931471805599453\ninf\n-inf\nNaN\n0.25\n"
    );
}

#[test]
fn eval_uses_parameters_and_ignores_extra_coordinates() {
    let m = temp_model(
        "plane.hf",
        "plane(x[2], a[2]) { plane = a[1] * x[1] + a[2] - x[2]; }",
    );
    let out = hypercast(
        &["eval", m.to_str().unwrap(), "-a", "2,0.5"],
        "1 1 7\n0.25 0.5 3 4\n",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "1.5\n0.5\n");
}

#[test]
fn eval_reports_a_bad_point_at_its_line_and_column() {
    let m = temp_model("s.hf", "m(x[3], a[1]) { m = 1; }");
    let out = hypercast(&["eval", m.to_str().unwrap()], "1 2 3\n1 oops 3\n");
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("<stdin>:2:3: expected a number, found `oops`"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn check_exits_with_1_and_points_at_the_error() {
    let m = temp_model("bad.hf", "Sphere([x[3], a[1])\n{\n  Sphere = 1;\n}\n");
    let out = hypercast(&["check", "--short", m.to_str().unwrap()], "");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("bad.hf:1:8: error: expected the argument array `x`"),
        "{err}"
    );

    let good = temp_model("good.hf", "m(x[3], a[1]) { m = 1; }");
    let out = hypercast(&["check", good.to_str().unwrap()], "");
    assert!(out.status.success());
    assert_eq!(text(&out.stderr), "");
}

#[test]
fn missing_files_and_bad_options_get_clear_messages() {
    let out = hypercast(&["check", "/nonexistent/model.hf"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("can't read `/nonexistent/model.hf`"),
        "{}",
        text(&out.stderr)
    );

    let m = temp_model("opt.hf", "m(x[3], a[1]) { m = 1; }");
    let out = hypercast(&["eval", m.to_str().unwrap(), "-a", "1,x"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("-a: `x` is not a number"),
        "{}",
        text(&out.stderr)
    );

    let out = hypercast(&["eval", m.to_str().unwrap(), "--object", "nope"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("there is no object named `nope`"),
        "{}",
        text(&out.stderr)
    );

    let out = hypercast(&["frobnicate"], "");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn without_a_display_the_ide_says_why() {
    let out = Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("can't open the IDE window"), "{err}");
    assert!(err.contains("`hypercast render`"), "{err}");

    // A new file in a directory that exists gets as far as the window, as in other editors; one in
    // a directory that doesn't is refused before.
    let new = std::env::temp_dir().join(format!("hypercast-new-{}.hf", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(["edit", new.to_str().unwrap()])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("can't open the IDE window"),
        "{out:?}"
    );
    assert!(!new.exists(), "nothing is written before a save");
    let out = hypercast(&["edit", "/nonexistent/model.hf"], "");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains(
            "can't create `/nonexistent/model.hf`: the directory `/nonexistent` does not exist"
        ),
        "{err}"
    );
}

#[test]
fn eval_interval_prints_an_enclosure_per_box_and_names_a_bad_line() {
    let m = temp_model("line.hf", "m(x[3], a[1]) { m = x[1] * 2 - sqrt(x[2]); }");
    let out = hypercast(
        &["eval", m.to_str().unwrap(), "--interval"],
        "0 0 0 1 1 1\n# a comment\n1 4 0 2 4 0\n0 -1 0 1 1 0\n",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let lines: Vec<Vec<f64>> = text(&out.stdout)
        .lines()
        .map(|l| l.split(' ').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    // F over [0,1]x[0,1]: from 0 - 1 to 2 - 0, rounded outward.
    assert!(
        lines[0][0] <= -1.0 && lines[0][0] > -1.0 - 1e-12 && lines[0][1] >= 2.0,
        "{lines:?}"
    );
    // x[2] = 4 exactly: F from 2 - 2 to 4 - 2.
    assert!(lines[1][0] <= 0.0 && lines[1][1] >= 2.0 && lines[1][1] < 2.0 + 1e-12);
    // sqrt of a box reaching below 0 may be NaN: the whole line.
    assert_eq!(lines[2], vec![f64::NEG_INFINITY, f64::INFINITY]);
    assert!(text(&out.stdout).lines().nth(2) == Some("-inf inf"));

    let out = hypercast(&["eval", m.to_str().unwrap(), "--interval"], "0 0 0\n");
    assert!(!out.status.success());
    assert!(
        text(&out.stderr)
            .contains("<stdin>:1:1: expected a box `x0 y0 z0 x1 y1 z1`, found 3 numbers"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn check_bounds_prints_a_box_in_bbox_syntax() {
    let m = temp_model(
        "ball.hf",
        "m(x[3], a[1]) { array c[3]; c = [1, 0, -2]; m = hfSphere(x, c, 0.5); }",
    );
    let out = hypercast(&["check", "--bounds", m.to_str().unwrap()], "");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let line = text(&out.stdout);
    let (_, b) = line.trim().split_once(": bounds ").expect("a bounds line");
    let v: Vec<f64> = b.split(',').map(|v| v.parse().unwrap()).collect();
    let want = [0.5, -0.5, -2.5, 1.5, 0.5, -1.5];
    assert_eq!(v.len(), 6);
    for (k, (got, want)) in v.iter().zip(want).enumerate() {
        // Enclosing, within 1% padding and two cells of 20/2048.
        let outward = if k < 3 { want - got } else { got - want };
        assert!((0.0..0.04).contains(&outward), "{v:?}");
    }
}

#[test]
fn generate_writes_a_model_that_folds_and_refuses_no_spheres() {
    let out = hypercast(&["generate", "40", "--seed", "3"], "");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let model = text(&out.stdout);
    assert_eq!(model.matches("hfSphere").count(), 40);
    let path = temp_model("generated", &model);
    let ir = hypercast(&["check", "--dump-ir", path.to_str().unwrap()], "");
    assert!(ir.status.success(), "{}", text(&ir.stderr));
    assert!(
        text(&ir.stdout).contains("fold t0[39 rows x 3 columns]"),
        "{}",
        text(&ir.stdout)
    );
    // The same seed, the same model.
    assert_eq!(
        text(&hypercast(&["generate", "40", "--seed", "3"], "").stdout),
        model
    );
    let none = hypercast(&["generate", "0"], "");
    assert_eq!(none.status.code(), Some(2));
    assert!(
        text(&none.stderr).contains("invalid value '0'"),
        "{}",
        text(&none.stderr)
    );
}

#[test]
fn mesh_writes_each_format_and_says_what_it_made() {
    let m = temp_model(
        "ball.hf",
        "-- @bbox -1.5,1.5\nm(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, a[1]); }",
    );
    let dir = m.parent().unwrap().to_path_buf();
    for ext in ["stl", "obj", "ply", "wrl"] {
        let out_path = dir.join(format!("ball.{ext}"));
        let out = hypercast(
            &[
                "mesh",
                m.to_str().unwrap(),
                "-o",
                out_path.to_str().unwrap(),
                "--max-depth",
                "5",
                "-a",
                "1",
            ],
            "",
        );
        assert!(out.status.success(), "{ext}: {}", text(&out.stderr));
        let said = text(&out.stdout);
        assert!(
            said.contains("triangles")
                && said.contains("closed and manifold, no self-intersections"),
            "{said}"
        );
        let bytes = std::fs::read(&out_path).unwrap();
        let triangles: usize = said
            .split(": ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .unwrap()
            .parse()
            .unwrap();
        match ext {
            "stl" => assert_eq!(bytes.len(), 84 + 50 * triangles),
            "obj" => assert_eq!(
                text(&bytes).lines().filter(|l| l.starts_with("f ")).count(),
                triangles
            ),
            "ply" => assert!(text(&bytes[..200]).contains(&format!("element face {triangles}"))),
            _ => assert!(text(&bytes).starts_with("#VRML V2.0 utf8")),
        }
    }
}

#[test]
fn mesh_rejects_bad_options_with_a_message_and_writes_nothing() {
    let m = temp_model(
        "ball2.hf",
        "m(x[3], a[1]) { m = 1 - x[1]^2 - x[2]^2 - x[3]^2; }",
    );
    let dir = m.parent().unwrap().to_path_buf();
    let out_path = dir.join("never.stl");
    let out_str = out_path.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["--max-depth", "13"], "13 is not in 2..=12"),
        (&["--cell", "0"], "--cell must be a positive number"),
        (&["--cell", "1e-9"], "needs more than 2^12 cells"),
        (&["--bbox", "1,1,1,1,1,1"], "the box is empty"),
        (&["--iso", "inf"], "--iso must be a finite number"),
    ];
    for (flags, message) in cases {
        let mut args = vec!["mesh", m.to_str().unwrap(), "-o", out_str];
        args.extend_from_slice(flags);
        let out = hypercast(&args, "");
        assert!(!out.status.success(), "{flags:?} succeeded");
        assert!(
            text(&out.stderr).contains(message),
            "{flags:?}: {}",
            text(&out.stderr)
        );
        assert!(!out_path.exists(), "{flags:?} wrote a file");
    }
    let out = hypercast(&["mesh", m.to_str().unwrap(), "-o", "x.step"], "");
    assert!(
        text(&out.stderr).contains("unknown mesh format"),
        "{}",
        text(&out.stderr)
    );
    let broken = temp_model("broken.hf", "m(x[3], a[1]) { m = x[1] +; }");
    let out = hypercast(&["mesh", broken.to_str().unwrap(), "-o", out_str], "");
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("broken.hf:1:"),
        "{}",
        text(&out.stderr)
    );
}
