//! The browser's thin shell: a `PlateSculpt` object that a page drives with
//! canvas clicks, drags and slider values. It is a [`Session`] (the scene,
//! its camera and every rule about them, tested natively) plus the graphics
//! (device, canvas surface, renderer); its methods convert JavaScript values
//! to the session's and back, and after each edit [`draw::sync`] uploads
//! what changed. Every method either succeeds or throws an `Error` whose
//! message is meant for the visitor, and leaves the session as it was.

#[cfg(not(any(feature = "webgpu", feature = "webgl")))]
compile_error!("the browser build needs a backend: the `webgpu` feature (the default) or `webgl`");

mod graphics;
mod headless;
mod js;

pub use headless::SculptCore;

use crate::geometry::surfaces::BuiltinSurface;
use crate::plate::ForceDirection;
use crate::render::{Antialias, SurfaceError};
use crate::session::{self, Session, Viewport, draw};
use glam::Vec2;
use graphics::{Graphics, announce_device_lost};
use js_sys::{Array, Object};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// A sculpting session on one canvas.
#[wasm_bindgen]
pub struct PlateSculpt {
    session: Session,
    canvas: HtmlCanvasElement,
    /// None after `releaseGraphics()`, until `restoreGraphics()`.
    graphics: Option<Graphics>,
    /// The backend of the last device ("webgpu" or "webgl2").
    backend: &'static str,
    force_webgl2: bool,
    /// Kept for a restored device.
    antialias: Antialias,
    /// Names this session in the device-lost event.
    id: u32,
}

impl PlateSculpt {
    /// The graphics while their device is usable (not released, not lost).
    fn live_graphics(&self) -> Option<&Graphics> {
        self.graphics.as_ref().filter(|g| g.gpu.lost().is_none())
    }
}

/// Session ids, so that a page with several sessions knows whose device went.
static NEXT_ID: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(1);

/// CSS pixels sent as x, y pairs (a stroke): a trailing odd number is dropped.
fn pixel_pairs(pixels: &[f32]) -> Vec<glam::Vec2> {
    pixels
        .chunks_exact(2)
        .map(|p| glam::Vec2::new(p[0], p[1]))
        .collect()
}

fn error(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

#[wasm_bindgen]
impl PlateSculpt {
    /// Starts a session on `canvas`: picks WebGPU where the browser offers
    /// an adapter, else WebGL2 (always WebGL2 with `force_webgl2`), and shows
    /// the built-in surface named `surface` (see `surfaces()`). `antialias`
    /// is `auto` (the default: 4× multisampling except on an adapter that
    /// runs on the CPU), `on` or `off`.
    pub async fn create(
        canvas: HtmlCanvasElement,
        surface: Option<String>,
        force_webgl2: Option<bool>,
        antialias: Option<String>,
    ) -> Result<PlateSculpt, JsError> {
        install_panic_hook();
        let viewport = Viewport::new(
            canvas.client_width().max(1) as f32,
            canvas.client_height().max(1) as f32,
            web_sys::window().map_or(1.0, |w| w.device_pixel_ratio() as f32),
        );
        let session = Session::named(surface.as_deref(), viewport).map_err(error)?;
        let force_webgl2 = force_webgl2.unwrap_or(false);
        let antialias = antialias
            .as_deref()
            .map_or(Ok(Antialias::Auto), Antialias::parse)
            .map_err(error)?;
        let id = NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let graphics = Graphics::new(&canvas, viewport, force_webgl2, antialias, id).await?;
        let mut app = PlateSculpt {
            session,
            canvas,
            backend: graphics.gpu.backend_name(),
            graphics: Some(graphics),
            force_webgl2,
            antialias,
            id,
        };
        app.sync();
        Ok(app)
    }

    /// Replaces a lost or released GPU device with a new one on the same
    /// canvas and uploads the scene again; the scene, boundary and camera
    /// are kept.
    #[wasm_bindgen(js_name = restoreGraphics)]
    pub async fn restore_graphics(&mut self) -> Result<(), JsError> {
        let graphics = Graphics::new(
            &self.canvas,
            self.session.viewport(),
            self.force_webgl2,
            self.antialias,
            self.id,
        )
        .await?;
        self.backend = graphics.gpu.backend_name();
        self.graphics = Some(graphics);
        self.session.changed_everything();
        self.sync();
        Ok(())
    }

    /// Frees the GPU device, its canvas surface and every buffer on it,
    /// and keeps the session: edits and readouts go on working, nothing is
    /// drawn until `restoreGraphics()` (for a view scrolled far away).
    #[wasm_bindgen(js_name = releaseGraphics)]
    pub fn release_graphics(&mut self) {
        if let Some(graphics) = self.graphics.take() {
            graphics.gpu.destroy("released by releaseGraphics()");
        }
    }

    /// True while the session has a GPU device (not released, not lost).
    #[wasm_bindgen(getter, js_name = hasGraphics)]
    pub fn has_graphics(&self) -> bool {
        self.live_graphics().is_some()
    }

    /// Destroys the GPU device as a driver reset would (for testing the
    /// recovery path); `deviceLost` turns true and rendering stops until
    /// `restoreGraphics()`.
    #[wasm_bindgen(js_name = simulateDeviceLoss)]
    pub fn simulate_device_loss(&self) {
        if let Some(graphics) = &self.graphics {
            graphics.gpu.destroy("destroyed by simulateDeviceLoss()");
            announce_device_lost(self.id);
        }
    }

    /// Frees the GPU device now (the session is unusable afterwards; call
    /// `free()` next). For pages that remove a view.
    pub fn destroy(&mut self) {
        self.release_graphics();
    }

    /// Where a world point appears on the canvas, in CSS pixels from its
    /// top-left corner: `[x, y]`, or null behind the eye.
    pub fn project(&self, x: f32, y: f32, z: f32) -> JsValue {
        match self.session.project(glam::Vec3::new(x, y, z)) {
            Some(p) => js::numbers(&[p.x as f64, p.y as f64]).into(),
            None => JsValue::NULL,
        }
    }

    /// A sentence describing the scene, for the canvas's text alternative.
    pub fn describe(&self) -> String {
        self.session.describe()
    }

    /// The status line under the view: what to do next, and how far a
    /// closed region moves; `long` for a full page, short for an element.
    pub fn status(&self, long: bool) -> String {
        self.session.status(long)
    }

    /// Sets any setting by its key (see `controls.generated.js`): `value`
    /// in the words of its link key and attribute. Throws with the reason,
    /// and changes nothing, on a value its rule refuses.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), JsError> {
        self.edit(|s| s.set_setting(key, value))
    }

    /// A setting's value now, as `set` takes it.
    pub fn setting(&self, key: &str) -> Result<String, JsError> {
        self.session.setting(key).map_err(error)
    }

    /// This session's id, as carried by the `plate-sculpt-device-lost`
    /// event that is dispatched on `window` when its GPU device is lost.
    #[wasm_bindgen(getter)]
    pub fn id(&self) -> u32 {
        self.id
    }

    /// The graphics backend in use (or last used, while released):
    /// "webgpu" or "webgl2".
    #[wasm_bindgen(getter)]
    pub fn backend(&self) -> String {
        self.backend.to_string()
    }

    /// Samples a pixel of the frames: 4 when multisampled, 1 when not; 0
    /// without a device (released or lost), as `hasGraphics` says.
    #[wasm_bindgen(getter)]
    pub fn samples(&self) -> u32 {
        self.live_graphics()
            .map_or(0, |g| g.renderer.sample_count())
    }

    /// The built-in surfaces as `[{ name, label }]`.
    #[wasm_bindgen(unchecked_return_type = "{ name: string, label: string }[]")]
    pub fn surfaces() -> Array {
        BuiltinSurface::ALL
            .iter()
            .map(|s| {
                JsValue::from(js::object(&[
                    ("name", s.name().into()),
                    ("label", s.label().into()),
                ]))
            })
            .collect()
    }

    /// The paper's figures as `[{ id, title }]`, for `loadPreset`.
    #[wasm_bindgen(unchecked_return_type = "{ id: string, title: string }[]")]
    pub fn presets() -> Array {
        session::preset_menu()
            .into_iter()
            .map(|(id, title)| {
                JsValue::from(js::object(&[("id", id.into()), ("title", title.into())]))
            })
            .collect()
    }

    /// Switches to a built-in surface at `resolution` quads per side
    /// (default 160); the boundary is cleared, the parameters kept.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(&mut self, name: &str, resolution: Option<u32>) -> Result<(), JsError> {
        self.edit(|s| s.set_surface(name, resolution))
    }

    /// Loads one of the paper's figures (see `presets()`): its surface,
    /// regions, parameters and camera.
    #[wasm_bindgen(js_name = loadPreset)]
    pub fn load_preset(&mut self, id: &str) -> Result<(), JsError> {
        self.edit(|s| s.load_preset(id))
    }

    /// The built-in surface the scene is on (its `name`), or "".
    #[wasm_bindgen(getter)]
    pub fn surface(&self) -> String {
        self.session.surface_name().to_string()
    }

    /// The scene as a link's hash (without `#`): figure or surface,
    /// boundary, parameters, camera, and the teaching views named in
    /// `views` (comma-separated).
    #[wasm_bindgen(js_name = shareState)]
    pub fn share_state(&self, views: &str) -> String {
        self.session.share_state(views)
    }

    /// Loads a scene from a link's hash (see `shareState`). Returns `{
    /// warnings: [string], views: [string] | null }`; throws with the reason
    /// when the link cannot be used, and the session stays as it was.
    #[wasm_bindgen(
        js_name = loadState,
        unchecked_return_type = "{ warnings: string[], views: string[] | null }"
    )]
    pub fn load_state(&mut self, hash: &str) -> Result<Object, JsError> {
        let outcome = self.edit(|s| s.load_state(hash))?;
        let views = outcome
            .views
            .map_or(JsValue::NULL, |v| js::strings(v.iter().copied()).into());
        Ok(js::object(&[
            (
                "warnings",
                js::strings(outcome.warnings.iter().map(String::as_str)).into(),
            ),
            ("views", views),
        ]))
    }

    /// The plate parameters as the sliders show them: `{ E, nu, h, q, axis }`.
    #[wasm_bindgen(unchecked_return_type = "Plate")]
    pub fn plate(&self) -> Object {
        let p = self.session.plate();
        js::object(&[
            ("E", p.material.youngs_modulus().into()),
            ("nu", p.material.poisson_ratio().into()),
            ("h", p.material.thickness().into()),
            ("q", p.q.into()),
            ("axis", p.direction.name().into()),
        ])
    }

    /// Handles a click at canvas position (x, y) in CSS pixels: adds a
    /// boundary point where the ray meets the surface, or closes the
    /// boundary when the click lands on its first point. Returns "added",
    /// "closed" or "missed" (nothing under the cursor).
    pub fn click(&mut self, x: f32, y: f32) -> Result<String, JsError> {
        let click = self.edit(|s| s.click(Vec2::new(x, y)))?;
        Ok(click.name().to_string())
    }

    /// Closes the boundary (last point to first) and deforms the region.
    pub fn close(&mut self) -> Result<(), JsError> {
        self.edit(Session::close)
    }

    /// Removes the last boundary point (a closed boundary reopens first).
    #[wasm_bindgen(js_name = removeLastPoint)]
    pub fn remove_last_point(&mut self) -> bool {
        let removed = self.session.remove_last_point();
        self.sync();
        removed
    }

    /// Removes the boundary and its deformation.
    #[wasm_bindgen(js_name = clearBoundary)]
    pub fn clear_boundary(&mut self) {
        self.session.clear_boundary();
        self.sync();
    }

    /// Sets Young's modulus E, Poisson's ratio μ (−1 < μ < 1; 0.5 and above
    /// is accepted with a warning) and thickness h.
    #[wasm_bindgen(js_name = setMaterial)]
    pub fn set_material(&mut self, e: f64, nu: f64, h: f64) -> Result<(), JsError> {
        self.edit(|s| s.set_material(e, nu, h))
    }

    /// Sets the force: magnitude q (per unit area, may be negative) along
    /// axis "x", "y" or "z", or "normal" for each point's own normal.
    #[wasm_bindgen(js_name = setForce)]
    pub fn set_force(&mut self, q: f64, axis: &str) -> Result<(), JsError> {
        let direction: ForceDirection = axis.parse().map_err(error)?;
        self.edit(|s| s.set_force(q, direction))
    }

    /// The readouts: `{ D, m, amplitude: [x, y, z], max, region, points,
    /// closed, centre: [x, y, z] | null, warnings: [string], undo, redo }`,
    /// where m is the signed amplitude along the force direction and undo,
    /// redo count the steps available.
    #[wasm_bindgen(unchecked_return_type = "Readouts")]
    pub fn readouts(&self) -> Object {
        js::readouts(&self.session.readout_entries())
    }

    /// Replaces the surface with a mesh file (OBJ, STL, PLY, GLB or glTF;
    /// its name picks the format): welded, centred and scaled into view, its
    /// own units kept for export. The parameters stay. A glTF file's buffers
    /// in other files come from `files`, a `Map` of their names (as the
    /// file's URIs write them) to their bytes. On a bad file this throws
    /// with the file's problem and the current mesh stays.
    #[wasm_bindgen(js_name = importMesh)]
    pub fn import_mesh(
        &mut self,
        bytes: &[u8],
        file_name: &str,
        files: Option<js_sys::Map>,
    ) -> Result<(), JsError> {
        let Some(files) = files else {
            return self.edit(|s| s.import_mesh(bytes, file_name));
        };
        self.edit(|s| {
            s.import_mesh_with_buffers(bytes, file_name, &mut |name| {
                // Dropped files have only their own names: "bin/a.bin" is
                // found as "a.bin" too.
                let mut file = files.get(&JsValue::from_str(name));
                if file.is_undefined() {
                    let own = name.rsplit('/').next().unwrap_or(name);
                    file = files.get(&JsValue::from_str(own));
                }
                if file.is_undefined() {
                    return Err("it was not given with it (drop or pick them together)".to_owned());
                }
                Ok(js_sys::Uint8Array::new(&file).to_vec())
            })
        })
    }

    /// The largest mesh file `importMesh` reads, in bytes (check before
    /// reading a file into memory).
    #[wasm_bindgen(js_name = maxFileBytes)]
    pub fn max_file_bytes() -> f64 {
        crate::io::MAX_FILE_BYTES as f64
    }

    /// The name of the mesh file the scene is on, or "" for a built-in surface.
    #[wasm_bindgen(getter, js_name = meshName)]
    pub fn mesh_name(&self) -> String {
        self.session.mesh_name().to_string()
    }

    /// The current mesh with its deformation, as a file in `format` ("obj",
    /// "stl", "ply" or "glb"), in the units it was loaded in.
    #[wasm_bindgen(js_name = exportMesh)]
    pub fn export_mesh(&self, format: &str) -> Result<Vec<u8>, JsError> {
        self.session.export_mesh(format).map_err(error)
    }

    /// Bakes the current deformation into the mesh so that a new region can
    /// be drawn on the result.
    pub fn apply(&mut self) -> Result<(), JsError> {
        self.edit(Session::apply)
    }

    /// Takes back the last apply; false if there is none.
    pub fn undo(&mut self) -> bool {
        let undone = self.session.undo();
        self.sync();
        undone
    }

    /// Applies again the last undone deformation; false if there is none.
    pub fn redo(&mut self) -> bool {
        let redone = self.session.redo();
        self.sync();
        redone
    }

    /// Undoes every apply: back to the surface as loaded. Returns how many.
    pub fn reset(&mut self) -> u32 {
        let count = self.session.reset() as u32;
        self.sync();
        count
    }

    /// Shows (and will apply) a model: "paper", "size-aware" or "exact".
    /// The exact plate is solved by a worker: see `jobs()`.
    #[wasm_bindgen(js_name = setModel)]
    pub fn set_model(&mut self, name: &str) -> Result<(), JsError> {
        self.edit(|s| s.set_model(name))
    }

    /// Asks for a disk map: "radial", "harmonic" or "auto" (radial where the
    /// region is star-shaped from its centre).
    #[wasm_bindgen(js_name = setMap)]
    pub fn set_map(&mut self, name: &str) -> Result<(), JsError> {
        self.edit(|s| s.set_map(name))
    }

    /// Turns the mirror on across the plane "x", "y" or "z" through the
    /// surface's centre ("" for the surface's own default), or off (null).
    #[wasm_bindgen(js_name = setMirror)]
    pub fn set_mirror(&mut self, axis: Option<String>) -> Result<(), JsError> {
        self.edit(|s| s.set_mirror(axis.as_deref()))
    }

    /// The mirror plane's axis, or "" with the mirror off.
    #[wasm_bindgen(getter)]
    pub fn mirror(&self) -> String {
        self.session
            .scene()
            .mirror()
            .map_or("", |a| a.name())
            .to_string()
    }

    /// The model asked for ("paper", "size-aware", "exact") and the disk map
    /// asked for ("auto", "radial", "harmonic"): `{ model, map }`.
    #[wasm_bindgen(unchecked_return_type = "{ model: string, map: string }")]
    pub fn choices(&self) -> Object {
        js::object(&[
            ("model", self.session.scene().model().name().into()),
            ("map", self.session.scene().map_choice().name().into()),
        ])
    }

    /// Colours by "displacement", "difference" (|w_paper − w_exact|) or
    /// "stress" (the bending stress); the two last solve what they need.
    #[wasm_bindgen(js_name = setShading)]
    pub fn set_shading(&mut self, name: &str) -> Result<(), JsError> {
        self.edit(|s| s.set_shading(name))
    }

    /// Vertices of the solve mesh of a region on a built-in surface (the
    /// exact plate, the harmonic map), from the next close: 64 to a million
    /// (default 20000).
    #[wasm_bindgen(js_name = setSolveVertices)]
    pub fn set_solve_vertices(&mut self, vertices: u32) {
        self.session.set_solve_vertices(vertices);
    }

    /// How small regions on a mesh are refined: "auto", "off" or a vertex count.
    #[wasm_bindgen(js_name = setRefine)]
    pub fn set_refine(&mut self, refine: &str) -> Result<(), JsError> {
        self.edit(|s| s.set_refine(refine))
    }

    /// The solves the region still needs: `[{ generation, part }]`, cheap
    /// enough to ask after every edit; `jobBytes(generation, part)` builds
    /// the one to start.
    #[wasm_bindgen(unchecked_return_type = "{ generation: number, part: number }[]")]
    pub fn jobs(&self) -> Array {
        self.session
            .job_keys()
            .into_iter()
            .map(|(generation, part)| {
                JsValue::from(js::object(&[
                    ("generation", JsValue::from_f64(generation as f64)),
                    ("part", JsValue::from_f64(part as f64)),
                ]))
            })
            .collect()
    }

    /// The bytes of the job `jobs()` named by `generation` and `part`, for
    /// the solver worker; undefined if the scene no longer needs it.
    #[wasm_bindgen(js_name = jobBytes)]
    pub fn job_bytes(&self, generation: f64, part: u32) -> Option<js_sys::Uint8Array> {
        self.session
            .job_bytes(generation as u64, part)
            .map(|bytes| js_sys::Uint8Array::from(&bytes[..]))
    }

    /// Takes a worker's answer (the bytes its `solve` returned); true if it
    /// was for the current region (an older one's is dropped).
    #[wasm_bindgen(js_name = finishSolve)]
    pub fn finish_solve(&mut self, answer: &[u8]) -> Result<bool, JsError> {
        self.edit(|s| s.finish_solve(answer))
    }

    /// Takes a worker's failure for region `generation`, part `part`; the
    /// readouts' `failure` then says why.
    #[wasm_bindgen(js_name = failSolve)]
    pub fn fail_solve(&mut self, generation: f64, part: u32, message: &str) -> bool {
        let failed = self.session.fail_solve(generation as u64, part, message);
        self.sync();
        failed
    }

    /// Colours the surface by displacement magnitude (0 to |m|) instead of
    /// tinting the region.
    #[wasm_bindgen(js_name = setColourMap)]
    pub fn set_colour_map(&mut self, on: bool) {
        self.session.set_colour_map(on);
        self.sync();
    }

    /// Draws on a dark background (for a page in dark mode) or the light one.
    #[wasm_bindgen(js_name = setDarkBackground)]
    pub fn set_dark_background(&mut self, on: bool) {
        self.session.set_dark_background(on);
        self.sync();
    }

    /// The mapping inset's data for the current boundary (closed, or the
    /// region it would close into): see the README. Throws with the reason
    /// when the points do not make a region yet.
    #[wasm_bindgen(js_name = mappingView, unchecked_return_type = "MappingView")]
    pub fn mapping_view(&mut self) -> Result<Object, JsError> {
        self.session.mapping_view().map(js::mapping).map_err(error)
    }

    /// The deflection profile along the line through O parallel to the
    /// chart's s axis: `{ distance, weight, centre }`; the displacement is
    /// weight × m. Throws with the reason when there is no region yet.
    #[wasm_bindgen(unchecked_return_type = "Profile")]
    pub fn profile(&mut self) -> Result<Object, JsError> {
        self.session.profile().map(js::profile).map_err(error)
    }

    /// Turns the camera by a drag of (dx, dy) CSS pixels.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.session.orbit(dx, dy);
    }

    /// Zooms by `factor` (below 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        self.session.zoom(factor);
    }

    /// Paints one dab of the load brush (the "Brush radius" setting) where
    /// (x, y) meets the surface, or with `remove` takes one away; false
    /// when (x, y) misses the surface. Throws without a closed region or
    /// under a model of a uniform load (the paper's, the size-aware).
    #[wasm_bindgen(js_name = paintLoad)]
    pub fn paint_load(&mut self, x: f32, y: f32, remove: bool) -> Result<bool, JsError> {
        self.edit(|s| s.paint_load(glam::Vec2::new(x, y), remove))
    }

    /// Goes back to the uniform load q.
    #[wasm_bindgen(js_name = resetLoad)]
    pub fn reset_load(&mut self) {
        self.session.reset_load();
        self.sync();
    }

    /// Dabs of the painted load (0: uniform).
    #[wasm_bindgen(getter, js_name = loadDabs)]
    pub fn load_dabs(&self) -> usize {
        self.session.scene().painted_load().dabs().len()
    }

    /// Closes the region a lasso stroke outlines: the pointer's positions
    /// as x, y pairs (CSS pixels).
    pub fn lasso(&mut self, pixels: &[f32]) -> Result<(), JsError> {
        let points = pixel_pairs(pixels);
        self.edit(|s| s.lasso(&points))
    }

    /// Closes a circle centred where (cx, cy) meets the surface, reaching
    /// where (ex, ey) does (CSS pixels).
    pub fn circle(&mut self, cx: f32, cy: f32, ex: f32, ey: f32) -> Result<(), JsError> {
        self.edit(|s| s.circle(glam::Vec2::new(cx, cy), glam::Vec2::new(ex, ey)))
    }

    /// Closes the region whose boundary runs through `points` (x, y, z
    /// triples in the file's units, each snapped to the surface), or
    /// throws with the reason and keeps the region before it.
    #[wasm_bindgen(js_name = setBoundary)]
    pub fn set_boundary(&mut self, points: &[f64]) -> Result<(), JsError> {
        if !points.len().is_multiple_of(3) {
            return Err(JsError::new("boundary points come as x, y, z triples"));
        }
        let points: Vec<glam::DVec3> = points
            .chunks_exact(3)
            .map(glam::DVec3::from_slice)
            .collect();
        self.edit(|s| s.set_boundary(&points))
    }

    /// The boundary's points as x, y, z triples in the file's units.
    #[wasm_bindgen(js_name = boundaryPoints)]
    pub fn boundary_points(&self) -> Vec<f64> {
        self.session
            .boundary_points()
            .iter()
            .flat_map(|p| p.to_array())
            .collect()
    }

    /// Shows a stroke being drawn (x, y pairs in CSS pixels; empty: none).
    #[wasm_bindgen(js_name = previewStroke)]
    pub fn preview_stroke(&mut self, pixels: &[f32]) {
        self.session.preview_stroke(&pixel_pairs(pixels));
    }

    /// Shows the load brush's outline where (x, y) (CSS pixels) meets the
    /// surface; false (and hidden) where it misses.
    #[wasm_bindgen(js_name = previewBrush)]
    pub fn preview_brush(&mut self, x: f32, y: f32) -> bool {
        self.session.preview_brush(Some(glam::Vec2::new(x, y)))
    }

    /// Whether the canvas point (CSS pixels) is on the region's handle O.
    #[wasm_bindgen(js_name = onHandle)]
    pub fn on_handle(&self, x: f32, y: f32) -> bool {
        self.session.on_handle(glam::Vec2::new(x, y))
    }

    /// Draws the handle larger (hovered or grabbed) or not.
    #[wasm_bindgen(js_name = setHandleHot)]
    pub fn set_handle_hot(&mut self, hot: bool) {
        self.session.set_handle_hot(hot);
    }

    /// Sets q so that the largest displacement is where the pointer (CSS
    /// pixels) is along the handle's line.
    #[wasm_bindgen(js_name = pullHandle)]
    pub fn pull_handle(&mut self, x: f32, y: f32) -> Result<(), JsError> {
        self.session
            .pull_handle(glam::Vec2::new(x, y))
            .map_err(error)
    }

    /// Moves the handle by keyboard steps (up positive).
    #[wasm_bindgen(js_name = nudgeHandle)]
    pub fn nudge_handle(&mut self, steps: f64) -> Result<(), JsError> {
        self.session.nudge_handle(steps).map_err(error)
    }

    /// Looks from "front", "side" or "top" (the view keys 1, 3, 7).
    #[wasm_bindgen(js_name = lookFrom)]
    pub fn look_from(&mut self, side: &str) -> Result<(), JsError> {
        self.session.look_from(side).map_err(error)
    }

    /// Frames the region (F), or the whole surface (Home) with `all`.
    pub fn frame(&mut self, all: bool) {
        if all {
            self.session.frame_all();
        } else {
            self.session.frame_region();
        }
    }

    /// Follows the canvas's CSS size and device pixel ratio.
    pub fn resize(&mut self, css_width: f32, css_height: f32, pixel_ratio: f32) {
        let viewport = Viewport::new(css_width, css_height, pixel_ratio);
        self.session.resize(viewport);
        let (width, height) = viewport.device_pixels();
        self.canvas.set_width(width);
        self.canvas.set_height(height);
        if let Some(graphics) = &mut self.graphics {
            graphics.frames.resize((width, height));
        }
    }

    /// True once the GPU device has been lost (or released); call
    /// `restoreGraphics()`. The scene itself is kept.
    #[wasm_bindgen(getter, js_name = deviceLost)]
    pub fn device_lost(&self) -> bool {
        !self.has_graphics()
    }

    /// Draws one frame. Throws if the device is lost or released (see
    /// `deviceLost`) or reported an error.
    pub fn render(&mut self) -> Result<(), JsError> {
        let Some(graphics) = &mut self.graphics else {
            return Err(error(
                "the graphics device was released; call restoreGraphics() first",
            ));
        };
        // wgpu-core (WebGL2) reports a lost device when it is polled.
        let _ = graphics.gpu.device.poll(wgpu::PollType::Poll);
        if let Some(why) = graphics.gpu.lost() {
            return Err(error(format!("the graphics device was lost ({why})")));
        }
        let frame = match graphics.frames.acquire() {
            Ok(frame) => frame,
            Err(SurfaceError::Skipped) => return Ok(()),
            Err(e) => return Err(error(e)),
        };
        graphics
            .renderer
            .render(frame.texture(), &self.session.view());
        graphics.frames.present(frame, &graphics.gpu.queue);
        match graphics.gpu.take_error() {
            Some(message) => Err(error(format!("graphics error: {message}"))),
            None => Ok(()),
        }
    }
}

impl PlateSculpt {
    /// Runs an edit of the session and uploads what it changed; its error
    /// becomes the thrown `Error`.
    fn edit<T, E: std::fmt::Display>(
        &mut self,
        action: impl FnOnce(&mut Session) -> Result<T, E>,
    ) -> Result<T, JsError> {
        let result = action(&mut self.session).map_err(error);
        self.sync();
        result
    }

    /// Uploads what the session changed; without a device the changes
    /// wait (`restoreGraphics` uploads everything anyway).
    fn sync(&mut self) {
        if let Some(graphics) = &mut self.graphics {
            draw::sync(&mut graphics.renderer, &mut self.session);
        }
    }
}

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Reports a panic (which should never happen) on the console and in the
/// page's alert, instead of an opaque "unreachable" trap.
fn install_panic_hook() {
    use std::sync::Once;
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let message = format!("plate-sculpt internal error: {info}");
            console_error(&message);
            if let Some(alert) = web_sys::window()
                .and_then(|w| w.document())
                .and_then(|d| d.query_selector("[role=alert]").ok().flatten())
            {
                alert.set_text_content(Some(&format!("{message}. Reload the page to continue.")));
            }
        }));
    });
}
