//! The plate on curved surfaces: arc length, centre and ρ measured on the
//! surface; the boundary stays put and leaves with zero slope; O moves by
//! exactly m; the map is a bijection onto the disk. Regions on the sphere,
//! torus and bust cross the seams of their charts.

use glam::DVec2;
use plate_sculpt::geometry::periodic::nearest_copy;
use plate_sculpt::geometry::surfaces::{BuiltinSurface, Parametrization};
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::scene::Scene;

use crate::support;
use std::f64::consts::TAU;

fn ellipse(centre: (f64, f64), radii: (f64, f64), n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            DVec2::new(
                centre.0 + radii.0 * t.cos(),
                centre.1 + radii.1 * t.sin() + 0.15 * radii.1 * (2.0 * t).sin(),
            )
        })
        .collect()
}

/// A region on every curved surface; the last three cross a seam.
fn cases() -> Vec<(BuiltinSurface, Vec<DVec2>)> {
    vec![
        (
            BuiltinSurface::Dome,
            ellipse((0.45, 0.55), (0.25, 0.18), 24),
        ),
        (BuiltinSurface::Wave, ellipse((0.5, -0.4), (1.6, 1.0), 24)),
        (BuiltinSurface::Sphere, ellipse((0.1, 0.4), (0.6, 0.35), 24)),
        (
            BuiltinSurface::Torus,
            ellipse((TAU - 0.2, 0.15), (0.5, 0.9), 24),
        ),
        (BuiltinSurface::Bust, ellipse((0.05, 0.45), (0.5, 0.12), 24)),
    ]
}

fn closed(surface: BuiltinSurface, boundary: &[DVec2]) -> Scene {
    support::closed_scene(surface, 128, boundary)
}

/// Arc length of S along the chart segment a → b, finely.
fn arc(surface: &dyn Parametrization, a: DVec2, b: DVec2) -> f64 {
    let steps = 4000;
    (0..steps)
        .map(|k| {
            let (u, v) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            surface
                .point(a.lerp(b, u))
                .distance(surface.point(a.lerp(b, v)))
        })
        .sum()
}

/// The boundary point on the chart ray from O through x.
fn boundary_point(map: &RadialMap, x: DVec2) -> DVec2 {
    let o = map.centre();
    let (mut lo, mut hi) = (0.0, 1.0);
    while map.rho(o + (x - o) * hi) < 1.0 {
        hi *= 2.0;
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if map.rho(o + (x - o) * mid) < 1.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    o + (x - o) * (0.5 * (lo + hi))
}

#[test]
fn centre_moves_by_exactly_m() {
    for (surface, boundary) in cases() {
        let scene = closed(surface, &boundary);
        let o = scene.region().unwrap().map().unwrap().centre();
        let q = scene.query_chart(o);
        assert_eq!(q.rho, Some(0.0), "{surface:?}");
        assert_eq!(q.displacement, scene.readouts().amplitude, "{surface:?}");
    }
}

#[test]
fn rho_is_the_ratio_of_lengths_on_the_surface() {
    for (surface, boundary) in cases() {
        let scene = closed(surface, &boundary);
        let map = scene.region().unwrap().map().unwrap();
        let o = map.centre();
        for k in 0..24 {
            let dir = DVec2::from_angle(TAU * (k as f64 + 0.37) / 24.0);
            let p = boundary_point(map, o + dir);
            let whole = arc(scene.sculpted().unwrap(), o, p);
            for f in [0.2, 0.5, 0.8] {
                let x = o.lerp(p, f);
                let expected = arc(scene.sculpted().unwrap(), o, x) / whole;
                let rho = map.rho(x);
                assert!(
                    (rho - expected).abs() < 2e-3,
                    "{surface:?} ray {k} at {f}: ρ {rho} vs {expected}"
                );
            }
        }
    }
}

#[test]
fn boundary_stays_put_and_leaves_with_zero_slope() {
    for (surface, boundary) in cases() {
        let scene = closed(surface, &boundary);
        let map = scene.region().unwrap().map().unwrap();
        let s = scene.sculpted().unwrap();
        let o = map.centre();
        let m = scene.readouts().amplitude;
        // The clicked points and the middles of the edges have ρ = 1.
        for (i, &a) in boundary.iter().enumerate() {
            let b = nearest_copy(boundary[(i + 1) % boundary.len()], a, s.periods());
            for p in [a, a.lerp(b, 0.5)] {
                assert!(
                    (map.rho(p) - 1.0).abs() < 1e-9,
                    "{surface:?}: ρ = {} on the boundary",
                    map.rho(p)
                );
                assert!(scene.query_chart(p).displacement.length() < 1e-20);
            }
        }
        for k in 0..36 {
            let p = boundary_point(map, o + DVec2::from_angle(TAU * k as f64 / 36.0));
            let slope = |h: f64| {
                let (inner, outer) = (o.lerp(p, 1.0 - h), o.lerp(p, 1.0 + h));
                let rise = (scene.query_chart(inner).displacement
                    - scene.query_chart(outer).displacement)
                    .length();
                rise / s.point(inner).distance(s.point(outer))
            };
            let (coarse, fine) = (slope(1e-2), slope(1e-3));
            assert!(
                fine < 1e-2 * m.length() && fine < coarse / 5.0,
                "{surface:?} ray {k}: slope {coarse} then {fine}"
            );
        }
        // Vertices outside do not move at all.
        let moved = scene.deformed_positions();
        let samples = scene.region().unwrap().weights().samples();
        for ((p, q), w) in scene.mesh().positions().iter().zip(&moved).zip(samples) {
            if !w.is_inside() {
                assert_eq!(p, q);
            }
        }
    }
}

/// Crossing-number test on the nearest copies: independent of the disk map.
fn inside(polygon: &[DVec2], x: DVec2) -> bool {
    let mut crossings = false;
    for i in 0..polygon.len() {
        let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
        if (a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            crossings = !crossings;
        }
    }
    crossings
}

#[test]
fn the_map_is_a_bijection_onto_the_disk() {
    for (surface, boundary) in cases() {
        let scene = closed(surface, &boundary);
        let map = scene.region().unwrap().map().unwrap();
        let polygon: Vec<DVec2> = map.region().boundary().points().to_vec();
        let chart = scene.mesh().chart().unwrap();
        let mut inside_count = 0;
        for c in chart {
            let x = map.nearest_copy(DVec2::new(c.x as f64, c.y as f64));
            let rho = map.rho(x);
            if inside(&polygon, x) {
                assert!(
                    rho < 1.0 + 1e-6,
                    "{surface:?}: a vertex inside maps outside the disk (ρ = {rho})"
                );
                inside_count += 1;
            } else {
                assert!(
                    rho > 1.0 - 1e-6,
                    "{surface:?}: a vertex outside maps inside (ρ = {rho})"
                );
            }
        }
        assert!(
            inside_count > 50,
            "{surface:?}: {inside_count} vertices inside"
        );
        let o = map.centre();
        for k in 0..72 {
            let p = boundary_point(map, o + DVec2::from_angle(TAU * k as f64 / 72.0));
            let mut last = -1.0;
            for j in 1..=50 {
                let rho = map.rho(o.lerp(p, j as f64 / 50.0));
                assert!(rho > last, "{surface:?}: ρ must increase along ray {k}");
                last = rho;
            }
            assert!((last - 1.0).abs() < 1e-9);
        }
    }
}

#[test]
fn regions_across_a_seam_move_vertices_on_both_sides() {
    let (surface, boundary) = (
        BuiltinSurface::Torus,
        ellipse((TAU - 0.2, 0.15), (0.5, 0.9), 24),
    );
    let scene = closed(surface, &boundary);
    let chart = scene.mesh().chart().unwrap();
    let samples = scene.region().unwrap().weights().samples();
    let (mut low, mut high) = (0, 0);
    for (c, w) in chart.iter().zip(samples) {
        if w.is_inside() {
            if c.x < 1.0 {
                low += 1
            } else if c.x as f64 > TAU - 1.0 {
                high += 1
            }
        }
    }
    assert!(
        low > 20 && high > 20,
        "{low} vertices past s = 0, {high} before it"
    );
    // The seam vertices move together: one surface point, one displacement.
    // The region crosses the seam, so some seam pairs lie inside it.
    let before = scene.mesh().positions();
    let moved = scene.deformed_positions();
    let seams = scene.mesh().seams();
    let mut moved_pairs = 0;
    for &[other, rep] in seams {
        let (other, rep) = (other as usize, rep as usize);
        assert_eq!(moved[other], moved[rep], "seam pair {other}, {rep}");
        moved_pairs += usize::from(moved[rep] != before[rep]);
    }
    assert!(
        moved_pairs >= 20,
        "{moved_pairs} of the torus's {} seam pairs moved: the region should cross the seam",
        seams.len()
    );
}
