//! The settings panel: sampling, Newton, the box, lights, material and the model's parameters.

use super::super::app::{Command, IdeApp};
use crate::scene::{Aabb, Material, Sampling};
use eframe::egui;
use glam::DVec3;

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

pub(super) fn material_edit(ui: &mut egui::Ui, m: &mut Material, id: &str) {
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

pub(super) fn settings(app: &IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let mut look = app.prefs.look.clone();
    ui.heading("Ray casting");
    egui::Grid::new("raycast").num_columns(2).show(ui, |ui| {
        ui.label("intervals");
        ui.horizontal(|ui| {
            let mut kind = match look.tracing.sampling {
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
                let diag = look.tracing.bbox.unwrap_or_default().diagonal();
                look.tracing.sampling = match kind {
                    1 => Sampling::Steps(64),
                    2 => Sampling::Length(diag / 64.0),
                    _ => Sampling::Auto,
                };
            }
            match &mut look.tracing.sampling {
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
        ui.add(egui::DragValue::new(&mut look.tracing.newton_iterations).range(0..=64));
        ui.end_row();
        ui.label("tolerance");
        ui.add(
            egui::DragValue::new(&mut look.tracing.tolerance)
                .speed(1e-7)
                .range(1e-12..=1.0)
                .custom_formatter(|v, _| format!("{v:.1e}")),
        );
        ui.end_row();
        ui.label("normal ε");
        ui.horizontal(|ui| {
            let mut auto = look.tracing.normal_eps.is_none();
            if ui.checkbox(&mut auto, "auto").changed() {
                let diag = look.tracing.bbox.unwrap_or_default().diagonal();
                look.tracing.normal_eps = if auto { None } else { Some(diag * 1e-3) };
            }
            if let Some(e) = &mut look.tracing.normal_eps {
                ui.add(egui::DragValue::new(e).speed(1e-4).range(1e-9..=10.0));
            }
        });
        ui.end_row();
    });
    ui.separator();
    ui.heading("Lights");
    ui.checkbox(&mut look.shading.lights_follow_camera, "follow the camera");
    for (k, l) in look.shading.lights.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            ui.label(format!("light {}", k + 1));
            color_edit(ui, &mut l.color);
        });
        if !look.shading.lights_follow_camera {
            vec3_edit(ui, &mut l.position, 0.1);
        }
    }
    ui.separator();
    ui.heading("Material");
    material_edit(ui, &mut look.shading.material, "material");
    ui.horizontal(|ui| {
        ui.label("background");
        color_edit(ui, &mut look.shading.background);
    });
    ui.separator();
    ui.heading("Bounding box");
    if look.tracing.bbox.is_none() {
        let declared = crate::scene::directives(app.work.doc.text())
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
    let mut custom = look.tracing.bbox.is_some();
    if ui.checkbox(&mut custom, "lock a box of my own").changed() {
        look.tracing.bbox = if custom {
            Some(
                crate::scene::directives(app.work.doc.text())
                    .ok()
                    .and_then(|d| d.bbox)
                    .or(app.framed.map(|f| f.bbox))
                    .unwrap_or_default(),
            )
        } else {
            None
        };
    }
    if let Some(b) = &mut look.tracing.bbox {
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
    let mut preview = app.preview();
    if ui
        .add(egui::Slider::new(&mut preview, 64..=1024).text("preview px"))
        .changed()
    {
        out.push(Command::SetPreview(preview));
    }
    if look != app.prefs.look {
        out.push(Command::SetLook(Box::new(look)));
    }
}
