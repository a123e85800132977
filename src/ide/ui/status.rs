//! The status bar and the diagnostics list under the editor.

use super::super::app::{Command, IdeApp};
use super::severity_color;
use crate::diag::LineIndex;
use eframe::egui;

pub(super) fn status_bar(app: &IdeApp, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        let dirty = if app.work.doc.dirty() { " (modified)" } else { "" };
        ui.label(format!("{}{dirty}", app.work.name));
        ui.separator();
        if let Some(ms) = app.latency.last_ms {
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
        if let Some(job) = &app.mesh_job {
            ui.add(
                egui::ProgressBar::new(job.fraction())
                    .desired_width(160.0)
                    .show_percentage(),
            )
            .on_hover_text(format!("meshing to {}", job.path.display()));
        }
        if let Some(job) = &app.study_job {
            ui.add(
                egui::ProgressBar::new(job.fraction())
                    .desired_width(160.0)
                    .show_percentage(),
            )
            .on_hover_text("measuring speed against accuracy");
        }
        ui.label(&app.status);
    });
}

pub(super) fn diagnostics(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let text = app.work.doc.text();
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
