//! The editor: the buffer with highlighting, squiggles at the diagnostics' spans.

use super::super::app::IdeApp;
use super::{char_index, severity_color};
use eframe::egui;

/// Past this size the editor shows a model without colours or line numbers ([`editor`]).
const PLAIN_BYTES: usize = 64 * 1024;

pub(super) fn editor(app: &mut IdeApp, ui: &mut egui::Ui) {
    let mut text = app.doc.text().to_string();
    let output = if text.len() > PLAIN_BYTES {
        // egui_code_editor colours the whole text again at every keystroke, and numbers every line
        // at every frame: 90 ms a keystroke in a machine-written model of 9,906 lines. Such a model
        // is shown plain, which takes 6.
        egui::ScrollArea::vertical()
            .id_salt("hyperfun_plain")
            .show(ui, |ui| {
                egui::TextEdit::multiline(&mut text)
                    .id_source("hyperfun")
                    .code_editor()
                    .lock_focus(true)
                    .desired_width(f32::INFINITY)
                    .show(ui)
            })
            .inner
    } else {
        egui_code_editor::CodeEditor::default()
            .id_source("hyperfun")
            .with_fontsize(13.0)
            .with_numlines(true)
            .vscroll(true)
            .show(ui, &mut text, &syntax())
            .0
    };
    let id = output.response.response.id;
    if let Some(offset) = app.jump.take() {
        let ci = char_index(&text, offset);
        let mut state = output.state.clone();
        state
            .cursor
            .set_char_range(Some(egui::text::CCursorRange::one(
                egui::text::CCursor::new(ci),
            )));
        state.store(ui.ctx(), id);
        ui.ctx().memory_mut(|m| m.request_focus(id));
    }
    squiggles(app, ui, &output, &text);
    app.type_text(&text);
}

/// Wavy underlines at the diagnostics' spans, a marker in the gutter, and the message on hover. While the
/// user is typing they are drawn faintly, and they never move the text.
fn squiggles(app: &IdeApp, ui: &egui::Ui, output: &egui::text_edit::TextEditOutput, text: &str) {
    let painter = ui
        .painter()
        .with_clip_rect(output.text_clip_rect.expand2(egui::vec2(12.0, 2.0)));
    let soft = app.typed.is_some();
    for (k, d) in app.shown.diagnostics.iter().enumerate() {
        let (a, b) = (char_index(text, d.span.start), char_index(text, d.span.end));
        let at = |c: usize| {
            output
                .galley
                .pos_from_cursor(egui::text::CCursor::new(c))
                .translate(output.galley_pos.to_vec2())
        };
        let (ra, rb) = (at(a), at(b.max(a + 1)));
        let x1 = if (rb.min.y - ra.min.y).abs() < 1.0 {
            rb.min.x
        } else {
            ra.min.x + 8.0
        };
        let x1 = x1.max(ra.min.x + 6.0);
        let base = severity_color(d.severity);
        let color = if soft {
            base.gamma_multiply(0.35)
        } else {
            base
        };
        let y = ra.max.y - 1.0;
        let mut points = Vec::new();
        let mut x = ra.min.x;
        let mut up = true;
        while x <= x1 {
            points.push(egui::pos2(x, if up { y - 1.5 } else { y + 1.0 }));
            up = !up;
            x += 2.5;
        }
        painter.add(egui::Shape::line(points, egui::Stroke::new(1.2, color)));
        // The gutter marker, just left of the text.
        painter.circle_filled(
            egui::pos2(output.galley_pos.x - 5.0, ra.center().y),
            3.0,
            color,
        );
        let rect =
            egui::Rect::from_min_max(egui::pos2(ra.min.x, ra.min.y), egui::pos2(x1, ra.max.y));
        let r = ui.interact(
            rect,
            ui.scope_id().with(("diagnostic", k)),
            egui::Sense::hover(),
        );
        r.on_hover_text(&d.message);
    }
}

/// HyperFun highlighting: keywords, built-ins and library names.
pub fn syntax() -> egui_code_editor::Syntax {
    let mut s = egui_code_editor::Syntax {
        language: "HyperFun",
        case_sensitive: false,
        comment: "--",
        comment_multiline: ["--[[", "]]--"],
        ..Default::default()
    };
    s.keywords = [
        "array", "if", "then", "else", "endif", "while", "loop", "endloop", "and", "or", "not",
        "xor",
    ]
    .into_iter()
    .collect();
    s.types = ["x", "a", "s"].into_iter().collect();
    s.special = crate::builtins::FUNCS.iter().map(|f| f.name).collect();
    s
}
