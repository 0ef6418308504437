//! What a visitor edits, free of GPU and browser: a surface, the boundary
//! being drawn on it, the closed region's weights, and the plate parameters.
//!
//! The browser shell and the command line drive the same `Scene`; the
//! renderer only reads it. Every edit either succeeds or leaves the scene
//! exactly as it was.

use crate::deform::Weights;
use crate::disk_map::RadialMap;
use crate::mesh::Mesh;
use crate::pick::{self, SurfacePoint};
use crate::plate::{self, Material, PlateError};
use crate::region::{Boundary, Region, RegionError};
use crate::surfaces::BuiltinSurface;
use glam::{DVec2, DVec3, Vec3};

/// Why an edit was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The boundary does not make a usable region.
    #[error("{0}")]
    Region(#[from] RegionError),
    /// The plate parameters are unusable.
    #[error("{0}")]
    Plate(#[from] PlateError),
    /// The region holds no vertex of the mesh, so nothing would move.
    #[error(
        "the region is too small to contain any vertex of the mesh; draw a larger one or raise the resolution"
    )]
    EmptyRegion,
    /// A point could not be placed on the surface.
    #[error("point {0} is not on the surface")]
    OffSurface(usize),
}

/// One clicked boundary point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// Where it lies in the surface's (s, t) chart.
    pub chart: DVec2,
    /// Where it lies in space.
    pub position: Vec3,
}

/// A closed boundary with everything derived from it.
#[derive(Debug, Clone)]
pub struct ClosedRegion {
    map: RadialMap,
    weights: Weights,
    centre: DVec3,
}

impl ClosedRegion {
    /// The region's disk map.
    pub fn map(&self) -> &RadialMap {
        &self.map
    }

    /// Per-vertex weights on the scene's mesh.
    pub fn weights(&self) -> &Weights {
        &self.weights
    }

    /// The centre O on the surface (before displacement).
    pub fn centre(&self) -> DVec3 {
        self.centre
    }
}

/// The numbers shown beside the sliders.
#[derive(Debug, Clone, PartialEq)]
pub struct Readouts {
    /// Flexural rigidity D.
    pub rigidity: f64,
    /// Amplitude m = q / (64 D) per axis: the displacement of O.
    pub amplitude: DVec3,
    /// The largest displacement of any mesh vertex.
    pub max_displacement: f64,
    /// Vertices strictly inside the region (0 while the boundary is open).
    pub region_vertices: usize,
    /// The region's centre O on the surface, once the boundary is closed.
    pub centre: Option<DVec3>,
    /// Things that are allowed but worth saying (non-physical μ).
    pub warnings: Vec<String>,
}

/// The displacement at one surface point, evaluated from the map itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// The point snapped onto the surface.
    pub point: DVec3,
    /// Its disk radius, or None outside the region.
    pub rho: Option<f64>,
    /// m (ρ² − 1)² inside, zero outside.
    pub displacement: DVec3,
}

/// Segments drawn per boundary edge so that it follows a curved surface.
const SAMPLES_PER_EDGE: usize = 24;

/// A surface, a boundary on it and the plate that deforms its region.
#[derive(Debug, Clone)]
pub struct Scene {
    surface: BuiltinSurface,
    mesh: Mesh,
    points: Vec<BoundaryPoint>,
    closed: Option<ClosedRegion>,
    material: Material,
    load: DVec3,
    amplitude: DVec3,
    /// Weights of a region no longer shown, recycled by the next close.
    spare: Option<Weights>,
}

impl Scene {
    /// A built-in surface tessellated at `resolution` quads per side, with
    /// no boundary and the paper's base parameters (load q_z = 100).
    pub fn new(surface: BuiltinSurface, resolution: u32) -> Self {
        let material = Material::PAPER_BASE;
        let load = DVec3::new(0.0, 0.0, 100.0);
        let amplitude = load / (64.0 * material.rigidity());
        Scene {
            surface,
            mesh: surface.tessellate(resolution),
            points: Vec::new(),
            closed: None,
            material,
            load,
            amplitude,
            spare: None,
        }
    }

    /// The surface.
    pub fn surface(&self) -> BuiltinSurface {
        self.surface
    }

    /// The undeformed mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The boundary points placed so far.
    pub fn points(&self) -> &[BoundaryPoint] {
        &self.points
    }

    /// The closed region, if the boundary is closed.
    pub fn region(&self) -> Option<&ClosedRegion> {
        self.closed.as_ref()
    }

    /// The material.
    pub fn material(&self) -> Material {
        self.material
    }

    /// The load q (force per unit area, per axis).
    pub fn load(&self) -> DVec3 {
        self.load
    }

    /// The amplitude m = q / (64 D).
    pub fn amplitude(&self) -> DVec3 {
        self.amplitude
    }

    /// Adds a boundary point where a ray or snap met the mesh. A click after
    /// the boundary was closed starts a new boundary.
    pub fn add_point(&mut self, hit: SurfacePoint) {
        if self.open() {
            self.points.clear();
        }
        let chart = hit.chart(&self.mesh).unwrap_or_default();
        let chart = DVec2::new(chart.x as f64, chart.y as f64);
        self.points.push(BoundaryPoint {
            chart,
            position: self.surface.point(chart).as_vec3(),
        });
    }

    /// Adds the surface point closest to `point` (the command line's snapping).
    pub fn add_point_near(&mut self, point: Vec3) {
        let hit = pick::closest_point(&self.mesh, point);
        self.add_point(hit);
    }

    /// Removes the last point; a closed boundary reopens first. Returns
    /// false when there was nothing to remove.
    pub fn remove_last_point(&mut self) -> bool {
        self.open();
        self.points.pop().is_some()
    }

    /// Removes the boundary and its region.
    pub fn clear(&mut self) {
        self.open();
        self.points.clear();
    }

    /// Drops the closed region (keeping its buffers for the next one);
    /// true if there was one.
    fn open(&mut self) -> bool {
        match self.closed.take() {
            Some(region) => {
                self.spare = Some(region.weights);
                true
            }
            None => false,
        }
    }

    /// Closes the boundary from the last point to the first and computes
    /// the region's weights. On failure the open boundary stays as it was.
    pub fn close(&mut self) -> Result<(), SceneError> {
        let boundary = Boundary::new(self.points.iter().map(|p| p.chart))?;
        let region = Region::new(boundary)?;
        let map = RadialMap::new(&region);
        // Closing again (a repeated Enter) recomputes into the same buffers.
        self.open();
        let chart = self.mesh.chart().unwrap_or_default();
        let mut weights = self.spare.take().unwrap_or_else(|| Weights::none(0));
        weights.recompute(&self.mesh, chart, &map);
        if weights.region_vertices() == 0 {
            self.spare = Some(weights);
            return Err(SceneError::EmptyRegion);
        }
        self.closed = Some(ClosedRegion {
            centre: self.surface.point(map.centre()),
            map,
            weights,
        });
        Ok(())
    }

    /// Sets material and load together; on failure nothing changes.
    pub fn set_plate(&mut self, material: Material, load: DVec3) -> Result<(), PlateError> {
        self.amplitude = material.amplitude(load)?;
        self.material = material;
        self.load = load;
        Ok(())
    }

    /// The numbers for the readouts.
    pub fn readouts(&self) -> Readouts {
        let region = self.closed.as_ref();
        Readouts {
            rigidity: self.material.rigidity(),
            amplitude: self.amplitude,
            max_displacement: region.map_or(0.0, |r| r.weights.max_displacement(self.amplitude)),
            region_vertices: region.map_or(0, |r| r.weights.region_vertices()),
            centre: region.map(|r| r.centre),
            warnings: self
                .material
                .warnings()
                .iter()
                .map(ToString::to_string)
                .collect(),
        }
    }

    /// The mesh positions with the current deformation applied.
    pub fn deformed_positions(&self) -> Vec<Vec3> {
        match &self.closed {
            Some(region) => region
                .weights
                .displaced_positions(&self.mesh, self.amplitude),
            None => self.mesh.positions().to_vec(),
        }
    }

    /// The displacement at the surface point closest to `point`, from the
    /// disk map (exact, not interpolated between vertices).
    pub fn query(&self, point: Vec3) -> Query {
        let hit = pick::closest_point(&self.mesh, point);
        let chart = hit.chart(&self.mesh).unwrap_or_default();
        let chart = DVec2::new(chart.x as f64, chart.y as f64);
        let rho = self
            .closed
            .as_ref()
            .map(|r| r.map.rho(chart))
            .filter(|&rho| rho <= 1.0 + 1e-9);
        Query {
            point: self.surface.point(chart),
            rho,
            displacement: rho.map_or(DVec3::ZERO, |rho| plate::weight(rho) * self.amplitude),
        }
    }

    /// The boundary as a polyline on the surface, each edge sampled so that
    /// it follows the surface; closed (ending at the first point) once the
    /// region is closed.
    pub fn boundary_polyline(&self) -> Vec<Vec3> {
        let n = self.points.len();
        let edges = if self.closed.is_some() {
            n
        } else {
            n.saturating_sub(1)
        };
        let mut line = Vec::with_capacity(edges * SAMPLES_PER_EDGE + 1);
        for i in 0..edges {
            let (a, b) = (self.points[i].chart, self.points[(i + 1) % n].chart);
            for k in 0..SAMPLES_PER_EDGE {
                let st = a.lerp(b, k as f64 / SAMPLES_PER_EDGE as f64);
                line.push(self.surface.point(st).as_vec3());
            }
        }
        if let Some(last) = self.points.get(if self.closed.is_some() {
            0
        } else {
            n.wrapping_sub(1)
        }) {
            line.push(last.position);
        }
        line
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle_scene() -> Scene {
        let mut scene = Scene::new(BuiltinSurface::Plane, 64);
        for p in [
            Vec3::new(-2.0, -1.5, 0.0),
            Vec3::new(2.0, -1.5, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
        ] {
            scene.add_point_near(p);
        }
        scene
    }

    #[test]
    fn closing_a_triangle_gives_the_paper_base_case() {
        let mut scene = triangle_scene();
        scene.close().unwrap();
        let r = scene.readouts();
        assert!((r.rigidity - 0.915751).abs() < 1e-6);
        assert!((r.amplitude.z - 1.706250).abs() < 1e-6);
        assert!(r.region_vertices > 100);
        assert!(r.max_displacement <= r.amplitude.z && r.max_displacement > 0.95 * r.amplitude.z);
        let centre = r.centre.unwrap();
        assert!(
            (centre - DVec3::new(0.0, -1.0 / 3.0, 0.0)).length() < 1e-6,
            "{centre}"
        );
    }

    #[test]
    fn failed_edits_change_nothing() {
        let mut scene = Scene::new(BuiltinSurface::Plane, 16);
        scene.add_point_near(Vec3::ZERO);
        scene.add_point_near(Vec3::X);
        let before = scene.points().to_vec();
        assert_eq!(
            scene.close(),
            Err(SceneError::Region(RegionError::TooFewPoints(2)))
        );
        assert_eq!(scene.points(), &before[..]);
        let m = scene.amplitude();
        let bad = Material::new(1e-10, 0.0, 1e-10).unwrap();
        assert!(scene.set_plate(bad, DVec3::new(0.0, 0.0, 1e300)).is_err());
        assert_eq!(scene.amplitude(), m);
    }

    #[test]
    fn query_reads_the_map_not_the_vertices() {
        let mut scene = triangle_scene();
        scene.close().unwrap();
        let o = scene.region().unwrap().centre().as_vec3();
        let q = scene.query(o + Vec3::new(0.0, 0.0, 3.0));
        assert!(q.rho.unwrap() < 1e-6);
        assert!((q.displacement.z - 1.70625).abs() < 1e-6);
        assert_eq!(scene.query(Vec3::new(2.9, 2.9, 0.0)).rho, None);
    }

    #[test]
    fn clicking_after_closing_starts_afresh() {
        let mut scene = triangle_scene();
        scene.close().unwrap();
        scene.add_point_near(Vec3::ZERO);
        assert!(scene.region().is_none());
        assert_eq!(scene.points().len(), 1);
    }
}
