//! The compile stage of live reload: model texts in, checked programs and GPU pipelines out, off the UI
//! thread.
//!
//! Jobs queue up faster than they compile when a user types or an editor saves in bursts; only the newest
//! queued job is compiled, the others are skipped. A failed compile produces diagnostics and no pipeline:
//! the consumer ([`LastGood`]) keeps showing the previous good one.
//!
//! An edit that changes only numbers comes out twice: first at once on the lifted pipeline of its shape
//! (the model's numbers in a uniform block, [`wgsl::generate_lifted`]), which needs no driver compile, then
//! on its own pipeline once that is built. The lifted pipeline of a new shape is built, and drawn once so
//! that the driver compiles it, when the thread has been idle for [`IDLE`].

use crate::codegen::wgsl;
use crate::diag::Diagnostic;
use crate::hyperfun::{self, Options};
use crate::ir::{morph, Program};
use crate::render::{Gpu, ModelPipeline, RenderError};
use crate::scene::Settings;
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError, Sender};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long the compile thread waits for another job before it builds the lifted pipeline of the last
/// shape: not while the user's first frames of an edit still need the CPU.
pub const IDLE: Duration = Duration::from_millis(300);

/// How long a provisional outcome has the CPU to itself (its frame drawn and painted) before the text's
/// own pipeline is built.
const HOLD: Duration = Duration::from_millis(100);

/// One text to compile. `generation` increases with every job, so that outcomes can be told apart.
#[derive(Clone, Debug)]
pub struct Job {
    pub generation: u64,
    pub text: String,
    pub object: Option<String>,
    /// When the change that caused this job happened (a file write, a keystroke), for the hot-swap latency.
    pub since: Instant,
    /// When the job was queued.
    pub submitted: Instant,
    /// The settings the first pane draws with, to draw the lifted pipeline of a new shape once with, as
    /// the pane's next frame will (lavapipe compiles a shader at its first draw).
    pub warm: Option<Settings>,
    /// The morph target's program: the text is compiled blended into it ([`morph::merge`]).
    pub morph: Option<Arc<Program>>,
}

/// What compiling one job gave.
#[derive(Debug)]
pub struct Outcome {
    pub generation: u64,
    pub since: Instant,
    pub submitted: Instant,
    /// Front-end diagnostics, or the GPU's when the shader was rejected.
    pub diagnostics: Vec<Diagnostic>,
    pub program: Option<Arc<Program>>,
    /// `None` without a GPU, or when the front end failed.
    pub pipeline: Option<Result<Arc<ModelPipeline>, RenderError>>,
    pub compile_ms: f64,
    /// Drawn on the lifted pipeline of its shape, until the same generation comes again on its own.
    pub provisional: bool,
    /// A morph's entry of `a` that holds its time ([`morph::Morph::t_slot`]).
    pub morph_slot: Option<usize>,
}

impl Outcome {
    /// Whether this outcome can replace what is on screen.
    pub fn is_good(&self) -> bool {
        self.program.is_some() && !matches!(self.pipeline, Some(Err(_)))
    }
}

/// Called from a worker thread when it has something for the UI.
pub type Waker = Arc<dyn Fn() + Send + Sync>;

/// The handle to the compile thread. Dropping it ends the thread.
#[derive(Debug)]
pub struct Compiler {
    jobs: Sender<Job>,
    pub outcomes: Receiver<Outcome>,
    next: u64,
    /// Last, so that the job sender drops first and the thread ends.
    _thread: super::renderer::Joined,
}

impl Compiler {
    /// Starts the compile thread. `wake` is called after each outcome is sent (the UI requests a repaint
    /// there, so that it doesn't have to poll).
    pub fn spawn(gpu: Option<Arc<Gpu>>, wake: Option<Waker>) -> std::io::Result<Compiler> {
        let (jobs, job_rx) = channel::<Job>();
        let (out_tx, outcomes) = channel();
        let thread = std::thread::Builder::new()
            .name("hypercast-compile".into())
            .spawn(move || {
                super::renderer::in_background();
                let mut shapes = Shapes::default();
                let send = |o: Outcome| {
                    let sent = out_tx.send(o).is_ok();
                    if let Some(w) = &wake {
                        w();
                    }
                    sent
                };
                // A job that came while a provisional outcome had the CPU.
                let mut held: Option<Job> = None;
                loop {
                    let next = if let Some(job) = held.take() {
                        Ok(job)
                    } else if shapes.waiting.is_some() {
                        job_rx.recv_timeout(IDLE)
                    } else {
                        job_rx.recv().map_err(|_| RecvTimeoutError::Disconnected)
                    };
                    let mut job = match next {
                        Ok(job) => job,
                        Err(RecvTimeoutError::Timeout) => {
                            if let (Some((model, s)), Some(gpu)) =
                                (shapes.waiting.take(), gpu.as_deref())
                            {
                                shapes.lifted = warm(gpu, &model, s.as_ref()).ok().map(Arc::new);
                            }
                            continue;
                        }
                        Err(RecvTimeoutError::Disconnected) => return,
                    };
                    // Skip to the newest job: older texts are already out of date.
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let mut open = true;
                    let outcome = compile(&job, gpu.as_deref(), &mut shapes, &mut |o| {
                        open &= send(o);
                        // Leave the CPU to the provisional frame before building this text's own
                        // pipeline. A newer text that comes meanwhile is compiled next; this one's
                        // pipeline is still built, in case the newer text doesn't compile.
                        held = job_rx.recv_timeout(HOLD).ok();
                    });
                    if !open || !send(outcome) {
                        return;
                    }
                }
            })?;
        Ok(Compiler {
            jobs,
            outcomes,
            next: 0,
            _thread: super::renderer::Joined(Some(thread)),
        })
    }

    /// Queues a text; returns its generation.
    pub fn submit(
        &mut self,
        text: &str,
        object: Option<String>,
        since: Instant,
        warm: Option<Settings>,
        morph: Option<Arc<Program>>,
    ) -> u64 {
        self.next += 1;
        let _ = self.jobs.send(Job {
            generation: self.next,
            text: text.to_string(),
            object,
            since,
            submitted: Instant::now(),
            warm,
            morph,
        });
        self.next
    }
}

/// The pipelines the compile thread keeps between jobs.
#[derive(Debug, Default)]
struct Shapes {
    /// The last pipeline built, kept for the next text when that compiles to the same shader.
    last: Option<Arc<ModelPipeline>>,
    /// The lifted pipeline of a recent shape, for edits that change only numbers.
    lifted: Option<Arc<ModelPipeline>>,
    /// The lifted model of the newest shape, to build when the thread is idle, and the settings to
    /// draw it once with.
    waiting: Option<(wgsl::ModelWgsl, Option<Settings>)>,
}

/// Compiles a job. A text whose shape has a lifted pipeline already is handed to `early` at once, on that
/// pipeline, before its own is built.
fn compile(
    job: &Job,
    gpu: Option<&Gpu>,
    shapes: &mut Shapes,
    early: &mut dyn FnMut(Outcome),
) -> Outcome {
    let start = Instant::now();
    let compiled = hyperfun::compile(
        &job.text,
        &Options {
            object: job.object.clone(),
        },
    );
    let mut diagnostics = compiled.diagnostics;
    let mut morph_slot = None;
    let program = compiled.program.map(|p| match &job.morph {
        Some(target) => {
            let m = morph::merge(&p, target);
            morph_slot = Some(m.t_slot);
            Arc::new(m.program)
        }
        None => Arc::new(p),
    });
    let outcome = |diagnostics, pipeline, provisional| Outcome {
        generation: job.generation,
        since: job.since,
        submitted: job.submitted,
        diagnostics,
        program: program.clone(),
        pipeline,
        compile_ms: start.elapsed().as_secs_f64() * 1e3,
        provisional,
        morph_slot,
    };
    let pipeline = match (&program, gpu) {
        (Some(p), Some(gpu)) => {
            let model = wgsl::generate(p);
            let r = match shapes.last.as_ref().filter(|l| l.same_shader(&model)) {
                Some(same) => Ok(same.clone()),
                None => {
                    let lifted = wgsl::generate_lifted(p);
                    match (&lifted, &shapes.lifted) {
                        (Some(l), Some(shape)) if shape.same_shader(l) => {
                            if let Ok(quick) = gpu.with_constants(shape, l) {
                                early(outcome(
                                    diagnostics.clone(),
                                    Some(Ok(Arc::new(quick))),
                                    true,
                                ));
                            }
                        }
                        _ => shapes.waiting = lifted.map(|l| (l, job.warm.clone())),
                    }
                    gpu.pipeline(&model).map(Arc::new)
                }
            };
            if let Err(RenderError::Shader(d)) = &r {
                diagnostics.push((**d).clone());
            }
            if let Ok(p) = &r {
                shapes.last = Some(p.clone());
            }
            Some(r)
        }
        _ => None,
    };
    outcome(diagnostics, pipeline, false)
}

/// Builds a lifted model's pipeline and draws with it once (with the first pane's settings), so that a
/// driver that compiles on first use (lavapipe) has done so before an edit waits for it.
fn warm(
    gpu: &Gpu,
    model: &wgsl::ModelWgsl,
    settings: Option<&Settings>,
) -> Result<ModelPipeline, RenderError> {
    let p = gpu.pipeline(model)?;
    if let Some(s) = settings {
        gpu.render(&p, s, 1)?;
    }
    Ok(p)
}

/// What the viewport shows: the newest good outcome, kept while later ones fail.
#[derive(Debug, Default)]
pub struct LastGood {
    pub good: Option<Outcome>,
    /// Diagnostics of the newest outcome, good or not.
    pub diagnostics: Vec<Diagnostic>,
    pub newest: u64,
}

impl LastGood {
    /// Takes an outcome; returns whether the picture must be redrawn with a new program.
    pub fn accept(&mut self, o: Outcome) -> bool {
        if o.generation < self.newest {
            return false;
        }
        self.newest = o.generation;
        self.diagnostics = o.diagnostics.clone();
        if o.is_good() {
            self.good = Some(o);
            true
        } else {
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "m(x[3], a[1]) { m = 1 - x[1]*x[1] - x[2]*x[2] - x[3]*x[3]; }";

    #[test]
    fn a_failed_compile_keeps_the_last_good_program() {
        let mut c = Compiler::spawn(None, None).unwrap();
        let mut shown = LastGood::default();
        let g1 = c.submit(GOOD, None, Instant::now(), None, None);
        assert!(shown.accept(c.outcomes.recv().unwrap()));
        assert_eq!(shown.good.as_ref().unwrap().generation, g1);
        c.submit("m(x[3], a[1]) { m = ; }", None, Instant::now(), None, None);
        assert!(!shown.accept(c.outcomes.recv().unwrap()));
        assert_eq!(
            shown.good.as_ref().unwrap().generation,
            g1,
            "the old program stays"
        );
        assert_eq!(shown.diagnostics.len(), 1);
        let g3 = c.submit(GOOD, None, Instant::now(), None, None);
        assert!(shown.accept(c.outcomes.recv().unwrap()));
        assert_eq!(shown.good.as_ref().unwrap().generation, g3);
        assert!(shown.diagnostics.is_empty());
    }

    #[test]
    fn a_burst_of_jobs_ends_with_the_newest() {
        let mut c = Compiler::spawn(None, None).unwrap();
        let mut last = 0;
        for i in 0..20 {
            last = c.submit(
                &GOOD.replace("1 -", &format!("{i} -")),
                None,
                Instant::now(),
                None,
                None,
            );
        }
        let mut seen = Vec::new();
        while let Ok(o) = c.outcomes.recv_timeout(std::time::Duration::from_secs(5)) {
            seen.push(o.generation);
            if o.generation == last {
                break;
            }
        }
        assert_eq!(seen.last(), Some(&last));
        assert!(seen.windows(2).all(|w| w[0] < w[1]), "{seen:?}");
    }
}
