//! The closed form on the unit disk: the clamped plate under a uniform load
//! deflects by m (ρ² − 1)², m = q / (64 D).
//!
//! The trial function (u² + v² − 1)² vanishes with its slope on the rim and
//! has Δ²(u² + v² − 1)² = 64, so the thin-plate equation Δ²ξ = q / D is solved
//! exactly by ξ = m (ρ² − 1)². This file is the one place that writes the
//! profile: every map, the renderer's samples and the teaching views take it
//! from here.

/// The disk deflection profile w(ρ) = (ρ² − 1)² for ρ < 1, and 0 outside.
///
/// Multiplied by m it is the displacement; it is 1 at the centre and leaves
/// the rim with zero value and zero slope.
#[inline]
pub fn weight(rho: f64) -> f64 {
    if rho < 1.0 {
        let a = rho * rho - 1.0;
        a * a
    } else {
        0.0
    }
}

/// dw/dρ = 4 ρ (ρ² − 1) for ρ < 1, and 0 outside.
#[inline]
pub fn weight_slope(rho: f64) -> f64 {
    if rho < 1.0 {
        4.0 * rho * (rho * rho - 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weight_profile_is_one_at_centre_and_flat_at_rim() {
        assert_eq!(weight(0.0), 1.0);
        assert_eq!(weight(1.0), 0.0);
        assert_eq!(weight(1.5), 0.0);
        assert_eq!(weight_slope(1.0), 0.0);
        assert_eq!(weight_slope(0.0), 0.0);
        let (r, h) = (0.3, 1e-6);
        let fd = (weight(r + h) - weight(r - h)) / (2.0 * h);
        assert!((fd - weight_slope(r)).abs() < 1e-8);
    }
}
