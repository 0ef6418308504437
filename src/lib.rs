//! plate-sculpt: sculpt a surface as a clamped thin elastic plate.
//!
//! A closed boundary drawn on a surface is mapped to the unit disk (arc
//! length on the boundary, rays from the region's centre inside), where the
//! clamped plate under a uniform load q has the closed-form deflection
//! `m (ρ² − 1)²` with `m = q / (64 D)` and `D = E h³ / (12 (1 − μ²))`. Every
//! vertex of the region moves by that amount.
//!
//! The math ([`plate`], [`region`], [`disk_map`], [`deform`]) knows nothing of
//! GPUs or browsers; [`scene`] is the editable state both shells drive;
//! [`render`] owns wgpu; `web` (wasm32 only) is the browser's thin shell.

#![warn(missing_docs)]

pub mod camera;
pub mod deform;
pub mod disk_map;
pub mod io;
pub mod mesh;
pub mod mesh_region;
pub mod outline;
pub mod pick;
pub mod plate;
pub mod presets;
pub mod region;
pub mod render;
pub mod scene;
pub mod sculpted;
pub mod share;
pub mod surface_metric;
pub mod surfaces;
pub mod teaching;
#[cfg(target_arch = "wasm32")]
pub mod web;
