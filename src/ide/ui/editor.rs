//! The editor: the buffer with highlighting, squiggles at the diagnostics' spans.

use super::super::app::{Command, EditorLayout, IdeApp};
use super::super::complete::{self, Candidate};
use super::super::probe::Probe;
use super::super::theme::palette;
use super::{char_index, severity_color};
use crate::builtins;
use crate::hyperfun::lexer::{lex, TokenKind};
use eframe::egui;

/// Past this size the editor shows a model in one colour ([`Highlighter`]).
const PLAIN_BYTES: usize = 64 * 1024;
/// The editor's font size, in points.
const FONT_SIZE: f32 = 13.0;

/// The completion list while it is open, kept in egui's memory from frame to frame.
#[derive(Clone, Copy, Debug, Default)]
struct Completing {
    /// Where the name being completed starts (a byte offset).
    start: usize,
    selected: usize,
}

fn completing_id() -> egui::Id {
    egui::Id::unique("hyperfun_completion")
}

/// Where the text edit's id is remembered: it is known only once the editor is shown, and the keys the
/// completion list takes must be taken before.
fn edit_id_key() -> egui::Id {
    egui::Id::unique("hyperfun_edit_id")
}

pub(super) fn editor(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    find_bar(app, ui, out);
    let ctx = ui.ctx().clone();
    let mut text = app.work.doc.text().to_string();
    let edit_id: Option<egui::Id> = ctx.data(|d| d.get_temp(edit_id_key()));
    // The completion list's keys, before the text edit turns Enter into a new line and the arrows into
    // cursor moves.
    let mut placed = None;
    let mut forced = false;
    if let Some(id) = edit_id.filter(|id| ctx.memory(|m| m.has_focus(*id))) {
        forced = ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, egui::Key::Space));
        placed = completion_keys(&ctx, id, &mut text);
    }
    let row = ui.fonts_mut(|f| f.row_height(&egui::FontId::monospace(FONT_SIZE)));
    // Rows enough to fill the column, so the editor is as tall as the window lets it be.
    let rows = ((ui.available_height() - 2.0 * row) / row).floor().max(4.0) as usize;
    let output = code_edit(ui, &mut text, rows);
    let id = output.response.response.id;
    ctx.data_mut(|d| d.insert_temp(edit_id_key(), id));
    let mut state = output.state.clone();
    let set_cursor = |state: &mut egui::text_edit::TextEditState, a: usize, b: usize| {
        state
            .cursor
            .set_char_range(Some(egui::text::CCursorRange::two(
                egui::text::CCursor::new(a),
                egui::text::CCursor::new(b),
            )));
        state.clone().store(&ctx, id);
    };
    if let Some(byte) = placed {
        let ci = char_index(&text, byte as u32);
        set_cursor(&mut state, ci, ci);
    }
    if let Some((a, b)) = app.jump.take() {
        set_cursor(&mut state, char_index(&text, a), char_index(&text, b));
        ctx.memory_mut(|m| m.request_focus(id));
    }
    let cursor = state.cursor.char_range().map(|r| {
        (
            byte_index(&text, r.secondary.index.0),
            byte_index(&text, r.primary.index.0),
        )
    });
    let layout = EditorLayout::new(
        output.response.response.rect,
        output.galley.clone(),
        output.galley_pos,
        cursor,
    );
    squiggles(app, ui, &output, &text);
    let typed = text != app.work.doc.text();
    if let Some(byte) = completion_list(&ctx, &layout, &mut text, typed || forced) {
        let ci = char_index(&text, byte as u32);
        set_cursor(&mut state, ci, ci);
        ctx.memory_mut(|m| m.request_focus(id));
    }
    hover_help(
        ui,
        &output.response.response,
        &layout,
        &text,
        app.probe.as_ref(),
    );
    app.editor = Some(layout);
    app.type_text(&text);
}

/// The byte offset of a character index (the inverse of [`char_index`]).
fn byte_index(text: &str, chars: usize) -> usize {
    text.char_indices()
        .nth(chars)
        .map_or(text.len(), |(b, _)| b)
}

/// The name being typed before the byte offset `cursor`, and what completes it.
fn offered(text: &str, cursor: usize) -> Option<(std::ops::Range<usize>, Vec<Candidate>)> {
    let r = complete::prefix_at(text, cursor)?;
    let c = complete::candidates(text, &text[r.clone()], r.clone());
    (!c.is_empty()).then_some((r, c))
}

/// Takes the keys of an open completion list: the arrows choose, Enter or Tab puts the choice in `text`,
/// Escape closes the list. Returns where the cursor goes after a choice was put in.
fn completion_keys(ctx: &egui::Context, id: egui::Id, text: &mut String) -> Option<usize> {
    let mut c: Completing = ctx.data(|d| d.get_temp(completing_id()))?;
    let state = egui::text_edit::TextEditState::load(ctx, id)?;
    let cursor = byte_index(text, state.cursor.char_range()?.primary.index.0);
    let Some((range, list)) = offered(text, cursor).filter(|(r, _)| r.start == c.start) else {
        ctx.data_mut(|d| d.remove::<Completing>(completing_id()));
        return None;
    };
    let none = egui::Modifiers::NONE;
    let (down, up, accept, close) = ctx.input_mut(|i| {
        (
            i.consume_key(none, egui::Key::ArrowDown),
            i.consume_key(none, egui::Key::ArrowUp),
            i.consume_key(none, egui::Key::Enter) || i.consume_key(none, egui::Key::Tab),
            i.consume_key(none, egui::Key::Escape),
        )
    });
    if close {
        ctx.data_mut(|d| d.remove::<Completing>(completing_id()));
        return None;
    }
    if down {
        c.selected = (c.selected + 1) % list.len();
    }
    if up {
        c.selected = (c.selected + list.len() - 1) % list.len();
    }
    if accept {
        ctx.data_mut(|d| d.remove::<Completing>(completing_id()));
        let name = &list[c.selected.min(list.len() - 1)].name;
        return Some(put(text, range, name));
    }
    ctx.data_mut(|d| d.insert_temp(completing_id(), c));
    None
}

/// Puts `name` in place of the range; returns the byte offset just after it.
fn put(text: &mut String, range: std::ops::Range<usize>, name: &str) -> usize {
    // The rest of a name the cursor is inside goes too: completing `hfSp|here` gives one name.
    let end = complete::word_at(text, range.end).map_or(range.end, |w| w.end);
    text.replace_range(range.start..end, name);
    range.start + name.len()
}

/// Shows the completion list under the cursor while a name is being typed (`opening`: this frame typed,
/// or Ctrl+Space asked). Returns where the cursor goes when a choice was clicked.
fn completion_list(
    ctx: &egui::Context,
    layout: &EditorLayout,
    text: &mut String,
    opening: bool,
) -> Option<usize> {
    let (_, cursor) = layout.cursor?;
    let open: Option<Completing> = ctx.data(|d| d.get_temp(completing_id()));
    // Nothing to offer while no list is open and none opens: `offered` lexes the whole text.
    if open.is_none() && !opening {
        return None;
    }
    let (range, list) = offered(text, cursor)?;
    let mut c = match open {
        Some(c) if c.start == range.start => c,
        // A list opens as a name is typed, from its second letter on.
        _ if opening && range.len() >= 2 => Completing {
            start: range.start,
            selected: 0,
        },
        _ => {
            ctx.data_mut(|d| d.remove::<Completing>(completing_id()));
            return None;
        }
    };
    c.selected = c.selected.min(list.len() - 1);
    ctx.data_mut(|d| d.insert_temp(completing_id(), c));
    let at = layout
        .char_rect(char_index(text, range.start as u32))
        .left_bottom();
    let mut chosen = None;
    egui::Area::new(egui::Id::unique("hyperfun_completion_list"))
        .order(egui::Order::Foreground)
        .fixed_pos(at + egui::vec2(0.0, 2.0))
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                for (k, cand) in list.iter().enumerate() {
                    let label = if cand.doc.is_empty() {
                        format!("{} ({})", cand.name, cand.detail)
                    } else {
                        cand.detail.clone()
                    };
                    let text = egui::RichText::new(label).monospace();
                    let mut r = ui.selectable_label(k == c.selected, text);
                    if !cand.doc.is_empty() {
                        r = r.on_hover_text(cand.doc);
                    }
                    if r.clicked() {
                        chosen = Some(k);
                    }
                }
                ui.weak("Enter or Tab completes, Esc closes");
            });
        });
    let k = chosen?;
    ctx.data_mut(|d| d.remove::<Completing>(completing_id()));
    Some(put(text, range, &list[k].name))
}

/// The signature and a line of help for the library or built-in function under the pointer, or a
/// variable's value at the point last clicked in a pane.
fn hover_help(
    ui: &egui::Ui,
    edit: &egui::Response,
    layout: &EditorLayout,
    text: &str,
    probe: Option<&Probe>,
) {
    let Some(pos) = edit.hover_pos() else {
        return;
    };
    let at = byte_index(text, layout.index_at(pos));
    let Some(word) = complete::word_at(text, at) else {
        return;
    };
    let help = complete::hover(text, word.start).or_else(|| probe?.describe(&text[word.clone()]));
    let Some(help) = help else {
        return;
    };
    let (a, b) = (
        char_index(text, word.start as u32),
        char_index(text, word.end as u32),
    );
    let rect = layout.char_rect(a).union(layout.char_rect(b));
    if !rect.contains(pos) {
        return;
    }
    ui.interact(
        rect,
        ui.scope_id().with(("hover_help", word.start)),
        egui::Sense::hover(),
    )
    .on_hover_text(egui::RichText::new(help).monospace());
}

/// The find bar (Ctrl+F, with replace on Ctrl+H) and the go-to-line field (Ctrl+G), above the editor.
fn find_bar(app: &mut IdeApp, ui: &mut egui::Ui, out: &mut Vec<Command>) {
    if let Some(line) = &mut app.goto {
        ui.horizontal(|ui| {
            ui.label("Go to line");
            let r = ui.add(egui::TextEdit::singleline(line).desired_width(80.0));
            r.request_focus();
            let (enter, escape) = ui.input(|i| {
                (
                    i.key_pressed(egui::Key::Enter),
                    i.key_pressed(egui::Key::Escape),
                )
            });
            match line.trim().parse::<u32>() {
                Ok(n) if enter => out.push(Command::GoToLine(n)),
                Err(_) if enter && !line.trim().is_empty() => {
                    ui.colored_label(ui.visuals().error_fg_color, "a line number");
                }
                _ => {}
            }
            if escape || ui.small_button("x").on_hover_text("close (Esc)").clicked() {
                out.push(Command::CloseGoTo);
            }
        });
    }
    let Some(f) = &mut app.find else {
        return;
    };
    ui.horizontal(|ui| {
        let r = ui.add(
            egui::TextEdit::singleline(&mut f.query)
                .hint_text("find")
                .desired_width(150.0),
        );
        if std::mem::take(&mut f.focus) {
            r.request_focus();
        }
        let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        let shift = ui.input(|i| i.modifiers.shift);
        if enter || ui.small_button("next").clicked() {
            out.push(Command::FindNext { backwards: shift });
            // Enter again finds the one after.
            r.request_focus();
        }
        if ui.small_button("previous").clicked() {
            out.push(Command::FindNext { backwards: true });
        }
        let escape = ui.input(|i| i.key_pressed(egui::Key::Escape));
        if escape || ui.small_button("x").on_hover_text("close (Esc)").clicked() {
            out.push(Command::CloseFind);
        }
    });
    if f.replace {
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut f.with)
                    .hint_text("replace with")
                    .desired_width(150.0),
            );
            if ui.small_button("replace").clicked() {
                out.push(Command::Replace);
            }
            if ui
                .small_button("all")
                .on_hover_text("replace every match")
                .clicked()
            {
                out.push(Command::ReplaceAll);
            }
        });
    }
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

/// The text edit with HyperFun colours and line numbers on the editor's dark background, no wrapping,
/// scrolled both ways. The colours are laid out once per text (egui's frame cache), not at every frame; past
/// [`PLAIN_BYTES`] the text is shown in one colour.
fn code_edit(ui: &mut egui::Ui, text: &mut String, rows: usize) -> egui::text_edit::TextEditOutput {
    let font = egui::FontId::monospace(FONT_SIZE);
    // In a dark window every panel has the editor's colour and the window's clear paints it (see
    // `theme`); in a light one the column gets one dark layer of its own.
    if ui.visuals().panel_fill != palette::BG {
        let full = ui.available_rect_before_wrap();
        ui.painter().rect_filled(full, 2.0, palette::BG);
    }
    let lines = text.matches('\n').count() + 1;
    let digits = lines.max(rows).to_string().len();
    let char_w = ui.fonts_mut(|f| f.glyph_width(&font, '0'));
    let gutter = char_w * digits as f32 + 10.0;
    let visuals = &mut ui.style_mut().visuals;
    visuals.extreme_bg_color = palette::BG;
    visuals.selection.bg_fill = palette::SELECTION;
    visuals.selection.stroke.color = palette::TEXT;
    visuals.text_cursor.stroke.color = palette::TEXT;
    egui::ScrollArea::both()
        .id_salt("hyperfun_scroll")
        // Following the cursor jumps, as editors do: an animated scroll repaints the window in every
        // frame until it arrives, and typing at a long line's end scrolls at every keystroke.
        .animated(false)
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.horizontal_top(|ui| {
                let (numbers, _) = ui.allocate_exact_size(
                    egui::vec2(gutter, ui.available_height()),
                    egui::Sense::hover(),
                );
                let mut layouter = |ui: &egui::Ui, buf: &dyn egui::TextBuffer, _wrap: f32| {
                    let job = ui.ctx().memory_mut(|m| {
                        m.caches
                            .cache::<egui::cache::FrameCache<egui::text::LayoutJob, Highlighter>>()
                            .get(buf.as_str())
                            .clone()
                    });
                    ui.fonts_mut(|f| f.layout_job(job))
                };
                let output = egui::TextEdit::multiline(text)
                    .id_source("hyperfun")
                    .font(font.clone())
                    .code_editor()
                    .frame(egui::Frame::NONE)
                    .lock_focus(true)
                    .desired_rows(rows)
                    .desired_width(f32::INFINITY)
                    .layouter(&mut layouter)
                    .show(ui);
                line_numbers(ui, &output, numbers, &font);
                scroll_to_moved_cursor(ui, &output);
                output
            })
            .inner
        })
        .inner
}

/// The number of each line, right-aligned in the gutter, for the rows in view.
fn line_numbers(
    ui: &egui::Ui,
    output: &egui::text_edit::TextEditOutput,
    gutter: egui::Rect,
    font: &egui::FontId,
) {
    let clip = ui.clip_rect();
    let painter = ui.painter();
    let mut line = 1;
    let mut starts_line = true;
    for row in &output.galley.rows {
        let y = output.galley_pos.y + row.pos.y;
        if starts_line && y + row.row.size.y >= clip.min.y && y <= clip.max.y {
            painter.text(
                egui::pos2(gutter.max.x - 6.0, y),
                egui::Align2::RIGHT_TOP,
                line.to_string(),
                font.clone(),
                palette::GUTTER,
            );
        }
        if row.ends_with_newline {
            line += 1;
        }
        starts_line = row.ends_with_newline;
        if y > clip.max.y {
            break;
        }
    }
}

/// Scrolls the cursor into view when it moved without a keystroke in the editor (a jump from the
/// diagnostics, find, go to line, a completion).
fn scroll_to_moved_cursor(ui: &egui::Ui, output: &egui::text_edit::TextEditOutput) {
    let key = output.response.response.id.with("last_cursor");
    let now = output.cursor_range.map(|c| c.primary.index.0);
    // Stored as it is, an `Option`: read back as a plain index it never matched, and the window
    // scrolled (and so repainted) in every frame.
    let before = ui.data(|d| d.get_temp::<Option<usize>>(key));
    if before != Some(now) {
        ui.data_mut(|d| d.insert_temp(key, now));
        if let (Some(c), true) = (output.cursor_range, output.response.response.has_focus()) {
            let at = output
                .galley
                .pos_from_cursor(c.primary)
                .translate(output.galley_pos.to_vec2());
            ui.scroll_to_rect(at.expand(4.0), None);
        }
    }
}

/// Lays out the buffer in HyperFun's colours from the lexer's tokens: keywords, numbers, strings, the
/// arrays `x`, `a`, `s`, library and built-in names, operators, and comments between tokens.
#[derive(Default)]
struct Highlighter;

impl egui::cache::ComputerMut<&str, egui::text::LayoutJob> for Highlighter {
    fn compute(&mut self, text: &str) -> egui::text::LayoutJob {
        let font = egui::FontId::monospace(FONT_SIZE);
        let mut job = egui::text::LayoutJob::default();
        job.wrap.max_width = f32::INFINITY;
        let put = |job: &mut egui::text::LayoutJob, part: &str, color: egui::Color32| {
            if !part.is_empty() {
                job.append(part, 0.0, egui::TextFormat::simple(font.clone(), color));
            }
        };
        if text.len() > PLAIN_BYTES {
            put(&mut job, text, palette::TEXT);
            return job;
        }
        let mut at = 0;
        for t in lex(text).tokens {
            let (a, b) = (t.span.start as usize, t.span.end as usize);
            if a < at || b > text.len() {
                continue;
            }
            // Between tokens: white space and comments.
            put(&mut job, &text[at..a], palette::COMMENT);
            let word = &text[a..b];
            use TokenKind as K;
            let color = match t.kind {
                K::Number => palette::NUMBER,
                K::Str => palette::STRING,
                K::Ident if ["x", "a", "s"].iter().any(|n| n.eq_ignore_ascii_case(word)) => {
                    palette::ARRAY
                }
                K::Ident if builtins::lookup(word).is_some() => palette::LIBRARY,
                K::Ident | K::Illegal | K::Eof => palette::TEXT,
                K::KwArray
                | K::KwIf
                | K::KwThen
                | K::KwElse
                | K::KwEndif
                | K::KwWhile
                | K::KwLoop
                | K::KwEndloop
                | K::KwAnd
                | K::KwOr
                | K::KwNot
                | K::KwXor => palette::KEYWORD,
                _ => palette::PUNCT,
            };
            put(&mut job, word, color);
            at = b;
        }
        put(&mut job, &text[at..], palette::COMMENT);
        job
    }
}
