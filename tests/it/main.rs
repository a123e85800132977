//! hypercast's integration tests, one binary: each module was once a test binary of its own, and each of
//! those linked wgpu and eframe again (see docs/performance.md for the build times).

mod attributes;
mod bounds;
mod builtins_table;
mod cli;
mod cli_render;
mod common;
mod corpus;
mod deep;
mod diagnostics;
mod exact;
mod gpu;
mod gpu_eval;
mod ide;
mod ide_window;
mod interval_boxes;
mod ir_snapshots;
mod library_edges;
mod mesh;
mod modes;
mod morph;
mod reference_values;
mod robustness;
mod stress;
mod study;
mod tables;
mod textures;
mod tidy;
mod tiles;
mod watch;
mod wgsl;
