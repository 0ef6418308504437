//! The numerical solves on a region's own triangulation: the exact
//! clamped plate beside the paper's formula, and the harmonic disk map for
//! regions the paper's rays cannot take.
//!
//! Layer 3 of the crate (see `lib.rs`), beside [`crate::map`]. May use
//! [`crate::plate`] (the exact solver, the size-aware estimate),
//! [`crate::geometry`] (triangulation, surfaces) and [`crate::map`] (regions,
//! the harmonic map); must not use any layer above (what a visitor edits,
//! the renderer, the shells).
//!
//! - [`job`]: what a solve is asked and answers, as data that crosses to a
//!   Web Worker and back ([`wire`] is its byte form);
//! - `run` (the `solver` feature: faer and spade): doing it. The page's own
//!   wasm module has no solver and hands jobs to a worker whose module has.

pub mod job;
#[cfg(feature = "solver")]
pub mod run;
pub mod wire;

pub use job::{LargeSpec, RegionJob, RegionSolution, SolveFailure, SupportSpec};

#[cfg(feature = "solver")]
use crate::geometry::triangulate::ChartMesh;
#[cfg(feature = "solver")]
use crate::plate::exact::PlateMesh;
#[cfg(feature = "solver")]
use glam::{DVec2, DVec3};

/// A chart mesh lifted onto a surface by `lift`, clamped on its boundary
/// loop: the plate to solve on.
#[cfg(feature = "solver")]
pub fn plate_mesh(chart: &ChartMesh, lift: impl Fn(DVec2) -> DVec3) -> PlateMesh {
    PlateMesh {
        positions: chart.lift(lift),
        triangles: chart.triangles.clone(),
        fixed: chart.boundary_mask(),
    }
}

/// A chart mesh as a flat plate in the plane z = 0.
#[cfg(feature = "solver")]
pub fn flat_plate_mesh(chart: &ChartMesh) -> PlateMesh {
    plate_mesh(chart, |p| p.extend(0.0))
}
