//! Regions and their maps to the unit disk: from the boundary a visitor
//! draws to a weight per vertex.
//!
//! Layer 3 of the crate (see `lib.rs`). May use [`crate::geometry`], the
//! closed form of [`crate::plate::disk`] and faer's sparse solvers; must not use any layer above it
//! (what a visitor edits, the renderer, the shells).
//!
//! - [`region`]: a closed boundary in a 2D chart, its arc length, area
//!   centroid and the star-shape test;
//! - [`radial`]: the paper's map — arc length on the boundary, rays from the
//!   centre O inside — as a gauge function, O(log B) per point;
//! - [`harmonic`]: a bijection onto the disk for any simple region given as a
//!   triangle mesh (a U, a C, a comb), the paper's arc length on the
//!   boundary and a mean-value Laplace solve inside (needs the `solver`
//!   feature: sparse factorisations from faer);
//! - [`weights`]: per vertex ρ, w and ∇w for the renderer, and displaced
//!   positions (`gradient`: ∇w on one triangle, for both maps);
//! - [`mesh_region`]: regions on meshes without parameters — edge paths, the
//!   loop's inside, the projection chart, folds;
//! - [`outline`]: the boundary as drawn (chart points or mesh vertices) and
//!   the region it closes into.
//!
//! A region passes through these types, one per concept, from the click to
//! the weights (the solve's and the scene's are named here too, so that
//! the chain reads in one place):
//!
//! | concept | type | where |
//! |---|---|---|
//! | the boundary being drawn | [`outline::Outline`] of [`outline::BoundaryPoint`]s | here |
//! | a closed polygon in a chart, with its arc length | [`region::Boundary`] | here |
//! | a boundary with its centre, star-shaped from it | [`region::Region`] | here |
//! | a region cut out of a mesh by a loop of edges, and its projection chart | [`mesh_region::MeshRegion`] | here |
//! | a closed region in its chart, ready for a disk map | [`outline::RegionChart`] | here |
//! | a chart region triangulated for a solve | `geometry::triangulate::ChartMesh` | geometry |
//! | a region's solve, asked and answered | `solve::RegionJob`, `solve::RegionSolution` | solve |
//! | one region of a scene (the drawn one or its mirror image) | `scene::RegionPart` | scene |
//! | the scene's closed region: its parts and the weights shown | `scene::ClosedRegion` | scene |

mod gradient;
#[cfg(feature = "solver")]
pub mod harmonic;
pub mod mesh_region;
pub mod outline;
pub mod radial;
pub mod region;
pub mod weights;
