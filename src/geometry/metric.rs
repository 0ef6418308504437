//! Lengths and areas measured on a parametric surface through its chart:
//! the boundary's arc length, the area centroid O, and the area element.
//!
//! Integrals over a region use the signed fan of its boundary polygon: the
//! triangles from one point to every edge, counted with the sign of their
//! orientation, cover a simple polygon's inside exactly once and its
//! outside zero times, so ∫ f over the polygon is the signed sum of ∫ f over
//! the fan triangles for any f, without triangulating the polygon.

use crate::geometry::surfaces::Parametrization;
use glam::{DVec2, DVec3};

/// Chords per boundary segment when measuring its length on the surface.
const CHORDS_PER_SEGMENT: usize = 32;
/// Each fan triangle is cut into SPLIT² pieces for the area integrals.
const SPLIT: usize = 8;

/// Length on the surface of the curve S((1 − u) a + u b), u ∈ [0, 1].
pub fn segment_length(surface: &dyn Parametrization, a: DVec2, b: DVec2) -> f64 {
    let mut length = 0.0;
    let mut last = surface.point(a);
    for k in 1..=CHORDS_PER_SEGMENT {
        let next = surface.point(a.lerp(b, k as f64 / CHORDS_PER_SEGMENT as f64));
        length += last.distance(next);
        last = next;
    }
    length
}

/// |S_s × S_t| at a chart point: how much surface area a unit of chart area holds.
pub fn area_element(surface: &dyn Parametrization, st: DVec2, step: f64) -> f64 {
    let ds = surface.point(st + DVec2::new(step, 0.0)) - surface.point(st - DVec2::new(step, 0.0));
    let dt = surface.point(st + DVec2::new(0.0, step)) - surface.point(st - DVec2::new(0.0, step));
    ds.cross(dt).length() / (4.0 * step * step)
}

/// The unit normal S_s × S_t at a chart point (the side a tessellation's
/// triangles face), by central differences.
pub fn normal(surface: &dyn Parametrization, st: DVec2) -> DVec3 {
    let h = 1e-5;
    let ds = surface.point(st + DVec2::new(h, 0.0)) - surface.point(st - DVec2::new(h, 0.0));
    let dt = surface.point(st + DVec2::new(0.0, h)) - surface.point(st - DVec2::new(0.0, h));
    ds.cross(dt).normalize_or(DVec3::Z)
}

/// The centroid, in chart coordinates, of the region inside a simple
/// closed polygon, with area measured on the surface, and that area.
pub fn area_centroid(surface: &dyn Parametrization, polygon: &[DVec2]) -> (DVec2, f64) {
    let apex = polygon[0];
    let extent = polygon
        .iter()
        .fold(0.0f64, |m, p| m.max((*p - apex).abs().max_element()));
    let step = (extent * 1e-5).max(1e-9);
    let (mut area, mut moment) = (0.0, DVec2::ZERO);
    let n = polygon.len();
    for i in 0..n {
        let (b, c) = (polygon[i], polygon[(i + 1) % n]);
        let signed = 0.5 * (b - apex).perp_dot(c - apex);
        if signed == 0.0 {
            continue;
        }
        // Midpoint rule on the SPLIT² similar sub-triangles (upright and inverted).
        let piece = signed / (SPLIT * SPLIT) as f64;
        let (eb, ec) = ((b - apex) / SPLIT as f64, (c - apex) / SPLIT as f64);
        for u in 0..SPLIT {
            for v in 0..SPLIT - u {
                let corner = apex + eb * u as f64 + ec * v as f64;
                let mut add = |centre: DVec2| {
                    let weight = area_element(surface, centre, step) * piece;
                    area += weight;
                    moment += centre * weight;
                };
                add(corner + (eb + ec) / 3.0);
                if u + v + 1 < SPLIT {
                    add(corner + (eb + ec) * (2.0 / 3.0));
                }
            }
        }
    }
    (moment / area, area.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;

    /// A plane scaled by 3 in x only: lengths and areas differ from the chart's.
    struct Stretched;
    impl Parametrization for Stretched {
        fn point(&self, st: DVec2) -> DVec3 {
            DVec3::new(3.0 * st.x, st.y, 0.0)
        }
    }

    #[test]
    fn lengths_are_measured_on_the_surface() {
        assert!(
            (segment_length(&Stretched, DVec2::ZERO, DVec2::new(1.0, 0.0)) - 3.0).abs() < 1e-12
        );
        // A quarter of the sphere's equator, radius 2.5.
        let quarter = segment_length(
            &BuiltinSurface::Sphere,
            DVec2::ZERO,
            DVec2::new(std::f64::consts::FRAC_PI_2, 0.0),
        );
        assert!(
            (quarter - 2.5 * std::f64::consts::FRAC_PI_2).abs() < 1e-3,
            "{quarter}"
        );
    }

    #[test]
    fn centroid_of_an_l_shape_is_exact_on_a_plane() {
        let l = [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
            .map(|(x, y)| DVec2::new(x, y));
        let (c, area) = area_centroid(&BuiltinSurface::Plane, &l);
        assert!((area - 3.0).abs() < 1e-9);
        assert!((c - DVec2::splat(5.0 / 6.0)).length() < 1e-9, "{c}");
        let (c, area) = area_centroid(&Stretched, &l);
        assert!((area - 9.0).abs() < 1e-9);
        assert!(
            (c - DVec2::splat(5.0 / 6.0)).length() < 1e-9,
            "a uniform stretch keeps the centroid: {c}"
        );
    }

    #[test]
    fn centroid_weights_area_on_the_sphere() {
        // A band from the equator to latitude 60°: more area near the
        // equator, so the centroid's latitude is below the chart midpoint.
        let top = std::f64::consts::FRAC_PI_3;
        let rect = [(0.0, 0.0), (1.0, 0.0), (1.0, top), (0.0, top)].map(|(x, y)| DVec2::new(x, y));
        let (c, area) = area_centroid(&BuiltinSurface::Sphere, &rect);
        // Exactly: area = R² Δs sin 60°, centroid latitude = ∫ t cos t / ∫ cos t.
        let r = 2.5f64;
        assert!((area - r * r * top.sin()).abs() < 1e-3 * area, "{area}");
        let expected = (top * top.sin() + top.cos() - 1.0) / top.sin();
        assert!((c.y - expected).abs() < 1e-3, "{} vs {expected}", c.y);
        assert!((c.x - 0.5).abs() < 1e-3, "{}", c.x);
    }
}
