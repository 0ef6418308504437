//! What describes a scene: a spec, a link, the paper's figures.

pub mod link;
pub mod presets;
pub mod spec;
