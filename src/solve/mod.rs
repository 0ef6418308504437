//! The numerical solves on a region's own triangulation: the exact
//! clamped plate beside the paper's formula, and the harmonic disk map for
//! regions the paper's rays cannot take.
//!
//! Layer 3 of the crate (see `lib.rs`), beside [`crate::map`]. May use
//! [`crate::plate`] (the exact solver, the size-aware estimate),
//! [`crate::geometry`] (triangulation, surfaces) and [`crate::map`] (regions,
//! the harmonic map); must not use any layer above (what a visitor edits,
//! the renderer, the shells). Everything here needs the `solver` feature
//! (faer and spade): the page's own wasm module has none of it and hands the
//! work to a Web Worker running a module that has.

use crate::geometry::triangulate::ChartMesh;
use crate::plate::exact::PlateMesh;
use glam::{DVec2, DVec3};

/// A chart mesh lifted onto a surface by `lift`, clamped on its boundary
/// loop: the plate to solve on.
pub fn plate_mesh(chart: &ChartMesh, lift: impl Fn(DVec2) -> DVec3) -> PlateMesh {
    PlateMesh {
        positions: chart.lift(lift),
        triangles: chart.triangles.clone(),
        fixed: chart.boundary_mask(),
    }
}

/// A chart mesh as a flat plate in the plane z = 0.
pub fn flat_plate_mesh(chart: &ChartMesh) -> PlateMesh {
    plate_mesh(chart, |p| p.extend(0.0))
}
