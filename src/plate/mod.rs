//! The plate: its material and the deflection a uniform load gives.
//!
//! Layer 1 of the crate (see `lib.rs`): plain Rust and glam. It knows no
//! mesh, surface, scene, GPU or browser; everything else builds on it.
//!
//! - [`material`]: E, μ, h, validated, and the rigidity D = E h³ / (12 (1 − μ²));
//! - [`load`]: the force q (along an axis or the normal) and m = q / (64 D);
//! - [`disk`]: the closed form on the unit disk, w(ρ) = (ρ² − 1)².

pub mod disk;
pub mod load;
pub mod material;

pub use disk::{weight, weight_slope};
pub use load::{Amplitude, ForceDirection, Load, MAX_AMPLITUDE};
pub use material::{Material, PlateError, PlateWarning};
