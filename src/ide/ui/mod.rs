//! The panels: they draw the IDE's state and return [`Command`]s, which [`IdeApp::apply`] carries out once
//! per frame, so no widget mutates deep state. The only state written here directly is what a text field
//! holds while it is typed in (the editor's buffer through [`IdeApp::type_text`], the open path, the find
//! bar, the library search) and layout measurements (the window, the editor's width and text layout, each
//! pane's area).

mod dialogs;
mod editor;
mod menu;
mod panes;
mod settings;
mod status;

/// The keyboard shortcuts, as Help lists them.
const SHORTCUTS: &[(&str, &str)] = &[
    ("Ctrl+S", "save (the model recompiles and the panes redraw)"),
    ("Ctrl+Shift+S", "save as"),
    ("Ctrl+O", "open a model"),
    ("Ctrl+R", "reload the file from disk"),
    ("Ctrl+E", "export a screenshot again, with the last choices"),
    ("Ctrl+F", "find in the model"),
    ("Ctrl+H", "find and replace"),
    ("Ctrl+G", "go to a line"),
    ("Ctrl+Space", "complete the name at the cursor"),
    ("Enter or Tab", "take the completion chosen"),
    ("Esc", "close the completion list or the find bar"),
    ("F", "fit the model in view (outside the editor)"),
    ("drag", "orbit the camera"),
    ("right-drag, shift-drag", "pan"),
    ("wheel", "zoom"),
];

use super::app::{Command, IdeApp};
use crate::diag::Severity;
use crate::scene::Mode;
use eframe::egui;

/// Draws the whole window; returns what the user asked for.
pub fn panels(app: &mut IdeApp, ui: &mut egui::Ui) -> Vec<Command> {
    let mut out = Vec::new();
    let ctx = ui.ctx().clone();
    shortcuts(&ctx, &mut out);
    app.prefs.window = ctx
        .input(|i| i.viewport().inner_rect)
        .map(|r| [r.width(), r.height()]);
    // Panels paint no background of their own: the window is cleared to the panel colour already
    // (`clear_color`), and on a software renderer every full-window layer costs about a third of a
    // frame.
    let side = egui::Frame::side_top_panel(ui.style()).fill(egui::Color32::TRANSPARENT);
    let central = egui::Frame::central_panel(ui.style()).fill(egui::Color32::TRANSPARENT);
    egui::Panel::top("menu")
        .frame(side)
        .show(ui, |ui| menu::menu_bar(app, ui, &mut out));
    egui::Panel::bottom("status")
        .frame(side)
        .show(ui, |ui| status::status_bar(app, ui));
    egui::Panel::bottom("diagnostics")
        .frame(side)
        .resizable(true)
        .default_size(110.0)
        .show(ui, |ui| status::diagnostics(app, ui, &mut out));
    dialogs::dialogs(app, &ctx, &mut out);
    if app.prefs.settings_open {
        egui::Panel::right("settings")
            .frame(side)
            .resizable(true)
            .default_size(270.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| settings::settings(app, ui, &mut out));
            });
    }
    let editor = egui::Panel::left("editor")
        .frame(side)
        .resizable(true)
        .default_size(app.prefs.editor_width.unwrap_or(430.0))
        .show(ui, |ui| editor::editor(app, ui, &mut out));
    app.prefs.editor_width = Some(editor.response.rect.width());
    egui::CentralPanel::default()
        .frame(central)
        .show(ui, |ui| panes::viewports(app, ui, &mut out));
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
            (egui::Key::F, Command::OpenFind(false)),
            (egui::Key::H, Command::OpenFind(true)),
            (egui::Key::G, Command::OpenGoTo),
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

fn severity_color(s: Severity) -> egui::Color32 {
    match s {
        Severity::Error => egui::Color32::from_rgb(235, 80, 70),
        Severity::Warning => egui::Color32::from_rgb(225, 185, 60),
    }
}

fn mode_title(m: Mode) -> &'static str {
    crate::render::ModeSpec::of(m).title
}

/// The character index of a byte offset (egui's cursors count characters).
fn char_index(text: &str, offset: u32) -> usize {
    text.get(..(offset as usize).min(text.len()))
        .map_or(0, |t| t.chars().count())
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
            ("ui/mod.rs", include_str!("mod.rs")),
            ("ui/menu.rs", include_str!("menu.rs")),
            ("ui/status.rs", include_str!("status.rs")),
            ("ui/dialogs.rs", include_str!("dialogs.rs")),
            ("ui/settings.rs", include_str!("settings.rs")),
            ("ui/editor.rs", include_str!("editor.rs")),
            ("ui/panes.rs", include_str!("panes.rs")),
            ("app.rs", include_str!("../app.rs")),
            ("export.rs", include_str!("../export.rs")),
            ("probe.rs", include_str!("../probe.rs")),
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
