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

/// View ▸ Speed against accuracy: a run's chart, each pane's setting marked on it.
pub(super) fn study(app: &IdeApp, ctx: &egui::Context, out: &mut Vec<Command>) {
    use super::super::study::{point, series, Axis, SIZE};
    use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoint, Points, Text};
    if !app.show_study {
        return;
    }
    let mut open = true;
    egui::Window::new("Speed against accuracy")
        .open(&mut open)
        .default_size([640.0, 460.0])
        .show(ctx, |ui| {
            ui.horizontal(|ui| {
                let running = app.study_job.is_some();
                if ui
                    .add_enabled(!running, egui::Button::new("Measure"))
                    .on_hover_text(format!(
                        "every method through its settings, and each pane's, at {SIZE}×{SIZE} against a reference image (`hypercast bench` does the same at any size)"
                    ))
                    .clicked()
                {
                    out.push(Command::StartStudy);
                }
                let mut axis = app.study_axis;
                ui.selectable_value(&mut axis, Axis::Misclassified, "misclassified");
                ui.selectable_value(&mut axis, Axis::Depth, "depth error");
                if axis != app.study_axis {
                    out.push(Command::SetStudyAxis(axis));
                }
            });
            let Some(study) = &app.study else {
                ui.label("No run yet: Measure times each method on the model shown and compares its image with a reference.");
                return;
            };
            ui.weak(format!("{} · log axes; zero error sits on the floor", study.machine));
            let axis = app.study_axis;
            let ms = |v: f64| match 10f64.powf(v) {
                p if p >= 10.0 => format!("{p:.0}"),
                p if p >= 1.0 => format!("{p:.1}"),
                p => format!("{p:.2}"),
            };
            let error = |v: f64| format!("{:.1e}", 10f64.powf(v));
            Plot::new("study")
                .legend(Legend::default())
                .x_axis_label("frame time (ms)")
                .y_axis_label(axis.label())
                .x_axis_formatter(move |m, _| ms(m.value))
                .y_axis_formatter(move |m, _| error(m.value))
                .show(ui, |plot| {
                    for (c, pts) in series(study, axis) {
                        let colour = method_colour(c.method);
                        if c.joined {
                            plot.line(Line::new(c.label.clone(), pts.clone()).color(colour));
                        }
                        plot.points(Points::new(c.label, pts).color(colour).radius(3.5).filled(true));
                    }
                    for (i, r) in &study.panes {
                        let p = point(r, axis);
                        let label = format!("pane {} ({})", i + 1, r.method.name());
                        plot.points(
                            Points::new(label.clone(), vec![p])
                                .shape(MarkerShape::Diamond)
                                .radius(8.0)
                                .color(egui::Color32::from_rgb(240, 170, 20)),
                        );
                        plot.text(Text::new(label.clone(), PlotPoint::new(p[0], p[1]), format!("   {label}")));
                    }
                });
            for s in &study.skipped {
                ui.weak(format!("{} mode: {}", s.method.name(), s.reason));
            }
        });
    if !open {
        out.push(Command::StudyWindow(false));
    }
}

fn method_colour(m: crate::study::Method) -> egui::Color32 {
    use crate::study::Method;
    match m {
        Method::General => egui::Color32::from_rgb(31, 119, 180),
        Method::Robust => egui::Color32::from_rgb(214, 39, 40),
        Method::Exact => egui::Color32::from_rgb(44, 160, 44),
        Method::Procedural => egui::Color32::from_rgb(148, 103, 189),
        Method::Cpu => egui::Color32::from_rgb(127, 127, 127),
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
