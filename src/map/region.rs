//! A closed boundary in a 2D chart of the surface, and the region it encloses.
//!
//! The chart is whatever flattens the region: the surface's own (s, t)
//! parameters, or a projection onto a plane. Everything here is plain 2D
//! geometry in that chart; only the arc length may come from elsewhere (the
//! caller can measure each boundary segment on the surface in 3D).

use crate::geometry::polygon;
use glam::DVec2;
use std::f64::consts::TAU;

/// Why a set of boundary points cannot make a region.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RegionError {
    /// Fewer than three distinct points.
    #[error("a boundary needs at least 3 distinct points; this one has {0}")]
    TooFewPoints(usize),
    /// A coordinate is NaN or infinite.
    #[error("boundary point {0} has a coordinate that is not a finite number")]
    NotFinite(usize),
    /// A segment length supplied by the caller is unusable.
    #[error("boundary segment {0} has a length that is not a positive finite number")]
    BadSegmentLength(usize),
    /// All points lie on one line.
    #[error("the boundary encloses no area: its points lie on one line")]
    ZeroArea,
    /// Two edges cross or overlap.
    #[error(
        "the boundary crosses itself: the edge from point {} to point {} meets the edge from point {} to point {}",
        .0 + 1, (.0 + 1) % .2 + 1, .1 + 1, (.1 + 1) % .2 + 1
    )]
    SelfCrossing(usize, usize, usize),
    /// The centre lies outside the region (a U or C shape).
    #[error(
        "the region is not star-shaped: its centre ({:.3}, {:.3}) lies outside it, so rays from the centre \
         cannot reach the boundary once each; draw a region that bulges outwards around its middle",
        .0.x, .0.y
    )]
    CentreOutside(DVec2),
    /// Some ray from the centre meets the boundary more than once.
    #[error(
        "the region is not star-shaped with respect to its centre ({:.3}, {:.3}): the ray from the centre \
         through boundary point {} meets the boundary more than once; every ray from the centre must cross \
         it once",
        .centre.x, .centre.y, .point + 1
    )]
    NotStarShaped {
        /// The region's centre in the chart.
        centre: DVec2,
        /// A boundary point (0-based) where the boundary turns back around the centre.
        point: usize,
    },
}

/// A closed polygonal boundary in chart coordinates, with its arc length.
///
/// Construction drops repeated points (a double click) and a closing copy of
/// the first point, and refuses boundaries that are too short, degenerate or
/// self-crossing. The boundary closes from the last point to the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundary {
    points: Vec<DVec2>,
    /// Arc length from point 0 to point i; one more entry than points, the last is the total length.
    cumulative: Vec<f64>,
    signed_area: f64,
}

impl Boundary {
    /// A boundary whose arc length is measured in the chart.
    pub fn new(points: impl IntoIterator<Item = DVec2>) -> Result<Self, RegionError> {
        let points = clean_points(points.into_iter().collect())?;
        let lengths = (0..points.len())
            .map(|i| points[i].distance(points[(i + 1) % points.len()]))
            .collect();
        Self::build(points, lengths)
    }

    /// The same boundary with its segment lengths measured another way (on
    /// the surface in 3D): `lengths[i]` for the segment from point i to i + 1.
    pub fn remeasured(mut self, lengths: Vec<f64>) -> Result<Self, RegionError> {
        if lengths.len() != self.points.len() {
            return Err(RegionError::BadSegmentLength(
                lengths.len().min(self.points.len()),
            ));
        }
        if let Some(i) = lengths.iter().position(|l| !(l.is_finite() && *l > 0.0)) {
            return Err(RegionError::BadSegmentLength(i));
        }
        let mut s = 0.0;
        for (i, l) in lengths.iter().enumerate() {
            s += l;
            self.cumulative[i + 1] = s;
        }
        Ok(self)
    }

    fn build(points: Vec<DVec2>, lengths: Vec<f64>) -> Result<Self, RegionError> {
        let signed_area = polygon::signed_area(&points);
        let extent = polygon::bounds(&points);
        let scale = (extent.1 - extent.0).max_element();
        if all_on_one_line(&points, scale) {
            return Err(RegionError::ZeroArea);
        }
        // Crossing before area: a symmetric bowtie also has zero signed area.
        if let Some((a, b)) = first_crossing(&points) {
            return Err(RegionError::SelfCrossing(a, b, points.len()));
        }
        if signed_area.abs() <= 1e-12 * scale * scale {
            return Err(RegionError::ZeroArea);
        }
        let mut cumulative = Vec::with_capacity(points.len() + 1);
        let mut s = 0.0;
        cumulative.push(0.0);
        for l in lengths {
            s += l;
            cumulative.push(s);
        }
        Ok(Boundary {
            points,
            cumulative,
            signed_area,
        })
    }

    /// The boundary points in the order given.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Number of points (and of segments).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Always false: a boundary has at least three points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Total arc length L.
    pub fn length(&self) -> f64 {
        self.cumulative[self.points.len()]
    }

    /// Arc length from point 0 to point i.
    pub fn arc_length(&self, i: usize) -> f64 {
        self.cumulative[i]
    }

    /// Arc length of the segment from point i to point i + 1.
    pub fn segment_length(&self, i: usize) -> f64 {
        self.cumulative[i + 1] - self.cumulative[i]
    }

    /// Signed area: positive when the points run counter-clockwise.
    pub fn signed_area(&self) -> f64 {
        self.signed_area
    }

    /// True when the points run counter-clockwise in the chart.
    pub fn is_counter_clockwise(&self) -> bool {
        self.signed_area > 0.0
    }

    /// The disk angle of the boundary point at arc length s: θ = 2π s / L,
    /// running the same way round as the boundary (clockwise boundaries give
    /// clockwise angles), in [0, 2π).
    pub fn angle_at_arc_length(&self, s: f64) -> f64 {
        let theta = TAU * s / self.length();
        let oriented = if self.is_counter_clockwise() {
            theta
        } else {
            -theta
        };
        oriented.rem_euclid(TAU)
    }

    /// The disk angle of boundary point i.
    pub fn angle(&self, i: usize) -> f64 {
        self.angle_at_arc_length(self.cumulative[i])
    }

    /// The area centroid of the enclosed polygon (not the vertex average).
    pub fn area_centroid(&self) -> DVec2 {
        polygon::area_centroid(&self.points)
    }

    /// Lower and upper corners of the axis-aligned bounding box.
    pub fn bounding_box(&self) -> (DVec2, DVec2) {
        polygon::bounds(&self.points)
    }
}

/// A boundary together with its centre O, checked to be star-shaped with
/// respect to O: every ray from O meets the boundary exactly once.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    boundary: Boundary,
    centre: DVec2,
}

impl Region {
    /// The region with the area centroid of its boundary polygon as centre.
    pub fn new(boundary: Boundary) -> Result<Self, RegionError> {
        let centre = boundary.area_centroid();
        Self::with_centre(boundary, centre)
    }

    /// The region with a centre chosen by the caller (for example a centroid
    /// whose area is measured on a curved surface).
    pub fn with_centre(boundary: Boundary, centre: DVec2) -> Result<Self, RegionError> {
        check_star_shaped(&boundary, centre)?;
        Ok(Region { boundary, centre })
    }

    /// The boundary.
    pub fn boundary(&self) -> &Boundary {
        &self.boundary
    }

    /// The centre O in the chart.
    pub fn centre(&self) -> DVec2 {
        self.centre
    }
}

fn clean_points(raw: Vec<DVec2>) -> Result<Vec<DVec2>, RegionError> {
    if let Some(i) = raw.iter().position(|p| !p.is_finite()) {
        return Err(RegionError::NotFinite(i));
    }
    let (lo, hi) = polygon::bounds(&raw);
    // Points closer than this are one click made twice.
    let eps = 1e-9 * (hi - lo).max_element().max(f64::MIN_POSITIVE);
    let points = polygon::without_repeats(&raw, eps);
    if points.len() < 3 {
        return Err(RegionError::TooFewPoints(points.len()));
    }
    Ok(points)
}

fn all_on_one_line(points: &[DVec2], scale: f64) -> bool {
    let origin = points[0];
    let far = points
        .iter()
        .max_by(|a, b| {
            a.distance_squared(origin)
                .total_cmp(&b.distance_squared(origin))
        })
        .map_or(DVec2::X, |p| (*p - origin).normalize_or(DVec2::X));
    points
        .iter()
        .all(|p| far.perp_dot(*p - origin).abs() <= 1e-12 * scale)
}

/// The first pair of edges (by start index) that cross, touch or overlap,
/// other than neighbours sharing their common point.
fn first_crossing(points: &[DVec2]) -> Option<(usize, usize)> {
    let n = points.len();
    let edge = |i: usize| (points[i], points[(i + 1) % n]);
    let (lo, hi) = polygon::bounds(points);
    let eps = 1e-12 * (hi - lo).max_element();
    for i in 0..n {
        let (a, b) = edge(i);
        // Neighbours share a point; they only conflict by folding back.
        let (_, c) = edge((i + 1) % n);
        let scale = (b - a).length() * (c - b).length();
        if (b - a).perp_dot(c - b).abs() <= 1e-12 * scale && (b - a).dot(c - b) < 0.0 {
            return Some((i, (i + 1) % n));
        }
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue; // the closing edge neighbours edge 0
            }
            let (c, d) = edge(j);
            if segments_meet(a, b, c, d, eps) {
                return Some((i, j));
            }
        }
    }
    None
}

fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2, eps: f64) -> bool {
    if a.max(b).cmplt(c.min(d) - eps).any() || c.max(d).cmplt(a.min(b) - eps).any() {
        return false;
    }
    let side = |p: DVec2, q: DVec2, r: DVec2| {
        let v = (q - p).perp_dot(r - p);
        if v.abs() <= eps * (q - p).length() {
            0.0
        } else {
            v.signum()
        }
    };
    let (d1, d2) = (side(a, b, c), side(a, b, d));
    let (d3, d4) = (side(c, d, a), side(c, d, b));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    // Touching or collinear overlap: an endpoint lies on the other segment.
    let on = |p: DVec2, q: DVec2, r: DVec2, s: f64| {
        s == 0.0 && r.cmpge(p.min(q) - eps).all() && r.cmple(p.max(q) + eps).all()
    };
    on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4)
}

fn check_star_shaped(boundary: &Boundary, centre: DVec2) -> Result<(), RegionError> {
    let points = boundary.points();
    let n = points.len();
    if polygon::winding_number(points, centre) == 0 {
        return Err(RegionError::CentreOutside(centre));
    }
    let orientation = boundary.signed_area().signum();
    // Each edge must turn strictly around the centre in the boundary's own
    // direction; a grazing edge (sin of its angle ~ 0) counts as bad.
    let first_bad = (0..n).find(|&i| {
        let (a, b) = (points[i] - centre, points[(i + 1) % n] - centre);
        a.perp_dot(b) * orientation <= 1e-9 * a.length() * b.length()
    });
    match first_bad {
        Some(i) => Err(RegionError::NotStarShaped {
            centre,
            point: (i + 1) % n,
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(coords: &[(f64, f64)]) -> Vec<DVec2> {
        coords.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
    }

    #[test]
    fn drops_repeated_and_closing_points() {
        let b = Boundary::new(pts(&[(0., 0.), (0., 0.), (1., 0.), (0., 1.), (0., 0.)])).unwrap();
        assert_eq!(b.len(), 3);
    }

    #[test]
    fn two_points_are_too_few() {
        assert_eq!(
            Boundary::new(pts(&[(0., 0.), (1., 0.)])),
            Err(RegionError::TooFewPoints(2))
        );
        assert_eq!(
            Boundary::new(pts(&[(0., 0.), (1., 0.), (1., 0.)])),
            Err(RegionError::TooFewPoints(2))
        );
    }

    #[test]
    fn collinear_points_have_no_area() {
        assert_eq!(
            Boundary::new(pts(&[(0., 0.), (1., 1.), (2., 2.)])),
            Err(RegionError::ZeroArea)
        );
    }

    #[test]
    fn nan_is_refused() {
        assert_eq!(
            Boundary::new(pts(&[(0., 0.), (f64::NAN, 1.), (2., 0.)])),
            Err(RegionError::NotFinite(1))
        );
    }

    #[test]
    fn bowtie_crosses_itself() {
        let err = Boundary::new(pts(&[(0., 0.), (2., 2.), (2., 0.), (0., 2.)])).unwrap_err();
        assert_eq!(err, RegionError::SelfCrossing(0, 2, 4));
        assert!(err.to_string().contains("from point 1 to point 2"), "{err}");
    }

    #[test]
    fn arc_length_angles_of_a_square() {
        let b = Boundary::new(pts(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)])).unwrap();
        assert_eq!(b.length(), 4.0);
        for i in 0..4 {
            assert!((b.angle(i) - i as f64 * TAU / 4.0).abs() < 1e-12);
        }
    }

    #[test]
    fn clockwise_boundaries_get_clockwise_angles() {
        let b = Boundary::new(pts(&[(0., 0.), (0., 1.), (1., 1.), (1., 0.)])).unwrap();
        assert!(!b.is_counter_clockwise());
        assert!((b.angle(1) - 3.0 * TAU / 4.0).abs() < 1e-12);
    }

    #[test]
    fn area_centroid_of_unit_l() {
        let b = Boundary::new(pts(&[
            (0., 0.),
            (2., 0.),
            (2., 1.),
            (1., 1.),
            (1., 2.),
            (0., 2.),
        ]))
        .unwrap();
        assert!((b.signed_area() - 3.0).abs() < 1e-12);
        let c = b.area_centroid();
        assert!((c - DVec2::splat(5.0 / 6.0)).length() < 1e-12, "{c}");
        assert!(
            Region::new(b).is_ok(),
            "the L is star-shaped about its centroid"
        );
    }

    #[test]
    fn u_shape_is_not_star_shaped() {
        let u = pts(&[
            (0., 0.),
            (3., 0.),
            (3., 3.),
            (2., 3.),
            (2., 1.),
            (1., 1.),
            (1., 3.),
            (0., 3.),
        ]);
        let err = Region::new(Boundary::new(u).unwrap()).unwrap_err();
        assert!(matches!(err, RegionError::CentreOutside(_)), "{err}");
        assert!(err.to_string().contains("not star-shaped"));
    }

    #[test]
    fn comb_with_centre_inside_is_not_star_shaped() {
        // A wide base with a deep notch: the centroid stays inside but the
        // ray towards the notch crosses the boundary three times.
        let comb = pts(&[
            (0., 0.),
            (6., 0.),
            (6., 4.),
            (3.5, 4.),
            (3.5, 1.5),
            (2.5, 3.),
            (0., 4.),
        ]);
        let region = Region::new(Boundary::new(comb).unwrap());
        assert!(
            matches!(region, Err(RegionError::NotStarShaped { .. })),
            "{region:?}"
        );
    }
}
