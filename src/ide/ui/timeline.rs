//! The morph's timeline: play or pause, the time to scrub, and the target it blends into.

use super::super::app::{Command, IdeApp};
use eframe::egui;

pub(super) fn timeline(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let Some(target) = &app.morph else {
        return;
    };
    ui.horizontal(|ui| {
        let playing = app.timeline.playing;
        let label = if playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("loop the morph from the model to its target")
            .clicked()
        {
            out.push(Command::Play(!playing));
        }
        let mut t = app.timeline.t;
        let slider = ui.add(
            egui::Slider::new(&mut t, 0.0..=1.0)
                .text("t")
                .fixed_decimals(3),
        );
        if slider.changed() {
            // Scrubbing pauses: the user holds the time.
            out.push(Command::Play(false));
            out.push(Command::SetMorphTime(t));
        }
        let name = target.path.file_name().map_or_else(
            || target.path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        ui.label(format!("into {name}"))
            .on_hover_text(target.path.display().to_string());
        if ui.button("×").on_hover_text("stop morphing").clicked() {
            out.push(Command::SetMorphTarget(None));
        }
    });
}
