//! The HyperFun front end: model text in, a lowered [`Program`] and diagnostics out.
//!
//! It reads as the stages do: [`lexer::lex`], [`parser::parse`], [`sema::lower`]. No stage fails: each
//! returns what it could make of its input plus diagnostics, and a program comes out only when there is no
//! error. This module does no I/O and knows nothing of wgpu or egui.

pub mod ast;
pub mod lexer;
pub mod parser;
pub mod sema;

use crate::diag::{self, Diagnostic};
use crate::ir::Program;

/// What to compile, beyond the text.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// The object to render (`--object NAME`); by default `my_model`, else the file's first object.
    pub object: Option<String>,
}

/// The outcome of compiling one model text.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// `Some` exactly when `diagnostics` holds no error.
    pub program: Option<Program>,
    /// Errors and warnings in text order.
    pub diagnostics: Vec<Diagnostic>,
}

impl Compiled {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }

    pub fn first_error(&self) -> Option<&Diagnostic> {
        self.diagnostics.iter().find(|d| d.is_error())
    }
}

pub fn compile(text: &str, options: &Options) -> Compiled {
    let lexed = lexer::lex(text);
    let (file, parse_diags) = parser::parse(text, &lexed.tokens);
    let mut diagnostics = lexed.diagnostics;
    diagnostics.extend(parse_diags);
    let mut program = None;
    if !diagnostics.iter().any(Diagnostic::is_error) && !file.objects.is_empty() {
        match sema::choose_root(&file, options.object.as_deref()) {
            Ok(root) => {
                let lowered = sema::lower(&file, root);
                diagnostics.extend(sema::attribute_overruns(&lowered));
                program = Some(lowered);
            }
            Err(d) => diagnostics.push(d),
        }
    }
    diag::sort(&mut diagnostics);
    Compiled {
        program,
        diagnostics,
    }
}
