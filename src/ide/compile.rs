//! The compile stage of live reload: model texts in, checked programs and GPU pipelines out, off the UI
//! thread.
//!
//! Jobs queue up faster than they compile when a user types or an editor saves in bursts; only the newest
//! queued job is compiled, the others are skipped. A failed compile produces diagnostics and no pipeline:
//! the consumer ([`LastGood`]) keeps showing the previous good one.

use crate::codegen::wgsl;
use crate::hyperfun::{self, diag::Diagnostic, Options};
use crate::ir::Program;
use crate::render::{Gpu, ModelPipeline, RenderError};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::time::Instant;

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
}

impl Compiler {
    /// Starts the compile thread. `wake` is called after each outcome is sent (the UI requests a repaint
    /// there, so that it doesn't have to poll).
    pub fn spawn(gpu: Option<Arc<Gpu>>, wake: Option<Waker>) -> std::io::Result<Compiler> {
        let (jobs, job_rx) = channel::<Job>();
        let (out_tx, outcomes) = channel();
        std::thread::Builder::new()
            .name("hypercast-compile".into())
            .spawn(move || {
                // The last pipeline built, kept for the next text when that compiles to the same shader.
                let mut last: Option<Arc<ModelPipeline>> = None;
                while let Ok(mut job) = job_rx.recv() {
                    // Skip to the newest job: older texts are already out of date.
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let outcome = compile(&job, gpu.as_deref(), last.as_ref());
                    if let Some(Ok(p)) = &outcome.pipeline {
                        last = Some(p.clone());
                    }
                    if out_tx.send(outcome).is_err() {
                        return;
                    }
                    if let Some(w) = &wake {
                        w();
                    }
                }
            })?;
        Ok(Compiler {
            jobs,
            outcomes,
            next: 0,
        })
    }

    /// Queues a text; returns its generation.
    pub fn submit(&mut self, text: &str, object: Option<String>, since: Instant) -> u64 {
        self.next += 1;
        let _ = self.jobs.send(Job {
            generation: self.next,
            text: text.to_string(),
            object,
            since,
            submitted: Instant::now(),
        });
        self.next
    }
}

/// Compiles a job; `last` is the previous pipeline, kept when the new WGSL is the same text.
pub fn compile(job: &Job, gpu: Option<&Gpu>, last: Option<&Arc<ModelPipeline>>) -> Outcome {
    let start = Instant::now();
    let compiled = hyperfun::compile(
        &job.text,
        &Options {
            object: job.object.clone(),
        },
    );
    let mut diagnostics = compiled.diagnostics;
    let pipeline = match (&compiled.program, gpu) {
        (Some(p), Some(gpu)) => {
            let model = wgsl::generate(p);
            let r = match last.filter(|l| l.same_shader(&model)) {
                Some(same) => Ok(same.clone()),
                None => gpu.pipeline(&model).map(Arc::new),
            };
            if let Err(RenderError::Shader(d)) = &r {
                diagnostics.push((**d).clone());
            }
            Some(r)
        }
        _ => None,
    };
    Outcome {
        generation: job.generation,
        since: job.since,
        submitted: job.submitted,
        diagnostics,
        program: compiled.program.map(Arc::new),
        pipeline,
        compile_ms: start.elapsed().as_secs_f64() * 1e3,
    }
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
        let g1 = c.submit(GOOD, None, Instant::now());
        assert!(shown.accept(c.outcomes.recv().unwrap()));
        assert_eq!(shown.good.as_ref().unwrap().generation, g1);
        c.submit("m(x[3], a[1]) { m = ; }", None, Instant::now());
        assert!(!shown.accept(c.outcomes.recv().unwrap()));
        assert_eq!(
            shown.good.as_ref().unwrap().generation,
            g1,
            "the old program stays"
        );
        assert_eq!(shown.diagnostics.len(), 1);
        let g3 = c.submit(GOOD, None, Instant::now());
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
