//! The size-aware amplitude of a region without a solve: `m R⁴`, with
//! `m = q / (64 D)` the unit disk's centre deflection and R the region's
//! equivalent radius,
//!
//! ```text
//! R⁻⁴ = (1 / 2π) ∮ |OP(θ)|⁻⁴ dθ,
//! ```
//!
//! O the region's centre and P(θ) the boundary point on the ray from O at
//! angle θ. A disk of radius a gives R = a, so `m a⁴` is exact; so is every
//! centred ellipse, whose exact centre deflection `q / (D (24/a⁴ + 16/(a²b²)
//! + 24/b⁴))` is `m R⁴` with `R⁻⁴ = (3/a⁴ + 2/(a²b²) + 3/b⁴) / 8`. Other
//! shapes are approximations: the equilateral triangle +16 %, the right
//! isosceles triangle −6 %, and worse for elongated or non-convex regions
//! (see [`is_convex`], for a warning).
//!
//! On a polygon the integral is closed-form, edge by edge: with d the
//! distance from O to the edge's line and φ the angle from the foot of the
//! perpendicular, `|OP| = d / cos φ`, so the edge adds `d⁻⁴ ∫ cos⁴φ dφ`
//! with `∫ cos⁴ = 3φ/8 + sin 2φ / 4 + sin 4φ / 32`, signed by the way the
//! edge turns round O.
//!
//! Plain Rust and glam; not wgpu, web or scene.

use glam::DVec2;
use std::f64::consts::TAU;

/// `R⁻⁴ = (1/2π) ∮ |OP|⁻⁴ dθ` for a simple polygon (either orientation)
/// round `centre`.
///
/// The signed edge sum is exact for a polygon star-shaped from `centre`. For
/// one that is not, a ray from O crosses the boundary at r₁ < r₂ < r₃ …
/// and the sum gives `r₁⁻⁴ − r₂⁻⁴ + r₃⁻⁴ − …` along it: in all,
/// `R⁻⁴ = (2/π) ∫ |x − O|⁻⁶ dA` over the plane outside the region, still
/// positive and finite, and never larger than the first crossings' value.
///
/// None when `centre` is not inside the polygon (nor on its boundary), or
/// the polygon has fewer than three points or a non-finite one.
pub fn inverse_fourth_mean(polygon: &[DVec2], centre: DVec2) -> Option<f64> {
    if polygon.len() < 3 || !centre.is_finite() || polygon.iter().any(|p| !p.is_finite()) {
        return None;
    }
    let n = polygon.len();
    let (mut integral, mut sweep) = (0.0, 0.0);
    for i in 0..n {
        let (a, b) = (polygon[i] - centre, polygon[(i + 1) % n] - centre);
        let Some((i_edge, s_edge)) = edge_terms(a, b) else {
            continue;
        };
        integral += i_edge;
        sweep += s_edge;
    }
    // A simple polygon turns once round a point inside it, not at all round
    // one outside.
    if sweep.is_nan() || sweep.abs() <= TAU / 2.0 {
        return None;
    }
    let value = integral / (TAU * sweep.signum());
    (value.is_finite() && value > 0.0).then_some(value)
}

/// The signed `∫ |OP|⁻⁴ dθ` over edge ab (relative to O) and its signed
/// sweep `∫ dθ`; None for an edge whose line passes through O (it sweeps
/// no angle unless O is on it).
fn edge_terms(a: DVec2, b: DVec2) -> Option<(f64, f64)> {
    let edge = b - a;
    let length = edge.length();
    let cross = a.perp_dot(b);
    if length == 0.0 || cross == 0.0 {
        return None;
    }
    let u = edge / length;
    let d = cross.abs() / length;
    // Position along the line from the foot of the perpendicular, in units of d.
    let (phi_a, phi_b) = ((a.dot(u) / d).atan(), (b.dot(u) / d).atan());
    let primitive = |phi: f64| 3.0 * phi / 8.0 + (2.0 * phi).sin() / 4.0 + (4.0 * phi).sin() / 32.0;
    let sign = cross.signum();
    let d4 = d * d * d * d;
    Some((
        sign * (primitive(phi_b) - primitive(phi_a)) / d4,
        sign * (phi_b - phi_a),
    ))
}

/// The equivalent radius R of a polygon round `centre`: `R⁻⁴` is
/// [`inverse_fourth_mean`].
pub fn equivalent_radius(polygon: &[DVec2], centre: DVec2) -> Option<f64> {
    inverse_fourth_mean(polygon, centre).map(|v| v.powf(-0.25))
}

/// The estimated largest deflection `m R⁴` of a polygon round `centre`, for
/// the disk amplitude `m = q / (64 D)`.
pub fn estimated_max(polygon: &[DVec2], centre: DVec2, amplitude: f64) -> Option<f64> {
    inverse_fourth_mean(polygon, centre).map(|v| amplitude / v)
}

/// The equivalent radius from ray lengths measured on a curved surface:
/// `ray_length(θ)` is the distance from the centre to the boundary along the
/// surface at angle θ (in the chart or the tangent plane). The mean of
/// `|OP|⁻⁴` over `samples` equally spaced angles is the trapezoidal rule,
/// which for a smooth periodic integrand converges faster than any power.
///
/// None for fewer than 3 samples or a length that is not positive and finite.
pub fn equivalent_radius_from_rays(ray_length: impl Fn(f64) -> f64, samples: usize) -> Option<f64> {
    if samples < 3 {
        return None;
    }
    let mut sum = 0.0;
    for k in 0..samples {
        let r = ray_length(TAU * k as f64 / samples as f64);
        if !(r.is_finite() && r > 0.0) {
            return None;
        }
        sum += (r * r * r * r).recip();
    }
    Some((sum / samples as f64).powf(-0.25))
}

/// Whether a polygon (either orientation) is convex: every turn the same way
/// (collinear points allowed) and one turn in all, so that a self-crossing
/// star is not taken for convex. False for fewer than three distinct points.
pub fn is_convex(polygon: &[DVec2]) -> bool {
    let mut points: Vec<DVec2> = Vec::with_capacity(polygon.len());
    for &p in polygon {
        if points.last() != Some(&p) {
            points.push(p);
        }
    }
    while points.len() > 1 && points.last() == points.first() {
        points.pop();
    }
    let n = points.len();
    if n < 3 || points.iter().any(|p| !p.is_finite()) {
        return false;
    }
    let (mut sign, mut turning) = (0.0, 0.0);
    for i in 0..n {
        let u = points[(i + 1) % n] - points[i];
        let v = points[(i + 2) % n] - points[(i + 1) % n];
        let cross = u.perp_dot(v);
        if cross != 0.0 {
            if sign != 0.0 && cross.signum() != sign {
                return false;
            }
            sign = cross.signum();
        }
        turning += cross.atan2(u.dot(v));
    }
    sign != 0.0 && (turning.abs() - TAU).abs() < 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ellipse(a: f64, b: f64, n: usize) -> Vec<DVec2> {
        (0..n)
            .map(|k| {
                let t = TAU * k as f64 / n as f64;
                DVec2::new(a * t.cos(), b * t.sin())
            })
            .collect()
    }

    #[test]
    fn ellipse_matches_its_closed_form() {
        let (a, b): (f64, f64) = (2.0, 1.0);
        let expected = (3.0 / a.powi(4) + 2.0 / (a * a * b * b) + 3.0 / b.powi(4)) / 8.0;
        let polygon = ellipse(a, b, 512);
        let got = inverse_fourth_mean(&polygon, DVec2::ZERO).unwrap();
        // The inscribed 512-gon is smaller by about (π/512)² / 2 in radius.
        assert!((got / expected - 1.0).abs() < 2e-4, "{got} {expected}");
        let mut clockwise = polygon.clone();
        clockwise.reverse();
        let again = inverse_fourth_mean(&clockwise, DVec2::ZERO).unwrap();
        assert!((again - got).abs() < 1e-12 * got);
    }

    #[test]
    fn equilateral_triangle_has_its_closed_form() {
        // Inradius 1/2: three edges at d = 1/2, each over φ in [−60°, 60°].
        let triangle: Vec<DVec2> = (0..3)
            .map(|k| {
                let t = TAU * k as f64 / 3.0 + TAU / 4.0;
                DVec2::new(t.cos(), t.sin())
            })
            .collect();
        let g = |p: f64| 3.0 * p / 8.0 + (2.0 * p).sin() / 4.0 + (4.0 * p).sin() / 32.0;
        let third = std::f64::consts::PI / 3.0;
        let expected = 3.0 * (g(third) - g(-third)) * 16.0 / TAU;
        let got = inverse_fourth_mean(&triangle, DVec2::ZERO).unwrap();
        assert!((got - expected).abs() < 1e-12 * expected);
    }

    #[test]
    fn rays_agree_with_the_polygon_sum() {
        let (a, b): (f64, f64) = (2.0, 1.0);
        let r = |t: f64| {
            ((t.cos() / a).powi(2) + (t.sin() / b).powi(2))
                .sqrt()
                .recip()
        };
        let from_rays = equivalent_radius_from_rays(r, 64).unwrap();
        let expected =
            ((3.0 / a.powi(4) + 2.0 / (a * a * b * b) + 3.0 / b.powi(4)) / 8.0).powf(-0.25);
        assert!((from_rays - expected).abs() < 1e-12);
        assert_eq!(equivalent_radius_from_rays(|_| 0.0, 16), None);
    }

    #[test]
    fn outside_centre_and_bad_input_give_none() {
        let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        assert_eq!(inverse_fourth_mean(&square, DVec2::new(2.0, 0.5)), None);
        assert_eq!(inverse_fourth_mean(&square[..2], DVec2::splat(0.5)), None);
        assert!(equivalent_radius(&square, DVec2::splat(0.5)).unwrap() > 0.5);
    }

    #[test]
    fn convexity() {
        let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        assert!(is_convex(&square));
        let mut clockwise = square.to_vec();
        clockwise.reverse();
        assert!(is_convex(&clockwise));
        let l_shape = [
            DVec2::ZERO,
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(0.0, 2.0),
        ];
        assert!(!is_convex(&l_shape));
        let pentagram: Vec<DVec2> = (0..5)
            .map(|k| {
                let t = TAU * (2 * k) as f64 / 5.0;
                DVec2::new(t.cos(), t.sin())
            })
            .collect();
        assert!(!is_convex(&pentagram));
        assert!(!is_convex(&square[..2]));
    }
}
