//! The mesh export part: File ▸ Export mesh… meshes the program shown on a thread of its own
//! (`hypercast-mesh`), with its progress in the status bar, and writes the file; the mesh can then be
//! drawn as a wireframe over the panes, so that the user sees what the export's resolution keeps.

use super::app::IdeApp;
use crate::mesh::{self, check, write::Format, Mesh};
use crate::scene::{self, Camera};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Arc};
use std::time::Instant;

/// A mesh export on its way.
#[derive(Debug)]
pub struct MeshJob {
    pub path: PathBuf,
    /// The octree's tasks done and in all.
    progress: Arc<[AtomicUsize; 2]>,
    done: mpsc::Receiver<Result<(Arc<Mesh>, String), String>>,
}

impl MeshJob {
    /// How far it is, in [0, 1].
    pub fn fraction(&self) -> f32 {
        let [done, total] = &*self.progress;
        let total = total.load(Ordering::Relaxed);
        if total == 0 {
            0.0
        } else {
            done.load(Ordering::Relaxed) as f32 / total as f32
        }
    }
}

impl IdeApp {
    /// `model.stl` beside the model, or in the current folder for an example.
    pub fn default_mesh_path(&self) -> PathBuf {
        self.default_export_path().with_extension("stl")
    }

    /// Starts meshing the program shown to `path` (its format from the extension), at the dialog's
    /// depth, in the box the panes trace. Returns a message for the status bar.
    pub fn export_mesh_to(&mut self, path: &Path) -> String {
        if self.mesh_job.is_some() {
            return "a mesh export is already running".into();
        }
        let Some(format) = path
            .extension()
            .and_then(|e| e.to_str())
            .and_then(Format::from_extension)
        else {
            return format!(
                "{}: unknown mesh format (expected .stl, .obj, .ply or .wrl)",
                path.display()
            );
        };
        let Some(program) = self.shown.good.as_ref().and_then(|g| g.program.clone()) else {
            return "nothing to export yet".into();
        };
        // The panes' box where one is set; else what `hypercast mesh` takes without --bbox.
        let directive = self
            .prefs
            .look
            .tracing
            .bbox
            .or(scene::directives(self.work.doc.text())
                .ok()
                .and_then(|d| d.bbox));
        let params = self.params.clone();
        let depth = self.prefs.mesh.depth.clamp(2, mesh::MAX_DEPTH);
        let progress = Arc::new([AtomicUsize::new(0), AtomicUsize::new(0)]);
        let (tx, rx) = mpsc::channel();
        let (p2, out) = (progress.clone(), path.to_path_buf());
        let spawned = std::thread::Builder::new()
            .name("hypercast-mesh".into())
            .spawn(move || {
                let start = Instant::now();
                let o = mesh::Options {
                    bbox: mesh::default_box(&program, &params, directive),
                    depth,
                    iso: 0.0,
                    params,
                };
                let report = |done: usize, total: usize| {
                    p2[1].store(total, Ordering::Relaxed);
                    p2[0].store(done, Ordering::Relaxed);
                };
                let m = mesh::build(&program, &o, &report);
                let (line, _) = check::summary(&m, start.elapsed().as_secs_f64());
                let written = std::fs::File::create(&out).and_then(|f| {
                    let mut w = std::io::BufWriter::new(f);
                    mesh::write::write(&m, format, &mut w)?;
                    std::io::Write::flush(&mut w)
                });
                let _ = tx.send(match written {
                    Ok(()) => Ok((Arc::new(m), format!("{}: {line}", out.display()))),
                    Err(e) => Err(format!("can't write `{}`: {e}", out.display())),
                });
            });
        if let Err(e) = spawned {
            return format!("can't start the mesh export: {e}");
        }
        self.mesh_job = Some(MeshJob {
            path: path.to_path_buf(),
            progress,
            done: rx,
        });
        self.show_mesh_export = false;
        format!("meshing to {} at depth {depth}…", path.display())
    }

    /// Takes in a finished export: its line in the status bar, its mesh for the wireframe. Whether
    /// one is still running, so that the UI keeps drawing its progress.
    pub(super) fn poll_mesh_job(&mut self) -> bool {
        let Some(job) = &self.mesh_job else {
            return false;
        };
        match job.done.try_recv() {
            Ok(Ok((m, line))) => {
                self.status = line;
                self.wireframe = Some(m);
            }
            Ok(Err(e)) => self.status = e,
            Err(mpsc::TryRecvError::Empty) => return true,
            Err(mpsc::TryRecvError::Disconnected) => {
                self.status = "the mesh export stopped with an internal error".into()
            }
        }
        self.mesh_job = None;
        false
    }
}

/// The edges of the mesh's triangles that face `camera`, in the pixels of a `w`×`h` image, at most
/// `limit` of them (the first ones; a wireframe denser than the pixels shows nothing more). An edge
/// between two front triangles comes twice, which costs less than finding its neighbour.
pub fn wireframe(m: &Mesh, camera: &Camera, w: u32, h: u32, limit: usize) -> Vec<[[f32; 2]; 2]> {
    let eye_dir = |p: glam::DVec3| match camera.projection {
        scene::Projection::Ortho(_) => camera.basis().f,
        scene::Projection::Perspective(_) => p - camera.eye,
    };
    let mut out = Vec::new();
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        if (b - a).cross(c - a).dot(eye_dir(a)) >= 0.0 {
            continue;
        }
        let Some(pts) = [a, b, c]
            .iter()
            .map(|p| {
                camera
                    .project(*p, w, h)
                    .map(|(x, y, _)| [x as f32, y as f32])
            })
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        for k in 0..3 {
            out.push([pts[k], pts[(k + 1) % 3]]);
        }
        if out.len() >= limit {
            out.truncate(limit);
            break;
        }
    }
    out
}
