//! Displacements read off the disk map itself at any surface point, not
//! interpolated between vertices: the command line's `--query`.

use super::edit::Scene;
use crate::geometry::pick;
use crate::geometry::surfaces::Parametrization;
use crate::plate::{self, Amplitude};
use glam::{DVec2, DVec3, Vec3};

/// The displacement at one surface point, evaluated from the map itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// The point snapped onto the surface.
    pub point: DVec3,
    /// Its disk radius, or None outside the region.
    pub rho: Option<f64>,
    /// m (ρ² − 1)² inside (along the normal there for a normal load), zero outside.
    pub displacement: DVec3,
}

impl Scene {
    /// [`Scene::query`] with the point and the answer in the units of the
    /// scene's source (a mesh file's own).
    pub fn query_in_file_units(&self, point: DVec3) -> Query {
        let placement = self.placement();
        let q = self.query(placement.point_to_world(point).as_vec3());
        Query {
            point: placement.point_to_file(q.point),
            rho: q.rho,
            displacement: placement.vector_to_file(q.displacement),
        }
    }

    /// The displacement at the surface point closest to `point`, from the
    /// disk map (exact, not interpolated between vertices).
    pub fn query(&self, point: Vec3) -> Query {
        let hit = pick::closest_point(&self.mesh, point);
        let Some(region) = &self.closed else {
            return Query {
                point: hit.position.as_dvec3(),
                rho: None,
                displacement: DVec3::ZERO,
            };
        };
        let chart = match &region.chart.vertex_chart {
            Some(vertex_chart) => hit.interpolate(&self.mesh, vertex_chart),
            None => hit.chart(&self.mesh).unwrap_or_default(),
        };
        let normal = hit
            .interpolate(&self.mesh, self.mesh.normals())
            .normalize_or_zero()
            .as_dvec3();
        let mut q = self.query_chart(DVec2::new(chart.x as f64, chart.y as f64));
        if self.sculpted().is_none() {
            q.point = hit.position.as_dvec3();
        }
        if let (Amplitude::Normal(_), Some(rho)) = (self.amplitude, q.rho) {
            q.displacement = plate::weight(rho) * self.amplitude.at(normal);
        }
        q
    }

    /// The displacement at a chart point, from the disk map (for a normal
    /// load, along the surface normal there).
    pub fn query_chart(&self, chart: DVec2) -> Query {
        let region = self.closed.as_ref();
        let rho = region
            .map(|r| r.chart.map.rho(chart))
            .filter(|&rho| rho <= 1.0 + 1e-9);
        let (point, normal) = match self.sculpted() {
            Some(surface) => (
                surface.point(chart),
                crate::geometry::metric::normal(surface, chart),
            ),
            None => (
                region
                    .and_then(|r| r.chart.plane)
                    .map_or(DVec3::ZERO, |p| p.point(chart)),
                region.map_or(DVec3::Z, |r| r.chart.centre_normal),
            ),
        };
        Query {
            point,
            rho,
            displacement: rho.map_or(DVec3::ZERO, |rho| {
                plate::weight(rho) * self.amplitude.at(normal)
            }),
        }
    }
}
