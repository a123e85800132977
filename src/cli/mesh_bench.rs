//! `hypercast bench --mesh`: the mesher's time and size on a torus and a CSG part at depths 6 to 8,
//! beside Fidget 0.5.1's mesher (Manifold Dual Contouring on its JIT) on the same functions, in the
//! same cube, at the same cell size, when hypercast is built with `--features fidget`.

use crate::hyperfun::{compile, Options};
use crate::mesh::{self, check, Grid};
use crate::scene::Aabb;
use anyhow::{anyhow, Result};
use glam::DVec3;
use std::process::ExitCode;
use std::time::Instant;

/// The benchmark's shapes: HyperFun, and the box they are meshed in.
pub(crate) struct Shape {
    pub name: &'static str,
    pub text: &'static str,
    pub bbox: Aabb,
}

impl Shape {
    /// The shape's program; an error only if the benchmark's own text were broken.
    pub fn program(&self) -> Result<crate::ir::Program> {
        let c = compile(self.text, &Options::default());
        let ok = !c.has_errors();
        c.program
            .filter(|_| ok)
            .ok_or_else(|| anyhow!("{}: the benchmark's model does not compile", self.name))
    }
}

pub(crate) fn shapes() -> [Shape; 2] {
    [
        Shape {
            name: "torus",
            text: "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfTorusZ(x, c, 2.2, 0.8); }",
            bbox: Aabb {
                min: DVec3::new(-3.2, -3.2, -1.2),
                max: DVec3::new(3.2, 3.2, 1.2),
            },
        },
        Shape {
            name: "CSG part",
            text: "m(x[3], a[1]) { array v[3], c[3]; v = [-1, -1, -1]; c = [0, 0, 0];
                m = (hfBlock(x, v, 2, 2, 2) & hfSphere(x, c, 1.35))
                    \\ (hfCylinderX(x, c, 0.5) | hfCylinderY(x, c, 0.5) | hfCylinderZ(x, c, 0.5)); }",
            bbox: Aabb {
                min: DVec3::splat(-1.1),
                max: DVec3::splat(1.1),
            },
        },
    ]
}

/// The peers benchmark's shapes (`bench --peers`): the torus, and the CSG part with four balls on the top
/// corners the ball cut from its cube, in view from above.
pub(crate) fn peer_shapes() -> [Shape; 2] {
    let [torus, _] = shapes();
    [
        torus,
        Shape {
            name: BALLED,
            text: "m(x[3], a[1]) { array v[3], c[3], b1[3], b2[3], b3[3], b4[3];
                v = [-1, -1, -1]; c = [0, 0, 0];
                b1 = [0.8, 0.8, 0.8]; b2 = [-0.8, 0.8, 0.8]; b3 = [-0.8, -0.8, 0.8]; b4 = [0.8, -0.8, 0.8];
                m = ((hfBlock(x, v, 2, 2, 2) & hfSphere(x, c, 1.35))
                    \\ (hfCylinderX(x, c, 0.5) | hfCylinderY(x, c, 0.5) | hfCylinderZ(x, c, 0.5)))
                    | hfSphere(x, b1, 0.25) | hfSphere(x, b2, 0.25) | hfSphere(x, b3, 0.25)
                    | hfSphere(x, b4, 0.25); }",
            bbox: Aabb {
                min: DVec3::splat(-1.1),
                max: DVec3::splat(1.1),
            },
        },
    ]
}

/// The name of the CSG part with balls.
pub(crate) const BALLED: &str = "CSG part + 4 balls";

/// Centres of the balls of [`BALLED`], radius 0.25.
#[cfg(feature = "fidget")]
const BALLS: [[f32; 3]; 4] = [
    [0.8, 0.8, 0.8],
    [-0.8, 0.8, 0.8],
    [-0.8, -0.8, 0.8],
    [0.8, -0.8, 0.8],
];

/// The best of three runs, in seconds, and what the last one returned.
fn best<T>(mut run: impl FnMut() -> T) -> (f64, T) {
    let mut out = None;
    let mut fastest = f64::INFINITY;
    for _ in 0..3 {
        let t = Instant::now();
        let v = run();
        fastest = fastest.min(t.elapsed().as_secs_f64());
        out = Some(v);
    }
    (fastest, out.expect("three runs"))
}

pub fn run(depths: &[u32]) -> Result<ExitCode> {
    println!("| shape | depth | cell | hypercast | triangles | closed, manifold | Fidget 0.5.1 | triangles | ratio |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for s in shapes() {
        let program = s.program()?;
        for &depth in depths {
            let o = mesh::Options {
                bbox: s.bbox,
                depth,
                iso: 0.0,
                params: Vec::new(),
            };
            let (secs, m) = best(|| mesh::build(&program, &o, &|_, _| {}));
            let (_, sound) = check::summary(&m, secs);
            let grid = Grid::new(s.bbox, depth);
            let (peer_ms, peer_tris, ratio) = match peer(s.name, &grid) {
                Some((t, n)) => (
                    format!("{:.0} ms", t * 1e3),
                    n.to_string(),
                    format!("{:.2}×", t / secs),
                ),
                None => ("–".into(), "–".into(), "–".into()),
            };
            println!(
                "| {} | {depth} | {:.4} | {:.0} ms | {} | {} | {peer_ms} | {peer_tris} | {ratio} |",
                s.name,
                grid.cell,
                secs * 1e3,
                m.triangles.len(),
                if sound { "yes" } else { "NO" },
            );
        }
    }
    if cfg!(not(feature = "fidget")) {
        println!("\n(Fidget's columns need a build with `--features fidget`.)");
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(not(feature = "fidget"))]
fn peer(_: &str, _: &Grid) -> Option<(f64, usize)> {
    None
}

/// Fidget's mesher on the same function, over the same grid: its [-1, 1]³ is mapped onto hypercast's
/// grid cube, so that its cells are hypercast's.
#[cfg(feature = "fidget")]
fn peer(name: &str, grid: &Grid) -> Option<(f64, usize)> {
    let half = 0.5 * f64::from(1u32 << grid.depth) * grid.cell;
    let centre = grid.origin + DVec3::splat(half);
    let shape = fidget::jit::JitShape::from(fidget_tree(name, centre, half));
    let bound = shape.try_into().ok()?;
    let settings = fidget::mesh::Settings {
        depth: grid.depth as u8,
        ..Default::default()
    };
    let (secs, n) = best(|| {
        fidget::mesh::Octree::build(&bound, &settings)
            .map(|o| o.walk_dual().triangles.len())
            .unwrap_or(0)
    });
    Some((secs, n))
}

/// A benchmark shape as Fidget's tree over its unit cube [-1, 1]³, mapped onto the cube of half side
/// `half` around `centre`, negated: Fidget's inside is negative. The same functions as the HyperFun of
/// [`shapes`], R-functions included.
#[cfg(feature = "fidget")]
pub(crate) fn fidget_tree(name: &str, centre: DVec3, half: f64) -> fidget::context::Tree {
    use fidget::context::Tree;
    // Model coordinates from Fidget's unit cube.
    let at = |v: Tree, c: f64| v * (half as f32) + (c as f32);
    let (x, y, z) = (
        at(Tree::x(), centre.x),
        at(Tree::y(), centre.y),
        at(Tree::z(), centre.z),
    );
    let and = |a: Tree, b: Tree| a.clone() + b.clone() - (a.square() + b.square()).sqrt();
    let or = |a: Tree, b: Tree| a.clone() + b.clone() + (a.square() + b.square()).sqrt();
    let f = match name {
        "torus" => {
            let (big, small) = (2.2f32, 0.8f32);
            let rho = (x.square() + y.square()).sqrt();
            Tree::constant(small * small)
                - x.square()
                - y.square()
                - z.square()
                - Tree::constant(big * big)
                + rho * (2.0 * big)
        }
        _ => {
            let slab = |v: &Tree| (v.clone() + 1.0) * (Tree::constant(1.0) - v.clone());
            let block = and(and(slab(&x), slab(&y)), slab(&z));
            let ball = Tree::constant(1.35f32 * 1.35) - x.square() - y.square() - z.square();
            let cyl = |a: &Tree, b: &Tree| Tree::constant(0.25) - a.square() - b.square();
            let holes = or(or(cyl(&y, &z), cyl(&x, &z)), cyl(&x, &y));
            let part = and(and(block, ball), -holes);
            if name != BALLED {
                part
            } else {
                // The same left-to-right order of unions as the HyperFun text.
                BALLS.iter().fold(part, |u, b| {
                    let ball = Tree::constant(0.25f32 * 0.25)
                        - (x.clone() - Tree::constant(b[0])).square()
                        - (y.clone() - Tree::constant(b[1])).square()
                        - (z.clone() - Tree::constant(b[2])).square();
                    or(u, ball)
                })
            }
        }
    };
    -f
}
