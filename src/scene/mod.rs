//! What a visitor edits: a surface, the boundary drawn on it, the plate and
//! the deformations applied — free of GPU, browser and command line.
//!
//! Layer 4 of the crate (see `lib.rs`). May use [`crate::plate`],
//! [`crate::geometry`], [`crate::map`] and [`crate::io`]; must not use wgpu
//! ([`crate::render`]) or anything of the browser. Both shells drive the
//! same [`Scene`], and every product rule about it lives here, with native
//! tests:
//!
//! - [`controls`]: every setting a visitor can change and every readout,
//!   declared once (the link, the element, the command line and the docs
//!   read or are generated from it);
//! - [`edit`]: the [`Scene`] and every edit on it (points, plate, apply,
//!   undo, redo, reset, export);
//! - [`close`]: closing the boundary into a region: its maps, the mirror
//!   image, the refinement of small mesh regions;
//! - [`history`]: the applied steps, kept sparsely for undo and redo;
//! - [`placement`]: how an imported mesh sits in view;
//! - [`query`]: displacements read off the disk map at any point;
//! - [`readouts`]: the numbers beside the sliders, and the text alternative;
//! - [`region`]: a closed region's parts (the drawn one and its mirror
//!   image), their maps and models, and the weights shown;
//! - [`solves`]: the model, the map choice, the mirror, and the solves a
//!   region needs, run at once or handed out as jobs;
//! - [`presets`]: the paper's figures as scenes;
//! - [`spec`]: [`SceneSpec`], the one description of a scene that a link and
//!   the command line's arguments both become, and how it is built;
//! - [`link`]: a [`SceneSpec`] in a URL hash, parsed strictly;
//! - [`teaching`]: data for the mapping inset and the deflection profile,
//!   for a scene's region.

pub mod close;
pub mod controls;
pub mod edit;
pub mod history;
pub mod link;
pub mod placement;
pub mod presets;
pub mod query;
pub mod readouts;
pub mod region;
pub mod solves;
pub mod spec;
pub mod teaching;

pub use crate::map::outline::BoundaryPoint;
pub use close::Refine;
pub use edit::{ChartSurface, Scene, SceneError, Source};
pub use history::HISTORY_LIMIT;
pub use placement::Placement;
pub use query::Query;
pub use readouts::{Readouts, Value};
pub use region::{ClosedRegion, MapChoice, MapKind, Model, Shading};
pub use solves::SolveMode;
pub use spec::{SceneSpec, SpecError};
