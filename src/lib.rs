//! hypercast: a live-reload IDE and command-line renderer for HyperFun (FRep) models.
//!
//! The pipeline, front to back (see ARCHITECTURE.md):
//! - [`hyperfun`]: text to a checked, lowered [`ir::Program`], with diagnostics;
//! - [`eval`]: CPU evaluation of the IR in f64, the reference for every other backend;
//! - [`cli`]: the `hypercast` command line.
//!
//! [`builtins`] is the one table of built-in and library functions that every stage reads.

pub mod builtins;
pub mod cli;
pub mod eval;
pub mod hyperfun;
pub mod ir;
