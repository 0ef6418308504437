//! The browser's thin shell: a `PlateSculpt` object that a page drives with
//! canvas clicks, drags and slider values. It owns a [`Scene`] (what is
//! edited), an [`OrbitCamera`] (how it is seen) and a [`Graphics`] (how it
//! is drawn); every method either succeeds or throws an `Error` whose
//! message is meant for the visitor, and leaves the scene as it was.

use crate::camera::OrbitCamera;
use crate::plate::Material;
use crate::render::{self, Gpu, Renderer, SurfaceError, SurfaceFrames, View};
use crate::scene::Scene;
use crate::surfaces::BuiltinSurface;
use glam::{DVec3, Vec2};
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Quads per side of a built-in surface when the page does not say.
const DEFAULT_RESOLUTION: u32 = 160;
/// A click this close (CSS pixels) to the first point closes the boundary.
const CLOSE_RADIUS: f32 = 12.0;

/// The GPU side: device, canvas surface and renderer.
struct Graphics {
    gpu: Gpu,
    frames: SurfaceFrames,
    renderer: Renderer,
}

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

/// A sculpting session on one canvas.
#[wasm_bindgen]
pub struct PlateSculpt {
    scene: Scene,
    camera: OrbitCamera,
    viewport: Viewport,
    canvas: HtmlCanvasElement,
    graphics: Graphics,
    /// The force's direction; its magnitude lives in the scene's load.
    axis: DVec3,
    force_webgl2: bool,
    /// Names this session in the device-lost event.
    id: u32,
}

/// Session ids, so that a page with several sessions knows whose device went.
static NEXT_ID: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(1);

/// The event a session dispatches on `window` when its GPU device is lost;
/// `event.detail` is the session's `id`.
const DEVICE_LOST_EVENT: &str = "plate-sculpt-device-lost";

/// Dispatches the device-lost event from a microtask: WebGL2 reports the
/// loss from inside a call into the session, which a listener calling back
/// in would otherwise re-enter.
fn announce_device_lost(id: u32) {
    wasm_bindgen_futures::spawn_local(async move {
        let Some(window) = web_sys::window() else {
            return;
        };
        let init = web_sys::CustomEventInit::new();
        init.set_detail(&JsValue::from(id));
        if let Ok(event) = web_sys::CustomEvent::new_with_event_init_dict(DEVICE_LOST_EVENT, &init)
        {
            let _ = window.dispatch_event(&event);
        }
    });
}

impl Graphics {
    /// Opens a device for `canvas`: WebGPU where the browser offers an
    /// adapter (unless `force_webgl2`), else WebGL2. Its loss is announced
    /// for session `id`.
    async fn new(
        canvas: &HtmlCanvasElement,
        viewport: Viewport,
        force_webgl2: bool,
        id: u32,
    ) -> Result<Self, JsError> {
        let backends = if force_webgl2 {
            wgpu::Backends::GL
        } else {
            wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL
        };
        let instance = wgpu::util::new_instance_with_webgpu_detection(wgpu::InstanceDescriptor {
            backends,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        })
        .await;
        let (width, height) = viewport.device_pixels();
        canvas.set_width(width);
        canvas.set_height(height);
        let target = instance
            .create_surface(wgpu::SurfaceTarget::Canvas(canvas.clone()))
            .map_err(|e| {
                error(format!(
                    "this browser offers neither WebGPU nor WebGL2 for the canvas ({e})"
                ))
            })?;
        let gpu = Gpu::new(&instance, Some(&target), move || announce_device_lost(id))
            .await
            .map_err(error)?;
        let frames = SurfaceFrames::new(target, &gpu, (width, height)).map_err(error)?;
        let renderer = Renderer::new(&gpu, frames.view_format());
        Ok(Graphics {
            gpu,
            frames,
            renderer,
        })
    }
}

fn error(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

fn set(object: &Object, key: &str, value: impl Into<JsValue>) {
    // Setting a property on a plain object cannot fail.
    let _ = Reflect::set(object, &JsValue::from_str(key), &value.into());
}

#[wasm_bindgen]
impl PlateSculpt {
    /// Starts a session on `canvas`: picks WebGPU where the browser offers
    /// an adapter, else WebGL2 (always WebGL2 with `force_webgl2`), and shows
    /// the surface named `surface` ("plane", "dome", "wave").
    pub async fn create(
        canvas: HtmlCanvasElement,
        surface: Option<String>,
        force_webgl2: Option<bool>,
    ) -> Result<PlateSculpt, JsError> {
        install_panic_hook();
        let surface = match surface.as_deref() {
            None | Some("") => BuiltinSurface::Plane,
            Some(name) => BuiltinSurface::from_name(name)
                .ok_or_else(|| error(format!("unknown surface \"{name}\"")))?,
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
            axis: DVec3::Z,
            force_webgl2,
            id,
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
                set(&entry, "name", s.name());
                set(&entry, "label", s.label());
                JsValue::from(entry)
            })
            .collect()
    }

    /// Switches to a built-in surface at `resolution` quads per side
    /// (default 160); the boundary is cleared, the parameters kept.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(&mut self, name: &str, resolution: Option<u32>) -> Result<(), JsError> {
        let surface = BuiltinSurface::from_name(name)
            .ok_or_else(|| error(format!("unknown surface \"{name}\"")))?;
        let resolution = resolution.unwrap_or(DEFAULT_RESOLUTION);
        if !(1..=1024).contains(&resolution) {
            return Err(error(format!(
                "resolution {resolution} is outside 1 to 1024 quads per side"
            )));
        }
        let mut scene = Scene::new(surface, resolution);
        scene
            .set_plate(self.scene.material(), self.scene.load())
            .map_err(error)?;
        self.scene = scene;
        let (lo, hi) = self.scene.mesh().bounds();
        self.camera = OrbitCamera::framing(lo, hi);
        self.upload_all();
        Ok(())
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
                if self.scene.region().is_some() {
                    self.graphics.renderer.clear_weights();
                }
                self.scene.add_point(hit);
                self.upload_overlay();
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
        self.upload_overlay();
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
        self.upload_overlay();
        removed
    }

    /// Removes the boundary and its deformation.
    #[wasm_bindgen(js_name = clearBoundary)]
    pub fn clear_boundary(&mut self) {
        if self.scene.region().is_some() {
            self.graphics.renderer.clear_weights();
        }
        self.scene.clear();
        self.upload_overlay();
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
    /// axis "x", "y" or "z".
    #[wasm_bindgen(js_name = setForce)]
    pub fn set_force(&mut self, q: f64, axis: &str) -> Result<(), JsError> {
        let direction = match axis {
            "x" => DVec3::X,
            "y" => DVec3::Y,
            "z" => DVec3::Z,
            other => {
                return Err(error(format!(
                    "unknown force direction \"{other}\"; use x, y or z"
                )));
            }
        };
        self.scene
            .set_plate(self.scene.material(), q * direction)
            .map_err(error)?;
        self.axis = direction;
        self.upload_amplitude();
        Ok(())
    }

    /// The readouts: `{ D, m, amplitude: [x, y, z], max, region, points,
    /// closed, centre: [x, y, z] | null, warnings: [string] }`, where m is
    /// the signed amplitude along the force direction.
    pub fn readouts(&self) -> Object {
        let r = self.scene.readouts();
        let out = Object::new();
        set(&out, "D", r.rigidity);
        set(&out, "m", r.amplitude.dot(self.axis));
        set(&out, "amplitude", vector(r.amplitude));
        set(&out, "max", r.max_displacement);
        set(&out, "region", r.region_vertices as u32);
        set(&out, "points", self.scene.points().len() as u32);
        set(&out, "closed", r.centre.is_some());
        set(
            &out,
            "centre",
            r.centre.map_or(JsValue::NULL, |c| vector(c).into()),
        );
        let warnings: Array = r.warnings.iter().map(|w| JsValue::from_str(w)).collect();
        set(&out, "warnings", warnings);
        out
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
    /// Uploads everything the renderer shows: mesh, weights, m, overlay.
    fn upload_all(&mut self) {
        let (lo, hi) = self.scene.base_surface().domain();
        // About twelve grid lines across the chart.
        let spacing = ((hi - lo).max_element() / 12.0) as f32;
        self.graphics.renderer.set_mesh(self.scene.mesh(), spacing);
        if let Some(region) = self.scene.region() {
            self.graphics
                .renderer
                .set_weights(region.weights().samples());
        }
        self.upload_amplitude();
        self.upload_overlay();
    }

    fn upload_amplitude(&mut self) {
        self.graphics
            .renderer
            .set_amplitude(self.scene.amplitude().as_vec3());
    }

    fn upload_overlay(&mut self) {
        let overlay = render::scene_overlay(&self.scene);
        self.graphics.renderer.set_overlay(overlay.instances());
    }
}

fn vector(v: DVec3) -> Array {
    [v.x, v.y, v.z]
        .iter()
        .map(|&c| JsValue::from_f64(c))
        .collect()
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

/// The deformation core without a canvas: a surface, a boundary given in
/// world coordinates, and the readouts. For measuring the core in the
/// browser and for pages that want the numbers without the picture.
#[wasm_bindgen]
pub struct SculptCore {
    scene: Scene,
}

#[wasm_bindgen]
impl SculptCore {
    /// A built-in surface at `resolution` quads per side (1 to 1024).
    #[wasm_bindgen(constructor)]
    pub fn new(surface: &str, resolution: u32) -> Result<SculptCore, JsError> {
        let surface = BuiltinSurface::from_name(surface)
            .ok_or_else(|| error(format!("unknown surface \"{surface}\"")))?;
        if !(1..=1024).contains(&resolution) {
            return Err(error(format!(
                "resolution {resolution} is outside 1 to 1024 quads per side"
            )));
        }
        Ok(SculptCore {
            scene: Scene::new(surface, resolution),
        })
    }

    /// Number of mesh vertices.
    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> u32 {
        self.scene.mesh().vertex_count() as u32
    }

    /// Adds the surface point closest to (x, y, z) to the boundary.
    #[wasm_bindgen(js_name = addPoint)]
    pub fn add_point(&mut self, x: f32, y: f32, z: f32) -> Result<(), JsError> {
        let p = glam::Vec3::new(x, y, z);
        if !p.is_finite() {
            return Err(error(
                "the point has a coordinate that is not a finite number",
            ));
        }
        self.scene.add_point_near(p);
        Ok(())
    }

    /// Closes the boundary and computes the weights; returns the number of
    /// vertices in the region.
    pub fn close(&mut self) -> Result<u32, JsError> {
        self.scene.close().map_err(error)?;
        Ok(self.scene.readouts().region_vertices as u32)
    }

    /// Sets the material and the force vector (qx, qy, qz).
    #[wasm_bindgen(js_name = setPlate)]
    pub fn set_plate(
        &mut self,
        e: f64,
        nu: f64,
        h: f64,
        qx: f64,
        qy: f64,
        qz: f64,
    ) -> Result<(), JsError> {
        let material = Material::new(e, nu, h).map_err(error)?;
        self.scene
            .set_plate(material, DVec3::new(qx, qy, qz))
            .map_err(error)
    }

    /// The readouts, as [`PlateSculpt::readouts`] with m along z.
    pub fn readouts(&self) -> Object {
        let r = self.scene.readouts();
        let out = Object::new();
        set(&out, "D", r.rigidity);
        set(&out, "m", r.amplitude.z);
        set(&out, "amplitude", vector(r.amplitude));
        set(&out, "max", r.max_displacement);
        set(&out, "region", r.region_vertices as u32);
        out
    }
}
