//! Watching a model file: file-system events in, the file's new content out.
//!
//! The watch is on the file's parent directory, not on the file: editors that save by writing a temporary
//! file and renaming it over the original (vim, VS Code, JetBrains), `sed -i`, and delete-then-recreate all
//! replace the file's inode, which a watch on the file itself would lose. notify-debouncer-full merges the
//! events one save makes; a thread of ours reads the file once no event has touched it for [`STABLE`] and
//! sends its content only when it differs from the last content sent, so a burst of saves (or a
//! truncate-then-write) yields its final content only, and our own saves ([`Watcher::expect`]) never come
//! back as a reload.

use notify_debouncer_full::notify::event::{EventKind, EventKindMask, ModifyKind};
use notify_debouncer_full::notify::{self, RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{
    new_debouncer_opt, Config, DebounceEventResult, Debouncer, RecommendedCache,
};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// An event with the time of the first file-system event behind it (the write, before the debouncer
/// waited), from which the IDE measures its hot-swap latency.
#[derive(Clone, Debug)]
pub struct Seen {
    pub event: FileEvent,
    pub at: std::time::Instant,
}

/// What happened to the watched file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileEvent {
    /// The file now holds this text (different from the last text reported or expected).
    Changed(String),
    /// The file is gone (and has not come back within the debounce window).
    Removed,
    /// The file is not UTF-8 text, or could not be read.
    Unreadable(String),
}

#[derive(Debug, thiserror::Error)]
pub enum WatchError {
    #[error("can't watch `{path}`: {source}")]
    Notify {
        path: PathBuf,
        source: notify_debouncer_full::notify::Error,
    },
    #[error("can't start the watcher's thread: {source}")]
    Thread { source: std::io::Error },
}

/// A live watch; dropping it stops watching.
pub struct Watcher {
    _debouncer: Debouncer<RecommendedWatcher, RecommendedCache>,
    last: Arc<Mutex<Option<String>>>,
    pub events: Receiver<Seen>,
}

impl std::fmt::Debug for Watcher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Watcher").finish_non_exhaustive()
    }
}

/// How long the debouncer gathers the events of one save (one save's events come within microseconds),
/// and how often it looks. It sleeps on a condition variable while nothing happens, so the short tick
/// costs nothing while idle.
pub const DEBOUNCE: Duration = Duration::from_millis(2);
const TICK: Duration = Duration::from_millis(1);

/// A file counts as written once no event has touched it for this long: longer than the gap between the
/// saves of a burst (an editor's autosave, a script), so that a burst yields its final content only. This
/// is most of the time between a write and its reload.
pub const STABLE: Duration = Duration::from_millis(15);

/// How long a writer that changed the file but has not closed it yet gets to finish: reading in between
/// would catch a truncated or half-written file.
const OPEN_WAIT: Duration = Duration::from_millis(250);

/// One batch of our file's events: when the first happened, and whether a writer may still be writing
/// (the last event changed data and no close-after-write followed).
struct Touch {
    at: Instant,
    writing: bool,
}

impl Watcher {
    /// Watches `path` (which need not exist yet). `initial` is the content already loaded, which is not
    /// reported again.
    pub fn new(path: &Path, initial: Option<String>) -> Result<Watcher, WatchError> {
        Watcher::with_waker(path, initial, None)
    }

    /// Like [`Watcher::new`]; `wake` is called after each event is sent.
    pub fn with_waker(
        path: &Path,
        initial: Option<String>,
        wake: Option<super::compile::Waker>,
    ) -> Result<Watcher, WatchError> {
        let path = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        let dir = path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        let name = path.file_name().map(|n| n.to_os_string());
        let last = Arc::new(Mutex::new(initial));
        let (tx, rx) = channel();
        let shared = Arc::clone(&last);
        let file = path.clone();
        // The debouncer's handler only notes when our file was touched; a thread of ours reads the file
        // once it has been quiet for STABLE, so that a burst of saves, or an editor's truncate-then-write,
        // yields the final content only.
        let (touched, touches) = channel::<Touch>();
        let handler = move |res: DebounceEventResult| {
            let Ok(events) = res else { return };
            let ours: Vec<_> = events
                .iter()
                .filter(|e| {
                    e.paths
                        .iter()
                        .any(|p| p.file_name().map(|n| n.to_os_string()) == name)
                })
                .collect();
            let (Some(at), Some(last)) = (ours.iter().map(|e| e.time).min(), ours.last()) else {
                return;
            };
            let writing = matches!(
                last.kind,
                EventKind::Create(_) | EventKind::Modify(ModifyKind::Data(_) | ModifyKind::Any)
            );
            let _ = touched.send(Touch { at, writing });
        };
        // Close-after-write events too: they tell when a writer is done.
        let config = Config::default()
            .with_timeout(DEBOUNCE)
            .with_tick_rate(TICK)
            .with_notify_config(
                notify::Config::default()
                    .with_event_kinds(EventKindMask::CORE | EventKindMask::ACCESS_CLOSE),
            );
        let mut debouncer =
            new_debouncer_opt(config, handler, RecommendedCache::new()).map_err(|source| {
                WatchError::Notify {
                    path: path.clone(),
                    source,
                }
            })?;
        std::thread::Builder::new()
            .name("hypercast-watch".into())
            .spawn(move || {
                // Ends when the debouncer (and with it the sending side) is dropped.
                while let Ok(first) = touches.recv() {
                    let (mut at, mut writing) = (first.at, first.writing);
                    loop {
                        let quiet = if writing { OPEN_WAIT } else { STABLE };
                        match touches.recv_timeout(quiet) {
                            Ok(t) => {
                                at = at.min(t.at);
                                writing = t.writing;
                            }
                            Err(RecvTimeoutError::Timeout) => break,
                            Err(RecvTimeoutError::Disconnected) => return,
                        }
                    }
                    let Some(event) = read(&file, &shared) else {
                        continue;
                    };
                    if tx.send(Seen { event, at }).is_err() {
                        return;
                    }
                    if let Some(w) = &wake {
                        w();
                    }
                }
            })
            .map_err(|source| WatchError::Thread { source })?;
        debouncer
            .watch(&dir, RecursiveMode::NonRecursive)
            .map_err(|source| WatchError::Notify {
                path: dir.clone(),
                source,
            })?;
        Ok(Watcher {
            _debouncer: debouncer,
            last,
            events: rx,
        })
    }

    /// Tells the watcher that we are about to write `content` ourselves, so that the write is not
    /// reported back as a change.
    pub fn expect(&self, content: &str) {
        *self.last.lock().unwrap_or_else(|e| e.into_inner()) = Some(content.to_string());
    }
}

/// The file's content as an event, or `None` when it is what was last reported (or expected).
fn read(file: &Path, last: &Mutex<Option<String>>) -> Option<FileEvent> {
    let mut last = last.lock().unwrap_or_else(|e| e.into_inner());
    Some(match std::fs::read(file) {
        Ok(bytes) => match String::from_utf8(bytes) {
            Ok(text) => {
                if last.as_deref() == Some(text.as_str()) {
                    return None;
                }
                *last = Some(text.clone());
                FileEvent::Changed(text)
            }
            Err(_) => FileEvent::Unreadable("the file is not UTF-8 text".into()),
        },
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            last.take()?;
            FileEvent::Removed
        }
        Err(e) => FileEvent::Unreadable(e.to_string()),
    })
}
