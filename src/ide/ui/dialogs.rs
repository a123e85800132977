//! The windows over the panels: a conflict with the file on disk, an open that waits on unsaved edits,
//! the export.

use super::super::app::{Command, Help, IdeApp, Pending};
use super::super::complete;
use super::super::document::{diff, Resolution};
use super::super::examples::EXAMPLES;
use super::super::session::ExportChoice;
use crate::builtins;
use eframe::egui;

pub(super) fn dialogs(app: &mut IdeApp, ctx: &egui::Context, out: &mut Vec<Command>) {
    help(app, ctx, out);
    if let Some(c) = app.work.doc.conflict.clone() {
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
                        ui.monospace(diff(app.work.doc.text(), &c.theirs));
                    });
            }
        });
    }
    if let Some(p) = &app.work.pending {
        let what = match p {
            Pending::File(f) => f.display().to_string(),
            Pending::Example(k) => EXAMPLES.get(*k).map_or("?", |e| e.0).to_string(),
        };
        egui::Window::new("Unsaved edits")
            .collapsible(false)
            .show(ctx, |ui| {
                ui.label(format!(
                    "{} has unsaved edits. Open {what} anyway?",
                    app.work.name
                ));
                ui.horizontal(|ui| {
                    if ui
                        .add_enabled(
                            app.work.doc.path.is_some(),
                            egui::Button::new("Save, then open"),
                        )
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
        let mut e: ExportChoice = app.prefs.export;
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
                            format!("pane {}", app.panes.focused + 1),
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
        if e != app.prefs.export {
            out.push(Command::SetExport(e));
        }
        if !open {
            out.push(Command::ExportDialog(false));
        }
    }
}

/// File ▸ Export mesh….
pub(super) fn mesh_export(app: &IdeApp, ctx: &egui::Context, out: &mut Vec<Command>) {
    if !app.show_mesh_export {
        return;
    }
    let mut open = true;
    let mut m = app.prefs.mesh;
    egui::Window::new("Export mesh")
        .open(&mut open)
        .collapsible(false)
        .show(ctx, |ui| {
            egui::Grid::new("mesh-export").num_columns(2).show(ui, |ui| {
                ui.label("depth");
                ui.horizontal(|ui| {
                    ui.add(egui::Slider::new(&mut m.depth, 2..=crate::mesh::MAX_DEPTH));
                    ui.weak(format!(
                        "{} cells along the box's longest side",
                        (1u32 << m.depth) - 3
                    ));
                });
                ui.end_row();
                ui.label("show");
                ui.checkbox(&mut m.wireframe, "the mesh as a wireframe over the panes");
                ui.end_row();
            });
            ui.label("Dual contouring over an octree: a closed, manifold mesh with sharp edges, cut by the panes' box. The format follows the file's extension: .stl, .obj, .ply (with the model's s[] colours) or .wrl.");
            ui.horizontal(|ui| {
                if ui.button("Save as…").clicked() {
                    out.push(Command::MeshExportPick);
                }
                let path = app.default_mesh_path();
                if ui.button(format!("Save to {}", path.display())).clicked() {
                    out.push(Command::MeshExportTo(path));
                }
            });
        });
    if m != app.prefs.mesh {
        out.push(Command::SetMeshChoice(m));
    }
    if !open {
        out.push(Command::MeshExportDialog(false));
    }
}

/// Help ▸ Keyboard shortcuts and Help ▸ HyperFun library.
fn help(app: &mut IdeApp, ctx: &egui::Context, out: &mut Vec<Command>) {
    let mut open = true;
    match app.help {
        Some(Help::Shortcuts) => {
            egui::Window::new("Keyboard shortcuts")
                .open(&mut open)
                .resizable(false)
                .show(ctx, |ui| {
                    egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                        let bound = super::bindings().map(|b| (b.keys, b.what));
                        for (keys, what) in bound.iter().chain(super::OTHER_KEYS) {
                            ui.strong(*keys);
                            ui.label(*what);
                            ui.end_row();
                        }
                    });
                });
        }
        Some(Help::Library) => {
            egui::Window::new("HyperFun library")
                .open(&mut open)
                .default_size([520.0, 420.0])
                .show(ctx, |ui| {
                    ui.add(
                        egui::TextEdit::singleline(&mut app.library_filter)
                            .hint_text("search names and descriptions"),
                    );
                    let filter = app.library_filter.to_ascii_lowercase();
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        let mut shown = 0;
                        for f in builtins::FUNCS {
                            let help = complete::describe(f);
                            if !help.to_ascii_lowercase().contains(&filter) {
                                continue;
                            }
                            shown += 1;
                            ui.label(egui::RichText::new(f.signature()).monospace().strong());
                            ui.label(format!("{} ({})", f.doc, complete::group_name(f.group)));
                            ui.add_space(4.0);
                        }
                        if shown == 0 {
                            ui.weak("nothing matches");
                        }
                    });
                });
        }
        None => {}
    }
    if !open {
        out.push(Command::ShowHelp(None));
    }
}
