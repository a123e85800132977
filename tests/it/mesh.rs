//! Mesh export: every model meshes closed and manifold, and the meshes are as accurate as the issue
//! asks against analytic answers.

use crate::common;
use glam::DVec3;
use hypercast::eval::{EvalOptions, Evaluator, Tape};
use hypercast::hyperfun::{compile, Options};
use hypercast::ir::Program;
use hypercast::mesh::{self, check, Mesh};
use hypercast::scene::{self, Aabb};
use rayon::prelude::*;
use std::path::Path;

fn program(text: &str) -> Program {
    let c = compile(text, &Options::default());
    let e = c.first_error().cloned();
    c.program.unwrap_or_else(|| panic!("{e:?}"))
}

/// Meshes a model as `hypercast mesh` does with no box given.
fn mesh_text(text: &str, depth: u32) -> Mesh {
    let p = program(text);
    let directive = scene::directives(text).ok().and_then(|d| d.bbox);
    let o = mesh::Options {
        bbox: mesh::default_box(&p, &[], directive),
        depth,
        iso: 0.0,
        params: Vec::new(),
    };
    mesh::build(&p, &o, &|_, _| {})
}

fn mesh_in(text: &str, bbox: Aabb, depth: u32) -> Mesh {
    let o = mesh::Options {
        bbox,
        depth,
        iso: 0.0,
        params: Vec::new(),
    };
    mesh::build(&program(text), &o, &|_, _| {})
}

/// Closed, manifold and outward, or empty.
fn assert_sound(name: &str, m: &Mesh) {
    let r = check::report(m);
    assert!(r.manifold(), "{name}: {r:?}");
    if !m.triangles.is_empty() {
        assert!(r.volume > 0.0, "{name}: volume {}", r.volume);
    }
}

fn models(dir: &Path) -> Vec<(String, String)> {
    common::hf_files(dir)
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect()
}

#[test]
fn every_example_meshes_closed_manifold_and_without_self_intersections() {
    let dir = common::examples_dir();
    let mut all = models(&dir);
    all.extend(models(&dir.join("stress")));
    assert!(all.len() >= 20);
    let mut crossed = Vec::new();
    for (name, text) in all {
        let m = mesh_text(&text, 6);
        assert!(!m.triangles.is_empty(), "{name}: an empty mesh");
        assert_sound(&name, &m);
        let n = check::self_intersections(&m);
        if n > 0 {
            crossed.push(format!("{name}: {n}"));
        }
    }
    assert!(
        crossed.is_empty(),
        "pairs of triangles that cross: {crossed:?}"
    );
}

#[test]
fn every_corpus_and_tour_model_meshes_closed_and_manifold() {
    let Some(shared) = common::shared_dir() else {
        return;
    };
    let mut all = models(&shared.join("hyperfun/models"));
    all.extend(models(&shared.join("hyperfun/tour")));
    let mut meshed = 0;
    for (name, text) in all {
        let c = compile(&text, &Options::default());
        if c.has_errors() {
            // The two models published with errors (corpus.rs).
            continue;
        }
        let m = mesh_text(&text, 6);
        assert_sound(&name, &m);
        meshed += 1;
    }
    assert_eq!(meshed, 21 + 6);
}

/// A box around the origin that no grid plane of these depths falls on.
fn around(half: f64) -> Aabb {
    Aabb {
        min: DVec3::splat(-half) + DVec3::new(0.013, -0.021, 0.007),
        max: DVec3::splat(half) + DVec3::new(0.013, -0.021, 0.007),
    }
}

const SPHERE: &str = "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 1); }";
const TORUS: &str = "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfTorusZ(x, c, 2, 0.6); }";
/// A 2×2×2 block with a cylinder of radius 0.5 bored through it along z.
const BORED: &str = "m(x[3], a[1]) { array v[3], c[3]; v = [-1, -1, -1]; c = [0, 0, 0];
    m = hfBlock(x, v, 2, 2, 2) \\ hfCylinderZ(x, c, 0.5); }";

/// The depth that the README's accuracy line quotes.
const ACCURATE_DEPTH: u32 = 7;

#[test]
fn enclosed_volumes_are_within_half_a_percent_at_depth_7() {
    use std::f64::consts::PI;
    for (name, text, half, truth) in [
        ("sphere", SPHERE, 1.2, 4.0 / 3.0 * PI),
        ("torus", TORUS, 2.8, 2.0 * PI * PI * 2.0 * 0.6 * 0.6),
        ("bored block", BORED, 1.2, 8.0 - PI * 0.25 * 2.0),
    ] {
        let m = mesh_in(text, around(half), ACCURATE_DEPTH);
        assert_sound(name, &m);
        let v = check::report(&m).volume;
        let err = (v - truth).abs() / truth;
        assert!(
            err < 0.005,
            "{name}: volume {v}, true {truth}, {:.3}%",
            100.0 * err
        );
    }
}

#[test]
fn every_vertex_is_within_a_cell_of_the_surface() {
    for (name, text, half) in [("torus", TORUS, 2.8), ("bored block", BORED, 1.2)] {
        let p = program(text);
        let m = mesh_in(text, around(half), 6);
        let cell = m.grid.unwrap().cell;
        let tape = Tape::new(&p, &EvalOptions::default());
        // Both signs of F within one cell of each vertex: a zero of F lies on the segment between.
        let dirs: Vec<DVec3> = (0..27)
            .map(|k| {
                DVec3::new(
                    (k % 3) as f64 - 1.0,
                    (k / 3 % 3) as f64 - 1.0,
                    (k / 9) as f64 - 1.0,
                )
            })
            .filter(|d| *d != DVec3::ZERO)
            .map(|d| d.normalize() * cell)
            .collect();
        let far = m
            .vertices
            .par_iter()
            .map_init(
                || Evaluator::new(&tape),
                |ev, &v| {
                    let at = ev.eval(&v.to_array());
                    let near_zero = at == 0.0
                        || dirs
                            .iter()
                            .any(|d| (ev.eval(&(v + *d).to_array()) >= 0.0) != (at >= 0.0));
                    usize::from(!near_zero)
                },
            )
            .sum::<usize>();
        assert_eq!(far, 0, "{name}: vertices farther than a cell from F = 0");
    }
}

#[test]
fn a_cubes_corners_and_edges_stay_sharp() {
    // A block whose faces fall between grid planes.
    let text = "m(x[3], a[1]) { array v[3]; v = [-0.77, -0.61, -0.53]; m = hfBlock(x, v, 1.5, 1.3, 1.1); }";
    let (lo, hi) = (
        DVec3::new(-0.77, -0.61, -0.53),
        DVec3::new(0.73, 0.69, 0.57),
    );
    let m = mesh_in(text, around(1.0), 6);
    assert_sound("block", &m);
    let cell = m.grid.unwrap().cell;
    let tol = 0.01 * cell;
    for c in 0..8 {
        let corner = DVec3::new(
            if c & 1 == 0 { lo.x } else { hi.x },
            if c & 2 == 0 { lo.y } else { hi.y },
            if c & 4 == 0 { lo.z } else { hi.z },
        );
        let nearest = m
            .vertices
            .iter()
            .map(|v| (*v - corner).length())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < tol,
            "corner {corner}: nearest vertex {nearest} away, cell {cell}"
        );
    }
    // Every vertex within two cells of two faces lies on the edge where they meet.
    let mut on_edges = 0;
    for v in &m.vertices {
        let gaps = [
            (v.x - lo.x).abs(),
            (v.x - hi.x).abs(),
            (v.y - lo.y).abs(),
            (v.y - hi.y).abs(),
            (v.z - lo.z).abs(),
            (v.z - hi.z).abs(),
        ];
        let axis_gap = |a: usize| gaps[2 * a].min(gaps[2 * a + 1]);
        let near: Vec<usize> = (0..3).filter(|&a| axis_gap(a) < 0.5 * cell).collect();
        if near.len() >= 2 {
            on_edges += 1;
            for a in near {
                assert!(
                    axis_gap(a) < tol,
                    "vertex {v} is {} off a face near an edge",
                    axis_gap(a)
                );
            }
        }
    }
    // Merged cells leave few vertices along a straight edge, but never fewer than its two ends.
    assert!(on_edges >= 12 * 2, "only {on_edges} vertices on the edges");
}

#[test]
fn a_folded_union_of_spheres_meshes_closed_with_its_rows_culled() {
    let text = hypercast::generate::sphere_union(
        120,
        0.3,
        7,
        hypercast::generate::Join::RUnion,
        hypercast::generate::Spelling::Run,
    );
    let m = mesh_text(&text, 6);
    assert_sound("120 spheres", &m);
    // The same union spelled as 120 separate statements (no table, so no culling) gives the same
    // mesh: culling a row changes F's value but not its sign or its zero set.
    let distinct = hypercast::generate::sphere_union(
        120,
        0.3,
        7,
        hypercast::generate::Join::RUnion,
        hypercast::generate::Spelling::Distinct,
    );
    let d = mesh_text(&distinct, 6);
    assert_eq!(m.triangles.len(), d.triangles.len());
    let gap = m
        .vertices
        .iter()
        .zip(&d.vertices)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    assert!(
        gap < 1e-3 * m.grid.unwrap().cell,
        "vertices differ by {gap}"
    );
}

#[test]
fn iso_moves_the_surface_and_the_box_caps_what_it_cuts() {
    // hfSphere is r² − |x|²: at iso 0.75 the surface is the sphere of radius 0.5.
    let p = program(SPHERE);
    let o = |iso: f64, bbox: Aabb| mesh::Options {
        bbox,
        depth: 6,
        iso,
        params: Vec::new(),
    };
    let small = mesh::build(&p, &o(0.75, around(1.2)), &|_, _| {});
    let v = check::report(&small).volume;
    let truth = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
    assert!((v - truth).abs() / truth < 0.02, "volume {v}, true {truth}");
    // A box that cuts the sphere in half: the mesh is the closed half ball.
    let half = Aabb {
        min: DVec3::new(-1.5, -1.5, 0.0),
        max: DVec3::new(1.5, 1.5, 1.5),
    };
    let m = mesh::build(&p, &o(0.0, half), &|_, _| {});
    assert_sound("half ball", &m);
    let v = check::report(&m).volume;
    let truth = 2.0 / 3.0 * std::f64::consts::PI;
    assert!((v - truth).abs() / truth < 0.01, "volume {v}, true {truth}");
    let lowest = m.vertices.iter().map(|v| v.z).fold(f64::INFINITY, f64::min);
    assert!(
        lowest >= -1e-5 * m.grid.unwrap().cell,
        "a vertex {lowest} below the cut"
    );
}

#[test]
fn a_model_with_attributes_colours_its_vertices() {
    let text = "m(x[3], a[1], s[3]) { array c[3]; c = [0, 0, 0];
        s[1] = 1; s[2] = (x[3] + 1) / 2; s[3] = 7; m = hfSphere(x, c, 1); }";
    let m = mesh_in(text, around(1.2), 5);
    let colours = m.colours.as_ref().expect("s[] gives colours");
    assert_eq!(colours.len(), m.vertices.len());
    for (v, c) in m.vertices.iter().zip(colours) {
        // s[3] = 7 is clamped to 1; s[2] follows the height.
        assert_eq!((c[0], c[2]), (1.0, 1.0));
        assert!(
            (f64::from(c[1]) - (v.z + 1.0) / 2.0).abs() < 1e-6,
            "{c:?} at {v}"
        );
    }
    assert!(mesh_in(SPHERE, around(1.2), 5).colours.is_none());
    let mut ply = Vec::new();
    hypercast::mesh::write::write(&m, hypercast::mesh::write::Format::Ply, &mut ply).unwrap();
    assert!(String::from_utf8_lossy(&ply[..300]).contains("property uchar red"));
}
