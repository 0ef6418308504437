//! Painting the load with the pointer: a dab of the brush where the ray
//! through the pointer meets the surface (the scene's rules:
//! [`crate::scene::Scene::paint_load`]).

use super::{Session, SessionError};
use crate::geometry::pick;
use glam::{Vec2, Vec3};
use std::f32::consts::TAU;

/// Points of the brush's outline.
const BRUSH_RING_POINTS: usize = 40;

impl Session {
    /// Paints one dab of the load brush where the ray through `pixel` (CSS
    /// pixels) meets the surface, or with `remove` takes one away; false
    /// when the ray misses the surface. Refused, with the scene as it was,
    /// without a closed region or under a model of a uniform load.
    pub fn paint_load(&mut self, pixel: Vec2, remove: bool) -> Result<bool, SessionError> {
        if !pixel.is_finite() {
            return Err(SessionError::BadPixel);
        }
        self.scene.can_paint()?;
        let ray = self.camera.ray_through(pixel, self.viewport.css);
        let Some(hit) = pick::raycast(self.scene.mesh(), &ray) else {
            return Ok(false);
        };
        self.scene.paint_load(hit.position.as_dvec3(), remove)?;
        self.changes.weights = true;
        Ok(true)
    }

    /// Goes back to the uniform load q.
    pub fn reset_load(&mut self) {
        if !self.scene.painted_load().is_uniform() {
            self.scene.reset_load();
            self.changes.weights = true;
        }
    }

    /// Shows the load brush's outline where the ray through `pixel` meets
    /// the surface: a circle of the brush's radius on the surface's
    /// tangent plane there, drawn as the stroke preview is; hidden where the
    /// ray misses, and with `pixel` None. True when it is shown.
    pub fn preview_brush(&mut self, pixel: Option<Vec2>) -> bool {
        let hit = pixel.filter(|p| p.is_finite()).and_then(|p| {
            let ray = self.camera.ray_through(p, self.viewport.css);
            pick::raycast(self.scene.mesh(), &ray)
        });
        let Some(hit) = hit else {
            self.preview_stroke(&[]);
            return false;
        };
        let normal = hit
            .interpolate(self.scene.mesh(), self.scene.mesh().normals())
            .try_normalize()
            .unwrap_or(Vec3::Z);
        let (e1, e2) = normal.any_orthonormal_pair();
        let radius = self.scene.settings().brush_radius as f32;
        let pixels: Vec<Vec2> = (0..=BRUSH_RING_POINTS)
            .filter_map(|k| {
                let t = TAU * k as f32 / BRUSH_RING_POINTS as f32;
                let at = hit.position + radius * (t.cos() * e1 + t.sin() * e2);
                self.camera.project(at, self.viewport.css)
            })
            .collect();
        self.preview_stroke(&pixels);
        true
    }
}
