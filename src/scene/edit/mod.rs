//! What a visitor edits on a scene: the boundary, closing it, apply and
//! undo, the solves.

pub mod close;
pub mod history;
pub mod placement;
pub mod points;
pub mod region;
pub mod solves;
