//! What a visitor edits, free of GPU and browser: a surface, the boundary
//! being drawn on it, the closed region's weights, the plate parameters,
//! and the deformations already applied.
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
use crate::surface_metric;
use crate::surfaces::{BuiltinSurface, Parametrization};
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
    /// The boundary winds round a periodic chart coordinate (round a
    /// sphere's axis, a torus's tube).
    #[error("{0}")]
    WrapsAround(String),
    /// Apply needs a closed boundary.
    #[error("there is no closed region to apply; close a boundary first")]
    NothingToApply,
}

/// One clicked boundary point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// Where it lies in the surface's (s, t) chart; on a chart that wraps
    /// round, the copy nearest the previous point, so the boundary's chart
    /// polygon has no jumps.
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

/// A built-in surface with the deformations applied to it so far: still a
/// parametric surface, S'(s, t) = S(s, t) + Σ w_k(s, t) m_k, so boundaries
/// drawn after an apply follow the deformed surface and are measured on it.
#[derive(Debug, Clone)]
pub struct SculptedSurface {
    base: BuiltinSurface,
    applied: Vec<(RadialMap, DVec3)>,
}

impl SculptedSurface {
    /// The undeformed surface.
    pub fn base(&self) -> BuiltinSurface {
        self.base
    }

    /// How many deformations have been applied.
    pub fn applied(&self) -> usize {
        self.applied.len()
    }
}

impl Parametrization for SculptedSurface {
    fn point(&self, st: DVec2) -> DVec3 {
        self.applied
            .iter()
            .fold(self.base.point(st), |p, (map, m)| {
                p + plate::weight(map.rho(st)) * *m
            })
    }

    fn is_flat(&self) -> bool {
        self.base.is_flat() && self.applied.is_empty()
    }

    fn periods(&self) -> [Option<f64>; 2] {
        self.base.periods()
    }
}

/// An applied deformation, recorded sparsely for undo and redo: the
/// vertices it moved, where they were, and their weights.
#[derive(Debug, Clone)]
struct Applied {
    map: RadialMap,
    amplitude: DVec3,
    moved: Vec<u32>,
    before: Vec<Vec3>,
    weights: Vec<f32>,
}

impl Applied {
    /// Where the moved vertices go: before + w m, the same arithmetic as
    /// the renderer's, so apply and redo land on the same bits.
    fn after(&self) -> impl Iterator<Item = (u32, Vec3)> + '_ {
        let m = self.amplitude.as_vec3();
        self.moved
            .iter()
            .zip(&self.before)
            .zip(&self.weights)
            .map(move |((&i, p), &w)| (i, *p + w * m))
    }
}

/// Segments drawn per boundary edge so that it follows a curved surface.
const SAMPLES_PER_EDGE: usize = 24;

/// A surface, a boundary on it and the plate that deforms its region.
#[derive(Debug, Clone)]
pub struct Scene {
    surface: SculptedSurface,
    mesh: Mesh,
    points: Vec<BoundaryPoint>,
    closed: Option<ClosedRegion>,
    material: Material,
    load: DVec3,
    amplitude: DVec3,
    /// Weights of a region no longer shown, recycled by the next close.
    spare: Option<Weights>,
    history: Vec<Applied>,
    undone: Vec<Applied>,
}

impl Scene {
    /// A built-in surface tessellated at `resolution` quads per side, with
    /// no boundary and the paper's base parameters (load q_z = 100).
    pub fn new(surface: BuiltinSurface, resolution: u32) -> Self {
        let material = Material::PAPER_BASE;
        let load = DVec3::new(0.0, 0.0, 100.0);
        let amplitude = load / (64.0 * material.rigidity());
        Scene {
            surface: SculptedSurface {
                base: surface,
                applied: Vec::new(),
            },
            mesh: surface.tessellate(resolution),
            points: Vec::new(),
            closed: None,
            material,
            load,
            amplitude,
            spare: None,
            history: Vec::new(),
            undone: Vec::new(),
        }
    }

    /// The built-in surface the scene started from.
    pub fn base_surface(&self) -> BuiltinSurface {
        self.surface.base
    }

    /// The surface as it is now, with every applied deformation.
    pub fn surface(&self) -> &SculptedSurface {
        &self.surface
    }

    /// The mesh, with applied deformations but not the current one.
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
        let chart = hit.chart(&self.mesh).unwrap_or_default();
        self.add_chart_point(DVec2::new(chart.x as f64, chart.y as f64));
    }

    /// Adds a boundary point given by its chart coordinates.
    pub fn add_chart_point(&mut self, chart: DVec2) {
        if self.open() {
            self.points.clear();
        }
        let chart = match self.points.last() {
            Some(last) => nearest_copy(chart, last.chart, self.surface.periods()),
            None => chart,
        };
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

    /// The disk map the current points would make once closed, without
    /// closing: for drawing the mapping while the boundary is being drawn.
    pub fn tentative_map(&self) -> Result<RadialMap, SceneError> {
        if let Some(region) = &self.closed {
            return Ok(region.map.clone());
        }
        let chart: Vec<DVec2> = self.points.iter().map(|p| p.chart).collect();
        build_map(&self.surface, &chart)
    }

    /// Closes the boundary from the last point to the first and computes
    /// the region's weights. On failure the open boundary stays as it was.
    pub fn close(&mut self) -> Result<(), SceneError> {
        let chart: Vec<DVec2> = self.points.iter().map(|p| p.chart).collect();
        let map = build_map(&self.surface, &chart)?;
        // Closing again (a repeated Enter) recomputes into the same buffers.
        self.open();
        let vertex_chart = self.mesh.chart().unwrap_or_default();
        let mut weights = self.spare.take().unwrap_or_else(|| Weights::none(0));
        weights.recompute(&self.mesh, vertex_chart, &map);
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

    /// Bakes the current deformation into the mesh and the surface, so that
    /// a new region can be drawn on the result; the boundary is cleared.
    /// Undo takes it back.
    pub fn apply(&mut self) -> Result<(), SceneError> {
        let Some(region) = self.closed.take() else {
            return Err(SceneError::NothingToApply);
        };
        let samples = region.weights.samples();
        let moved: Vec<u32> = (0..samples.len() as u32)
            .filter(|&i| samples[i as usize].weight() > 0.0)
            .collect();
        let step = Applied {
            before: moved
                .iter()
                .map(|&i| self.mesh.positions()[i as usize])
                .collect(),
            weights: moved
                .iter()
                .map(|&i| samples[i as usize].weight())
                .collect(),
            moved,
            map: region.map,
            amplitude: self.amplitude,
        };
        self.mesh.move_vertices(step.after());
        self.surface
            .applied
            .push((step.map.clone(), step.amplitude));
        self.history.push(step);
        self.undone.clear();
        self.spare = Some(region.weights);
        self.points.clear();
        Ok(())
    }

    /// Applied deformations that can be undone.
    pub fn undo_depth(&self) -> usize {
        self.history.len()
    }

    /// Undone deformations that can be redone.
    pub fn redo_depth(&self) -> usize {
        self.undone.len()
    }

    /// Takes back the last applied deformation, restoring the moved vertices
    /// exactly. The current boundary is cleared. False if there is none.
    pub fn undo(&mut self) -> bool {
        let Some(step) = self.history.pop() else {
            return false;
        };
        self.clear();
        self.mesh
            .move_vertices(step.moved.iter().copied().zip(step.before.iter().copied()));
        self.surface.applied.pop();
        self.undone.push(step);
        true
    }

    /// Applies again the last undone deformation. False if there is none.
    pub fn redo(&mut self) -> bool {
        let Some(step) = self.undone.pop() else {
            return false;
        };
        self.clear();
        self.mesh.move_vertices(step.after());
        self.surface
            .applied
            .push((step.map.clone(), step.amplitude));
        self.history.push(step);
        true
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
        self.query_chart(DVec2::new(chart.x as f64, chart.y as f64))
    }

    /// The displacement at a chart point, from the disk map.
    pub fn query_chart(&self, chart: DVec2) -> Query {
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
        let chart: Vec<DVec2> = self.points.iter().map(|p| p.chart).collect();
        chart_polyline(&self.surface, &chart, self.closed.is_some())
    }
}

impl Scene {
    /// The boundaries of the applied deformations, drawn on the surface as
    /// it is now.
    pub fn applied_boundary_polylines(&self) -> Vec<Vec<Vec3>> {
        self.surface
            .applied
            .iter()
            .map(|(map, _)| chart_polyline(&self.surface, map.region().boundary().points(), true))
            .collect()
    }
}

/// A chart polygon (consecutive points at nearest copies) drawn on the
/// surface, each edge sampled so that it follows the surface.
fn chart_polyline(surface: &SculptedSurface, chart: &[DVec2], closed: bool) -> Vec<Vec3> {
    let n = chart.len();
    let edges = if closed { n } else { n.saturating_sub(1) };
    let mut line = Vec::with_capacity(edges * SAMPLES_PER_EDGE + 1);
    for i in 0..edges {
        let a = chart[i];
        let b = nearest_copy(chart[(i + 1) % n], a, surface.periods());
        for k in 0..SAMPLES_PER_EDGE {
            line.push(
                surface
                    .point(a.lerp(b, k as f64 / SAMPLES_PER_EDGE as f64))
                    .as_vec3(),
            );
        }
    }
    let end = if closed { 0 } else { n.wrapping_sub(1) };
    if let Some(last) = chart.get(end) {
        line.push(surface.point(*last).as_vec3());
    }
    line
}

/// The copy of chart point `x` nearest `near`, on a chart that wraps round
/// with `periods` (x itself on one that does not).
pub fn nearest_copy(x: DVec2, near: DVec2, periods: [Option<f64>; 2]) -> DVec2 {
    let mut d = x - near;
    if let Some(p) = periods[0] {
        d.x -= (d.x / p).round() * p;
    }
    if let Some(p) = periods[1] {
        d.y -= (d.y / p).round() * p;
    }
    near + d
}

/// The disk map of the region inside `chart` (a closed polygon, consecutive
/// points already at nearest copies), with arc length, centre and ρ measured
/// on `surface` unless it is flat.
fn build_map(surface: &SculptedSurface, chart: &[DVec2]) -> Result<RadialMap, SceneError> {
    let periods = surface.periods();
    if let (Some(first), Some(last)) = (chart.first(), chart.last()) {
        // Closing from the last point back to the first must land on the
        // first point itself, not a copy a period away: otherwise the loop
        // winds round the chart.
        let back = nearest_copy(*first, *last, periods);
        for axis in 0..2 {
            if (back[axis] - first[axis]).abs() > 1e-9 {
                return Err(SceneError::WrapsAround(surface.base.wrap_message(axis)));
            }
        }
    }
    let boundary = Boundary::new(chart.iter().copied())?;
    let (boundary, centre) = if surface.is_flat() {
        let centre = boundary.area_centroid();
        (boundary, centre)
    } else {
        let points = boundary.points();
        let lengths = (0..points.len())
            .map(|i| {
                surface_metric::segment_length(surface, points[i], points[(i + 1) % points.len()])
            })
            .collect();
        let (centre, _) = surface_metric::area_centroid(surface, points);
        (boundary.remeasured(lengths)?, centre)
    };
    let region = Region::with_centre(boundary, centre)?;
    let map = RadialMap::new(&region).with_periods(periods);
    Ok(if surface.is_flat() {
        map
    } else {
        map.measured_on(surface)
    })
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
        assert_eq!(scene.apply(), Err(SceneError::NothingToApply));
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

    #[test]
    fn apply_undo_redo_give_back_exact_positions() {
        let mut scene = triangle_scene();
        let flat = scene.mesh().positions().to_vec();
        scene.close().unwrap();
        let bulged = scene.deformed_positions();
        scene.apply().unwrap();
        assert_eq!(scene.mesh().positions(), &bulged[..]);
        assert!(scene.points().is_empty() && scene.region().is_none());
        // A second region on the bulge is measured on the deformed surface.
        assert!(!scene.surface().is_flat());
        assert!(scene.undo());
        assert_eq!(scene.mesh().positions(), &flat[..]);
        assert!(scene.surface().is_flat());
        assert!(scene.redo());
        assert_eq!(scene.mesh().positions(), &bulged[..]);
        assert!(!scene.redo());
    }

    #[test]
    fn a_boundary_round_the_sphere_is_refused() {
        let mut scene = Scene::new(BuiltinSurface::Sphere, 32);
        for k in 0..6 {
            scene.add_chart_point(DVec2::new(k as f64 * std::f64::consts::TAU / 6.0, 0.8));
        }
        let err = scene.close().unwrap_err();
        assert!(matches!(err, SceneError::WrapsAround(_)));
        assert!(err.to_string().contains("pole"), "{err}");
    }

    #[test]
    fn a_region_across_the_sphere_seam_deforms_both_sides() {
        let mut scene = Scene::new(BuiltinSurface::Sphere, 64);
        for (s, t) in [(-0.4, -0.3), (0.4, -0.3), (0.4, 0.3), (-0.4, 0.3)] {
            scene.add_chart_point(DVec2::new(s, t));
        }
        scene.close().unwrap();
        let chart = scene.mesh().chart().unwrap();
        let w = scene.region().unwrap().weights().samples();
        let near = |s: f32| {
            (0..chart.len())
                .filter(|&i| (chart[i].x - s).abs() < 0.05 && chart[i].y.abs() < 0.05)
                .any(|i| w[i].is_inside())
        };
        assert!(
            near(0.2) && near(std::f32::consts::TAU - 0.2),
            "vertices on both sides of s = 0 move"
        );
    }
}
