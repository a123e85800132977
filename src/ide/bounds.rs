//! The model's bounds for the IDE, computed off the UI thread (the `hypercast-bounds` thread) with the
//! interval evaluator, once per program and `a` values, and cached by their hash.
//!
//! The IDE frames a model by them when it is opened and on F (fit), never on its own after an edit: the
//! view must not jump while the user types.

use super::compile::Waker;
use crate::eval::bounds;
use crate::ir::Program;
use crate::scene::Aabb;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;

/// A model's bounds, and the distance of the default view that fits the model in them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framed {
    pub bbox: Aabb,
    pub distance: f64,
}

/// A program and `a` values, as the cache knows them.
pub type Key = u64;

/// The cache key of a program with its `a` values: its stable text form, its folds' tables (which the
/// text form only sizes) and the values' bits.
pub fn key(program: &Program, params: &[f64]) -> Key {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    program.dump().hash(&mut h);
    for t in program.objects.iter().flat_map(|o| &o.tables) {
        for v in &t.data {
            v.to_bits().hash(&mut h);
        }
    }
    for p in params {
        p.to_bits().hash(&mut h);
    }
    h.finish()
}

#[derive(Debug)]
struct Job {
    key: Key,
    program: Arc<Program>,
    params: Vec<f64>,
}

/// The bounds thread and what it found so far.
#[derive(Debug)]
pub struct Bounds {
    jobs: Sender<Job>,
    done: Receiver<(Key, Option<Framed>)>,
    /// Bounds by key: `None` where the intervals find no solid in hfp's box.
    cache: HashMap<Key, Option<Framed>>,
    asked: Option<Key>,
}

impl Bounds {
    pub fn spawn(wake: Option<Waker>) -> std::io::Result<Bounds> {
        let (jobs, rx) = channel::<Job>();
        let (tx, done) = channel();
        std::thread::Builder::new()
            .name("hypercast-bounds".into())
            .spawn(move || {
                while let Ok(mut job) = rx.recv() {
                    // Only the newest request matters.
                    while let Ok(newer) = rx.try_recv() {
                        job = newer;
                    }
                    let b = bounds::of(&job.program, &job.params, &Aabb::default()).map(|b| {
                        let c = bounds::framing(&job.program, &job.params, &b);
                        Framed {
                            bbox: b,
                            distance: (c.eye - c.target).length(),
                        }
                    });
                    if tx.send((job.key, b)).is_err() {
                        break;
                    }
                    if let Some(w) = &wake {
                        w();
                    }
                }
            })?;
        Ok(Bounds {
            jobs,
            done,
            cache: HashMap::new(),
            asked: None,
        })
    }

    /// The bounds of `program` with `params` if known; else they are asked for, and `None` until a
    /// later call after the thread is done (the UI is woken then).
    pub fn get(&mut self, program: &Arc<Program>, params: &[f64]) -> Option<Option<Framed>> {
        self.collect();
        let k = key(program, params);
        if let Some(b) = self.cache.get(&k) {
            return Some(*b);
        }
        if self.asked != Some(k) {
            self.asked = Some(k);
            let _ = self.jobs.send(Job {
                key: k,
                program: program.clone(),
                params: params.to_vec(),
            });
        }
        None
    }

    /// Takes what the thread found.
    pub fn collect(&mut self) {
        for (k, b) in self.done.try_iter() {
            self.cache.insert(k, b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hyperfun::{compile, Options};
    use std::time::{Duration, Instant};

    #[test]
    fn bounds_come_from_the_thread_and_then_from_the_cache() {
        let text = "m(x[3], a[1]) { array c[3]; c = [1, 0, 0]; m = hfSphere(x, c, 0.5); }";
        let p = Arc::new(compile(text, &Options::default()).program.unwrap());
        let mut b = Bounds::spawn(None).unwrap();
        assert_eq!(b.get(&p, &[]), None, "asked, not known yet");
        let start = Instant::now();
        let got = loop {
            if let Some(got) = b.get(&p, &[]) {
                break got;
            }
            assert!(start.elapsed() < Duration::from_secs(30));
            std::thread::sleep(Duration::from_millis(5));
        };
        let got = got.expect("a sphere has bounds").bbox;
        assert!(
            (got.min.x - 0.5).abs() < 0.05 && (got.max.x - 1.5).abs() < 0.05,
            "{got:?}"
        );
        // Other `a` values are another key.
        assert_ne!(key(&p, &[]), key(&p, &[1.0]));
    }
}
