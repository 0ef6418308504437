//! The plate: its material and the deflection a uniform load gives.
//!
//! Layer 1 of the crate (see `lib.rs`): plain Rust and glam (and faer for
//! the exact solve). It knows no
//! mesh, surface, scene, GPU or browser; everything else builds on it.
//!
//! - [`material`]: E, μ, h, validated, and the rigidity D = E h³ / (12 (1 − μ²));
//! - [`load`]: the force q (along an axis or the normal) and m = q / (64 D);
//! - [`disk`]: the closed form on the unit disk, w(ρ) = (ρ² − 1)²;
//! - [`edge`]: clamped or simply supported, and the simply supported
//!   disk's closed form;
//! - [`estimate`]: a size-aware amplitude m R⁴ without a solve;
//! - [`paint`]: a painted load, q (1 + s(x)) from brush dabs;
//! - `exact` (with the `solver` feature): the exact clamped plate on any
//!   triangle mesh, Δ²φ = 1, by the mixed bi-Laplacian and sparse Cholesky.

pub mod disk;
pub mod edge;
pub mod estimate;
#[cfg(feature = "solver")]
pub mod exact;
#[cfg(feature = "solver")]
pub mod large;
pub mod load;
pub mod material;
pub mod paint;

pub use disk::{weight, weight_slope};
pub use edge::{Edge, InPlane};
pub use load::{Amplitude, ForceDirection, Load, MAX_AMPLITUDE};
pub use material::{Material, PlateError, PlateWarning};
pub use paint::{Dab, PaintError, PaintedLoad};
