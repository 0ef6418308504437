//! The [`Scene`] and every edit on it: the surface (built-in or imported),
//! the boundary being drawn, the closed region's weights, the plate
//! parameters, and the deformations already applied.
//!
//! Every edit either succeeds or leaves the scene exactly as it was.

use super::history::{Applied, History};
use super::placement::Placement;
use super::region::{self, ClosedRegion, MapChoice, MapKind, Model, RegionPart, Shading};
use super::solves::{SolveMode, overlap};
use crate::geometry::mesh::Mesh;
use crate::geometry::metric;
use crate::geometry::mirror::{Axis, MirrorPlane};
use crate::geometry::pick::{self, SurfacePoint};
use crate::geometry::refine::{self, Refinement};
use crate::geometry::sculpted::SculptedSurface;
use crate::geometry::surfaces::{BuiltinSurface, Parametrization};
use crate::io::Imported;
use crate::map::mesh_region::Plane;
use crate::map::outline::{self, Trace};
use crate::map::outline::{BoundaryPoint, Outline, OutlineError, RegionChart};
use crate::map::region::RegionError;
use crate::map::weights::Weights;
use crate::names::UnknownName;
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

impl From<RegionError> for SceneError {
    fn from(e: RegionError) -> Self {
        SceneError::Outline(e.into())
    }
}

/// How small regions on a mesh are refined before they deform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Refine {
    /// To [`Refine::AUTO_VERTICES`] where a region holds fewer.
    #[default]
    Auto,
    /// Never.
    Off,
    /// To this many vertices where a region holds fewer.
    Vertices(usize),
}

impl Refine {
    /// The vertices "auto" refines a region to: enough for a bulge that
    /// looks smooth at the page's size (about 40 vertices across).
    pub const AUTO_VERTICES: usize = 1500;

    /// The most vertices a region may be refined to.
    pub const MAX_VERTICES: usize = 1_000_000;

    /// The vertex count a region is refined to, if any.
    pub fn target(self) -> Option<usize> {
        match self {
            Refine::Auto => Some(Self::AUTO_VERTICES),
            Refine::Off => None,
            Refine::Vertices(n) => Some(n),
        }
    }

    /// "auto", "off" or the count.
    pub fn name(self) -> String {
        match self {
            Refine::Auto => "auto".into(),
            Refine::Off => "off".into(),
            Refine::Vertices(n) => n.to_string(),
        }
    }
}

impl std::str::FromStr for Refine {
    type Err = UnknownName;

    /// "auto", "off" or a vertex count from 1 to a million.
    fn from_str(text: &str) -> Result<Self, UnknownName> {
        match text {
            "auto" => Ok(Refine::Auto),
            "off" => Ok(Refine::Off),
            n => match n.parse::<usize>() {
                Ok(n) if (1..=Self::MAX_VERTICES).contains(&n) => Ok(Refine::Vertices(n)),
                _ => Err(UnknownName::new(
                    "refinement",
                    text,
                    ["auto", "off", "a vertex count"],
                )),
            },
        }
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
    pub(super) source: Source,
    pub(super) mesh: Mesh,
    pub(super) outline: Outline,
    pub(super) closed: Option<ClosedRegion>,
    /// The model shown and applied.
    pub(super) model: Model,
    /// The disk map asked for.
    pub(super) map_choice: MapChoice,
    /// The mirror plane, if the mirror is on.
    pub(super) mirror: Option<Axis>,
    /// What the colour map shows.
    pub(super) shading: Shading,
    /// Whether solves run at once here or are handed out as jobs.
    pub(super) solve_mode: SolveMode,
    /// Also solve the exact plate when another model is shown (to compare).
    pub(super) compare: bool,
    /// Vertices of a chart region's solve mesh.
    pub(super) solve_vertices: u32,
    /// Counts closed boundaries, so that an answer for an old one is dropped.
    pub(super) generation: u64,
    /// Counts replacements of the mesh (refinements).
    pub(super) mesh_generation: u64,
    /// How small regions on meshes are refined.
    pub(super) refine: Refine,
    pub(super) material: Material,
    pub(super) load: Load,
    pub(super) amplitude: Amplitude,
    /// Weights of a region no longer shown, recycled by the next close.
    pub(super) spare: Option<Weights>,
    pub(super) history: History,
    /// Vertices whose position or normal the last apply, undo or redo changed.
    pub(super) changed: Option<std::ops::RangeInclusive<u32>>,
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
        // Refused before anything changes: a closed region stays closed.
        if let Source::Imported { .. } = self.source {
            return Err(SceneError::NoChart);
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
    fn open(&mut self) -> bool {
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

    /// Closes the boundary from the last point to the first and computes
    /// the region's weights (and, with the mirror on, its mirror image's).
    /// A region the paper's map cannot take gets a harmonic one (map
    /// "auto"); what needs a solve is solved at once where this build has
    /// the solver, else handed out by [`Scene::jobs`]. On failure the open
    /// boundary stays as it was.
    pub fn close(&mut self) -> Result<(), SceneError> {
        // Back to the mesh the boundary was drawn on, if a refined region
        // shows; a refused close (again, after a map or mirror change) puts
        // the refined mesh back under the region that still shows.
        let shown = self.unrefine();
        let result = self.close_on_drawn_mesh();
        if let (Err(_), Some((refinement, refined)), Some(region)) =
            (&result, shown, self.closed.as_mut())
        {
            let original = std::mem::replace(&mut self.mesh, refined);
            region.refinement = Some((refinement, original));
            self.mesh_generation += 1;
            self.spare = None;
        }
        result
    }

    fn close_on_drawn_mesh(&mut self) -> Result<(), SceneError> {
        let chart = self.outline.region(self.sculpted(), &self.mesh)?;
        let mut charts = vec![(chart, false)];
        if let Some(axis) = self.mirror {
            charts.push((self.mirrored_chart(axis)?, true));
        }
        let refined = self.refine_for(&mut charts)?;
        let result = self.close_charts(charts, refined.is_some());
        match (result, refined) {
            (Ok(()), Some(refined)) => {
                if let Some(region) = &mut self.closed {
                    region.refinement = Some(refined);
                }
                Ok(())
            }
            (Ok(()), None) => Ok(()),
            (Err(e), Some((_, original))) => {
                self.replace_mesh(original);
                Err(e)
            }
            (Err(e), None) => Err(e),
        }
    }

    /// On an imported mesh, where the region holds fewer vertices than the
    /// refinement asks for: splits its triangles (and closes the ring round
    /// them), puts the refined mesh in place and redraws `charts` on it;
    /// returns the refinement and the mesh as it was.
    fn refine_for(
        &mut self,
        charts: &mut [(RegionChart, bool)],
    ) -> Result<Option<(Refinement, Mesh)>, SceneError> {
        let Some(target) = self.refine.target() else {
            return Ok(None);
        };
        let mut faces: Vec<u32> = charts
            .iter()
            .filter_map(|(c, _)| c.faces.as_ref())
            .flatten()
            .copied()
            .collect();
        if faces.is_empty() || self.sculpted().is_some() {
            return Ok(None);
        }
        faces.sort_unstable();
        faces.dedup();
        let mut vertices: Vec<u32> = faces
            .iter()
            .flat_map(|&f| self.mesh.triangles()[f as usize])
            .collect();
        vertices.sort_unstable();
        vertices.dedup();
        let levels = refine::levels_for(vertices.len() / charts.len(), target);
        let Some(refinement) = Refinement::new(&self.mesh, &faces, levels) else {
            return Ok(None);
        };
        let refined = refinement
            .apply(&self.mesh)
            .map_err(|e| SceneError::Solve(format!("refining the region: {e}")))?;
        let original = std::mem::replace(&mut self.mesh, refined);
        for (chart, _) in charts.iter_mut() {
            let (Trace::Vertices(loop_), Some(corners)) = (&chart.trace, &chart.corners) else {
                continue;
            };
            let n = loop_.len();
            let finer: Vec<u32> = (0..n)
                .flat_map(|i| {
                    let along = refinement.edge(loop_[i], loop_[(i + 1) % n]);
                    along[..along.len() - 1].to_vec()
                })
                .collect();
            match outline::region_on_mesh(&self.mesh, finer, corners) {
                Ok(mut finer_chart) => {
                    // Drawn again after an apply as the visitor drew it.
                    finer_chart.trace = chart.trace.clone();
                    *chart = finer_chart;
                }
                Err(e) => {
                    self.mesh = original;
                    return Err(e.into());
                }
            }
        }
        self.mesh_generation += 1;
        Ok(Some((refinement, original)))
    }

    /// The mesh before a closed region's refinement, back in place.
    /// Puts back the mesh a refined region was drawn on; returns the
    /// refinement and the refined mesh, if there was one.
    fn unrefine(&mut self) -> Option<(Refinement, Mesh)> {
        let (refinement, original) = self.closed.as_mut()?.refinement.take()?;
        let refined = std::mem::replace(&mut self.mesh, original);
        self.mesh_generation += 1;
        self.spare = None;
        Some((refinement, refined))
    }

    /// Puts `mesh` in place of the scene's (a refinement made or taken back).
    fn replace_mesh(&mut self, mesh: Mesh) {
        self.mesh = mesh;
        self.mesh_generation += 1;
        self.spare = None;
    }

    fn close_charts(
        &mut self,
        charts: Vec<(RegionChart, bool)>,
        refined: bool,
    ) -> Result<(), SceneError> {
        let single = charts.len() == 1;
        let mut parts = Vec::with_capacity(charts.len());
        let mut dense = None;
        for (chart, mirrored) in charts {
            let (part, weights) = self.part(chart, mirrored)?;
            parts.push(part);
            dense = weights.filter(|_| single);
        }
        if let [a, b] = &parts[..] {
            let shared = overlap(&a.targets, &b.targets);
            if shared > 0 {
                return Err(SceneError::MirrorOverlaps(shared));
            }
        }
        // Closing again (a repeated Enter) recomputes into the same buffers.
        self.open();
        if refined {
            // The buffers were for the mesh before its refinement.
            self.spare = None;
        }
        self.generation += 1;
        // The paper's weights of one radial region are the ones its map
        // just gave: no second pass over the mesh.
        let fast = self.model == Model::Paper && self.shading == Shading::Displacement;
        let (weights, fresh) = match dense.filter(|_| fast) {
            Some(weights) => (weights, false),
            None => (self.spare.take().unwrap_or_else(|| Weights::none(0)), true),
        };
        let mut region = ClosedRegion {
            parts,
            weights,
            generation: self.generation,
            shown: Model::Paper,
            refinement: None,
            summary: Default::default(),
        };
        if fresh {
            region.reweigh(&self.mesh, self.model, self.shading);
        } else {
            region.summarise();
        }
        let empty = region.parts.iter().any(|p| p.targets.is_empty())
            || (!region.solving(self.model) && region.weights.region_vertices() == 0);
        if empty {
            self.spare = Some(region.weights);
            return Err(SceneError::EmptyRegion);
        }
        self.closed = Some(region);
        self.solve_inline()
    }

    /// One part of a region: its map, the display vertices it covers and,
    /// for the radial map, ρ there at once (with the paper's weights of the
    /// whole mesh, which a region of one radial part shows as they are).
    fn part(
        &self,
        chart: RegionChart,
        mirrored: bool,
    ) -> Result<(RegionPart, Option<Weights>), SceneError> {
        let kind = match (self.map_choice, &chart.radial) {
            (MapChoice::Radial, Err(e)) => return Err(SceneError::from(e.clone())),
            (MapChoice::Radial, Ok(_)) | (MapChoice::Auto, Ok(_)) => MapKind::Radial,
            (MapChoice::Harmonic, _) | (MapChoice::Auto, Err(_)) => MapKind::Harmonic,
        };
        let vertex_chart = chart
            .vertex_chart
            .as_deref()
            .or(self.mesh.chart())
            .unwrap_or_default();
        let mut dense = None;
        if let (MapKind::Radial, Ok(map)) = (kind, &chart.radial) {
            if !mirrored {
                let mut weights = self.spare_weights();
                weights.recompute(&self.mesh, vertex_chart, map);
                dense = Some(weights);
            }
        }
        let (targets, target_chart, rho) = match (&chart.faces, kind, &chart.radial) {
            // A mesh region covers its own triangles' vertices.
            (Some(faces), _, radial) => {
                let mut vertices: Vec<u32> = faces
                    .iter()
                    .flat_map(|&f| self.mesh.triangles()[f as usize])
                    .collect();
                vertices.sort_unstable();
                vertices.dedup();
                let points: Vec<DVec2> = vertices
                    .iter()
                    .map(|&v| vertex_chart[v as usize].as_dvec2())
                    .collect();
                let rho = match (kind, radial) {
                    (MapKind::Radial, Ok(map)) => {
                        Some(points.iter().map(|&p| map.rho(p).min(2.0) as f32).collect())
                    }
                    _ => None,
                };
                (vertices, points, rho)
            }
            (None, MapKind::Radial, Ok(map)) => {
                let weights = match &dense {
                    Some(weights) => weights.clone(),
                    None => {
                        let mut weights = Weights::none(0);
                        weights.recompute(&self.mesh, vertex_chart, map);
                        weights
                    }
                };
                let inside = weights.inside().to_vec();
                let points: Vec<DVec2> = inside
                    .iter()
                    .map(|&v| map.nearest_copy(vertex_chart[v as usize].as_dvec2()))
                    .collect();
                let rho = inside
                    .iter()
                    .map(|&v| weights.samples()[v as usize].rho)
                    .collect();
                (inside, points, Some(rho))
            }
            (None, _, _) => {
                let (targets, points) = region::chart_targets(&chart, vertex_chart);
                (targets, points, None)
            }
        };
        let centre = chart.centroid;
        let estimate = match self.sculpted() {
            Some(surface) if !surface.is_flat() => {
                let measure = |a: DVec2, b: DVec2| metric::segment_length(surface, a, b);
                region::estimate_for(&chart, centre, Some(&measure))
            }
            _ => region::estimate_for(&chart, centre, None),
        };
        let part = RegionPart {
            chart,
            kind,
            mirrored,
            targets,
            target_chart,
            rho,
            harmonic: None,
            exact: None,
            field: None,
            estimate,
            failure: None,
        };
        Ok((part, dense))
    }

    /// Buffers for a region's weights: the last region's if there are any.
    fn spare_weights(&self) -> Weights {
        Weights::none(0)
    }

    /// The mirror image of the current boundary's region across `axis`.
    fn mirrored_chart(&self, axis: Axis) -> Result<RegionChart, SceneError> {
        match self.sculpted() {
            Some(surface) => {
                let mirror = surface
                    .base()
                    .mirror_chart(axis)
                    .map_err(SceneError::Mirror)?;
                let mut outline = Outline::default();
                for p in self.outline.points() {
                    if let Some(chart) = p.chart {
                        outline.push_chart(surface, mirror(chart));
                    }
                }
                Ok(outline.region(Some(surface), &self.mesh)?)
            }
            None => {
                let (lo, hi) = self.mesh.bounds();
                let plane = MirrorPlane::for_box(lo.as_dvec3(), hi.as_dvec3(), Some(axis));
                let mut outline = Outline::default();
                for p in self.outline.points() {
                    let image = plane.point(p.position.as_dvec3()).as_vec3();
                    outline.push_vertex(&self.mesh, pick::closest_point(&self.mesh, image))?;
                }
                Ok(outline.region(None, &self.mesh)?)
            }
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
