//! Regions drawn in one stroke: a lasso (press, drag round, release) and a
//! circle (press at the centre, drag out the radius). Each closes through
//! the same path as clicked points (maps, mirror, refinement, every model)
//! and is refused the same way (a stroke that crosses itself); a refused
//! stroke leaves the scene as it was. A region can also be given whole, as
//! points in space (the notebook widget's `boundary`), and read back so.

use super::{Session, SessionError};
use crate::geometry::geodesic::Distances;
use crate::geometry::pick::{self, SurfacePoint};
use crate::geometry::polyline;
use glam::{DVec2, DVec3, Vec2, Vec3};

/// The screen samples of a stroke that are cast onto the surface: a
/// stroke's pointer moves are thinned to this many first.
const SCREEN_SAMPLES: usize = 96;
/// The most points a lasso keeps.
pub const LASSO_POINTS: usize = 48;
/// Points a lasso is resampled to, evenly along the surface, before it is
/// simplified to at most [`LASSO_POINTS`].
const LASSO_SAMPLES: usize = 2 * LASSO_POINTS;
/// How far a simplified lasso may stray from the resampled one, as a
/// fraction of its length (0.1 %: on a circle about 28 points, which hold
/// its area to 1 %); doubled until at most [`LASSO_POINTS`] are left.
const LASSO_TOLERANCE: f32 = 1e-3;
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
        let even = polyline::even_along(&positions, LASSO_SAMPLES, false);
        let spaced: Vec<Vec3> = even
            .iter()
            .map(|&at| polyline::point_along(&positions, at))
            .collect();
        let mut tolerance = LASSO_TOLERANCE * polyline::length(&spaced, true);
        let kept = loop {
            let kept = polyline::simplify_loop(&spaced, tolerance);
            if kept.len() <= LASSO_POINTS || tolerance <= 0.0 || tolerance.is_nan() {
                break kept;
            }
            tolerance *= 2.0;
        };
        let mesh = self.scene.mesh();
        match self.scene.base_surface() {
            Some(_) => {
                // On a parametric surface the chart carries the stroke: its
                // points, interpolated at the kept arc lengths.
                let charts: Vec<DVec2> = hits
                    .iter()
                    .map(|h| h.chart(mesh).unwrap_or_default().as_dvec2())
                    .collect();
                let points: Vec<DVec2> = kept
                    .iter()
                    .map(|&k| {
                        let (i, f) = even[k];
                        charts[i].lerp(charts[(i + 1).min(charts.len() - 1)], f as f64)
                    })
                    .collect();
                self.place_chart_loop(&points)
            }
            None => {
                let near: Vec<SurfacePoint> = kept
                    .iter()
                    .map(|&k| pick::closest_point(mesh, spaced[k]))
                    .collect();
                self.place_loop(|scene| near.iter().try_for_each(|&h| scene.add_point(h)))
            }
        }
    }

    /// Closes a circle: its centre where `centre` (CSS pixels) meets the
    /// surface, its edge through where `edge` does. On a built-in surface
    /// it is a circle in the surface's chart; on a mesh file, which has no
    /// chart, a geodesic circle: the loop where the distance along the
    /// surface from the centre is the distance to the edge point.
    pub fn circle(&mut self, centre: Vec2, edge: Vec2) -> Result<(), SessionError> {
        if !(centre.is_finite() && edge.is_finite()) {
            return Err(SessionError::BadPixel);
        }
        let hit = |p: Vec2| {
            let ray = self.camera.ray_through(p, self.viewport.css);
            pick::raycast(self.scene.mesh(), &ray)
        };
        let (Some(c), Some(e)) = (hit(centre), hit(edge)) else {
            return Err(SessionError::Stroke(
                "the circle's centre and its edge both need to be on the surface".into(),
            ));
        };
        let mesh = self.scene.mesh();
        if self.scene.base_surface().is_none() {
            let mut distances = Distances::from_point(mesh, c);
            let radius = distances.at_point(e);
            let ring = distances
                .circle(radius)
                .map_err(|why| SessionError::Stroke(why.to_string()))?;
            let near: Vec<SurfacePoint> = polyline::even_along(&ring, CIRCLE_POINTS, true)
                .into_iter()
                .map(|at| pick::closest_point(mesh, polyline::point_along(&ring, at)))
                .collect();
            return self.place_loop(|scene| near.iter().try_for_each(|&h| scene.add_point(h)));
        }
        let (Some(c), Some(e)) = (c.chart(mesh), e.chart(mesh)) else {
            return Err(SessionError::Stroke(
                "the circle's centre and its edge both need to be on the surface".into(),
            ));
        };
        let (c, e) = (c.as_dvec2(), e.as_dvec2());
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
