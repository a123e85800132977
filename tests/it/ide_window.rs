//! The IDE's window as a newcomer meets it, in egui_kittest with the wgpu renderer: a new file, help with
//! the library while typing, and a layout that follows the window's size.

use super::ide::{gpu_or_skip, step_until, temp_dir};
use eframe::egui;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use hypercast::ide::app::{Command, IdeApp};

fn window(path: std::path::PathBuf, size: [f32; 2]) -> Harness<'static, IdeApp> {
    Harness::builder()
        .with_size(size)
        // The editor's text input has no accessible label (the line numbers beside it name nothing).
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(move |cc| IdeApp::for_window(Some(path), cc, None))
}

/// The character index of a byte offset in the editor's text.
fn chars(text: &str, byte: usize) -> usize {
    text[..byte].chars().count()
}

#[test]
fn a_new_file_gets_completion_hover_help_and_find() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("new-window");
    let path = dir.join("new.hf");
    let mut h = window(path.clone(), [1000.0, 640.0]);
    h.step();
    // `hypercast edit new.hf` on a missing file: an empty editor, and nothing written yet.
    assert_eq!(h.state().work.doc.text(), "");
    assert!(!path.exists());
    h.get_by_label_contains("is a new file");

    // Type a model with the keyboard; the first save creates the file.
    h.state_mut().apply(Command::Jump(0));
    h.step();
    let model =
        "ball(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  ball = hfSphere(x, c, 1.5);\n";
    h.event(egui::Event::Text(model.into()));
    h.step();
    h.event(egui::Event::Text("  ball = hfBl".into()));
    h.step();
    h.step();
    // The completion list offers both blends, with their arguments.
    h.get_by_label_contains("hfBlendUni(f1, f2, a0, a1, a2)");
    h.get_by_label_contains("hfBlendInt(f1, f2, a0, a1, a2)");
    // Down, then Enter, takes the second: the names are in alphabetical order.
    h.key_press(egui::Key::ArrowDown);
    h.step();
    h.key_press(egui::Key::Enter);
    h.step();
    h.step();
    let text = h.state().work.doc.text().to_string();
    assert!(text.ends_with("  ball = hfBlendUni"), "{text:?}");
    assert!(
        h.query_by_label_contains("hfBlendInt(f1, f2, a0, a1, a2)")
            .is_none(),
        "the list closed"
    );
    h.event(egui::Event::Text("(ball, ball, 1, 1, 1);\n}\n".into()));
    h.step();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    h.step();
    let saved = std::fs::read_to_string(&path).expect("the first save creates the file");
    assert!(
        saved.contains("hfBlendUni(ball, ball, 1, 1, 1);"),
        "{saved}"
    );

    // Hovering a call shows its signature, the arguments' kinds and what it does.
    step_until(&mut h, "the editor's layout", |a| a.editor.is_some());
    let at = saved.find("hfSphere").unwrap() + 3;
    let pos = h
        .state()
        .editor
        .as_ref()
        .unwrap()
        .char_rect(chars(&saved, at))
        .center();
    h.hover_at(pos);
    // The tooltip shows after egui's hover delay (half a second at 60 steps a second).
    for _ in 0..45 {
        h.step();
    }
    h.get_by_label_contains("x: array, center: array, R: number");

    // Ctrl+F finds, case ignored; replace-all edits the buffer; Ctrl+G goes to a line.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::F);
    h.step();
    assert!(h.state().find.is_some(), "Ctrl+F opens the find bar");
    h.state_mut().find.as_mut().unwrap().query = "HFSPHERE".into();
    h.state_mut().apply(Command::FindNext { backwards: false });
    h.step();
    h.step();
    let start = saved.find("hfSphere").unwrap();
    assert_eq!(
        h.state().editor.as_ref().unwrap().cursor,
        Some((start, start + 8)),
        "the match is selected"
    );
    {
        let f = h.state_mut().find.as_mut().unwrap();
        f.query = "1.5".into();
        f.with = "1.25".into();
    }
    h.state_mut().apply(Command::ReplaceAll);
    assert!(h.state().work.doc.text().contains("hfSphere(x, c, 1.25)"));
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::G);
    h.step();
    assert!(h.state().goto.is_some(), "Ctrl+G opens the line field");
    h.state_mut().apply(Command::GoToLine(3));
    h.step();
    h.step();
    let line3 = saved.find("  array").unwrap();
    assert_eq!(
        h.state().editor.as_ref().unwrap().cursor,
        Some((line3, line3))
    );
}

/// The pixels of a frame that hit the model, and the widest extent of its silhouette across the shorter
/// side, as shares.
fn coverage(f: &hypercast::render::Frame) -> (f64, f64) {
    let (w, h) = (f.width as usize, f.height as usize);
    let hit = |x: usize, y: usize| f.depth[y * w + x].is_finite();
    let hits = (0..w * h).filter(|&k| hit(k % w, k / w)).count();
    let xs: Vec<usize> = (0..w).filter(|&x| (0..h).any(|y| hit(x, y))).collect();
    let ys: Vec<usize> = (0..h).filter(|&y| (0..w).any(|x| hit(x, y))).collect();
    let span = |v: &[usize]| v.last().map_or(0, |l| l - v[0] + 1);
    let across = span(&xs).max(span(&ys)) as f64 / w.min(h) as f64;
    (hits as f64 / (w * h) as f64, across)
}

#[test]
fn the_editor_and_the_panes_follow_the_window() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("layout");
    let path = dir.join("small.hf");
    // No `-- @bbox`: a small ball far from hfp's [-10,10]³ box's centre.
    std::fs::write(
        &path,
        "ball(x[3], a[1])\n{\n  array c[3];\n  c = [3, 1, 0];\n  ball = hfSphere(x, c, 0.5);\n}\n",
    )
    .unwrap();
    let mut h = window(path, [1000.0, 600.0]);
    // Settled: framed, nothing waiting, and every pane drawn at the size asked for now (on a software
    // adapter that may stay the preview's, when the full size would take long).
    let settled = |a: &IdeApp| {
        a.idle()
            && a.framed.is_some()
            && a.panes.iter().all(|p| p.shown.is_some())
            && (0..a.panes.len()).all(|i| a.pane_fits(i))
    };
    step_until(&mut h, "the first frames", settled);
    let small = h.state().editor.as_ref().unwrap().rect;
    let shown_small = h.state().panes[0].shown.unwrap();
    let f = h.state().panes[0].frame.clone().unwrap();
    // Drawn at the shape of its area.
    assert!(
        shown_small[1] > shown_small[0],
        "two panes side by side are tall"
    );
    let shape = |s: [u32; 2]| f64::from(s[0]) / f64::from(s[1]);
    assert!(
        (shape([f.width, f.height]) - shape(shown_small)).abs() < 0.03 * shape(shown_small),
        "{}x{} in {shown_small:?}",
        f.width,
        f.height
    );
    // Framed by its bounds, the ball fills the pane.
    let (hits, across) = coverage(&f);
    assert!(hits >= 0.1, "{hits}");
    assert!(across >= 0.6, "{across}");

    h.set_size(egui::vec2(1000.0, 800.0));
    step_until(&mut h, "the frames at the new size", |a| {
        settled(a) && a.panes[0].shown != Some(shown_small)
    });
    let app = h.state();
    let tall = app.editor.as_ref().unwrap().rect;
    // The editor fills its column: 200 points more window, about 200 points more editor.
    let grown = tall.height() - small.height();
    assert!((grown - 200.0).abs() < 30.0, "the editor grew by {grown}");
    let shown = app.panes[0].shown.unwrap();
    let ppp = h.ctx.pixels_per_point();
    assert!(
        (shown[1] as f32 - shown_small[1] as f32 - 200.0 * ppp).abs() < 30.0 * ppp,
        "{shown_small:?} -> {shown:?}"
    );
    let f = app.panes[0].frame.as_ref().unwrap();
    assert!(
        (shape([f.width, f.height]) - shape(shown)).abs() < 0.03 * shape(shown),
        "{}x{} in {shown:?}",
        f.width,
        f.height
    );
}

/// A full window on the cup after an edit broke it: the error is listed at its line, the panes keep the
/// last good frames, filling the centre. With `HYPERCAST_SCREENSHOT=PATH` the window is also written there
/// as a PNG (the README's picture).
#[test]
fn a_broken_edit_keeps_the_last_frames_in_a_full_window() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("cup");
    let path = dir.join("cup.hf");
    let cup = include_str!("../../examples/cup.hf");
    std::fs::write(&path, cup).unwrap();
    let mut h = window(path, [1280.0, 760.0]);
    let screenshot = std::env::var_os("HYPERCAST_SCREENSHOT");
    if screenshot.is_some() {
        // The picture is worth the wait: previews of the window's full size.
        h.state_mut().prefs.preview = Some(640);
    }
    // On a software adapter the cup's full-size frames would take over FULL_SIZE_WAIT, so the panes
    // may stay at the preview's size: every pane drawn at the size asked for now.
    let drawn = |a: &IdeApp| a.idle() && (0..a.panes.len()).all(|i| a.pane_fits(i));
    step_until(&mut h, "the cup", drawn);
    let before: Vec<_> = h
        .state()
        .panes
        .iter()
        .map(|p| p.frame.as_ref().unwrap().rgba.clone())
        .collect();
    // Break line 27 as a slip of the hand would: a missing operand after `&`.
    let broken = cup.replace("& (x[3] - 3.05) & lip", "& (x[3] - 3.05) & ");
    h.state_mut().type_text(&broken);
    step_until(&mut h, "the error", |a| !a.shown.diagnostics.is_empty());
    h.get_by_label_contains("27:");
    for _ in 0..5 {
        h.step();
    }
    let app = h.state();
    for (p, old) in app.panes.iter().zip(&before) {
        assert_eq!(
            &p.frame.as_ref().unwrap().rgba,
            old,
            "the last good frame stays"
        );
        let r = p.rect.unwrap();
        assert!(r.height() > 400.0, "the pane fills the centre: {r:?}");
    }
    if let Some(out) = screenshot {
        h.render().unwrap().save(out).unwrap();
    }
}

/// Typing at the end of a line wider than the editor scrolls the editor once, and then the window is
/// idle. The editor used to ask egui to scroll to the cursor in every frame (a stored cursor read back
/// as the wrong type never matched); where the cursor's rect runs past the text, at a long line's end,
/// that scroll never arrived, and the window repainted without end (on a software adapter, two cores).
#[test]
fn typing_at_a_long_lines_end_leaves_the_window_idle() {
    if !gpu_or_skip() {
        return;
    }
    let dir = temp_dir("long-line");
    let path = dir.join("long.hf");
    let comment = format!("-- {}\n", "a comment wider than the editor ".repeat(8));
    let model =
        "ball(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  ball = hfSphere(x, c, 1);\n}\n";
    std::fs::write(&path, format!("{comment}{model}")).unwrap();
    let mut h = window(path, [1000.0, 600.0]);
    step_until(&mut h, "the first frames", |a| {
        a.idle() && a.panes.iter().all(|p| p.shown.is_some())
    });
    // Nothing compiles on a keystroke, so only the editor has a reason to paint again.
    h.state_mut().prefs.on_save_only = true;
    let end = comment.len() as u32 - 1;
    h.state_mut().apply(Command::Jump(end));
    h.step();
    h.event(egui::Event::Text("!".into()));
    h.step();
    assert!(h
        .state()
        .work
        .doc
        .text()
        .starts_with(&format!("{}!", &comment[..end as usize])));
    // A few frames to scroll and settle; without end, `try_run` says who kept asking.
    if let Err(e) = h.try_run() {
        panic!("the window keeps repainting after one keystroke: {e}");
    }
    // While a keystroke waits for the typing pause to compile, the window sleeps until then rather
    // than painting every frame of the pause, and the pause still ends in a compile.
    h.state_mut().prefs.on_save_only = false;
    h.event(egui::Event::Text("?".into()));
    h.step();
    if let Err(e) = h.try_run() {
        panic!("the window repaints through the typing pause: {e}");
    }
    assert!(!h.state().idle(), "the keystroke waits for the pause");
    step_until(&mut h, "the compile after the pause", |a| a.idle());
}
