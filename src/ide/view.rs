//! What the user steers in the viewports: the camera of a pane ([`View`]) and the render settings that
//! every pane shares ([`Look`]). Both are plain data, saved with the session.

use crate::scene::{Aabb, Camera, Light, Material, Projection, Sampling, Settings};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The field of view of every IDE pane.
const FOV: f64 = 35.0;

/// An orbit camera around the box centre, with zoom and pan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct View {
    /// Degrees from +x towards +y.
    pub azimuth: f32,
    /// Degrees above the xy plane.
    pub elevation: f32,
    /// The framing distance divided by this.
    pub zoom: f32,
    /// The target's offset from the box centre along the camera's right and up, in units of the distance.
    pub pan: [f32; 2],
}

impl Default for View {
    fn default() -> Self {
        View {
            azimuth: 30.0,
            elevation: 25.0,
            zoom: 1.0,
            pan: [0.0, 0.0],
        }
    }
}

impl View {
    /// The view a model asks for with `-- @camera orbit az,el,dist` (its distance is the framing distance).
    pub fn of_model(orbit: Option<(f64, f64, f64)>) -> View {
        match orbit {
            Some((az, el, _)) => View {
                azimuth: az as f32,
                elevation: el as f32,
                ..View::default()
            },
            None => View::default(),
        }
    }

    pub fn camera(&self, bbox: &Aabb, framing: f64) -> Camera {
        let dist = framing / f64::from(self.zoom);
        let c = Camera::orbit(
            bbox.center(),
            f64::from(self.azimuth),
            f64::from(self.elevation),
            dist,
            Projection::Perspective(FOV),
        );
        let b = c.basis();
        let off = (b.r * f64::from(self.pan[0]) + b.u * f64::from(self.pan[1])) * dist;
        Camera {
            eye: c.eye + off,
            target: c.target + off,
            ..c
        }
    }

    /// Orbits by a drag of (dx, dy) points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.azimuth -= dx * 0.4;
        self.elevation = (self.elevation + dy * 0.4).clamp(-89.0, 89.0);
    }

    pub fn zoom_by(&mut self, factor: f32) {
        self.zoom = (self.zoom * factor).clamp(0.05, 50.0);
    }

    /// Pans by a drag of (dx, dy) points in a pane `side` points high, so the model follows the pointer.
    pub fn pan_by(&mut self, dx: f32, dy: f32, side: f32) {
        let per_point = 2.0 * (FOV.to_radians() as f32 * 0.5).tan() / side.max(1.0);
        self.pan[0] -= dx * per_point;
        self.pan[1] += dy * per_point;
    }

    /// The whole box in view, from the same direction.
    pub fn fit(&mut self) {
        self.zoom = 1.0;
        self.pan = [0.0, 0.0];
    }
}

/// How the panes find the surface: what a frame's trace depends on besides the camera and the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Tracing {
    pub sampling: Sampling,
    pub newton_iterations: u32,
    pub tolerance: f64,
    /// `None` scales the normals' step to the box.
    pub normal_eps: Option<f64>,
    /// `None`: the model's `-- @bbox`, else hfp's [-10,10]³.
    pub bbox: Option<Aabb>,
}

/// How the panes light what they found: a change here shades the frames on screen again, untraced.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Shading {
    /// Lights placed relative to the camera (the default), or fixed in the model's space.
    pub lights_follow_camera: bool,
    pub lights: [Light; 2],
    pub material: Material,
    pub background: DVec3,
}

/// The render settings the settings panel edits, shared by the panes (a pane may have its own material).
/// Saved flattened, as one object, so sessions written before the split still load.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Look {
    #[serde(flatten)]
    pub tracing: Tracing,
    #[serde(flatten)]
    pub shading: Shading,
}

impl Default for Tracing {
    fn default() -> Self {
        let s = defaults();
        Tracing {
            sampling: s.sampling,
            newton_iterations: s.newton_iterations,
            tolerance: s.tolerance,
            normal_eps: s.normal_eps,
            bbox: None,
        }
    }
}

impl Default for Shading {
    fn default() -> Self {
        let s = defaults();
        Shading {
            lights_follow_camera: true,
            lights: s.lights,
            material: s.material,
            background: s.background,
        }
    }
}

/// A render's defaults, which the panel's start from.
fn defaults() -> Settings {
    Settings::new(1, 1, Aabb::default(), Camera::framing(&Aabb::default()))
}

impl Look {
    /// Settings for a `width`×`height` render of a pane with `camera`.
    pub fn settings(
        &self,
        width: u32,
        height: u32,
        bbox: Aabb,
        camera: Camera,
        material: Option<&Material>,
        params: &[f64],
    ) -> Settings {
        let (t, sh) = (&self.tracing, &self.shading);
        let mut s = Settings::new(width, height, bbox, camera);
        s.sampling = t.sampling;
        s.newton_iterations = t.newton_iterations;
        s.tolerance = t.tolerance;
        s.normal_eps = t.normal_eps;
        for (l, mine) in s.lights.iter_mut().zip(&sh.lights) {
            l.color = mine.color;
            if !sh.lights_follow_camera {
                l.position = mine.position;
            }
        }
        s.material = *material.unwrap_or(&sh.material);
        s.background = sh.background;
        s.params = params.to_vec();
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panning_moves_eye_and_target_together() {
        let b = Aabb::default();
        let mut v = View::default();
        let c0 = v.camera(&b, 40.0);
        v.pan_by(-50.0, 0.0, 100.0);
        let c1 = v.camera(&b, 40.0);
        let r = c0.basis().r;
        // Dragging left by half the pane moves the camera right by a quarter of the view's height.
        let moved = (c1.target - c0.target).dot(r);
        let view_height = 2.0 * 40.0 * (FOV.to_radians() * 0.5).tan();
        assert!(
            (moved - view_height * 0.5).abs() < 1e-4 * view_height,
            "{moved}"
        );
        assert!(((c1.eye - c0.eye) - (c1.target - c0.target)).length() < 1e-9);
        v.fit();
        assert_eq!(v.camera(&b, 40.0), c0);
    }

    #[test]
    fn the_look_reaches_the_settings() {
        let mut look = Look::default();
        look.shading.lights_follow_camera = false;
        look.shading.lights[0].position = DVec3::new(1.0, 2.0, 3.0);
        look.shading.background = DVec3::ONE;
        let own = Material {
            shininess: 4.0,
            ..Material::default()
        };
        let b = Aabb::default();
        let s = look.settings(64, 64, b, Camera::framing(&b), Some(&own), &[2.0]);
        assert_eq!(s.lights[0].position, DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(s.material.shininess, 4.0);
        assert_eq!(
            (s.width, s.background, s.params),
            (64, DVec3::ONE, vec![2.0])
        );
        // Following the camera, the positions come from the view and only the colours from the look.
        look.shading.lights_follow_camera = true;
        let s = look.settings(64, 64, b, Camera::framing(&b), None, &[]);
        assert_ne!(s.lights[0].position, DVec3::new(1.0, 2.0, 3.0));
    }
}
