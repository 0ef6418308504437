//! A preset drawn offscreen, natively: the command line's `figure`.

use super::{Gpu, Offscreen, OverlayOptions, ReadbackError, View, scene_overlay};
use crate::camera::OrbitCamera;
use crate::presets::Preset;
use crate::scene::SceneError;
use glam::Vec2;

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The preset's scene could not be built.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// Reading the image back failed.
    #[error("{0}")]
    Readback(#[from] ReadbackError),
}

/// Draws `preset` at `width` × `height` pixels: RGBA, 8 bits per channel,
/// sRGB, rows top to bottom.
pub fn render_preset(
    gpu: &Gpu,
    preset: &Preset,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, FigureError> {
    let scene = preset.scene()?;
    let mut target = Offscreen::new(gpu, width, height);
    let overlay = scene_overlay(
        &scene,
        OverlayOptions {
            boundary: preset.show_boundary,
            applied: preset.show_boundary,
        },
    );
    target.renderer.load_scene(&scene, &overlay);
    let (lo, hi) = scene.mesh().bounds();
    let camera = OrbitCamera::posed(lo, hi, preset.camera);
    let view = View::from_camera(&camera, Vec2::new(width as f32, height as f32), 1.0);
    Ok(target.render(&view)?)
}
