//! Surfaces and meshes: what a region is drawn on.
//!
//! Layer 2 of the crate (see `lib.rs`). May use glam, spade (for
//! triangulations), [`crate::names`] and the plate's convexity test;
//! must not use the maps or any layer above them (what a visitor edits, the
//! renderer, the shells): it is the geometry they all stand on.
//!
//! - [`mesh`]: indexed triangle meshes with normals, vertex areas, adjacency,
//!   an optional (s, t) chart per vertex and seams; local updates;
//! - [`surfaces`]: the built-in parametric surfaces and their tessellation;
//!   the [`surfaces::Parametrization`] trait every chart implements;
//! - [`periodic`]: charts that wrap round (a sphere's longitude);
//! - [`mirror`]: mirror planes, and the chart mirrors of the symmetric surfaces;
//! - [`sculpted`]: a built-in surface with what has been applied to it, still
//!   parametric;
//! - [`metric`]: lengths, areas, normals and centroids measured on a
//!   parametric surface;
//! - [`pick`]: ray → mesh point, closest mesh point;
//! - [`geodesic`]: distance along a mesh from a point, and its circles;
//! - [`polyline`]: even spacing along strokes and loops in space, and their
//!   simplification;
//! - [`refine`]: splitting a small region's triangles so that it deforms smoothly;
//! - [`polygon`]: area, winding, area centroid, barycentric coordinates,
//!   repeated points and convexity of chart polygons and triangles;
//! - [`locate`]: which triangle of a 2D triangulation holds a point;
//! - [`camera`]: the orbit camera and canvas pixel ↔ world ray;
//! - `triangulate` (with the `solver` feature): conforming triangulations of
//!   a chart polygon (spade), lifting, and locating points in them.

pub mod camera;
pub mod geodesic;
pub mod locate;
pub mod mesh;
pub mod metric;
pub mod mirror;
pub mod periodic;
pub mod pick;
pub mod polygon;
pub mod polyline;
pub mod refine;
pub mod sculpted;
pub mod surfaces;
#[cfg(feature = "solver")]
pub mod triangulate;
