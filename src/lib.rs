//! plate-sculpt: sculpt a surface as a clamped thin elastic plate.
//!
//! A closed boundary drawn on a surface is mapped to the unit disk (arc
//! length on the boundary, rays from the region's centre inside), where the
//! clamped plate under a uniform load q has the closed-form deflection
//! `m (ρ² − 1)²` with `m = q / (64 D)` and `D = E h³ / (12 (1 − μ²))`. Every
//! vertex of the region moves by that amount.
//!
//! The modules are layers; each may use the ones above it in this list and
//! none below (every module's doc says so again):
//!
//! | layer | module | what it holds |
//! |---|---|---|
//! | 0 | [`names`] | the one "unknown name; choose one of …" error |
//! | 1 | [`plate`] | material, rigidity D, load, amplitude m, the disk's closed form |
//! | 2 | [`geometry`] | meshes, built-in surfaces, sculpted surfaces, surface metric, picking, camera |
//! | 3 | [`map`] | regions in a chart, the radial and harmonic disk maps, weights, regions on meshes, outlines |
//! | 3 | [`io`] | mesh files: OBJ, STL, PLY, GLB, read and written from bytes |
//! | 3 | [`solve`] | jobs for the exact plate and the harmonic map on a region's own triangulation, and (the `solver` feature) running them |
//! | 4 | [`scene`] | the scene and its settings; what a visitor edits (`edit`: boundary, close, apply, solves, history), what describes a scene (`describe`: `SceneSpec`, links, figures), what is derived for display (`derived`: readouts, teaching views, queries) |
//! | 4 | [`render`] | wgpu: meshes, per-vertex samples, one amplitude, overlay instances |
//! | 5 | [`session`] | a scene with its camera and shown choices (links, surfaces, solves as bytes, each in its file); what the renderer draws of it |
//! | 5 | `report` | native only: a deformation asked for (surface or mesh, boundary, plate, settings) built into a scene, and its stats (the command line's and the Python package's) |
//! | 6 | `web` | the browser's `#[wasm_bindgen]` shell (wasm32 only): conversions to and from JS |
//! | 6 | `worker` | the solver worker's shell (wasm32, `worker` feature): job bytes in, answer bytes out |
//! |   | `bin/plate-sculpt` | the command line: arguments to a `report::DeformRequest`, stats, files, figures |
//!
//! The math (`plate`, `geometry`, `map`) names no wgpu, web or scene type;
//! `render` names no scene; the shells hold no product rule of their own.

#![warn(missing_docs)]

pub mod geometry;
pub mod io;
pub mod map;
pub mod names;
pub mod plate;
#[cfg(feature = "render")]
pub mod render;
#[cfg(not(target_arch = "wasm32"))]
pub mod report;
pub mod scene;
#[cfg(feature = "render")]
pub mod session;
pub mod solve;
#[cfg(all(target_arch = "wasm32", not(feature = "worker")))]
pub mod web;
#[cfg(all(target_arch = "wasm32", feature = "worker"))]
pub mod worker;
