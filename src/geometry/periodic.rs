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
        d.x -= (d.x / p).round() * p;
    }
    if let Some(p) = periods[1] {
        d.y -= (d.y / p).round() * p;
    }
    d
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
    fn copies_are_taken_within_half_a_period() {
        let periods = [Some(TAU), None];
        let x = nearest_copy(DVec2::new(0.1, 5.0), DVec2::new(6.2, 0.0), periods);
        assert!((x - DVec2::new(0.1 + TAU, 5.0)).length() < 1e-12);
        let same = nearest_copy(DVec2::new(0.1, 5.0), DVec2::new(6.2, 0.0), [None, None]);
        assert!((same - DVec2::new(0.1, 5.0)).length() < 1e-12);
    }
}
