//! `hypercast render` end to end: PNG, PFM depth, JSON statistics and option errors.

use crate::common;

use std::process::{Command, Output};

fn hypercast(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(args)
        .output()
        .unwrap()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hypercast-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn gpu_available() -> bool {
    let ok = hypercast::render::Gpu::new().is_ok();
    if !ok && std::env::var_os("CI").is_some() {
        panic!("no GPU adapter, and CI is set");
    }
    ok
}

/// Runs hypercast with `args`, which must succeed, and reads the PNG it wrote to `out`.
fn rendered(args: &[&str], out: &std::path::Path) -> image::RgbaImage {
    let o = hypercast(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    image::open(out).unwrap().to_rgba8()
}

const SPHERE: &str =
    "ball(x[3], a[1]) { array c[3]; c = [0, 1.2, 0]; ball = hfSphere(x, c, 0.7); }";

#[test]
fn png_depth_and_stats() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let model = tmp("sphere.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let (png, pfm, json) = (tmp("s.png"), tmp("s.pfm"), tmp("s.json"));
    let out = hypercast(&[
        "render",
        model.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
        "--size",
        "64x48",
        "--bbox",
        "-2,-2,-2,2,2,2",
        "--eye",
        "0,0,10",
        "--target",
        "0,0,0",
        "--up",
        "0,1,0",
        "--ortho",
        "2",
        "--depth",
        pfm.to_str().unwrap(),
        "--stats",
        json.to_str().unwrap(),
        "--frames",
        "2",
        "--transparent",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&png).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (64, 48));
    assert_eq!(img.get_pixel(0, 47)[3], 0, "a miss is transparent");

    let bytes = std::fs::read(&pfm).unwrap();
    let header = b"Pf\n64 48\n-1.0\n";
    assert_eq!(&bytes[..header.len()], header);
    let depth: Vec<f32> = bytes[header.len()..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    assert_eq!(depth.len(), 64 * 48);
    // Rows run bottom to top: the sphere sits in the upper half of the image, so in the file's upper rows.
    let hit_rows: Vec<usize> = (0..48)
        .filter(|r| depth[r * 64..(r + 1) * 64].iter().any(|d| d.is_finite()))
        .collect();
    assert!(
        !hit_rows.is_empty() && hit_rows.iter().all(|&r| r >= 24),
        "{hit_rows:?}"
    );
    assert!(depth[0].is_infinite() && depth[0] > 0.0, "a miss is +inf");
    // The pixel nearest the sphere's centre: image row j = 48/2 - 1.2/2*24 ≈ 9.6, file row 47 - 9.
    let (i, j) = (31usize, 9usize);
    let d = depth[(47 - j) * 64 + i];
    let u = (2.0 * (i as f64 + 0.5) / 64.0 - 1.0) * 64.0 / 48.0 * 2.0;
    let v = (1.0 - 2.0 * (j as f64 + 0.5) / 48.0) * 2.0 - 1.2;
    let want = 10.0 - (0.49 - u * u - v * v).sqrt();
    assert!((f64::from(d) - want).abs() < 2e-3, "depth {d}, want {want}");

    let stats = std::fs::read_to_string(&json).unwrap();
    for key in [
        "\"adapter\"",
        "\"backend\"",
        "\"wgsl_bytes\"",
        "\"compile_ms\"",
        "\"frame_ms\"",
        "\"pixels\": 3072",
        "\"hits\"",
        "\"nan_pixels\": 0",
        "\"loop_cap_pixels\": 0",
        "\"evals_per_pixel\"",
        "\"hit_evals_per_pixel\"",
    ] {
        assert!(stats.contains(key), "{key} missing from {stats}");
    }
    // A hit takes at least a sample of the walk, a Newton turn (3) and the normal (4 or 6).
    let number = |key: &str| -> f64 {
        let at = stats.find(&format!("\"{key}\": ")).unwrap() + key.len() + 4;
        stats[at..]
            .split([',', '\n'])
            .next()
            .unwrap()
            .trim()
            .parse()
            .unwrap()
    };
    assert!(number("hit_evals_per_pixel") >= 6.0, "{stats}");
}

/// A render that succeeds prints nothing on stderr, even without `XDG_RUNTIME_DIR` (where Mesa's
/// device-selection layer made libwayland print an error of its own twice).
#[test]
fn a_render_without_a_runtime_dir_is_silent() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let model = tmp("quiet.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let png = tmp("quiet.png");
    for backend in ["vulkan", "gl"] {
        let out = Command::new(env!("CARGO_BIN_EXE_hypercast"))
            .args([
                "render",
                model.to_str().unwrap(),
                "-o",
                png.to_str().unwrap(),
            ])
            .args(["--size", "32x32", "--frames", "1"])
            .env_remove("XDG_RUNTIME_DIR")
            .env_remove("NODEVICE_SELECT")
            .env("WGPU_BACKEND", backend)
            .output()
            .unwrap();
        assert!(out.status.success(), "{backend}: {out:?}");
        assert_eq!(
            String::from_utf8_lossy(&out.stderr),
            "",
            "{backend}: stderr of a successful render"
        );
    }
}

#[test]
fn cpu_reference_render_writes_a_png() {
    let model = tmp("cpu.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let png = tmp("cpu.png");
    let out = hypercast(&[
        "render",
        model.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
        "--size",
        "32x32",
        "--bbox",
        "2",
        "--cpu",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(image::open(&png).unwrap().to_rgba8().dimensions(), (32, 32));
}

#[test]
fn absurd_options_get_clear_messages() {
    let model = tmp("opts.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let m = model.to_str().unwrap();
    let png = tmp("never.png");
    let p = png.to_str().unwrap();
    for (args, message) in [
        (
            vec!["--size", "0x10"],
            "--size: each side must be 1 to 8192",
        ),
        (vec!["--size", "big"], "--size: expected WIDTHxHEIGHT"),
        (
            vec!["--bbox", "1,2,3,4"],
            "--bbox: expected 1, 2, 3 or 6 numbers",
        ),
        (vec!["--bbox", "1,1,1,0,2,2"], "--bbox: the box is empty"),
        (vec!["--fov", "200"], "--fov must be below 179 degrees"),
        (vec!["--step", "-1"], "--step must be a positive number"),
        (
            vec!["--eye", "0,0,0", "--target", "0,0,0"],
            "the camera is degenerate",
        ),
        (
            vec!["--orbit", "1,2"],
            "--orbit: expected azimuth,elevation,distance",
        ),
        (
            vec!["--prune", "on", "--mode", "robust"],
            "--prune on: only general mode has the tile pass",
        ),
    ] {
        let mut all = vec!["render", m, "-o", p];
        all.extend(args.iter());
        let out = hypercast(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(message), "{args:?}: {err}");
        assert!(!png.exists(), "{args:?} wrote an image");
    }
}

#[test]
fn panes_side_by_side_with_metadata() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let model = tmp("panes.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let (both, general, exact) = (tmp("both.png"), tmp("general.png"), tmp("exact.png"));
    let common = [
        "--size",
        "64x48",
        "--bbox",
        "-2,-2,-2,2,2,2",
        "--frames",
        "0",
    ];
    let run = |out: &std::path::Path, extra: &[&str]| {
        let mut args = vec![
            "render",
            model.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend(common);
        args.extend(extra);
        let o = hypercast(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&both, &["--panes", "general,exact"]);
    run(&general, &["--mode", "general"]);
    run(&exact, &["--mode", "exact"]);
    let b = image::open(&both).unwrap().to_rgba8();
    assert_eq!(b.dimensions(), (128, 48));
    let (g, e) = (
        image::open(&general).unwrap().to_rgba8(),
        image::open(&exact).unwrap().to_rgba8(),
    );
    for y in 0..48 {
        for x in 0..64 {
            assert_eq!(b.get_pixel(x, y), g.get_pixel(x, y), "general at {x},{y}");
            assert_eq!(
                b.get_pixel(x + 64, y),
                e.get_pixel(x, y),
                "exact at {x},{y}"
            );
        }
    }
    let bytes = std::fs::read(&both).unwrap();
    let get = |k: &str| common::png_text(&bytes, k);
    assert_eq!(get("Source"), model.display().to_string());
    assert_eq!(get("hypercast:modes"), "general,exact");
    assert!(get("hypercast:settings").contains("--size=64x48"));
    assert!(get("hypercast:command").starts_with("hypercast render "));

    // A mode the model can't take is refused with its reason, at the model's line and column.
    let soft = tmp("soft.hf");
    std::fs::write(&soft, "m(x[3], a[1]) {\n  m = 1 - sin(x[1]);\n}\n").unwrap();
    let o = hypercast(&[
        "render",
        soft.to_str().unwrap(),
        "-o",
        both.to_str().unwrap(),
        "--panes",
        "general,exact",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("soft.hf:2:") && err.contains("exact mode is not available"),
        "{err}"
    );
    let o = hypercast(&[
        "render",
        soft.to_str().unwrap(),
        "-o",
        both.to_str().unwrap(),
        "--panes",
        "general,sideways",
    ]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("`sideways` is not a mode"));
}

/// `bench --modes` renders each model in each mode and prints one Markdown row per model: frame times,
/// evaluations per pixel (interval ones apart for robust mode) and the ratio to the first mode.
#[test]
fn bench_compares_modes_in_a_table() {
    if common::gpus().is_empty() {
        return;
    }
    let torus = common::examples_dir().join("torus.hf");
    // The table `bench --modes MODES --size SIDES` prints for the torus, one frame each.
    let table = |modes: &str, sides: &str| {
        let out = hypercast(&[
            "bench",
            "--modes",
            modes,
            "--size",
            sides,
            "--frames",
            "1",
            torus.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let text = table("general,robust,general:prune=on", "32");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "| model | general ms | general evals/px | at hits | robust ms | robust evals/px | at hits | of them interval \
         | robust / general | general:prune=on ms | general:prune=on evals/px | at hits | of them interval \
         | general:prune=on / general |"
    );
    let cells: Vec<&str> = lines[2]
        .trim_matches('|')
        .split('|')
        .map(str::trim)
        .collect();
    assert_eq!(cells[0], "torus.hf");
    let numbers: Vec<f64> = cells[1..].iter().map(|c| c.parse().unwrap()).collect();
    assert!(numbers.iter().all(|v| *v > 0.0), "{text}");
    // Robust mode's interval evaluations are among its evaluations, and so are the tile pass's.
    assert!(numbers[6] <= numbers[4], "{text}");
    assert!(numbers[11] <= numbers[9], "{text}");
    // Pruned, the torus's rays take fewer samples.
    assert!(numbers[9] < numbers[1], "{text}");
    // Several sides give a row each; exact mode's GPU frame is shown beside its total (GPU plus CPU
    // roots), with both ratios.
    let text = table("general,exact", "32,48");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "| model | side | general ms | general evals/px | at hits | exact ms | exact evals/px | at hits \
         | exact GPU ms | exact / general | exact GPU / general GPU |"
    );
    assert_eq!(lines.len(), 4, "{text}");
    for (line, side) in lines[2..].iter().zip(["32²", "48²"]) {
        let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        assert_eq!(cells[..2], ["torus.hf", side], "{text}");
        let v: Vec<f64> = cells[2..].iter().map(|c| c.parse().unwrap()).collect();
        // The GPU frame is part of the total, and each ratio is its own quotient, to the rounding of
        // times to 0.1 ms and of ratios to 0.01.
        assert!(v[6] > 0.0 && v[6] <= v[3], "{text}");
        let quotient = |r: f64, a: f64, b: f64| {
            (a - 0.05) / (b + 0.05) - 0.005 <= r
                && (b <= 0.05 || r <= (a + 0.05) / (b - 0.05) + 0.005)
        };
        assert!(quotient(v[7], v[3], v[0]), "{text}");
        assert!(quotient(v[8], v[6], v[0]), "{text}");
    }
    // Options that are not ones are errors that say what is wrong.
    let bad: [(&[&str], &str); 4] = [
        (
            &["--textures", "--size", "32,48"],
            "--textures takes one side",
        ),
        (&["--modes", "fast"], "`fast` is not a mode"),
        (&["--modes", "general:fast"], "`fast` is not a setting"),
        (
            &["--modes", "robust:prune=on"],
            "only general mode has the tile pass",
        ),
    ];
    for (args, message) in bad {
        let mut all = vec!["bench"];
        all.extend_from_slice(args);
        all.push(torus.to_str().unwrap());
        let o = hypercast(&all);
        assert!(!o.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(message),
            "{args:?}"
        );
    }
}

#[test]
fn textures_on_the_command_line_and_in_panes() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let model = tmp("textured.hf");
    std::fs::write(&model, SPHERE).unwrap();
    let m = model.to_str().unwrap();
    let (plain, marble, panes) = (tmp("plain.png"), tmp("marble.png"), tmp("panes.png"));
    let run = |extra: &[&str], out: &std::path::Path| {
        let mut args = vec!["render", m, "--size", "48x48", "-o", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        rendered(&args, out)
    };
    let a = run(&[], &plain);
    let b = run(
        &[
            "--texture",
            "marble",
            "--texture-param",
            "scale=3,turbulence=0.5",
        ],
        &marble,
    );
    assert_ne!(a.as_raw(), b.as_raw(), "the texture shows");
    // A textured exact pane beside a plain general one: the left is the plain image.
    let c = run(
        &["--panes", "general,exact+marble:scale=3,turbulence=0.5"],
        &panes,
    );
    assert_eq!(c.dimensions(), (96, 48));
    let left: Vec<u8> = (0..48)
        .flat_map(|y| (0..48).map(move |x| (x, y)))
        .flat_map(|(x, y)| c.get_pixel(x, y).0)
        .collect();
    assert_eq!(left, *a.as_raw());
    // Bad textures and parameters: a message, exit 1, and no image.
    for (extra, why) in [
        (vec!["--texture", "velvet"], "`velvet` is not a texture"),
        (
            vec!["--texture", "wood", "--texture-param", "grain=2"],
            "`grain` is not a texture parameter",
        ),
        (
            vec!["--panes", "general+wood:scale=x"],
            "scale: `x` is not a number",
        ),
        (
            vec!["--cpu", "--texture", "evals"],
            "GPU's shading pass only",
        ),
    ] {
        let out = tmp("bad.png");
        let _ = std::fs::remove_file(&out);
        let mut args = vec!["render", m, "--size", "16x16", "-o", out.to_str().unwrap()];
        args.extend_from_slice(&extra);
        let o = hypercast(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{extra:?}");
        assert!(err.contains(why), "{extra:?}: {err}");
        assert!(!out.exists(), "{extra:?}");
    }
    // The benchmark of the textures' cost: one row per texture and view.
    let o = hypercast(&["bench", "--textures", m, "--size", "32", "--frames", "1"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert_eq!(table.lines().count(), 2 + 14, "{table}");
    assert!(table.contains("| marble |"), "{table}");
}

#[test]
fn morphs_and_animations_on_the_command_line() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let (a, b) = (tmp("morph-a.hf"), tmp("morph-b.hf"));
    std::fs::write(&a, SPHERE).unwrap();
    // The target reads a[1], its half side.
    std::fs::write(
        &b,
        "cube(x[3], a[1]) { array c[3]; c = [0, 1.2, 0]; cube = hfBlock(x, c, a[1], a[1], a[1]); }",
    )
    .unwrap();
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
    let view = ["--size", "40x40", "--bbox=-1,0,-1,1,2.4,1", "-a", "0.6"];
    // Its own names: the tests share one folder, and another writes a `marble.png` of its own.
    let render = |model: &str, extra: &[&str], name: &str| {
        let out = tmp(&format!("morph-{name}"));
        let mut args = vec!["render", model, "-o", out.to_str().unwrap()];
        args.extend_from_slice(&view);
        args.extend_from_slice(extra);
        rendered(&args, &out).into_raw()
    };
    let ball = render(a, &[], "ball.png");
    let cube = render(b, &[], "cube.png");
    assert_eq!(render(a, &["--morph", b, "--time", "0"], "t0.png"), ball);
    assert_eq!(render(a, &["--morph", b, "--time", "1"], "t1.png"), cube);
    let half = render(a, &["--morph", b, "--time", "0.5"], "t5.png");
    assert!(half != ball && half != cube);
    // Each model's own texture blends with the time: the ends are each alone with its texture.
    let textures = ["--texture", "marble", "--morph-texture", "checker:scale=3"];
    let with = |t: &'static str| {
        let mut extra = vec!["--morph", b, "--time", t];
        extra.extend_from_slice(&textures);
        extra
    };
    assert_eq!(
        render(a, &with("0"), "tx0.png"),
        render(a, &["--texture", "marble"], "marble.png")
    );
    assert_eq!(
        render(a, &with("1"), "tx1.png"),
        render(b, &["--texture", "checker:scale=3"], "checker.png")
    );
    // An animation's frames are the renders at their times.
    let dir = tmp("frames");
    let _ = std::fs::remove_dir_all(&dir);
    let pattern = dir.join("%02d.png");
    let mut args = vec!["animate", a, "--morph", b, "--count", "3"];
    args.extend_from_slice(&["-o", pattern.to_str().unwrap()]);
    args.extend_from_slice(&view);
    let o = hypercast(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let frame = |k: u32| {
        image::open(dir.join(format!("{k:02}.png")))
            .unwrap()
            .to_rgba8()
            .into_raw()
    };
    assert_eq!((frame(0), frame(1), frame(2)), (ball.clone(), half, cube));
    // A GIF and an APNG hold every frame; a sweep of a[1] without a morph grows the cube.
    for (out, extra) in [
        ("anim.gif", vec!["--morph", b]),
        ("anim.png", vec!["--sweep", "a1=0.3..0.7"]),
    ] {
        let path = tmp(out);
        let model = if extra[0] == "--morph" { a } else { b };
        let mut args = vec![
            "animate",
            model,
            "--count",
            "4",
            "-o",
            path.to_str().unwrap(),
        ];
        args.extend_from_slice(&view);
        args.extend_from_slice(&extra);
        let o = hypercast(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let frames: Vec<Vec<u8>> = if out.ends_with(".gif") {
            use image::AnimationDecoder;
            let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
            image::codecs::gif::GifDecoder::new(file)
                .unwrap()
                .into_frames()
                .map(|f| f.unwrap().into_buffer().into_raw())
                .collect()
        } else {
            let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
            let mut reader = png::Decoder::new(file).read_info().unwrap();
            let n = reader.info().animation_control().unwrap().num_frames;
            let mut buf = vec![0; reader.output_buffer_size().unwrap()];
            (0..n)
                .map(|_| {
                    reader.next_frame(&mut buf).unwrap();
                    buf.clone()
                })
                .collect()
        };
        assert_eq!(frames.len(), 4, "{out}");
        assert_ne!(frames[0], frames[3], "{out}: the frames move");
        if out.ends_with(".png") {
            // Lossless: the first frame is the cube at a[1] = 0.3.
            let mut args = view.to_vec();
            args[4] = "0.3";
            let small = tmp("small.png");
            let mut r = vec!["render", b, "-o", small.to_str().unwrap()];
            r.extend_from_slice(&args);
            assert!(hypercast(&r).status.success());
            assert_eq!(frames[0], image::open(small).unwrap().to_rgba8().into_raw());
        }
    }
    // Bad requests: a message, exit 1.
    for (args, why) in [
        (
            vec!["render", a, "--morph", b, "--time", "2"],
            "--time must be in [0, 1]",
        ),
        (
            vec!["render", a, "--morph", b, "--mode", "exact"],
            "--morph: exact mode solves a CSG of polynomials",
        ),
        (
            vec!["render", a, "--morph", "/nonexistent.hf"],
            "can't read `/nonexistent.hf`",
        ),
        (
            vec!["render", a, "--morph", b, "--morph-texture", "evals"],
            "does not blend",
        ),
        (vec!["animate", a], "nothing to animate"),
        (
            vec!["animate", a, "--sweep", "t=0..1"],
            "only a morph has a time",
        ),
        (vec!["animate", a, "--sweep", "a2=0..1"], "has a[1] only"),
        (
            vec!["animate", a, "--sweep", "a1=0..x"],
            "`x` is not a number",
        ),
    ] {
        let out = tmp("bad-anim.png");
        let _ = std::fs::remove_file(&out);
        let mut all = args.clone();
        all.extend_from_slice(&["--size", "16x16", "-o", out.to_str().unwrap()]);
        let o = hypercast(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(why), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?}");
    }
}

#[test]
fn bench_peers_measures_general_mode_against_the_cpu_reference() {
    if !gpu_available() {
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let o = hypercast(&["bench", "--peers", "32"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    let rows: Vec<&str> = table.lines().filter(|l| l.contains("| 32² |")).collect();
    // Two shapes, each plain and pruned, Fidget's row in a build with it, and POV-Ray's where it is
    // installed.
    let povray = std::process::Command::new("povray")
        .arg("--version")
        .output()
        .is_ok();
    let per_shape = 2 + usize::from(cfg!(feature = "fidget")) + usize::from(povray);
    assert_eq!(rows.len(), 2 * per_shape, "{table}");
    for row in rows.iter().filter(|r| r.contains("POV-Ray")) {
        // The same rays, so the same silhouette to a few pixels; it has no depth to compare.
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let wrong: usize = cells[7].parse().unwrap();
        assert!(wrong <= 20, "{row}");
        assert_eq!(cells[8], "–", "{row}");
    }
    for row in rows.iter().filter(|r| r.contains("hypercast")) {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        // Against the f64 reference, at 32² a few pixels at most are classified otherwise, and the
        // depth is off by far less than the cube's side.
        let wrong: usize = cells[7].parse().unwrap();
        let mean: f64 = cells[8].parse().unwrap();
        assert!(wrong <= 20, "{row}");
        assert!(mean < 0.05, "{row}");
    }
    let o = hypercast(&["bench", "--peers", "7"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("is not an image side"));
}
