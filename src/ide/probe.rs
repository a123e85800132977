//! A look at the model's values at a point: a click on a pane takes the surface point under it, and the
//! editor's hover on a variable then shows the variable's value there (the CPU evaluator in f64, the
//! values the original interpreter would compute).

use crate::eval::{EvalOptions, Evaluator, Tape};
use crate::ir::Program;
use crate::render::Frame;
use glam::DVec3;

/// F and the root object's variables at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    pub point: DVec3,
    pub f: f64,
    /// Each scalar variable of the root object with its value (NaN where the evaluation left it unset).
    pub values: Vec<(String, f64)>,
}

impl Probe {
    pub fn at(program: &Program, params: &[f64], point: DVec3) -> Probe {
        let tape = Tape::new(program, &EvalOptions::default());
        let mut e = Evaluator::new(&tape);
        e.set_params(params);
        let f = e.eval(&point.to_array());
        let values = program
            .root()
            .scalars
            .iter()
            .zip(e.scalars())
            .map(|(s, v)| (s.name.clone(), *v))
            .collect();
        Probe { point, f, values }
    }

    /// The hover text for the name `word`: a variable's value, or the point for `x`; `None` for other
    /// names. Names are matched ignoring case, as HyperFun does.
    pub fn describe(&self, word: &str) -> Option<String> {
        let p = self.point;
        if word.eq_ignore_ascii_case("x") {
            return Some(format!(
                "x = [{:.6}, {:.6}, {:.6}] (F = {:.6})",
                p.x, p.y, p.z, self.f
            ));
        }
        let (name, v) = self
            .values
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(word))?;
        Some(format!(
            "{name} = {v:.6}\nat ({:.4}, {:.4}, {:.4}), the point last clicked in a pane",
            p.x, p.y, p.z
        ))
    }
}

/// The surface point a frame shows at (`u`, `v`), fractions of its width and height from the top left:
/// the ray of that pixel, as the frame was traced, at the frame's depth. `None` off the model.
pub fn hit_point(frame: &Frame, u: f32, v: f32) -> Option<DVec3> {
    let s = frame.traced_with()?;
    let (w, h) = (frame.width, frame.height);
    let i = ((u * w as f32) as u32).min(w.saturating_sub(1));
    let j = ((v * h as f32) as u32).min(h.saturating_sub(1));
    let depth = *frame.depth.get((j * w + i) as usize)?;
    if !depth.is_finite() {
        return None;
    }
    let (origin, dir) = s.camera.ray(i, j, w, h);
    Some(origin + dir * f64::from(depth))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_probe_holds_each_variables_value_at_its_point() {
        let text = "v(x[3], a[1]) { r = 2 + a[1]; t = x[1] * r; v = t - 1; }";
        let c = crate::hyperfun::compile(text, &crate::hyperfun::Options::default());
        let p = Probe::at(&c.program.unwrap(), &[1.0], DVec3::new(3.0, 0.0, 0.0));
        assert_eq!(p.f, 8.0);
        assert_eq!(
            p.describe("R").unwrap().lines().next(),
            Some("r = 3.000000")
        );
        assert!(p
            .describe("T")
            .unwrap()
            .starts_with("t = 9.000000\nat (3.0000, 0.0000, 0.0000)"));
        assert!(p
            .describe("x")
            .unwrap()
            .starts_with("x = [3.000000, 0.000000, 0.000000]"));
        assert_eq!(p.describe("hfSphere"), None);
    }
}
