//! The browser's thin shell: a `PlateSculpt` object that a page drives with
//! canvas clicks, drags and slider values. It owns a [`Scene`] (what is
//! edited), an [`OrbitCamera`] (how it is seen) and the graphics (how it is
//! drawn); every method either succeeds or throws an `Error` whose message
//! is meant for the visitor, and leaves the scene as it was.

mod graphics;
mod headless;
mod js;

pub use headless::SculptCore;

use crate::camera::OrbitCamera;
use crate::io::MeshFormat;
use crate::plate::ForceDirection;
use crate::plate::Material;
use crate::presets::{self, CameraPose};
use crate::render::{self, OverlayOptions, SurfaceError, View};
use crate::scene::{Readouts, Scene, Source};
use crate::share::{self, SharedScene};
use crate::surfaces::BuiltinSurface;
use crate::teaching::{self, MappingView, Profile};
use glam::Vec2;
use graphics::{Graphics, announce_device_lost};
use js_sys::{Array, Object};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Quads per side of a built-in surface when the page does not say.
const DEFAULT_RESOLUTION: u32 = 160;
/// A click this close (CSS pixels) to the first point closes the boundary.
const CLOSE_RADIUS: f32 = 12.0;

/// The canvas's size in CSS pixels and its device pixel ratio.
#[derive(Debug, Clone, Copy)]
struct Viewport {
    css: Vec2,
    pixel_ratio: f32,
}

impl Viewport {
    fn device_pixels(&self) -> (u32, u32) {
        let px = (self.css * self.pixel_ratio).round().max(Vec2::ONE);
        (px.x as u32, px.y as u32)
    }
}

/// The teaching views' data for one boundary, or why there is none.
type Teaching = Result<(MappingView, Profile), String>;

/// A sculpting session on one canvas.
#[wasm_bindgen]
pub struct PlateSculpt {
    scene: Scene,
    camera: OrbitCamera,
    viewport: Viewport,
    canvas: HtmlCanvasElement,
    graphics: Graphics,
    /// The force's direction as the sliders show it; its magnitude lives in
    /// the scene's load.
    direction: ForceDirection,
    overlay: OverlayOptions,
    force_webgl2: bool,
    /// Names this session in the device-lost event.
    id: u32,
    /// Computed on demand once per boundary; dropped when the boundary changes.
    teaching: Option<Teaching>,
    /// The figure the scene was loaded from, for links.
    preset: Option<String>,
    /// How the page asked the surface to be drawn; kept here, not only on the
    /// GPU, so that a replaced device draws the same.
    look: Look,
}

/// Drawing choices that are not part of the scene.
#[derive(Debug, Clone, Copy, Default)]
struct Look {
    colour_map: bool,
    dark_background: bool,
}

/// Session ids, so that a page with several sessions knows whose device went.
static NEXT_ID: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(1);

fn error(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

fn surface_named(name: &str) -> Result<BuiltinSurface, JsError> {
    BuiltinSurface::from_name(name).ok_or_else(|| {
        let names: Vec<_> = BuiltinSurface::ALL.iter().map(|s| s.name()).collect();
        error(format!(
            "unknown surface \"{name}\"; choose one of {}",
            names.join(", ")
        ))
    })
}

fn check_resolution(resolution: u32) -> Result<u32, JsError> {
    if (1..=1024).contains(&resolution) {
        Ok(resolution)
    } else {
        Err(error(format!(
            "resolution {resolution} is outside 1 to 1024 quads per side"
        )))
    }
}

#[wasm_bindgen]
impl PlateSculpt {
    /// Starts a session on `canvas`: picks WebGPU where the browser offers
    /// an adapter, else WebGL2 (always WebGL2 with `force_webgl2`), and shows
    /// the built-in surface named `surface` (see `surfaces()`).
    pub async fn create(
        canvas: HtmlCanvasElement,
        surface: Option<String>,
        force_webgl2: Option<bool>,
    ) -> Result<PlateSculpt, JsError> {
        install_panic_hook();
        let surface = match surface.as_deref() {
            None | Some("") => BuiltinSurface::Plane,
            Some(name) => surface_named(name)?,
        };
        let viewport = Viewport {
            css: Vec2::new(
                canvas.client_width().max(1) as f32,
                canvas.client_height().max(1) as f32,
            ),
            pixel_ratio: web_sys::window()
                .map_or(1.0, |w| w.device_pixel_ratio() as f32)
                .clamp(0.5, 4.0),
        };
        let force_webgl2 = force_webgl2.unwrap_or(false);
        let id = NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let graphics = Graphics::new(&canvas, viewport, force_webgl2, id).await?;
        let scene = Scene::new(surface, DEFAULT_RESOLUTION);
        let (lo, hi) = scene.mesh().bounds();
        let mut app = PlateSculpt {
            scene,
            camera: OrbitCamera::framing(lo, hi),
            viewport,
            canvas,
            graphics,
            direction: ForceDirection::Z,
            overlay: OverlayOptions::default(),
            force_webgl2,
            id,
            teaching: None,
            preset: None,
            look: Look::default(),
        };
        app.upload_all();
        Ok(app)
    }

    /// Replaces a lost GPU device with a new one on the same canvas and
    /// uploads the scene again; the scene, boundary and camera are kept.
    #[wasm_bindgen(js_name = restoreGraphics)]
    pub async fn restore_graphics(&mut self) -> Result<(), JsError> {
        self.graphics =
            Graphics::new(&self.canvas, self.viewport, self.force_webgl2, self.id).await?;
        self.upload_all();
        Ok(())
    }

    /// Destroys the GPU device as a driver reset would (for testing the
    /// recovery path); `deviceLost` turns true and rendering stops until
    /// `restoreGraphics()`.
    #[wasm_bindgen(js_name = simulateDeviceLoss)]
    pub fn simulate_device_loss(&self) {
        self.graphics
            .gpu
            .destroy("destroyed by simulateDeviceLoss()");
        announce_device_lost(self.id);
    }

    /// Frees the GPU device now (the session is unusable afterwards; call
    /// `free()` next). For pages that remove a view.
    pub fn destroy(&self) {
        self.graphics.gpu.destroy("destroyed by destroy()");
    }

    /// Where a world point appears on the canvas, in CSS pixels from its
    /// top-left corner: `[x, y]`, or null behind the eye.
    pub fn project(&self, x: f32, y: f32, z: f32) -> JsValue {
        match self
            .camera
            .project(glam::Vec3::new(x, y, z), self.viewport.css)
        {
            Some(p) if p.is_finite() => [p.x, p.y]
                .iter()
                .map(|&c| JsValue::from_f64(c as f64))
                .collect::<Array>()
                .into(),
            _ => JsValue::NULL,
        }
    }

    /// A sentence describing the scene, for the canvas's text alternative.
    pub fn describe(&self) -> String {
        let surface = match self.scene.source() {
            Source::Imported { name, .. } => format!("the mesh {name}"),
            Source::Builtin(_) => self
                .scene
                .base_surface()
                .map_or("a surface", |s| s.label())
                .to_lowercase(),
        };
        let r = self.scene.readouts();
        let m = signed_m(self.direction, &r);
        let along = match self.direction {
            ForceDirection::Normal => "along its normals".to_string(),
            d => format!("along {}", d.name()),
        };
        let region = if r.centre.is_some() {
            format!(
                "a closed region of {} vertices is displaced {along} by up to {:.4} (m = {:.6})",
                r.region_vertices, r.max_displacement, m
            )
        } else {
            match self.scene.points().len() {
                0 => "no boundary is drawn".to_string(),
                1 => "one boundary point is placed".to_string(),
                n => format!("{n} boundary points are placed, not yet closed"),
            }
        };
        let applied = match self.scene.undo_depth() {
            0 => String::new(),
            n => format!("; {n} deformation{} applied", if n == 1 { "" } else { "s" }),
        };
        format!("3D view of {surface}: {region}{applied}.")
    }

    /// This session's id, as carried by the `plate-sculpt-device-lost`
    /// event that is dispatched on `window` when its GPU device is lost.
    #[wasm_bindgen(getter)]
    pub fn id(&self) -> u32 {
        self.id
    }

    /// The graphics backend in use: "webgpu" or "webgl2".
    #[wasm_bindgen(getter)]
    pub fn backend(&self) -> String {
        self.graphics.gpu.backend_name().to_string()
    }

    /// The built-in surfaces as `[{ name, label }]`.
    pub fn surfaces() -> Array {
        BuiltinSurface::ALL
            .iter()
            .map(|s| {
                let entry = Object::new();
                js::set(&entry, "name", s.name());
                js::set(&entry, "label", s.label());
                JsValue::from(entry)
            })
            .collect()
    }

    /// The paper's figures as `[{ id, title }]`, for `loadPreset`.
    pub fn presets() -> Array {
        presets::all()
            .iter()
            .map(|p| JsValue::from(js::preset(p)))
            .collect()
    }

    /// Switches to a built-in surface at `resolution` quads per side
    /// (default 160); the boundary is cleared, the parameters kept.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(&mut self, name: &str, resolution: Option<u32>) -> Result<(), JsError> {
        let surface = surface_named(name)?;
        let resolution = check_resolution(resolution.unwrap_or(DEFAULT_RESOLUTION))?;
        self.start_fresh(Scene::new(surface, resolution))
    }

    /// Loads one of the paper's figures (see `presets()`): its surface,
    /// regions, parameters and camera.
    #[wasm_bindgen(js_name = loadPreset)]
    pub fn load_preset(&mut self, id: &str) -> Result<(), JsError> {
        let preset = presets::find(id).ok_or_else(|| error(format!("unknown preset \"{id}\"")))?;
        let scene = preset.scene().map_err(error)?;
        // The sliders show one direction: the one the preset's force acts along.
        self.direction = ForceDirection::of(scene.load());
        let overlay = OverlayOptions {
            boundary: preset.show_boundary,
            applied: preset.show_boundary,
        };
        self.replace_scene(scene, preset.camera, overlay);
        self.preset = Some(preset.id.to_string());
        Ok(())
    }

    /// The built-in surface the scene is on (its `name`).
    #[wasm_bindgen(getter)]
    pub fn surface(&self) -> String {
        self.scene
            .base_surface()
            .map_or("", |s| s.name())
            .to_string()
    }

    /// The scene as a link's hash (without `#`): figure or surface,
    /// boundary, parameters, camera, and the teaching views named in
    /// `views` (comma-separated). A scene on an imported mesh links its
    /// parameters and camera only (a link cannot carry the file).
    #[wasm_bindgen(js_name = shareState)]
    pub fn share_state(&self, views: &str) -> String {
        let builtin = self.scene.base_surface();
        let m = self.scene.material();
        let (lo, hi) = self.scene.mesh().bounds();
        let framed = OrbitCamera::framing(lo, hi).distance;
        let shared = SharedScene {
            preset: self.preset.clone(),
            surface: builtin
                .filter(|_| self.preset.is_none())
                .map(|s| s.name().to_string()),
            resolution: None,
            points: if builtin.is_some() {
                self.scene.points().iter().filter_map(|p| p.chart).collect()
            } else {
                Vec::new()
            },
            closed: builtin.is_some() && self.scene.region().is_some(),
            material: [
                Some(m.youngs_modulus()),
                Some(m.poisson_ratio()),
                Some(m.thickness()),
            ],
            q: Some(self.direction.magnitude(self.scene.load())),
            direction: Some(self.direction),
            camera: Some([
                self.camera.yaw as f64,
                self.camera.pitch as f64,
                (self.camera.distance / framed) as f64,
            ]),
            views: Some(
                share::VIEWS
                    .into_iter()
                    .filter(|v| views.split(',').any(|w| w == *v))
                    .collect(),
            ),
        };
        shared.format()
    }

    /// Loads a scene from a link's hash (see `shareState`). Returns `{
    /// warnings: [string], views: [string] | null }`; throws with the reason
    /// when the link cannot be used, and the session stays as it was.
    #[wasm_bindgen(js_name = loadState)]
    pub fn load_state(&mut self, hash: &str) -> Result<Object, JsError> {
        let (shared, warnings) = SharedScene::parse(hash).map_err(error)?;
        let (mut scene, pose, overlay) = match (&shared.preset, &shared.surface) {
            (Some(id), _) => {
                let preset = presets::find(id)
                    .ok_or_else(|| error(format!("the link names an unknown figure \"{id}\"")))?;
                let overlay = OverlayOptions {
                    boundary: preset.show_boundary,
                    applied: preset.show_boundary,
                };
                (preset.scene().map_err(error)?, preset.camera, overlay)
            }
            (None, surface) => {
                let surface = surface_named(surface.as_deref().unwrap_or("plane"))?;
                let resolution = shared.resolution.unwrap_or(DEFAULT_RESOLUTION);
                (
                    Scene::new(surface, resolution),
                    CameraPose::default(),
                    OverlayOptions::default(),
                )
            }
        };
        let current = scene.material();
        let [e, nu, h] = shared.material;
        let material = Material::new(
            e.unwrap_or(current.youngs_modulus()),
            nu.unwrap_or(current.poisson_ratio()),
            h.unwrap_or(current.thickness()),
        )
        .map_err(|e| error(format!("the link's plate: {e}")))?;
        let direction = shared.direction.unwrap_or(ForceDirection::of(scene.load()));
        let q = shared.q.unwrap_or(direction.magnitude(scene.load()));
        scene
            .set_plate(material, direction.load(q))
            .map_err(|e| error(format!("the link's force: {e}")))?;
        if !shared.points.is_empty() {
            scene.clear();
            for &p in &shared.points {
                scene.add_chart_point(p).map_err(error)?;
            }
            if shared.closed {
                scene
                    .close()
                    .map_err(|e| error(format!("the link's boundary: {e}")))?;
            }
        }
        let pose = shared.camera.map_or(pose, |[yaw, pitch, zoom]| CameraPose {
            yaw: yaw as f32,
            pitch: pitch as f32,
            zoom: zoom as f32,
        });
        self.direction = direction;
        let overlay = OverlayOptions {
            boundary: overlay.boundary || !shared.points.is_empty(),
            ..overlay
        };
        self.replace_scene(scene, pose, overlay);
        self.preset = shared.preset.clone();
        let out = Object::new();
        let warnings: Array = warnings.iter().map(|w| JsValue::from_str(w)).collect();
        js::set(&out, "warnings", warnings);
        let views = shared.views.map_or(JsValue::NULL, |v| {
            v.iter()
                .map(|w| JsValue::from_str(w))
                .collect::<Array>()
                .into()
        });
        js::set(&out, "views", views);
        Ok(out)
    }

    /// The plate parameters as the sliders show them: `{ E, nu, h, q, axis }`.
    pub fn plate(&self) -> Object {
        let m = self.scene.material();
        let out = Object::new();
        js::set(&out, "E", m.youngs_modulus());
        js::set(&out, "nu", m.poisson_ratio());
        js::set(&out, "h", m.thickness());
        js::set(&out, "q", self.direction.magnitude(self.scene.load()));
        js::set(&out, "axis", self.direction.name());
        out
    }

    /// Handles a click at canvas position (x, y) in CSS pixels: adds a
    /// boundary point where the ray meets the surface, or closes the
    /// boundary when the click lands on its first point. Returns "added",
    /// "closed" or "missed" (nothing under the cursor).
    pub fn click(&mut self, x: f32, y: f32) -> Result<String, JsError> {
        let pixel = Vec2::new(x, y);
        if !pixel.is_finite() {
            return Err(error("the click position is not a number"));
        }
        if self.scene.region().is_none() && self.scene.points().len() >= 3 {
            let first = self.scene.points()[0].position;
            if let Some(at) = self.camera.project(first, self.viewport.css) {
                if at.distance(pixel) <= CLOSE_RADIUS {
                    self.close()?;
                    return Ok("closed".into());
                }
            }
        }
        let ray = self.camera.ray_through(pixel, self.viewport.css);
        match crate::pick::raycast(self.scene.mesh(), &ray) {
            Some(hit) => {
                let was_closed = self.scene.region().is_some();
                self.scene.add_point(hit).map_err(error)?;
                if was_closed {
                    self.graphics.renderer.clear_weights();
                }
                self.boundary_changed();
                Ok("added".into())
            }
            None => Ok("missed".into()),
        }
    }

    /// Closes the boundary (last point to first) and deforms the region.
    pub fn close(&mut self) -> Result<(), JsError> {
        self.scene.close().map_err(error)?;
        if let Some(region) = self.scene.region() {
            self.graphics
                .renderer
                .set_weights(region.weights().samples());
        }
        self.boundary_changed();
        Ok(())
    }

    /// Removes the last boundary point (a closed boundary reopens first).
    #[wasm_bindgen(js_name = removeLastPoint)]
    pub fn remove_last_point(&mut self) -> bool {
        let was_closed = self.scene.region().is_some();
        let removed = self.scene.remove_last_point();
        if was_closed {
            self.graphics.renderer.clear_weights();
        }
        self.boundary_changed();
        removed
    }

    /// Removes the boundary and its deformation.
    #[wasm_bindgen(js_name = clearBoundary)]
    pub fn clear_boundary(&mut self) {
        if self.scene.region().is_some() {
            self.graphics.renderer.clear_weights();
        }
        self.scene.clear();
        self.boundary_changed();
    }

    /// Sets Young's modulus E, Poisson's ratio μ (−1 < μ < 1; 0.5 and above
    /// is accepted with a warning) and thickness h.
    #[wasm_bindgen(js_name = setMaterial)]
    pub fn set_material(&mut self, e: f64, nu: f64, h: f64) -> Result<(), JsError> {
        let material = Material::new(e, nu, h).map_err(error)?;
        self.scene
            .set_plate(material, self.scene.load())
            .map_err(error)?;
        self.upload_amplitude();
        Ok(())
    }

    /// Sets the force: magnitude q (per unit area, may be negative) along
    /// axis "x", "y" or "z", or "normal" for each point's own normal.
    #[wasm_bindgen(js_name = setForce)]
    pub fn set_force(&mut self, q: f64, axis: &str) -> Result<(), JsError> {
        let direction = ForceDirection::named(axis).ok_or_else(|| {
            error(format!(
                "unknown force direction \"{axis}\"; use x, y, z or normal"
            ))
        })?;
        self.scene
            .set_plate(self.scene.material(), direction.load(q))
            .map_err(error)?;
        self.direction = direction;
        self.upload_amplitude();
        Ok(())
    }

    /// The readouts: `{ D, m, amplitude: [x, y, z], max, region, points,
    /// closed, centre: [x, y, z] | null, warnings: [string], undo, redo }`,
    /// where m is the signed amplitude along the force direction and undo,
    /// redo count the steps available.
    pub fn readouts(&self) -> Object {
        let r = self.scene.readouts();
        let out = js::readouts(&r, signed_m(self.direction, &r));
        js::set(&out, "points", self.scene.points().len() as u32);
        js::set(&out, "undo", self.scene.undo_depth() as u32);
        js::set(&out, "redo", self.scene.redo_depth() as u32);
        out
    }

    /// Replaces the surface with a mesh file (OBJ, STL, PLY or GLB; its
    /// name picks the format): welded, centred and scaled into view, its own
    /// units kept for export. The parameters stay. On a bad file this
    /// throws with the file's problem and the current mesh stays.
    #[wasm_bindgen(js_name = importMesh)]
    pub fn import_mesh(&mut self, bytes: &[u8], file_name: &str) -> Result<(), JsError> {
        let imported = crate::io::import(bytes, file_name).map_err(error)?;
        self.start_fresh(Scene::imported(imported, file_name))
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
        match self.scene.source() {
            Source::Imported { name, .. } => name.clone(),
            Source::Builtin(_) => String::new(),
        }
    }

    /// The current mesh with its deformation, as a file in `format` ("obj",
    /// "stl", "ply" or "glb"), in the units it was loaded in.
    #[wasm_bindgen(js_name = exportMesh)]
    pub fn export_mesh(&self, format: &str) -> Result<Vec<u8>, JsError> {
        let format = MeshFormat::from_file_name(&format!("x.{format}")).ok_or_else(|| {
            error(format!(
                "unknown format \"{format}\"; use obj, stl, ply or glb"
            ))
        })?;
        let mesh = self.scene.export_mesh().map_err(error)?;
        Ok(crate::io::export(&mesh, format))
    }

    /// Bakes the current deformation into the mesh so that a new region can
    /// be drawn on the result.
    pub fn apply(&mut self) -> Result<(), JsError> {
        self.scene.apply().map_err(error)?;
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

    /// Undoes every apply: back to the surface as loaded. Returns how many.
    pub fn reset(&mut self) -> u32 {
        let count = self.scene.reset() as u32;
        if count > 0 {
            // Many steps: upload the whole mesh once.
            let overlay = render::scene_overlay(&self.scene, self.overlay);
            self.graphics.renderer.load_scene(&self.scene, &overlay);
            self.teaching = None;
        }
        count
    }

    /// Colours the surface by displacement magnitude (0 to |m|) instead of
    /// tinting the region.
    #[wasm_bindgen(js_name = setColourMap)]
    pub fn set_colour_map(&mut self, on: bool) {
        self.look.colour_map = on;
        self.graphics.renderer.set_colour_map(on);
    }

    /// Draws on a dark background (for a page in dark mode) or the light one.
    #[wasm_bindgen(js_name = setDarkBackground)]
    pub fn set_dark_background(&mut self, on: bool) {
        self.look.dark_background = on;
        self.graphics.renderer.set_dark_background(on);
    }

    /// The mapping inset's data for the current boundary (closed, or the
    /// region it would close into): see the README. Throws with the reason
    /// when the points do not make a region yet.
    #[wasm_bindgen(js_name = mappingView)]
    pub fn mapping_view(&mut self) -> Result<Object, JsError> {
        match self.teaching() {
            Ok((view, _)) => Ok(js::mapping(view)),
            Err(why) => Err(error(why)),
        }
    }

    /// The deflection profile along the line through O parallel to the
    /// chart's s axis: `{ distance, weight, centre }`; the displacement is
    /// weight × m. Throws with the reason when there is no region yet.
    pub fn profile(&mut self) -> Result<Object, JsError> {
        match self.teaching() {
            Ok((_, profile)) => Ok(js::profile(profile)),
            Err(why) => Err(error(why)),
        }
    }

    /// Turns the camera by a drag of (dx, dy) CSS pixels.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        if dx.is_finite() && dy.is_finite() {
            self.camera.orbit(dx, dy, self.viewport.css.y);
        }
    }

    /// Zooms by `factor` (below 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        self.camera.zoom(factor);
    }

    /// Follows the canvas's CSS size and device pixel ratio.
    pub fn resize(&mut self, css_width: f32, css_height: f32, pixel_ratio: f32) {
        if !(css_width.is_finite() && css_height.is_finite() && pixel_ratio.is_finite()) {
            return;
        }
        self.viewport = Viewport {
            css: Vec2::new(css_width.max(1.0), css_height.max(1.0)),
            pixel_ratio: pixel_ratio.clamp(0.5, 4.0),
        };
        let (width, height) = self.viewport.device_pixels();
        self.canvas.set_width(width);
        self.canvas.set_height(height);
        self.graphics.frames.resize((width, height));
    }

    /// True once the GPU device has been lost; call `restoreGraphics()`.
    /// The scene itself is kept.
    #[wasm_bindgen(getter, js_name = deviceLost)]
    pub fn device_lost(&self) -> bool {
        self.graphics.gpu.lost().is_some()
    }

    /// Draws one frame. Throws if the device is lost (see `deviceLost`) or
    /// reported an error.
    pub fn render(&mut self) -> Result<(), JsError> {
        // wgpu-core (WebGL2) reports a lost device when it is polled.
        let _ = self.graphics.gpu.device.poll(wgpu::PollType::Poll);
        if let Some(why) = self.graphics.gpu.lost() {
            return Err(error(format!("the graphics device was lost ({why})")));
        }
        let frame = match self.graphics.frames.acquire() {
            Ok(frame) => frame,
            Err(SurfaceError::Skipped) => return Ok(()),
            Err(e) => return Err(error(e)),
        };
        let view = View::from_camera(&self.camera, self.viewport.css, self.viewport.pixel_ratio);
        self.graphics.renderer.render(frame.texture(), &view);
        self.graphics
            .frames
            .present(frame, &self.graphics.gpu.queue);
        match self.graphics.gpu.take_error() {
            Some(message) => Err(error(format!("graphics error: {message}"))),
            None => Ok(()),
        }
    }
}

impl PlateSculpt {
    /// Shows `scene` instead of the current one, from `pose`, with `overlay`,
    /// and uploads all of it.
    fn replace_scene(&mut self, scene: Scene, pose: CameraPose, overlay: OverlayOptions) {
        self.scene = scene;
        let (lo, hi) = self.scene.mesh().bounds();
        self.camera = OrbitCamera::posed(lo, hi, pose);
        self.teaching = None;
        self.preset = None;
        self.overlay = overlay;
        self.upload_all();
    }

    /// A new surface or mesh, with nothing drawn on it yet: the sliders'
    /// parameters carry over, the camera frames it afresh.
    fn start_fresh(&mut self, mut scene: Scene) -> Result<(), JsError> {
        scene
            .set_plate(self.scene.material(), self.scene.load())
            .map_err(error)?;
        self.replace_scene(scene, CameraPose::default(), OverlayOptions::default());
        Ok(())
    }

    /// Uploads everything the renderer shows: mesh, weights, m, overlay.
    fn upload_all(&mut self) {
        let overlay = render::scene_overlay(&self.scene, self.overlay);
        self.graphics.renderer.load_scene(&self.scene, &overlay);
        self.graphics.renderer.set_colour_map(self.look.colour_map);
        self.graphics
            .renderer
            .set_dark_background(self.look.dark_background);
    }

    fn upload_amplitude(&mut self) {
        self.graphics.renderer.set_amplitude(self.scene.amplitude());
    }

    /// An apply, undo or redo moved vertices: upload those, drop the region.
    fn mesh_changed(&mut self) {
        if let Some(range) = self.scene.changed_vertices() {
            self.graphics.renderer.update_mesh(self.scene.mesh(), range);
        }
        self.graphics.renderer.clear_weights();
        self.boundary_changed();
    }

    /// The boundary moved: redraw the overlay, forget the teaching views.
    fn boundary_changed(&mut self) {
        // Drawing a boundary shows it, even on a figure that hid its own.
        self.overlay.boundary = true;
        let overlay = render::scene_overlay(&self.scene, self.overlay);
        self.graphics.renderer.set_overlay(overlay.instances());
        self.teaching = None;
    }

    fn teaching(&mut self) -> &Teaching {
        let scene = &self.scene;
        self.teaching.get_or_insert_with(|| {
            let region = scene.tentative_region().map_err(|e| e.to_string())?;
            let surface = scene.chart_surface(&region);
            Ok((
                teaching::mapping_view(&region.map),
                teaching::profile(&region.map, &surface),
            ))
        })
    }
}

/// The signed m the readouts show for a force in `direction`.
fn signed_m(direction: ForceDirection, r: &Readouts) -> f64 {
    r.normal_amplitude
        .unwrap_or_else(|| r.amplitude.dot(direction.axis()))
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
