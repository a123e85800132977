//! The window: eframe's [`eframe::App`] over [`IdeApp`], whose state and logic know no window, and the
//! panels of [`super::ui`], which draw it and return commands. This is the one place that joins the two,
//! so neither imports the other.

use super::app::IdeApp;
use super::session::Session;
use eframe::egui;
use std::path::PathBuf;

impl eframe::App for IdeApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if !self.frames_by_wgpu {
            if let Some(rs) = frame.wgpu_render_state() {
                super::ui::frame_paint::install(rs);
                self.frames_by_wgpu = true;
            }
        }
        self.tick(&ctx);
        for c in super::ui::panels(self, ui) {
            self.apply(c);
        }
        // After the panels, which may have just typed.
        if let Some(left) = self.until_compile() {
            ctx.request_repaint_after(left);
        }
    }

    fn on_exit(&mut self) {
        let _ = self.keep_session(true);
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        // The panels' colour: they leave their backgrounds to the clear (see `ui::panels` and
        // `theme`).
        visuals.panel_fill.to_normalized_gamma_f32()
    }
}

/// Opens the IDE window, with the session in the user's state directory.
pub fn run(path: Option<PathBuf>) -> eframe::Result {
    let session = Session::default_path();
    // Only a peek: the app reads the session properly (and reports a broken one).
    let size = session
        .as_ref()
        .and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|t| serde_json::from_str::<Session>(&t).ok())
        .and_then(|s| s.prefs.window)
        .filter(|[w, h]| *w >= 200.0 && *h >= 150.0)
        .unwrap_or([1280.0, 760.0]);
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size(size)
            .with_title("hypercast"),
        wgpu_options: eframe::egui_wgpu::WgpuConfiguration {
            // One frame in flight, not two, so that a keystroke's frame is not queued behind another.
            // On a software adapter a frame of this window costs about 45 ms; in alternating runs,
            // keystrokes that scroll the editor took a median 145 ms against 190 ms with two.
            surface: eframe::egui_wgpu::SurfaceConfig::LOW_LATENCY,
            ..Default::default()
        },
        ..Default::default()
    };
    eframe::run_native(
        "hypercast",
        options,
        Box::new(move |cc| Ok(Box::new(IdeApp::for_window(path, cc, session)))),
    )
}
