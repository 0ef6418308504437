//! Getting an adapter, a device and a queue, in the browser (WebGPU or
//! WebGL2, for a given surface) or natively without a window.

use std::sync::{Arc, Mutex};

/// Why no GPU could be used.
#[derive(Debug, Clone, thiserror::Error)]
pub enum GpuError {
    /// No adapter matched (no WebGPU, no WebGL2, no native driver).
    #[error("no graphics adapter is available ({0})")]
    NoAdapter(String),
    /// The adapter refused to open a device.
    #[error("the graphics device could not be opened ({0})")]
    NoDevice(String),
    /// The surface cannot be drawn to with this adapter.
    #[error("the canvas cannot be drawn to with this graphics adapter")]
    SurfaceUnsupported,
}

/// An open device, its queue and what it runs on.
#[derive(Debug, Clone)]
pub struct Gpu {
    /// The adapter the device came from.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Why the device was lost, once it has been.
    lost: Arc<Mutex<Option<String>>>,
    /// The first error the device reported outside an error scope.
    error: Arc<Mutex<Option<String>>>,
}

impl Gpu {
    /// Opens a device on `instance`, able to draw to `surface` if given
    /// (WebGL2 needs the surface to pick its adapter). `on_lost` runs when
    /// the device is lost, so that the owner can rebuild without waiting for
    /// its next frame.
    pub async fn new(
        instance: &wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
        on_lost: impl Fn() + Send + 'static,
    ) -> Result<Self, GpuError> {
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: surface,
                ..Default::default()
            })
            .await
            .map_err(|e| GpuError::NoAdapter(e.to_string()))?;
        if let Some(surface) = surface
            && surface.get_capabilities(&adapter).formats.is_empty()
        {
            return Err(GpuError::SurfaceUnsupported);
        }
        let supported = adapter.limits();
        // WebGL2's limits everywhere, but buffers as large as the adapter
        // allows: a million-vertex mesh needs more than the default.
        let mut limits =
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(supported.clone());
        limits.max_buffer_size = supported.max_buffer_size;
        limits.max_storage_buffer_binding_size = limits
            .max_storage_buffer_binding_size
            .min(supported.max_storage_buffer_binding_size);
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("plate-sculpt"),
                required_features: wgpu::Features::empty(),
                required_limits: limits,
                ..Default::default()
            })
            .await
            .map_err(|e| GpuError::NoDevice(e.to_string()))?;
        let lost = Arc::new(Mutex::new(None));
        let slot = lost.clone();
        device.set_device_lost_callback(move |reason, message| {
            let why = if message.is_empty() {
                format!("{reason:?}")
            } else {
                format!("{reason:?}: {message}")
            };
            if let Ok(mut slot) = slot.lock() {
                slot.get_or_insert(why);
            }
            on_lost();
        });
        // Record errors instead of wgpu's default of panicking on them.
        let error = Arc::new(Mutex::new(None));
        let slot = error.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut slot) = slot.lock() {
                slot.get_or_insert(e.to_string());
            }
        }));
        Ok(Gpu {
            adapter,
            device,
            queue,
            lost,
            error,
        })
    }

    /// Opens a device natively with no surface (offscreen figures, tests).
    #[cfg(not(target_arch = "wasm32"))]
    pub async fn headless() -> Result<Self, GpuError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::from_env()
                .unwrap_or(wgpu::Backends::VULKAN | wgpu::Backends::GL),
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        Self::new(&instance, None, || {}).await
    }

    /// "webgpu", "webgl2", or the native backend's name.
    pub fn backend_name(&self) -> &'static str {
        match self.adapter.get_info().backend {
            wgpu::Backend::BrowserWebGpu => "webgpu",
            wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "webgl2",
            wgpu::Backend::Gl => "gl",
            wgpu::Backend::Vulkan => "vulkan",
            wgpu::Backend::Metal => "metal",
            wgpu::Backend::Dx12 => "dx12",
            _ => "other",
        }
    }

    /// Why the device was lost (driver reset, tab in the background too
    /// long, `destroy()`), once it has been; everything on it must then be
    /// rebuilt on a new device.
    pub fn lost(&self) -> Option<String> {
        self.lost.lock().ok().and_then(|slot| slot.clone())
    }

    /// Destroys the device as a driver reset would, and records the loss at
    /// once (the browser's own notification may come much later).
    pub fn destroy(&self, why: &str) {
        self.device.destroy();
        if let Ok(mut slot) = self.lost.lock() {
            slot.get_or_insert_with(|| why.to_string());
        }
    }

    /// Takes the first uncaptured device error, if any.
    pub fn take_error(&self) -> Option<String> {
        self.error.lock().ok().and_then(|mut slot| slot.take())
    }
}
