//! User diagnostics: data in, text out. Shared by the front end and every backend, so it lives outside
//! `hyperfun`.
//!
//! Every stage of the front end reports problems as [`Diagnostic`] values with byte [`Span`]s. Nothing here
//! knows about terminals or widgets: the CLI renders diagnostics with codespan-reporting
//! ([`render`]), the IDE draws squiggles from the same spans. [`LineIndex`] is the one place where byte
//! offsets become 1-based lines and character columns.

pub use crate::span::Span;
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    Warning,
    Error,
}

/// One problem in a model, with where it is and, where it helps, how to fix it.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
    pub span: Span,
    /// Secondary spans with their own short messages ("first defined here").
    pub labels: Vec<(Span, String)>,
    pub hint: Option<String>,
    /// The message the original HyperFun interpreter prints at this position, when it reports one.
    /// Users who know the original tools recognise it, and tests check that our first error is where the
    /// original's is.
    pub original: Option<&'static str>,
}

impl Diagnostic {
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            span,
            labels: Vec::new(),
            hint: None,
            original: None,
        }
    }

    pub fn warning(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(span, message)
        }
    }

    pub fn with_hint(mut self, hint: impl Into<String>) -> Diagnostic {
        self.hint = Some(hint.into());
        self
    }

    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push((span, message.into()));
        self
    }

    pub fn with_original(mut self, original: &'static str) -> Diagnostic {
        self.original = Some(original);
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Sorts diagnostics into text order (errors before warnings at the same spot), so that the first error in
/// the list is the first error in the file, as the original interpreter reports it.
pub fn sort(diags: &mut [Diagnostic]) {
    diags.sort_by(|a, b| {
        (a.span.start, std::cmp::Reverse(a.severity))
            .cmp(&(b.span.start, std::cmp::Reverse(b.severity)))
    });
}

/// A 1-based line and a 1-based column counted in characters (a tab is one column), as the original
/// interpreter counts them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineCol {
    pub line: u32,
    pub col: u32,
}

impl fmt::Display for LineCol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.col)
    }
}

/// Byte offset to line and column conversion for one text.
#[derive(Clone, Debug)]
pub struct LineIndex {
    line_starts: Vec<u32>,
}

impl LineIndex {
    pub fn new(text: &str) -> LineIndex {
        let mut line_starts = vec![0];
        line_starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i as u32 + 1),
        );
        LineIndex { line_starts }
    }

    /// How many lines the text has (a text ending with a newline has an empty last line).
    pub fn lines(&self) -> u32 {
        self.line_starts.len() as u32
    }

    /// The byte offset where line `line` (from 1) starts; past the last line, where the last starts.
    pub fn line_start(&self, line: u32) -> u32 {
        let k = (line.max(1) as usize - 1).min(self.line_starts.len() - 1);
        self.line_starts[k]
    }

    pub fn line_col(&self, text: &str, offset: u32) -> LineCol {
        let offset = offset.min(text.len() as u32);
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line] as usize;
        // Offsets always sit on character boundaries (the lexer only splits there), but stay safe anyway.
        let end = (offset as usize).max(start);
        let col = text
            .get(start..end)
            .map_or(end - start, |s| s.chars().count());
        LineCol {
            line: line as u32 + 1,
            col: col as u32 + 1,
        }
    }
}

/// Renders diagnostics as plain text in the style of rustc (codespan-reporting), with the file name, line and
/// column of each, its source line, and its hint and original message as notes.
pub fn render(file_name: &str, text: &str, diags: &[Diagnostic]) -> String {
    use codespan_reporting::diagnostic::{Diagnostic as CsDiag, Label};
    use codespan_reporting::files::SimpleFile;
    use codespan_reporting::term;

    let file = SimpleFile::new(file_name, text);
    let config = term::Config::default();
    let mut out = String::new();
    for d in diags {
        let base = match d.severity {
            Severity::Error => CsDiag::error(),
            Severity::Warning => CsDiag::warning(),
        };
        let mut labels = vec![Label::primary((), d.span.range())];
        labels.extend(
            d.labels
                .iter()
                .map(|(s, m)| Label::secondary((), s.range()).with_message(m)),
        );
        let mut notes = Vec::new();
        if let Some(h) = &d.hint {
            notes.push(format!("hint: {h}"));
        }
        if let Some(o) = d.original {
            notes.push(format!("the original HyperFun interpreter says: {o}"));
        }
        let cs = base
            .with_message(&d.message)
            .with_labels(labels)
            .with_notes(notes);
        match term::emit_into_string(&config, &file, &cs) {
            Ok(s) => out.push_str(&s),
            // Only an out-of-range span can fail; fall back to the short form rather than losing the message.
            Err(_) => {
                let lc = LineIndex::new(text).line_col(text, d.span.start);
                out.push_str(&format!("{file_name}:{lc}: {}\n", d.message));
            }
        }
    }
    out
}

/// One line per diagnostic: `file:line:col: error: message`. Used by `hypercast check --short` and in logs.
pub fn render_short(file_name: &str, text: &str, diags: &[Diagnostic]) -> String {
    let index = LineIndex::new(text);
    let mut out = String::new();
    for d in diags {
        let lc = index.line_col(text, d.span.start);
        let sev = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        out.push_str(&format!("{file_name}:{lc}: {sev}: {}\n", d.message));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_count_characters_and_tabs_as_one() {
        let text = "ab\n\tcé d\nlast";
        let idx = LineIndex::new(text);
        assert_eq!(idx.line_col(text, 0), LineCol { line: 1, col: 1 });
        assert_eq!(idx.line_col(text, 3), LineCol { line: 2, col: 1 });
        // "\tcé " is 5 bytes but 4 characters.
        let d = text.find('d').unwrap() as u32;
        assert_eq!(idx.line_col(text, d), LineCol { line: 2, col: 5 });
        assert_eq!(
            idx.line_col(text, text.len() as u32),
            LineCol { line: 3, col: 5 }
        );
    }
}
