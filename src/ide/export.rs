//! The export part: screenshots of the focused pane or of all panes side by side, rendered again at the
//! export's own size (not the preview's), as PNG with the settings in tEXt chunks.

use super::app::IdeApp;
use crate::render::Frame;
use crate::scene::{Mode, Settings};
use crate::shot::{self, ShotError};
use std::path::{Path, PathBuf};

impl IdeApp {
    /// `model.png` beside the model, or in the current folder for an example.
    pub fn default_export_path(&self) -> PathBuf {
        match &self.work.doc.path {
            Some(p) => p.with_extension("png"),
            None => PathBuf::from(
                self.work
                    .name
                    .split_whitespace()
                    .next()
                    .unwrap_or("hypercast")
                    .replace(".hf", ".png"),
            ),
        }
    }

    /// Renders the focused pane, or every available pane side by side, at the export choice's size, and
    /// writes a PNG with the model, modes and settings in tEXt chunks. Returns a message for the status
    /// bar.
    pub fn export_to(&self, path: &Path) -> Result<String, String> {
        let (Some(gpu), Some(good)) = (&self.gpu, &self.shown.good) else {
            return Err("nothing to export yet".into());
        };
        let (Some(Ok(pipeline)), Some(program)) = (&good.pipeline, &good.program) else {
            return Err("nothing to export yet".into());
        };
        let (w, h) = (self.prefs.export.width, self.prefs.export.height);
        let which: Vec<usize> = if self.prefs.export.all_panes {
            (0..self.panes.len()).collect()
        } else {
            vec![self.panes.focused.min(self.panes.len() - 1)]
        };
        let mut frames = Vec::new();
        let mut info = Vec::new();
        let mut skipped = Vec::new();
        for i in which {
            let s = self.pane_settings(i, w, h);
            let mode = self.panes[i].state.mode;
            match shot::render_mode(gpu, pipeline, program, &s, mode, 1) {
                Ok(p) => {
                    frames.push(p.frame);
                    info.push((mode, s));
                }
                Err(ShotError::Unavailable { .. }) if self.prefs.export.all_panes => {
                    skipped.push(mode.name())
                }
                Err(e) => return Err(format!("export failed: {e}")),
            }
        }
        if frames.is_empty() {
            return Err("no pane can be exported for this model".into());
        }
        let refs: Vec<&Frame> = frames.iter().collect();
        let (iw, ih, rgba) = shot::side_by_side(&refs);
        let source = self
            .work
            .doc
            .path
            .as_ref()
            .map_or(self.work.name.clone(), |p| p.display().to_string());
        let panes: Vec<(Mode, &Settings)> = info.iter().map(|(m, s)| (*m, s)).collect();
        let png = shot::encode_png(iw, ih, &rgba, &shot::metadata(&source, &panes))
            .map_err(|e| format!("can't encode the PNG: {e}"))?;
        std::fs::write(path, png).map_err(|e| format!("can't write `{}`: {e}", path.display()))?;
        let skipped = if skipped.is_empty() {
            String::new()
        } else {
            format!(" (left out, unavailable: {})", skipped.join(", "))
        };
        Ok(format!("exported {iw}x{ih} to {}{skipped}", path.display()))
    }
}
