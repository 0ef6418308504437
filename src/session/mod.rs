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
//! - [`draw`]: what the renderer is given for a session, and when;
//! - `figure` (native): a figure drawn offscreen, for the command line.

pub mod draw;
#[cfg(not(target_arch = "wasm32"))]
pub mod figure;
mod settings;

use crate::geometry::camera::{CameraPose, OrbitCamera};
use crate::geometry::mesh::MeshError;
use crate::geometry::pick;
use crate::geometry::surfaces::{BuiltinSurface, DEFAULT_RESOLUTION, ResolutionError};
use crate::io::{ImportError, MeshFormat};
use crate::names::UnknownName;
use crate::plate::{ForceDirection, Material, PlateError};
use crate::render::View;
use crate::scene::controls::{self, Rule};
use crate::scene::link::{self, LinkError};
use crate::scene::spec::{Built, ForceSpec, SpecBoundary, SpecError};
use crate::scene::teaching::{self, MappingView, Profile};
use crate::scene::{Readouts, Scene, SceneError, SceneSpec, Shading, Source, Value, presets};
use draw::{Changes, OverlayOptions};
use glam::{Vec2, Vec3};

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
}

/// The canvas's size in CSS pixels and its device pixel ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// Width and height in CSS pixels (at least 1 each).
    pub css: Vec2,
    /// Device pixels per CSS pixel, 0.5 to 4.
    pub pixel_ratio: f32,
}

impl Viewport {
    /// A viewport from what a page reports, kept usable whatever it says.
    pub fn new(css_width: f32, css_height: f32, pixel_ratio: f32) -> Self {
        let finite = |v: f32, or: f32| if v.is_finite() { v } else { or };
        Viewport {
            css: Vec2::new(
                finite(css_width, 1.0).max(1.0),
                finite(css_height, 1.0).max(1.0),
            ),
            pixel_ratio: finite(pixel_ratio, 1.0).clamp(0.5, 4.0),
        }
    }

    /// The canvas's size in device pixels.
    pub fn device_pixels(&self) -> (u32, u32) {
        let px = (self.css * self.pixel_ratio).round().max(Vec2::ONE);
        (px.x as u32, px.y as u32)
    }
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

/// A solve for a worker: which region and part it is for, and its bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct JobBytes {
    /// The region's generation.
    pub generation: u64,
    /// The part.
    pub part: u32,
    /// The job, encoded.
    pub bytes: Vec<u8>,
}

/// What loading a link gave besides the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkOutcome {
    /// Parts of the link that were ignored.
    pub warnings: Vec<String>,
    /// The teaching views the link shows, if it says.
    pub views: Option<Vec<&'static str>>,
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

    /// Runs solves at once (a native build with the solver) or hands them
    /// out as [`Session::jobs`] (the browser, whose worker runs them).
    pub fn set_solve_mode(&mut self, mode: crate::scene::SolveMode) {
        self.scene.set_solve_mode(mode);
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

    /// What the camera sees, for the renderer.
    pub fn view(&self) -> View {
        View::from_camera(&self.camera, self.viewport.css, self.viewport.pixel_ratio)
    }

    /// Handles a click at canvas position `pixel` (CSS pixels): closes the
    /// boundary when it lands on the first point (three points or more),
    /// else adds a point where the ray meets the surface.
    pub fn click(&mut self, pixel: Vec2) -> Result<Click, SessionError> {
        if !pixel.is_finite() {
            return Err(SessionError::BadPixel);
        }
        if self.scene.region().is_none() && self.scene.points().len() >= 3 {
            let first = self.scene.points()[0].position;
            if let Some(at) = self.camera.project(first, self.viewport.css)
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
        Ok(())
    }

    /// Sets the force: signed magnitude `q` along `direction`.
    pub fn set_force(&mut self, q: f64, direction: ForceDirection) -> Result<(), SessionError> {
        self.scene
            .set_plate(self.scene.material(), direction.load(q))?;
        self.direction = direction;
        self.changes.amplitude = true;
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

    /// Switches to the built-in surface `name` at `resolution` quads per
    /// side (default 160); the boundary is cleared, the parameters kept.
    pub fn set_surface(&mut self, name: &str, resolution: Option<u32>) -> Result<(), SessionError> {
        let surface: BuiltinSurface = name.parse()?;
        let resolution =
            BuiltinSurface::check_resolution(resolution.unwrap_or(DEFAULT_RESOLUTION))?;
        self.start_fresh(Scene::new(surface, resolution))
    }

    /// Loads one of the paper's figures: its surface, regions, parameters
    /// and camera.
    pub fn load_preset(&mut self, id: &str) -> Result<(), SessionError> {
        let built = SceneSpec {
            preset: Some(id.to_string()),
            ..SceneSpec::default()
        }
        .build()?;
        self.show(built);
        Ok(())
    }

    /// Replaces the surface with a mesh file (its name picks the format),
    /// keeping the parameters. On a bad file nothing changes.
    pub fn import_mesh(&mut self, bytes: &[u8], file_name: &str) -> Result<(), SessionError> {
        let imported = crate::io::import(bytes, file_name)?;
        self.start_fresh(Scene::imported(imported, file_name))
    }

    /// The current mesh with its deformation as a file in `format` ("obj",
    /// "stl", "ply" or "glb"), in the units it was loaded in.
    pub fn export_mesh(&self, format: &str) -> Result<Vec<u8>, SessionError> {
        let format: MeshFormat = format.parse()?;
        Ok(crate::io::export(&self.scene.export_mesh()?, format))
    }

    /// The mesh file's name, or "" on a built-in surface.
    pub fn mesh_name(&self) -> &str {
        match self.scene.source() {
            Source::Imported { name, .. } => name,
            Source::Builtin(_) => "",
        }
    }

    /// The built-in surface's name, or "" on a mesh file.
    pub fn surface_name(&self) -> &'static str {
        self.scene.base_surface().map_or("", |s| s.name())
    }

    /// Loads a scene from a link's hash. On a link that cannot be used,
    /// says why in the link's terms and keeps the session as it was.
    pub fn load_state(&mut self, hash: &str) -> Result<LinkOutcome, SessionError> {
        let (spec, warnings) =
            SceneSpec::from_link(hash).map_err(|e: LinkError| SessionError::Link(e.to_string()))?;
        let built = spec.build().map_err(|e| SessionError::Link(in_link(&e)))?;
        self.show(built);
        Ok(LinkOutcome {
            warnings,
            views: spec.views,
        })
    }

    /// The session as a link's hash (without `#`): figure or surface,
    /// boundary, parameters, camera, and the teaching views named in
    /// `views` (comma-separated). A scene on an imported mesh links its
    /// parameters and camera only (a link cannot carry the file).
    pub fn share_state(&self, views: &str) -> String {
        let builtin = self.scene.base_surface();
        let m = self.scene.material();
        let (lo, hi) = self.scene.mesh().bounds();
        let framed = OrbitCamera::framing(lo, hi).distance;
        // A surface at another grid than the default says so, or the link
        // would open it at the default one, with other readouts.
        let resolution = self
            .scene
            .sculpted()
            .filter(|_| self.preset.is_none())
            .map(|s| s.quads() as u32)
            .filter(|&quads| quads != DEFAULT_RESOLUTION);
        SceneSpec {
            preset: self.preset.clone(),
            surface: builtin
                .filter(|_| self.preset.is_none())
                .map(|s| s.name().to_string()),
            resolution,
            boundary: SpecBoundary::Chart(if builtin.is_some() {
                self.scene.points().iter().filter_map(|p| p.chart).collect()
            } else {
                Vec::new()
            }),
            closed: builtin.is_some() && self.scene.region().is_some(),
            material: [
                Some(m.youngs_modulus()),
                Some(m.poisson_ratio()),
                Some(m.thickness()),
            ],
            force: ForceSpec::Along {
                q: Some(self.direction.magnitude(self.scene.load())),
                direction: Some(self.direction),
            },
            camera: Some([
                self.camera.yaw as f64,
                self.camera.pitch as f64,
                (self.camera.distance / framed) as f64,
            ]),
            views: Some(
                link::VIEWS
                    .into_iter()
                    .filter(|v| views.split(',').any(|w| w == *v))
                    .collect(),
            ),
            // Only what differs from the defaults, so that links stay short.
            settings: controls::SETTINGS
                .iter()
                .filter(|s| s.link.is_some())
                .filter_map(|s| match s.rule {
                    Rule::Scene { current, .. } => Some((s, current(&self.scene))),
                    Rule::Plate(_) => None,
                })
                .filter(|(s, value)| s.default != value)
                .map(|(s, value)| (s.key, value))
                .collect(),
            compare: false,
            solve_vertices: None,
        }
        .to_link()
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

    /// Shows (and will apply) the model named `name`: "paper",
    /// "size-aware" or "exact".
    pub fn set_model(&mut self, name: &str) -> Result<(), SessionError> {
        self.set_setting("model", name)
    }

    /// Asks for the disk map named `name`: "radial", "harmonic" or "auto".
    /// A closed region closes again with it; on failure nothing changes.
    pub fn set_map(&mut self, name: &str) -> Result<(), SessionError> {
        self.set_setting("map", name)
    }

    /// Turns the mirror on across the plane named `axis` ("x", "y", "z",
    /// or "" for the surface's own default) or off (None).
    pub fn set_mirror(&mut self, axis: Option<&str>) -> Result<(), SessionError> {
        self.set_setting("mirror", axis.unwrap_or("off"))
    }

    /// Colours by the difference from the exact plate (the colour map's
    /// "difference" view) or by the displacement.
    pub fn set_difference(&mut self, on: bool) -> Result<(), SessionError> {
        let shading = if on {
            Shading::Difference
        } else {
            Shading::Displacement
        };
        self.scene.set_shading(shading)?;
        self.region_changed();
        Ok(())
    }

    /// The solves the region needs, each as the bytes a solver worker takes.
    pub fn jobs(&self) -> Vec<JobBytes> {
        self.scene
            .jobs()
            .iter()
            .map(|j| JobBytes {
                generation: j.generation,
                part: j.part,
                bytes: j.encode(),
            })
            .collect()
    }

    /// Takes a solver worker's answer (its bytes); true if it was for the
    /// current region.
    pub fn finish_solve(&mut self, bytes: &[u8]) -> Result<bool, SessionError> {
        let solution = crate::solve::RegionSolution::decode(bytes)
            .map_err(|e| SessionError::Link(e.to_string()))?;
        let current = self.scene.finish(solution)?;
        if current {
            self.region_changed();
        }
        Ok(current)
    }

    /// Takes a solver worker's failure for region `generation`, part `part`.
    pub fn fail_solve(&mut self, generation: u64, part: u32, message: &str) -> bool {
        let current = self.scene.fail(crate::solve::SolveFailure {
            generation,
            part,
            message: message.to_string(),
        });
        if current {
            self.teaching = None;
        }
        current
    }

    /// The region's weights, overlay and teaching data changed.
    fn region_changed(&mut self) {
        self.changes.weights = true;
        self.changes.overlay = true;
        self.teaching = None;
    }

    /// Vertices of a chart region's solve mesh (the exact plate, the
    /// harmonic map), from the next solve: 64 to a million.
    pub fn set_solve_vertices(&mut self, vertices: u32) {
        self.scene.set_solve_vertices(vertices);
    }

    /// How small regions on a mesh are refined: "auto", "off" or a vertex
    /// count (from the next close).
    pub fn set_refine(&mut self, refine: &str) -> Result<(), SessionError> {
        self.scene.set_refine(refine.parse()?);
        Ok(())
    }

    /// Colours the surface by displacement instead of tinting the region.
    pub fn set_colour_map(&mut self, on: bool) {
        self.colour_map = on;
        self.changes.look = true;
    }

    /// Draws on the dark background (a page in dark mode) or the light one.
    pub fn set_dark_background(&mut self, on: bool) {
        self.dark_background = on;
        self.changes.look = true;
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

    /// Turns the camera by a drag of (dx, dy) CSS pixels.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.camera.orbit(dx, dy, self.viewport.css.y);
    }

    /// Zooms by `factor` (below 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        self.camera.zoom(factor);
    }

    /// Follows the canvas's CSS size and device pixel ratio.
    pub fn resize(&mut self, viewport: Viewport) {
        self.viewport = viewport;
    }

    /// Where a world point appears on the canvas, in CSS pixels from its
    /// top-left corner; None behind the eye.
    pub fn project(&self, point: Vec3) -> Option<Vec2> {
        self.camera
            .project(point, self.viewport.css)
            .filter(|p| p.is_finite())
    }

    /// Shows a built scene: its camera pose, overlay, slider direction and figure.
    fn show(&mut self, built: Built) {
        self.direction = built.direction;
        self.replace_scene(
            built.scene,
            built.pose,
            OverlayOptions {
                boundary: built.show_boundary,
                applied: built.show_boundary,
            },
        );
        self.preset = built.preset;
    }

    fn show_camera(&mut self, pose: CameraPose) {
        let (lo, hi) = self.scene.mesh().bounds();
        self.camera = OrbitCamera::posed(lo, hi, pose);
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

    /// A new surface or mesh, with nothing drawn on it yet: the sliders'
    /// parameters carry over, the camera frames it afresh.
    fn start_fresh(&mut self, mut scene: Scene) -> Result<(), SessionError> {
        scene.set_plate(self.scene.material(), self.scene.load())?;
        // The model and the map carry over; the mirror only where the new
        // surface is symmetric across it.
        scene.set_solve_mode(self.scene.solve_mode());
        scene.set_model(self.scene.model())?;
        scene.set_map_choice(self.scene.map_choice())?;
        let _ = scene.set_mirror(self.scene.mirror());
        self.replace_scene(scene, CameraPose::default(), OverlayOptions::default());
        Ok(())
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

/// A spec's error as the page words it for a link.
fn in_link(error: &SpecError) -> String {
    match error {
        SpecError::UnknownPreset(name) => {
            format!("the link names an unknown figure \"{}\"", name.name)
        }
        SpecError::Material(e) => format!("the link's plate: {e}"),
        SpecError::Force(e) => format!("the link's force: {e}"),
        SpecError::Close(e) => format!("the link's boundary: {e}"),
        SpecError::Point { error, .. } => error.to_string(),
        e => e.to_string(),
    }
}

/// The figures as (id, title), for menus.
pub fn preset_menu() -> Vec<(&'static str, &'static str)> {
    presets::all().iter().map(|p| (p.id, p.title)).collect()
}

#[cfg(test)]
mod tests;
