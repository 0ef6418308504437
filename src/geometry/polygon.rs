//! Polygons and triangles in a 2D chart, as plain point lists: area and
//! winding, the area centroid, barycentric coordinates, dropping repeated
//! points, turning and winding numbers, and convexity.
//!
//! A polygon is its points in order, closing from the last to the first
//! (no closing copy of the first point). Sums that multiply coordinates
//! (the shoelace, the centroid's moments) are taken relative to the first
//! point: far from the origin the products of raw coordinates are huge and
//! their differences, the area, lose most of their digits.
//!
//! Plain glam; not wgpu, web or scene.

use glam::{DVec2, DVec3};
use std::borrow::Borrow;
use std::f64::consts::TAU;

/// Whether a polygon (either orientation) is convex. The test belongs to the
/// plate's amplitude estimate (layer 1, below the geometry), which warns
/// with it; it is named here too so that every polygon predicate is found in
/// one place.
pub use crate::plate::estimate::is_convex;

/// The polygon's edges as point pairs, the closing one included.
pub fn edges(polygon: &[DVec2]) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    let n = polygon.len();
    (0..n).map(move |i| (polygon[i], polygon[(i + 1) % n]))
}

/// Lower and upper corners of the axis-aligned box round `points`
/// (+∞ and −∞ for none).
pub fn bounds<P: Borrow<DVec2>>(points: impl IntoIterator<Item = P>) -> (DVec2, DVec2) {
    points.into_iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p.borrow()), hi.max(*p.borrow())),
    )
}

/// The signed area (shoelace), positive when the points run
/// counter-clockwise; 0 for fewer than three points.
pub fn signed_area(polygon: &[DVec2]) -> f64 {
    let Some(&origin) = polygon.first() else {
        return 0.0;
    };
    edges(polygon)
        .map(|(a, b)| (a - origin).perp_dot(b - origin))
        .sum::<f64>()
        * 0.5
}

/// True when the polygon runs counter-clockwise (positive signed area).
pub fn is_counter_clockwise(polygon: &[DVec2]) -> bool {
    signed_area(polygon) > 0.0
}

/// The total length of the polygon's edges, the closing one included.
pub fn perimeter(polygon: &[DVec2]) -> f64 {
    edges(polygon).map(|(a, b)| a.distance(b)).sum()
}

/// The area centroid of a simple polygon (not the average of its points);
/// the average of its points where it encloses no area.
pub fn area_centroid(polygon: &[DVec2]) -> DVec2 {
    let Some(&origin) = polygon.first() else {
        return DVec2::ZERO;
    };
    let (mut moment, mut twice_area) = (DVec2::ZERO, 0.0);
    for (a, b) in edges(polygon) {
        let (a, b) = (a - origin, b - origin);
        let cross = a.perp_dot(b);
        moment += (a + b) * cross;
        twice_area += cross;
    }
    let centroid = origin + moment / (3.0 * twice_area);
    if twice_area != 0.0 && centroid.is_finite() {
        centroid
    } else {
        polygon.iter().copied().sum::<DVec2>() / polygon.len() as f64
    }
}

/// The turn of direction at point `i`, in (−π, π]: positive to the left.
pub fn turning_angle(polygon: &[DVec2], i: usize) -> f64 {
    let n = polygon.len();
    let (prev, here, next) = (polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]);
    let (u, v) = (here - prev, next - here);
    u.perp_dot(v).atan2(u.dot(v))
}

/// How many times the polygon winds counter-clockwise round `p` (negative
/// for clockwise turns, 0 when `p` is outside); 0 for a point that is not
/// finite.
pub fn winding_number(polygon: &[DVec2], p: DVec2) -> i32 {
    let total: f64 = edges(polygon)
        .map(|(a, b)| {
            let (a, b) = (a - p, b - p);
            a.perp_dot(b).atan2(a.dot(b))
        })
        .sum();
    // A saturating cast: NaN (a point that is not finite) gives 0.
    (total / TAU).round() as i32
}

/// The points without repeats: a point within `tolerance` of the one kept
/// before it is dropped (a click made twice), and so are last points within
/// `tolerance` of the first (a closing copy). A tolerance of 0 drops exact
/// copies only.
pub fn without_repeats(points: &[DVec2], tolerance: f64) -> Vec<DVec2> {
    let same = |p: DVec2, q: DVec2| p == q || p.distance(q) <= tolerance;
    let mut kept: Vec<DVec2> = Vec::with_capacity(points.len());
    for &p in points {
        if kept.last().is_none_or(|&q| !same(p, q)) {
            kept.push(p);
        }
    }
    while kept.len() > 1 && same(kept[0], kept[kept.len() - 1]) {
        kept.pop();
    }
    kept
}

/// A triangle made ready for barycentric coordinates: its first corner and
/// the inverse of its edge matrix, so that each point then costs two dot
/// products (what a point locator tests its candidates with).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BarycentricFrame {
    origin: DVec2,
    /// The rows of the inverse of [b − a, c − a].
    rows: [DVec2; 2],
}

impl BarycentricFrame {
    /// The frame of triangle `[a, b, c]`; None for a point that is not
    /// finite or a triangle of (almost) no area: twice its area at most
    /// 1e-14 of its longer edge from `a`, squared.
    pub fn new(triangle: [DVec2; 3]) -> Option<Self> {
        let [a, b, c] = triangle;
        let (e1, e2) = (b - a, c - a);
        let det = e1.perp_dot(e2);
        let scale = e1.length_squared().max(e2.length_squared());
        (det.is_finite() && a.is_finite() && det.abs() > 1e-14 * scale)
            .then(|| Self::unchecked(triangle))
    }

    /// The frame without the checks: coordinates of a degenerate triangle
    /// come out infinite or NaN.
    fn unchecked([a, b, c]: [DVec2; 3]) -> Self {
        let (e1, e2) = (b - a, c - a);
        let det = e1.perp_dot(e2);
        // [l1, l2] = inverse([e1 e2]) (p − a).
        Self {
            origin: a,
            rows: [
                DVec2::new(e2.y / det, -e2.x / det),
                DVec2::new(-e1.y / det, e1.x / det),
            ],
        }
    }

    /// The barycentric coordinates of `p`: the weights of a, b and c,
    /// summing to 1, all in [0, 1] exactly when `p` is in the triangle.
    pub fn at(&self, p: DVec2) -> DVec3 {
        let d = p - self.origin;
        let (l1, l2) = (self.rows[0].dot(d), self.rows[1].dot(d));
        DVec3::new(1.0 - l1 - l2, l1, l2)
    }
}

/// The barycentric coordinates of `p` in triangle `[a, b, c]` (see
/// [`BarycentricFrame::at`]); infinite or NaN for a triangle of no area
/// (check with [`BarycentricFrame::new`] where that can happen).
pub fn barycentric(triangle: [DVec2; 3], p: DVec2) -> DVec3 {
    BarycentricFrame::unchecked(triangle).at(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(coords: &[(f64, f64)]) -> Vec<DVec2> {
        coords.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
    }

    /// The unit L: three unit squares, the square [0, 2]² less its upper
    /// right quarter.
    fn l_shape() -> Vec<DVec2> {
        pts(&[(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)])
    }

    #[test]
    fn area_and_centroid_of_the_l() {
        let l = l_shape();
        assert_eq!(signed_area(&l), 3.0);
        // The squares' centres (1/2, 1/2), (3/2, 1/2) and (1/2, 3/2),
        // averaged: (5/6, 5/6).
        let c = area_centroid(&l);
        assert!((c - DVec2::splat(5.0 / 6.0)).length() < 1e-15, "{c}");
        assert_eq!(perimeter(&l), 8.0);
        assert_eq!(bounds(&l), (DVec2::ZERO, DVec2::splat(2.0)));
    }

    #[test]
    fn far_from_the_origin_the_shift_keeps_the_digits() {
        // A right triangle of legs 1 at (1e8, 1e8): every coordinate and
        // every shifted one is exact in f64.
        let o = DVec2::splat(1e8);
        let t = vec![o, o + DVec2::X, o + DVec2::Y];
        assert_eq!(signed_area(&t), 0.5);
        let c = area_centroid(&t);
        assert!(
            (c - (o + DVec2::splat(1.0 / 3.0))).abs().max_element() < 3e-8,
            "{c:?}"
        );
        // The textbook sum of raw coordinates: its products are ~1e16,
        // whose spacing in f64 is 2, and the triangle vanishes.
        let naive: f64 = edges(&t).map(|(a, b)| a.perp_dot(b)).sum::<f64>() / 2.0;
        assert_eq!(naive, 0.0);
    }

    #[test]
    fn no_area_gives_the_average_point() {
        let line = pts(&[(0., 0.), (1., 0.), (5., 0.)]);
        assert_eq!(signed_area(&line), 0.0);
        assert_eq!(area_centroid(&line), DVec2::new(2.0, 0.0));
        assert_eq!(area_centroid(&[]), DVec2::ZERO);
        assert_eq!(signed_area(&[]), 0.0);
    }

    #[test]
    fn winding_of_clockwise_and_counter_clockwise() {
        let square = pts(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
        let mut clockwise = square.clone();
        clockwise.reverse();
        assert_eq!(signed_area(&square), 1.0);
        assert_eq!(signed_area(&clockwise), -1.0);
        assert!(is_counter_clockwise(&square));
        assert!(!is_counter_clockwise(&clockwise));
        let inside = DVec2::splat(0.5);
        assert_eq!(winding_number(&square, inside), 1);
        assert_eq!(winding_number(&clockwise, inside), -1);
        assert_eq!(winding_number(&square, DVec2::new(2.0, 0.5)), 0);
        assert_eq!(winding_number(&square, DVec2::NAN), 0);
        // A left turn of 90° at every corner, right turns the other way.
        assert!((turning_angle(&square, 0) - TAU / 4.0).abs() < 1e-15);
        assert!((turning_angle(&clockwise, 2) + TAU / 4.0).abs() < 1e-15);
    }

    #[test]
    fn convexity_of_a_square_and_an_l() {
        let square = pts(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
        assert!(is_convex(&square));
        assert!(!is_convex(&l_shape()));
    }

    #[test]
    fn repeated_points_are_dropped() {
        let clicks = pts(&[
            (0., 0.),
            (0., 0.),
            (1., 0.),
            (1., 1e-12),
            (0., 1.),
            (0., 0.),
        ]);
        assert_eq!(
            without_repeats(&clicks, 0.0),
            pts(&[(0., 0.), (1., 0.), (1., 1e-12), (0., 1.)])
        );
        assert_eq!(
            without_repeats(&clicks, 1e-9),
            pts(&[(0., 0.), (1., 0.), (0., 1.)])
        );
        assert_eq!(without_repeats(&pts(&[(3., 4.); 3]), 0.0), pts(&[(3., 4.)]));
        assert!(without_repeats(&[], 0.0).is_empty());
    }

    #[test]
    fn barycentric_of_the_vertices_and_the_centroid() {
        // Edges of powers of two: the frame's inverse is exact.
        let t = pts(&[(0., 0.), (2., 0.), (0., 4.)]);
        let t = [t[0], t[1], t[2]];
        assert_eq!(barycentric(t, t[0]), DVec3::X);
        assert_eq!(barycentric(t, t[1]), DVec3::Y);
        assert_eq!(barycentric(t, t[2]), DVec3::Z);
        let centroid = (t[0] + t[1] + t[2]) / 3.0;
        let w = barycentric(t, centroid);
        assert!(
            (w - DVec3::splat(1.0 / 3.0)).abs().max_element() < 1e-15,
            "{w}"
        );
        let outside = barycentric(t, DVec2::new(2.0, 4.0));
        assert_eq!(outside, DVec3::new(-1.0, 1.0, 1.0));
        let frame = BarycentricFrame::new(t).unwrap();
        assert_eq!(frame.at(DVec2::new(1.0, 2.0)), DVec3::new(0.0, 0.5, 0.5));
        let flat = pts(&[(0., 0.), (1., 0.), (2., 0.)]);
        assert_eq!(BarycentricFrame::new([flat[0], flat[1], flat[2]]), None);
        let far = [DVec2::ZERO, DVec2::X, DVec2::new(f64::INFINITY, 1.0)];
        assert_eq!(BarycentricFrame::new(far), None);
    }
}
