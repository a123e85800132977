//! Solid procedural textures: a colour as a function of the 3-D hit point, applied by the shading pass
//! to any mode's frame (`shaders/shading.wgsl`), and a few diagnostic views of a frame. This module holds
//! what a texture is (its kind and parameters, as the command line and the IDE set them) and the CPU
//! twin of the shader's patterns, in the same f32 operations, which the tests compare with the GPU.
//!
//! The noise is gradient noise on the integer lattice with a hashed gradient per corner, defined here
//! and in shading.wgsl only; turbulence sums its absolute value over octaves.

use glam::{DVec3, Vec3};

/// What a texture draws.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Default,
    serde::Serialize,
    serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum TextureKind {
    /// The material's own colour (or the model's attributes).
    #[default]
    None,
    Checker,
    Stripes,
    Rings,
    Marble,
    Wood,
    Granite,
    /// A colour ramp of the coordinate along the axis, over the box.
    Ramp,
    /// Diagnostic view: the normal as a colour, unlit.
    Normal,
    /// Diagnostic view: the depth, near light and far dark, unlit.
    Depth,
    /// Diagnostic view: F evaluations per pixel as a heat map, with its legend along the bottom.
    Evals,
    /// Diagnostic view: the root finder's work per pixel, the intervals it walked or split (robust
    /// mode's segments, the procedural solver's brackets), as a heat map with its legend.
    Work,
    /// Diagnostic view: the root finder's refining iterations per pixel (Newton's or bisection's
    /// turns), as a heat map with its legend.
    Iterations,
    /// Diagnostic view: mean curvature from F's second derivatives, convex red, flat white, concave
    /// blue. The model pass computes it only while this view is on, so turning it on traces again.
    Curvature,
}

impl TextureKind {
    pub const ALL: [TextureKind; 14] = [
        TextureKind::None,
        TextureKind::Checker,
        TextureKind::Stripes,
        TextureKind::Rings,
        TextureKind::Marble,
        TextureKind::Wood,
        TextureKind::Granite,
        TextureKind::Ramp,
        TextureKind::Normal,
        TextureKind::Depth,
        TextureKind::Evals,
        TextureKind::Work,
        TextureKind::Iterations,
        TextureKind::Curvature,
    ];

    pub fn name(self) -> &'static str {
        match self {
            TextureKind::None => "none",
            TextureKind::Checker => "checker",
            TextureKind::Stripes => "stripes",
            TextureKind::Rings => "rings",
            TextureKind::Marble => "marble",
            TextureKind::Wood => "wood",
            TextureKind::Granite => "granite",
            TextureKind::Ramp => "ramp",
            TextureKind::Normal => "normal",
            TextureKind::Depth => "depth",
            TextureKind::Evals => "evals",
            TextureKind::Work => "work",
            TextureKind::Iterations => "iterations",
            TextureKind::Curvature => "curvature",
        }
    }

    pub fn parse(s: &str) -> Option<TextureKind> {
        TextureKind::ALL.into_iter().find(|k| k.name() == s.trim())
    }

    /// The view's code in the uniform block (`TX_*` in common.wgsl).
    pub fn code(self) -> u32 {
        self as u32
    }

    /// Whether this is a diagnostic view, drawn unlit, rather than a colour the lights shade.
    pub fn is_view(self) -> bool {
        self >= TextureKind::Normal
    }

    /// Whether the view is a heat map of a count, with its legend along the bottom edge.
    pub fn is_heat_map(self) -> bool {
        matches!(
            self,
            TextureKind::Evals | TextureKind::Work | TextureKind::Iterations
        )
    }
}

/// A texture and its parameters.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Texture {
    pub kind: TextureKind,
    /// Features per unit of model space.
    pub scale: f64,
    /// How far turbulence displaces the pattern, in periods.
    pub turbulence: f64,
    /// Octaves of turbulence (1 to 8).
    pub octaves: u32,
    /// The pattern's axis: 0 x, 1 y, 2 z.
    pub axis: u32,
    pub colors: [DVec3; 2],
    /// The count at the top of a heat map's scale (`evals`, `work`, `iterations`).
    pub max_evals: u32,
}

impl Default for Texture {
    fn default() -> Self {
        Texture::of(TextureKind::None)
    }
}

impl Texture {
    /// The kind with its own defaults.
    pub fn of(kind: TextureKind) -> Texture {
        let rgb = |r, g, b| DVec3::new(r, g, b);
        let (colors, turbulence, axis) = match kind {
            TextureKind::Checker => ([rgb(0.9, 0.9, 0.88), rgb(0.2, 0.2, 0.22)], 0.0, 2),
            TextureKind::Stripes => ([rgb(0.92, 0.78, 0.2), rgb(0.15, 0.15, 0.17)], 0.0, 0),
            TextureKind::Rings => ([rgb(0.9, 0.3, 0.2), rgb(0.95, 0.9, 0.8)], 0.0, 2),
            TextureKind::Marble => ([rgb(0.93, 0.91, 0.87), rgb(0.25, 0.27, 0.33)], 1.0, 0),
            TextureKind::Wood => ([rgb(0.78, 0.53, 0.27), rgb(0.42, 0.24, 0.1)], 0.35, 2),
            TextureKind::Granite => ([rgb(0.62, 0.6, 0.57), rgb(0.14, 0.13, 0.13)], 0.0, 2),
            TextureKind::Ramp => ([rgb(0.15, 0.3, 0.85), rgb(0.9, 0.25, 0.1)], 0.0, 2),
            _ => ([DVec3::ONE, DVec3::ZERO], 0.0, 2),
        };
        // Newton takes a few turns where the walk takes tens of intervals.
        let max_evals = if kind == TextureKind::Iterations {
            16
        } else {
            64
        };
        Texture {
            kind,
            scale: 1.0,
            turbulence,
            octaves: 4,
            axis,
            colors,
            max_evals,
        }
    }

    /// `kind[:key=value,...]`, as `--texture` and a pane's `+texture` give it.
    pub fn parse(spec: &str) -> Result<Texture, String> {
        let (name, params) = spec.split_once(':').unwrap_or((spec, ""));
        let kind = TextureKind::parse(name).ok_or_else(|| {
            let all: Vec<&str> = TextureKind::ALL.iter().map(|k| k.name()).collect();
            format!("`{}` is not a texture ({})", name.trim(), all.join(", "))
        })?;
        let mut t = Texture::of(kind);
        t.set_params(params)?;
        Ok(t)
    }

    /// Applies `key=value,...`: scale, turbulence, octaves, axis (x, y, z), color1 and color2 (hex
    /// `rrggbb`), max (a heat map's top).
    pub fn set_params(&mut self, params: &str) -> Result<(), String> {
        for item in params.split(',').map(str::trim).filter(|i| !i.is_empty()) {
            let (key, value) = item
                .split_once('=')
                .ok_or_else(|| format!("`{item}` is not key=value"))?;
            let (key, value) = (key.trim(), value.trim());
            let number = |lo: f64, hi: f64| {
                value
                    .parse::<f64>()
                    .ok()
                    .filter(|v| (lo..=hi).contains(v))
                    .ok_or_else(|| format!("{key}: `{value}` is not a number from {lo} to {hi}"))
            };
            match key {
                "scale" => self.scale = number(1e-6, 1e6)?,
                "turbulence" => self.turbulence = number(0.0, 100.0)?,
                "octaves" => self.octaves = number(1.0, 8.0)? as u32,
                "max" => self.max_evals = number(1.0, 1e9)? as u32,
                "axis" => {
                    self.axis = match value {
                        "x" => 0,
                        "y" => 1,
                        "z" => 2,
                        _ => return Err(format!("axis: `{value}` is not x, y or z")),
                    }
                }
                "color1" | "color2" => {
                    let hex = value.trim_start_matches('#');
                    let c = (hex.len() == 6)
                        .then(|| u32::from_str_radix(hex, 16).ok())
                        .flatten()
                        .ok_or_else(|| format!("{key}: `{value}` is not a colour rrggbb"))?;
                    let ch = |s: u32| f64::from((c >> s) & 255) / 255.0;
                    self.colors[usize::from(key == "color2")] = DVec3::new(ch(16), ch(8), ch(0));
                }
                _ => {
                    return Err(format!(
                        "`{key}` is not a texture parameter (scale, turbulence, octaves, axis, \
                         color1, color2, max)"
                    ))
                }
            }
        }
        Ok(())
    }

    /// The pattern's colour at `p` (CPU twin of `tx_colour` in shading.wgsl, in its f32 operations), for
    /// a pattern; `None` for no texture and the views. `box_min`/`box_max` are the scene's box.
    pub fn colour(&self, p: Vec3, box_min: Vec3, box_max: Vec3) -> Option<Vec3> {
        let t = pattern(self, p, box_min, box_max)?;
        let [c0, c1] = self.colors.map(|c| c.as_vec3());
        Some(c0 + (c1 - c0) * t)
    }
}

/// A 32-bit hash of a lattice point (shading.wgsl's `tx_hash`).
fn hash(x: i32, y: i32, z: i32) -> u32 {
    let mut h = (x as u32).wrapping_mul(73_856_093)
        ^ (y as u32).wrapping_mul(19_349_663)
        ^ (z as u32).wrapping_mul(83_492_791);
    h = (h ^ (h >> 16)).wrapping_mul(0x7feb_352d);
    h = (h ^ (h >> 15)).wrapping_mul(0x846c_a68b);
    h ^ (h >> 16)
}

/// The corner's gradient, each component in [-1, 1] from ten bits of its hash.
fn gradient(h: u32) -> Vec3 {
    let c = |s: u32| ((h >> s) & 1023) as f32 / 511.5 - 1.0;
    Vec3::new(c(0), c(10), c(20))
}

/// Gradient noise at `p`: 0 at lattice points, smooth between (shading.wgsl's `tx_noise`).
pub fn noise(p: Vec3) -> f32 {
    let i = p.floor();
    let f = p - i;
    let u = f * f * (Vec3::splat(3.0) - 2.0 * f);
    let (x, y, z) = (i.x as i32, i.y as i32, i.z as i32);
    let corner = |dx: i32, dy: i32, dz: i32| {
        let g = gradient(hash(
            x.wrapping_add(dx),
            y.wrapping_add(dy),
            z.wrapping_add(dz),
        ));
        g.dot(f - Vec3::new(dx as f32, dy as f32, dz as f32))
    };
    let mix = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let x00 = mix(corner(0, 0, 0), corner(1, 0, 0), u.x);
    let x10 = mix(corner(0, 1, 0), corner(1, 1, 0), u.x);
    let x01 = mix(corner(0, 0, 1), corner(1, 0, 1), u.x);
    let x11 = mix(corner(0, 1, 1), corner(1, 1, 1), u.x);
    mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z)
}

/// The sum of |noise| over `octaves` octaves, each twice the frequency and half the weight.
pub fn turbulence(p: Vec3, octaves: u32) -> f32 {
    let (mut sum, mut f) = (0.0, 1.0);
    for _ in 0..octaves {
        sum += noise(p * f).abs() / f;
        f *= 2.0;
    }
    sum
}

/// The pattern's blend from colour 1 (0) to colour 2 (1) at `p`.
fn pattern(t: &Texture, p: Vec3, box_min: Vec3, box_max: Vec3) -> Option<f32> {
    let s = t.scale as f32;
    let axis = t.axis.min(2) as usize;
    let along = p[axis];
    let across = {
        let mut q = p;
        q[axis] = 0.0;
        q.length()
    };
    let turb = || t.turbulence as f32 * turbulence(p * s, t.octaves);
    let fract = |v: f32| v - v.floor();
    let step = |edge: f32, v: f32| if v < edge { 0.0 } else { 1.0 };
    Some(match t.kind {
        TextureKind::Checker => {
            let c = (p * s).floor();
            let parity = (c.x + c.y + c.z) * 0.5;
            step(0.25, fract(parity))
        }
        TextureKind::Stripes => step(0.5, fract(along * s + turb())),
        TextureKind::Rings => step(0.5, fract(across * s + turb())),
        TextureKind::Marble => {
            0.5 + 0.5 * ((along * s + 4.0 * turb()) * std::f32::consts::PI).sin()
        }
        TextureKind::Wood => {
            let g = fract(across * s + turb());
            g * g
        }
        TextureKind::Granite => {
            let v = 2.5 * turbulence(p * (4.0 * s), t.octaves);
            smoothstep(0.35, 0.65, v)
        }
        TextureKind::Ramp => {
            let lo = box_min[axis];
            let hi = box_max[axis];
            ((along - lo) / (hi - lo)).clamp(0.0, 1.0)
        }
        _ => return None,
    })
}

fn smoothstep(e0: f32, e1: f32, v: f32) -> f32 {
    let t = ((v - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shaders_codes_are_the_kinds_codes() {
        let common = include_str!("../shaders/common.wgsl");
        for kind in TextureKind::ALL.into_iter().skip(1) {
            let line = format!(
                "const TX_{}: u32 = {}u;",
                kind.name().to_uppercase(),
                kind.code()
            );
            assert!(common.contains(&line), "common.wgsl lacks `{line}`");
        }
    }

    #[test]
    fn noise_is_zero_on_the_lattice_bounded_and_not_constant() {
        assert_eq!(noise(Vec3::new(3.0, -2.0, 7.0)), 0.0);
        let mut seen = Vec::new();
        for i in 0..1000 {
            let p = Vec3::new(
                i as f32 * 0.137,
                i as f32 * 0.071 - 20.0,
                (i % 37) as f32 * 0.29,
            );
            let n = noise(p);
            assert!(n.abs() <= 1.8, "{n} at {p}");
            seen.push(n);
        }
        let spread = seen.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        assert!(spread > 0.3, "{spread}");
        // Continuous: a small step moves it a little.
        let p = Vec3::new(0.3, 0.4, 0.5);
        assert!((noise(p) - noise(p + Vec3::splat(1e-4))).abs() < 1e-3);
    }

    #[test]
    fn parameters_parse_and_bad_ones_say_why() {
        let t = Texture::parse("marble:scale=2,turbulence=0.6,axis=y,color1=ff8000").unwrap();
        assert_eq!(t.kind, TextureKind::Marble);
        assert_eq!((t.scale, t.turbulence, t.axis), (2.0, 0.6, 1));
        assert_eq!(t.colors[0], DVec3::new(1.0, 128.0 / 255.0, 0.0));
        for (bad, why) in [
            ("velvet", "is not a texture"),
            ("wood:grain=2", "is not a texture parameter"),
            ("wood:scale=-1", "scale: `-1` is not a number"),
            ("wood:axis=w", "axis"),
            ("wood:color2=red", "not a colour"),
            ("wood:scale", "not key=value"),
        ] {
            let e = Texture::parse(bad).unwrap_err();
            assert!(e.contains(why), "{bad}: {e}");
        }
    }

    #[test]
    fn checker_alternates_between_its_two_colours() {
        let t = Texture::of(TextureKind::Checker);
        let (lo, hi) = (Vec3::splat(-2.0), Vec3::splat(2.0));
        let a = t.colour(Vec3::new(0.5, 0.5, 0.5), lo, hi).unwrap();
        let b = t.colour(Vec3::new(1.5, 0.5, 0.5), lo, hi).unwrap();
        // The blend's f32 rounding aside.
        assert!(
            (a - t.colors[0].as_vec3()).abs().max_element() < 1e-6,
            "{a}"
        );
        assert!(
            (b - t.colors[1].as_vec3()).abs().max_element() < 1e-6,
            "{b}"
        );
        assert!(Texture::of(TextureKind::Normal).colour(a, lo, hi).is_none());
    }
}
