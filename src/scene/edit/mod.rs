//! What a visitor does to a scene, and the state those edits keep.
//!
//! The files here may change the [`Scene`](crate::scene::Scene)'s private
//! state; each holds one kind of edit as an `impl Scene` block, or a type
//! of the state:
//!
//! - [`boundary`]: the points of the boundary being drawn;
//! - [`close`]: closing the boundary into a region: its maps, the mirror
//!   image, the refinement of small mesh regions;
//! - [`apply`]: the plate's parameters; apply, undo, redo and reset;
//! - [`paint`]: the painted load;
//! - [`solves`]: the settings, and the solves a region needs, run at once
//!   or handed out as jobs and their answers taken;
//! - [`region`]: a closed region's parts (the drawn one and its mirror
//!   image), their maps and models, and the weights shown;
//! - [`history`]: the applied steps, kept sparsely for undo and redo;
//! - [`placement`]: how an imported mesh sits in view.
//!
//! May use the math layers, `scene`'s own [`crate::scene::settings`] and
//! [`crate::scene::error`], and one another; not `describe` or `derived`.

pub mod apply;
pub mod boundary;
pub mod close;
pub mod history;
pub mod paint;
pub mod placement;
pub mod region;
pub mod solves;
