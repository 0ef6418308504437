//! A scene as a visitor works on it: the [`Scene`], the camera it is seen
//! through, and the choices a shell shows beside it (the force slider's
//! direction, what the overlay draws, the figure it came from) — every rule
//! a shell follows, in native code with native tests.
//!
//! Layer 5 of the crate (see `lib.rs`). May use everything below it and the
//! renderer's plain types; holds no GPU object. The browser's `PlateSculpt`
//! is a [`Session`] plus a device; the command line's figures are a session
//! drawn offscreen. [`draw`] turns a session into renderer calls for both.
//!
//! This file holds the [`Session`] (its state, its accessors, the
//! boundary, the plate, apply and undo, and the teaching views);
//! beside it, by concern:
//!
//! - [`links`]: a figure or a link's hash as the session's scene, and the
//!   session as a link;
//! - [`paint`]: the load painted with the pointer;
//! - [`surfaces`]: a built-in surface or a mesh file in place of the
//!   scene's, and the mesh written out;
//! - `settings`: any setting of the table ([`crate::scene::controls`]) by
//!   its key, set and read;
//! - [`solves`]: the model, the map and the mirror by name, and the solves
//!   as bytes for a worker;
//! - [`view`]: the viewport, the camera and the look of the surface;
//! - [`draw`]: what the renderer is given for a session, and when;
//! - `figure` (native): a figure drawn offscreen, for the command line.
//!
//! The files beside this one use [`Session`]'s state and its private
//! helpers here, and not one another.

pub mod draw;
#[cfg(not(target_arch = "wasm32"))]
pub mod figure;
pub mod handle;
pub mod links;
pub mod paint;
mod settings;
pub mod solves;
pub mod stroke;
pub mod surfaces;
pub mod view;

pub use links::{LinkOutcome, preset_menu};
pub use solves::JobBytes;
pub use view::Viewport;

use crate::geometry::camera::{CameraPose, OrbitCamera};
use crate::geometry::mesh::MeshError;
use crate::geometry::pick;
use crate::geometry::surfaces::{BuiltinSurface, DEFAULT_RESOLUTION, ResolutionError};
use crate::io::ImportError;
use crate::names::UnknownName;
use crate::plate::{ForceDirection, Material, PlateError};

use crate::scene::spec::SpecError;
use crate::scene::teaching::{self, MappingView, Profile};
use crate::scene::{Readouts, Scene, SceneError, SceneSpec, Value};
use draw::{Changes, OverlayOptions};
use glam::Vec2;

/// A click this close (CSS pixels) to the first point closes the boundary.
pub const CLOSE_RADIUS: f32 = 12.0;

/// Why a session refused an edit; the message is meant for the visitor.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SessionError {
    /// The scene refused it.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// Unusable plate parameters.
    #[error("{0}")]
    Plate(#[from] PlateError),
    /// A name that is not on its list.
    #[error("{0}")]
    Name(#[from] UnknownName),
    /// A grid that is too coarse or too fine.
    #[error("{0}")]
    Resolution(#[from] ResolutionError),
    /// A mesh file that cannot be read.
    #[error("{0}")]
    Import(#[from] ImportError),
    /// A scene that cannot be built.
    #[error("{0}")]
    Spec(#[from] SpecError),
    /// A link that cannot be used, in the link's terms.
    #[error("{0}")]
    Link(String),
    /// A mesh that cannot be exported.
    #[error("{0}")]
    Export(#[from] MeshError),
    /// A setting's value that its rule refuses.
    #[error("{0}")]
    Setting(#[from] crate::scene::controls::SettingError),
    /// A canvas position that is not a number.
    #[error("the click position is not a number")]
    BadPixel,
    /// A stroke (lasso, circle) that does not make a boundary.
    #[error("{0}")]
    Stroke(String),
    /// The handle cannot be pulled: no closed region, a region that does
    /// not move, or its line seen end on.
    #[error("there is no handle to pull here: close a region, and look at it from the side")]
    NoHandle,
}

/// What a click did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Click {
    /// A boundary point was placed.
    Added,
    /// The click landed on the first point and closed the boundary.
    Closed,
    /// Nothing of the surface is under the cursor.
    Missed,
}

impl Click {
    /// "added", "closed" or "missed".
    pub fn name(self) -> &'static str {
        match self {
            Click::Added => "added",
            Click::Closed => "closed",
            Click::Missed => "missed",
        }
    }
}

/// The plate parameters as the sliders show them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateControls {
    /// The material.
    pub material: Material,
    /// The force's signed magnitude along `direction`.
    pub q: f64,
    /// The force's direction.
    pub direction: ForceDirection,
}

/// The teaching views' data for one boundary, or why there is none.
type Teaching = Result<(MappingView, Profile), String>;

/// A scene, its camera and the choices shown beside it.
#[derive(Debug, Clone)]
pub struct Session {
    scene: Scene,
    camera: OrbitCamera,
    viewport: Viewport,
    /// The force's direction as the sliders show it; its magnitude lives in
    /// the scene's load (a zero force keeps its direction here).
    direction: ForceDirection,
    overlay: OverlayOptions,
    /// A lasso or circle stroke being drawn, in front of the eye.
    stroke_preview: Vec<glam::Vec3>,
    /// The figure the scene was loaded from, for links.
    preset: Option<String>,
    /// How the page asked the surface to be drawn; kept here, not only on
    /// the GPU, so that a replaced device draws the same.
    colour_map: bool,
    dark_background: bool,
    /// Computed on demand once per boundary; dropped when the boundary changes.
    teaching: Option<Teaching>,
    changes: Changes,
    /// The scene's mesh generation the renderer last saw.
    mesh_generation: u64,
}

impl Session {
    /// The built-in `surface` at the default resolution, seen through `viewport`.
    pub fn new(surface: BuiltinSurface, viewport: Viewport) -> Self {
        Session::new_with(Scene::new(surface, DEFAULT_RESOLUTION), viewport)
    }

    fn new_with(scene: Scene, viewport: Viewport) -> Self {
        let (lo, hi) = scene.mesh().bounds();
        Session {
            scene,
            camera: OrbitCamera::framing(lo, hi),
            viewport,
            direction: ForceDirection::Z,
            overlay: OverlayOptions::default(),
            stroke_preview: Vec::new(),
            preset: None,
            colour_map: false,
            dark_background: false,
            teaching: None,
            changes: Changes::everything(),
            mesh_generation: 0,
        }
    }

    /// A session on the scene `spec` describes.
    pub fn from_spec(spec: &SceneSpec, viewport: Viewport) -> Result<Self, SessionError> {
        let built = spec.build()?;
        let mut session = Session::new_with(built.scene, viewport);
        session.show_camera(built.pose);
        session.direction = built.direction;
        session.overlay = OverlayOptions {
            boundary: built.show_boundary,
            applied: built.show_boundary,
            hot_handle: false,
        };
        session.preset = built.preset;
        Ok(session)
    }

    /// A session on the built-in surface called `name` ("" or None: the plane).
    pub fn named(name: Option<&str>, viewport: Viewport) -> Result<Self, SessionError> {
        let surface = match name {
            None | Some("") => BuiltinSurface::Plane,
            Some(name) => name.parse()?,
        };
        Ok(Session::new(surface, viewport))
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The camera.
    pub fn camera(&self) -> &OrbitCamera {
        &self.camera
    }

    /// The viewport.
    pub fn viewport(&self) -> Viewport {
        self.viewport
    }

    /// What the overlay shows.
    pub fn overlay(&self) -> OverlayOptions {
        self.overlay
    }

    /// Whether the surface is coloured by displacement.
    pub fn colour_map(&self) -> bool {
        self.colour_map
    }

    /// Whether the background is the dark one.
    pub fn dark_background(&self) -> bool {
        self.dark_background
    }

    /// What the renderer has not seen yet; taking it resets it.
    pub fn take_changes(&mut self) -> Changes {
        // A refinement replaced the mesh: everything goes up again.
        if self.scene.mesh_generation() != self.mesh_generation {
            self.mesh_generation = self.scene.mesh_generation();
            self.changes = Changes::everything();
        }
        std::mem::take(&mut self.changes)
    }

    /// Marks everything for upload again (a new GPU device).
    pub fn changed_everything(&mut self) {
        self.changes = Changes::everything();
    }

    /// Handles a click at canvas position `pixel` (CSS pixels): closes the
    /// boundary when it lands on the first point (three points or more),
    /// else adds a point where the ray meets the surface.
    pub fn click(&mut self, pixel: Vec2) -> Result<Click, SessionError> {
        if !pixel.is_finite() {
            return Err(SessionError::BadPixel);
        }
        if self.scene.region().is_none() && self.scene.points().len() >= 3 {
            let first_point = self.scene.points()[0].position;
            if let Some(at) = self.camera.project(first_point, self.viewport.css)
                && at.distance(pixel) <= CLOSE_RADIUS
            {
                self.close()?;
                return Ok(Click::Closed);
            }
        }
        let ray = self.camera.ray_through(pixel, self.viewport.css);
        match pick::raycast(self.scene.mesh(), &ray) {
            Some(hit) => {
                let was_closed = self.scene.region().is_some();
                self.scene.add_point(hit)?;
                self.changes.weights |= was_closed;
                self.boundary_changed();
                Ok(Click::Added)
            }
            None => Ok(Click::Missed),
        }
    }

    /// Closes the boundary (last point to first) and deforms the region.
    pub fn close(&mut self) -> Result<(), SessionError> {
        self.scene.close()?;
        self.changes.weights = true;
        self.boundary_changed();
        Ok(())
    }

    /// Removes the last boundary point (a closed boundary reopens first);
    /// false if there was none.
    pub fn remove_last_point(&mut self) -> bool {
        self.changes.weights |= self.scene.region().is_some();
        let removed = self.scene.remove_last_point();
        self.boundary_changed();
        removed
    }

    /// Removes the boundary and its deformation.
    pub fn clear_boundary(&mut self) {
        self.changes.weights |= self.scene.region().is_some();
        self.scene.clear();
        self.boundary_changed();
    }

    /// Sets E, μ and h; on failure nothing changes.
    pub fn set_material(&mut self, e: f64, nu: f64, h: f64) -> Result<(), SessionError> {
        let material = Material::new(e, nu, h)?;
        self.scene.set_plate(material, self.scene.load())?;
        self.changes.amplitude = true;
        self.changes.weights |= self.scene.weights_follow_plate();
        Ok(())
    }

    /// Sets the force: signed magnitude `q` along `direction`.
    pub fn set_force(&mut self, q: f64, direction: ForceDirection) -> Result<(), SessionError> {
        self.scene
            .set_plate(self.scene.material(), direction.load(q))?;
        self.direction = direction;
        self.changes.amplitude = true;
        self.changes.weights |= self.scene.weights_follow_plate();
        Ok(())
    }

    /// The plate parameters as the sliders show them.
    pub fn plate(&self) -> PlateControls {
        PlateControls {
            material: self.scene.material(),
            q: self.direction.magnitude(self.scene.load()),
            direction: self.direction,
        }
    }

    /// The readouts.
    pub fn readouts(&self) -> Readouts {
        self.scene.readouts()
    }

    /// The readouts by name, m signed along the slider's direction.
    pub fn readout_entries(&self) -> Vec<(&'static str, Value)> {
        self.scene.readouts().entries(self.direction)
    }

    /// The sentence for the canvas's text alternative.
    pub fn describe(&self) -> String {
        self.scene.describe(self.direction)
    }

    /// The status line under the view (`long` for the demo page).
    pub fn status(&self, long: bool) -> String {
        self.scene.status(self.direction, long)
    }

    /// Bakes the current deformation in, so that a new region can be drawn
    /// on the result.
    pub fn apply(&mut self) -> Result<(), SessionError> {
        self.scene.apply()?;
        self.mesh_changed();
        Ok(())
    }

    /// Takes back the last apply; false if there is none.
    pub fn undo(&mut self) -> bool {
        let undone = self.scene.undo();
        if undone {
            self.mesh_changed();
        }
        undone
    }

    /// Applies again the last undone deformation; false if there is none.
    pub fn redo(&mut self) -> bool {
        let redone = self.scene.redo();
        if redone {
            self.mesh_changed();
        }
        redone
    }

    /// Undoes every apply; returns how many.
    pub fn reset(&mut self) -> usize {
        let count = self.scene.reset();
        if count > 0 {
            // Many steps: upload the whole mesh once.
            self.changes = Changes::everything();
            self.teaching = None;
        }
        count
    }

    /// The region's weights, overlay and teaching data changed.
    fn region_changed(&mut self) {
        self.changes.weights = true;
        self.changes.overlay = true;
        self.teaching = None;
    }

    /// The mapping inset's data for the current boundary (closed, or the
    /// region it would close into), or why there is none yet.
    pub fn mapping_view(&mut self) -> Result<&MappingView, String> {
        self.teaching()
            .as_ref()
            .map(|(view, _)| view)
            .map_err(Clone::clone)
    }

    /// The deflection profile through O, or why there is none yet.
    pub fn profile(&mut self) -> Result<&Profile, String> {
        self.teaching()
            .as_ref()
            .map(|(_, profile)| profile)
            .map_err(Clone::clone)
    }

    fn replace_scene(&mut self, mut scene: Scene, pose: CameraPose, overlay: OverlayOptions) {
        scene.set_solve_mode(self.scene.solve_mode());
        scene.set_refine(self.scene.refine());
        scene.set_solve_vertices(self.scene.solve_vertices());
        self.scene = scene;
        self.mesh_generation = self.scene.mesh_generation();
        self.show_camera(pose);
        self.teaching = None;
        self.preset = None;
        self.overlay = overlay;
        self.changes = Changes::everything();
    }

    /// An apply, undo or redo moved vertices: upload those, drop the region.
    fn mesh_changed(&mut self) {
        if let Some(range) = self.scene.changed_vertices() {
            self.changes.add_vertices(range);
        }
        self.changes.weights = true;
        self.boundary_changed();
    }

    /// The boundary moved: redraw the overlay, forget the teaching views.
    fn boundary_changed(&mut self) {
        // Drawing a boundary shows it, even on a figure that hid its own.
        self.overlay.boundary = true;
        self.changes.overlay = true;
        self.teaching = None;
    }

    fn teaching(&mut self) -> &Teaching {
        let scene = &self.scene;
        self.teaching.get_or_insert_with(|| teaching::of(scene))
    }
}

#[cfg(test)]
mod tests;
