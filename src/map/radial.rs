//! The paper's map from a star-shaped region to the unit disk.
//!
//! A boundary point at arc length s goes to the circle point at angle
//! 2π s / L; the centre O goes to the disk centre; a point X on the ray from O
//! to the boundary point P goes to the same length fraction ρ = |OX| / |OP|
//! along the disk radius towards P'. For a polygon ρ is its gauge function:
//! inside the sector between the rays to two neighbouring boundary points it
//! is linear, `ρ(X) = g · (X − O)` with one vector g per boundary edge.
//!
//! Finding the sector is a binary search over the rays sorted by angle, so
//! one point costs O(log B) for B boundary points. The angle used for the
//! search is a pseudo-angle (monotone in the true angle, no trigonometry).
//!
//! On a curved surface the paper measures |OX| and |OP| along the surface
//! curve from O to P, not in the chart. [`RadialMap::measured_on`] does that
//! with a table: along rays at evenly spaced pseudo-angles, the arc length
//! from O as a fraction of the whole ray, at evenly spaced chart fractions;
//! a point's ρ is the table interpolated at its pseudo-angle and chart
//! fraction. That keeps ρ = 0 at O, ρ = 1 on the boundary and ρ increasing
//! along every ray, at O(1) extra cost per point.

use crate::geometry::periodic::{Periods, wrap_offset};
use crate::geometry::surfaces::Parametrization;
use crate::map::region::Region;
use glam::DVec2;
use std::f64::consts::TAU;

/// Rays in the surface-length table.
const TABLE_RAYS: usize = 256;
/// Steps along each ray in the table.
const TABLE_STEPS: usize = 32;

/// Where a chart point lands on the disk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskPoint {
    /// Radial coordinate: 0 at the centre, 1 on the boundary, above 1 outside.
    pub rho: f64,
    /// Disk angle θ in [0, 2π) of the boundary point on this point's ray.
    pub theta: f64,
}

impl DiskPoint {
    /// Cartesian disk coordinates (u, v) = ρ (cos θ, sin θ).
    pub fn uv(&self) -> DVec2 {
        DVec2::from_angle(self.theta) * self.rho
    }
}

/// The radial disk map of one region, ready for many queries.
#[derive(Debug, Clone)]
pub struct RadialMap {
    centre: DVec2,
    /// Pseudo-angle of the ray to the first point of each sector, ascending.
    starts: Vec<f64>,
    /// Per sector: ρ(X) = gauge · (X − O).
    gauges: Vec<DVec2>,
    /// Per sector: the boundary edge it is bounded by (the edge from point
    /// i to i + 1 in the boundary's own order).
    edges: Vec<usize>,
    region: Region,
    /// Corners of the boundary's bounding box relative to O: outside it ρ > 1
    /// without a search.
    lower: DVec2,
    upper: DVec2,
    /// Periods of chart coordinates that wrap round (a sphere's longitude):
    /// a point is taken at its copy nearest O.
    periods: Periods,
    /// Surface-measured ρ as a fraction of each ray's length, if measured on a surface.
    lengths: Option<RayLengths>,
}

/// Normalised arc length along rays from O: `table[k * (TABLE_STEPS + 1) + j]`
/// is the length from O to the point at chart fraction j / TABLE_STEPS of ray k,
/// divided by the whole ray's length; ray k leaves O at pseudo-angle 4k / TABLE_RAYS.
#[derive(Debug, Clone)]
struct RayLengths {
    table: Vec<f64>,
}

impl RadialMap {
    /// Prepares the map of a region (sorting its rays by angle once).
    pub fn new(region: &Region) -> Self {
        let boundary = region.boundary();
        let centre = region.centre();
        let points = boundary.points();
        let n = points.len();
        // Sectors in counter-clockwise order around O; a clockwise boundary
        // is walked backwards so its rays still come out sorted.
        let ccw: Vec<(usize, usize)> = if boundary.is_counter_clockwise() {
            (0..n).map(|i| (i, (i + 1) % n)).collect()
        } else {
            (0..n).rev().map(|i| ((i + 1) % n, i)).collect()
        };
        let first = (0..n)
            .min_by(|&a, &b| {
                pseudo_angle(points[ccw[a].0] - centre)
                    .total_cmp(&pseudo_angle(points[ccw[b].0] - centre))
            })
            .unwrap_or(0);
        let mut starts = Vec::with_capacity(n);
        let mut gauges = Vec::with_capacity(n);
        let mut edges = Vec::with_capacity(n);
        for k in 0..n {
            let (from, to) = ccw[(first + k) % n];
            let a = points[from] - centre;
            let b = points[to] - centre;
            starts.push(pseudo_angle(a));
            // The edge's line is n·y = c with outward normal n; on the ray
            // through d it is hit at d c / (n·d), so ρ = (n·d) / c.
            let normal = DVec2::new(b.y - a.y, a.x - b.x);
            gauges.push(normal / a.perp_dot(b));
            edges.push(if boundary.is_counter_clockwise() {
                from
            } else {
                to
            });
        }
        let (lower, upper) = boundary.bounding_box();
        RadialMap {
            centre,
            starts,
            gauges,
            edges,
            region: region.clone(),
            lower: lower - centre,
            upper: upper - centre,
            periods: [None, None],
            lengths: None,
        }
    }

    /// The same map for a chart whose coordinates wrap round with these
    /// periods: every point is read at its copy nearest O (the region must
    /// span less than a period).
    pub fn with_periods(mut self, periods: Periods) -> Self {
        self.periods = periods;
        self
    }

    /// The same map with |OX| and |OP| measured along the surface curve from
    /// O to P on `surface`, instead of in the chart (see the module docs).
    pub fn measured_on(mut self, surface: &dyn Parametrization) -> Self {
        let mut table = Vec::with_capacity(TABLE_RAYS * (TABLE_STEPS + 1));
        for k in 0..TABLE_RAYS {
            let d = pseudo_direction(4.0 * k as f64 / TABLE_RAYS as f64);
            // The boundary point on this ray, where the chart fraction is 1.
            let reach = d / self.gauges[self.sector(d)].dot(d);
            let mut last = surface.point(self.centre);
            let mut run = vec![0.0];
            for j in 1..=TABLE_STEPS {
                let next = surface.point(self.centre + reach * (j as f64 / TABLE_STEPS as f64));
                run.push(run[j - 1] + last.distance(next));
                last = next;
            }
            let total = run[TABLE_STEPS];
            table.extend(
                run.iter()
                    .map(|l| if total > 0.0 { l / total } else { 0.0 }),
            );
            // Exactly 1 at the boundary, whatever the rounding.
            if let Some(end) = table.last_mut() {
                *end = 1.0;
            }
        }
        self.lengths = Some(RayLengths { table });
        self
    }

    /// The point relative to O, at its copy nearest O on a wrapping chart.
    #[inline]
    fn offset(&self, x: DVec2) -> DVec2 {
        wrap_offset(x - self.centre, self.periods)
    }

    /// The copy of chart point `x` nearest O (itself on a chart that does not wrap).
    pub fn nearest_copy(&self, x: DVec2) -> DVec2 {
        self.centre + self.offset(x)
    }

    /// ρ from the chart fraction τ along the ray at pseudo-angle `angle`.
    #[inline]
    fn measured(&self, angle: f64, tau: f64) -> f64 {
        let Some(lengths) = &self.lengths else {
            return tau;
        };
        if tau >= 1.0 {
            return tau;
        }
        // u and v are at least 0, where `as usize` is the floor (and no
        // call: `f64::floor` is a library call on x86-64 without SSE4.1).
        let u = angle * (TABLE_RAYS as f64 / 4.0);
        let k0 = (u as usize).min(TABLE_RAYS - 1);
        let k1 = (k0 + 1) % TABLE_RAYS;
        let fu = u - k0 as f64;
        let v = tau.max(0.0) * TABLE_STEPS as f64;
        let j0 = (v as usize).min(TABLE_STEPS - 1);
        let fv = v - j0 as f64;
        let row = |k: usize| {
            let r = &lengths.table[k * (TABLE_STEPS + 1)..];
            r[j0] + (r[j0 + 1] - r[j0]) * fv
        };
        row(k0) + (row(k1) - row(k0)) * fu
    }

    /// The region this map belongs to.
    pub fn region(&self) -> &Region {
        &self.region
    }

    /// The centre O in the chart.
    pub fn centre(&self) -> DVec2 {
        self.centre
    }

    /// True when the chart point may be inside (within the boundary's bounding box).
    #[inline]
    pub fn may_contain(&self, x: DVec2) -> bool {
        let d = self.offset(x);
        d.cmpge(self.lower).all() && d.cmple(self.upper).all()
    }

    #[inline]
    fn sector(&self, d: DVec2) -> usize {
        self.locate(d).0
    }

    /// The sector holding direction d, and d's pseudo-angle.
    #[inline]
    fn locate(&self, d: DVec2) -> (usize, f64) {
        let a = pseudo_angle(d);
        let k = match self.starts.partition_point(|&s| s <= a) {
            0 => self.starts.len() - 1, // before the first ray: the wrap-around sector
            k => k - 1,
        };
        (k, a)
    }

    /// ρ of a chart point inside the boundary's bounding box, None outside
    /// it (where ρ > 1): [`RadialMap::may_contain`] and [`RadialMap::rho`]
    /// in one, for the per-vertex loop.
    #[inline]
    pub fn rho_in_box(&self, x: DVec2) -> Option<f64> {
        let d = self.offset(x);
        if !(d.cmpge(self.lower).all() && d.cmple(self.upper).all()) {
            return None;
        }
        if d == DVec2::ZERO {
            return Some(0.0);
        }
        let (k, angle) = self.locate(d);
        Some(self.measured(angle, self.gauges[k].dot(d)))
    }

    /// ρ of a chart point: 0 at O, 1 on the boundary, above 1 outside.
    #[inline]
    pub fn rho(&self, x: DVec2) -> f64 {
        let d = self.offset(x);
        if d == DVec2::ZERO {
            return 0.0;
        }
        let (k, angle) = self.locate(d);
        self.measured(angle, self.gauges[k].dot(d))
    }

    /// The chart point on the straight chart segment from O to the boundary
    /// point `p` whose ρ is `rho` (0 ≤ rho ≤ 1): where a ρ-contour crosses
    /// that ray.
    pub fn point_on_ray(&self, p: DVec2, rho: f64) -> DVec2 {
        let d = self.offset(p);
        let (_, angle) = self.locate(d);
        // ρ is increasing in the chart fraction: bisect.
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if self.measured(angle, mid) < rho {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        self.centre + d * (0.5 * (lo + hi))
    }

    /// The full disk image (ρ, θ) of a chart point other than O itself
    /// (which maps to ρ = 0, θ = 0).
    pub fn map(&self, x: DVec2) -> DiskPoint {
        let d = self.offset(x);
        if d == DVec2::ZERO {
            return DiskPoint {
                rho: 0.0,
                theta: 0.0,
            };
        }
        let (k, angle) = self.locate(d);
        let tau = self.gauges[k].dot(d);
        let boundary = self.region.boundary();
        let i = self.edges[k];
        let points = boundary.points();
        let (a, b) = (points[i], points[(i + 1) % points.len()]);
        let hit = self.centre + d / tau;
        let t = ((hit - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
        let s = boundary.arc_length(i) + t * boundary.segment_length(i);
        DiskPoint {
            rho: self.measured(angle, tau),
            theta: boundary.angle_at_arc_length(s),
        }
    }

    /// The boundary point P' ↦ P: the chart point whose disk angle is θ (the
    /// inverse of the boundary's arc-length angle).
    pub fn boundary_point_at_angle(&self, theta: f64) -> DVec2 {
        let boundary = self.region.boundary();
        let turns = if boundary.is_counter_clockwise() {
            theta
        } else {
            -theta
        };
        let s = turns.rem_euclid(TAU) / TAU * boundary.length();
        let i = (0..boundary.len())
            .rev()
            .find(|&i| boundary.arc_length(i) <= s)
            .unwrap_or(0);
        let points = boundary.points();
        let t = (s - boundary.arc_length(i)) / boundary.segment_length(i);
        points[i].lerp(points[(i + 1) % points.len()], t)
    }
}

/// A direction whose pseudo-angle is `p` (the inverse of [`pseudo_angle`], up to length).
fn pseudo_direction(p: f64) -> DVec2 {
    let p = p.rem_euclid(4.0);
    if p < 1.0 {
        DVec2::new(1.0 - p, p)
    } else if p < 2.0 {
        DVec2::new(1.0 - p, 2.0 - p)
    } else if p < 3.0 {
        DVec2::new(p - 3.0, 2.0 - p)
    } else {
        DVec2::new(p - 3.0, p - 4.0)
    }
}

/// A cheap angle in [0, 4): monotone in atan2(d.y, d.x) taken in [0, 2π).
#[inline]
fn pseudo_angle(d: DVec2) -> f64 {
    let p = d.y / (d.x.abs() + d.y.abs());
    if d.x < 0.0 {
        2.0 - p
    } else if d.y < 0.0 {
        4.0 + p
    } else {
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::region::Boundary;

    fn region(coords: &[(f64, f64)]) -> Region {
        Region::new(Boundary::new(coords.iter().map(|&(x, y)| DVec2::new(x, y))).unwrap()).unwrap()
    }

    #[test]
    fn pseudo_angle_is_monotone() {
        let mut last = -1.0;
        for k in 0..720 {
            let a = k as f64 / 720.0 * TAU;
            let p = pseudo_angle(DVec2::from_angle(a));
            assert!(p > last && (0.0..4.0).contains(&p), "{k}: {p} after {last}");
            last = p;
        }
    }

    #[test]
    fn pseudo_direction_inverts_pseudo_angle() {
        for k in 0..400 {
            let p = k as f64 / 100.0;
            assert!((pseudo_angle(pseudo_direction(p)) - p).abs() < 1e-12, "{p}");
        }
    }

    #[test]
    fn periodic_charts_read_points_at_their_copy_nearest_the_centre() {
        let c = [(6.0, -0.5), (6.6, -0.5), (6.6, 0.5), (6.0, 0.5)];
        let map = RadialMap::new(&region(&c)).with_periods([Some(TAU), None]);
        // 6.3 + ... : the centre sits at s = 6.3, past the seam at 2π.
        let across = DVec2::new(6.5 - TAU, 0.0);
        assert!((map.rho(across) - map.rho(DVec2::new(6.5, 0.0))).abs() < 1e-12);
        assert!(map.rho(across) < 1.0);
        assert!(map.may_contain(across));
    }

    #[test]
    fn square_gauge_is_the_max_norm() {
        for ccw in [true, false] {
            let mut c = vec![(-1., -1.), (1., -1.), (1., 1.), (-1., 1.)];
            if !ccw {
                c.reverse();
            }
            let map = RadialMap::new(&region(&c));
            for &(x, y) in &[
                (0.5, 0.2),
                (-0.3, 0.9),
                (0.99, -0.99),
                (2.0, 0.1),
                (-0.1, -0.4),
            ] {
                let expected = f64::max(f64::abs(x), f64::abs(y));
                assert!(
                    (map.rho(DVec2::new(x, y)) - expected).abs() < 1e-12,
                    "({x}, {y}) ccw={ccw}"
                );
            }
        }
    }

    #[test]
    fn boundary_points_map_to_their_arc_length_angle() {
        let r = region(&[(0., 0.), (4., 0.), (0., 3.)]); // perimeter 12
        let map = RadialMap::new(&r);
        let on_edge = DVec2::new(2.0, 0.0); // s = 2
        let p = map.map(on_edge);
        assert!((p.rho - 1.0).abs() < 1e-12);
        assert!((p.theta - TAU * 2.0 / 12.0).abs() < 1e-12);
        let hyp = DVec2::new(2.0, 1.5); // s = 4 + 2.5
        assert!((map.map(hyp).theta - TAU * 6.5 / 12.0).abs() < 1e-12);
        assert!((map.boundary_point_at_angle(TAU * 6.5 / 12.0) - hyp).length() < 1e-12);
    }

    #[test]
    fn rho_is_linear_along_each_ray() {
        let r = region(&[(0., 0.), (3., 0.), (3., 2.), (2., 2.), (2., 3.), (0., 3.)]);
        let map = RadialMap::new(&r);
        let o = map.centre();
        for k in 0..64 {
            let dir = DVec2::from_angle(k as f64 / 64.0 * TAU);
            let unit = map.rho(o + dir);
            for t in [0.1, 0.37, 0.8] {
                assert!((map.rho(o + dir * t) - t * unit).abs() < 1e-12);
            }
        }
    }
}
