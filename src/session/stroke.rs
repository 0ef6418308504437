//! Regions drawn in one stroke: a lasso (press, drag round, release) and a
//! circle (press at the centre, drag out the radius). Each closes through
//! the same path as clicked points (maps, mirror, refinement, every model)
//! and is refused the same way (a stroke that crosses itself); a refused
//! stroke leaves the scene as it was. A region can also be given whole, as
//! points in space (the notebook widget's `boundary`), and read back so.

use super::{Session, SessionError};
use crate::geometry::pick::{self, SurfacePoint};
use glam::{DVec2, DVec3, Vec2, Vec3};

/// The screen samples of a stroke that are cast onto the surface: a
/// stroke's pointer moves are thinned to this many first.
const SCREEN_SAMPLES: usize = 96;
/// The most points a lasso keeps: evenly spaced along the surface.
pub const LASSO_POINTS: usize = 48;
/// Points of a drawn circle.
pub const CIRCLE_POINTS: usize = 48;

impl Session {
    /// Closes the region a lasso stroke outlines. `pixels` are the
    /// pointer's positions (CSS pixels) as it moved; those off the surface
    /// are dropped. The stroke is resampled to even spacing along the
    /// surface, at most [`LASSO_POINTS`] points, and closed.
    pub fn lasso(&mut self, pixels: &[Vec2]) -> Result<(), SessionError> {
        if pixels.iter().any(|p| !p.is_finite()) {
            return Err(SessionError::BadPixel);
        }
        let step = pixels.len().div_ceil(SCREEN_SAMPLES).max(1);
        let hits: Vec<SurfacePoint> = pixels
            .iter()
            .step_by(step)
            .filter_map(|&p| {
                let ray = self.camera.ray_through(p, self.viewport.css);
                pick::raycast(self.scene.mesh(), &ray)
            })
            .collect();
        if hits.len() < 3 {
            return Err(SessionError::Stroke(
                "the stroke needs to go round a region on the surface".into(),
            ));
        }
        let positions: Vec<Vec3> = hits.iter().map(|h| h.position).collect();
        let at = even_along(&positions, LASSO_POINTS);
        let mesh = self.scene.mesh();
        match self.scene.base_surface() {
            Some(_) => {
                // On a parametric surface the chart carries the stroke: its
                // points, interpolated at the even arc lengths.
                let charts: Vec<DVec2> = hits
                    .iter()
                    .map(|h| h.chart(mesh).unwrap_or_default().as_dvec2())
                    .collect();
                let points: Vec<DVec2> = at
                    .iter()
                    .map(|&(i, f)| charts[i].lerp(charts[(i + 1).min(charts.len() - 1)], f as f64))
                    .collect();
                self.place_chart_loop(&points)
            }
            None => {
                let near: Vec<SurfacePoint> = at
                    .iter()
                    .map(|&(i, f)| {
                        let p = positions[i].lerp(positions[(i + 1).min(positions.len() - 1)], f);
                        pick::closest_point(mesh, p)
                    })
                    .collect();
                self.place_loop(|scene| near.iter().try_for_each(|&h| scene.add_point(h)))
            }
        }
    }

    /// Closes a circle: its centre where `centre` (CSS pixels) meets the
    /// surface, its radius reaching where `edge` does, both measured in
    /// the surface's chart (built-in surfaces; on a mesh file the circle
    /// would have to be geodesic, which is not drawn yet).
    pub fn circle(&mut self, centre: Vec2, edge: Vec2) -> Result<(), SessionError> {
        if !(centre.is_finite() && edge.is_finite()) {
            return Err(SessionError::BadPixel);
        }
        if self.scene.base_surface().is_none() {
            return Err(SessionError::Stroke(
                "the circle tool draws on the built-in surfaces; on a mesh file use the lasso or points"
                    .into(),
            ));
        }
        let chart_at = |p: Vec2| {
            let ray = self.camera.ray_through(p, self.viewport.css);
            pick::raycast(self.scene.mesh(), &ray)
                .and_then(|h| h.chart(self.scene.mesh()))
                .map(|c| c.as_dvec2())
        };
        let (Some(c), Some(e)) = (chart_at(centre), chart_at(edge)) else {
            return Err(SessionError::Stroke(
                "the circle's centre and its edge both need to be on the surface".into(),
            ));
        };
        let radius = c.distance(e);
        let points: Vec<DVec2> = (0..CIRCLE_POINTS)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / CIRCLE_POINTS as f64;
                c + radius * DVec2::new(t.cos(), t.sin())
            })
            .collect();
        self.place_chart_loop(&points)
    }

    /// Closes the region whose boundary runs through `points`, in the
    /// file's units (a built-in surface's are its own), each snapped to the
    /// surface's nearest point: the command line's and the Python
    /// package's boundary. Refused like clicked points (fewer than 3, a
    /// loop that crosses itself, a point that is not a number), and then
    /// the scene is as it was.
    pub fn set_boundary(&mut self, points: &[DVec3]) -> Result<(), SessionError> {
        if let Some(i) = points.iter().position(|p| !p.is_finite()) {
            return Err(SessionError::Stroke(format!(
                "boundary point {} is not three numbers",
                i + 1
            )));
        }
        if points.len() < 3 {
            return Err(SessionError::Stroke(format!(
                "a boundary needs at least 3 points, not {}",
                points.len()
            )));
        }
        let placement = self.scene.placement();
        self.place_loop(|scene| {
            points
                .iter()
                .try_for_each(|&p| scene.add_point_near(placement.point_to_world(p).as_vec3()))
        })
    }

    /// The boundary's points placed so far, in the file's units (see
    /// [`Session::set_boundary`]).
    pub fn boundary_points(&self) -> Vec<DVec3> {
        let placement = self.scene.placement();
        self.scene
            .points()
            .iter()
            .map(|p| placement.point_to_file(p.position.as_dvec3()))
            .collect()
    }

    /// Shows a stroke being drawn: the pointer's path (CSS pixels) placed
    /// just in front of the eye, so that it draws over the surface exactly
    /// where the pointer went. An empty path hides it.
    pub fn preview_stroke(&mut self, pixels: &[Vec2]) {
        let ahead = (self.camera.distance * 0.02).max(2e-3);
        self.stroke_preview = pixels
            .iter()
            .filter(|p| p.is_finite())
            .map(|&p| {
                let ray = self.camera.ray_through(p, self.viewport.css);
                ray.origin + ray.direction.normalize_or_zero() * ahead
            })
            .collect();
        self.changes.overlay = true;
    }

    /// The stroke being drawn, as [`Session::preview_stroke`] placed it.
    pub fn stroke_preview(&self) -> &[Vec3] {
        &self.stroke_preview
    }

    fn place_chart_loop(&mut self, points: &[DVec2]) -> Result<(), SessionError> {
        self.place_loop(|scene| points.iter().try_for_each(|&p| scene.add_chart_point(p)))
    }

    /// Clears the boundary, places a loop's points and closes it; on a
    /// refusal the scene is put back as it was.
    fn place_loop(
        &mut self,
        place: impl FnOnce(&mut crate::scene::Scene) -> Result<(), crate::scene::SceneError>,
    ) -> Result<(), SessionError> {
        let before = self.scene.clone();
        self.scene.clear();
        let placed = place(&mut self.scene).and_then(|()| self.scene.close());
        if let Err(e) = placed {
            self.scene = before;
            return Err(e.into());
        }
        self.changes.weights = true;
        self.boundary_changed();
        Ok(())
    }
}

/// Where `count` points evenly spaced by arc length lie along the closed
/// polyline through `points` (the last point joins the first): each as
/// (segment start index, fraction along the segment to the next point).
fn even_along(points: &[Vec3], count: usize) -> Vec<(usize, f32)> {
    let n = points.len();
    let lengths: Vec<f32> = (0..n)
        .map(|i| points[i].distance(points[(i + 1) % n]))
        .collect();
    let total: f32 = lengths.iter().sum();
    // The closing segment is not walked: the loop closes there anyway.
    let open = total - lengths[n - 1];
    let count = count.max(3);
    let spacing = open / count as f32;
    let mut out = Vec::with_capacity(count);
    let (mut segment, mut walked) = (0usize, 0.0f32);
    for k in 0..count {
        let target = k as f32 * spacing;
        while segment + 1 < n - 1 && walked + lengths[segment] < target {
            walked += lengths[segment];
            segment += 1;
        }
        let f = if lengths[segment] > 0.0 {
            ((target - walked) / lengths[segment]).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push((segment, f));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_spacing_along_a_square() {
        let square = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
        // Open length 3 (the closing side is the loop's own): 6 points at 0.5.
        let at = even_along(&square, 6);
        let p: Vec<Vec3> = at
            .iter()
            .map(|&(i, f)| square[i].lerp(square[(i + 1) % 4], f))
            .collect();
        for w in p.windows(2) {
            assert!((w[0].distance(w[1]) - 0.5).abs() < 1e-6, "{p:?}");
        }
    }
}
