//! The IDE in egui_kittest with the wgpu renderer: the viewport really shows the model, an error appears
//! at its line and column while the old image stays, and fixing it brings the image back.

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use hypercast::ide::app::IdeApp;
use std::time::{Duration, Instant};

const MODEL: &str = "-- @bbox -2,-2,-2,2,2,2\nball(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  ball = hfSphere(x, c, 1.5);\n}\n";

fn step_until(h: &mut Harness<'_, IdeApp>, what: &str, done: impl Fn(&IdeApp) -> bool) {
    let start = Instant::now();
    while !done(h.state()) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "timed out waiting for {what}"
        );
        h.step();
        std::thread::sleep(Duration::from_millis(10));
    }
    h.step();
}

/// The share of sample points inside the general pane where the window shows the pane's own frame.
fn pane_matches(h: &mut Harness<'_, IdeApp>) -> f64 {
    let image = h.render().expect("the harness renders with wgpu");
    let ppp = h.ctx.pixels_per_point();
    let app = h.state();
    let pane = &app.panes[0];
    let (rect, frame) = (
        pane.rect.expect("the pane was drawn"),
        pane.frame.as_ref().unwrap(),
    );
    let (mut total, mut same) = (0, 0);
    for gy in 1..16 {
        for gx in 1..16 {
            let (u, v) = (gx as f32 / 16.0, gy as f32 / 16.0);
            let (wx, wy) = (
                (rect.min.x + u * rect.width()) * ppp,
                (rect.min.y + v * rect.height()) * ppp,
            );
            let on_screen = image.get_pixel(wx as u32, wy as u32).0;
            let (fx, fy) = (
                (u * frame.width as f32) as usize,
                (v * frame.height as f32) as usize,
            );
            let k = (fy * frame.width as usize + fx) * 4;
            let want = &frame.rgba[k..k + 3];
            total += 1;
            if on_screen
                .iter()
                .zip(want)
                .all(|(a, b)| a.abs_diff(*b) <= 40)
            {
                same += 1;
            }
        }
    }
    f64::from(same) / f64::from(total)
}

#[test]
fn edit_break_and_fix_a_model() {
    if hypercast::render::Gpu::new().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "no GPU adapter, and CI is set"
        );
        eprintln!("skipped: no GPU adapter");
        return;
    }
    let dir = std::env::temp_dir().join(format!("hypercast-ide-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let p = path.clone();
    let mut h = Harness::builder()
        .with_size([1100.0, 700.0])
        // egui_code_editor's text input has no accessible name, and we can't give it one from outside.
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(move |cc| IdeApp::new(Some(p), Some(&cc.egui_ctx)));
    step_until(&mut h, "the first frame", |a| {
        a.panes[0].frame.is_some() && a.panes[0].rect.is_some()
    });
    // The window shows the model: a sphere covers the pane's centre, and the pane shows our render.
    let frame = h.state().panes[0].frame.clone().unwrap();
    let centre = ((frame.height / 2) * frame.width + frame.width / 2) as usize;
    assert!(
        frame.depth[centre].is_finite(),
        "the ball is in the middle of the view"
    );
    assert!(pane_matches(&mut h) > 0.95);
    assert!(h.state().swap_latency_ms.is_some());

    // Type an error: the diagnostic appears at its line and column.
    let broken = MODEL.replace("ball = hfSphere(x, c, 1.5);", "ball = hfSphere(x, c, );");
    h.state_mut().type_text(&broken);
    step_until(&mut h, "the diagnostic", |a| {
        !a.shown.diagnostics.is_empty()
    });
    h.get_by_label_contains("6:25: expected an expression");
    // The old image stays while the error stands.
    assert!(h.state().panes[0].frame.is_some());
    assert!(pane_matches(&mut h) > 0.95);
    let old_generation = h.state().shown.good.as_ref().unwrap().generation;

    // Fix it: the image comes back from the new program.
    h.state_mut().type_text(&MODEL.replace("1.5", "1.2"));
    step_until(&mut h, "the fixed frame", |a| {
        a.shown.diagnostics.is_empty()
            && a.shown
                .good
                .as_ref()
                .is_some_and(|g| g.generation > old_generation)
    });
    step_until(&mut h, "the new render", |a| a.swap_latency_ms.is_some());
    assert!(pane_matches(&mut h) > 0.95);
    // The exact-roots pane is available for this model and shows the same ball.
    let exact = h.state().panes[1]
        .frame
        .as_ref()
        .expect("exact pane rendered");
    assert!(exact.depth[centre].is_finite());
}

#[test]
fn exported_screenshots_match_hypercast_render() {
    if hypercast::render::Gpu::new().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "no GPU adapter, and CI is set"
        );
        return;
    }
    let dir = std::env::temp_dir().join(format!("hypercast-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let ctx = eframe::egui::Context::default();
    let mut app = IdeApp::new(Some(path.clone()), None);
    app.azimuth = 40.0;
    app.zoom = 1.3;
    let start = Instant::now();
    while app.shown.good.is_none() {
        assert!(start.elapsed() < Duration::from_secs(60));
        app.tick(&ctx);
        std::thread::sleep(Duration::from_millis(10));
    }
    let message = app.export(96).unwrap();
    let exported = path.with_extension("png");
    assert!(
        message.contains(&exported.display().to_string()),
        "{message}"
    );
    let (az, el, dist) = app.orbit();
    let cli = dir.join("cli.png");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args([
            "render",
            path.to_str().unwrap(),
            "-o",
            cli.to_str().unwrap(),
            "--size",
            "96x96",
        ])
        .arg(format!("--orbit={az},{el},{dist}"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let a = image::open(&exported).unwrap().to_rgba8();
    let b = image::open(&cli).unwrap().to_rgba8();
    assert_eq!(a.dimensions(), (96, 96));
    assert_eq!(a.dimensions(), b.dimensions());
    let worst = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap();
    assert!(
        worst <= 2,
        "the export differs from `hypercast render` by {worst}"
    );
}
