//! The eframe app: a thin layer of widgets over the IDE's state.
//!
//! Panels draw the state and return [`Command`]s; [`IdeApp::apply`] carries them out once per frame, so no
//! widget mutates deep state. Renders use hypercast's own offscreen renderer and are shown as textures.

use super::compile::{Compiler, LastGood};
use super::document::{diff, Document, External, Resolution};
use super::watch::{FileEvent, Watcher};
use crate::hyperfun::diag::{LineIndex, Severity};
use crate::render::{Frame, Gpu, RenderError};
use crate::roots;
use crate::scene::{self, Camera, Projection, Sampling, Settings};
use eframe::egui;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long typing must pause before the buffer is recompiled.
const TYPING_PAUSE: Duration = Duration::from_millis(300);

/// A viewport's render mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PaneMode {
    General,
    Exact,
}

pub struct Pane {
    pub mode: PaneMode,
    pub texture: Option<egui::TextureHandle>,
    /// The last frame shown, kept while a newer compile fails.
    pub frame: Option<Frame>,
    /// Why this mode is unavailable for the current model.
    pub unavailable: Option<String>,
    pub cpu_roots_ms: Option<f64>,
    /// Where the last frame was drawn in the window, in points.
    pub rect: Option<egui::Rect>,
}

impl std::fmt::Debug for Pane {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pane")
            .field("mode", &self.mode)
            .finish_non_exhaustive()
    }
}

/// What a panel asks the app to do.
#[must_use]
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Save,
    Reload,
    Export,
    Resolve(Resolution),
    Orbit(f32, f32),
    Zoom(f32),
    Fit,
    SetSteps(Option<u32>),
    SetParam(usize, f64),
    /// Put the editor's cursor at this byte offset.
    Jump(u32),
}

/// The IDE's runtime state.
pub struct IdeApp {
    pub doc: Document,
    /// The name shown in titles and messages.
    pub name: String,
    watcher: Option<Watcher>,
    compiler: Compiler,
    pub shown: LastGood,
    gpu: Option<Arc<Gpu>>,
    pub gpu_error: Option<String>,
    pub panes: Vec<Pane>,
    pub azimuth: f32,
    pub elevation: f32,
    pub zoom: f32,
    pub steps: Option<u32>,
    pub preview: u32,
    /// When the buffer last changed by typing, if not yet compiled.
    typed: Option<Instant>,
    /// A new program or view waits to be rendered.
    needs_render: bool,
    /// The change behind the program being rendered, for the hot-swap latency.
    change_at: Option<Instant>,
    pub swap_latency_ms: Option<f64>,
    pub status: String,
    pub show_diff: bool,
    /// Recompile only on save, not after a pause in typing.
    pub on_save_only: bool,
    /// The model's a[] values, kept across reloads.
    pub params: Vec<f64>,
    /// A cursor position (byte offset) the editor should move to on its next frame.
    jump: Option<u32>,
}

impl std::fmt::Debug for IdeApp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IdeApp")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

impl IdeApp {
    /// The IDE on a file, or on the bundled example when `path` is `None`. With a `ctx`, the watcher and
    /// the compile thread wake the UI when they have news; without, the UI polls.
    pub fn new(path: Option<PathBuf>, ctx: Option<&egui::Context>) -> IdeApp {
        let wake: Option<super::compile::Waker> = ctx.map(|c| {
            let c = c.clone();
            std::sync::Arc::new(move || c.request_repaint()) as super::compile::Waker
        });
        let (doc, name) = match &path {
            Some(p) => match Document::open(p) {
                Ok(d) => (d, p.display().to_string()),
                Err(e) => {
                    let mut d = Document::scratch("");
                    d.path = Some(p.clone());
                    let name = p.display().to_string();
                    let mut app = IdeApp::with_document(d, name, wake);
                    app.status = format!("can't read `{}`: {e}", p.display());
                    return app;
                }
            },
            None => {
                let (name, text) = crate::cli::BUNDLED_EXAMPLE;
                (Document::scratch(text), name.to_string())
            }
        };
        IdeApp::with_document(doc, name, wake)
    }

    fn with_document(doc: Document, name: String, wake: Option<super::compile::Waker>) -> IdeApp {
        let (gpu, gpu_error) = match Gpu::new() {
            Ok(g) => (Some(Arc::new(g)), None),
            Err(e) => (None, Some(e.to_string())),
        };
        let watcher = doc
            .path
            .as_ref()
            .and_then(|p| Watcher::with_waker(p, Some(doc.text().to_string()), wake.clone()).ok());
        let compiler = Compiler::spawn(gpu.clone(), wake).expect("the compile thread starts");
        let mut app = IdeApp {
            doc,
            name,
            watcher,
            compiler,
            shown: LastGood::default(),
            gpu,
            gpu_error,
            panes: [PaneMode::General, PaneMode::Exact]
                .into_iter()
                .map(|mode| Pane {
                    mode,
                    texture: None,
                    frame: None,
                    unavailable: None,
                    cpu_roots_ms: None,
                    rect: None,
                })
                .collect(),
            azimuth: 30.0,
            elevation: 25.0,
            zoom: 1.0,
            steps: None,
            preview: 256,
            typed: None,
            needs_render: false,
            change_at: None,
            swap_latency_ms: None,
            status: String::new(),
            show_diff: false,
            on_save_only: false,
            params: Vec::new(),
            jump: None,
        };
        if let Ok(d) = scene::directives(app.doc.text()) {
            if let Some((az, el, _)) = d.orbit {
                app.azimuth = az as f32;
                app.elevation = el as f32;
            }
        }
        app.submit(Instant::now());
        app
    }

    fn submit(&mut self, since: Instant) {
        self.compiler.submit(self.doc.text(), None, since);
    }

    /// The render settings for the current model and view, at `size`².
    /// The model's box and the orbit distance of its default view, from its directives.
    fn frame(&self) -> (crate::scene::Aabb, f64) {
        let d = scene::directives(self.doc.text()).unwrap_or_default();
        let bbox = d.bbox.unwrap_or_default();
        let dist = match d.orbit {
            Some((_, _, dist)) => dist,
            None => {
                let base = Camera::framing(&bbox);
                (base.eye - base.target).length()
            }
        };
        (bbox, dist)
    }

    /// The view as `hypercast render --orbit` takes it: azimuth, elevation, distance.
    pub fn orbit(&self) -> (f64, f64, f64) {
        let (_, dist) = self.frame();
        (
            f64::from(self.azimuth),
            f64::from(self.elevation),
            dist / f64::from(self.zoom),
        )
    }

    pub fn settings(&self, size: u32) -> Settings {
        let (bbox, dist) = self.frame();
        let camera = Camera::orbit(
            bbox.center(),
            f64::from(self.azimuth),
            f64::from(self.elevation),
            dist / f64::from(self.zoom),
            Projection::Perspective(35.0),
        );
        let mut s = Settings::new(size, size, bbox, camera);
        if let Some(n) = self.steps {
            s.sampling = Sampling::Steps(n);
        }
        s.params = self.params.clone();
        s
    }

    /// Takes in file events, compile outcomes and typing; renders when something changed. Called once per
    /// frame; also the whole app logic for tests.
    pub fn tick(&mut self, ctx: &egui::Context) {
        let mut events = Vec::new();
        if let Some(w) = &self.watcher {
            while let Ok(e) = w.events.try_recv() {
                events.push(e);
            }
        }
        for e in events {
            match e {
                FileEvent::Changed(text) => match self.doc.external(&text) {
                    External::Reloaded => {
                        self.status = "reloaded from disk".into();
                        self.submit(Instant::now());
                    }
                    External::Conflict => {
                        self.status =
                            "the file changed on disk while you have unsaved edits".into();
                    }
                    External::Same => {}
                },
                FileEvent::Removed => {
                    self.status = "the file was removed from disk; your buffer is kept".into()
                }
                FileEvent::Unreadable(e) => self.status = format!("can't read the file: {e}"),
            }
        }
        if let Some(t) = self.typed.filter(|_| !self.on_save_only) {
            if t.elapsed() >= TYPING_PAUSE {
                self.typed = None;
                self.submit(t);
            } else {
                ctx.request_repaint_after(TYPING_PAUSE - t.elapsed());
            }
        }
        while let Ok(o) = self.compiler.outcomes.try_recv() {
            let since = o.since;
            if self.shown.accept(o) {
                self.needs_render = true;
                self.change_at = Some(since);
                let a_dim = self
                    .shown
                    .good
                    .as_ref()
                    .and_then(|g| g.program.as_ref())
                    .map_or(0, |p| p.root().a_dim);
                self.params.resize(a_dim as usize, 0.0);
            }
            ctx.request_repaint();
        }
        if self.needs_render {
            self.needs_render = false;
            let start = Instant::now();
            self.render_panes(ctx);
            if let Some(t) = self.change_at.take() {
                let ms = t.elapsed().as_secs_f64() * 1e3;
                self.swap_latency_ms = Some(ms);
                let compile = self.shown.good.as_ref().map_or(0.0, |g| g.compile_ms);
                eprintln!(
                    "hypercast: hot swap of {} took {ms:.1} ms from the change to the new frames \
                     (compiling and pipelines {compile:.1} ms, rendering the panes {:.1} ms)",
                    self.name,
                    start.elapsed().as_secs_f64() * 1e3
                );
            }
        }
    }

    fn render_panes(&mut self, ctx: &egui::Context) {
        let (Some(gpu), Some(good)) = (&self.gpu, &self.shown.good) else {
            return;
        };
        let Some(Ok(pipeline)) = &good.pipeline else {
            return;
        };
        let s = self.settings(self.preview);
        let program = good.program.as_ref().expect("good outcomes have programs");
        for pane in &mut self.panes {
            let result: Result<Frame, RenderError> = match pane.mode {
                PaneMode::General => {
                    pane.unavailable = None;
                    gpu.render(pipeline, &s, 1)
                }
                PaneMode::Exact => match roots::analyze(program, &s.params) {
                    Ok(solver) => {
                        pane.unavailable = None;
                        let start = Instant::now();
                        let t = roots::encode(&roots::depths(&solver, &s));
                        pane.cpu_roots_ms = Some(start.elapsed().as_secs_f64() * 1e3);
                        gpu.render_exact(pipeline, &s, &t, 1)
                    }
                    Err(e) => {
                        let lc =
                            LineIndex::new(self.doc.text()).line_col(self.doc.text(), e.span.start);
                        pane.unavailable = Some(format!("{} at {lc}", e.reason));
                        continue;
                    }
                },
            };
            match result {
                Ok(f) => {
                    let image = egui::ColorImage::from_rgba_unmultiplied(
                        [f.width as usize, f.height as usize],
                        &f.rgba,
                    );
                    let name = format!("pane-{:?}", pane.mode);
                    match &mut pane.texture {
                        Some(t) => t.set(image, egui::TextureOptions::LINEAR),
                        None => {
                            pane.texture =
                                Some(ctx.load_texture(name, image, egui::TextureOptions::LINEAR))
                        }
                    }
                    pane.frame = Some(f);
                }
                Err(e) => self.status = format!("render failed: {e}"),
            }
        }
    }

    /// Replaces the buffer as if the user typed it.
    pub fn type_text(&mut self, text: &str) {
        if text != self.doc.text() {
            self.doc.edit(text);
            self.typed = Some(Instant::now());
        }
    }

    pub fn apply(&mut self, c: Command) {
        match c {
            Command::Save => {
                if let Some(w) = &self.watcher {
                    w.expect(self.doc.text());
                }
                self.status = match self.doc.save() {
                    Ok(()) => format!("saved {}", self.name),
                    Err(e) => format!("can't save: {e}"),
                };
                if self.typed.take().is_some() {
                    self.submit(Instant::now());
                }
            }
            Command::Reload => {
                if let Some(p) = self.doc.path.clone() {
                    match std::fs::read_to_string(&p) {
                        Ok(t) => {
                            self.doc.edit(&t);
                            self.doc.saved(&t);
                            self.submit(Instant::now());
                        }
                        Err(e) => self.status = format!("can't read `{}`: {e}", p.display()),
                    }
                }
            }
            Command::Export => self.status = self.export(1024).unwrap_or_else(|e| e),
            Command::Resolve(r) => {
                self.doc.resolve(r);
                self.show_diff = false;
                self.submit(Instant::now());
            }
            Command::Orbit(dx, dy) => {
                self.azimuth -= dx * 0.4;
                self.elevation = (self.elevation + dy * 0.4).clamp(-89.0, 89.0);
                self.needs_render = true;
            }
            Command::Zoom(f) => {
                self.zoom = (self.zoom * f).clamp(0.05, 50.0);
                self.needs_render = true;
            }
            Command::Fit => {
                self.zoom = 1.0;
                self.needs_render = true;
            }
            Command::SetSteps(s) => {
                self.steps = s;
                self.needs_render = true;
            }
            Command::Jump(offset) => self.jump = Some(offset),
            Command::SetParam(i, v) => {
                if let Some(p) = self.params.get_mut(i) {
                    *p = v;
                    self.needs_render = true;
                }
            }
        }
    }

    /// Renders the general pane at `size`² and writes a PNG beside the model; returns a message.
    pub fn export(&self, size: u32) -> Result<String, String> {
        let (Some(gpu), Some(good)) = (&self.gpu, &self.shown.good) else {
            return Err("nothing to export yet".into());
        };
        let Some(Ok(pipeline)) = &good.pipeline else {
            return Err("nothing to export yet".into());
        };
        let f = gpu
            .render(pipeline, &self.settings(size), 1)
            .map_err(|e| e.to_string())?;
        let path = match &self.doc.path {
            Some(p) => p.with_extension("png"),
            None => PathBuf::from("hypercast-screenshot.png"),
        };
        image::save_buffer(
            &path,
            &f.rgba,
            f.width,
            f.height,
            image::ExtendedColorType::Rgba8,
        )
        .map_err(|e| format!("can't write `{}`: {e}", path.display()))?;
        Ok(format!("exported {}", path.display()))
    }

    fn ui_panels(&mut self, ui: &mut egui::Ui) -> Vec<Command> {
        let mut out = Vec::new();
        let ctx = ui.ctx().clone();
        if ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, egui::Key::S)) {
            out.push(Command::Save);
        }
        if ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, egui::Key::R)) {
            out.push(Command::Reload);
        }
        if ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, egui::Key::E)) {
            out.push(Command::Export);
        }
        // F fits the view, unless the editor (or any text field) has the keyboard.
        let typing = ctx.memory(|m| m.focused().is_some());
        if !typing && ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::F)) {
            out.push(Command::Fit);
        }
        egui::Panel::top("menu").show(ui, |ui| {
            ui.horizontal(|ui| {
                if ui.button("Save").clicked() {
                    out.push(Command::Save);
                }
                if ui.button("Reload").clicked() {
                    out.push(Command::Reload);
                }
                if ui.button("Export screenshot").clicked() {
                    out.push(Command::Export);
                }
                ui.separator();
                let mut auto = self.steps.is_none();
                if ui.checkbox(&mut auto, "auto intervals").changed() {
                    out.push(Command::SetSteps(if auto { None } else { Some(64) }));
                }
                if let Some(mut n) = self.steps {
                    if ui
                        .add(egui::Slider::new(&mut n, 4..=1024).text("intervals"))
                        .changed()
                    {
                        out.push(Command::SetSteps(Some(n)));
                    }
                }
                if ui.button("Fit").clicked() {
                    out.push(Command::Fit);
                }
                ui.checkbox(&mut self.on_save_only, "on save only");
                for (i, v) in self.params.iter().enumerate() {
                    let mut x = *v;
                    if ui
                        .add(
                            egui::DragValue::new(&mut x)
                                .speed(0.05)
                                .prefix(format!("a[{}] ", i + 1)),
                        )
                        .changed()
                    {
                        out.push(Command::SetParam(i, x));
                    }
                }
            });
        });
        egui::Panel::bottom("status").show(ui, |ui| {
            ui.horizontal(|ui| {
                let dirty = if self.doc.dirty() { " (modified)" } else { "" };
                ui.label(format!("{}{dirty}", self.name));
                ui.separator();
                if let Some(ms) = self.swap_latency_ms {
                    ui.label(format!("hot swap {ms:.0} ms"));
                }
                if let Some(e) = &self.gpu_error {
                    ui.colored_label(egui::Color32::RED, e);
                }
                if self
                    .gpu
                    .as_ref()
                    .is_some_and(|g| g.info.device_type == wgpu::DeviceType::Cpu)
                {
                    ui.label("software renderer");
                }
                ui.label(&self.status);
            });
        });
        egui::Panel::bottom("diagnostics")
            .resizable(true)
            .default_size(110.0)
            .show(ui, |ui| {
                let text = self.doc.text().to_string();
                let index = LineIndex::new(&text);
                egui::ScrollArea::vertical().show(ui, |ui| {
                    if self.shown.diagnostics.is_empty() {
                        ui.label("no problems");
                    }
                    for d in &self.shown.diagnostics {
                        let lc = index.line_col(&text, d.span.start);
                        let color = match d.severity {
                            Severity::Error => egui::Color32::from_rgb(230, 90, 80),
                            Severity::Warning => egui::Color32::from_rgb(220, 180, 60),
                        };
                        let r = ui.add(
                            egui::Label::new(
                                egui::RichText::new(format!("{lc}: {}", d.message)).color(color),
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
            });
        if let Some(c) = self.doc.conflict.clone() {
            egui::Window::new("The file changed on disk").show(&ctx, |ui| {
                ui.label("You have unsaved edits, and the file changed on disk.");
                ui.horizontal(|ui| {
                    if ui.button("Keep mine").clicked() {
                        out.push(Command::Resolve(Resolution::KeepMine));
                    }
                    if ui.button("Load theirs").clicked() {
                        out.push(Command::Resolve(Resolution::LoadTheirs));
                    }
                    ui.toggle_value(&mut self.show_diff, "Show the difference");
                });
                if self.show_diff {
                    egui::ScrollArea::vertical()
                        .max_height(300.0)
                        .show(ui, |ui| {
                            ui.monospace(diff(self.doc.text(), &c.theirs));
                        });
                }
            });
        }
        egui::Panel::left("editor")
            .resizable(true)
            .default_size(420.0)
            .show(ui, |ui| {
                let mut text = self.doc.text().to_string();
                let (output, _) = egui_code_editor::CodeEditor::default()
                    .id_source("hyperfun")
                    .with_fontsize(13.0)
                    .with_numlines(true)
                    .vscroll(true)
                    .show(ui, &mut text, &syntax());
                let id = output.response.response.id;
                if let Some(offset) = self.jump.take() {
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
                self.squiggles(ui, &output, &text);
                self.type_text(&text);
            });
        egui::CentralPanel::default().show(ui, |ui| {
            ui.columns(self.panes.len(), |cols| {
                for (pane, ui) in self.panes.iter_mut().zip(cols.iter_mut()) {
                    let title = match pane.mode {
                        PaneMode::General => "general",
                        PaneMode::Exact => "exact roots",
                    };
                    ui.heading(title);
                    if let Some(why) = &pane.unavailable {
                        ui.add_enabled(false, egui::Label::new(format!("unavailable: {why}")));
                        continue;
                    }
                    if let Some(t) = &pane.texture {
                        let side = ui
                            .available_width()
                            .min(ui.available_height() - 30.0)
                            .max(64.0);
                        let r = ui.add(
                            egui::Image::new(t)
                                .fit_to_exact_size(egui::vec2(side, side))
                                .sense(egui::Sense::click_and_drag()),
                        );
                        pane.rect = Some(r.rect);
                        if r.dragged() {
                            let d = r.drag_delta();
                            out.push(Command::Orbit(d.x, d.y));
                        }
                        if r.hovered() {
                            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                            if scroll != 0.0 {
                                out.push(Command::Zoom((scroll * 0.01).exp()));
                            }
                        }
                    }
                    if let Some(f) = &pane.frame {
                        let roots = pane
                            .cpu_roots_ms
                            .map_or(String::new(), |ms| format!(" + {ms:.1} ms CPU roots"));
                        ui.label(format!(
                            "{:.1} ms{roots}, {:.1} F-evaluations per pixel",
                            f.median_frame_ms(),
                            f.mean_evals()
                        ));
                    }
                }
            });
        });
        out
    }
}

/// The character index of a byte offset (egui's cursors count characters).
fn char_index(text: &str, offset: u32) -> usize {
    text.get(..(offset as usize).min(text.len()))
        .map_or(0, |t| t.chars().count())
}

impl IdeApp {
    /// Wavy underlines at the diagnostics' spans, a marker in the gutter, and the message on hover. While
    /// the user is typing they are drawn faintly, and they never move the text.
    fn squiggles(&self, ui: &egui::Ui, output: &egui::text_edit::TextEditOutput, text: &str) {
        let painter = ui
            .painter()
            .with_clip_rect(output.text_clip_rect.expand2(egui::vec2(12.0, 2.0)));
        let soft = self.typed.is_some();
        for (k, d) in self.shown.diagnostics.iter().enumerate() {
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
            let base = match d.severity {
                Severity::Error => egui::Color32::from_rgb(235, 80, 70),
                Severity::Warning => egui::Color32::from_rgb(225, 185, 60),
            };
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

impl eframe::App for IdeApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.tick(&ctx);
        for c in self.ui_panels(ui) {
            self.apply(c);
        }
        if self.needs_render || self.typed.is_some() {
            ctx.request_repaint();
        }
        // The watcher and the compile thread wake the UI; this is only a safety net.
        ctx.request_repaint_after(Duration::from_secs(1));
    }
}

/// Opens the IDE window.
pub fn run(path: Option<PathBuf>) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1200.0, 720.0])
            .with_title("hypercast"),
        ..Default::default()
    };
    eframe::run_native(
        "hypercast",
        options,
        Box::new(move |cc| Ok(Box::new(IdeApp::new(path, Some(&cc.egui_ctx))))),
    )
}
