//! What is computed from a scene for display: it reads the scene through
//! its public accessors only, and changes nothing.
//!
//! - [`readouts`]: the numbers beside the sliders, and the text alternative;
//! - [`teaching`]: data for the mapping inset and the deflection profile;
//! - [`query`]: displacements read off the disk map at any point;
//! - [`shape`]: the deformed surface, as shown and as exported.
//!
//! May use the math layers and the scene's public types (its region's
//! among them); not [`crate::scene::describe`].

pub mod query;
pub mod readouts;
pub mod shape;
pub mod teaching;
