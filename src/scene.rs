//! What a render sees: the bounding box, the camera, the ray-casting and shading settings. Pure math, shared
//! by the GPU ray caster and the CPU reference renderer, so both cast exactly the same rays.
//!
//! Camera convention (tests and users rely on it): pixel (i, j) counts i from the left and j from the top
//! and uses its centre, `u = (2(i+0.5)/W - 1)·W/H`, `v = 1 - 2(j+0.5)/H`. The basis is
//! `f = normalize(target - eye)`, `r = normalize(f × up)`, `u' = r × f`. Orthographic rays start at
//! `eye + half_height·(u·r + v·u')` and go along `f`; perspective rays start at `eye` and go along
//! `normalize(f + tan(fov/2)·(u·r + v·u'))`. Depth is the distance along the unit direction.

use crate::texture::TextureKind;
use glam::DVec3;

/// A ray `o + t d` with its direction's reciprocal, worked out once for all the boxes it is clipped
/// to: exact mode clips each ray to the model's box and to the box of each leaf it may meet, and a
/// ray's normalisation and divisions were about a sixth of the torus's root finding.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub o: DVec3,
    pub d: DVec3,
    inv: DVec3,
}

impl Ray {
    pub fn new(o: DVec3, d: DVec3) -> Ray {
        Ray {
            o,
            d,
            inv: d.recip(),
        }
    }
}

/// An axis-aligned box, hfp's `[-10,10]³` by default.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Default for Aabb {
    fn default() -> Self {
        Aabb {
            min: DVec3::splat(-10.0),
            max: DVec3::splat(10.0),
        }
    }
}

impl Aabb {
    /// The box with each face moved in, by `steps` bisections per face and `rounds` rounds over the
    /// six, as far as the slab it sweeps is one where `may(min, max)` says nothing can be: `None` when
    /// nothing can be in the whole box. A slab spans the rest of the box, which keeps an interval
    /// bound over it tight in the moving axis. What culling bounds a fold's rows and exact mode's
    /// leaves with.
    pub fn shrunk(
        &self,
        rounds: usize,
        steps: u32,
        may: impl Fn(DVec3, DVec3) -> bool,
    ) -> Option<Aabb> {
        let (mut lo, mut hi) = (self.min, self.max);
        if !may(lo, hi) {
            return None;
        }
        for _ in 0..rounds {
            for axis in 0..3 {
                for upper in [false, true] {
                    // The face moves to `outside`: the slab between them was proven empty.
                    let (mut inside, mut outside) = if upper {
                        (lo[axis], hi[axis])
                    } else {
                        (hi[axis], lo[axis])
                    };
                    for _ in 0..steps {
                        let mid = 0.5 * (inside + outside);
                        let (mut a, mut b) = (lo, hi);
                        if upper {
                            a[axis] = mid;
                        } else {
                            b[axis] = mid;
                        }
                        if may(a, b) {
                            inside = mid;
                        } else {
                            outside = mid;
                        }
                    }
                    if upper {
                        hi[axis] = outside;
                    } else {
                        lo[axis] = outside;
                    }
                }
            }
        }
        Some(Aabb { min: lo, max: hi })
    }

    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    pub fn diagonal(&self) -> f64 {
        (self.max - self.min).length()
    }

    /// The parameter range where the ray is inside the box, if any (slab method).
    pub fn clip(&self, origin: DVec3, dir: DVec3) -> Option<(f64, f64)> {
        self.clip_ray(&Ray::new(origin, dir))
    }

    /// [`Aabb::clip`] for a ray whose reciprocal is worked out already.
    pub fn clip_ray(&self, ray: &Ray) -> Option<(f64, f64)> {
        let a = (self.min - ray.o) * ray.inv;
        let b = (self.max - ray.o) * ray.inv;
        let lo = a.min(b);
        let hi = a.max(b);
        // NaN (a zero direction component with the origin on the slab) counts as unbounded: `max` and
        // `min` return the other operand where one is NaN.
        let t0 = lo.x.max(lo.y).max(lo.z).max(0.0);
        let t1 = hi.x.min(hi.y).min(hi.z).min(f64::INFINITY);
        (t0 <= t1).then_some((t0, t1))
    }
}

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Projection {
    /// Parallel rays (the paper's); the half height of the view.
    Ortho(f64),
    /// The vertical field of view in degrees.
    Perspective(f64),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub eye: DVec3,
    pub target: DVec3,
    pub up: DVec3,
    pub projection: Projection,
}

/// The rays of one image, with what every pixel's ray shares (the camera's basis, the tangent of half
/// the field of view) worked out once rather than per pixel: exact mode's root finder asks for one ray
/// per pixel.
#[derive(Clone, Copy, Debug)]
pub struct Rays {
    eye: DVec3,
    basis: Basis,
    size: (f64, f64),
    ortho: bool,
    /// The half height of an orthographic view, or the tangent of half a perspective one's field.
    scale: f64,
}

impl Rays {
    /// The ray through pixel (i, j): origin and unit direction.
    pub fn ray(&self, i: u32, j: u32) -> (DVec3, DVec3) {
        let (o, d) = self.through(i, j);
        (o, if self.ortho { d } else { d.normalize() })
    }

    /// [`Rays::ray`] with its direction not normalised, of length 1 or more (the view's axis plus an
    /// offset across it): a root finder that needs no unit direction skips a square root and a
    /// division, and scales t by the length at a hit only.
    pub fn through(&self, i: u32, j: u32) -> (DVec3, DVec3) {
        let (wf, hf) = self.size;
        let b = &self.basis;
        let u = (2.0 * (f64::from(i) + 0.5) / wf - 1.0) * wf / hf;
        let v = 1.0 - 2.0 * (f64::from(j) + 0.5) / hf;
        if self.ortho {
            (self.eye + self.scale * (u * b.r + v * b.u), b.f)
        } else {
            (self.eye, b.f + self.scale * (u * b.r + v * b.u))
        }
    }
}

/// The orthonormal basis of a camera.
#[derive(Clone, Copy, Debug)]
pub struct Basis {
    pub f: DVec3,
    pub r: DVec3,
    pub u: DVec3,
}

impl Camera {
    /// A camera on a sphere around `center`: azimuth from +x towards +y, elevation from the xy plane (z is
    /// up), both in degrees.
    pub fn orbit(
        center: DVec3,
        azimuth: f64,
        elevation: f64,
        distance: f64,
        projection: Projection,
    ) -> Camera {
        let (az, el) = (azimuth.to_radians(), elevation.to_radians());
        let dir = DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        // Looking straight down or up, z can't be the up vector.
        let up = if el.cos().abs() < 1e-9 {
            DVec3::Y
        } else {
            DVec3::Z
        };
        Camera {
            eye: center + dir * distance,
            target: center,
            up,
            projection,
        }
    }

    /// The default view of a box: from azimuth 30°, elevation 25°, at the distance where the box's
    /// corners just fit the view's height (and its width, for an image at least as wide as high), a 35°
    /// field of view. Fitting the corners rather than the box's bounding sphere makes the model fill the
    /// view: the sphere's view leaves a cube at about 60% of it, and a round model in its tight box at
    /// about half.
    pub fn framing(b: &Aabb) -> Camera {
        let corners = (0..8).map(|k: usize| {
            let pick = |bit: usize, axis: usize| {
                if k & bit == 0 {
                    b.min[axis]
                } else {
                    b.max[axis]
                }
            };
            DVec3::new(pick(1, 0), pick(2, 1), pick(4, 2))
        });
        Camera::fitting(b, corners, 0.0, 1.0)
    }

    /// The default direction onto the box `b` (azimuth 30°, elevation 25°, a 35° field of view), at
    /// the distance where every point, widened by `margin`, fits `fill` of the view's half height (and
    /// of its half width, for an image at least as wide as high). The eye stays in front of every point.
    /// The view is then centred on the points' image: in perspective a long model's near end looks
    /// larger than its far end, and a view centred on the box would leave the far side empty.
    pub fn fitting(
        b: &Aabb,
        points: impl IntoIterator<Item = DVec3>,
        margin: f64,
        fill: f64,
    ) -> Camera {
        let fov = 35.0f64;
        let (azimuth, elevation) = (30.0, 25.0);
        let points: Vec<DVec3> = points.into_iter().collect();
        let basis = Camera::orbit(
            b.center(),
            azimuth,
            elevation,
            1.0,
            Projection::Perspective(fov),
        )
        .basis();
        let fit = fill * (fov.to_radians() * 0.5).tan();
        // The distance from `c` at which every point fits; points project as (q·r, q·u) / (D + q·f).
        let distance = |c: DVec3| {
            let (mut distance, mut behind) = (0.0f64, 0.0f64);
            for p in &points {
                let q = *p - c;
                let side = q.dot(basis.r).abs().max(q.dot(basis.u).abs()) + margin;
                distance = distance.max(side / fit - q.dot(basis.f) + margin);
                behind = behind.max(margin - q.dot(basis.f));
            }
            distance.max(behind * 1.05).max(1e-9)
        };
        let mut c = b.center();
        let mut d = distance(c);
        for _ in 0..3 {
            // The middle of the points' image at this distance, moved to the centre of the view.
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for p in &points {
                let q = *p - c;
                let depth = d + q.dot(basis.f);
                for (k, v) in [q.dot(basis.r), q.dot(basis.u)].into_iter().enumerate() {
                    lo[k] = lo[k].min(v / depth);
                    hi[k] = hi[k].max(v / depth);
                }
            }
            if !(lo[0].is_finite() && lo[1].is_finite()) {
                break;
            }
            let (mx, my) = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
            c += (mx * basis.r + my * basis.u) * d;
            d = distance(c);
        }
        Camera::orbit(c, azimuth, elevation, d, Projection::Perspective(fov))
    }

    pub fn basis(&self) -> Basis {
        let f = (self.target - self.eye).normalize();
        let r = f.cross(self.up).normalize();
        let u = r.cross(f);
        Basis { f, r, u }
    }

    /// The ray through pixel (i, j) of a `w`×`h` image: origin and unit direction.
    pub fn ray(&self, i: u32, j: u32, w: u32, h: u32) -> (DVec3, DVec3) {
        self.rays(w, h).ray(i, j)
    }

    /// The rays of a `w`×`h` image, with what they share worked out once ([`Rays::ray`]).
    pub fn rays(&self, w: u32, h: u32) -> Rays {
        let (ortho, scale) = match self.projection {
            Projection::Ortho(half) => (true, half),
            Projection::Perspective(fov) => (false, (fov.to_radians() * 0.5).tan()),
        };
        Rays {
            eye: self.eye,
            basis: self.basis(),
            size: (f64::from(w), f64::from(h)),
            ortho,
            scale,
        }
    }

    /// Where a point lands in a `w`×`h` image, in pixels from the top left corner (pixel (i, j)'s
    /// centre is at (i + 0.5, j + 0.5)), and its depth along the view: the inverse of [`Camera::ray`].
    /// `None` for a point behind a perspective eye.
    pub fn project(&self, p: DVec3, w: u32, h: u32) -> Option<(f64, f64, f64)> {
        let b = self.basis();
        let d = p - self.eye;
        let (x, y, z) = (d.dot(b.r), d.dot(b.u), d.dot(b.f));
        let (u, v) = match self.projection {
            Projection::Ortho(half) => (x / half, y / half),
            Projection::Perspective(fov) => {
                if z <= 0.0 {
                    return None;
                }
                let t = (fov.to_radians() * 0.5).tan();
                (x / (z * t), y / (z * t))
            }
        };
        let (wf, hf) = (f64::from(w), f64::from(h));
        Some(((u * hf / wf + 1.0) * 0.5 * wf, (1.0 - v) * 0.5 * hf, z))
    }

    /// The world-space width of one pixel at the box centre: the finest detail the image can show there.
    pub fn pixel_footprint(&self, b: &Aabb, h: u32) -> f64 {
        let half = match self.projection {
            Projection::Ortho(half) => half,
            Projection::Perspective(fov) => {
                (b.center() - self.eye).length().max(1e-9) * (fov.to_radians() * 0.5).tan()
            }
        };
        2.0 * half / f64::from(h.max(1))
    }
}

/// A point light.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Light {
    pub position: DVec3,
    pub color: DVec3,
}

/// Phong material.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Material {
    pub color: DVec3,
    pub ambient: f64,
    pub diffuse: f64,
    pub specular: f64,
    pub shininess: f64,
    /// A solid texture or a diagnostic view in place of the colour ([`crate::texture`]); only the
    /// shading pass reads it, so a change shades the frame again without a trace.
    #[serde(default)]
    pub texture: crate::texture::Texture,
    /// A morph target's own texture, which the shading pass blends with `texture` (or with the
    /// colour, where that is none) by `target_weight`, the morph's time. A view never blends.
    #[serde(default)]
    pub target_texture: crate::texture::Texture,
    #[serde(default)]
    pub target_weight: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            color: DVec3::new(0.86, 0.62, 0.38),
            ambient: 0.18,
            diffuse: 0.75,
            specular: 0.35,
            shininess: 32.0,
            texture: crate::texture::Texture::default(),
            target_texture: crate::texture::Texture::default(),
            target_weight: 0.0,
        }
    }
}

/// The interval walk along each ray.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Sampling {
    /// One interval per pixel footprint (the default).
    Auto,
    /// This many intervals across the box diagonal.
    Steps(u32),
    /// Intervals of this length.
    Length(f64),
}

/// How a pane or a render finds the surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The paper's method: an interval walk along the ray, a sign change, Newton, on the GPU.
    General,
    /// Exact roots of polynomial CSG found on the CPU; normals and shading on the GPU.
    Exact,
    /// The same exact solution, solved per pixel on the GPU.
    Procedural,
    /// Interval arithmetic over ray segments: no inside run of at least the final length is missed.
    Robust,
}

impl Mode {
    pub const ALL: [Mode; 4] = [Mode::General, Mode::Exact, Mode::Procedural, Mode::Robust];

    /// The name used on the command line, in PNG metadata and in saved sessions.
    pub fn name(self) -> &'static str {
        match self {
            Mode::General => "general",
            Mode::Exact => "exact",
            Mode::Procedural => "procedural",
            Mode::Robust => "robust",
        }
    }

    /// Whether the mode draws the exact-root solution, which only some models have.
    pub fn needs_roots(self) -> bool {
        matches!(self, Mode::Exact | Mode::Procedural)
    }

    pub fn parse(s: &str) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| m.name() == s.trim())
    }
}

/// Everything a render needs besides the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub width: u32,
    pub height: u32,
    pub bbox: Aabb,
    pub camera: Camera,
    pub sampling: Sampling,
    pub newton_iterations: u32,
    /// Newton stops when |F| falls below this.
    pub tolerance: f64,
    /// The central-difference step of normals; `None` scales it to the box.
    pub normal_eps: Option<f64>,
    pub lights: [Light; 2],
    pub material: Material,
    pub background: DVec3,
    pub transparent: bool,
    pub params: Vec<f64>,
    /// Iterations a `while` loop may run per evaluation.
    pub loop_cap: u32,
    /// Robust mode's final segment length; `None` is a hundredth of the pixel footprint.
    pub final_length: Option<f64>,
    /// General mode starts each ray where the tile pass proved it outside up to (the same image, for
    /// fewer evaluations); off, every ray is walked from the box on, as in the paper. Off by default: the tile pass costs a driver compile of the model's interval
    /// form, which a software driver takes seconds over for some models, so it pays where one shader
    /// draws many frames.
    pub prune: bool,
}

/// The most intervals one ray may be cut into: a bound on per-pixel work whatever the settings say.
pub const MAX_STEPS: u32 = 1 << 16;

impl Settings {
    /// Whether a frame traced with `self` can be shaded again for `other`: they differ at most in what
    /// only the shading pass reads (lights, material, background, transparency).
    pub fn same_geometry(&self, other: &Settings) -> bool {
        let shaded_as_other = Settings {
            lights: other.lights,
            material: other.material,
            background: other.background,
            transparent: other.transparent,
            ..self.clone()
        };
        // The model pass computes the curvature view's curvatures only while it is on.
        let curvature = |s: &Settings| s.material.texture.kind == TextureKind::Curvature;
        shaded_as_other == *other && curvature(self) == curvature(other)
    }

    pub fn new(width: u32, height: u32, bbox: Aabb, camera: Camera) -> Settings {
        let b = camera.basis();
        let d = (camera.eye - camera.target).length().max(bbox.diagonal());
        Settings {
            width,
            height,
            bbox,
            camera,
            sampling: Sampling::Auto,
            newton_iterations: 8,
            tolerance: 1e-7,
            normal_eps: None,
            lights: [
                Light {
                    position: camera.eye + (b.u * 0.8 + b.r * 0.6) * d,
                    color: DVec3::splat(0.85),
                },
                Light {
                    position: camera.eye + (-b.r * 0.9 - b.u * 0.2) * d,
                    color: DVec3::splat(0.35),
                },
            ],
            material: Material::default(),
            background: DVec3::new(0.12, 0.13, 0.15),
            transparent: false,
            params: Vec::new(),
            loop_cap: 100_000,
            final_length: None,
            prune: false,
        }
    }

    /// Robust mode's final segment length: no inside run this long is missed.
    pub fn final_length(&self) -> f64 {
        self.final_length
            .unwrap_or_else(|| self.camera.pixel_footprint(&self.bbox, self.height) / 100.0)
    }

    /// The interval length along rays.
    pub fn step(&self) -> f64 {
        let diag = self.bbox.diagonal();
        let step = match self.sampling {
            Sampling::Auto => self.camera.pixel_footprint(&self.bbox, self.height),
            Sampling::Steps(n) => diag / f64::from(n.max(1)),
            Sampling::Length(l) => l,
        };
        step.max(diag / f64::from(MAX_STEPS))
    }

    pub fn eps(&self) -> f64 {
        // Small enough for detail, large enough that f32 cancellation in F(p+e) - F(p-e) stays invisible.
        self.normal_eps.unwrap_or(self.bbox.diagonal() * 1e-3)
    }

    /// `hypercast render` flags that reproduce these settings exactly (f64 values print in their shortest
    /// round-tripping form). Screenshots carry them, so any image can be rendered again headless.
    pub fn to_args(&self) -> Vec<String> {
        let v = |d: DVec3| format!("{},{},{}", d.x, d.y, d.z);
        let b = &self.bbox;
        let mut a = vec![
            format!("--size={}x{}", self.width, self.height),
            format!("--bbox={},{}", v(b.min), v(b.max)),
            format!("--eye={}", v(self.camera.eye)),
            format!("--target={}", v(self.camera.target)),
            format!("--up={}", v(self.camera.up)),
            match self.camera.projection {
                Projection::Ortho(h) => format!("--ortho={h}"),
                Projection::Perspective(f) => format!("--fov={f}"),
            },
        ];
        match self.sampling {
            Sampling::Auto => {}
            Sampling::Steps(n) => a.push(format!("--steps={n}")),
            Sampling::Length(l) => a.push(format!("--step={l}")),
        }
        a.push(format!("--newton={}", self.newton_iterations));
        a.push(format!("--tol={}", self.tolerance));
        if let Some(e) = self.normal_eps {
            a.push(format!("--eps={e}"));
        }
        a.push(format!("--background={}", v(self.background)));
        if self.transparent {
            a.push("--transparent".into());
        }
        for (k, l) in self.lights.iter().enumerate() {
            a.push(format!("--light{k}={},{}", v(l.position), v(l.color)));
        }
        let m = &self.material;
        a.push(format!("--color={}", v(m.color)));
        a.push(format!("--ambient={}", m.ambient));
        a.push(format!("--diffuse={}", m.diffuse));
        a.push(format!("--specular={}", m.specular));
        a.push(format!("--shininess={}", m.shininess));
        if !self.params.is_empty() {
            let p: Vec<String> = self.params.iter().map(f64::to_string).collect();
            a.push(format!("--params={}", p.join(",")));
        }
        a.push(format!("--loop-cap={}", self.loop_cap));
        if let Some(l) = self.final_length {
            a.push(format!("--final-length={l}"));
        }
        a
    }
}

/// `-- @bbox` and `-- @camera` lines in a model's leading comments.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Directives {
    pub bbox: Option<Aabb>,
    /// azimuth, elevation, distance.
    pub orbit: Option<(f64, f64, f64)>,
}

/// Reads the directives from the comment lines before the first code line. Malformed ones are reported
/// with their 1-based line number.
pub fn directives(text: &str) -> Result<Directives, (usize, String)> {
    let mut d = Directives::default();
    for (n, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let Some(comment) = t.strip_prefix("--") else {
            break;
        };
        let c = comment.trim();
        if let Some(rest) = c.strip_prefix("@bbox") {
            let v = numbers(rest).map_err(|e| (n + 1, format!("@bbox: {e}")))?;
            d.bbox = Some(bbox_from(&v).map_err(|e| (n + 1, format!("@bbox: {e}")))?);
        } else if let Some(rest) = c.strip_prefix("@camera") {
            let rest = rest.trim();
            let Some(vals) = rest.strip_prefix("orbit") else {
                return Err((
                    n + 1,
                    format!("@camera: expected `orbit az,el,dist`, found `{rest}`"),
                ));
            };
            let v = numbers(vals).map_err(|e| (n + 1, format!("@camera: {e}")))?;
            if v.len() != 3 || v[2] <= 0.0 {
                return Err((
                    n + 1,
                    "@camera orbit takes azimuth,elevation,distance (distance > 0)".into(),
                ));
            }
            d.orbit = Some((v[0], v[1], v[2]));
        }
    }
    Ok(d)
}

/// Parses `1,2.5,-3`.
pub fn numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|v| {
            let v = v.trim();
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("`{v}` is not a finite number"))
        })
        .collect()
}

/// hfp's `-b` forms: 1 value `v` → `[-|v|,|v|]³`, 2 values → `[lo,hi]³`, 3 → `[-X,X]×[-Y,Y]×[-Z,Z]`, 6 →
/// `xmin,ymin,zmin,xmax,ymax,zmax`.
pub fn bbox_from(v: &[f64]) -> Result<Aabb, String> {
    let b = match *v {
        [s] => Aabb {
            min: DVec3::splat(-s.abs()),
            max: DVec3::splat(s.abs()),
        },
        [lo, hi] => Aabb {
            min: DVec3::splat(lo),
            max: DVec3::splat(hi),
        },
        [x, y, z] => Aabb {
            min: -DVec3::new(x, y, z).abs(),
            max: DVec3::new(x, y, z).abs(),
        },
        [a, b, c, d, e, f] => Aabb {
            min: DVec3::new(a, b, c),
            max: DVec3::new(d, e, f),
        },
        _ => return Err(format!("expected 1, 2, 3 or 6 numbers, found {}", v.len())),
    };
    if !(b.min.cmplt(b.max).all()) {
        return Err("the box is empty: each minimum must be below its maximum".into());
    }
    Ok(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn project_undoes_ray() {
        for projection in [Projection::Ortho(1.5), Projection::Perspective(40.0)] {
            let cam = Camera {
                eye: DVec3::new(3.0, -4.0, 2.0),
                target: DVec3::new(0.1, 0.2, -0.3),
                up: DVec3::Z,
                projection,
            };
            for (i, j) in [(0, 0), (7, 3), (12, 9)] {
                let (o, d) = cam.ray(i, j, 13, 10);
                let (x, y, _) = cam.project(o + 2.5 * d, 13, 10).unwrap();
                assert!(
                    (x - (f64::from(i) + 0.5)).abs() < 1e-9,
                    "{projection:?}: {x}"
                );
                assert!(
                    (y - (f64::from(j) + 0.5)).abs() < 1e-9,
                    "{projection:?}: {y}"
                );
            }
        }
    }

    #[test]
    fn camera_convention() {
        let cam = Camera {
            eye: DVec3::new(0.0, 0.0, 10.0),
            target: DVec3::ZERO,
            up: DVec3::Y,
            projection: Projection::Ortho(2.0),
        };
        // f = -z, r = f × up = +x, u' = r × f = +y. Pixel (0, 0) of 4×2 is the top left.
        let (o, d) = cam.ray(0, 0, 4, 2);
        assert_eq!(d, DVec3::new(0.0, 0.0, -1.0));
        assert!(
            (o - DVec3::new(-1.5 * 2.0, 0.5 * 2.0, 10.0)).length() < 1e-12,
            "{o}"
        );
        let p = Camera {
            projection: Projection::Perspective(90.0),
            ..cam
        };
        let (o, d) = p.ray(1, 0, 2, 2);
        assert_eq!(o, cam.eye);
        let want = DVec3::new(0.5, 0.5, -1.0).normalize();
        assert!((d - want).length() < 1e-12, "{d}");
    }

    #[test]
    fn clipping_and_boxes() {
        let b = Aabb::default();
        assert_eq!(
            b.clip(DVec3::new(-20.0, 0.0, 0.0), DVec3::X),
            Some((10.0, 30.0))
        );
        assert_eq!(b.clip(DVec3::new(-20.0, 11.0, 0.0), DVec3::X), None);
        assert_eq!(b.clip(DVec3::ZERO, DVec3::Z), Some((0.0, 10.0)));
        assert_eq!(bbox_from(&[2.0]).unwrap().min, DVec3::splat(-2.0));
        assert!(bbox_from(&[1.0, 2.0, 3.0, 0.0, 5.0, 6.0]).is_err());
        assert!(bbox_from(&[1.0, 2.0, 3.0, 4.0]).is_err());
    }

    #[test]
    fn directives_are_read_from_leading_comments() {
        let d = directives("-- a torus\n-- @bbox -4,-4,-2,4,4,2\n-- @camera orbit 30,35,11\nt(x[3],a[1]){t=1;}\n-- @bbox 1")
            .unwrap();
        assert_eq!(d.bbox.unwrap().max, DVec3::new(4.0, 4.0, 2.0));
        assert_eq!(d.orbit, Some((30.0, 35.0, 11.0)));
        assert_eq!(directives("-- @bbox 1,2,x\n").unwrap_err().0, 1);
    }
}
