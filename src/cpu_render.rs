//! The CPU reference renderer: the same camera and hit rule as the GPU ray caster, in f64 on the CPU
//! evaluator, with fine uniform sampling followed by bisection. It is the oracle of the GPU tests and of
//! accuracy measurements (`hypercast render --cpu`).
//!
//! The hit is the first t in the ray's clipped interval where F is finite and >= 0; if that holds at the
//! entry point, the hit is the box face. Normals come from central differences of F.

use crate::eval::{Evaluator, Tape};
use crate::scene::Settings;
use glam::DVec3;
use rayon::prelude::*;

/// Samples per ray are evaluated in batches of this many.
const CHUNK: usize = 64;

#[derive(Clone, Debug)]
pub struct CpuFrame {
    pub width: u32,
    pub height: u32,
    /// Distance along the unit direction to the first hit; +inf for a miss.
    pub depth: Vec<f64>,
    /// Outward unit normals at the hits (zero for misses).
    pub normals: Vec<DVec3>,
    /// F evaluations per pixel: samples, bisection and normal (the cost the paper's CPU column pays).
    pub evals: Vec<u32>,
}

fn inside(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// Renders with sampling `oversample` times finer than `settings.step()`.
pub fn render(tape: &Tape, s: &Settings, oversample: u32) -> CpuFrame {
    let (w, h) = (s.width, s.height);
    let step = s.step() / f64::from(oversample.max(1));
    let eps = s.eps();
    let rows: Vec<Vec<Pixel>> = (0..h)
        .into_par_iter()
        .map_init(
            || evaluator(tape, s),
            |ev, j| (0..w).map(|i| pixel(ev, s, i, j, step, eps)).collect(),
        )
        .collect();
    frame(w, h, rows.into_iter().flatten())
}

/// An evaluator of `tape` with the settings' `a` values, one per worker thread.
fn evaluator<'t>(tape: &'t Tape, s: &Settings) -> Evaluator<'t> {
    let mut ev = Evaluator::new(tape);
    ev.set_params(&s.params);
    ev
}

/// Depth, normal and evaluations of one pixel.
type Pixel = (f64, DVec3, u32);

fn frame(width: u32, height: u32, pixels: impl Iterator<Item = Pixel>) -> CpuFrame {
    let (mut depth, mut normals, mut evals) = (Vec::new(), Vec::new(), Vec::new());
    for (t, n, e) in pixels {
        depth.push(t);
        normals.push(n);
        evals.push(e);
    }
    CpuFrame {
        width,
        height,
        depth,
        normals,
        evals,
    }
}

fn pixel(ev: &mut Evaluator, s: &Settings, i: u32, j: u32, step: f64, eps: f64) -> Pixel {
    let miss = (f64::INFINITY, DVec3::ZERO, 0);
    let (o, d) = s.camera.ray(i, j, s.width, s.height);
    let Some((t0, t1)) = s.bbox.clip(o, d) else {
        return miss;
    };
    let at = |t: f64| o + d * t;
    let f = |ev: &mut Evaluator, t: f64| ev.eval(&at(t).to_array());
    if inside(f(ev, t0)) {
        return (t0, face_normal(s, at(t0), d), 1);
    }
    let mut evals = 1;
    let n = ((t1 - t0) / step).ceil().min(1e7) as usize;
    let mut pts = [[0.0; 3]; CHUNK];
    let mut vals = [0.0; CHUNK];
    let mut prev = t0;
    let mut k = 1;
    while k <= n {
        let m = CHUNK.min(n - k + 1);
        for (q, p) in pts[..m].iter_mut().enumerate() {
            *p = at((t0 + (k + q) as f64 * step).min(t1)).to_array();
        }
        ev.eval_batch(&pts[..m], &mut vals[..m]);
        // The batch is evaluated whole, so it is paid for whole.
        evals += m as u32;
        if let Some(q) = vals[..m].iter().position(|&v| inside(v)) {
            let hi = (t0 + (k + q) as f64 * step).min(t1);
            let lo = if q == 0 {
                prev
            } else {
                (t0 + (k + q - 1) as f64 * step).min(t1)
            };
            let t = bisect(ev, &at, lo, hi, &mut evals);
            return (t, normal(ev, at(t), d, eps), evals + 6);
        }
        prev = (t0 + (k + m - 1) as f64 * step).min(t1);
        k += m;
    }
    (miss.0, miss.1, evals)
}

/// Shrinks [lo, hi] (lo outside, hi inside) to the first inside point at f64 precision, counting its
/// evaluations in `evals`.
fn bisect(
    ev: &mut Evaluator,
    at: &impl Fn(f64) -> DVec3,
    mut lo: f64,
    mut hi: f64,
    evals: &mut u32,
) -> f64 {
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        *evals += 1;
        if inside(ev.eval(&at(mid).to_array())) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

fn normal(ev: &mut Evaluator, p: DVec3, d: DVec3, e: f64) -> DVec3 {
    let mut g = DVec3::ZERO;
    for axis in 0..3 {
        let mut dp = DVec3::ZERO;
        dp[axis] = e;
        g[axis] = ev.eval(&(p + dp).to_array()) - ev.eval(&(p - dp).to_array());
    }
    let n = -g.normalize_or_zero();
    if n == DVec3::ZERO || !n.is_finite() {
        -d
    } else {
        n
    }
}

/// The outward normal of the box face a point lies on.
fn face_normal(s: &Settings, p: DVec3, d: DVec3) -> DVec3 {
    let b = &s.bbox;
    let gaps = [
        ((p.x - b.min.x).abs(), DVec3::NEG_X),
        ((p.x - b.max.x).abs(), DVec3::X),
        ((p.y - b.min.y).abs(), DVec3::NEG_Y),
        ((p.y - b.max.y).abs(), DVec3::Y),
        ((p.z - b.min.z).abs(), DVec3::NEG_Z),
        ((p.z - b.max.z).abs(), DVec3::Z),
    ];
    gaps.iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(-d, |g| g.1)
}

/// The object's attributes `s[1..3]` at each hit, clamped to [0, 1] (NaN black), as the GPU's
/// attribute pass makes them: the colours [`shade`] lights. `None` when the object assigns no `s`.
pub fn attributes(tape: &Tape, s: &Settings, f: &CpuFrame) -> Option<Vec<DVec3>> {
    if !tape.has_attributes() {
        return None;
    }
    let colours = f
        .depth
        .par_iter()
        .enumerate()
        .map_init(
            || evaluator(tape, s),
            |ev, (k, &t)| {
                if !t.is_finite() {
                    return DVec3::ZERO;
                }
                let (o, d) =
                    s.camera
                        .ray(k as u32 % f.width, k as u32 / f.width, f.width, f.height);
                ev.eval(&(o + d * t).to_array());
                let a = ev.attributes();
                let c = |i: usize| a.get(i).copied().filter(|v| !v.is_nan()).unwrap_or(0.0);
                let colour = DVec3::new(c(0), c(1), c(2)).clamp(DVec3::ZERO, DVec3::ONE);
                match tape.attribute_alpha() {
                    // As the shading pass mixes, at the 8 bits the attribute target keeps the weight in.
                    Some(k) => {
                        let w = (c(k).clamp(0.0, 1.0) * 255.0).round() / 255.0;
                        if w >= 1.0 {
                            colour
                        } else {
                            s.material.color.lerp(colour, w)
                        }
                    }
                    None => colour,
                }
            },
        )
        .collect();
    Some(colours)
}

/// Phong shading of a CPU frame with the settings' lights and material, as the GPU shades: RGBA bytes.
/// `colours`, where given ([`attributes`]), replace the material's colour pixel by pixel, and a solid
/// texture replaces both (the diagnostic views are the GPU's only).
pub fn shade(s: &Settings, f: &CpuFrame, colours: Option<&[DVec3]>) -> Vec<u8> {
    let mut out = Vec::with_capacity(f.depth.len() * 4);
    let m = &s.material;
    for (k, (&t, &n)) in f.depth.iter().zip(&f.normals).enumerate() {
        let (i, j) = (k as u32 % f.width, k as u32 / f.width);
        let (o, d) = s.camera.ray(i, j, f.width, f.height);
        let mut base = colours.and_then(|c| c.get(k)).copied().unwrap_or(m.color);
        let (c, alpha) = if t.is_finite() {
            let p = o + d * t;
            // A solid texture's colour, from the shading pass's CPU twin.
            let (lo, hi) = (s.bbox.min.as_vec3(), s.bbox.max.as_vec3());
            if let Some(c) = m.texture.colour(p.as_vec3(), lo, hi) {
                base = c.as_dvec3();
            }
            // A morph target's texture, blended in by the morph's time.
            let w = m.target_weight.clamp(0.0, 1.0);
            if let (Some(c), true) = (m.target_texture.colour(p.as_vec3(), lo, hi), w > 0.0) {
                base = base.lerp(c.as_dvec3(), w);
            }
            let n = if n.dot(d) > 0.0 { -n } else { n };
            let mut c = base * m.ambient;
            for l in &s.lights {
                let ld = (l.position - p).normalize();
                let ndl = n.dot(ld).max(0.0);
                c += l.color * (m.diffuse * ndl) * base;
                if ndl > 0.0 {
                    let r = (-ld) - 2.0 * (-ld).dot(n) * n;
                    c += l.color * (m.specular * r.dot(-d).max(0.0).powf(m.shininess));
                }
            }
            (c, 1.0)
        } else {
            (s.background, if s.transparent { 0.0 } else { 1.0 })
        };
        let c = c.clamp(DVec3::ZERO, DVec3::ONE);
        out.extend([c.x, c.y, c.z, alpha].map(|v| (v * 255.0).round() as u8));
    }
    out
}

/// Per pixel, the first inside run along the ray, `(t_in, t_out)`, sampled every `step`: the first
/// sample where F is finite and >= 0 and the first outside sample after it (the box exit if none).
/// The accuracy reference of robust mode, where the run's length decides whether a method may miss it.
///
/// Dense sampling at a thousandth of a pixel is millions of samples per image. A stretch of samples
/// whose interval (the CPU interval evaluator, an enclosure) is entirely below 0 holds no inside
/// sample, and one entirely >= 0 no outside one; both are stepped over (4,096, 512 or 64 samples at a
/// time), which leaves the answer the same as sampling every one.
pub fn first_runs(
    tape: &Tape,
    program: &crate::ir::Program,
    s: &Settings,
    step: f64,
) -> Vec<Option<(f64, f64)>> {
    let intervals = crate::eval::interval::IntervalEval::new(program, &s.params, s.loop_cap);
    let (w, h) = (s.width, s.height);
    (0..w * h)
        .into_par_iter()
        .map_init(
            || evaluator(tape, s),
            |ev, k| {
                let (o, d) = s.camera.ray(k % w, k / w, w, h);
                let (t0, t1) = s.bbox.clip(o, d)?;
                let ray = Walk::new(o, d, t0, t1, step);
                let i = ray.next_change(ev, &intervals, 0, false)?;
                let exit = ray.next_change(ev, &intervals, i, true);
                Some((ray.at(i), exit.map_or(t1, |e| ray.at(e))))
            },
        )
        .collect()
}

/// The accuracy reference: as [`render`] sampling every `step`, with the same hits, bisection and
/// normals, but stepping over stretches that the interval evaluator proves outside ([`first_runs`]), so
/// that a sixteenth of the finest setting anyone sweeps stays affordable. Its evaluation counts are not
/// a method's cost and are left at zero.
pub fn reference(tape: &Tape, program: &crate::ir::Program, s: &Settings, step: f64) -> CpuFrame {
    let intervals = crate::eval::interval::IntervalEval::new(program, &s.params, s.loop_cap);
    let (w, h, eps) = (s.width, s.height, s.eps());
    let pixels: Vec<Pixel> = (0..w * h)
        .into_par_iter()
        .map_init(
            || evaluator(tape, s),
            |ev, k| {
                let miss = (f64::INFINITY, DVec3::ZERO, 0);
                let (o, d) = s.camera.ray(k % w, k / w, w, h);
                let Some((t0, t1)) = s.bbox.clip(o, d) else {
                    return miss;
                };
                let ray = Walk::new(o, d, t0, t1, step);
                match ray.next_change(ev, &intervals, 0, false) {
                    None => miss,
                    Some(0) => (t0, face_normal(s, o + d * t0, d), 0),
                    Some(i) => {
                        let at = |t: f64| o + d * t;
                        let t = bisect(ev, &at, ray.at(i - 1), ray.at(i), &mut 0);
                        (t, normal(ev, at(t), d, eps), 0)
                    }
                }
            },
        )
        .collect();
    frame(w, h, pixels.into_iter())
}

/// A ray's samples `t0 + i·step` (the last clamped to `t1`), walked with interval skips.
struct Walk {
    o: DVec3,
    d: DVec3,
    t0: f64,
    t1: f64,
    step: f64,
    /// The last sample's index.
    n: u64,
}

impl Walk {
    fn new(o: DVec3, d: DVec3, t0: f64, t1: f64, step: f64) -> Walk {
        let n = ((t1 - t0) / step).ceil() as u64;
        Walk {
            o,
            d,
            t0,
            t1,
            step,
            n,
        }
    }

    fn at(&self, i: u64) -> f64 {
        (self.t0 + i as f64 * self.step).min(self.t1)
    }

    /// The first sample from `from` on that is inside (`in_run` false) or outside (`in_run` true).
    fn next_change(
        &self,
        ev: &mut Evaluator,
        intervals: &crate::eval::interval::IntervalEval,
        from: u64,
        in_run: bool,
    ) -> Option<u64> {
        // Whether samples i..=end are all outside (looking for a run) or all inside (in one).
        let settled = |i: u64, end: u64| {
            let (a, b) = (self.o + self.d * self.at(i), self.o + self.d * self.at(end));
            let f = intervals.eval(a.min(b).to_array(), a.max(b).to_array());
            if in_run {
                f.lo >= 0.0 && f.hi.is_finite()
            } else {
                f.is_nan() || f.hi < 0.0
            }
        };
        let mut i = from;
        'walk: while i <= self.n {
            for size in [4096, 512, CHUNK as u64] {
                let end = (i + size).min(self.n);
                if i % size == 0 && end > i && settled(i, end) {
                    i = end;
                    continue 'walk;
                }
            }
            // Up to the next multiple of CHUNK, where the skips can start again.
            let stop = (i / CHUNK as u64 + 1) * CHUNK as u64;
            for i in i..stop.min(self.n + 1) {
                let v = ev.eval(&(self.o + self.d * self.at(i)).to_array());
                if inside(v) != in_run {
                    return Some(i);
                }
            }
            i = stop;
        }
        None
    }
}

/// Normals at given hits (`roots::depths`' form: `None` a miss, `Some((t, face))`), as [`render`] finds
/// them, for a reference whose depths come from exact roots.
pub fn at_hits(tape: &Tape, s: &Settings, hits: &[Option<(f64, bool)>]) -> CpuFrame {
    let (w, h, eps) = (s.width, s.height, s.eps());
    let pixels: Vec<Pixel> = hits
        .par_iter()
        .enumerate()
        .map_init(
            || evaluator(tape, s),
            |ev, (k, hit)| {
                let (o, d) = s.camera.ray(k as u32 % w, k as u32 / w, w, h);
                match *hit {
                    None => (f64::INFINITY, DVec3::ZERO, 0),
                    Some((t, true)) => (t, face_normal(s, o + d * t, d), 0),
                    Some((t, false)) => (t, normal(ev, o + d * t, d, eps), 0),
                }
            },
        )
        .collect();
    frame(w, h, pixels.into_iter())
}
