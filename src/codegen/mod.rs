//! Backends that turn the IR into code for another machine: WGSL for the GPU ray caster.
//!
//! Code generation does no I/O and knows nothing of wgpu: it produces text, and validates it with naga, so
//! that a rejected shader is reported at the HyperFun line it came from before any device sees it.

pub mod trace;
pub mod wgsl;

use crate::diag::Diagnostic;
use crate::span::Span;

/// A shader naga rejected: its message, and where in the WGSL text (byte offset) it points.
#[derive(Clone, Debug, thiserror::Error)]
#[error("{message}")]
pub struct WgslError {
    pub message: String,
    pub offset: Option<usize>,
}

/// Parses and validates a whole shader with naga.
pub fn validate(source: &str) -> Result<(), WgslError> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| WgslError {
        message: e.emit_to_string(source),
        offset: e
            .labels()
            .next()
            .map(|(s, _)| s.to_range().map_or(0, |r| r.start)),
    })?;
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    validator.validate(&module).map_err(|e| WgslError {
        message: e.emit_to_string(source),
        offset: e
            .spans()
            .next()
            .and_then(|(s, _)| s.to_range())
            .map(|r| r.start),
    })?;
    Ok(())
}

/// Turns a WGSL error into a diagnostic at the HyperFun span the source map gives, or at the model's start
/// as an internal error with the WGSL excerpt when it can't be mapped.
pub fn diagnostic(model: &wgsl::ModelWgsl, err: &WgslError) -> Diagnostic {
    let mapped = err.offset.and_then(|o| model.span_at(o));
    match mapped {
        Some(span) => {
            Diagnostic::error(span, "the GPU shader generated for this code was rejected")
                .with_hint(format!(
                    "internal error in hypercast's WGSL generation; naga says:\n{}",
                    err.message
                ))
        }
        None => Diagnostic::error(
            Span::default(),
            "internal error: the generated GPU shader was rejected",
        )
        .with_hint(err.message.clone()),
    }
}
