//! The menu bar: File, View and Help.

use super::super::app::{Command, Help, IdeApp, MAX_PANES};
use super::super::examples::EXAMPLES;
use super::keys_of;
use eframe::egui;

pub(super) fn menu_bar(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| {
            if ui
                .add(egui::Button::new("Open…").shortcut_text(keys_of(&Command::OpenDialog)))
                .clicked()
            {
                out.push(Command::OpenDialog);
            }
            ui.horizontal(|ui| {
                let r = ui.add(
                    egui::TextEdit::singleline(&mut app.work.open_path)
                        .hint_text("or type a path")
                        .desired_width(180.0),
                );
                let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if (ui.button("Open").clicked() || enter) && !app.work.open_path.trim().is_empty() {
                    out.push(Command::Open(app.work.open_path.trim().into()));
                }
            });
            ui.menu_button("Open example", |ui| {
                for (k, (name, _)) in EXAMPLES.iter().enumerate() {
                    if ui.button(*name).clicked() {
                        out.push(Command::OpenExample(k));
                    }
                }
            });
            ui.add_enabled_ui(!app.prefs.recent.is_empty(), |ui| {
                ui.menu_button("Recent files", |ui| {
                    for f in &app.prefs.recent {
                        if ui.button(f.display().to_string()).clicked() {
                            out.push(Command::Open(f.clone()));
                        }
                    }
                });
            });
            ui.separator();
            if ui
                .add(egui::Button::new("Save").shortcut_text(keys_of(&Command::Save)))
                .clicked()
            {
                out.push(Command::Save);
            }
            if ui
                .add(egui::Button::new("Save As…").shortcut_text(keys_of(&Command::SaveAsDialog)))
                .clicked()
            {
                out.push(Command::SaveAsDialog);
            }
            if ui
                .add(egui::Button::new("Reload").shortcut_text(keys_of(&Command::Reload)))
                .clicked()
            {
                out.push(Command::Reload);
            }
            ui.separator();
            if ui.button("Export screenshot…").clicked() {
                out.push(Command::ExportDialog(true));
            }
            if ui
                .add(egui::Button::new("Export again").shortcut_text(keys_of(&Command::Export)))
                .on_hover_text("with the last choices, to the file beside the model")
                .clicked()
            {
                out.push(Command::Export);
            }
            if ui
                .add_enabled(app.mesh_job.is_none(), egui::Button::new("Export mesh…"))
                .on_hover_text("a closed mesh of the model for printing and other tools: STL, OBJ, PLY or VRML")
                .clicked()
            {
                out.push(Command::MeshExportDialog(true));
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
            if ui
                .button("Speed against accuracy…")
                .on_hover_text("every method's frame time against its error on this model, with each pane's setting marked")
                .clicked()
            {
                out.push(Command::StudyWindow(true));
            }
            if ui
                .button("Morph to…")
                .on_hover_text("blend the model into another, with a timeline to play or scrub")
                .clicked()
            {
                out.push(Command::MorphDialog);
            }
            if app.morph.is_some() && ui.button("Stop morphing").clicked() {
                out.push(Command::SetMorphTarget(None));
            }
            let mut open = app.timeline.open;
            if ui
                .checkbox(&mut open, "Timeline")
                .on_hover_text("play or scrub an a[] entry between two values, or a morph's time")
                .changed()
            {
                out.push(Command::ShowTimeline(open));
            }
            let mut s = app.prefs.settings_open;
            if ui.checkbox(&mut s, "Settings panel").changed() {
                out.push(Command::ShowSettings(s));
            }
            let mut m = app.prefs.mesh;
            if ui
                .add_enabled(
                    app.wireframe.is_some(),
                    egui::Checkbox::new(&mut m.wireframe, "Mesh wireframe"),
                )
                .on_hover_text("the last exported mesh's edges over the panes")
                .changed()
            {
                out.push(Command::SetMeshChoice(m));
            }
        });
        ui.menu_button("Edit", |ui| {
            for (label, c) in [
                ("Find…", Command::OpenFind(false)),
                ("Find and replace…", Command::OpenFind(true)),
                ("Go to line…", Command::OpenGoTo),
            ] {
                if ui
                    .add(egui::Button::new(label).shortcut_text(keys_of(&c)))
                    .clicked()
                {
                    out.push(c);
                }
            }
        });
        ui.menu_button("Help", |ui| {
            if ui.button("Keyboard shortcuts").clicked() {
                out.push(Command::ShowHelp(Some(Help::Shortcuts)));
            }
            if ui.button("HyperFun library").clicked() {
                out.push(Command::ShowHelp(Some(Help::Library)));
            }
        });
        ui.separator();
        let mut on_save = app.prefs.on_save_only;
        if ui
            .checkbox(&mut on_save, "on save only")
            .on_hover_text("recompile when the file is saved, not after a pause in typing")
            .changed()
        {
            out.push(Command::SetOnSaveOnly(on_save));
        }
    });
}
