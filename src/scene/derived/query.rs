//! Displacements read off the disk map itself at any surface point, not
//! interpolated between vertices: the command line's `--query`.

use crate::geometry::mirror::Axis;
use crate::geometry::pick;
use crate::geometry::surfaces::Parametrization;
use crate::plate::Amplitude;
use crate::scene::Model;
use crate::scene::Scene;
use crate::scene::edit::region::RegionPart;
use glam::{DVec2, DVec3, Vec3};

/// The displacement at one surface point, evaluated from the map itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// The point snapped onto the surface.
    pub point: DVec3,
    /// Its disk radius, or None outside the region.
    pub rho: Option<f64>,
    /// The shown model's displacement: m (ρ² − 1)² for the paper's (along
    /// the normal there for a normal load), zero outside.
    pub displacement: DVec3,
    /// The exact plate's displacement there, once it is solved.
    pub exact: Option<DVec3>,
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
            exact: q.exact.map(|e| placement.vector_to_file(e)),
        }
    }

    /// The displacement at the surface point closest to `point`, from the
    /// disk map (or the exact plate's solution) itself, not interpolated
    /// between vertices.
    pub fn query(&self, point: Vec3) -> Query {
        let hit = pick::closest_point(self.mesh(), point);
        let normal = hit
            .interpolate(self.mesh(), self.mesh().normals())
            .normalize_or_zero()
            .as_dvec3();
        let outside = Query {
            point: hit.position.as_dvec3(),
            rho: None,
            displacement: DVec3::ZERO,
            exact: None,
        };
        let Some(region) = self.region() else {
            return outside;
        };
        for part in &region.parts {
            let chart = match &part.chart.vertex_chart {
                Some(vertex_chart) => hit.interpolate(self.mesh(), vertex_chart),
                None => hit.chart(self.mesh()).unwrap_or_default(),
            };
            if !chart.is_finite() {
                continue;
            }
            let mut q = self.query_part(part, chart.as_dvec2(), normal);
            if q.rho.is_some() {
                q.point = match self.sculpted() {
                    Some(surface) => surface.point(chart.as_dvec2()),
                    None => hit.position.as_dvec3(),
                };
                return q;
            }
        }
        outside
    }

    /// The displacement at a chart point of the drawn region, from the disk
    /// map (for a normal load, along the surface normal there).
    pub fn query_chart(&self, chart: DVec2) -> Query {
        let (point, normal) = match self.sculpted() {
            Some(surface) => (
                surface.point(chart),
                crate::geometry::metric::normal(surface, chart),
            ),
            None => {
                let part = self.region().map(|r| &r.parts[0]);
                (
                    part.and_then(|p| p.chart.plane)
                        .map_or(DVec3::ZERO, |p| p.point(chart)),
                    part.map_or(DVec3::Z, |p| p.chart.centre_normal),
                )
            }
        };
        match self.region().map(|r| &r.parts[0]) {
            Some(part) => Query {
                point,
                ..self.query_part(part, chart, normal)
            },
            None => Query {
                point,
                rho: None,
                displacement: DVec3::ZERO,
                exact: None,
            },
        }
    }

    /// The displacement of one part at a chart point, by the model shown.
    fn query_part(&self, part: &RegionPart, chart: DVec2, normal: DVec3) -> Query {
        let rho = part.rho_at(chart);
        let exact_weight = part.exact_at(chart);
        let direction = displacement_vector(
            self.amplitude(),
            normal,
            part.mirrored.then_some(self.mirror()).flatten(),
        );
        let plan = self.plan();
        let shape = |r: f64| plan.shape(r);
        let weight = match self.model() {
            Model::Paper => rho.map(shape),
            Model::SizeAware => rho.map(|r| part.estimate.factor * shape(r)),
            Model::Exact => exact_weight.or(rho.map(shape)),
            Model::Large => part.large_at(chart, &plan).or(rho.map(shape)),
        };
        Query {
            point: DVec3::ZERO,
            rho,
            displacement: weight.map_or(DVec3::ZERO, |w| w * direction),
            exact: exact_weight.map(|w| w * direction),
        }
    }
}

/// What a weight multiplies at a point with `normal`: m, its mirror image
/// in a mirrored part, or m along the normal.
fn displacement_vector(amplitude: Amplitude, normal: DVec3, mirror: Option<Axis>) -> DVec3 {
    match (amplitude, mirror) {
        (Amplitude::Fixed(m), Some(axis)) => {
            let n = axis.unit();
            m - 2.0 * m.dot(n) * n
        }
        _ => amplitude.at(normal),
    }
}
