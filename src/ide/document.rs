//! The model being edited: the editor's buffer beside what is on disk, so that no edit is ever lost.
//!
//! A change on disk reloads a clean buffer silently; with unsaved edits it becomes a [`Conflict`] that holds
//! both versions until the user keeps theirs, takes the file's, or looks at the difference.

use std::path::{Path, PathBuf};

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Conflict {
    /// What the file holds now.
    pub theirs: String,
}

/// What a change on disk did to the document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum External {
    /// Nothing: the file holds what we already have.
    Same,
    /// The buffer was clean and now holds the file's text.
    Reloaded,
    /// The buffer has unsaved edits; both versions are kept until [`Document::resolve`].
    Conflict,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    KeepMine,
    LoadTheirs,
}

#[derive(Clone, Debug)]
pub struct Document {
    pub path: Option<PathBuf>,
    buffer: String,
    /// The file's text as last read or written by us.
    disk: Option<String>,
    pub conflict: Option<Conflict>,
}

impl Document {
    /// A document not backed by a file (a bundled example). It counts as modified once edited.
    pub fn scratch(text: &str) -> Document {
        Document {
            path: None,
            buffer: text.to_string(),
            disk: Some(text.to_string()),
            conflict: None,
        }
    }

    pub fn open(path: &Path) -> std::io::Result<Document> {
        let text = std::fs::read_to_string(path)?;
        Ok(Document {
            path: Some(path.to_path_buf()),
            buffer: text.clone(),
            disk: Some(text),
            conflict: None,
        })
    }

    pub fn text(&self) -> &str {
        &self.buffer
    }

    /// Whether the buffer holds edits the file does not.
    pub fn dirty(&self) -> bool {
        self.disk.as_deref() != Some(self.buffer.as_str())
    }

    pub fn edit(&mut self, text: &str) {
        self.buffer = text.to_string();
    }

    /// A change on disk.
    pub fn external(&mut self, theirs: &str) -> External {
        if self.disk.as_deref() == Some(theirs) || self.buffer == theirs {
            self.disk = Some(theirs.to_string());
            if self.conflict.as_ref().is_some_and(|c| c.theirs == theirs) || self.buffer == theirs {
                self.conflict = None;
            }
            return External::Same;
        }
        if !self.dirty() {
            self.buffer = theirs.to_string();
            self.disk = Some(theirs.to_string());
            return External::Reloaded;
        }
        self.disk = Some(theirs.to_string());
        self.conflict = Some(Conflict {
            theirs: theirs.to_string(),
        });
        External::Conflict
    }

    pub fn resolve(&mut self, r: Resolution) {
        if let Some(c) = self.conflict.take() {
            if r == Resolution::LoadTheirs {
                self.buffer = c.theirs;
            }
        }
    }

    /// The buffer's text, to be written to the file; the caller writes it (and tells the watcher first).
    /// After a successful write, call [`Document::saved`].
    pub fn saved(&mut self, text: &str) {
        self.disk = Some(text.to_string());
        self.conflict = None;
    }

    /// Writes the buffer to `path`, which becomes the document's file.
    pub fn save_as(&mut self, path: &Path) -> std::io::Result<()> {
        let text = self.buffer.clone();
        std::fs::write(path, &text)?;
        self.path = Some(path.to_path_buf());
        self.saved(&text);
        Ok(())
    }

    /// Saves the buffer to its file.
    pub fn save(&mut self) -> std::io::Result<()> {
        let Some(path) = &self.path else {
            return Err(std::io::Error::other(
                "this model has no file yet: use Save As",
            ));
        };
        let text = self.buffer.clone();
        std::fs::write(path, &text)?;
        self.saved(&text);
        Ok(())
    }
}

/// A line diff of two texts, `-` for lines only in `mine`, `+` for lines only in `theirs`.
pub fn diff(mine: &str, theirs: &str) -> String {
    let a: Vec<&str> = mine.lines().collect();
    let b: Vec<&str> = theirs.lines().collect();
    // Longest common subsequence by dynamic programming: model files are small.
    let (n, m) = (a.len(), b.len());
    let mut lcs = vec![vec![0u32; m + 1]; n + 1];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            lcs[i][j] = if a[i] == b[j] {
                lcs[i + 1][j + 1] + 1
            } else {
                lcs[i + 1][j].max(lcs[i][j + 1])
            };
        }
    }
    let (mut i, mut j) = (0, 0);
    let mut out = String::new();
    while i < n || j < m {
        if i < n && j < m && a[i] == b[j] {
            out.push_str(&format!("  {}\n", a[i]));
            i += 1;
            j += 1;
        } else if i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1]) {
            out.push_str(&format!("- {}\n", a[i]));
            i += 1;
        } else {
            out.push_str(&format!("+ {}\n", b[j]));
            j += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dirty_buffer_and_an_external_change_lose_nothing() {
        let dir = std::env::temp_dir().join(format!("hypercast-doc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("m.hf");
        std::fs::write(&path, "one\n").unwrap();
        let mut d = Document::open(&path).unwrap();
        assert!(!d.dirty());
        // A clean buffer follows the file.
        assert_eq!(d.external("two\n"), External::Reloaded);
        assert_eq!(d.text(), "two\n");
        // With unsaved edits, both versions are kept.
        d.edit("mine\n");
        assert_eq!(d.external("theirs\n"), External::Conflict);
        assert_eq!(d.text(), "mine\n");
        assert_eq!(d.conflict.as_ref().unwrap().theirs, "theirs\n");
        assert_eq!(diff(d.text(), "theirs\n"), "- mine\n+ theirs\n");
        d.resolve(Resolution::KeepMine);
        assert_eq!(d.text(), "mine\n");
        assert!(d.dirty(), "keeping mine keeps it unsaved");
        d.save().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "mine\n");
        assert!(!d.dirty());
        // Taking theirs replaces the buffer.
        d.edit("edited\n");
        assert_eq!(d.external("other\n"), External::Conflict);
        d.resolve(Resolution::LoadTheirs);
        assert_eq!(d.text(), "other\n");
        assert!(!d.dirty());
    }

    #[test]
    fn diff_marks_changed_lines() {
        assert_eq!(diff("a\nb\nc\n", "a\nx\nc\n"), "  a\n- b\n+ x\n  c\n");
    }
}
