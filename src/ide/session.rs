//! What the IDE keeps across runs: the last file and the recent ones, the window's layout, the panes, the
//! camera and the settings. A JSON file in the user's state directory, written atomically.
//!
//! eframe's own persistence is not used: a file of our own can be read back with a message naming the
//! line and column of what is wrong, and a session that can't be read is set aside (renamed `.bad`)
//! rather than lost or fatal.

use super::view::{Look, View};
use crate::scene::{Material, Mode};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// How many recent files the File menu lists.
pub const RECENT: usize = 10;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PaneState {
    pub mode: Mode,
    /// Whether the pane follows the shared camera.
    pub linked: bool,
    /// The pane's own camera, used while unlinked.
    pub view: View,
    /// The pane's own material; `None` shares the look's.
    pub material: Option<Material>,
    /// The pane's texture or view; `None` takes its material's.
    pub texture: Option<crate::texture::Texture>,
}

impl Default for PaneState {
    fn default() -> Self {
        PaneState {
            mode: Mode::General,
            linked: true,
            view: View::default(),
            material: None,
            texture: None,
        }
    }
}

/// The export dialog's choices.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ExportChoice {
    pub width: u32,
    pub height: u32,
    /// All panes side by side (each `width`×`height`), or the focused one.
    pub all_panes: bool,
}

impl Default for ExportChoice {
    fn default() -> Self {
        ExportChoice {
            width: 1024,
            height: 1024,
            all_panes: false,
        }
    }
}

/// The mesh export dialog's choices.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeshChoice {
    /// The octree's depth (`hypercast mesh --max-depth`).
    pub depth: u32,
    /// Draw the exported mesh's edges over the panes.
    pub wireframe: bool,
}

impl Default for MeshChoice {
    fn default() -> Self {
        MeshChoice {
            depth: crate::mesh::DEFAULT_DEPTH,
            wireframe: true,
        }
    }
}

/// The IDE's settings that outlive a run: the app holds them as they are saved, so nothing is copied
/// between the two.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Prefs {
    /// Most recent first.
    pub recent: Vec<PathBuf>,
    /// The window's inner size in points.
    pub window: Option<[f32; 2]>,
    pub editor_width: Option<f32>,
    pub settings_open: bool,
    /// The camera of the linked panes.
    pub view: View,
    pub look: Look,
    /// Recompile only on save, not after a pause in typing.
    pub on_save_only: bool,
    /// The side of the preview's pixel count (a pane's preview has at most its square); `None` picks one
    /// for the adapter.
    pub preview: Option<u32>,
    pub export: ExportChoice,
    pub mesh: MeshChoice,
}

impl Default for Prefs {
    fn default() -> Self {
        Prefs {
            recent: Vec::new(),
            window: None,
            editor_width: None,
            settings_open: true,
            view: View::default(),
            look: Look::default(),
            on_save_only: false,
            preview: None,
            export: ExportChoice::default(),
            mesh: MeshChoice::default(),
        }
    }
}

/// What is saved: the preferences, the last file and the panes. Saved as one flat object, as before the
/// preferences were a part of their own, so older sessions load.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Session {
    pub last_file: Option<PathBuf>,
    pub panes: Vec<PaneState>,
    #[serde(flatten)]
    pub prefs: Prefs,
}

impl Default for Session {
    fn default() -> Self {
        Session {
            last_file: None,
            panes: vec![
                PaneState::default(),
                PaneState {
                    mode: Mode::Exact,
                    ..PaneState::default()
                },
            ],
            prefs: Prefs::default(),
        }
    }
}

/// Puts `file` first in a recent-files list (once, at most [`RECENT`] entries).
pub fn remember(recent: &mut Vec<PathBuf>, file: &Path) {
    let file = file.canonicalize().unwrap_or_else(|_| file.to_path_buf());
    recent.retain(|f| *f != file);
    recent.insert(0, file);
    recent.truncate(RECENT);
}

impl Session {
    /// `$HYPERCAST_SESSION`, else `$XDG_STATE_HOME/hypercast/session.json`, else
    /// `~/.local/state/hypercast/session.json`.
    pub fn default_path() -> Option<PathBuf> {
        if let Some(p) = std::env::var_os("HYPERCAST_SESSION") {
            return Some(PathBuf::from(p));
        }
        let state = std::env::var_os("XDG_STATE_HOME")
            .map(PathBuf::from)
            .filter(|p| p.is_absolute())
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/state")))?;
        Some(state.join("hypercast").join("session.json"))
    }

    /// The saved session; a missing file is a fresh one. An unreadable one is renamed to `.bad` beside
    /// it, and the message says so.
    pub fn load(path: &Path) -> (Session, Option<String>) {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return (Session::default(), None)
            }
            Err(e) => {
                return (
                    Session::default(),
                    Some(format!("can't read the session `{}`: {e}", path.display())),
                )
            }
        };
        match serde_json::from_str::<Session>(&text) {
            Ok(mut s) => {
                s.sanitize();
                (s, None)
            }
            Err(e) => {
                let bad = path.with_extension("json.bad");
                let _ = std::fs::rename(path, &bad);
                (
                    Session::default(),
                    Some(format!(
                        "{}:{}:{}: the saved session is unreadable ({e}); it was moved to `{}`",
                        path.display(),
                        e.line(),
                        e.column(),
                        bad.display()
                    )),
                )
            }
        }
    }

    /// Writes the session through a temporary file and a rename, so a crash never leaves half a file.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let text = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        let tmp = path.with_extension("json.tmp");
        std::fs::write(&tmp, text)?;
        std::fs::rename(&tmp, path)
    }

    /// Values a hand-edited or older file may hold that the IDE can't use are put back in range.
    fn sanitize(&mut self) {
        self.panes.truncate(super::app::MAX_PANES);
        if self.panes.is_empty() {
            self.panes.push(PaneState::default());
        }
        let ok = |v: &View| v.zoom.is_finite() && v.zoom > 0.0 && v.azimuth.is_finite();
        let p = &mut self.prefs;
        p.recent.truncate(RECENT);
        if !ok(&p.view) {
            p.view = View::default();
        }
        for p in &mut self.panes {
            if !ok(&p.view) {
                p.view = View::default();
            }
        }
        let p = &mut self.prefs;
        p.preview = p.preview.map(|n| n.clamp(64, 2048));
        p.export.width = p.export.width.clamp(1, crate::render::MAX_SIZE);
        p.export.height = p.export.height.clamp(1, crate::render::MAX_SIZE);
        p.window = p
            .window
            .filter(|[w, h]| w.is_finite() && h.is_finite() && *w >= 200.0 && *h >= 150.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("hypercast-session-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn a_session_comes_back_as_it_was_saved() {
        let path = tmp("a/session.json");
        let mut s = Session::default();
        s.prefs.view.azimuth = 123.5;
        s.prefs.view.pan = [0.25, -0.5];
        s.prefs.look.tracing.newton_iterations = 3;
        s.prefs.look.tracing.bbox = Some(crate::scene::Aabb::default());
        s.panes[1].linked = false;
        s.panes[1].material = Some(Material::default());
        s.prefs.window = Some([900.0, 600.0]);
        for f in ["one.hf", "two.hf", "one.hf"] {
            remember(&mut s.prefs.recent, Path::new(f));
        }
        s.save(&path).unwrap();
        let (back, message) = Session::load(&path);
        assert_eq!(message, None);
        assert_eq!(back, s);
        assert_eq!(back.prefs.recent.len(), 2, "one.hf is listed once");
        assert!(back.prefs.recent[0].ends_with("one.hf"));
        // The file is one flat object, as sessions were written before `Prefs` was a part.
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert!(json.get("view").is_some() && json.get("recent").is_some());
        assert_eq!(json["look"]["newton_iterations"], 3, "the look is flat too");
    }

    #[test]
    fn a_missing_session_is_fresh_and_a_broken_one_is_set_aside() {
        let (s, m) = Session::load(&tmp("none.json"));
        assert_eq!((s, m), (Session::default(), None));
        let path = tmp("broken.json");
        std::fs::write(&path, "{\n  \"view\": [1,\n").unwrap();
        let (s, m) = Session::load(&path);
        assert_eq!(s, Session::default());
        let m = m.unwrap();
        assert!(m.contains("broken.json:3:"), "{m}");
        assert!(path.with_extension("json.bad").exists() && !path.exists());
        // Values out of range are put back, not trusted.
        std::fs::write(
            &path,
            r#"{"view": {"azimuth": 1, "elevation": 2, "zoom": -1, "pan": [0, 0]}, "panes": []}"#,
        )
        .unwrap();
        let (s, m) = Session::load(&path);
        assert_eq!(m, None);
        assert_eq!((s.prefs.view, s.panes.len()), (View::default(), 1));
    }
}
