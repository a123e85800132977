//! The panels: they draw the IDE's state and return [`Command`]s, which [`IdeApp::apply`] carries out once
//! per frame, so no widget mutates deep state. The only state written here directly is the editor's buffer
//! (through [`IdeApp::type_text`]) and the layout measurements the session keeps.

use super::app::{Command, IdeApp, Pending, MAX_PANES};
use super::document::{diff, Resolution};
use super::examples::EXAMPLES;
use super::session::ExportChoice;
use crate::diag::{LineIndex, Severity};
use crate::scene::{Aabb, Material, Mode, Sampling};
use eframe::egui;
use glam::DVec3;

/// Draws the whole window; returns what the user asked for.
pub fn panels(app: &mut IdeApp, ui: &mut egui::Ui) -> Vec<Command> {
    let mut out = Vec::new();
    let ctx = ui.ctx().clone();
    shortcuts(&ctx, &mut out);
    app.window = ctx
        .input(|i| i.viewport().inner_rect)
        .map(|r| [r.width(), r.height()]);
    // Panels paint no background of their own: the window is cleared to the panel colour already
    // (`clear_color`), and on a software renderer every full-window layer costs about a third of a
    // frame.
    let side = egui::Frame::side_top_panel(ui.style()).fill(egui::Color32::TRANSPARENT);
    let central = egui::Frame::central_panel(ui.style()).fill(egui::Color32::TRANSPARENT);
    egui::Panel::top("menu")
        .frame(side)
        .show(ui, |ui| menu_bar(app, ui, &mut out));
    egui::Panel::bottom("status")
        .frame(side)
        .show(ui, |ui| status_bar(app, ui));
    egui::Panel::bottom("diagnostics")
        .frame(side)
        .resizable(true)
        .default_size(110.0)
        .show(ui, |ui| diagnostics(app, ui, &mut out));
    dialogs(app, &ctx, &mut out);
    if app.show_settings {
        egui::Panel::right("settings")
            .frame(side)
            .resizable(true)
            .default_size(270.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| settings(app, ui, &mut out));
            });
    }
    let editor = egui::Panel::left("editor")
        .frame(side)
        .resizable(true)
        .default_size(app.editor_width.unwrap_or(430.0))
        .show(ui, |ui| editor(app, ui));
    app.editor_width = Some(editor.response.rect.width());
    egui::CentralPanel::default()
        .frame(central)
        .show(ui, |ui| viewports(app, ui, &mut out));
    out
}

fn shortcuts(ctx: &egui::Context, out: &mut Vec<Command>) {
    let cmd = egui::Modifiers::COMMAND;
    let shift = egui::Modifiers::COMMAND | egui::Modifiers::SHIFT;
    ctx.input_mut(|i| {
        if i.consume_key(shift, egui::Key::S) {
            out.push(Command::SaveAsDialog);
        }
        for (key, c) in [
            (egui::Key::S, Command::Save),
            (egui::Key::O, Command::OpenDialog),
            (egui::Key::R, Command::Reload),
            (egui::Key::E, Command::Export),
        ] {
            if i.consume_key(cmd, key) {
                out.push(c);
            }
        }
    });
    // F fits the view, unless the editor (or any text field) has the keyboard.
    let typing = ctx.memory(|m| m.focused().is_some());
    if !typing && ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::F)) {
        out.push(Command::Fit);
    }
}

fn menu_bar(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| {
            if ui
                .add(egui::Button::new("Open…").shortcut_text("Ctrl+O"))
                .clicked()
            {
                out.push(Command::OpenDialog);
            }
            ui.horizontal(|ui| {
                let r = ui.add(
                    egui::TextEdit::singleline(&mut app.open_path)
                        .hint_text("or type a path")
                        .desired_width(180.0),
                );
                let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if (ui.button("Open").clicked() || enter) && !app.open_path.trim().is_empty() {
                    out.push(Command::Open(app.open_path.trim().into()));
                }
            });
            ui.menu_button("Open example", |ui| {
                for (k, (name, _)) in EXAMPLES.iter().enumerate() {
                    if ui.button(*name).clicked() {
                        out.push(Command::OpenExample(k));
                    }
                }
            });
            ui.add_enabled_ui(!app.recent.is_empty(), |ui| {
                ui.menu_button("Recent files", |ui| {
                    for f in &app.recent {
                        if ui.button(f.display().to_string()).clicked() {
                            out.push(Command::Open(f.clone()));
                        }
                    }
                });
            });
            ui.separator();
            if ui
                .add(egui::Button::new("Save").shortcut_text("Ctrl+S"))
                .clicked()
            {
                out.push(Command::Save);
            }
            if ui
                .add(egui::Button::new("Save As…").shortcut_text("Ctrl+Shift+S"))
                .clicked()
            {
                out.push(Command::SaveAsDialog);
            }
            if ui
                .add(egui::Button::new("Reload").shortcut_text("Ctrl+R"))
                .clicked()
            {
                out.push(Command::Reload);
            }
            ui.separator();
            if ui.button("Export screenshot…").clicked() {
                out.push(Command::ExportDialog(true));
            }
            if ui
                .add(egui::Button::new("Export again").shortcut_text("Ctrl+E"))
                .on_hover_text("with the last choices, to the file beside the model")
                .clicked()
            {
                out.push(Command::Export);
            }
        });
        ui.menu_button("View", |ui| {
            if ui
                .add_enabled(app.panes.len() < MAX_PANES, egui::Button::new("Add a pane"))
                .clicked()
            {
                out.push(Command::AddPane);
            }
            if ui
                .add(egui::Button::new("Fit").shortcut_text("F"))
                .clicked()
            {
                out.push(Command::Fit);
            }
            if ui.button("Reset the camera").clicked() {
                out.push(Command::ResetView);
            }
            let mut s = app.show_settings;
            if ui.checkbox(&mut s, "Settings panel").changed() {
                out.push(Command::ShowSettings(s));
            }
        });
        ui.separator();
        let mut on_save = app.on_save_only;
        if ui
            .checkbox(&mut on_save, "on save only")
            .on_hover_text("recompile when the file is saved, not after a pause in typing")
            .changed()
        {
            out.push(Command::SetOnSaveOnly(on_save));
        }
    });
}

fn status_bar(app: &IdeApp, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        let dirty = if app.doc.dirty() { " (modified)" } else { "" };
        ui.label(format!("{}{dirty}", app.name));
        ui.separator();
        if let Some(ms) = app.swap_latency_ms {
            ui.label(format!("hot swap {ms:.0} ms"))
                .on_hover_text("from the change (file write or typing pause) to the first new frame");
        }
        if let Some(e) = &app.gpu_error {
            ui.colored_label(egui::Color32::RED, e);
        }
        if app.software() {
            ui.label("software renderer")
                .on_hover_text("no GPU was found: Mesa draws on the CPU, so previews are small and drop to half size while you drag");
        }
        ui.label(&app.status);
    });
}

fn diagnostics(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let text = app.doc.text();
    let index = LineIndex::new(text);
    egui::ScrollArea::vertical().show(ui, |ui| {
        if app.shown.diagnostics.is_empty() {
            ui.label("no problems");
        }
        for d in &app.shown.diagnostics {
            let lc = index.line_col(text, d.span.start);
            let r = ui.add(
                egui::Label::new(
                    egui::RichText::new(format!("{lc}: {}", d.message))
                        .color(severity_color(d.severity)),
                )
                .sense(egui::Sense::click()),
            );
            if r.clicked() {
                out.push(Command::Jump(d.span.start));
            }
            if let Some(h) = &d.hint {
                r.on_hover_text(h);
            }
        }
    });
}

fn severity_color(s: Severity) -> egui::Color32 {
    match s {
        Severity::Error => egui::Color32::from_rgb(235, 80, 70),
        Severity::Warning => egui::Color32::from_rgb(225, 185, 60),
    }
}

fn dialogs(app: &mut IdeApp, ctx: &egui::Context, out: &mut Vec<Command>) {
    if let Some(c) = app.doc.conflict.clone() {
        egui::Window::new("The file changed on disk").show(ctx, |ui| {
            ui.label("You have unsaved edits, and the file changed on disk.");
            ui.horizontal(|ui| {
                if ui.button("Keep mine").clicked() {
                    out.push(Command::Resolve(Resolution::KeepMine));
                }
                if ui.button("Load theirs").clicked() {
                    out.push(Command::Resolve(Resolution::LoadTheirs));
                }
                ui.toggle_value(&mut app.show_diff, "Show the difference");
            });
            if app.show_diff {
                egui::ScrollArea::vertical()
                    .max_height(300.0)
                    .show(ui, |ui| {
                        ui.monospace(diff(app.doc.text(), &c.theirs));
                    });
            }
        });
    }
    if let Some(p) = &app.pending {
        let what = match p {
            Pending::File(f) => f.display().to_string(),
            Pending::Example(k) => EXAMPLES.get(*k).map_or("?", |e| e.0).to_string(),
        };
        egui::Window::new("Unsaved edits")
            .collapsible(false)
            .show(ctx, |ui| {
                ui.label(format!(
                    "{} has unsaved edits. Open {what} anyway?",
                    app.name
                ));
                ui.horizontal(|ui| {
                    if ui
                        .add_enabled(app.doc.path.is_some(), egui::Button::new("Save, then open"))
                        .clicked()
                    {
                        out.push(Command::SaveThenOpen);
                    }
                    if ui.button("Discard my edits").clicked() {
                        out.push(Command::Discard);
                    }
                    if ui.button("Cancel").clicked() {
                        out.push(Command::CancelOpen);
                    }
                });
            });
    }
    if app.show_export {
        let mut open = true;
        let mut e: ExportChoice = app.export;
        egui::Window::new("Export screenshot")
            .open(&mut open)
            .collapsible(false)
            .show(ctx, |ui| {
                egui::Grid::new("export").num_columns(2).show(ui, |ui| {
                    ui.label("size");
                    ui.horizontal(|ui| {
                        ui.add(
                            egui::DragValue::new(&mut e.width).range(1..=crate::render::MAX_SIZE),
                        );
                        ui.label("×");
                        ui.add(
                            egui::DragValue::new(&mut e.height).range(1..=crate::render::MAX_SIZE),
                        );
                        for n in [512, 1024, 2048] {
                            if ui.small_button(n.to_string()).clicked() {
                                (e.width, e.height) = (n, n);
                            }
                        }
                    });
                    ui.end_row();
                    ui.label("panes");
                    ui.horizontal(|ui| {
                        ui.radio_value(
                            &mut e.all_panes,
                            false,
                            format!("pane {}", app.focused + 1),
                        );
                        ui.radio_value(&mut e.all_panes, true, "all, side by side");
                    });
                    ui.end_row();
                });
                ui.label("The PNG records the model, the modes and every setting.");
                ui.horizontal(|ui| {
                    if ui.button("Save as…").clicked() {
                        out.push(Command::ExportPick);
                    }
                    let path = app.default_export_path();
                    if ui.button(format!("Save to {}", path.display())).clicked() {
                        out.push(Command::ExportTo(path));
                    }
                });
            });
        if e != app.export {
            out.push(Command::SetExport(e));
        }
        if !open {
            out.push(Command::ExportDialog(false));
        }
    }
}

fn vec3_edit(ui: &mut egui::Ui, v: &mut DVec3, speed: f64) {
    ui.horizontal(|ui| {
        for c in [&mut v.x, &mut v.y, &mut v.z] {
            ui.add(egui::DragValue::new(c).speed(speed));
        }
    });
}

fn color_edit(ui: &mut egui::Ui, c: &mut DVec3) {
    let mut rgb = [c.x as f32, c.y as f32, c.z as f32];
    if ui.color_edit_button_rgb(&mut rgb).changed() {
        *c = DVec3::new(f64::from(rgb[0]), f64::from(rgb[1]), f64::from(rgb[2]));
    }
}

fn material_edit(ui: &mut egui::Ui, m: &mut Material, id: &str) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        ui.label("colour");
        color_edit(ui, &mut m.color);
        ui.end_row();
        for (name, v, max) in [
            ("ambient", &mut m.ambient, 1.0),
            ("diffuse", &mut m.diffuse, 1.0),
            ("specular", &mut m.specular, 1.0),
            ("shininess", &mut m.shininess, 256.0),
        ] {
            ui.label(name);
            ui.add(egui::Slider::new(v, 0.0..=max));
            ui.end_row();
        }
    });
}

fn settings(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let mut look = app.look.clone();
    ui.heading("Ray casting");
    egui::Grid::new("raycast").num_columns(2).show(ui, |ui| {
        ui.label("intervals");
        ui.horizontal(|ui| {
            let mut kind = match look.sampling {
                Sampling::Auto => 0,
                Sampling::Steps(_) => 1,
                Sampling::Length(_) => 2,
            };
            let before = kind;
            egui::ComboBox::from_id_salt("sampling")
                .selected_text(["per pixel", "count", "length"][kind])
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut kind, 0, "per pixel")
                        .on_hover_text("one interval per pixel footprint");
                    ui.selectable_value(&mut kind, 1, "count")
                        .on_hover_text("this many across the box diagonal");
                    ui.selectable_value(&mut kind, 2, "length");
                });
            if kind != before {
                let diag = look.bbox.unwrap_or_default().diagonal();
                look.sampling = match kind {
                    1 => Sampling::Steps(64),
                    2 => Sampling::Length(diag / 64.0),
                    _ => Sampling::Auto,
                };
            }
            match &mut look.sampling {
                Sampling::Steps(n) => {
                    ui.add(egui::DragValue::new(n).range(1..=crate::scene::MAX_STEPS));
                }
                Sampling::Length(l) => {
                    ui.add(egui::DragValue::new(l).speed(0.001).range(1e-6..=1e6));
                }
                Sampling::Auto => {}
            }
        });
        ui.end_row();
        ui.label("Newton iterations");
        ui.add(egui::DragValue::new(&mut look.newton_iterations).range(0..=64));
        ui.end_row();
        ui.label("tolerance");
        ui.add(
            egui::DragValue::new(&mut look.tolerance)
                .speed(1e-7)
                .range(1e-12..=1.0)
                .custom_formatter(|v, _| format!("{v:.1e}")),
        );
        ui.end_row();
        ui.label("normal ε");
        ui.horizontal(|ui| {
            let mut auto = look.normal_eps.is_none();
            if ui.checkbox(&mut auto, "auto").changed() {
                let diag = look.bbox.unwrap_or_default().diagonal();
                look.normal_eps = if auto { None } else { Some(diag * 1e-3) };
            }
            if let Some(e) = &mut look.normal_eps {
                ui.add(egui::DragValue::new(e).speed(1e-4).range(1e-9..=10.0));
            }
        });
        ui.end_row();
    });
    ui.separator();
    ui.heading("Lights");
    ui.checkbox(&mut look.lights_follow_camera, "follow the camera");
    for (k, l) in look.lights.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            ui.label(format!("light {}", k + 1));
            color_edit(ui, &mut l.color);
        });
        if !look.lights_follow_camera {
            vec3_edit(ui, &mut l.position, 0.1);
        }
    }
    ui.separator();
    ui.heading("Material");
    material_edit(ui, &mut look.material, "material");
    ui.horizontal(|ui| {
        ui.label("background");
        color_edit(ui, &mut look.background);
    });
    ui.separator();
    ui.heading("Bounding box");
    if look.bbox.is_none() {
        let declared = crate::scene::directives(app.doc.text())
            .ok()
            .and_then(|d| d.bbox);
        let (b, _) = app.frame();
        let from = match (declared, app.framed) {
            (Some(_), _) => "the model's -- @bbox",
            (None, Some(_)) => "the model's bounds (interval arithmetic; F frames again)",
            (None, None) => "hfp's default box",
        };
        let v = |p: glam::DVec3| format!("{:.3}, {:.3}, {:.3}", p.x, p.y, p.z);
        ui.label(format!("{from}:\n{} to {}", v(b.min), v(b.max)));
    }
    let mut custom = look.bbox.is_some();
    if ui.checkbox(&mut custom, "lock a box of my own").changed() {
        look.bbox = if custom {
            Some(
                crate::scene::directives(app.doc.text())
                    .ok()
                    .and_then(|d| d.bbox)
                    .or(app.framed.map(|f| f.bbox))
                    .unwrap_or_default(),
            )
        } else {
            None
        };
    }
    if let Some(b) = &mut look.bbox {
        let mut next: Aabb = *b;
        ui.label("min");
        vec3_edit(ui, &mut next.min, 0.05);
        ui.label("max");
        vec3_edit(ui, &mut next.max, 0.05);
        // An empty box can't be drawn; the edit that would empty it is not taken.
        if next.min.cmplt(next.max).all() {
            *b = next;
        }
    }
    if !app.params.is_empty() {
        ui.separator();
        ui.heading("Parameters");
        for (i, v) in app.params.iter().enumerate() {
            let mut x = *v;
            let range = 10f64.max(x.abs() * 2.0);
            if ui
                .add(
                    egui::Slider::new(&mut x, -range..=range)
                        .clamping(egui::SliderClamping::Never)
                        .text(format!("a[{}]", i + 1)),
                )
                .changed()
            {
                out.push(Command::SetParam(i, x));
            }
        }
    }
    ui.separator();
    let mut preview = app.preview;
    if ui
        .add(egui::Slider::new(&mut preview, 64..=1024).text("preview px"))
        .changed()
    {
        out.push(Command::SetPreview(preview));
    }
    if look != app.look {
        out.push(Command::SetLook(Box::new(look)));
    }
}

/// Past this size the editor shows a model without colours or line numbers ([`editor`]).
const PLAIN_BYTES: usize = 64 * 1024;

fn editor(app: &mut IdeApp, ui: &mut egui::Ui) {
    let mut text = app.doc.text().to_string();
    let output = if text.len() > PLAIN_BYTES {
        // egui_code_editor colours the whole text again at every keystroke, and numbers every line
        // at every frame: 90 ms a keystroke in a machine-written model of 9,906 lines. Such a model
        // is shown plain, which takes 6.
        egui::ScrollArea::vertical()
            .id_salt("hyperfun_plain")
            .show(ui, |ui| {
                egui::TextEdit::multiline(&mut text)
                    .id_source("hyperfun")
                    .code_editor()
                    .lock_focus(true)
                    .desired_width(f32::INFINITY)
                    .show(ui)
            })
            .inner
    } else {
        egui_code_editor::CodeEditor::default()
            .id_source("hyperfun")
            .with_fontsize(13.0)
            .with_numlines(true)
            .vscroll(true)
            .show(ui, &mut text, &syntax())
            .0
    };
    let id = output.response.response.id;
    if let Some(offset) = app.jump.take() {
        let ci = char_index(&text, offset);
        let mut state = output.state.clone();
        state
            .cursor
            .set_char_range(Some(egui::text::CCursorRange::one(
                egui::text::CCursor::new(ci),
            )));
        state.store(ui.ctx(), id);
        ui.ctx().memory_mut(|m| m.request_focus(id));
    }
    squiggles(app, ui, &output, &text);
    app.type_text(&text);
}

fn viewports(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let n = app.panes.len();
    let rects: Vec<Option<egui::Rect>> = ui.columns(n, |cols| {
        cols.iter_mut()
            .enumerate()
            .map(|(i, ui)| pane(app, i, ui, out))
            .collect()
    });
    // Where each image landed: layout the tests and the session read.
    for (p, r) in app.panes.iter_mut().zip(rects) {
        p.rect = r;
    }
}

/// Draws one pane; returns where its image is.
fn pane(app: &IdeApp, i: usize, ui: &mut egui::Ui, out: &mut Vec<Command>) -> Option<egui::Rect> {
    let p = &app.panes[i];
    // Measured before the header, which may wrap but must not widen the column.
    let width = ui.available_width();
    ui.horizontal_wrapped(|ui| {
        let mut mode = p.state.mode;
        egui::ComboBox::from_id_salt(("mode", i))
            .selected_text(mode_title(mode))
            .show_ui(ui, |ui| {
                for m in Mode::ALL {
                    ui.selectable_value(&mut mode, m, mode_title(m));
                }
            });
        if mode != p.state.mode {
            out.push(Command::SetPaneMode(i, mode));
        }
        let mut linked = p.state.linked;
        if ui
            .toggle_value(&mut linked, "linked")
            .on_hover_text("follow the shared camera; off, this pane has its own")
            .changed()
        {
            out.push(Command::SetLinked(i, linked));
        }
        ui.menu_button("...", |ui| {
            let mut own = p.state.material.is_some();
            if ui.checkbox(&mut own, "own material").changed() {
                out.push(Command::SetPaneMaterial(
                    i,
                    own.then_some(app.look.material),
                ));
            }
            if ui
                .add_enabled(app.panes.len() > 1, egui::Button::new("close the pane"))
                .clicked()
            {
                out.push(Command::RemovePane(i));
            }
        });
    });
    if let Some(m) = p.state.material {
        let mut m2 = m;
        egui::CollapsingHeader::new("material")
            .id_salt(("material", i))
            .show(ui, |ui| {
                material_edit(ui, &mut m2, &format!("material-{i}"))
            });
        if m2 != m {
            out.push(Command::SetPaneMaterial(i, Some(m2)));
        }
    }
    if let Some(why) = &p.unavailable {
        ui.add_enabled(
            false,
            egui::Label::new(format!(
                "{} is unavailable: {why}",
                mode_title(p.state.mode)
            ))
            .wrap(),
        );
        return None;
    }
    let Some(t) = &p.texture else {
        let why = match &app.gpu_error {
            Some(e) => format!("nothing can be drawn: {e}"),
            None if app.shown.good.is_none() && !app.shown.diagnostics.is_empty() => {
                "fix the errors to see the model".into()
            }
            None => "compiling…".into(),
        };
        ui.add(egui::Label::new(why).wrap());
        return None;
    };
    let side = width.min(ui.available_height() - 24.0).max(64.0);
    let r = ui.add(
        egui::Image::new(t)
            .fit_to_exact_size(egui::vec2(side, side))
            .sense(egui::Sense::click_and_drag()),
    );
    if app.focused == i && app.panes.len() > 1 {
        ui.painter().rect_stroke(
            r.rect,
            0.0,
            egui::Stroke::new(1.0, ui.visuals().selection.stroke.color),
            egui::StrokeKind::Outside,
        );
    }
    let rect = r.rect;
    if r.clicked() || r.drag_started() {
        out.push(Command::Focus(i));
    }
    let d = r.drag_delta();
    if d != egui::Vec2::ZERO {
        let pan = r.dragged_by(egui::PointerButton::Secondary)
            || r.dragged_by(egui::PointerButton::Middle)
            || ui.input(|i| i.modifiers.shift);
        if pan {
            out.push(Command::Pan(i, d.x, d.y, side));
        } else if r.dragged_by(egui::PointerButton::Primary) {
            out.push(Command::Orbit(i, d.x, d.y));
        }
    }
    if r.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            out.push(Command::Zoom(i, (scroll * 0.01).exp()));
        }
    }
    r.on_hover_text("drag to orbit, right-drag or shift-drag to pan, wheel to zoom, F to fit");
    if let Some(f) = &p.frame {
        let roots = p
            .cpu_roots_ms
            .map_or(String::new(), |ms| format!(" + {ms:.1} ms CPU roots"));
        let again = f
            .reshaded_ms
            .map_or(String::new(), |ms| format!(", lit again in {ms:.1} ms"));
        ui.label(format!(
            "{}², {:.1} ms{roots}, {:.1} F-evaluations per pixel{again}",
            f.width,
            f.median_frame_ms(),
            f.mean_evals()
        ));
    }
    Some(rect)
}

fn mode_title(m: Mode) -> &'static str {
    crate::render::ModeSpec::of(m).title
}

/// The character index of a byte offset (egui's cursors count characters).
fn char_index(text: &str, offset: u32) -> usize {
    text.get(..(offset as usize).min(text.len()))
        .map_or(0, |t| t.chars().count())
}

/// Wavy underlines at the diagnostics' spans, a marker in the gutter, and the message on hover. While the
/// user is typing they are drawn faintly, and they never move the text.
fn squiggles(app: &IdeApp, ui: &egui::Ui, output: &egui::text_edit::TextEditOutput, text: &str) {
    let painter = ui
        .painter()
        .with_clip_rect(output.text_clip_rect.expand2(egui::vec2(12.0, 2.0)));
    let soft = app.typed.is_some();
    for (k, d) in app.shown.diagnostics.iter().enumerate() {
        let (a, b) = (char_index(text, d.span.start), char_index(text, d.span.end));
        let at = |c: usize| {
            output
                .galley
                .pos_from_cursor(egui::text::CCursor::new(c))
                .translate(output.galley_pos.to_vec2())
        };
        let (ra, rb) = (at(a), at(b.max(a + 1)));
        let x1 = if (rb.min.y - ra.min.y).abs() < 1.0 {
            rb.min.x
        } else {
            ra.min.x + 8.0
        };
        let x1 = x1.max(ra.min.x + 6.0);
        let base = severity_color(d.severity);
        let color = if soft {
            base.gamma_multiply(0.35)
        } else {
            base
        };
        let y = ra.max.y - 1.0;
        let mut points = Vec::new();
        let mut x = ra.min.x;
        let mut up = true;
        while x <= x1 {
            points.push(egui::pos2(x, if up { y - 1.5 } else { y + 1.0 }));
            up = !up;
            x += 2.5;
        }
        painter.add(egui::Shape::line(points, egui::Stroke::new(1.2, color)));
        // The gutter marker, just left of the text.
        painter.circle_filled(
            egui::pos2(output.galley_pos.x - 5.0, ra.center().y),
            3.0,
            color,
        );
        let rect =
            egui::Rect::from_min_max(egui::pos2(ra.min.x, ra.min.y), egui::pos2(x1, ra.max.y));
        let r = ui.interact(
            rect,
            ui.scope_id().with(("diagnostic", k)),
            egui::Sense::hover(),
        );
        r.on_hover_text(&d.message);
    }
}

/// HyperFun highlighting: keywords, built-ins and library names.
pub fn syntax() -> egui_code_editor::Syntax {
    let mut s = egui_code_editor::Syntax {
        language: "HyperFun",
        case_sensitive: false,
        comment: "--",
        comment_multiline: ["--[[", "]]--"],
        ..Default::default()
    };
    s.keywords = [
        "array", "if", "then", "else", "endif", "while", "loop", "endloop", "and", "or", "not",
        "xor",
    ]
    .into_iter()
    .collect();
    s.types = ["x", "a", "s"].into_iter().collect();
    s.special = crate::builtins::FUNCS.iter().map(|f| f.name).collect();
    s
}

#[cfg(test)]
mod tests {
    /// Every character the panels and the app's messages show has a glyph in egui's bundled fonts (a
    /// missing one draws as a box, and panics under egui_kittest).
    #[test]
    fn the_ui_text_has_glyphs() {
        let ctx = egui::Context::default();
        // The fonts load on the first pass; its texture uploads are not needed here.
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        for (file, text) in [
            ("ui.rs", include_str!("ui.rs")),
            ("app.rs", include_str!("app.rs")),
        ] {
            for (n, line) in text.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                for c in code.chars().filter(|c| !c.is_ascii()) {
                    let ok = ctx.fonts_mut(|f| f.has_glyph(&egui::FontId::proportional(13.0), c));
                    assert!(ok, "{file}:{}: no glyph for {c:?}", n + 1);
                }
            }
        }
    }

    use eframe::egui;
}
