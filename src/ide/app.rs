//! The IDE's state and what it does, without widgets: [`IdeApp::tick`] takes in file events, compile
//! outcomes and typing and renders what changed; [`IdeApp::apply`] carries out the [`Command`]s that the
//! panels ([`super::ui`]) return. Tests drive both without a window.

use super::bounds::{Bounds, Framed};
use super::compile::{Compiler, LastGood, Waker};
use super::document::{Document, External, Resolution};
use super::examples;
use super::latency::Latency;
use super::pane::{Pane, Panes, Picture};
use super::probe::{self, Probe};
use super::renderer::{Done, Renderer};
use super::session::{ExportChoice, MeshChoice, PaneState, Prefs, Session};
use super::view::{Look, View};
use super::watch::{FileEvent, Seen, Watcher};
use crate::diag::LineIndex;
use crate::ir::Program;
use crate::render::Gpu;
use crate::scene::{self, Aabb, Camera, Material, Mode, Settings};
use crate::shot::ShotError;
use eframe::egui;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long typing must pause before the buffer is recompiled.
const TYPING_PAUSE: Duration = Duration::from_millis(300);
/// How long one submission of a pane's ray cast may take ([`Gpu::in_pieces`]). The panes' device is not
/// the window's, but bands still pay on lavapipe: typing during the 3,300-sphere model's renders took a
/// median 31–39 ms with them and 40–61 ms without (alternating runs of `.ci/keystroke`).
const PIECE: Duration = Duration::from_millis(40);
/// How long after the last drag or wheel step the panes are drawn at full resolution again.
const INTERACTION_PAUSE: Duration = Duration::from_millis(250);
/// How often a changed session is written while the IDE runs (it is also written on exit).
const SESSION_SAVE: Duration = Duration::from_secs(2);
/// How long the UI waits for a reload's compile, and then for the first frame of a hot swap, before it paints
/// without them.
const HOT_SWAP_WAIT: Duration = Duration::from_millis(250);
/// The most panes side by side.
pub const MAX_PANES: usize = 3;
/// The longest a pane's full-size frame may be expected to take for the IDE to draw it after the preview:
/// on a software adapter a window-sized frame of a slow model takes seconds, and nothing else is drawn
/// meanwhile.
const FULL_SIZE_WAIT: Duration = Duration::from_millis(400);
/// How long the panes stay at the preview's size after the last frame came back, before full size.
const UPGRADE_PAUSE: Duration = Duration::from_millis(300);
/// The largest side a pane is drawn at.
const MAX_SIDE: u32 = 4096;

/// Asks for one more frame soon. egui answers a request without a delay with two frames, to let
/// things settle; the IDE's requests only say that its state changed (a compile, a frame, a pane to
/// send), which the next frame shows. On a software adapter each frame costs both cores 40 to 100 ms
/// here, and a keystroke waits behind the frame in progress, so the second frame is not free.
fn next_frame(ctx: &egui::Context) {
    ctx.request_repaint_after(Duration::from_millis(1));
}

/// `size` scaled down, at its shape, to at most `side`² pixels.
fn scaled(size: [u32; 2], side: u32) -> [u32; 2] {
    let pixels = f64::from(size[0]) * f64::from(size[1]);
    let budget = f64::from(side) * f64::from(side);
    if pixels <= budget {
        return size;
    }
    let k = (budget / pixels).sqrt();
    size.map(|n| ((f64::from(n) * k).round() as u32).max(16))
}

/// What a panel asks the app to do.
#[must_use]
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Save,
    /// Save, asking for a file name with the system's dialog.
    SaveAsDialog,
    SaveAs(PathBuf),
    OpenDialog,
    Open(PathBuf),
    /// Open a bundled example (index into [`examples::EXAMPLES`]).
    OpenExample(usize),
    /// Go on with the open that waits because the buffer has unsaved edits, dropping them.
    Discard,
    /// Save the buffer, then go on with the waiting open.
    SaveThenOpen,
    CancelOpen,
    Reload,
    /// Export with the last choices to the default file beside the model (the shortcut).
    Export,
    ExportDialog(bool),
    SetExport(ExportChoice),
    /// Export with the current choices, asking for the file with the system's dialog.
    ExportPick,
    ExportTo(PathBuf),
    MeshExportDialog(bool),
    SetMeshChoice(MeshChoice),
    /// Export a mesh, asking for the file with the system's dialog.
    MeshExportPick,
    MeshExportTo(PathBuf),
    /// View ▸ Speed against accuracy: open or close its window.
    StudyWindow(bool),
    /// Measure speed against accuracy on the program shown, in the background.
    StartStudy,
    SetStudyAxis(super::study::Axis),
    Resolve(Resolution),
    Orbit(usize, f32, f32),
    Zoom(usize, f32),
    /// Pan a pane by a drag of (dx, dy) in a pane of the given side, all in points.
    Pan(usize, f32, f32, f32),
    Fit,
    ResetView,
    SetLook(Box<Look>),
    SetPaneMode(usize, Mode),
    SetLinked(usize, bool),
    SetPaneMaterial(usize, Option<Material>),
    /// A pane's own texture or view (`None`: its material's), drawn by shading the frame again.
    SetPaneTexture(usize, Option<crate::texture::Texture>),
    AddPane,
    RemovePane(usize),
    Focus(usize),
    SetParam(usize, f64),
    /// Pick the morph target with the system's dialog.
    MorphDialog,
    /// Blend the model into this one (`None`: stop morphing), compiled with it into one shader.
    SetMorphTarget(Option<PathBuf>),
    /// The timeline's position, from 0 to 1: the morph's time, or where an animated a[] entry is
    /// between its two values.
    SetTimeline(f64),
    /// What the timeline moves.
    SetAnimated(Animated),
    /// Show or hide the timeline (it shows while morphing whatever this says).
    ShowTimeline(bool),
    /// Play or pause the timeline.
    Play(bool),
    SetPreview(u32),
    SetOnSaveOnly(bool),
    ShowSettings(bool),
    /// Put the editor's cursor at this byte offset.
    Jump(u32),
    /// Open the find bar, with the replace field or without.
    OpenFind(bool),
    CloseFind,
    /// Select the next match of the find bar's text after the cursor (or the one before it).
    FindNext {
        backwards: bool,
    },
    /// Replace the selected match and select the next one.
    Replace,
    ReplaceAll,
    /// Open the go-to-line field.
    OpenGoTo,
    CloseGoTo,
    /// Put the cursor at the start of this line (from 1).
    GoToLine(u32),
    ShowHelp(Option<Help>),
    /// A click on pane `.0` at (`.1`, `.2`), fractions of its image from the top left: the model's values
    /// at the surface point there, for the editor's hover on a variable.
    Probe(usize, f32, f32),
}

/// The help windows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Help {
    Shortcuts,
    Library,
}

/// The find bar above the editor.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Find {
    pub query: String,
    pub with: String,
    /// Whether the replace field shows.
    pub replace: bool,
    /// The bar was just opened: its field takes the keyboard.
    pub focus: bool,
}

/// Where the editor's text was laid out on the last frame: for the hover help, the completion list, and
/// tests that point at a word.
#[derive(Clone, Debug)]
pub struct EditorLayout {
    /// The editor's area in the window, in points.
    pub rect: egui::Rect,
    galley: Arc<egui::Galley>,
    origin: egui::Pos2,
    /// The selection, as byte offsets into the buffer.
    pub cursor: Option<(usize, usize)>,
}

impl EditorLayout {
    pub fn new(
        rect: egui::Rect,
        galley: Arc<egui::Galley>,
        origin: egui::Pos2,
        cursor: Option<(usize, usize)>,
    ) -> EditorLayout {
        EditorLayout {
            rect,
            galley,
            origin,
            cursor,
        }
    }

    /// The rectangle of the character at this character index, in the window.
    pub fn char_rect(&self, index: usize) -> egui::Rect {
        self.galley
            .pos_from_cursor(egui::text::CCursor::new(index))
            .translate(self.origin.to_vec2())
    }

    /// The character index nearest to a point in the window.
    pub fn index_at(&self, pos: egui::Pos2) -> usize {
        self.galley.cursor_from_pos(pos - self.origin).index.0
    }
}

/// The workspace part of the IDE's state: the document and the file behind it.
pub struct Workspace {
    pub doc: Document,
    /// The name shown in titles and messages.
    pub name: String,
    /// Live reload of the file; `None` for an example or where the file can't be watched.
    pub(super) watcher: Option<Watcher>,
    /// An open that waits for an answer about unsaved edits.
    pub pending: Option<Pending>,
    /// The path typed into the File menu's open field.
    pub open_path: String,
}

impl std::fmt::Debug for Workspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Workspace")
            .field("name", &self.name)
            .field("path", &self.doc.path)
            .finish_non_exhaustive()
    }
}

/// An open that waits for the user to say what happens to unsaved edits.
#[derive(Clone, Debug, PartialEq)]
pub enum Pending {
    File(PathBuf),
    Example(usize),
}

/// The IDE's runtime state.
/// The model the panes morph into ([`crate::ir::morph`]), compiled when it is picked.
#[derive(Clone, Debug)]
pub struct MorphTarget {
    pub path: PathBuf,
    pub program: Arc<Program>,
}

/// What the timeline moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Animated {
    /// The morph's time.
    Time,
    /// Entry `index` (0-based) of a[], from one value to another.
    Param { index: usize, from: f64, to: f64 },
}

/// The timeline: its position from 0 to 1, and whether it plays (it loops over
/// [`Timeline::PERIOD`]).
#[derive(Clone, Debug)]
pub struct Timeline {
    pub t: f64,
    pub playing: bool,
    pub animated: Animated,
    /// The morph's time while the timeline moves an a[] entry instead.
    pub morph_t: f64,
    pub open: bool,
    /// When a playing timeline last moved.
    last: Option<Instant>,
}

impl Default for Timeline {
    fn default() -> Self {
        Timeline {
            t: 0.0,
            playing: false,
            animated: Animated::Time,
            morph_t: 0.0,
            open: false,
            last: None,
        }
    }
}

impl Timeline {
    pub const PERIOD: Duration = Duration::from_secs(4);

    /// The morph's time now.
    pub fn morph_time(&self) -> f64 {
        match self.animated {
            Animated::Time => self.t,
            Animated::Param { .. } => self.morph_t,
        }
    }

    /// The model's a[] values with the animated entry at the timeline's position.
    pub fn params(&self, params: &[f64]) -> Vec<f64> {
        let mut p = params.to_vec();
        if let Animated::Param { index, from, to } = self.animated {
            if let Some(v) = p.get_mut(index) {
                *v = from + (to - from) * self.t;
            }
        }
        p
    }

    /// Whether there is something to move: a morph's time, or an a[] entry.
    fn moves(&self, morphing: bool) -> bool {
        morphing || matches!(self.animated, Animated::Param { .. })
    }
}

pub struct IdeApp {
    /// The model being edited, its file and what waits to be opened.
    pub work: Workspace,
    compiler: Compiler,
    wake: Option<Waker>,
    pub shown: LastGood,
    pub(super) gpu: Option<Arc<Gpu>>,
    pub gpu_error: Option<String>,
    pub panes: Panes,
    /// What is kept across runs, as it is saved.
    pub prefs: Prefs,
    /// When the buffer last changed by typing, if not yet compiled.
    pub(super) typed: Option<Instant>,
    /// The hot swaps' latency.
    pub latency: Latency,
    /// The generation of the newest compile of a reload from disk: its hot swap is the only one the UI
    /// waits for.
    reloaded: Option<u64>,
    /// Until when the user counts as interacting (dragging, zooming): panes render at reduced size.
    interacting_until: Option<Instant>,
    pub status: String,
    pub show_diff: bool,
    /// The model's a[] values, kept across reloads.
    pub params: Vec<f64>,
    /// The model that the panes morph into, and the timeline that moves between them.
    pub morph: Option<MorphTarget>,
    pub timeline: Timeline,
    bounds: Bounds,
    /// The bounds that frame a model without `-- @bbox` (or override), set when it is opened and on F,
    /// never after an edit.
    pub framed: Option<Framed>,
    /// Opening a model or F asked for its bounds, and they are not in yet.
    frame_pending: bool,
    /// A selection (byte offsets) the editor should make on its next frame.
    pub(super) jump: Option<(u32, u32)>,
    pub find: Option<Find>,
    /// The go-to-line field, while it is open.
    pub goto: Option<String>,
    pub help: Option<Help>,
    /// What the library window's search field holds.
    pub library_filter: String,
    /// The editor's layout on the last frame.
    pub editor: Option<EditorLayout>,
    /// The model's values at the point last clicked in a pane.
    pub probe: Option<Probe>,
    pub show_export: bool,
    pub show_mesh_export: bool,
    /// The mesh export running, if any.
    pub mesh_job: Option<super::mesh_export::MeshJob>,
    pub show_study: bool,
    /// The speed-against-accuracy run going, if any, and the last one's results.
    pub study_job: Option<super::study::StudyJob>,
    pub study: Option<super::study::Study>,
    pub study_axis: super::study::Axis,
    /// The last exported mesh, drawn over the panes while [`MeshChoice::wireframe`] is on.
    pub wireframe: Option<Arc<crate::mesh::Mesh>>,
    /// Whether the window draws the panes' frames with its own wgpu pipeline (`ui::frame_paint`, set up
    /// by the window), rather than as egui images.
    pub frames_by_wgpu: bool,
    /// Where the session is saved; `None` keeps nothing (tests).
    session_path: Option<PathBuf>,
    session_saved: Option<Session>,
    session_checked: Instant,
    /// When the last frame came back from the render thread.
    last_frame_at: Option<Instant>,
}

impl std::fmt::Debug for IdeApp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IdeApp")
            .field("name", &self.work.name)
            .finish_non_exhaustive()
    }
}

impl IdeApp {
    /// The IDE on a file, or on the bundled example when `path` is `None`, with default settings and no
    /// saved session. With a `ctx`, the watcher and the compile thread wake the UI when they have news;
    /// without, the UI polls.
    pub fn new(path: Option<PathBuf>, ctx: Option<&egui::Context>) -> IdeApp {
        IdeApp::with_session(path, ctx, None)
    }

    /// The IDE with the session saved at `session_path` (read now, written while it runs and on exit).
    /// Without a `path`, it reopens the session's last file if it is still there.
    pub fn with_session(
        path: Option<PathBuf>,
        ctx: Option<&egui::Context>,
        session_path: Option<PathBuf>,
    ) -> IdeApp {
        IdeApp::start(path, ctx, session_path, Gpu::new())
    }

    /// The IDE in eframe's window. The panes render on a wgpu device of their own, opened on a thread
    /// of lower priority ([`super::renderer::in_background`]), so that the driver's threads for it yield
    /// to the window's paint, and with a queue of its own, so that the paint never waits behind a ray
    /// cast. Their frames come back to the CPU anyway (for the probe, the export and egui's textures).
    /// On lavapipe a queue shared with the window held a keystroke's frame for up to half a second
    /// while a new shader's first band ran.
    pub fn for_window(
        path: Option<PathBuf>,
        cc: &eframe::CreationContext<'_>,
        session_path: Option<PathBuf>,
    ) -> IdeApp {
        super::theme::apply(&cc.egui_ctx);
        let gpu = std::thread::spawn(|| {
            super::renderer::in_background();
            Gpu::new()
        })
        .join()
        .unwrap_or_else(|_| {
            Err(crate::render::RenderError::Gpu(
                "opening the GPU failed".into(),
            ))
        });
        IdeApp::start(path, Some(&cc.egui_ctx), session_path, gpu)
    }

    fn start(
        path: Option<PathBuf>,
        ctx: Option<&egui::Context>,
        session_path: Option<PathBuf>,
        gpu: Result<Gpu, crate::render::RenderError>,
    ) -> IdeApp {
        let wake: Option<Waker> = ctx.map(|c| {
            let c = c.clone();
            Arc::new(move || next_frame(&c)) as Waker
        });
        let (session, session_message) = match &session_path {
            Some(p) => Session::load(p),
            None => (Session::default(), None),
        };
        let (gpu, gpu_error) = match gpu {
            Ok(g) => (Some(Arc::new(g.in_pieces(PIECE))), None),
            Err(e) => (None, Some(e.to_string())),
        };
        let compiler =
            Compiler::spawn(gpu.clone(), wake.clone()).expect("the compile thread starts");
        let renderer = gpu
            .clone()
            .map(|g| Renderer::spawn(g, wake.clone()).expect("the render thread starts"));
        let bounds = Bounds::spawn(wake.clone()).expect("the bounds thread starts");
        let (example_name, example_text) = examples::default_example();
        let mut app = IdeApp {
            work: Workspace {
                doc: Document::scratch(example_text),
                name: format!("{example_name} (example)"),
                watcher: None,
                pending: None,
                open_path: String::new(),
            },
            compiler,
            wake,
            shown: LastGood::default(),
            gpu,
            gpu_error,
            panes: Panes::new(&session.panes, renderer),
            prefs: session.prefs.clone(),
            typed: None,
            latency: Latency::default(),
            reloaded: None,
            interacting_until: None,
            status: session_message.unwrap_or_default(),
            show_diff: false,
            params: Vec::new(),
            morph: None,
            timeline: Timeline::default(),
            bounds,
            framed: None,
            frame_pending: true,
            jump: None,
            find: None,
            goto: None,
            help: None,
            library_filter: String::new(),
            editor: None,
            probe: None,
            show_export: false,
            show_mesh_export: false,
            mesh_job: None,
            show_study: false,
            study_job: None,
            study: None,
            study_axis: Default::default(),
            wireframe: None,
            frames_by_wgpu: false,
            session_path,
            session_saved: Some(session.clone()),
            session_checked: Instant::now(),
            last_frame_at: None,
        };
        let reopen = path.is_none();
        match path.or_else(|| session.last_file.clone().filter(|p| p.is_file())) {
            Some(p) => {
                let keep_view = reopen || session.last_file.as_deref() == Some(p.as_path());
                app.load_file(&p, keep_view);
            }
            None => app.load_text(app.work.doc.clone(), app.work.name.clone(), false),
        }
        app
    }

    /// Nothing waits to be compiled or drawn.
    pub fn idle(&self) -> bool {
        self.panes.settled() && self.typed.is_none()
    }

    /// Whether the adapter is a software rasteriser (llvmpipe, lavapipe).
    pub fn software(&self) -> bool {
        self.gpu
            .as_ref()
            .is_some_and(|g| g.info.device_type == wgpu::DeviceType::Cpu)
    }

    /// The side of the preview's pixel count: the session's, else one for the adapter (a software
    /// rasteriser shares the CPU with the UI: small previews keep it responsive).
    pub fn preview(&self) -> u32 {
        self.prefs
            .preview
            .unwrap_or(if self.software() { 256 } else { 512 })
    }

    /// Opens a file in place of the current document (the caller has dealt with unsaved edits).
    fn load_file(&mut self, path: &Path, keep_view: bool) {
        let (doc, message) = match Document::open(path) {
            Ok(d) => (d, None),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                // A new model: the first save creates the file.
                let mut d = Document::scratch("");
                d.path = Some(path.to_path_buf());
                (d, Some(format!("`{}` is a new file", path.display())))
            }
            Err(e) => {
                self.status = format!("can't open `{}`: {e}", path.display());
                return;
            }
        };
        self.load_text(doc, path.display().to_string(), keep_view);
        if let Some(m) = message {
            self.status = m;
        }
        self.remember(path);
    }

    fn load_text(&mut self, doc: Document, name: String, keep_view: bool) {
        self.work.watcher = doc.path.as_ref().and_then(|p| {
            match Watcher::with_waker(p, Some(doc.text().to_string()), self.wake.clone()) {
                Ok(w) => Some(w),
                Err(e) => {
                    self.status = format!("live reload is off: can't watch `{}`: {e}", p.display());
                    None
                }
            }
        });
        self.work.doc = doc;
        self.work.name = name;
        self.shown = LastGood::default();
        self.params.clear();
        self.typed = None;
        self.panes.queue.clear();
        for p in self.panes.iter_mut() {
            p.frame = None;
            p.picture = None;
            p.unavailable = None;
        }
        if !keep_view {
            self.prefs.view = self.model_view();
            for p in self.panes.iter_mut() {
                p.state.view = self.prefs.view;
            }
            self.prefs.look.tracing.bbox = None;
            self.framed = None;
            self.frame_pending = true;
        }
        self.submit(Instant::now());
    }

    fn remember(&mut self, path: &Path) {
        super::session::remember(&mut self.prefs.recent, path);
    }

    /// Queues the buffer for compiling; returns the job's generation.
    fn submit(&mut self, since: Instant) -> u64 {
        // The settings the first pane will draw the next edit of this shape with, on a lifted pipeline.
        let warm = self
            .panes
            .first()
            .filter(|p| p.state.mode == Mode::General)
            .map(|_| {
                let [w, h] = scaled(self.full_size(0), self.reduced_side());
                self.pane_settings(0, w, h)
            });
        let target = self.morph.as_ref().map(|m| m.program.clone());
        self.compiler
            .submit(self.work.doc.text(), None, since, warm, target)
    }

    /// The shown program's entry of `a` that holds the morph's time, when it is a morph.
    pub fn morph_slot(&self) -> Option<usize> {
        self.shown.good.as_ref().and_then(|g| g.morph_slot)
    }

    /// Reads and compiles a morph target; its errors are the status line's, and the target stays as
    /// it was.
    fn set_morph_target(&mut self, path: Option<PathBuf>) {
        let Some(path) = path else {
            self.morph = None;
            self.timeline.playing = false;
            self.submit(Instant::now());
            return;
        };
        let name = path.display().to_string();
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => {
                self.status = format!("morph: can't read `{name}`: {e}");
                return;
            }
        };
        let compiled = crate::hyperfun::compile(&text, &Default::default());
        match compiled.program {
            Some(p) if !compiled.has_errors() => {
                self.status = format!("morphing into `{name}`");
                self.morph = Some(MorphTarget {
                    path,
                    program: Arc::new(p),
                });
                self.submit(Instant::now());
            }
            _ => {
                let first = crate::diag::render_short(&name, &text, &compiled.diagnostics);
                self.status = format!(
                    "morph: `{name}` has errors: {}",
                    first.lines().next().unwrap_or("")
                );
            }
        }
    }

    /// Moves a playing timeline on by the time since the last frame, and redraws at its new time.
    fn play(&mut self, ctx: &egui::Context) {
        if !self.timeline.playing || !self.timeline.moves(self.morph_slot().is_some()) {
            self.timeline.last = None;
            return;
        }
        let now = Instant::now();
        if let Some(last) = self.timeline.last {
            let dt = (now - last).as_secs_f64() / Timeline::PERIOD.as_secs_f64();
            self.timeline.t = (self.timeline.t + dt) % 1.0;
            // Reduced while it moves, as while dragging: the animation keeps up on a software adapter.
            self.interacting_until = Some(now + INTERACTION_PAUSE);
            self.redraw_all();
        }
        self.timeline.last = Some(now);
        next_frame(ctx);
    }

    /// The box of the current model (the settings' override, its `-- @bbox`, the bounds it was framed
    /// by, else [-10,10]³) and the distance that frames it.
    pub fn frame(&self) -> (Aabb, f64) {
        let d = scene::directives(self.work.doc.text()).unwrap_or_default();
        let framed = self
            .framed
            .filter(|_| self.prefs.look.tracing.bbox.is_none() && d.bbox.is_none());
        let bbox = self
            .prefs
            .look
            .tracing
            .bbox
            .or(d.bbox)
            .or(framed.map(|f| f.bbox))
            .unwrap_or_default();
        let dist = match (d.orbit, framed) {
            (Some((_, _, dist)), _) if self.prefs.look.tracing.bbox.is_none() => dist,
            (_, Some(f)) => f.distance,
            _ => {
                let base = Camera::framing(&bbox);
                (base.eye - base.target).length()
            }
        };
        (bbox, dist)
    }

    /// Frames the model by the bounds of the program shown, once they are known, where opening it or F
    /// asked for that (a model with `-- @bbox` or an overriding box needs none).
    fn frame_by_bounds(&mut self) {
        if !self.frame_pending {
            return;
        }
        let explicit = self.prefs.look.tracing.bbox.is_some()
            || scene::directives(self.work.doc.text()).is_ok_and(|d| d.bbox.is_some());
        let Some(program) = self.shown.good.as_ref().and_then(|g| g.program.clone()) else {
            return;
        };
        if explicit {
            self.frame_pending = false;
            return;
        }
        if let Some(b) = self.bounds.get(&program, &self.params) {
            self.frame_pending = false;
            if b != self.framed {
                self.framed = b;
                self.redraw_all();
            }
        }
    }

    /// The view the model asks for with its `-- @camera` directive.
    fn model_view(&self) -> View {
        View::of_model(
            scene::directives(self.work.doc.text())
                .ok()
                .and_then(|d| d.orbit),
        )
    }

    /// The camera a pane uses: the shared one, or its own while unlinked.
    pub fn pane_view(&self, pane: usize) -> View {
        match self.panes.get(pane) {
            Some(p) if !p.state.linked => p.state.view,
            _ => self.prefs.view,
        }
    }

    /// The render settings of a pane at `width`×`height`.
    pub fn pane_settings(&self, pane: usize, width: u32, height: u32) -> Settings {
        let (bbox, dist) = self.frame();
        // The framing distance fits the view's height; a pane taller than wide is seen from further
        // back, so that the model fits its width as well (two or three panes side by side are tall).
        let tall = (f64::from(height) / f64::from(width.max(1))).max(1.0);
        let camera = self.pane_view(pane).camera(&bbox, dist * tall);
        let material = self.panes.get(pane).and_then(|p| p.state.material.as_ref());
        let mut s = self
            .prefs
            .look
            .settings(width, height, bbox, camera, material, &self.params);
        s.material.texture = self.pane_texture(pane);
        s.params = self.timeline.params(&self.params);
        if let Some(slot) = self.morph_slot() {
            s.params = crate::ir::morph::params_at(&s.params, slot, self.timeline.morph_time());
        }
        s
    }

    /// The texture a pane draws with: its own, else its material's (its own material, else the look's).
    pub fn pane_texture(&self, pane: usize) -> crate::texture::Texture {
        let state = self.panes.get(pane).map(|p| &p.state);
        state.and_then(|p| p.texture).unwrap_or_else(|| {
            state
                .and_then(|p| p.material.as_ref())
                .unwrap_or(&self.prefs.look.shading.material)
                .texture
        })
    }

    fn interacting(&self) -> bool {
        self.interacting_until.is_some_and(|t| Instant::now() < t)
    }

    /// The size a pane is drawn at now, width and height in pixels. A pane is drawn at the size it is
    /// shown, scaled down to the preview's pixel count (`preview`², at the pane's shape); on a software
    /// adapter to a quarter of that while the user drags, and while an edit is shown on the lifted
    /// pipeline of its shape (whose frames are slower) until its own is ready. Once a preview is on
    /// screen and nothing else waits, the pane is drawn again at full size ([`FULL_SIZE_WAIT`]).
    pub fn render_size(&self, pane: usize) -> [u32; 2] {
        let full = self.full_size(pane);
        let provisional = self.shown.good.as_ref().is_some_and(|g| g.provisional);
        if self.interacting() || provisional {
            scaled(full, self.reduced_side())
        } else if self.panes.get(pane).is_some_and(|p| p.full) {
            full
        } else {
            scaled(full, self.preview())
        }
    }

    /// Whether a pane shows a frame of the size asked for now, or of its full size (a frame of the full
    /// size stays, lit again, when only the look changed).
    pub fn pane_fits(&self, pane: usize) -> bool {
        self.panes
            .get(pane)
            .and_then(|p| p.frame.as_ref())
            .is_some_and(|f| {
                let d = [f.width, f.height];
                d == self.render_size(pane) || d == self.full_size(pane)
            })
    }

    /// The pane's size on screen in pixels; before it was laid out (no window), a preview square.
    fn full_size(&self, pane: usize) -> [u32; 2] {
        self.panes
            .get(pane)
            .and_then(|p| p.shown)
            .unwrap_or([self.preview(); 2])
            .map(|n| n.clamp(16, MAX_SIDE))
    }

    /// The side of the reduced size's pixel count: half on a software adapter, where pixels cost CPU time.
    fn reduced_side(&self) -> u32 {
        if self.software() {
            (self.preview() / 2).max(64)
        } else {
            self.preview()
        }
    }

    /// Asks for a pane at full size where its preview is on screen, nothing is waiting or being typed,
    /// and the full frame should take at most [`FULL_SIZE_WAIT`] (judged by the preview's time per
    /// pixel): the render thread draws one frame at a time, and a long one would hold up the next edit.
    fn upgrade_idle_panes(&mut self, ctx: &egui::Context) {
        if !self.idle() || self.interacting() {
            return;
        }
        // Not while the last frame is being painted: on a software adapter the full-size render would
        // take the CPU from the paint of the hot swap's first frame.
        if let Some(wait) = self
            .last_frame_at
            .map(|t| UPGRADE_PAUSE.saturating_sub(t.elapsed()))
            .filter(|w| !w.is_zero())
        {
            ctx.request_repaint_after(wait);
            return;
        }
        for i in 0..self.panes.len() {
            let full = self.full_size(i);
            let p = &self.panes[i];
            let Some(f) = p
                .frame
                .as_ref()
                .filter(|_| !p.full && p.unavailable.is_none())
            else {
                continue;
            };
            let now = [f.width, f.height];
            if now == full || now != self.render_size(i) {
                continue;
            }
            let ratio = f64::from(full[0] * full[1]) / f64::from(now[0] * now[1]);
            if p.last_ms * ratio <= FULL_SIZE_WAIT.as_secs_f64() * 1e3 {
                self.redraw(i);
                self.panes[i].full = true;
            }
        }
    }

    fn redraw_all(&mut self) {
        for i in 0..self.panes.len() {
            self.redraw(i);
        }
    }

    /// Queues a pane to be drawn again, as a preview first.
    fn redraw(&mut self, pane: usize) {
        if let Some(p) = self.panes.get_mut(pane) {
            p.full = false;
        }
        if !self.panes.queue.contains(&pane) {
            self.panes.queue.push_back(pane);
        }
    }

    /// Redraws the panes that follow the shared camera (or the one pane that moved on its own).
    fn view_changed(&mut self, pane: usize) {
        self.interacting_until = Some(Instant::now() + INTERACTION_PAUSE);
        if self.panes.get(pane).is_some_and(|p| !p.state.linked) {
            self.redraw(pane);
        } else {
            for i in 0..self.panes.len() {
                if self.panes[i].state.linked {
                    self.redraw(i);
                }
            }
        }
    }

    /// Takes in file events, compile outcomes and typing, and draws one waiting pane. Called once per
    /// frame; also the whole app logic for tests.
    pub fn tick(&mut self, ctx: &egui::Context) {
        // The frame that showed the first new pane has been painted by the time the next tick runs, so
        // the latency counts the UI's paint too.
        if let Some((ms, stages)) = self.latency.report(Instant::now()) {
            eprintln!(
                "hypercast: hot swap of {} took {ms:.1} ms from the change to the first new frame on \
                 screen ({stages})",
                self.work.name
            );
        }
        let mut events = Vec::new();
        if let Some(w) = &self.work.watcher {
            while let Ok(e) = w.events.try_recv() {
                events.push(e);
            }
        }
        // The generation of a reload from disk, whose compile this tick waits for.
        let mut reload = None;
        for Seen { event, at } in events {
            match event {
                FileEvent::Changed(text) => match self.work.doc.external(&text) {
                    External::Reloaded => {
                        self.status = "reloaded from disk".into();
                        let g = self.submit(at);
                        reload = Some(g);
                        self.reloaded = Some(g);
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
        if let Some(t) = self.typed.filter(|_| !self.prefs.on_save_only) {
            if t.elapsed() >= TYPING_PAUSE {
                self.typed = None;
                self.submit(t);
            }
        }
        // After a reload from disk nothing here is interactive (another editor saved): the UI waits
        // (bounded) for the compile rather than paint the new text alone first, which on a software
        // adapter takes the CPU from the compile and the first render for a whole frame.
        let outcomes = match reload {
            Some(g) => take_until(&self.compiler.outcomes, HOT_SWAP_WAIT, |o| {
                o.generation >= g
            }),
            None => self.compiler.outcomes.try_iter().collect(),
        };
        for o in outcomes {
            let since = o.since;
            let (submitted, compile_ms) = (o.submitted, o.compile_ms);
            // Its first frame is waited for only after another editor saved: in this one the user may
            // be typing, and a keystroke must not wait behind a render.
            let wait = self.reloaded == Some(o.generation);
            // The same change again on its own pipeline, after it was drawn on the lifted one: the panes
            // are drawn again, but the hot swap was the first, provisional frame.
            let follow_up = !o.provisional
                && self
                    .shown
                    .good
                    .as_ref()
                    .is_some_and(|g| g.provisional && g.generation == o.generation);
            if self.shown.accept(o) {
                if !follow_up {
                    self.latency.start(since, submitted, compile_ms, wait);
                }
                // A morph's last entry is its time, which the timeline holds.
                let a_dim = self.morph_slot().unwrap_or_else(|| {
                    self.shown
                        .good
                        .as_ref()
                        .and_then(|g| g.program.as_ref())
                        .map_or(0, |p| p.root().a_dim as usize)
                });
                self.params.resize(a_dim, 0.0);
                self.redraw_all();
            }
            next_frame(ctx);
        }
        self.frame_by_bounds();
        self.play(ctx);
        if self.poll_mesh_job() | self.poll_study_job() {
            // The progress bar moves; a tenth of a second is smooth enough and costs the software
            // adapter few frames.
            ctx.request_repaint_after(Duration::from_millis(100));
        }
        match self.interacting_until {
            // Back to the preview's resolution once the user lets go: `resized` draws the reduced
            // frames again.
            Some(t) if Instant::now() >= t => self.interacting_until = None,
            Some(t) => ctx.request_repaint_after(t - Instant::now()),
            None => {}
        }
        self.resized();
        self.upgrade_idle_panes(ctx);
        self.send_requests();
        self.take_frames(ctx);
        if let Some(later) = self.keep_session(false) {
            ctx.request_repaint_after(later);
        }
    }

    /// Draws again a pane whose frame no longer fits where it is shown: one of another shape, or of
    /// neither the size asked for now nor the full size (the window or the layout changed, or a frame
    /// reduced while the user dragged, which may come back after the user let go). Not while the user
    /// drags: then only the panes that move are drawn, reduced.
    fn resized(&mut self) {
        if self.interacting() {
            return;
        }
        for i in 0..self.panes.len() {
            let (size, full) = (self.render_size(i), self.full_size(i));
            let p = &self.panes[i];
            if p.asked != p.drawn || self.panes.queue.contains(&i) {
                continue;
            }
            let Some(d) = p.frame.as_ref().map(|f| [f.width, f.height]) else {
                continue;
            };
            let shape = |s: [u32; 2]| f64::from(s[0]) / f64::from(s[1]);
            if (shape(d) - shape(size)).abs() > 0.02 * shape(size) || (d != size && d != full) {
                self.redraw(i);
            }
        }
    }

    /// Sends the next waiting pane to the render thread. One render is in flight at a time, and the next
    /// goes out on the tick after a frame was shown: on a software adapter the render thread and the
    /// UI's paint share the CPU, and the first new pane should not wait for the others.
    fn send_requests(&mut self) {
        if self.panes.iter().any(|p| p.asked > p.drawn) {
            return;
        }
        let Some(good) = &self.shown.good else {
            return;
        };
        let (Some(Ok(pipeline)), Some(program)) = (&good.pipeline, &good.program) else {
            return;
        };
        let (pipeline, program) = (pipeline.clone(), program.clone());
        while let Some(i) = self.panes.queue.pop_front() {
            if i >= self.panes.len() {
                continue;
            }
            let [w, h] = self.render_size(i);
            let pane = &self.panes[i];
            let mode = pane.state.mode;
            // Only the look changed (lights, material, background): shade the frame on screen again,
            // at its own size where that still fits the pane, which costs a few ms where tracing a
            // slow model takes seconds on a software adapter. Anything else is traced at the size
            // asked for now (a new program's first frame is a preview).
            let full = self.full_size(i);
            let lit_again = pane
                .frame
                .as_ref()
                .filter(|f| {
                    pane.traced_by
                        .as_ref()
                        .is_some_and(|(p, m)| Arc::ptr_eq(p, &pipeline) && *m == mode)
                        && pane.unavailable.is_none()
                        && ([f.width, f.height] == full || [f.width, f.height] == [w, h])
                })
                .map(|f| (f, self.pane_settings(i, f.width, f.height)))
                .filter(|(f, same)| f.can_reshade(same));
            let (s, reshade) = match lit_again {
                Some((f, same)) => (same, Some(f.clone())),
                None => (self.pane_settings(i, w, h), None),
            };
            let Some(renderer) = &mut self.panes.renderer else {
                return;
            };
            let id = renderer.request(i, mode, s, program.clone(), pipeline.clone(), reshade);
            self.panes[i].asked = id;
            self.latency.asked(id);
            break;
        }
    }

    /// Shows the frames the render thread finished.
    fn take_frames(&mut self, ctx: &egui::Context) {
        let Some(renderer) = &self.panes.renderer else {
            return;
        };
        // The first frame of a hot swap is waited for, up to a bound: painting the old frame meanwhile
        // would only compete with the render for the CPU (on a software adapter) and delay the new one.
        let done: Vec<Done> = match self.latency.wait_for() {
            Some(first) => take_until(&renderer.done, HOT_SWAP_WAIT, |d| d.id >= first),
            None => renderer.done.try_iter().collect(),
        };
        let stale_up_to = self.panes.stale_up_to;
        for d in done {
            let Some(pane) = self.panes.get_mut(d.pane) else {
                continue;
            };
            // A frame older than the one on screen (the pane was asked again meanwhile) is dropped.
            if d.id <= pane.drawn || d.id > pane.asked || d.id <= stale_up_to {
                continue;
            }
            pane.drawn = d.id;
            self.last_frame_at = Some(Instant::now());
            // The next waiting pane goes out on the next tick, after this frame is painted; that tick
            // also reports a hot swap's latency once its first frame is on screen.
            self.latency.drawn(d.id, d.ms, d.pane);
            next_frame(ctx);
            match d.result {
                Ok(shot) => {
                    pane.unavailable = None;
                    // A frame shaded again keeps its trace's statistics.
                    if shot.frame.reshaded_ms.is_none() {
                        pane.cpu_roots_ms = shot.cpu_roots_ms;
                    }
                    pane.traced_by = Some((d.pipeline, shot.mode));
                    // The frame's own time, without a first use's shader compile: what drawing it
                    // again at another size costs per pixel.
                    if shot.frame.reshaded_ms.is_none() {
                        pane.last_ms =
                            shot.frame.median_frame_ms() + shot.cpu_roots_ms.unwrap_or(0.0);
                    }
                    let f = shot.frame;
                    if self.frames_by_wgpu {
                        pane.picture = Some(Picture::Bytes {
                            id: d.id,
                            size: [f.width, f.height],
                            rgba: Arc::from(&f.rgba[..]),
                        });
                    } else {
                        let image = egui::ColorImage::from_rgba_unmultiplied(
                            [f.width as usize, f.height as usize],
                            &f.rgba,
                        );
                        match &mut pane.picture {
                            Some(Picture::Texture(t)) => t.set(image, egui::TextureOptions::LINEAR),
                            _ => {
                                pane.picture = Some(Picture::Texture(ctx.load_texture(
                                    format!("pane-{}", d.pane),
                                    image,
                                    egui::TextureOptions::LINEAR,
                                )))
                            }
                        }
                    }
                    pane.frame = Some(f);
                }
                Err(ShotError::Unavailable { span, reason, .. }) => {
                    let text = self.work.doc.text();
                    let lc = LineIndex::new(text).line_col(text, span.start);
                    pane.unavailable = Some(format!("{reason} (at {lc})"));
                }
                Err(e) => self.status = format!("pane {}: render failed: {e}", d.pane + 1),
            }
        }
    }

    /// Replaces the buffer as if the user typed it.
    pub fn type_text(&mut self, text: &str) {
        if text != self.work.doc.text() {
            self.work.doc.edit(text);
            self.typed = Some(Instant::now());
        }
    }

    /// The session as it stands.
    pub fn session(&self) -> Session {
        Session {
            // Absolute, so that the next run finds it from any folder.
            last_file: self
                .work
                .doc
                .path
                .as_ref()
                .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())),
            panes: self.panes.iter().map(|p| p.state.clone()).collect(),
            prefs: self.prefs.clone(),
        }
    }

    /// Writes the session if it changed (at most every [`SESSION_SAVE`] unless `now`). Returns when to
    /// look again, if a change waits.
    pub fn keep_session(&mut self, now: bool) -> Option<Duration> {
        let path = self.session_path.as_ref()?;
        let due = SESSION_SAVE.saturating_sub(self.session_checked.elapsed());
        if !now && !due.is_zero() {
            return (self.session_saved.as_ref() != Some(&self.session())).then_some(due);
        }
        self.session_checked = Instant::now();
        let s = self.session();
        if self.session_saved.as_ref() != Some(&s) {
            if let Err(e) = s.save(path) {
                self.status = format!("can't save the session to `{}`: {e}", path.display());
            }
            self.session_saved = Some(s);
        }
        None
    }

    fn open(&mut self, target: Pending) {
        if self.work.doc.dirty() {
            self.work.pending = Some(target);
            return;
        }
        self.work.pending = None;
        match target {
            Pending::File(p) => self.load_file(&p, false),
            Pending::Example(i) => {
                if let Some((name, text)) = examples::EXAMPLES.get(i) {
                    self.load_text(Document::scratch(text), format!("{name} (example)"), false);
                }
            }
        }
    }

    fn save(&mut self) -> bool {
        if self.work.doc.path.is_none() {
            self.apply(Command::SaveAsDialog);
            return false;
        }
        if let Some(w) = &self.work.watcher {
            w.expect(self.work.doc.text());
        }
        let ok = match self.work.doc.save() {
            Ok(()) => {
                self.status = format!("saved {}", self.work.name);
                true
            }
            Err(e) => {
                self.status = format!("can't save `{}`: {e}", self.work.name);
                false
            }
        };
        if self.typed.take().is_some() {
            self.submit(Instant::now());
        }
        ok
    }

    /// How long until the typing pause ends and the buffer compiles, while it is pending. The window
    /// wakes for it then, not in every frame before: a frame of the UI costs the software adapter tens of
    /// milliseconds, and frames painted for nothing delayed the keystrokes' own.
    pub(super) fn until_compile(&self) -> Option<Duration> {
        let t = self.typed.filter(|_| !self.prefs.on_save_only)?;
        Some(TYPING_PAUSE.saturating_sub(t.elapsed()))
    }

    pub fn apply(&mut self, c: Command) {
        match c {
            Command::Save => {
                self.save();
            }
            Command::SaveAsDialog => {
                let d = file_dialog("HyperFun", "hf", self.work.doc.path.as_deref(), true);
                if let Some(p) = d.save_file() {
                    self.apply(Command::SaveAs(p));
                }
            }
            Command::SaveAs(p) => match self.work.doc.save_as(&p) {
                Ok(()) => {
                    self.work.name = p.display().to_string();
                    self.work.watcher = Watcher::with_waker(
                        &p,
                        Some(self.work.doc.text().to_string()),
                        self.wake.clone(),
                    )
                    .ok();
                    self.remember(&p);
                    self.status = format!("saved {}", self.work.name);
                }
                Err(e) => self.status = format!("can't save `{}`: {e}", p.display()),
            },
            Command::OpenDialog => {
                let d = file_dialog("HyperFun", "hf", self.work.doc.path.as_deref(), false);
                match d.pick_file() {
                    Some(p) => self.apply(Command::Open(p)),
                    None => {
                        self.status =
                            "no file chosen (without a desktop portal, type a path in File > Open)"
                                .into()
                    }
                }
            }
            Command::Open(p) => self.open(Pending::File(p)),
            Command::OpenExample(i) => self.open(Pending::Example(i)),
            Command::Discard => {
                if let Some(p) = self.work.pending.take() {
                    let text = self.work.doc.text().to_string();
                    self.work.doc.saved(&text);
                    self.open(p);
                }
            }
            Command::SaveThenOpen => {
                if let Some(p) = self.work.pending.take() {
                    if self.work.doc.path.is_some() && self.save() {
                        self.open(p);
                    }
                }
            }
            Command::CancelOpen => self.work.pending = None,
            Command::Reload => {
                if let Some(p) = self.work.doc.path.clone() {
                    match std::fs::read_to_string(&p) {
                        Ok(t) => {
                            self.work.doc.edit(&t);
                            self.work.doc.saved(&t);
                            self.typed = None;
                            self.submit(Instant::now());
                        }
                        Err(e) => self.status = format!("can't read `{}`: {e}", p.display()),
                    }
                }
            }
            Command::Export => {
                let path = self.default_export_path();
                self.status = self.export_to(&path).unwrap_or_else(|e| e);
            }
            Command::ExportDialog(open) => self.show_export = open,
            Command::SetExport(e) => self.prefs.export = e,
            Command::ExportPick => {
                let path = self.default_export_path();
                let d = file_dialog("PNG", "png", Some(&path), true);
                if let Some(p) = d.save_file() {
                    self.apply(Command::ExportTo(p));
                }
            }
            Command::ExportTo(p) => {
                self.status = self.export_to(&p).unwrap_or_else(|e| e);
                self.show_export = false;
            }
            Command::MeshExportDialog(open) => self.show_mesh_export = open,
            Command::StudyWindow(open) => self.show_study = open,
            Command::StartStudy => self.status = self.start_study(),
            Command::SetStudyAxis(a) => self.study_axis = a,
            Command::SetMeshChoice(m) => self.prefs.mesh = m,
            Command::MeshExportPick => {
                let path = self.default_mesh_path();
                let d = rfd::FileDialog::new()
                    .add_filter("Mesh", &["stl", "obj", "ply", "wrl"])
                    .set_file_name(path.file_name().unwrap_or_default().to_string_lossy());
                let d = match path.parent().filter(|d| !d.as_os_str().is_empty()) {
                    Some(dir) => d.set_directory(dir),
                    None => d,
                };
                if let Some(p) = d.save_file() {
                    self.apply(Command::MeshExportTo(p));
                }
            }
            Command::MeshExportTo(p) => self.status = self.export_mesh_to(&p),
            Command::Resolve(r) => {
                self.work.doc.resolve(r);
                self.show_diff = false;
                self.submit(Instant::now());
            }
            Command::Orbit(i, dx, dy) => {
                self.view_mut(i).orbit(dx, dy);
                self.view_changed(i);
            }
            Command::Zoom(i, f) => {
                self.view_mut(i).zoom_by(f);
                self.view_changed(i);
            }
            Command::Pan(i, dx, dy, side) => {
                self.view_mut(i).pan_by(dx, dy, side);
                self.view_changed(i);
            }
            Command::Fit => {
                let i = self.panes.focused;
                self.view_mut(i).fit();
                self.frame_pending = true;
                self.frame_by_bounds();
                self.view_changed(i);
            }
            Command::ResetView => {
                let i = self.panes.focused;
                *self.view_mut(i) = self.model_view();
                self.view_changed(i);
            }
            Command::SetLook(l) => {
                if *l != self.prefs.look {
                    self.prefs.look = *l;
                    self.redraw_all();
                }
            }
            Command::SetPaneMode(i, m) => {
                if let Some(p) = self.panes.get_mut(i) {
                    p.state.mode = m;
                    p.unavailable = None;
                    self.redraw(i);
                }
            }
            Command::SetLinked(i, linked) => {
                let shared = self.prefs.view;
                if let Some(p) = self.panes.get_mut(i) {
                    if !linked && p.state.linked {
                        // Unlinking starts from where the shared camera is.
                        p.state.view = shared;
                    }
                    p.state.linked = linked;
                    self.redraw(i);
                }
            }
            Command::SetPaneMaterial(i, m) => {
                if let Some(p) = self.panes.get_mut(i) {
                    p.state.material = m;
                    self.redraw(i);
                }
            }
            Command::SetPaneTexture(i, t) => {
                if let Some(p) = self.panes.get_mut(i) {
                    p.state.texture = t;
                    self.redraw(i);
                }
            }
            Command::AddPane => {
                if self.panes.len() < MAX_PANES {
                    let used: Vec<Mode> = self.panes.iter().map(|p| p.state.mode).collect();
                    let mode = Mode::ALL
                        .into_iter()
                        .find(|m| !used.contains(m))
                        .unwrap_or(Mode::General);
                    self.panes.push(Pane::new(PaneState {
                        mode,
                        view: self.prefs.view,
                        ..PaneState::default()
                    }));
                    self.redraw(self.panes.len() - 1);
                }
            }
            Command::RemovePane(i) => {
                if self.panes.len() > 1 && i < self.panes.len() {
                    self.panes.remove(i);
                    self.redraw_all();
                }
            }
            Command::Focus(i) => self.panes.focused = i.min(self.panes.len().saturating_sub(1)),
            Command::SetParam(i, v) => {
                if let Some(p) = self.params.get_mut(i) {
                    if *p != v {
                        *p = v;
                        self.interacting_until = Some(Instant::now() + INTERACTION_PAUSE);
                        self.redraw_all();
                    }
                }
            }
            Command::MorphDialog => {
                let d = file_dialog("HyperFun", "hf", self.work.doc.path.as_deref(), false);
                match d.pick_file() {
                    Some(p) => self.set_morph_target(Some(p)),
                    None => self.status = "no morph target chosen".into(),
                }
            }
            Command::SetMorphTarget(p) => self.set_morph_target(p),
            Command::SetTimeline(t) => {
                let t = t.clamp(0.0, 1.0);
                if t != self.timeline.t {
                    self.timeline.t = t;
                    self.interacting_until = Some(Instant::now() + INTERACTION_PAUSE);
                    self.redraw_all();
                }
            }
            Command::SetAnimated(a) => {
                let tl = &mut self.timeline;
                if a != tl.animated {
                    // The morph keeps the time it was at; a new entry starts at its first value.
                    match (tl.animated, a) {
                        (Animated::Time, Animated::Param { .. }) => {
                            tl.morph_t = tl.t;
                            tl.t = 0.0;
                        }
                        (Animated::Param { .. }, Animated::Time) => tl.t = tl.morph_t,
                        _ => {}
                    }
                    tl.animated = a;
                    self.redraw_all();
                }
            }
            Command::ShowTimeline(b) => {
                self.timeline.open = b;
                if !b {
                    self.timeline.playing = false;
                }
            }
            Command::Play(on) => {
                self.timeline.playing = on && self.timeline.moves(self.morph.is_some());
                self.timeline.last = None;
            }
            Command::SetPreview(n) => {
                self.prefs.preview = Some(n.clamp(64, 2048));
                self.redraw_all();
            }
            Command::SetOnSaveOnly(b) => self.prefs.on_save_only = b,
            Command::ShowSettings(b) => self.prefs.settings_open = b,
            Command::Jump(offset) => self.select(offset as usize, offset as usize),
            Command::OpenFind(replace) => {
                let f = self.find.get_or_insert_with(Find::default);
                f.replace |= replace;
                f.focus = true;
                // The selection, if it is on one line, is what is looked for.
                if let Some((a, b)) = self.editor.as_ref().and_then(|e| e.cursor) {
                    let picked = &self.work.doc.text()[a.min(b)..a.max(b)];
                    if !picked.is_empty() && !picked.contains('\n') {
                        f.query = picked.to_string();
                    }
                }
            }
            Command::CloseFind => self.find = None,
            Command::FindNext { backwards } => self.find_next(backwards),
            Command::Replace => {
                let Some(f) = self.find.clone().filter(|f| !f.query.is_empty()) else {
                    return;
                };
                if let Some((a, b)) = self.editor.as_ref().and_then(|e| e.cursor) {
                    let (a, b) = (a.min(b), a.max(b));
                    let text = self.work.doc.text();
                    if text[a..b].eq_ignore_ascii_case(&f.query) {
                        let new = format!("{}{}{}", &text[..a], f.with, &text[b..]);
                        self.type_text(&new);
                        let end = a + f.with.len();
                        self.select(end, end);
                    }
                }
                self.find_next(false);
            }
            Command::ReplaceAll => {
                let Some(f) = self.find.clone().filter(|f| !f.query.is_empty()) else {
                    return;
                };
                let (new, n) = replace_all(self.work.doc.text(), &f.query, &f.with);
                if n > 0 {
                    self.type_text(&new);
                }
                self.status = format!("replaced {n} of `{}`", f.query);
            }
            Command::OpenGoTo => self.goto = Some(String::new()),
            Command::CloseGoTo => self.goto = None,
            Command::GoToLine(n) => {
                self.goto = None;
                let index = LineIndex::new(self.work.doc.text());
                let lines = index.lines();
                let line = n.clamp(1, lines);
                let offset = index.line_start(line) as usize;
                self.select(offset, offset);
                if n != line {
                    self.status = format!("the model has {lines} lines");
                }
            }
            Command::ShowHelp(h) => self.help = h,
            Command::Probe(i, u, v) => {
                let hit = self
                    .panes
                    .get(i)
                    .and_then(|p| p.frame.as_ref())
                    .and_then(|f| probe::hit_point(f, u, v));
                let program = self.shown.good.as_ref().and_then(|g| g.program.clone());
                // A click off the model keeps the last point.
                if let (Some(point), Some(program)) = (hit, program) {
                    let p = Probe::at(&program, &self.params, point);
                    self.status = format!(
                        "clicked ({:.3}, {:.3}, {:.3}), where F = {:.3e}: hover a variable for its value",
                        point.x, point.y, point.z, p.f
                    );
                    self.probe = Some(p);
                }
            }
        }
    }

    /// Selects a byte range in the editor on its next frame; commands that follow in this frame (find
    /// next after a replace) see it as the selection already.
    fn select(&mut self, a: usize, b: usize) {
        self.jump = Some((a as u32, b as u32));
        if let Some(e) = &mut self.editor {
            e.cursor = Some((a, b));
        }
    }

    /// Selects the next (or previous) match of the find bar's text, from the cursor, around the end.
    fn find_next(&mut self, backwards: bool) {
        let Some(f) = self.find.as_ref().filter(|f| !f.query.is_empty()) else {
            return;
        };
        let cursor = self.editor.as_ref().and_then(|e| e.cursor);
        let text = self.work.doc.text();
        let matches = find_all(text, &f.query);
        let Some(&first) = matches.first() else {
            self.status = format!("no match for `{}`", f.query);
            return;
        };
        let (lo, hi) = cursor.map_or((0, 0), |(a, b)| (a.min(b), a.max(b)));
        let pick = if backwards {
            matches
                .iter()
                .rev()
                .find(|&&(a, _)| a < lo)
                .or(matches.last())
        } else {
            matches.iter().find(|&&(a, _)| a >= hi).or(Some(&first))
        };
        if let Some(&(a, b)) = pick {
            let k = matches.iter().position(|m| *m == (a, b)).unwrap_or(0);
            self.status = format!("match {} of {}", k + 1, matches.len());
            self.select(a, b);
        }
    }

    fn view_mut(&mut self, pane: usize) -> &mut View {
        match self.panes.get_mut(pane) {
            Some(p) if !p.state.linked => &mut p.state.view,
            _ => &mut self.prefs.view,
        }
    }
}

/// The byte ranges where `query` occurs in `text`, ignoring ASCII case as HyperFun does, without overlaps.
pub fn find_all(text: &str, query: &str) -> Vec<(usize, usize)> {
    if query.is_empty() {
        return Vec::new();
    }
    // ASCII lowering keeps every byte offset.
    let (hay, needle) = (text.to_ascii_lowercase(), query.to_ascii_lowercase());
    hay.match_indices(&needle)
        .map(|(i, m)| (i, i + m.len()))
        .collect()
}

/// `text` with every match of `query` replaced by `with`, and how many there were.
pub fn replace_all(text: &str, query: &str, with: &str) -> (String, usize) {
    let matches = find_all(text, query);
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for &(a, b) in &matches {
        out.push_str(&text[at..a]);
        out.push_str(with);
        at = b;
    }
    out.push_str(&text[at..]);
    (out, matches.len())
}

/// The system's file dialog for one file type, opened in the folder of `near` (and, to save, proposing
/// its file name).
fn file_dialog(kind: &str, ext: &str, near: Option<&Path>, name: bool) -> rfd::FileDialog {
    let mut d = rfd::FileDialog::new().add_filter(kind, &[ext]);
    if let Some(p) = near {
        if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
            d = d.set_directory(dir);
        }
        if let Some(file) = p.file_name().filter(|_| name) {
            d = d.set_file_name(file.to_string_lossy());
        }
    }
    d
}

/// What `rx` holds or receives until an item satisfies `last` or `wait` has passed, then whatever else it
/// already holds.
fn take_until<T>(
    rx: &std::sync::mpsc::Receiver<T>,
    wait: Duration,
    last: impl Fn(&T) -> bool,
) -> Vec<T> {
    let deadline = Instant::now() + wait;
    let mut out = Vec::new();
    while let Ok(x) = rx.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
        let done = last(&x);
        out.push(x);
        if done {
            break;
        }
    }
    out.extend(rx.try_iter());
    out
}
