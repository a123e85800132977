//! The IDE in egui_kittest with the wgpu renderer: the viewport really shows the model, an error appears
//! at its line and column while the old image stays, and fixing it brings the image back.

use crate::common;

use eframe::egui;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use hypercast::ide::app::{Command, IdeApp};
use std::time::{Duration, Instant};

const MODEL: &str = "-- @bbox -2,-2,-2,2,2,2\nball(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  ball = hfSphere(x, c, 1.5);\n}\n";

/// Steps a window until `done`, and once more; on a timeout, says what the panes hold.
pub(crate) fn step_until(h: &mut Harness<'_, IdeApp>, what: &str, done: impl Fn(&IdeApp) -> bool) {
    let start = Instant::now();
    while !done(h.state()) {
        let a = h.state();
        assert!(
            start.elapsed() < Duration::from_secs(90),
            "timed out waiting for {what}: idle {}, framed {}, panes {:?}",
            a.idle(),
            a.framed.is_some(),
            (0..a.panes.len())
                .map(|i| {
                    let p = &a.panes[i];
                    let f = p.frame.as_ref().map(|f| [f.width, f.height]);
                    (p.shown, f, a.render_size(i))
                })
                .collect::<Vec<_>>()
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
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("edit");
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let p = path.clone();
    let mut h = Harness::builder()
        .with_size([1100.0, 700.0])
        // The editor's text input has no accessible label (the line numbers beside it name nothing).
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(move |cc| IdeApp::for_window(Some(p), cc, None));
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
    assert!(h.state().latency.last_ms.is_some());

    // Type an error with the keyboard: put the cursor after `1.5` and delete it. The diagnostic appears
    // at its line and column.
    let after = MODEL.find("1.5").unwrap() + 3;
    h.state_mut().apply(Command::Jump(after as u32));
    h.step();
    h.step();
    for _ in 0..3 {
        h.key_press(egui::Key::Backspace);
        h.step();
    }
    assert_eq!(
        h.state().work.doc.text(),
        MODEL.replace("1.5", ""),
        "the keys reached the editor"
    );
    step_until(&mut h, "the diagnostic", |a| {
        !a.shown.diagnostics.is_empty()
    });
    h.get_by_label_contains("6:25: expected an expression");
    // The old image stays while the error stands.
    assert!(h.state().panes[0].frame.is_some());
    assert!(pane_matches(&mut h) > 0.95);
    let old_generation = h.state().shown.good.as_ref().unwrap().generation;

    // Fix it by typing: the image comes back from the new program.
    h.event(egui::Event::Text("1.2".into()));
    h.step();
    assert_eq!(h.state().work.doc.text(), MODEL.replace("1.5", "1.2"));
    step_until(&mut h, "the fixed frame", |a| {
        a.shown.diagnostics.is_empty()
            && a.shown
                .good
                .as_ref()
                .is_some_and(|g| g.generation > old_generation)
    });
    // The new, smaller ball is drawn in every pane, at full size on its own pipeline (a number edit may
    // first be drawn smaller, on the lifted pipeline of the model's shape).
    // Frames come at the preview's size and then, when idle, at the pane's: compare shares of pixels.
    let share = |f: &hypercast::render::Frame| {
        f.count(hypercast::render::HIT) as f64 / f64::from(f.width * f.height)
    };
    let hits = share(&frame);
    step_until(&mut h, "the new render", |a| {
        a.idle()
            && a.shown.good.as_ref().is_some_and(|g| !g.provisional)
            && (0..a.panes.len()).all(|i| {
                a.panes[i]
                    .frame
                    .as_ref()
                    .is_some_and(|f| a.pane_fits(i) && share(f) < hits)
            })
    });
    assert!(pane_matches(&mut h) > 0.95);
    // The exact-roots pane is available for this model and shows the same ball.
    let exact = h.state().panes[1]
        .frame
        .as_ref()
        .expect("exact pane rendered");
    let middle = ((exact.height / 2) * exact.width + exact.width / 2) as usize;
    assert!(exact.depth[middle].is_finite());
}

pub(crate) fn gpu_or_skip() -> bool {
    if hypercast::render::Gpu::new().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "no GPU adapter, and CI is set"
        );
        eprintln!("skipped: no GPU adapter");
        return false;
    }
    true
}

/// A fresh folder for one test (its name is the test's own).
pub(crate) fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hypercast-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Ticks a window-less app until `done`.
fn tick_until(app: &mut IdeApp, what: &str, done: impl Fn(&IdeApp) -> bool) {
    let ctx = egui::Context::default();
    let start = Instant::now();
    while !done(app) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "timed out waiting for {what}"
        );
        app.tick(&ctx);
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn all_drawn(app: &IdeApp) -> bool {
    app.panes
        .iter()
        .all(|p| p.frame.as_ref().is_some_and(|f| f.width == app.preview()))
}

/// Renders the command a screenshot records and compares the pixels.
fn rerender_matches(command: &str, exported: &image::RgbaImage, dir: &std::path::Path) {
    let cli = dir.join("cli.png");
    let mut args = command.split(' ');
    assert_eq!(args.next(), Some("hypercast"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hypercast"))
        .args(args)
        .arg("-o")
        .arg(&cli)
        .arg("--frames=0")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{command}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let b = image::open(&cli).unwrap().to_rgba8();
    assert_eq!(exported.dimensions(), b.dimensions());
    let worst = exported
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap();
    assert!(worst <= 2, "the export differs from `{command}` by {worst}");
}

#[test]
fn exported_screenshots_match_hypercast_render() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("export");
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let mut app = IdeApp::new(Some(path.clone()), None);
    app.prefs.preview = Some(64);
    app.apply(Command::Orbit(0, 25.0, -10.0));
    app.apply(Command::Zoom(0, 1.3));
    app.apply(Command::Pan(0, 10.0, 5.0, 200.0));
    let mut look = app.prefs.look.clone();
    look.shading.material.color = glam::DVec3::new(0.2, 0.6, 0.9);
    look.tracing.newton_iterations = 5;
    app.apply(Command::SetLook(Box::new(look)));
    tick_until(&mut app, "the panes", all_drawn);

    // Both panes side by side, at a size unlike the preview's.
    app.prefs.export.width = 96;
    app.prefs.export.height = 64;
    app.prefs.export.all_panes = true;
    let exported = dir.join("both.png");
    let message = app.export_to(&exported).unwrap();
    assert!(message.contains("192x64"), "{message}");
    let bytes = std::fs::read(&exported).unwrap();
    let get = |k: &str| common::png_text(&bytes, k);
    assert_eq!(get("Source"), path.display().to_string());
    assert_eq!(get("hypercast:modes"), "general,exact");
    let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (192, 64));
    rerender_matches(&get("hypercast:command"), &img, &dir);

    // An unlinked pane with its own camera: one command per pane, and each reproduces its half.
    app.apply(Command::SetLinked(1, false));
    app.apply(Command::Orbit(1, -60.0, 0.0));
    let message = app.export_to(&exported).unwrap();
    assert!(message.contains("192x64"), "{message}");
    let bytes = std::fs::read(&exported).unwrap();
    let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
    for (k, x0) in [(1, 0), (2, 96)] {
        let command = common::png_text(&bytes, &format!("hypercast:command:{k}"));
        let half = image::imageops::crop_imm(&img, x0, 0, 96, 64).to_image();
        rerender_matches(&command, &half, &dir);
    }

    // The focused pane alone, to the default file beside the model (the Ctrl+E path).
    app.prefs.export.all_panes = false;
    app.apply(Command::Focus(1));
    app.apply(Command::Export);
    let single = image::open(path.with_extension("png")).unwrap().to_rgba8();
    assert_eq!(single.dimensions(), (96, 64));
    assert!(app.status.contains("exported 96x64"), "{}", app.status);
}

#[test]
fn unlinked_panes_move_alone_and_dragging_draws_small_on_software() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("panes");
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let mut app = IdeApp::new(Some(path), None);
    app.prefs.preview = Some(160);
    app.apply(Command::AddPane);
    assert_eq!(app.panes.len(), 3);
    assert_eq!(app.panes[2].state.mode, hypercast::scene::Mode::Procedural);
    tick_until(&mut app, "three panes", all_drawn);
    let before: Vec<_> = (0..3).map(|i| app.pane_settings(i, 8, 8).camera).collect();

    app.apply(Command::SetLinked(2, false));
    app.apply(Command::Orbit(2, 40.0, 0.0));
    let after: Vec<_> = (0..3).map(|i| app.pane_settings(i, 8, 8).camera).collect();
    assert_eq!(after[..2], before[..2], "the linked panes stay");
    assert_ne!(after[2], before[2], "the unlinked pane moved");
    app.apply(Command::Orbit(0, 40.0, 0.0));
    let moved: Vec<_> = (0..3).map(|i| app.pane_settings(i, 8, 8).camera).collect();
    assert_eq!(moved[0], moved[1], "linked panes share the camera");
    assert_ne!(moved[0], before[0]);
    assert_eq!(
        moved[2], after[2],
        "the unlinked pane ignores the shared camera"
    );

    // While the user drags, a software adapter draws at half size; after the pause, at full size.
    if app.software() {
        tick_until(&mut app, "every pane", |a| a.idle() && all_drawn(a));
        app.apply(Command::Orbit(0, 5.0, 0.0));
        assert_eq!(app.render_size(0), [80, 80]);
        tick_until(&mut app, "a reduced frame", |a| {
            a.panes[0].frame.as_ref().is_some_and(|f| f.width == 80)
        });
        tick_until(&mut app, "full size again", |a| a.idle() && all_drawn(a));
        assert_eq!(app.render_size(0), [160, 160]);
    }
    app.apply(Command::RemovePane(0));
    assert_eq!(app.panes.len(), 2);
    assert!(
        !app.panes[1].state.linked,
        "the right panes kept their state"
    );
}

#[test]
fn a_new_file_opens_empty_and_the_first_save_creates_it() {
    let dir = temp_dir("new");
    let path = dir.join("new.hf");
    let mut app = IdeApp::new(Some(path.clone()), None);
    assert_eq!(app.work.doc.text(), "");
    assert_eq!(app.work.doc.path.as_deref(), Some(path.as_path()));
    assert!(app.status.contains("is a new file"), "{}", app.status);
    assert!(!path.exists(), "nothing is written before a save");
    app.type_text(MODEL);
    app.apply(Command::Save);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), MODEL);
    assert!(!app.work.doc.dirty());
}

#[test]
fn opening_another_model_never_loses_an_edit() {
    let dir = temp_dir("open");
    let (a, b, c) = (dir.join("a.hf"), dir.join("b.hf"), dir.join("c.hf"));
    std::fs::write(&a, MODEL).unwrap();
    std::fs::write(&b, MODEL.replace("1.5", "0.5")).unwrap();
    let mut app = IdeApp::new(Some(a.clone()), None);
    let edited = MODEL.replace("1.5", "1.25");
    app.type_text(&edited);
    assert!(app.work.doc.dirty());

    app.apply(Command::Open(b.clone()));
    assert!(app.work.pending.is_some(), "the open waits for an answer");
    assert_eq!(app.work.doc.text(), edited);
    app.apply(Command::CancelOpen);
    assert_eq!(
        (app.work.pending.clone(), app.work.doc.text()),
        (None, edited.as_str())
    );

    // Saving first writes the edit, then opens.
    app.apply(Command::Open(b.clone()));
    app.apply(Command::SaveThenOpen);
    assert_eq!(std::fs::read_to_string(&a).unwrap(), edited);
    assert_eq!(app.work.doc.path.as_deref(), Some(b.as_path()));
    assert_eq!(app.work.doc.text(), MODEL.replace("1.5", "0.5"));

    // Discarding is explicit.
    app.type_text("broken(");
    app.apply(Command::OpenExample(0));
    assert!(app.work.pending.is_some());
    app.apply(Command::Discard);
    assert!(app.work.name.ends_with("(example)"), "{}", app.work.name);
    assert_eq!(
        std::fs::read_to_string(&b).unwrap(),
        MODEL.replace("1.5", "0.5")
    );

    // Save As gives the example a file, which is then watched, saved and listed as recent.
    app.apply(Command::SaveAs(c.clone()));
    assert_eq!(std::fs::read_to_string(&c).unwrap(), app.work.doc.text());
    assert!(!app.work.doc.dirty());
    assert!(
        app.prefs.recent[0].ends_with("c.hf"),
        "{:?}",
        app.prefs.recent
    );
    assert!(app.prefs.recent.iter().any(|f| f.ends_with("b.hf")));

    // A file that can't be read changes nothing.
    app.apply(Command::Open(dir.clone()));
    assert!(app.status.contains("can't open"), "{}", app.status);
    assert_eq!(app.work.doc.path.as_deref(), Some(c.as_path()));
}

#[test]
fn the_session_is_kept_across_runs() {
    let dir = temp_dir("session");
    let (model, session) = (dir.join("m.hf"), dir.join("state/session.json"));
    std::fs::write(&model, MODEL).unwrap();
    let mut app = IdeApp::with_session(Some(model.clone()), None, Some(session.clone()));
    app.apply(Command::Orbit(0, 30.0, 12.0));
    app.apply(Command::SetLinked(1, false));
    app.apply(Command::Zoom(1, 2.0));
    let mut look = app.prefs.look.clone();
    look.shading.background = glam::DVec3::new(1.0, 1.0, 1.0);
    look.tracing.sampling = hypercast::scene::Sampling::Steps(77);
    app.apply(Command::SetLook(Box::new(look)));
    app.apply(Command::SetOnSaveOnly(true));
    let saved = app.session();
    let _ = app.keep_session(true);
    drop(app);

    // No file on the command line: the last one comes back, as it was left.
    let again = IdeApp::with_session(None, None, Some(session.clone()));
    assert_eq!(
        again
            .work
            .doc
            .path
            .as_deref()
            .map(|p| p.canonicalize().unwrap()),
        Some(model.canonicalize().unwrap())
    );
    assert_eq!(again.session(), saved);
    assert_eq!(again.pane_view(1).zoom, 2.0);
    assert!(again.prefs.on_save_only);
    assert!(!again.panes[1].state.linked);
}

#[test]
fn a_number_edit_is_drawn_at_once_on_the_lifted_pipeline_of_its_shape() {
    use hypercast::ide::compile::{Compiler, IDLE};
    if !gpu_or_skip() {
        return;
    }
    let gpu = std::sync::Arc::new(hypercast::render::Gpu::new().unwrap());
    let mut c = Compiler::spawn(Some(gpu), None).unwrap();
    let wait = Duration::from_secs(60);
    c.submit(MODEL, None, Instant::now(), None, None);
    let first = c.outcomes.recv_timeout(wait).unwrap();
    assert!(!first.provisional);
    // Once the thread has been idle, it builds this shape's lifted pipeline (the next job waits for it).
    std::thread::sleep(IDLE + Duration::from_millis(200));
    let g = c.submit(
        &MODEL.replace("1.5", "1.25"),
        None,
        Instant::now(),
        None,
        None,
    );
    let quick = c.outcomes.recv_timeout(wait).unwrap();
    assert_eq!(quick.generation, g);
    assert!(
        quick.provisional,
        "a number edit comes first on the lifted pipeline"
    );
    assert!(matches!(&quick.pipeline, Some(Ok(p)) if p.lifted()));
    let own = c.outcomes.recv_timeout(wait).unwrap();
    assert_eq!(own.generation, g);
    assert!(!own.provisional);
    assert!(matches!(&own.pipeline, Some(Ok(p)) if !p.lifted()));
    // A changed operation is another shape: no provisional outcome.
    let g = c.submit(
        &MODEL.replace("1.5);", "1.5) + x[1];"),
        None,
        Instant::now(),
        None,
        None,
    );
    let next = c.outcomes.recv_timeout(wait).unwrap();
    assert_eq!(next.generation, g);
    assert!(!next.provisional);
}

#[test]
fn a_new_material_lights_the_panes_again_without_tracing_them() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("relight");
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let mut app = IdeApp::new(Some(path), None);
    app.prefs.preview = Some(64);
    tick_until(&mut app, "the panes", all_drawn);
    let before: Vec<Vec<u8>> = app
        .panes
        .iter()
        .map(|p| p.frame.as_ref().unwrap().rgba.clone())
        .collect();
    let mut look = app.prefs.look.clone();
    look.shading.material.color = glam::DVec3::new(0.9, 0.2, 0.1);
    look.shading.background = glam::DVec3::new(0.1, 0.1, 0.3);
    app.apply(Command::SetLook(Box::new(look)));
    let lit_again = |a: &IdeApp| {
        a.panes
            .iter()
            .all(|p| p.frame.as_ref().is_some_and(|f| f.reshaded_ms.is_some()))
    };
    tick_until(&mut app, "the panes lit again", lit_again);
    // The same pixels as tracing the model again with the new look.
    for (i, p) in app.panes.iter().enumerate() {
        let got = p.frame.as_ref().unwrap();
        assert_ne!(got.rgba, before[i], "pane {i} shows the new look");
        let worst = gap_to_a_fresh_trace(&app, i);
        assert!(worst <= 2, "pane {i} differs by {worst}");
    }
    // Moving the camera needs a trace.
    app.apply(Command::Orbit(0, 30.0, 0.0));
    tick_until(&mut app, "the panes traced again", |a| {
        a.panes.iter().all(|p| {
            p.frame
                .as_ref()
                .is_some_and(|f| f.width == a.preview() && f.reshaded_ms.is_none())
        })
    });
}

/// A model without `-- @bbox` is framed by its bounds (from the bounds thread) when it is opened and on
/// F (fit), never after an edit: the view must not jump while the user types.
#[test]
fn a_model_without_a_box_is_framed_by_its_bounds_on_open_and_on_fit_only() {
    let dir = temp_dir("bounds");
    let model = dir.join("small.hf");
    let ball = |x: f64| {
        format!("ball(x[3], a[1])\n{{\n  array c[3];\n  c = [{x}, 0, 0];\n  ball = hfSphere(x, c, 0.5);\n}}\n")
    };
    std::fs::write(&model, ball(1.0)).unwrap();
    let mut app = IdeApp::with_session(Some(model.clone()), None, None);
    tick_until(&mut app, "the bounds", |a| a.framed.is_some());
    let b = app.framed.unwrap().bbox;
    assert!(
        (b.min.x - 0.5).abs() < 0.05 && (b.max.x - 1.5).abs() < 0.05,
        "{b:?}"
    );
    assert_eq!(
        app.frame().0,
        b,
        "the view frames the bounds, not hfp's box"
    );
    // An edit that moves the ball keeps the view where it was.
    let generation = |a: &IdeApp| a.shown.good.as_ref().map_or(0, |g| g.generation);
    let before = generation(&app);
    app.type_text(&ball(4.0));
    tick_until(&mut app, "the edit", |a| generation(a) > before);
    for _ in 0..20 {
        app.tick(&egui::Context::default());
        std::thread::sleep(Duration::from_millis(5));
    }
    assert_eq!(app.frame().0, b, "an edit does not frame the model again");
    // F frames it again, by the new bounds.
    app.apply(Command::Fit);
    tick_until(&mut app, "the new bounds", |a| {
        a.framed.is_some_and(|f| (f.bbox.max.x - 4.5).abs() < 0.05)
    });
    assert_eq!(app.frame().0, app.framed.unwrap().bbox);
}

/// A click on a pane takes the surface point under it, and the model's variables get their values there
/// (the editor shows them on hover); a click off the model keeps the last point.
#[test]
fn a_click_on_a_pane_gives_the_models_values_at_that_point() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("probe");
    let path = dir.join("ball.hf");
    let model = "-- @bbox -2,-2,-2,2,2,2\nball(x[3], a[1])\n{\n  r = 1.5;\n  d = x[1]*x[1] + x[2]*x[2] + x[3]*x[3];\n  ball = r*r - d;\n}\n";
    std::fs::write(&path, model).unwrap();
    let mut app = IdeApp::new(Some(path), None);
    app.prefs.preview = Some(64);
    tick_until(&mut app, "the panes", all_drawn);
    app.apply(Command::Probe(0, 0.5, 0.5));
    let p = app
        .probe
        .clone()
        .expect("the middle of the pane is on the ball");
    assert!((p.point.length() - 1.5).abs() < 1e-3, "{:?}", p.point);
    assert!(p.f.abs() < 1e-3, "on the surface F is 0: {}", p.f);
    assert!(p.describe("R").unwrap().starts_with("r = 1.500000\n"));
    // d = |p|² at a point on the sphere of radius 1.5, to the f32 depth's rounding.
    let d = p.describe("d").unwrap();
    let value: f64 = d
        .strip_prefix("d = ")
        .and_then(|rest| rest.lines().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{d}"));
    assert!((value - 2.25).abs() < 1e-5, "{d}");
    assert!(app.status.contains("hover a variable"), "{}", app.status);
    // A corner of the view misses the ball: the last point stays.
    app.apply(Command::Probe(0, 0.01, 0.01));
    assert_eq!(app.probe, Some(p));
}

/// A 900×600 window on the ball model in a fresh folder (the test's `name`), once every pane has drawn
/// and been laid out.
fn ball_window(name: &str) -> (std::path::PathBuf, Harness<'static, IdeApp>) {
    let dir = temp_dir(name);
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let mut h = Harness::builder()
        .with_size([900.0, 600.0])
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(move |cc| IdeApp::for_window(Some(path), cc, None));
    step_until(&mut h, "every pane's frame", |a| {
        a.idle()
            && a.panes
                .iter()
                .all(|p| p.frame.is_some() && p.rect.is_some())
    });
    (dir, h)
}

#[test]
fn a_mesh_exports_off_the_ui_thread_and_shows_as_a_wireframe_over_the_pane() {
    if !gpu_or_skip() {
        return;
    }
    let (dir, mut h) = ball_window("mesh");
    let before = h.render().unwrap();

    // A format nobody reads is refused with a message, and nothing starts.
    h.state_mut()
        .apply(Command::MeshExportTo(dir.join("ball.step")));
    assert!(
        h.state().status.contains("unknown mesh format"),
        "{}",
        h.state().status
    );
    assert!(h.state().mesh_job.is_none());

    h.state_mut().prefs.mesh.depth = 5;
    let out = dir.join("ball.stl");
    h.state_mut().apply(Command::MeshExportTo(out.clone()));
    assert!(h.state().mesh_job.is_some(), "{}", h.state().status);
    step_until(&mut h, "the mesh", |a| a.mesh_job.is_none());
    let status = h.state().status.clone();
    assert!(status.contains("closed and manifold"), "{status}");
    let m = h
        .state()
        .wireframe
        .clone()
        .expect("the mesh is kept for the wireframe");
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(bytes.len(), 84 + 50 * m.triangles.len());

    // The wireframe is drawn over the pane: its pixels change there, and only there.
    h.step();
    let after = h.render().unwrap();
    let ppp = h.ctx.pixels_per_point();
    let rects: Vec<egui::Rect> = h.state().panes.iter().map(|p| p.rect.unwrap()).collect();
    // The status bar's line at the bottom changes too.
    let status_top = after.height() as f32 / ppp - 30.0;
    let (mut inside, mut outside) = (0, 0);
    for (x, y, px) in after.enumerate_pixels() {
        let at = egui::pos2(x as f32 / ppp, y as f32 / ppp);
        if px != before.get_pixel(x, y) && at.y < status_top {
            if rects.iter().any(|r| r.expand(1.0).contains(at)) {
                inside += 1;
            } else {
                outside += 1;
            }
        }
    }
    assert!(inside > 500, "{inside} pixels of the panes changed");
    assert_eq!(outside, 0, "pixels changed outside the panes");

    // The wireframe is the mesh's front half, in the pane's pixels.
    let a = h.state();
    let f = a.panes[0].frame.as_ref().unwrap();
    let s = a.pane_settings(0, f.width, f.height);
    let edges =
        hypercast::ide::mesh_export::wireframe(&m, &s.camera, f.width, f.height, usize::MAX);
    let share = edges.len() as f64 / (3 * m.triangles.len()) as f64;
    assert!(
        (0.35..0.65).contains(&share),
        "{share} of the edges face the eye"
    );
    assert!(
        edges
            .iter()
            .flatten()
            .all(|p| (0.0..=f.width as f32).contains(&p[0])
                && (0.0..=f.height as f32).contains(&p[1]))
    );
}

/// View ▸ Speed against accuracy measures the shown program off the UI thread, charts it, and marks
/// each pane's own setting: a pane sampling 32 intervals measures as the sweep's `intervals=32`.
#[test]
fn speed_against_accuracy_runs_in_the_background_and_marks_each_pane() {
    if !gpu_or_skip() {
        return;
    }
    let (_dir, mut h) = ball_window("study");
    h.state_mut().prefs.look.tracing.sampling = hypercast::scene::Sampling::Steps(32);
    h.state_mut().apply(Command::StudyWindow(true));
    // A new window lays itself out on its first frame and shows on the next.
    h.step();
    h.step();
    h.get_by_label("Measure");
    h.state_mut().apply(Command::StartStudy);
    assert!(h.state().study_job.is_some(), "{}", h.state().status);
    // The UI keeps running while it measures.
    h.step();
    step_until(&mut h, "the study", |a| a.study_job.is_none());
    let a = h.state();
    let study = a.study.as_ref().unwrap_or_else(|| panic!("{}", a.status));
    assert_eq!(study.panes.len(), a.panes.len());
    let sweep = study
        .rows
        .iter()
        .find(|r| r.setting == "intervals=32")
        .expect("general mode's sweep");
    for (i, r) in &study.panes {
        assert_eq!(
            r.method,
            hypercast::study::Method::of(a.panes[*i].state.mode)
        );
        assert!(r.total_ms().is_finite() && r.errors.misclassified_pct.is_finite());
        if r.method == hypercast::study::Method::General {
            // The same settings, so the same work, pixel for pixel.
            assert_eq!(r.evals_per_pixel, sweep.evals_per_pixel);
            assert_eq!(r.errors, sweep.errors);
        }
    }
    // The reference row against itself, and a method at each of its settings.
    assert!(study.rows.iter().any(|r| r.setting.starts_with("reference")
        && r.errors == hypercast::accuracy::Errors::default()));
    assert!(
        study
            .rows
            .iter()
            .filter(|r| r.method == hypercast::study::Method::Robust)
            .count()
            >= 5
    );
    h.step();
    h.get_by_label("misclassified");
    h.get_by_label("depth error");
}

#[test]
fn a_textured_exact_pane_beside_a_general_one_reshades_on_a_texture_change() {
    use hypercast::texture::{Texture, TextureKind};
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("texture");
    let path = dir.join("ball.hf");
    std::fs::write(&path, MODEL).unwrap();
    let mut app = IdeApp::new(Some(path), None);
    app.prefs.preview = Some(64);
    tick_until(&mut app, "the panes", all_drawn);
    while app.panes.len() < 2 {
        app.apply(Command::AddPane);
    }
    app.apply(Command::SetPaneMode(1, hypercast::scene::Mode::Exact));
    tick_until(&mut app, "the exact pane", all_drawn);
    let plain = app.panes[1].frame.as_ref().unwrap().rgba.clone();
    let marble = Texture::parse("marble:scale=2,turbulence=0.6").unwrap();
    app.apply(Command::SetPaneTexture(1, Some(marble)));
    tick_until(&mut app, "the exact pane shaded again", |a| {
        a.panes[1]
            .frame
            .as_ref()
            .is_some_and(|f| f.reshaded_ms.is_some())
    });
    let got = app.panes[1].frame.as_ref().unwrap();
    assert_ne!(got.rgba, plain, "the texture shows");
    assert_eq!(
        app.pane_settings(0, 8, 8).material.texture.kind,
        TextureKind::None
    );
    // The same pixels as tracing the pane again with its texture.
    assert_eq!(app.pane_settings(1, 8, 8).material.texture, marble);
    let worst = gap_to_a_fresh_trace(&app, 1);
    assert!(worst <= 2, "differs by {worst}");
}

/// The largest channel difference between pane `i`'s frame and a fresh render of MODEL with the
/// pane's settings and mode.
fn gap_to_a_fresh_trace(app: &IdeApp, i: usize) -> u8 {
    gap_to(app, i, MODEL, None)
}

/// The largest channel difference between pane `i`'s frame and a fresh render of `text` alone in the
/// pane's mode, with the pane's settings, but `params` for a[] where given.
fn gap_to(app: &IdeApp, i: usize, text: &str, params: Option<&[f64]>) -> u8 {
    let program = hypercast::hyperfun::compile(text, &Default::default())
        .program
        .unwrap();
    let gpu = hypercast::render::Gpu::new().unwrap();
    let pipeline = gpu
        .pipeline(&hypercast::codegen::wgsl::generate(&program))
        .unwrap();
    let p = &app.panes[i];
    let got = p.frame.as_ref().unwrap();
    let mut s = app.pane_settings(i, got.width, got.height);
    if let Some(a) = params {
        s.params = a.to_vec();
    }
    let want = hypercast::shot::render_mode(&gpu, &pipeline, &program, &s, p.state.mode, 1)
        .unwrap()
        .frame;
    got.rgba
        .iter()
        .zip(&want.rgba)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap_or(0)
}

#[test]
fn a_morph_target_blends_in_one_shader_and_the_timeline_plays_and_scrubs() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("morph");
    let (ball, cube) = (dir.join("ball.hf"), dir.join("cube.hf"));
    std::fs::write(&ball, MODEL).unwrap();
    let cube_text =
        "cube(x[3], a[1]) { array c[3]; c = [0, 0, 0]; cube = hfBlock(x, c, 1, 1, 1); }\n";
    std::fs::write(&cube, cube_text).unwrap();
    let mut app = IdeApp::new(Some(ball), None);
    app.prefs.preview = Some(64);
    tick_until(&mut app, "the panes", all_drawn);
    let alone = app.panes[0].frame.as_ref().unwrap().rgba.clone();
    // A target with errors is refused with its place, and nothing changes.
    let broken = dir.join("broken.hf");
    std::fs::write(&broken, "b(x[3], a[1]) { b = ; }").unwrap();
    app.apply(Command::SetMorphTarget(Some(broken)));
    assert!(app.morph.is_none());
    assert!(app.status.contains("broken.hf:1:"), "{}", app.status);
    app.apply(Command::SetMorphTarget(Some(cube)));
    assert!(app.morph.is_some(), "{}", app.status);
    tick_until(&mut app, "the morph", |a| {
        a.morph_slot().is_some() && shows_current(a)
    });
    // At t = 0 the pane is the ball alone, pixel for pixel, and at t = 1 the cube alone.
    assert_eq!(app.timeline.t, 0.0);
    assert_eq!(app.panes[0].frame.as_ref().unwrap().rgba, alone);
    app.apply(Command::SetTimeline(1.0));
    tick_until(&mut app, "t = 1", shows_current);
    assert_eq!(gap_to(&app, 0, cube_text, Some(&[0.0])), 0);
    app.apply(Command::SetTimeline(0.5));
    tick_until(&mut app, "t = 0.5", shows_current);
    let half = app.panes[0].frame.as_ref().unwrap().rgba.clone();
    assert_ne!(half, alone);
    // Playing moves the time on, with the frames; pausing holds it.
    app.apply(Command::Play(true));
    let start = app.timeline.t;
    tick_until(&mut app, "the timeline to move", |a| {
        (a.timeline.t - start).abs() > 0.05
    });
    app.apply(Command::Play(false));
    let held = app.timeline.t;
    tick_until(&mut app, "the last frame", shows_current);
    assert_eq!(app.timeline.t, held);
    // Without the target, the model alone again.
    app.apply(Command::SetMorphTarget(None));
    tick_until(&mut app, "the model alone", |a| {
        a.morph_slot().is_none() && shows_current(a)
    });
    assert_eq!(app.panes[0].frame.as_ref().unwrap().rgba, alone);
}

/// Whether pane 0 shows a frame traced with what its settings say now (the timeline's among them).
fn shows_current(a: &IdeApp) -> bool {
    all_drawn(a)
        && a.idle()
        && a.panes[0]
            .frame
            .as_ref()
            .is_some_and(|f| f.can_reshade(&a.pane_settings(0, f.width, f.height)))
}

#[test]
fn the_timeline_moves_an_a_entry_between_two_values() {
    use hypercast::ide::app::Animated;
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("timeline");
    let path = dir.join("ball.hf");
    let text = MODEL.replace("hfSphere(x, c, 1.5)", "hfSphere(x, c, 1 + a[1])");
    std::fs::write(&path, &text).unwrap();
    let mut app = IdeApp::new(Some(path), None);
    app.prefs.preview = Some(64);
    tick_until(&mut app, "the panes", all_drawn);
    app.apply(Command::ShowTimeline(true));
    app.apply(Command::SetAnimated(Animated::Param {
        index: 0,
        from: 0.0,
        to: 0.5,
    }));
    for (t, a1) in [(1.0, 0.5), (0.5, 0.25), (0.0, 0.0)] {
        app.apply(Command::SetTimeline(t));
        tick_until(&mut app, "the frame at its time", shows_current);
        assert_eq!(gap_to(&app, 0, &text, Some(&[a1])), 0, "t = {t}");
    }
    app.apply(Command::Play(true));
    tick_until(&mut app, "the timeline to move", |a| a.timeline.t > 0.05);
    app.apply(Command::Play(false));
    let held = app.timeline.t;
    tick_until(&mut app, "the last frame", shows_current);
    assert_eq!(app.timeline.t, held);
}
