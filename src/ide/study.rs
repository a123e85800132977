//! View ▸ Speed against accuracy: the benchmark's study ([`crate::study`]) of the program shown, run on
//! a thread of its own (`hypercast-study`) with a GPU device of its own, so that the panes keep
//! drawing, and charted in a window with egui_plot. Each pane's current setting is measured beside
//! the methods' sweeps and marked on the chart, so a user sees where their pane sits on each method's
//! front.

use super::app::IdeApp;
use crate::render::Gpu;
use crate::study::{self, Method, Model, Options, Row, Skipped, Variant};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Arc};

/// The image side the IDE's study measures at: small, so that a software driver answers in seconds.
pub const SIZE: u32 = 96;

/// A study on its way.
#[derive(Debug)]
pub struct StudyJob {
    /// Steps done and in all.
    progress: Arc<[AtomicUsize; 2]>,
    done: mpsc::Receiver<Result<Study, String>>,
}

impl StudyJob {
    pub fn fraction(&self) -> f32 {
        let [done, total] = &*self.progress;
        let total = total.load(Ordering::Relaxed).max(1);
        done.load(Ordering::Relaxed) as f32 / total as f32
    }
}

/// A finished study: the methods' rows, and each pane's own.
#[derive(Clone, Debug)]
pub struct Study {
    pub rows: Vec<Row>,
    /// (pane index, its row), for the panes whose mode could draw the model.
    pub panes: Vec<(usize, Row)>,
    pub skipped: Vec<Skipped>,
    pub machine: String,
}

/// The label of pane `i`'s row.
fn pane_label(i: usize) -> String {
    format!("pane {}", i + 1)
}

impl IdeApp {
    /// Starts the study of the program shown. Returns a message for the status bar.
    pub fn start_study(&mut self) -> String {
        if self.study_job.is_some() {
            return "a speed-against-accuracy run is already going".into();
        }
        let Some(program) = self.shown.good.as_ref().and_then(|g| g.program.clone()) else {
            return "nothing to measure yet".into();
        };
        if self.panes.is_empty() {
            return "no pane to measure".into();
        }
        // The first pane's view is the study's; every pane's own settings are marked in that view.
        let base = self.pane_settings(0, SIZE, SIZE);
        let extra: Vec<Variant> = (0..self.panes.len())
            .map(|i| {
                let own = self.pane_settings(i, SIZE, SIZE);
                Variant {
                    method: Method::of(self.panes[i].state.mode),
                    setting: pane_label(i),
                    sweep: None,
                    settings: crate::scene::Settings {
                        camera: base.camera,
                        bbox: base.bbox,
                        ..own
                    },
                }
            })
            .collect();
        let text = self.work.doc.text().to_string();
        let progress = Arc::new([AtomicUsize::new(0), AtomicUsize::new(0)]);
        let (tx, rx) = mpsc::channel();
        let p2 = progress.clone();
        let spawned = std::thread::Builder::new()
            .name("hypercast-study".into())
            .spawn(move || {
                let result = (|| {
                    let gpu = Gpu::new().map_err(|e| e.to_string())?;
                    let model = Model {
                        name: "model".into(),
                        text: &text,
                        program: &program,
                        settings: base,
                    };
                    let options = Options {
                        methods: Method::ALL.to_vec(),
                        frames: 2,
                        defaults_only: false,
                        cache: None,
                        extra,
                    };
                    p2[1].store(study::steps(&model, &options), Ordering::Relaxed);
                    let (rows, skipped) = study::run_model(&gpu, &model, &options, &mut |_| {
                        p2[0].fetch_add(1, Ordering::Relaxed);
                    })
                    .map_err(|e| e.to_string())?;
                    let (panes, rows): (Vec<Row>, Vec<Row>) = rows
                        .into_iter()
                        .partition(|r| r.setting.starts_with("pane "));
                    let panes = panes
                        .into_iter()
                        .filter_map(|r| {
                            let i = r.setting.strip_prefix("pane ")?.parse::<usize>().ok()?;
                            Some((i - 1, r))
                        })
                        .collect();
                    Ok(Study {
                        rows,
                        panes,
                        skipped,
                        machine: study::machine(&gpu),
                    })
                })();
                let _ = tx.send(result);
            });
        if let Err(e) = spawned {
            return format!("can't start the run: {e}");
        }
        self.study_job = Some(StudyJob { progress, done: rx });
        format!("measuring speed against accuracy at {SIZE}×{SIZE}…")
    }

    /// Takes in a finished study. Whether one is still running.
    pub(super) fn poll_study_job(&mut self) -> bool {
        let Some(job) = &self.study_job else {
            return false;
        };
        match job.done.try_recv() {
            Ok(Ok(s)) => {
                self.status = format!(
                    "speed against accuracy: {} settings measured",
                    s.rows.len() + s.panes.len()
                );
                self.study = Some(s);
            }
            Ok(Err(e)) => self.status = format!("the speed-against-accuracy run failed: {e}"),
            Err(mpsc::TryRecvError::Empty) => return true,
            Err(mpsc::TryRecvError::Disconnected) => {
                self.status = "the speed-against-accuracy run stopped with an internal error".into()
            }
        }
        self.study_job = None;
        false
    }
}

/// What the chart's y axis shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Axis {
    #[default]
    Misclassified,
    Depth,
}

impl Axis {
    pub fn label(self) -> &'static str {
        match self {
            Axis::Misclassified => "misclassified pixels (%)",
            Axis::Depth => "RMS depth error (of the diagonal)",
        }
    }

    /// A value on the log axis: zeros (no error at all) sit at the floor.
    fn log(self, v: f64) -> f64 {
        let floor = match self {
            // Half a pixel's share at the study's size.
            Axis::Misclassified => 50.0 / f64::from(SIZE * SIZE),
            Axis::Depth => 1e-7,
        };
        v.max(floor).log10()
    }

    fn pick(self, misclassified: f64, depth: f64) -> f64 {
        match self {
            Axis::Misclassified => misclassified,
            Axis::Depth => depth,
        }
    }
}

/// A point of the chart, in log10 of (total ms, the axis's value).
pub fn point(r: &Row, axis: Axis) -> [f64; 2] {
    let e = &r.errors;
    [
        r.total_ms().max(1e-3).log10(),
        axis.log(axis.pick(e.misclassified_pct, e.depth_rms)),
    ]
}

/// The chart's curves, as the benchmark's chart draws them, with their points on log axes.
pub fn series(s: &Study, axis: Axis) -> Vec<(study::chart::Curve, Vec<[f64; 2]>)> {
    study::chart::curves(&s.rows, "model", SIZE)
        .into_iter()
        .map(|c| {
            let pts = c
                .points
                .iter()
                .map(|&(ms, miss, depth)| [ms.max(1e-3).log10(), axis.log(axis.pick(miss, depth))])
                .collect();
            (c, pts)
        })
        .collect()
}
