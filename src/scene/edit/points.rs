//! The [`Scene`] and every edit on it: the surface (built-in or imported),
//! the boundary being drawn, the closed region's weights, the plate
//! parameters, and the deformations already applied.
//!
//! Every edit either succeeds or leaves the scene exactly as it was.

use super::close::Refine;
use super::history::{Applied, History};
use super::placement::Placement;
use super::region::{ClosedRegion, MapChoice, Model, Shading};
use super::solves::SolveMode;
use crate::geometry::mesh::Mesh;
use crate::geometry::mirror::Axis;
use crate::geometry::pick::{self, SurfacePoint};
use crate::geometry::sculpted::SculptedSurface;
use crate::geometry::surfaces::{BuiltinSurface, Parametrization};
use crate::io::Imported;
use crate::map::mesh_region::Plane;
use crate::map::outline::{BoundaryPoint, Outline, OutlineError, RegionChart};
use crate::map::region::RegionError;
use crate::map::weights::Weights;
use crate::plate::{Amplitude, Load, Material, PlateError};
use crate::solve::job::DEFAULT_SOLVE_VERTICES;
use glam::{DVec2, DVec3, Vec3};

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
    /// A chart point far outside the surface's chart.
    #[error("the point ({}, {}) is off the surface: its chart runs from ({}, {}) to ({}, {})", short(chart.x), short(chart.y), short(lo.x), short(lo.y), short(hi.x), short(hi.y))]
    OffChart {
        /// The point.
        chart: DVec2,
        /// The chart's lower corner.
        lo: DVec2,
        /// Its upper corner.
        hi: DVec2,
    },
    /// Chart points only exist on parametric surfaces.
    #[error("an imported mesh has no (s, t) chart; place points on it by clicking")]
    NoChart,
    /// The mirror plane cannot be used on this surface.
    #[error("{0}")]
    Mirror(String),
    /// The drawn region and its mirror image share vertices.
    #[error(
        "the region and its mirror image overlap ({0} vertices are in both); draw the region \
         further from the mirror plane, or turn the mirror off"
    )]
    MirrorOverlaps(usize),
    /// A solve failed.
    #[error("{0}")]
    Solve(String),
}

/// A number as a message shows it: plainly where it is of a usual size,
/// else in scientific notation.
fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        let text = format!("{x:.4}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{x:.3e}")
    }
}

impl From<RegionError> for SceneError {
    fn from(e: RegionError) -> Self {
        SceneError::Outline(e.into())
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

/// A surface, a boundary on it and the plate that deforms its region.
#[derive(Debug, Clone)]
pub struct Scene {
    pub(in crate::scene) source: Source,
    pub(in crate::scene) mesh: Mesh,
    pub(in crate::scene) outline: Outline,
    pub(in crate::scene) closed: Option<ClosedRegion>,
    /// The model shown and applied.
    pub(in crate::scene) model: Model,
    /// The disk map asked for.
    pub(in crate::scene) map_choice: MapChoice,
    /// The mirror plane, if the mirror is on.
    pub(in crate::scene) mirror: Option<Axis>,
    /// What the colour map shows.
    pub(in crate::scene) shading: Shading,
    /// Whether solves run at once here or are handed out as jobs.
    pub(in crate::scene) solve_mode: SolveMode,
    /// Also solve the exact plate when another model is shown (to compare).
    pub(in crate::scene) compare: bool,
    /// Vertices of a chart region's solve mesh.
    pub(in crate::scene) solve_vertices: u32,
    /// Counts closed boundaries, so that an answer for an old one is dropped.
    pub(in crate::scene) generation: u64,
    /// Counts replacements of the mesh (refinements).
    pub(in crate::scene) mesh_generation: u64,
    /// How small regions on meshes are refined.
    pub(in crate::scene) refine: Refine,
    pub(in crate::scene) material: Material,
    pub(in crate::scene) load: Load,
    pub(in crate::scene) amplitude: Amplitude,
    /// Weights of a region no longer shown, recycled by the next close.
    pub(in crate::scene) spare: Option<Weights>,
    pub(in crate::scene) history: History,
    /// Vertices whose position or normal the last apply, undo or redo changed.
    pub(in crate::scene) changed: Option<std::ops::RangeInclusive<u32>>,
}

impl Scene {
    /// A built-in surface tessellated at `resolution` quads per side, with
    /// no boundary and the paper's base parameters (load q_z = 100).
    pub fn new(surface: BuiltinSurface, resolution: u32) -> Self {
        let mesh = surface.tessellate(resolution);
        let quads = resolution.clamp(1, crate::geometry::surfaces::MAX_RESOLUTION) as usize;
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
            model: Model::default(),
            map_choice: MapChoice::default(),
            mirror: None,
            shading: Shading::default(),
            solve_mode: SolveMode::default(),
            compare: false,
            solve_vertices: DEFAULT_SOLVE_VERTICES,
            generation: 0,
            mesh_generation: 0,
            refine: Refine::default(),
            amplitude: material
                .amplitude_of(load)
                .unwrap_or(Amplitude::Fixed(DVec3::ZERO)),
            material,
            load,
            spare: None,
            history: History::default(),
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

    /// How the scene's units relate to its source's: a mesh file's
    /// placement in view, the identity on a built-in surface.
    pub fn placement(&self) -> Placement {
        match &self.source {
            Source::Imported { placement, .. } => *placement,
            Source::Builtin(_) => Placement::IDENTITY,
        }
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
    }

    /// Drops the closed region (keeping its buffers for the next one);
    /// true if there was one.
    /// Puts `mesh` in place of the scene's (a refinement made or taken back).
    pub(in crate::scene) fn replace_mesh(&mut self, mesh: Mesh) {
        self.mesh = mesh;
        self.mesh_generation += 1;
        self.spare = None;
    }

    pub(in crate::scene) fn open(&mut self) -> bool {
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
        if self.closed.as_ref().is_some_and(|r| r.solving(self.model)) {
            return Err(SceneError::Solve(
                "the region is still being solved; apply once it is drawn".into(),
            ));
        }
        let Some(region) = self.closed.take() else {
            return Err(SceneError::NothingToApply);
        };
        let samples = region.weights.samples();
        let moved: Vec<u32> = (0..samples.len() as u32)
            .filter(|&i| samples[i as usize].weight() != 0.0)
            .collect();
        let step = Applied {
            mirror: self.mirror.map(|axis| {
                let mirrored = moved
                    .iter()
                    .map(|&i| samples[i as usize].mirror > 0.5)
                    .collect();
                (axis, mirrored)
            }),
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
            traces: region.parts.iter().map(|p| p.chart.trace.clone()).collect(),
            refinement: region.refinement.map(|(r, _)| r),
        };
        let after = step.after(&self.mesh);
        self.changed = self.mesh.move_vertices(after);
        self.history.push(step);
        self.spare = Some(region.weights);
        self.outline.clear();
        self.follow_mesh();
        Ok(())
    }

    /// Keeps the parametric surface in step with the mesh after vertices of
    /// the last (un)done step moved.
    fn follow_mesh(&mut self) {
        let moved = self.history.last_moved();
        let depth = self.history.undo_depth();
        if let Source::Builtin(surface) = &mut self.source {
            surface.follow(&self.mesh, &moved, depth);
        }
    }

    /// Applied deformations that can be undone.
    pub fn undo_depth(&self) -> usize {
        self.history.undo_depth()
    }

    /// Undone deformations that can be redone.
    pub fn redo_depth(&self) -> usize {
        self.history.redo_depth()
    }

    /// Takes back the last applied deformation, restoring the moved vertices
    /// exactly (only they and their neighbours' normals are touched). The
    /// current boundary is cleared. False if there is none.
    pub fn undo(&mut self) -> bool {
        if self.history.undo_depth() == 0 {
            return false;
        }
        self.clear();
        let mut unrefined = None;
        if let Some(step) = self.history.undo() {
            self.changed = self.mesh.move_vertices(step.undo_moves());
            // A refined step takes its new vertices and triangles with it.
            unrefined = step.refinement.as_ref().map(|r| r.undo(&self.mesh));
        }
        if let Some(Ok(mesh)) = unrefined {
            self.replace_mesh(mesh);
            self.changed = None;
        }
        self.follow_mesh();
        true
    }

    /// Applies again the last undone deformation. False if there is none.
    pub fn redo(&mut self) -> bool {
        if self.history.redo_depth() == 0 {
            return false;
        }
        self.clear();
        let refined = self
            .history
            .next_redo()
            .and_then(|step| step.refinement.as_ref())
            .map(|r| r.apply(&self.mesh));
        let was_refined = refined.is_some();
        if let Some(Ok(mesh)) = refined {
            self.replace_mesh(mesh);
        }
        if let Some(step) = self.history.redo() {
            let after = step.after(&self.mesh);
            self.changed = self.mesh.move_vertices(after);
        }
        if was_refined {
            self.changed = None;
        }
        self.follow_mesh();
        true
    }

    /// Counts replacements of the mesh (a refinement made or taken back):
    /// a shell that sees it change uploads the whole mesh again.
    pub fn mesh_generation(&self) -> u64 {
        self.mesh_generation
    }

    /// How a small region on a mesh is refined.
    pub fn refine(&self) -> Refine {
        self.refine
    }

    /// Sets how small regions on a mesh are refined (from the next close).
    pub fn set_refine(&mut self, refine: Refine) {
        self.refine = match refine {
            Refine::Vertices(n) => Refine::Vertices(n.clamp(1, Refine::MAX_VERTICES)),
            other => other,
        };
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

    /// The mesh positions with the current deformation applied.
    pub fn deformed_positions(&self) -> Vec<Vec3> {
        match &self.closed {
            Some(region) => region.weights.displaced_positions(
                &self.mesh,
                self.amplitude,
                self.mirror.map_or(Vec3::ZERO, |a| a.unit().as_vec3()),
            ),
            None => self.mesh.positions().to_vec(),
        }
    }

    /// The current mesh, deformed, in the units it came in (an imported
    /// file's own units): for export.
    pub fn export_mesh(&self) -> Result<Mesh, crate::geometry::mesh::MeshError> {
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
            .applied()
            .flat_map(|step| &step.traces)
            .map(|trace| trace.polyline(self.sculpted(), &self.mesh))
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
    fn a_chart_point_far_off_the_surface_is_refused_in_words() {
        let mut scene = Scene::new(BuiltinSurface::Plane, 16);
        scene.add_chart_point(DVec2::new(0.1, 0.2)).unwrap();
        for bad in [
            DVec2::new(-5.4e133, 0.0),
            DVec2::new(0.0, f64::NAN),
            DVec2::new(9.5, 0.0),
        ] {
            let err = scene.add_chart_point(bad).unwrap_err();
            assert!(
                err.to_string()
                    .contains("is off the surface: its chart runs from (-3, -3) to (3, 3)"),
                "{err}"
            );
        }
        assert_eq!(scene.points().len(), 1);
        // A little beyond the domain is allowed: a seam-crossing boundary.
        scene.add_chart_point(DVec2::new(8.5, 0.0)).unwrap();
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
