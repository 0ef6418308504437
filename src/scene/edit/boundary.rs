//! Putting the boundary down: points added by a click, by chart
//! coordinates or near a point in space, removed, cleared; the region they
//! would close into, and the boundary as drawn.

use crate::geometry::mesh::Mesh;
use crate::geometry::pick::{self, SurfacePoint};
use crate::map::outline::{Outline, RegionChart};
use crate::scene::{Scene, SceneError, Source};
use glam::{DVec2, Vec3};

impl Scene {
    /// Adds a boundary point where a ray or snap met the mesh. A click after
    /// the boundary was closed starts a new boundary. On a mesh the point
    /// snaps to a vertex and joins the previous one along edges.
    pub fn add_point(&mut self, hit: SurfacePoint) -> Result<(), SceneError> {
        match &self.source {
            Source::Builtin(_) => {
                let chart = hit.chart(&self.mesh).unwrap_or_default();
                self.add_chart_point(DVec2::new(chart.x as f64, chart.y as f64))
            }
            Source::Imported { .. } => {
                // A click after closing starts a new boundary on the mesh
                // the region was drawn on: a refined region's extra
                // vertices go with it (the surface is the same, so the
                // point is found again there).
                let (mut outline, mesh, hit) = match &self.closed {
                    Some(region) => match &region.refinement {
                        Some((_, drawn)) => (
                            Outline::default(),
                            drawn,
                            pick::closest_point(drawn, hit.position),
                        ),
                        None => (Outline::default(), &self.mesh, hit),
                    },
                    None => (self.outline.clone(), &self.mesh, hit),
                };
                outline.push_vertex(mesh, hit)?;
                self.open();
                self.outline = outline;
                Ok(())
            }
        }
    }

    /// Adds a boundary point given by its chart coordinates (built-in surfaces).
    pub fn add_chart_point(&mut self, chart: DVec2) -> Result<(), SceneError> {
        // Refused before anything changes: a closed region stays closed.
        if let Source::Imported { .. } = self.source {
            return Err(SceneError::NoChart);
        }
        if let Source::Builtin(surface) = &self.source {
            // A wrapping chart's boundary may cross its seam, so a little
            // beyond the domain is the same surface; far beyond (or not a
            // number) is no point of it.
            let (lo, hi) = surface.base().domain();
            let reach = hi - lo;
            if !(chart.cmpge(lo - reach).all() && chart.cmple(hi + reach).all()) {
                return Err(SceneError::OffChart { chart, lo, hi });
            }
        }
        if self.open() {
            self.outline.clear();
        }
        if let Source::Builtin(surface) = &self.source {
            self.outline.push_chart(surface, chart);
        }
        Ok(())
    }

    /// Adds the surface point closest to `point` (the command line's snapping).
    pub fn add_point_near(&mut self, point: Vec3) -> Result<(), SceneError> {
        let hit = pick::closest_point(&self.mesh, point);
        self.add_point(hit)
    }

    /// Removes the last point; a closed boundary reopens first. Returns
    /// false when there was nothing to remove.
    pub fn remove_last_point(&mut self) -> bool {
        self.open();
        self.outline.pop()
    }

    /// Removes the boundary and its region.
    pub fn clear(&mut self) {
        self.open();
        self.outline.clear();
        self.forget_load();
    }

    /// Puts `mesh` in place of the scene's (a refinement made or taken back).
    pub(super) fn replace_mesh(&mut self, mesh: Mesh) {
        self.mesh = mesh;
        self.mesh_generation += 1;
        self.spare = None;
    }

    /// Drops the closed region (keeping its buffers for the next one);
    /// true if there was one.
    pub(super) fn open(&mut self) -> bool {
        let _ = self.unrefine();
        match self.closed.take() {
            Some(region) => {
                self.spare = Some(region.weights);
                true
            }
            None => false,
        }
    }

    /// The region the current points would close into, without closing:
    /// for drawing the mapping while the boundary is being drawn.
    pub fn tentative_region(&self) -> Result<RegionChart, SceneError> {
        if let Some(region) = &self.closed {
            return Ok(region.parts[0].chart.clone());
        }
        Ok(self.outline.region(self.sculpted(), &self.mesh)?)
    }

    /// The boundary as a polyline on the surface, following it; closed
    /// (ending at the first point) once the region is closed.
    pub fn boundary_polyline(&self) -> Vec<Vec3> {
        self.outline
            .polyline(self.sculpted(), &self.mesh, self.closed.is_some())
    }
}
