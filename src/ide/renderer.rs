//! The render stage of the IDE: pane renders on the `hypercast-render` thread, so that the UI never waits
//! for the GPU, for exact mode's CPU roots, or for a driver's shader compile.
//!
//! Requests pile up faster than they render while the user drags; only each pane's newest request is
//! drawn, the older ones are skipped. Results carry their request's id, so the UI can tell which is
//! newest.

use super::compile::Waker;
use crate::ir::Program;
use crate::render::{Frame, Gpu, ModelPipeline};
use crate::scene::{Mode, Settings};
use crate::shot::{self, ShotError};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::time::Instant;

/// One pane to draw.
#[derive(Debug)]
pub struct Request {
    pub id: u64,
    pub pane: usize,
    pub mode: Mode,
    pub settings: Settings,
    pub program: Arc<Program>,
    pub pipeline: Arc<ModelPipeline>,
    /// A frame of the same pipeline, mode and geometry to shade again rather than trace again (a new
    /// look: lights, material, background).
    pub reshade: Option<Frame>,
}

/// What drawing a request gave.
#[derive(Debug)]
pub struct Done {
    pub id: u64,
    pub pane: usize,
    pub result: Result<shot::Pane, ShotError>,
    /// The pipeline it was drawn with.
    pub pipeline: Arc<ModelPipeline>,
    /// From taking the request to the finished frame (including any shader compile).
    pub ms: f64,
}

/// Runs one request's render, and turns a panic in it into that request's error: the thread goes on
/// with the next request, and the pane says what went wrong instead of no longer updating.
fn guarded(
    render: impl FnOnce() -> Result<shot::Pane, ShotError>,
) -> Result<shot::Pane, ShotError> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(render)).unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "no message".into());
        Err(ShotError::Render(crate::render::RenderError::Gpu(format!(
            "the renderer failed on this frame ({what}); this is a bug in hypercast"
        ))))
    })
}

/// The nice value of the IDE's workers: on a software adapter they share two cores with the window's
/// paint, and a keystroke's frame must not wait for a render's or a compile's time slice.
#[cfg(target_os = "linux")]
const BACKGROUND_NICE: i32 = 10;

/// Gives the calling thread a lower CPU priority than the UI's. Linux keeps the nice value per thread and
/// passes it on to the threads a thread starts, so a device opened afterwards renders on driver threads
/// (lavapipe's queue and its shader compiles, llvmpipe's rasterizers) that yield to the window's. Where
/// the nice value is per process (other systems) or the call is refused, nothing changes.
pub fn in_background() {
    #[cfg(target_os = "linux")]
    let _ = rustix::process::setpriority_process(Some(rustix::thread::gettid()), BACKGROUND_NICE);
}

/// The handle to the render thread. Dropping it ends the thread.
#[derive(Debug)]
pub struct Renderer {
    requests: Sender<Request>,
    pub done: Receiver<Done>,
    next: u64,
    /// Last, so that the request sender drops first and the thread ends after its current request.
    _thread: Joined,
}

/// A worker thread that is waited for when its handle drops (the last field of the handle, after the
/// channel that ends it): a driver still compiling for the thread when the process exits crashes in its
/// exit handlers (lavapipe's LLVM, one run in three of the IDE tests).
#[derive(Debug)]
pub struct Joined(pub Option<std::thread::JoinHandle<()>>);

impl Drop for Joined {
    fn drop(&mut self) {
        if let Some(t) = self.0.take() {
            let _ = t.join();
        }
    }
}

impl Renderer {
    pub fn spawn(gpu: Arc<Gpu>, wake: Option<Waker>) -> std::io::Result<Renderer> {
        let (requests, rx) = channel::<Request>();
        let (tx, done) = channel();
        let thread = std::thread::Builder::new()
            .name("hypercast-render".into())
            .spawn(move || {
                in_background();
                while let Ok(first) = rx.recv() {
                    // Keep each pane's newest request, in the order the panes were asked for.
                    let mut batch = vec![first];
                    while let Ok(r) = rx.try_recv() {
                        match batch.iter_mut().find(|b| b.pane == r.pane) {
                            Some(old) => *old = r,
                            None => batch.push(r),
                        }
                    }
                    for r in batch {
                        let start = Instant::now();
                        let result = guarded(|| match r.reshade {
                            Some(f) => gpu
                                .reshade(f, &r.settings)
                                .map(|frame| shot::Pane {
                                    mode: r.mode,
                                    frame,
                                    cpu_roots_ms: None,
                                })
                                .map_err(ShotError::from),
                            None => shot::render_mode(
                                &gpu,
                                &r.pipeline,
                                &r.program,
                                &r.settings,
                                r.mode,
                                1,
                            ),
                        });
                        let done = Done {
                            id: r.id,
                            pane: r.pane,
                            result,
                            pipeline: r.pipeline,
                            ms: start.elapsed().as_secs_f64() * 1e3,
                        };
                        if tx.send(done).is_err() {
                            return;
                        }
                        if let Some(w) = &wake {
                            w();
                        }
                    }
                }
            })?;
        Ok(Renderer {
            requests,
            done,
            next: 0,
            _thread: Joined(Some(thread)),
        })
    }

    /// The id of the newest request so far.
    pub fn last_id(&self) -> u64 {
        self.next
    }

    /// Queues a render; returns its id. Ids increase, so a larger one is a newer request.
    pub fn request(
        &mut self,
        pane: usize,
        mode: Mode,
        settings: Settings,
        program: Arc<Program>,
        pipeline: Arc<ModelPipeline>,
        reshade: Option<Frame>,
    ) -> u64 {
        self.next += 1;
        let _ = self.requests.send(Request {
            id: self.next,
            pane,
            mode,
            settings,
            program,
            pipeline,
            reshade,
        });
        self.next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_in_a_render_is_that_renders_error() {
        let e = guarded(|| panic!("min > max")).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("min > max"), "{text}");
        assert!(text.contains("renderer failed"), "{text}");
        let formatted = guarded(|| panic!("{} rows", 4)).unwrap_err().to_string();
        assert!(formatted.contains("4 rows"), "{formatted}");
    }
}
