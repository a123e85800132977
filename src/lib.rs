//! hypercast: a live-reload IDE and command-line renderer for HyperFun (FRep) models.
//!
//! The pipeline, front to back (see ARCHITECTURE.md):
//! - [`hyperfun`]: text to a checked, lowered [`ir::Program`], with diagnostics;
//! - [`library`]: the HyperFun library, written once over a number trait that every backend implements;
//! - [`eval`]: CPU evaluation of the IR in f64, the reference for every other backend;
//! - [`codegen`]: WGSL for the GPU, with a source map back to HyperFun;
//! - [`roots`]: exact-root analysis and solving for CSG of polynomial primitives;
//! - [`interval`]: intervals with outward rounding, one more number type of the library;
//! - [`scene`]: box, camera and settings shared by [`render`] (wgpu) and [`cpu_render`] (the reference);
//! - [`ide`]: the editor's state and live reload (watcher → document → compiler);
//! - [`cli`]: the `hypercast` command line;
//! - [`generate`]: machine-written models for benchmarks and tests;
//! - [`texture`]: solid procedural textures and diagnostic views, which the shading pass draws.
//!
//! [`builtins`] is the one table of built-in and library functions that every stage reads.

pub mod accuracy;
pub mod builtins;
pub mod cli;
pub mod codegen;
pub mod cpu_render;
pub mod diag;
pub mod eval;
pub mod generate;
pub mod hyperfun;
pub mod ide;
pub mod interval;
pub mod ir;
pub mod library;
pub mod mesh;
pub mod render;
pub mod roots;
pub mod scene;
pub mod shot;
pub mod span;
pub mod study;
pub mod texture;
