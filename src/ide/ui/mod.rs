//! The panels: they draw the IDE's state and return [`Command`]s, which [`IdeApp::apply`] carries out once
//! per frame, so no widget mutates deep state. The only state written here directly is what a text field
//! holds while it is typed in (the editor's buffer through [`IdeApp::type_text`], the open path, the find
//! bar, the library search) and layout measurements (the window, the editor's width and text layout, each
//! pane's area).

mod dialogs;
mod editor;
pub mod frame_paint;
mod menu;
mod panes;
mod settings;
mod status;
mod timeline;

/// One keyboard shortcut: what `shortcuts` binds, what a menu shows beside its entry, and what Help lists.
struct Binding {
    modifiers: egui::Modifiers,
    key: egui::Key,
    /// The keys as the menus and Help write them.
    keys: &'static str,
    command: Command,
    what: &'static str,
}

/// The shortcuts that give a command, in the order they are tried (Ctrl+Shift+S before Ctrl+S, which
/// would also take it).
fn bindings() -> [Binding; 8] {
    let cmd = egui::Modifiers::COMMAND;
    let b = |modifiers, key, keys, command, what| Binding {
        modifiers,
        key,
        keys,
        command,
        what,
    };
    [
        b(
            cmd | egui::Modifiers::SHIFT,
            egui::Key::S,
            "Ctrl+Shift+S",
            Command::SaveAsDialog,
            "save as",
        ),
        b(
            cmd,
            egui::Key::S,
            "Ctrl+S",
            Command::Save,
            "save (the model recompiles and the panes redraw)",
        ),
        b(
            cmd,
            egui::Key::O,
            "Ctrl+O",
            Command::OpenDialog,
            "open a model",
        ),
        b(
            cmd,
            egui::Key::R,
            "Ctrl+R",
            Command::Reload,
            "reload the file from disk",
        ),
        b(
            cmd,
            egui::Key::E,
            "Ctrl+E",
            Command::Export,
            "export a screenshot again, with the last choices",
        ),
        b(
            cmd,
            egui::Key::F,
            "Ctrl+F",
            Command::OpenFind(false),
            "find in the model",
        ),
        b(
            cmd,
            egui::Key::H,
            "Ctrl+H",
            Command::OpenFind(true),
            "find and replace",
        ),
        b(
            cmd,
            egui::Key::G,
            "Ctrl+G",
            Command::OpenGoTo,
            "go to a line",
        ),
    ]
}

/// The keys that give `c`, for its menu entry; empty where none do.
fn keys_of(c: &Command) -> &'static str {
    bindings()
        .into_iter()
        .find(|b| b.command == *c)
        .map_or("", |b| b.keys)
}

/// The keys Help lists besides the [`bindings`]: those the editor, the completion list and the panes
/// take themselves.
const OTHER_KEYS: &[(&str, &str)] = &[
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
    if app.morph.is_some() || app.timeline.open {
        egui::Panel::bottom("timeline")
            .frame(side)
            .show(ui, |ui| timeline::timeline(app, ui, &mut out));
    }
    egui::Panel::bottom("diagnostics")
        .frame(side)
        .resizable(true)
        .default_size(110.0)
        .show(ui, |ui| status::diagnostics(app, ui, &mut out));
    dialogs::dialogs(app, &ctx, &mut out);
    dialogs::mesh_export(app, &ctx, &mut out);
    dialogs::study(app, &ctx, &mut out);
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
    ctx.input_mut(|i| {
        for b in bindings() {
            if i.consume_key(b.modifiers, b.key) {
                out.push(b.command);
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
            ("ui/timeline.rs", include_str!("timeline.rs")),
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
