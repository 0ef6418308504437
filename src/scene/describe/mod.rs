//! What describes a scene, apart from the scene itself:
//!
//! - [`spec`]: [`SceneSpec`](spec::SceneSpec), the one description of a
//!   scene that a link and the command line's arguments both become, and
//!   how it is built;
//! - [`link`]: a spec in a URL hash, parsed strictly;
//! - [`presets`]: the paper's figures as scenes.
//!
//! Builds scenes through their public edits only. May use the math layers
//! and the scene's public types; not [`crate::scene::derived`] (but in
//! tests, to read a built scene's readouts).

pub mod link;
pub mod presets;
pub mod spec;
