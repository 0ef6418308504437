//! Charts that wrap round: the sphere's longitude, the torus's two angles,
//! the bust's angle. One chart point stands for a whole row of copies a
//! period apart; the geometry reads whichever copy is nearest.

use glam::DVec2;

/// The period of s and of t, None for a coordinate that does not wrap.
pub type Periods = [Option<f64>; 2];

/// `d` with whole periods removed from each wrapping coordinate, so that it
/// lies within half a period of zero: the shortest offset between two copies.
#[inline]
pub fn wrap_offset(mut d: DVec2, periods: Periods) -> DVec2 {
    if let Some(p) = periods[0] {
        d.x -= round(d.x / p) * p;
    }
    if let Some(p) = periods[1] {
        d.y -= round(d.y / p) * p;
    }
    d
}

/// `x.round()` (halves away from zero) without a call: `f64::round` is a
/// library call on x86-64 without SSE4.1 and in wasm32, and this runs for
/// every vertex of a region on a wrapping chart.
#[inline]
fn round(x: f64) -> f64 {
    // Below 2⁵² the integer part converts exactly and the fraction is exact.
    if x.abs() < 4_503_599_627_370_496.0 {
        let whole = x as i64;
        let fraction = x - whole as f64;
        let rounded = whole + (fraction >= 0.5) as i64 - (fraction <= -0.5) as i64;
        (rounded as f64).copysign(x)
    } else {
        x.round()
    }
}

/// The copy of chart point `x` nearest `near` (x itself on a chart that
/// does not wrap).
#[inline]
pub fn nearest_copy(x: DVec2, near: DVec2, periods: Periods) -> DVec2 {
    near + wrap_offset(x - near, periods)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn rounding_matches_the_standard_library() {
        let cases = [
            0.0,
            -0.0,
            0.3,
            -0.3,
            0.5,
            -0.5,
            0.49999999999999994,
            1.5,
            -2.5,
            2.5000001,
            -7.4999,
            1e15 + 0.5,
            4.5e15,
            -1e300,
            f64::INFINITY,
            f64::NAN,
        ];
        for x in cases {
            let (ours, std) = (round(x), x.round());
            assert!(
                ours.to_bits() == std.to_bits() || (ours.is_nan() && std.is_nan()),
                "{x}: {ours} vs {std}"
            );
        }
    }

    #[test]
    fn copies_are_taken_within_half_a_period() {
        let periods = [Some(TAU), None];
        let x = nearest_copy(DVec2::new(0.1, 5.0), DVec2::new(6.2, 0.0), periods);
        assert!((x - DVec2::new(0.1 + TAU, 5.0)).length() < 1e-12);
        let same = nearest_copy(DVec2::new(0.1, 5.0), DVec2::new(6.2, 0.0), [None, None]);
        assert!((same - DVec2::new(0.1, 5.0)).length() < 1e-12);
    }
}
