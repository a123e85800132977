//! The panes part of the IDE's state: the viewports, which one has the focus, and their render requests
//! on their way to the render thread and back.

use super::renderer::Renderer;
use super::session::PaneState;
use crate::render::{Frame, ModelPipeline};
use crate::scene::Mode;
use eframe::egui;
use std::collections::VecDeque;
use std::sync::Arc;

/// How a pane's frame is on the GPU for the window.
pub enum Picture {
    /// An egui texture, drawn as an image (where the window has no wgpu state of its own).
    Texture(egui::TextureHandle),
    /// The frame's bytes for the window's own pipeline (`ui::frame_paint`), uploaded once per `id`.
    Bytes {
        id: u64,
        size: [u32; 2],
        rgba: Arc<[u8]>,
    },
}

impl std::fmt::Debug for Picture {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Picture::Texture(t) => f.debug_tuple("Texture").field(&t.id()).finish(),
            Picture::Bytes { id, size, .. } => f
                .debug_struct("Bytes")
                .field("id", id)
                .field("size", size)
                .finish_non_exhaustive(),
        }
    }
}

impl Picture {
    pub fn aspect_ratio(&self) -> f32 {
        match self {
            Picture::Texture(t) => t.aspect_ratio(),
            Picture::Bytes { size, .. } => size[0] as f32 / size[1].max(1) as f32,
        }
    }
}

/// One viewport.
pub struct Pane {
    pub state: PaneState,
    pub picture: Option<Picture>,
    /// The last frame shown, kept while a newer compile fails.
    pub frame: Option<Frame>,
    /// The pipeline and mode that drew it, so that a new look is shaded again only on a frame of the
    /// pipeline and mode now shown.
    pub(super) traced_by: Option<(Arc<ModelPipeline>, Mode)>,
    /// Why this mode is unavailable for the current model.
    pub unavailable: Option<String>,
    pub cpu_roots_ms: Option<f64>,
    /// Where the last frame was drawn in the window, in points.
    pub rect: Option<egui::Rect>,
    /// The pane's image area in pixels, as last laid out: what a frame is drawn at when idle.
    pub shown: Option<[u32; 2]>,
    /// The frame asked for is the full-size one, after the preview was on screen.
    pub(super) full: bool,
    /// How long the last traced frame took to draw, in ms, to tell whether full size is worth a wait.
    pub(super) last_ms: f64,
    /// The newest render request for this pane, and the one whose frame is shown.
    pub(super) asked: u64,
    pub(super) drawn: u64,
}

impl Pane {
    pub(super) fn new(state: PaneState) -> Pane {
        Pane {
            state,
            picture: None,
            frame: None,
            traced_by: None,
            unavailable: None,
            cpu_roots_ms: None,
            rect: None,
            shown: None,
            full: false,
            last_ms: 0.0,
            asked: 0,
            drawn: 0,
        }
    }
}

impl std::fmt::Debug for Pane {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pane")
            .field("state", &self.state)
            .finish_non_exhaustive()
    }
}

/// The panes side by side, in order, with their requests.
#[derive(Debug)]
pub struct Panes {
    list: Vec<Pane>,
    /// The pane that exports and keyboard commands act on.
    pub focused: usize,
    /// Panes waiting for a render request, in order.
    pub(super) queue: VecDeque<usize>,
    /// The pane renders, off the UI thread; `None` without a GPU.
    pub(super) renderer: Option<Renderer>,
    /// Render results up to this id are dropped (their pane index no longer means the same pane).
    pub(super) stale_up_to: u64,
}

impl Panes {
    pub(super) fn new(states: &[PaneState], renderer: Option<Renderer>) -> Panes {
        Panes {
            list: states.iter().cloned().map(Pane::new).collect(),
            focused: 0,
            queue: VecDeque::new(),
            renderer,
            stale_up_to: 0,
        }
    }

    /// Every pane's request is answered and none waits.
    pub fn settled(&self) -> bool {
        self.queue.is_empty() && self.list.iter().all(|p| p.drawn == p.asked)
    }

    pub(super) fn push(&mut self, p: Pane) {
        self.list.push(p);
    }

    /// Removes a pane; the requests in flight were asked by index, which has just shifted, so their
    /// results are dropped, and every pane is drawn again.
    pub(super) fn remove(&mut self, i: usize) {
        self.list.remove(i);
        self.focused = self.focused.min(self.list.len() - 1);
        if let Some(r) = &self.renderer {
            self.stale_up_to = r.last_id();
        }
        for p in &mut self.list {
            p.drawn = self.stale_up_to;
        }
        self.queue.clear();
    }
}

/// Read as the list of panes: `panes[i]`, `panes.len()`, `panes.iter()`.
impl std::ops::Deref for Panes {
    type Target = [Pane];
    fn deref(&self) -> &[Pane] {
        &self.list
    }
}

impl std::ops::DerefMut for Panes {
    fn deref_mut(&mut self) -> &mut [Pane] {
        &mut self.list
    }
}
