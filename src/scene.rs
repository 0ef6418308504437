//! What a visitor edits, free of GPU and browser: a surface (built-in or
//! imported), the boundary being drawn on it, the closed region's weights,
//! the plate parameters, and the deformations already applied.
//!
//! The browser shell and the command line drive the same `Scene`; the
//! renderer only reads it. Every edit either succeeds or leaves the scene
//! exactly as it was.

use crate::deform::Weights;
use crate::disk_map::RadialMap;
use crate::io::Imported;
use crate::mesh::Mesh;
use crate::mesh_region::Plane;
use crate::outline::{Outline, OutlineError, RegionChart, Trace};
use crate::pick::{self, SurfacePoint};
use crate::plate::{self, Amplitude, Load, Material, PlateError};
use crate::region::RegionError;
use crate::sculpted::SculptedSurface;
use crate::surfaces::{BuiltinSurface, Parametrization};
use glam::{DVec2, DVec3, Vec3};

pub use crate::outline::{BoundaryPoint, nearest_copy};

/// Why an edit was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The boundary does not make a usable region.
    #[error("{0}")]
    Outline(#[from] OutlineError),
    /// The plate parameters are unusable.
    #[error("{0}")]
    Plate(#[from] PlateError),
    /// The region holds no vertex of the mesh, so nothing would move.
    #[error(
        "the region is too small to contain any vertex of the mesh; draw a larger one or raise the resolution"
    )]
    EmptyRegion,
    /// Apply needs a closed boundary.
    #[error("there is no closed region to apply; close a boundary first")]
    NothingToApply,
    /// Chart points only exist on parametric surfaces.
    #[error("an imported mesh has no (s, t) chart; place points on it by clicking")]
    NoChart,
}

impl From<RegionError> for SceneError {
    fn from(e: RegionError) -> Self {
        SceneError::Outline(e.into())
    }
}

/// A closed boundary with everything derived from it.
#[derive(Debug, Clone)]
pub struct ClosedRegion {
    chart: RegionChart,
    weights: Weights,
}

impl ClosedRegion {
    /// The region's disk map.
    pub fn map(&self) -> &RadialMap {
        &self.chart.map
    }

    /// Per-vertex weights on the scene's mesh.
    pub fn weights(&self) -> &Weights {
        &self.weights
    }

    /// The centre O on the surface (before displacement).
    pub fn centre(&self) -> DVec3 {
        self.chart.centre
    }

    /// The surface normal at O.
    pub fn centre_normal(&self) -> DVec3 {
        self.chart.centre_normal
    }
}

/// The numbers shown beside the sliders.
#[derive(Debug, Clone, PartialEq)]
pub struct Readouts {
    /// Flexural rigidity D.
    pub rigidity: f64,
    /// Where O moves: m for a fixed load, m along O's normal for a normal
    /// one (zero-length direction before a region is closed).
    pub amplitude: DVec3,
    /// The signed m of a load along the normal.
    pub normal_amplitude: Option<f64>,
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
    /// m (ρ² − 1)² inside (along the normal there for a normal load), zero outside.
    pub displacement: DVec3,
}

/// How an imported mesh was placed in view: world = (file − centre) × scale,
/// so that every mesh arrives about as big as the built-in surfaces, and
/// exports go back to the file's own units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// The file's bounding-box centre.
    pub centre: DVec3,
    /// World units per file unit.
    pub scale: f64,
}

impl Placement {
    /// Half the diagonal of the view box meshes are scaled to fit.
    const RADIUS: f64 = 3.0;

    /// The placement that centres `positions` and scales them to fit.
    pub fn fitting(positions: &[Vec3]) -> Self {
        let (lo, hi) = positions.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(p.as_dvec3()), hi.max(p.as_dvec3())),
        );
        let half = (hi - lo).length() * 0.5;
        Placement {
            centre: (lo + hi) * 0.5,
            scale: if half > 0.0 && half.is_finite() {
                Self::RADIUS / half
            } else {
                1.0
            },
        }
    }

    /// File units → world.
    pub fn to_world(&self, p: Vec3) -> Vec3 {
        ((p.as_dvec3() - self.centre) * self.scale).as_vec3()
    }

    /// World → file units.
    pub fn to_file(&self, p: Vec3) -> Vec3 {
        (p.as_dvec3() / self.scale + self.centre).as_vec3()
    }
}

/// Where the surface came from.
#[derive(Debug, Clone)]
pub enum Source {
    /// A built-in parametric surface, with what has been applied to it.
    Builtin(SculptedSurface),
    /// A mesh file: its name and how it was placed in view.
    Imported {
        /// The file's name.
        name: String,
        /// File units ↔ world.
        placement: Placement,
    },
}

/// An applied deformation, recorded sparsely for undo and redo: the
/// vertices it moved, where they were and their weights, the amplitude, and
/// the boundary for drawing it again.
#[derive(Debug, Clone)]
struct Applied {
    trace: Trace,
    amplitude: Amplitude,
    moved: Vec<u32>,
    before: Vec<Vec3>,
    weights: Vec<f32>,
}

impl Applied {
    /// Where the moved vertices go, on `mesh` as it was when this was
    /// applied: before + w m (along each vertex's normal for a normal load),
    /// the renderer's arithmetic, so apply and redo land on the same bits.
    fn after(&self, mesh: &Mesh) -> Vec<(u32, Vec3)> {
        self.moved
            .iter()
            .zip(&self.before)
            .zip(&self.weights)
            .map(|((&i, p), &w)| {
                (
                    i,
                    *p + w * displacement_direction(self.amplitude, mesh.normals()[i as usize]),
                )
            })
            .collect()
    }
}

/// What w multiplies at a vertex with this normal, in f32 as on the GPU.
fn displacement_direction(amplitude: Amplitude, normal: Vec3) -> Vec3 {
    match amplitude {
        Amplitude::Fixed(m) => m.as_vec3(),
        Amplitude::Normal(m) => normal * m as f32,
    }
}

/// Applied deformations kept for undo; older ones are dropped.
pub const HISTORY_LIMIT: usize = 200;

/// A surface, a boundary on it and the plate that deforms its region.
#[derive(Debug, Clone)]
pub struct Scene {
    source: Source,
    mesh: Mesh,
    outline: Outline,
    closed: Option<ClosedRegion>,
    material: Material,
    load: Load,
    amplitude: Amplitude,
    /// Weights of a region no longer shown, recycled by the next close.
    spare: Option<Weights>,
    history: Vec<Applied>,
    undone: Vec<Applied>,
    /// Vertices whose position or normal the last apply, undo or redo changed.
    changed: Option<std::ops::RangeInclusive<u32>>,
}

impl Scene {
    /// A built-in surface tessellated at `resolution` quads per side, with
    /// no boundary and the paper's base parameters (load q_z = 100).
    pub fn new(surface: BuiltinSurface, resolution: u32) -> Self {
        let mesh = surface.tessellate(resolution);
        let quads = resolution.clamp(1, 4096) as usize;
        Self::with(Source::Builtin(SculptedSurface::new(surface, quads)), mesh)
    }

    /// A scene on an imported mesh, placed in view (see [`Placement`]).
    pub fn imported(imported: Imported, name: impl Into<String>) -> Self {
        let placement = Placement::fitting(imported.mesh.positions());
        let positions: Vec<Vec3> = imported
            .mesh
            .positions()
            .iter()
            .map(|p| placement.to_world(*p))
            .collect();
        let mesh = Mesh::new(positions, imported.mesh.triangles().to_vec(), None).expect(
            "a placed valid mesh stays valid: the placement is finite and keeps the triangles",
        );
        Self::with(
            Source::Imported {
                name: name.into(),
                placement,
            },
            mesh,
        )
    }

    fn with(source: Source, mesh: Mesh) -> Self {
        let material = Material::PAPER_BASE;
        let load = Load::Fixed(DVec3::new(0.0, 0.0, 100.0));
        Scene {
            source,
            mesh,
            outline: Outline::default(),
            closed: None,
            amplitude: material
                .amplitude_of(load)
                .unwrap_or(Amplitude::Fixed(DVec3::ZERO)),
            material,
            load,
            spare: None,
            history: Vec::new(),
            undone: Vec::new(),
            changed: None,
        }
    }

    /// The range of vertices the last apply, undo or redo changed (their
    /// positions or normals), for re-uploading just those; None if none.
    pub fn changed_vertices(&self) -> Option<std::ops::RangeInclusive<u32>> {
        self.changed.clone()
    }

    /// Where the surface came from.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The built-in surface the scene is on, if it is on one.
    pub fn base_surface(&self) -> Option<BuiltinSurface> {
        self.sculpted().map(SculptedSurface::base)
    }

    /// The built-in surface with its applied deformations, if the scene is
    /// on one.
    pub fn sculpted(&self) -> Option<&SculptedSurface> {
        match &self.source {
            Source::Builtin(surface) => Some(surface),
            Source::Imported { .. } => None,
        }
    }

    /// The mesh, with applied deformations but not the current one.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The boundary points placed so far.
    pub fn points(&self) -> &[BoundaryPoint] {
        self.outline.points()
    }

    /// The closed region, if the boundary is closed.
    pub fn region(&self) -> Option<&ClosedRegion> {
        self.closed.as_ref()
    }

    /// The material.
    pub fn material(&self) -> Material {
        self.material
    }

    /// The load.
    pub fn load(&self) -> Load {
        self.load
    }

    /// The amplitude m = q / (64 D).
    pub fn amplitude(&self) -> Amplitude {
        self.amplitude
    }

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
                let mut outline = if self.closed.is_some() {
                    Outline::default()
                } else {
                    self.outline.clone()
                };
                outline.push_vertex(&self.mesh, hit)?;
                self.open();
                self.outline = outline;
                Ok(())
            }
        }
    }

    /// Adds a boundary point given by its chart coordinates (built-in surfaces).
    pub fn add_chart_point(&mut self, chart: DVec2) -> Result<(), SceneError> {
        if self.open() {
            self.outline.clear();
        }
        match &self.source {
            Source::Builtin(surface) => {
                self.outline.push_chart(surface, chart);
                Ok(())
            }
            Source::Imported { .. } => Err(SceneError::NoChart),
        }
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

    /// The region the current points would close into, without closing:
    /// for drawing the mapping while the boundary is being drawn.
    pub fn tentative_region(&self) -> Result<RegionChart, SceneError> {
        if let Some(region) = &self.closed {
            return Ok(region.chart.clone());
        }
        Ok(self.outline.region(self.sculpted(), &self.mesh)?)
    }

    /// The surface a region's chart maps onto: the parametric surface, or
    /// the projection plane of a region on a mesh.
    pub fn chart_surface(&self, region: &RegionChart) -> ChartSurface<'_> {
        match (self.sculpted(), region.plane) {
            (Some(surface), _) => ChartSurface::Sculpted(surface),
            (None, Some(plane)) => ChartSurface::Plane(plane),
            (None, None) => ChartSurface::Plane(Plane {
                origin: DVec3::ZERO,
                u: DVec3::X,
                v: DVec3::Y,
                normal: DVec3::Z,
            }),
        }
    }

    /// Closes the boundary from the last point to the first and computes
    /// the region's weights. On failure the open boundary stays as it was.
    pub fn close(&mut self) -> Result<(), SceneError> {
        let chart = self.outline.region(self.sculpted(), &self.mesh)?;
        // Closing again (a repeated Enter) recomputes into the same buffers.
        self.open();
        let mut weights = self.spare.take().unwrap_or_else(|| Weights::none(0));
        let vertex_chart = chart
            .vertex_chart
            .as_deref()
            .or(self.mesh.chart())
            .unwrap_or_default();
        weights.recompute(&self.mesh, vertex_chart, &chart.map);
        if weights.region_vertices() == 0 {
            self.spare = Some(weights);
            return Err(SceneError::EmptyRegion);
        }
        self.closed = Some(ClosedRegion { chart, weights });
        Ok(())
    }

    /// Sets material and load together; on failure nothing changes.
    pub fn set_plate(&mut self, material: Material, load: Load) -> Result<(), PlateError> {
        self.amplitude = material.amplitude_of(load)?;
        self.material = material;
        self.load = load;
        Ok(())
    }

    /// Bakes the current deformation into the mesh (and the parametric
    /// surface), so that a new region can be drawn on the result; the
    /// boundary is cleared. Undo takes it back.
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
            amplitude: self.amplitude,
            trace: region.chart.trace,
        };
        let after = step.after(&self.mesh);
        self.changed = self.mesh.move_vertices(after);
        self.history.push(step);
        if self.history.len() > HISTORY_LIMIT {
            self.history.remove(0);
        }
        self.undone.clear();
        self.spare = Some(region.weights);
        self.outline.clear();
        self.follow_mesh();
        Ok(())
    }

    /// Keeps the parametric surface in step with the mesh after vertices of
    /// the last (un)done step moved.
    fn follow_mesh(&mut self) {
        let moved = self
            .history
            .last()
            .map(|s| &s.moved)
            .into_iter()
            .chain(self.undone.last().map(|s| &s.moved));
        let moved: Vec<u32> = moved.flatten().copied().collect();
        let depth = self.history.len();
        if let Source::Builtin(surface) = &mut self.source {
            surface.follow(&self.mesh, &moved, depth);
        }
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
    /// exactly (only they and their neighbours' normals are touched). The
    /// current boundary is cleared. False if there is none.
    pub fn undo(&mut self) -> bool {
        let Some(step) = self.history.pop() else {
            return false;
        };
        self.clear();
        self.changed = self
            .mesh
            .move_vertices(step.moved.iter().copied().zip(step.before.iter().copied()));
        self.undone.push(step);
        self.follow_mesh();
        true
    }

    /// Applies again the last undone deformation. False if there is none.
    pub fn redo(&mut self) -> bool {
        let Some(step) = self.undone.pop() else {
            return false;
        };
        self.clear();
        let after = step.after(&self.mesh);
        self.changed = self.mesh.move_vertices(after);
        self.history.push(step);
        self.follow_mesh();
        true
    }

    /// Undoes every applied deformation: back to the loaded mesh (redo
    /// brings them back one by one). Returns how many were undone.
    pub fn reset(&mut self) -> usize {
        let mut count = 0;
        while self.undo() {
            count += 1;
        }
        count
    }

    /// The numbers for the readouts.
    pub fn readouts(&self) -> Readouts {
        let region = self.closed.as_ref();
        let normal = region.map_or(DVec3::ZERO, |r| r.chart.centre_normal);
        Readouts {
            rigidity: self.material.rigidity(),
            amplitude: self.amplitude.at(normal),
            normal_amplitude: match self.amplitude {
                Amplitude::Normal(m) => Some(m),
                Amplitude::Fixed(_) => None,
            },
            max_displacement: region.map_or(0.0, |r| {
                r.weights.max_displacement(self.amplitude.magnitude())
            }),
            region_vertices: region.map_or(0, |r| r.weights.region_vertices()),
            centre: region.map(|r| r.chart.centre),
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

    /// The current mesh, deformed, in the units it came in (an imported
    /// file's own units): for export.
    pub fn export_mesh(&self) -> Result<Mesh, crate::mesh::MeshError> {
        let mut positions = self.deformed_positions();
        if let Source::Imported { placement, .. } = &self.source {
            for p in &mut positions {
                *p = placement.to_file(*p);
            }
        }
        Mesh::with_seams(
            positions,
            self.mesh.triangles().to_vec(),
            None,
            self.mesh.seams().to_vec(),
        )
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
                crate::surface_metric::normal(surface, chart),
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

    /// The boundary as a polyline on the surface, following it; closed
    /// (ending at the first point) once the region is closed.
    pub fn boundary_polyline(&self) -> Vec<Vec3> {
        self.outline
            .polyline(self.sculpted(), &self.mesh, self.closed.is_some())
    }

    /// The boundaries of the applied deformations, drawn on the surface as
    /// it is now.
    pub fn applied_boundary_polylines(&self) -> Vec<Vec<Vec3>> {
        self.history
            .iter()
            .map(|step| step.trace.polyline(self.sculpted(), &self.mesh))
            .collect()
    }
}

/// The surface a region's chart maps onto, for measuring along it.
#[derive(Debug, Clone, Copy)]
pub enum ChartSurface<'a> {
    /// A built-in surface with its applied deformations.
    Sculpted(&'a SculptedSurface),
    /// The projection plane of a region on a mesh.
    Plane(Plane),
}

impl Parametrization for ChartSurface<'_> {
    fn point(&self, st: DVec2) -> DVec3 {
        match self {
            ChartSurface::Sculpted(s) => s.point(st),
            ChartSurface::Plane(p) => p.point(st),
        }
    }

    fn is_flat(&self) -> bool {
        match self {
            ChartSurface::Sculpted(s) => s.is_flat(),
            ChartSurface::Plane(_) => true,
        }
    }

    fn periods(&self) -> [Option<f64>; 2] {
        match self {
            ChartSurface::Sculpted(s) => s.periods(),
            ChartSurface::Plane(_) => [None, None],
        }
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
            scene.add_point_near(p).unwrap();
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
        scene.add_point_near(Vec3::ZERO).unwrap();
        scene.add_point_near(Vec3::X).unwrap();
        let before = scene.points().to_vec();
        assert_eq!(scene.close(), Err(RegionError::TooFewPoints(2).into()));
        assert_eq!(scene.points(), &before[..]);
        let m = scene.amplitude();
        let bad = Material::new(1e-10, 0.0, 1e-10).unwrap();
        assert!(
            scene
                .set_plate(bad, Load::Fixed(DVec3::new(0.0, 0.0, 1e300)))
                .is_err()
        );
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
        scene.add_point_near(Vec3::ZERO).unwrap();
        assert!(scene.region().is_none());
        assert_eq!(scene.points().len(), 1);
    }

    #[test]
    fn apply_undo_redo_give_back_exact_positions() {
        for load in [
            Load::Fixed(DVec3::new(0.0, 0.0, 100.0)),
            Load::Normal(-60.0),
        ] {
            let mut scene = Scene::new(BuiltinSurface::Dome, 48);
            scene.set_plate(Material::PAPER_BASE, load).unwrap();
            let flat = scene.mesh().positions().to_vec();
            for (s, t) in [(0.3, 0.3), (0.7, 0.3), (0.5, 0.7)] {
                scene.add_chart_point(DVec2::new(s, t)).unwrap();
            }
            scene.close().unwrap();
            let bulged = scene.deformed_positions();
            scene.apply().unwrap();
            assert_eq!(scene.mesh().positions(), &bulged[..]);
            assert!(scene.points().is_empty() && scene.region().is_none());
            assert!(scene.undo());
            assert_eq!(scene.mesh().positions(), &flat[..], "{load:?}");
            assert!(scene.redo());
            assert_eq!(scene.mesh().positions(), &bulged[..], "{load:?}");
            assert!(!scene.redo());
            assert_eq!(scene.reset(), 1);
            assert_eq!(scene.mesh().positions(), &flat[..]);
        }
    }

    #[test]
    fn a_second_region_is_drawn_on_the_applied_one() {
        let mut scene = triangle_scene();
        scene.close().unwrap();
        scene.apply().unwrap();
        // A point on top of the bulge sits at its height.
        scene.add_chart_point(DVec2::new(0.0, -0.33)).unwrap();
        assert!(scene.points()[0].position.z > 1.5);
    }

    #[test]
    fn a_normal_load_moves_along_the_normals() {
        let mut scene = Scene::new(BuiltinSurface::Sphere, 48);
        scene
            .set_plate(Material::PAPER_BASE, Load::Normal(100.0))
            .unwrap();
        for (s, t) in [(-0.5, -0.4), (0.5, -0.4), (0.5, 0.4), (-0.5, 0.4)] {
            scene.add_chart_point(DVec2::new(s, t)).unwrap();
        }
        scene.close().unwrap();
        let r = scene.readouts();
        let o = r.centre.unwrap();
        // O is on the equator at s = 0: its normal is +x, and it moves by m along it.
        assert!((o.normalize() - DVec3::X).length() < 1e-3, "{o}");
        assert!(
            (r.amplitude - DVec3::X * 1.70625).length() < 1e-2,
            "{}",
            r.amplitude
        );
        assert_eq!(r.normal_amplitude, Some(1.70625));
        for (p, q) in scene
            .mesh()
            .positions()
            .iter()
            .zip(scene.deformed_positions())
        {
            let moved = q - *p;
            if moved.length() > 1e-4 {
                assert!(
                    moved.normalize().dot(p.normalize()) > 0.999,
                    "moves outward, along the normal"
                );
            }
        }
    }

    #[test]
    fn a_boundary_round_the_sphere_is_refused() {
        let mut scene = Scene::new(BuiltinSurface::Sphere, 32);
        for k in 0..6 {
            scene
                .add_chart_point(DVec2::new(k as f64 * std::f64::consts::TAU / 6.0, 0.8))
                .unwrap();
        }
        let err = scene.close().unwrap_err();
        assert!(matches!(
            err,
            SceneError::Outline(OutlineError::WrapsAround(_))
        ));
        assert!(err.to_string().contains("pole"), "{err}");
    }
}
