//! The GPU side of a browser session: device, canvas surface, renderer,
//! and the event that tells the page a device was lost.

use super::error;
use crate::render::{Antialias, Gpu, Renderer, SurfaceFrames};
use crate::session::Viewport;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Device, canvas surface and renderer of one session.
pub(super) struct Graphics {
    pub gpu: Gpu,
    pub frames: SurfaceFrames,
    pub renderer: Renderer,
}

/// The event a session dispatches on `window` when its GPU device is lost;
/// `event.detail` is the session's `id`.
const DEVICE_LOST_EVENT: &str = "plate-sculpt-device-lost";

impl Graphics {
    /// Opens a device for `canvas`: WebGPU where the browser offers an
    /// adapter (unless `force_webgl2`), else WebGL2; without the `webgl`
    /// feature, WebGPU or an error that says so; frames multisampled as
    /// `antialias` says. Its loss is announced for session `id`.
    pub async fn new(
        canvas: &HtmlCanvasElement,
        viewport: Viewport,
        force_webgl2: bool,
        antialias: Antialias,
        id: u32,
    ) -> Result<Self, JsError> {
        let backends = if force_webgl2 {
            wgpu::Backends::GL
        } else {
            wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL
        };
        // The WebGPU-only build has no WebGL2 to fall back to: say so rather
        // than let wgpu find no backend (www/loader.js picks the build).
        #[cfg(not(feature = "webgl"))]
        {
            if force_webgl2 {
                return Err(error(
                    "this is the WebGPU-only build of plate-sculpt, without WebGL2; \
                     load the WebGL2 build (pkg/plate_sculpt_webgl2.js) to use WebGL2",
                ));
            }
            if !wgpu::util::is_browser_webgpu_supported().await {
                return Err(error(
                    "this browser offers no WebGPU adapter, and this is the WebGPU-only \
                     build of plate-sculpt; load the WebGL2 build (pkg/plate_sculpt_webgl2.js)",
                ));
            }
        }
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
        let renderer = Renderer::new(&gpu, frames.view_format(), antialias);
        Ok(Graphics {
            gpu,
            frames,
            renderer,
        })
    }
}

/// Dispatches the device-lost event from a microtask: WebGL2 reports the
/// loss from inside a call into the session, which a listener calling back
/// in would otherwise re-enter.
pub(super) fn announce_device_lost(id: u32) {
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
