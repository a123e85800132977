//! The timeline: play or pause, the position to scrub, what it moves (a morph's time, or an a[] entry
//! between two values), and the morph target.

use super::super::app::{Animated, Command, IdeApp};
use eframe::egui;

pub(super) fn timeline(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let tl = &app.timeline;
    ui.horizontal(|ui| {
        let label = if tl.playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("loop the timeline from 0 to 1")
            .clicked()
        {
            out.push(Command::Play(!tl.playing));
        }
        let mut t = tl.t;
        let slider = ui.add(
            egui::Slider::new(&mut t, 0.0..=1.0)
                .text("t")
                .fixed_decimals(3),
        );
        if slider.changed() {
            // Scrubbing pauses: the user holds the time.
            out.push(Command::Play(false));
            out.push(Command::SetTimeline(t));
        }
        animated(app, ui, out);
        if let Some(target) = &app.morph {
            let name = target.path.file_name().map_or_else(
                || target.path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            ui.label(format!("into {name}"))
                .on_hover_text(target.path.display().to_string());
            if ui.button("×").on_hover_text("stop morphing").clicked() {
                out.push(Command::SetMorphTarget(None));
            }
        }
    });
}

/// What the timeline moves, and an entry's two values.
fn animated(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let now = app.timeline.animated;
    let name = |a: Animated| match a {
        Animated::Time => "morph time".to_string(),
        Animated::Param { index, .. } => format!("a[{}]", index + 1),
    };
    let mut choice = now;
    egui::ComboBox::from_id_salt("animated")
        .selected_text(name(now))
        .show_ui(ui, |ui| {
            if app.morph.is_some() {
                ui.selectable_value(&mut choice, Animated::Time, name(Animated::Time));
            }
            for (index, &v) in app.params.iter().enumerate() {
                let a = match now {
                    Animated::Param { index: i, .. } if i == index => now,
                    _ => Animated::Param {
                        index,
                        from: v,
                        to: v + 1.0,
                    },
                };
                ui.selectable_value(&mut choice, a, name(a));
            }
        });
    if let Animated::Param { index, from, to } = choice {
        let (mut a, mut b) = (from, to);
        let changed = ui
            .add(egui::DragValue::new(&mut a).speed(0.01).prefix("from "))
            .changed()
            | ui.add(egui::DragValue::new(&mut b).speed(0.01).prefix("to "))
                .changed();
        if changed {
            choice = Animated::Param {
                index,
                from: a,
                to: b,
            };
        }
    }
    if choice != now {
        out.push(Command::SetAnimated(choice));
    }
}
