//! What the teaching views draw, computed once per boundary: the region in
//! its chart beside the unit disk with corresponding marks, rays and
//! ρ-contours, and the deflection profile along a line through O. The
//! sliders only scale the profile by m; nothing here depends on them.

use crate::geometry::surfaces::Parametrization;
use crate::map::radial::RadialMap;
use crate::plate;
use glam::DVec2;
use std::f64::consts::TAU;

/// A boundary point marked on both sides of the map, like the paper's A ↔ A'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mark {
    /// "A", "B", "C".
    pub label: char,
    /// Where it is in the chart.
    pub chart: DVec2,
    /// Where it goes on the unit circle.
    pub disk: DVec2,
}

/// The region in its chart and its image in the unit disk.
#[derive(Debug, Clone, PartialEq)]
pub struct MappingView {
    /// The boundary polygon in the chart (closing back to the first point).
    pub boundary: Vec<DVec2>,
    /// The centre O in the chart (it maps to the disk's centre).
    pub centre: DVec2,
    /// The first boundary point and two more, a third and two thirds of the way round.
    pub marks: Vec<Mark>,
    /// Rays O → P in the chart, as their end points P, and the disk points P' they map to.
    pub rays: Vec<(DVec2, DVec2)>,
    /// The ρ-contours in the chart, for [`CONTOURS`] in order.
    pub contours: Vec<Vec<DVec2>>,
    /// w at ρ = 0, 1/16, …, 1 along a radius of the disk, for shading it
    /// by the plate solution.
    pub disk_profile: Vec<f64>,
}

/// Samples of w(ρ) from the centre to the rim in [`MappingView::disk_profile`].
const DISK_PROFILE_SAMPLES: usize = 17;

/// The ρ values whose contours are drawn (circles of these radii in the disk).
pub const CONTOURS: [f64; 3] = [0.25, 0.5, 0.75];
/// Rays drawn, evenly spaced in disk angle.
const RAYS: usize = 8;
/// Points per contour.
const CONTOUR_POINTS: usize = 96;

/// The mapping view of a region.
pub fn mapping_view(map: &RadialMap) -> MappingView {
    let boundary = map.region().boundary();
    let points = boundary.points();
    let n = points.len();
    let marks = ['A', 'B', 'C']
        .into_iter()
        .zip([0, n / 3, 2 * n / 3])
        .map(|(label, i)| Mark {
            label,
            chart: points[i],
            disk: DVec2::from_angle(boundary.angle(i)),
        })
        .collect();
    let rays = (0..RAYS)
        .map(|k| {
            let theta = TAU * k as f64 / RAYS as f64;
            (map.boundary_point_at_angle(theta), DVec2::from_angle(theta))
        })
        .collect();
    let contours = CONTOURS
        .iter()
        .map(|&rho| {
            (0..=CONTOUR_POINTS)
                .map(|j| {
                    map.point_on_ray(
                        map.boundary_point_at_angle(TAU * j as f64 / CONTOUR_POINTS as f64),
                        rho,
                    )
                })
                .collect()
        })
        .collect();
    let mut closed: Vec<DVec2> = points.to_vec();
    closed.push(points[0]);
    MappingView {
        boundary: closed,
        centre: map.centre(),
        marks,
        rays,
        contours,
        disk_profile: (0..DISK_PROFILE_SAMPLES)
            .map(|k| plate::weight(k as f64 / (DISK_PROFILE_SAMPLES - 1) as f64))
            .collect(),
    }
}

/// The deflection profile: w along the chart line through O parallel to
/// the s axis, against arc length on the surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Arc length along the line, 0 at its start (a little outside the region).
    pub distance: Vec<f64>,
    /// w = (ρ² − 1)² there (0 outside); the displacement is w m.
    pub weight: Vec<f64>,
    /// The arc length at which the line crosses O.
    pub centre: f64,
}

/// Samples along the profile line.
const PROFILE_SAMPLES: usize = 161;

/// The profile of a region on `surface`, reaching 15 % beyond the boundary
/// on both sides, so that the clamped edges show.
pub fn profile(map: &RadialMap, surface: &dyn Parametrization) -> Profile {
    let o = map.centre();
    // Where the line leaves the region on either side: ρ is 1 there.
    let reach = |dir: DVec2| {
        let (mut lo, mut hi) = (0.0, 1.0);
        while map.rho(o + dir * hi) < 1.0 && hi < 1e6 {
            hi *= 2.0;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if map.rho(o + dir * mid) < 1.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    };
    let (left, right) = (-1.15 * reach(-DVec2::X), 1.15 * reach(DVec2::X));
    let mut distance = Vec::with_capacity(PROFILE_SAMPLES);
    let mut weight = Vec::with_capacity(PROFILE_SAMPLES);
    let mut travelled = 0.0;
    let mut centre = 0.0;
    let mut last = None;
    for k in 0..PROFILE_SAMPLES {
        let u = left + (right - left) * k as f64 / (PROFILE_SAMPLES - 1) as f64;
        let x = o + DVec2::X * u;
        let p = surface.point(x);
        if let Some(q) = last {
            travelled += p.distance(q);
        }
        if u <= 0.0 {
            centre = travelled;
        }
        last = Some(p);
        distance.push(travelled);
        weight.push(plate::weight(map.rho(x)));
    }
    Profile {
        distance,
        weight,
        centre,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use crate::map::region::{Boundary, Region};

    fn square() -> RadialMap {
        let c = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        RadialMap::new(
            &Region::new(Boundary::new(c.iter().map(|&(x, y)| DVec2::new(x, y))).unwrap()).unwrap(),
        )
    }

    #[test]
    fn marks_and_contours_correspond() {
        let view = mapping_view(&square());
        assert_eq!(view.marks[0].chart, DVec2::new(-1.0, -1.0));
        assert!(
            (view.marks[0].disk - DVec2::X).length() < 1e-12,
            "A goes to angle 0"
        );
        assert_eq!(view.boundary.len(), 5);
        // The ρ = ½ contour of a square is the half-size square.
        for p in &view.contours[1] {
            assert!((p.abs().max_element() - 0.5).abs() < 1e-9, "{p}");
        }
        for (p, disk) in &view.rays {
            assert!(
                (p.abs().max_element() - 1.0).abs() < 1e-9 && (disk.length() - 1.0).abs() < 1e-12
            );
        }
    }

    #[test]
    fn profile_is_one_at_the_centre_and_zero_past_the_edges() {
        let p = profile(&square(), &BuiltinSurface::Plane);
        assert_eq!(p.weight.first(), Some(&0.0));
        assert_eq!(p.weight.last(), Some(&0.0));
        let peak = p.weight.iter().cloned().fold(0.0, f64::max);
        assert!((peak - 1.0).abs() < 1e-9);
        // The line through the square is 2 long; 15 % more on each side.
        assert!((p.distance.last().unwrap() - 2.3).abs() < 1e-9);
        assert!((p.centre - 1.15).abs() < 0.02);
    }
}
