//! A figure drawn offscreen, natively: the command line's `figure` and
//! `figures`, through the same session and drawing rules as the browser.

use super::{Session, SessionError, Viewport, draw};
use crate::render::{Gpu, Offscreen, ReadbackError};
use crate::scene::SceneSpec;

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The figure's scene could not be built.
    #[error("{0}")]
    Session(#[from] SessionError),
    /// Reading the image back failed.
    #[error("{0}")]
    Readback(#[from] ReadbackError),
}

/// Draws the figure `id` at `width` × `height` pixels: RGBA, 8 bits per
/// channel, sRGB, rows top to bottom.
pub fn render_preset(gpu: &Gpu, id: &str, width: u32, height: u32) -> Result<Vec<u8>, FigureError> {
    let viewport = Viewport::new(width as f32, height as f32, 1.0);
    let spec = SceneSpec {
        preset: Some(id.to_string()),
        ..SceneSpec::default()
    };
    let mut session = Session::from_spec(&spec, viewport)?;
    let mut target = Offscreen::new(gpu, width, height);
    draw::sync(&mut target.renderer, &mut session);
    Ok(target.render(&session.view())?)
}
