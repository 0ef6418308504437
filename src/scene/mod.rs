//! What a visitor edits: a surface, the boundary drawn on it, the plate and
//! the deformations applied — free of GPU, browser and command line.
//!
//! Layer 4 of the crate (see `lib.rs`). May use [`crate::plate`],
//! [`crate::geometry`], [`crate::map`], [`crate::io`] and [`crate::solve`]'s
//! jobs; must not use wgpu ([`crate::render`]) or anything of the browser.
//! Both shells drive the same [`Scene`], and every product rule about it
//! lives here, with native tests.
//!
//! This file holds the [`Scene`] (its state and its accessors); beside it
//! [`error`] says why an edit is refused, [`settings`] holds the settings
//! a visitor chooses and [`controls`] declares every setting and readout
//! once (the link, the element, the command line and the docs read or are
//! generated from it). The rest is in three folders by concern:
//!
//! - [`edit`]: what a visitor does to a scene — the boundary, closing it,
//!   the plate, apply and undo, the solves; it holds the region's and the
//!   history's types, and may change the scene's state;
//! - [`describe`]: what describes a scene — a [`SceneSpec`], a link, the
//!   paper's figures; it builds scenes through the public edits only;
//! - [`derived`]: what is computed from a scene for display — readouts,
//!   teaching views, queries, the deformed surface; it reads the scene
//!   through its public accessors only, and changes nothing.
//!
//! Which may use which: `edit` and [`controls`] use this file, [`error`]
//! and [`settings`]; `describe` and `derived` use those and the types `edit`
//! defines, never each other's files (but in tests); no file imports one
//! that imports it back.

pub mod controls;
pub mod derived;
pub mod describe;
pub mod edit;
pub mod error;
pub mod settings;
#[cfg(test)]
mod tests;

// The paths that code outside `scene` names: the shells, the tests, the
// benches and the fuzz crate.
pub use crate::map::outline::BoundaryPoint;
pub use derived::query::Query;
pub use derived::readouts::{Readouts, Value};
pub use derived::teaching;
pub use describe::spec::{SceneSpec, SpecError};
pub use describe::{link, presets, spec};
pub use edit::history::HISTORY_LIMIT;
pub use edit::placement::Placement;
pub use edit::region::ClosedRegion;
pub use error::SceneError;
pub use settings::{MapChoice, MapKind, Model, Refine, Settings, Shading, SolveMode, Tool};

use crate::geometry::mesh::Mesh;
use crate::geometry::mirror::Axis;
use crate::geometry::sculpted::SculptedSurface;
use crate::geometry::surfaces::{BuiltinSurface, Parametrization};
use crate::io::Imported;
use crate::map::mesh_region::Plane;
use crate::map::outline::{Outline, RegionChart};
use crate::map::weights::Weights;
use crate::plate::{Amplitude, Load, Material, PaintedLoad};
use edit::history::History;
use glam::{DVec2, DVec3, Vec3};

/// The most painted-load dabs a link carries (at most about 80 characters
/// each, so that the longest link stays within its limit); a scene with
/// more is linked without its load, and its readouts warn of it.
pub const LINK_DABS: usize = 64;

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
        /// The glTF node transform that placed the file's meshes, which an
        /// export writes back (see [`crate::io::export_in_frame`]).
        frame: Option<glam::Mat4>,
    },
}

/// A surface, a boundary on it and the plate that deforms its region.
///
/// Its state is private to `scene`: the edits (in [`edit`]) change it, the
/// accessors below read it.
#[derive(Debug, Clone)]
pub struct Scene {
    source: Source,
    mesh: Mesh,
    outline: Outline,
    closed: Option<ClosedRegion>,
    /// What the visitor chose beside the plate.
    settings: Settings,
    /// Whether solves run at once here or are handed out as jobs: the
    /// shell's choice, not the visitor's, so not one of the settings.
    solve_mode: SolveMode,
    /// Counts closed boundaries, so that an answer for an old one is dropped.
    generation: u64,
    /// Counts replacements of the mesh (refinements).
    mesh_generation: u64,
    material: Material,
    load: Load,
    /// The load's shape over the closed region: uniform, or painted.
    paint: PaintedLoad,
    amplitude: Amplitude,
    /// Weights of a region no longer shown, recycled by the next close.
    spare: Option<Weights>,
    history: History,
    /// Vertices whose position or normal the last apply, undo or redo changed.
    changed: Option<std::ops::RangeInclusive<u32>>,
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
                frame: imported.frame,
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
            settings: Settings::default(),
            solve_mode: SolveMode::default(),
            generation: 0,
            mesh_generation: 0,
            amplitude: material
                .amplitude_of(load)
                .unwrap_or(Amplitude::Fixed(DVec3::ZERO)),
            material,
            load,
            paint: PaintedLoad::UNIFORM,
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

    /// The glTF node transform that placed the mesh file's meshes, if it
    /// was one file with one: an export writes the mesh in that node's frame.
    pub fn file_frame(&self) -> Option<glam::Mat4> {
        match &self.source {
            Source::Imported { frame, .. } => *frame,
            Source::Builtin(_) => None,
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

    /// The load's shape: uniform, or painted on the region
    /// ([`Scene::paint_load`]).
    pub fn painted_load(&self) -> &PaintedLoad {
        &self.paint
    }

    /// The amplitude m = q / (64 D).
    pub fn amplitude(&self) -> Amplitude {
        self.amplitude
    }

    /// Applied deformations that can be undone.
    pub fn undo_depth(&self) -> usize {
        self.history.undo_depth()
    }

    /// Undone deformations that can be redone.
    pub fn redo_depth(&self) -> usize {
        self.history.redo_depth()
    }

    /// Counts replacements of the mesh (a refinement made or taken back):
    /// a shell that sees it change uploads the whole mesh again.
    pub fn mesh_generation(&self) -> u64 {
        self.mesh_generation
    }

    /// Every setting at once (see [`Scene::set_settings`]).
    pub fn settings(&self) -> Settings {
        self.settings
    }

    /// The model shown and applied.
    pub fn model(&self) -> Model {
        self.settings.model
    }

    /// The disk map asked for.
    pub fn map_choice(&self) -> MapChoice {
        self.settings.map
    }

    /// The mirror plane, if the mirror is on.
    pub fn mirror(&self) -> Option<Axis> {
        self.settings.mirror
    }

    /// What the colour map shows.
    pub fn shading(&self) -> Shading {
        self.settings.shading
    }

    /// Whether the exact plate is also solved when another model is shown.
    pub fn compare(&self) -> bool {
        self.settings.compare
    }

    /// Vertices of a chart region's solve mesh.
    pub fn solve_vertices(&self) -> u32 {
        self.settings.solve_vertices
    }

    /// How a small region on a mesh is refined.
    pub fn refine(&self) -> Refine {
        self.settings.refine
    }

    /// Where solves run.
    pub fn solve_mode(&self) -> SolveMode {
        self.solve_mode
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
