//! The viewports: the panes side by side, each with its mode, camera and frame statistics.

use super::super::app::{Command, IdeApp};
use super::super::pane::Picture;
use super::frame_paint;
use super::mode_title;
use crate::scene::Mode;
use eframe::egui;

pub(super) fn viewports(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    let n = app.panes.len();
    let ppp = ui.ctx().pixels_per_point();
    let laid: Vec<(Option<egui::Rect>, egui::Vec2)> = ui.columns(n, |cols| {
        cols.iter_mut()
            .enumerate()
            .map(|(i, ui)| pane(app, i, ui, out))
            .collect()
    });
    // Where each image landed, and the pixels its area holds: what the pane is drawn at.
    for (p, (rect, area)) in app.panes.iter_mut().zip(laid) {
        p.rect = rect;
        p.shown = Some([area.x, area.y].map(|v| (v * ppp).round().max(16.0) as u32));
    }
}

/// The most mesh edges a pane draws over its image (a mesh that dense is a grey veil there anyway).
const WIREFRAME_EDGES: usize = 300_000;

/// The height under a pane's image for its statistics line.
const STATS_HEIGHT: f32 = 22.0;

/// A pane's texture or view and its parameters: scale, turbulence, octaves, axis and two colours for a
/// pattern, the top of a heat map, the curvature view's scale. Every change but to or from the curvature
/// view only shades the frame again.
fn texture_menu(app: &IdeApp, i: usize, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    use crate::texture::{Texture, TextureKind};
    let shown = app.pane_texture(i);
    let mut kind = shown.kind;
    egui::ComboBox::from_id_salt(("texture", i))
        .selected_text(match kind {
            TextureKind::None => "plain",
            k => k.name(),
        })
        .show_ui(ui, |ui| {
            for k in TextureKind::ALL {
                let label = match k {
                    TextureKind::None => "plain",
                    k => k.name(),
                };
                ui.selectable_value(&mut kind, k, label);
            }
        })
        .response
        .on_hover_text("a solid texture, or a diagnostic view drawn unlit");
    if kind != shown.kind {
        out.push(Command::SetPaneTexture(i, Some(Texture::of(kind))));
        return;
    }
    let mut t = shown;
    let mut changed = false;
    if kind.is_heat_map() {
        changed |= ui
            .add(
                egui::DragValue::new(&mut t.max_evals)
                    .range(1..=100_000)
                    .prefix("max "),
            )
            .on_hover_text("the count at the top of the scale")
            .changed();
    } else if kind == TextureKind::Curvature {
        changed |= number(ui, &mut t.scale, 0.01..=100.0, "scale ")
            .on_hover_text("full colour at this many times the curvature of a sphere a tenth of the box across")
            .changed();
    } else if kind != TextureKind::None && !kind.is_view() {
        changed |= number(ui, &mut t.scale, 0.01..=100.0, "scale ").changed();
        changed |= number(ui, &mut t.turbulence, 0.0..=10.0, "turbulence ").changed();
        changed |= ui
            .add(
                egui::DragValue::new(&mut t.octaves)
                    .range(1..=8)
                    .prefix("octaves "),
            )
            .changed();
        egui::ComboBox::from_id_salt(("axis", i))
            .selected_text(["x", "y", "z"][t.axis.min(2) as usize])
            .width(36.0)
            .show_ui(ui, |ui| {
                for (a, name) in ["x", "y", "z"].into_iter().enumerate() {
                    changed |= ui.selectable_value(&mut t.axis, a as u32, name).changed();
                }
            });
        for c in &mut t.colors {
            let mut rgb = c.as_vec3().to_array();
            if ui.color_edit_button_rgb(&mut rgb).changed() {
                *c = glam::Vec3::from(rgb).as_dvec3();
                changed = true;
            }
        }
    }
    if changed && t != shown {
        out.push(Command::SetPaneTexture(i, Some(t)));
    }
}

/// A texture parameter's drag field.
fn number(
    ui: &mut egui::Ui,
    v: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    prefix: &str,
) -> egui::Response {
    ui.add(
        egui::DragValue::new(v)
            .range(range)
            .speed(0.02)
            .prefix(prefix),
    )
}

/// Draws one pane; returns where its image is, and the area (in points) the image may fill.
fn pane(
    app: &IdeApp,
    i: usize,
    ui: &mut egui::Ui,
    out: &mut Vec<Command>,
) -> (Option<egui::Rect>, egui::Vec2) {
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
        texture_menu(app, i, ui, out);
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
                    own.then_some(app.prefs.look.shading.material),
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
                super::settings::material_edit(ui, &mut m2, &format!("material-{i}"))
            });
        if m2 != m {
            out.push(Command::SetPaneMaterial(i, Some(m2)));
        }
    }
    let area = egui::vec2(width, ui.available_height() - STATS_HEIGHT).max(egui::vec2(64.0, 64.0));
    if let Some(why) = &p.unavailable {
        ui.add_enabled(
            false,
            egui::Label::new(format!(
                "{} is unavailable: {why}",
                mode_title(p.state.mode)
            ))
            .wrap(),
        );
        return (None, area);
    }
    let Some(t) = &p.picture else {
        let why = match &app.gpu_error {
            Some(e) => format!("nothing can be drawn: {e}"),
            None if app.shown.good.is_none() && !app.shown.diagnostics.is_empty() => {
                "fix the errors to see the model".into()
            }
            None => "compiling…".into(),
        };
        ui.add(egui::Label::new(why).wrap());
        return (None, area);
    };
    // The frame fills the area at its own shape (a frame drawn for the old layout is not stretched).
    let shape = t.aspect_ratio();
    let size = if area.x / area.y > shape {
        egui::vec2(area.y * shape, area.y)
    } else {
        egui::vec2(area.x, area.x / shape)
    };
    let r = match t {
        Picture::Texture(t) => ui.add(
            egui::Image::new(t)
                .fit_to_exact_size(size)
                .sense(egui::Sense::click_and_drag()),
        ),
        Picture::Bytes { id, size: px, rgba } => {
            let (rect, r) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
            let frame = frame_paint::PaneFrame {
                pane: i,
                id: *id,
                size: *px,
                rgba: rgba.clone(),
            };
            ui.painter().add(frame.shape(rect));
            r
        }
    };
    if app.panes.focused == i && app.panes.len() > 1 {
        ui.painter().rect_stroke(
            r.rect,
            0.0,
            egui::Stroke::new(1.0, ui.visuals().selection.stroke.color),
            egui::StrokeKind::Outside,
        );
    }
    let rect = r.rect;
    if let (Some(m), true, Some(f)) = (&app.wireframe, app.prefs.mesh.wireframe, &p.frame) {
        // In the frame's pixels, with the camera the pane draws with now, scaled to where it is.
        let s = app.pane_settings(i, f.width, f.height);
        let scale = rect.size() / egui::vec2(f.width as f32, f.height as f32);
        let stroke = egui::Stroke::new(
            0.5,
            egui::Color32::from_rgba_unmultiplied(20, 230, 120, 150),
        );
        let painter = ui.painter_at(rect);
        for [a, b] in
            crate::ide::mesh_export::wireframe(m, &s.camera, f.width, f.height, WIREFRAME_EDGES)
        {
            let at = |p: [f32; 2]| rect.min + egui::vec2(p[0], p[1]) * scale;
            painter.line_segment([at(a), at(b)], stroke);
        }
    }
    if r.clicked() || r.drag_started() {
        out.push(Command::Focus(i));
    }
    if let Some(at) = r.interact_pointer_pos().filter(|_| r.clicked()) {
        let (u, v) = ((at - rect.min) / rect.size()).into();
        out.push(Command::Probe(i, u, v));
    }
    let d = r.drag_delta();
    if d != egui::Vec2::ZERO {
        let pan = r.dragged_by(egui::PointerButton::Secondary)
            || r.dragged_by(egui::PointerButton::Middle)
            || ui.input(|i| i.modifiers.shift);
        if pan {
            out.push(Command::Pan(i, d.x, d.y, size.y));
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
            "{}×{}, {:.1} ms{roots}, {:.1} F-evaluations per pixel{again}",
            f.width,
            f.height,
            f.median_frame_ms(),
            f.mean_evals()
        ));
    }
    (Some(rect), area)
}
