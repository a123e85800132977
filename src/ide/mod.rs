//! The IDE's state and its live-reload pipeline, kept apart from any widget so that it can be tested
//! without a window.
//!
//! Live reload runs in stages joined by channels:
//! - watcher ([`watch::Watcher`], notify's thread): file-system events on the model's directory → the
//!   file's new text;
//! - document ([`document::Document`], UI thread): the editor's buffer beside the file, with conflicts
//!   when both changed;
//! - compiler ([`compile::Compiler`], the `hypercast-compile` thread): text → program, WGSL and GPU
//!   pipeline; the newest good one is shown ([`compile::LastGood`]) and a failed one never replaces it;
//! - renderer ([`renderer::Renderer`], the `hypercast-render` thread): pane requests → frames, on a
//!   wgpu device of its own at a lower CPU priority than the window's; each pane's newest request wins, one is in flight at a time, and a result
//!   older than the frame shown is dropped. The UI thread never renders;
//! - bounds ([`bounds::Bounds`], the `hypercast-bounds` thread): the shown program → its bounds, which
//!   frame a model without `-- @bbox` when it is opened and on F;
//! - mesh export ([`mesh_export`], a `hypercast-mesh` thread per export): the shown program → a mesh
//!   file, and the mesh for the panes' wireframe.
//! - speed against accuracy ([`study`], a `hypercast-study` thread with its own GPU device): the
//!   benchmark's study of the shown program, charted with egui_plot, each pane's setting marked.

pub mod app;
pub mod bounds;
pub mod compile;
pub mod complete;
pub mod document;
pub mod examples;
pub mod export;
pub mod latency;
pub mod mesh_export;
pub mod pane;
pub mod probe;
pub mod renderer;
pub mod session;
pub mod study;
pub mod theme;
pub mod ui;
pub mod view;
pub mod watch;
pub mod window;
