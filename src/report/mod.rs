//! What the native shells report of a deformation: a request (a surface or
//! mesh, a boundary, the plate and the table's settings) built into a scene
//! with the command line's words for every refusal, and the stats of that
//! scene, the `--stats` JSON. The command line (`plate-sculpt deform`) and
//! the Python package (`plate_sculpt.deform`) both call these, so the two
//! cannot disagree on a key, a value or a message.
//!
//! Layer 5 of the crate (see `lib.rs`), native only (serde is not in the
//! browser's build). May use [`crate::scene`], [`crate::io`],
//! [`crate::plate`] and [`crate::geometry`]; must not use
//! [`crate::session`], [`crate::render`] or any shell.

pub mod fields;
pub mod request;
pub mod stats;

pub use fields::{Deformed, ExactField};
pub use request::{DeformRequest, MeshInput};
pub use stats::{Stats, StatsRequest};
