//! Watching a model file: file-system events in, the file's new content out.
//!
//! The watch is on the file's parent directory, not on the file: editors that save by writing a temporary
//! file and renaming it over the original (vim, VS Code, JetBrains), `sed -i`, and delete-then-recreate all
//! replace the file's inode, which a watch on the file itself would lose. notify-debouncer-full merges the
//! burst of events one save makes; this module then reads the file and sends its content only when it
//! differs from the last content sent, so a burst of saves compiles the final content once more at most,
//! and our own saves ([`Watcher::expect`]) never come back as a reload.

use notify_debouncer_full::notify::{RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{new_debouncer, DebounceEventResult, Debouncer, RecommendedCache};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};
use std::sync::{Arc, Mutex};
use std::time::Duration;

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

/// How long the debouncer gathers the events of one save.
pub const DEBOUNCE: Duration = Duration::from_millis(15);

/// A file counts as written once two reads this far apart agree.
const STABLE: Duration = Duration::from_millis(15);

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
        let mut debouncer = new_debouncer(DEBOUNCE, None, move |res: DebounceEventResult| {
            let Ok(events) = res else { return };
            let ours = events.iter().any(|e| {
                e.paths
                    .iter()
                    .any(|p| p.file_name().map(|n| n.to_os_string()) == name)
            });
            if !ours {
                return;
            }
            let at = events
                .iter()
                .map(|e| e.time)
                .min()
                .unwrap_or_else(std::time::Instant::now);
            // Wait until the file stops changing: a burst of saves, or an editor's truncate-then-write, then
            // yields its final content only, instead of every half-written state.
            let mut bytes = std::fs::read(&file);
            for _ in 0..50 {
                std::thread::sleep(STABLE);
                let again = std::fs::read(&file);
                let same = match (&bytes, &again) {
                    (Ok(a), Ok(b)) => a == b,
                    (Err(a), Err(b)) => a.kind() == b.kind(),
                    _ => false,
                };
                bytes = again;
                if same {
                    break;
                }
            }
            let event = match bytes {
                Ok(bytes) => match String::from_utf8(bytes) {
                    Ok(text) => {
                        let mut last = shared.lock().unwrap_or_else(|e| e.into_inner());
                        if last.as_deref() == Some(text.as_str()) {
                            return;
                        }
                        *last = Some(text.clone());
                        FileEvent::Changed(text)
                    }
                    Err(_) => FileEvent::Unreadable("the file is not UTF-8 text".into()),
                },
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    let mut last = shared.lock().unwrap_or_else(|e| e.into_inner());
                    if last.is_none() {
                        return;
                    }
                    *last = None;
                    FileEvent::Removed
                }
                Err(e) => FileEvent::Unreadable(e.to_string()),
            };
            let _ = tx.send(Seen { event, at });
            if let Some(w) = &wake {
                w();
            }
        })
        .map_err(|source| WatchError::Notify {
            path: path.clone(),
            source,
        })?;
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
