//! The latency of hot swaps: from a change (a file write or the keystroke before the typing pause) to the
//! first frame of the new program on screen, with the time of each stage, so the log says where it goes.

use std::time::Instant;

/// One hot swap on its way to the screen, and the last one's latency.
#[derive(Clone, Copy, Debug, Default)]
pub struct Latency {
    swap: Option<Swap>,
    /// The last hot swap's whole latency in ms.
    pub last_ms: Option<f64>,
}

/// One hot swap on its way to the screen, with the times of its stages, so that the log says where the
/// latency goes.
#[derive(Clone, Copy, Debug)]
struct Swap {
    /// The change: the first file-system event of a write, or the keystroke before the typing pause.
    change: Instant,
    /// When the UI queued the text for the compile thread.
    submitted: Instant,
    compile_ms: f64,
    /// The first render request that draws the new program.
    first: Option<u64>,
    /// Whether the UI already waited for that request's frame, or is not to wait for it.
    waited: bool,
    /// When that frame came back, how long it took to draw, and its pane.
    drawn: Option<(Instant, f64, usize)>,
}

impl Swap {
    /// The whole latency in ms, from the change until the first frame (`drawn`, its draw time and pane)
    /// was `shown`, and its stages in words.
    fn report(
        &self,
        (drawn, draw_ms, pane): (Instant, f64, usize),
        shown: Instant,
    ) -> (f64, String) {
        let ms = |a: Instant, b: Instant| b.saturating_duration_since(a).as_secs_f64() * 1e3;
        let total = ms(self.change, shown);
        let notice = ms(self.change, self.submitted);
        let painted = ms(drawn, shown);
        let queued = total - notice - self.compile_ms - draw_ms - painted;
        (
            total,
            format!(
                "noticing {notice:.1} ms, compiling {:.1} ms, drawing pane {} {draw_ms:.1} ms, painting \
                 {painted:.1} ms, between the threads {queued:.1} ms",
                self.compile_ms,
                pane + 1
            ),
        )
    }
}

impl Latency {
    /// A new program was accepted: its swap starts. With `wait`, the UI waits once for its first frame.
    pub fn start(&mut self, change: Instant, submitted: Instant, compile_ms: f64, wait: bool) {
        self.swap = Some(Swap {
            change,
            submitted,
            compile_ms,
            first: None,
            waited: !wait,
            drawn: None,
        });
    }

    /// A render request went out; the first after the start draws the new program.
    pub fn asked(&mut self, id: u64) {
        if let Some(s) = &mut self.swap {
            s.first.get_or_insert(id);
        }
    }

    /// The request the UI should wait for (once per swap, bounded by the caller): painting the old frame
    /// meanwhile would only compete with the render for the CPU on a software adapter.
    pub fn wait_for(&mut self) -> Option<u64> {
        let s = self.swap.as_mut().filter(|s| !s.waited)?;
        s.waited = true;
        s.first
    }

    /// A frame came back; the swap's first new one is kept for the report.
    pub fn drawn(&mut self, id: u64, draw_ms: f64, pane: usize) {
        if let Some(s) = &mut self.swap {
            if s.drawn.is_none() && s.first.is_some_and(|first| id >= first) {
                s.drawn = Some((Instant::now(), draw_ms, pane));
            }
        }
    }

    /// Once the first new frame was painted (`shown`, the next tick): the swap's latency in ms and its
    /// stages in words. The swap ends.
    pub fn report(&mut self, shown: Instant) -> Option<(f64, String)> {
        let s = self.swap?;
        let drawn = s.drawn?;
        self.swap = None;
        let (ms, stages) = s.report(drawn, shown);
        self.last_ms = Some(ms);
        Some((ms, stages))
    }
}
