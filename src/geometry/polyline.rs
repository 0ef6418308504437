//! Closed polylines in space, as drawn strokes and traced loops are: points
//! evenly spaced by arc length along one, and the few of them that keep its
//! shape (Douglas and Peucker's simplification, on a loop).
//!
//! A loop is its points in order, closing from the last to the first (no
//! closing copy of the first point). Plain glam; not wgpu, web or scene.

use glam::Vec3;

/// Where `count` points evenly spaced by arc length lie along the polyline
/// through `points`: each as (segment start index, fraction along the
/// segment to the next point). With `closed` the segment from the last
/// point back to the first is walked too; without, the polyline is open
/// (a stroke, which closes on release anyway).
pub fn even_along(points: &[Vec3], count: usize, closed: bool) -> Vec<(usize, f32)> {
    let n = points.len();
    if n == 0 {
        return Vec::new();
    }
    let segments = if closed {
        n
    } else {
        n.saturating_sub(1).max(1)
    };
    let lengths: Vec<f32> = (0..segments)
        .map(|i| points[i].distance(points[(i + 1) % n]))
        .collect();
    let total: f32 = lengths.iter().sum();
    let count = count.max(3);
    let spacing = total / count as f32;
    let mut out = Vec::with_capacity(count);
    let (mut segment, mut walked) = (0usize, 0.0f32);
    for k in 0..count {
        let target = k as f32 * spacing;
        while segment + 1 < segments && walked + lengths[segment] < target {
            walked += lengths[segment];
            segment += 1;
        }
        let f = if lengths[segment] > 0.0 {
            ((target - walked) / lengths[segment]).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push((segment, f));
    }
    out
}

/// The point [`even_along`] names, on the polyline through `points`.
pub fn point_along(points: &[Vec3], (segment, f): (usize, f32)) -> Vec3 {
    points[segment].lerp(points[(segment + 1) % points.len()], f)
}

/// The indices of the points of the loop through `points` that keep its
/// shape to within `tolerance`: every dropped point lies at most that far
/// from the chord between the kept points on either side of it. The loop is
/// cut at its first point and at the point farthest from it, and each half
/// simplified by Douglas and Peucker's recursion; at least three points
/// are kept, in their order round the loop.
pub fn simplify_loop(points: &[Vec3], tolerance: f32) -> Vec<usize> {
    let n = points.len();
    if n <= 3 {
        return (0..n).collect();
    }
    let far = (1..n)
        .max_by(|&a, &b| {
            points[a]
                .distance_squared(points[0])
                .total_cmp(&points[b].distance_squared(points[0]))
        })
        .unwrap_or(n / 2);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    let ring = |i: usize| points[i % n];
    let mut spans = vec![(0usize, far), (far, n)];
    while let Some((a, b)) = spans.pop() {
        if b <= a + 1 {
            continue;
        }
        let (start, end) = (ring(a), ring(b));
        let (worst, distance) = ((a + 1)..b)
            .map(|i| (i, distance_to_segment(ring(i), start, end)))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap_or((a, 0.0));
        if distance > tolerance {
            keep[worst] = true;
            spans.push((a, worst));
            spans.push((worst, b));
        }
    }
    let mut kept: Vec<usize> = (0..n).filter(|&i| keep[i]).collect();
    // A loop needs three corners: put back the point farthest from the two
    // kept, which a straight stroke there and back would have lost.
    if kept.len() < 3 {
        let third = (0..n)
            .filter(|i| !keep[*i])
            .max_by(|&x, &y| {
                let d = |i: usize| distance_to_segment(points[i], points[0], points[far]);
                d(x).total_cmp(&d(y))
            })
            .unwrap_or(1);
        kept.push(third);
        kept.sort_unstable();
    }
    kept
}

/// The polyline's length, with the closing segment when `closed`.
pub fn length(points: &[Vec3], closed: bool) -> f32 {
    let n = points.len();
    let segments = if closed { n } else { n.saturating_sub(1) };
    (0..segments)
        .map(|i| points[i].distance(points[(i + 1) % n]))
        .sum()
}

fn distance_to_segment(p: Vec3, a: Vec3, b: Vec3) -> f32 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + t * ab)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: [Vec3; 4] = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];

    #[test]
    fn even_spacing_along_an_open_and_a_closed_square() {
        // Open, length 3: 6 points 0.5 apart.
        let at = even_along(&SQUARE, 6, false);
        let p: Vec<Vec3> = at.iter().map(|&a| point_along(&SQUARE, a)).collect();
        for w in p.windows(2) {
            assert!((w[0].distance(w[1]) - 0.5).abs() < 1e-6, "{p:?}");
        }
        // Closed, length 4: 8 points 0.5 apart, the last half a side from the first.
        let at = even_along(&SQUARE, 8, true);
        let p: Vec<Vec3> = at.iter().map(|&a| point_along(&SQUARE, a)).collect();
        for i in 0..8 {
            let d = p[i].distance(p[(i + 1) % 8]);
            assert!((d - 0.5).abs() < 1e-6, "{i}: {d} in {p:?}");
        }
    }

    #[test]
    fn a_square_drawn_densely_simplifies_to_its_corners() {
        let dense: Vec<Vec3> = even_along(&SQUARE, 80, true)
            .into_iter()
            .map(|a| point_along(&SQUARE, a))
            .collect();
        let kept = simplify_loop(&dense, 0.01);
        let corners: Vec<Vec3> = kept.iter().map(|&i| dense[i]).collect();
        assert_eq!(corners.len(), 4, "{corners:?}");
        for c in SQUARE {
            assert!(
                corners.iter().any(|k| k.distance(c) < 1e-5),
                "{c} not in {corners:?}"
            );
        }
    }

    #[test]
    fn a_circle_keeps_its_shape_to_the_tolerance() {
        let n = 200;
        let circle: Vec<Vec3> = (0..n)
            .map(|k| {
                let t = std::f32::consts::TAU * k as f32 / n as f32;
                Vec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        let tolerance = 0.01;
        let kept = simplify_loop(&circle, tolerance);
        // The sagitta of a chord of angle θ is 1 − cos(θ/2): at most the
        // tolerance, so at least 2π / (2 acos(0.99)) ≈ 22 chords; Douglas
        // and Peucker's halving is not the fewest (32 here), but near it.
        assert!(
            (22..=40).contains(&kept.len()),
            "{} points kept",
            kept.len()
        );
        for i in 0..n {
            let k = kept.partition_point(|&j| j <= i);
            let (a, b) = (kept[k - 1], kept[k % kept.len()]);
            let d = distance_to_segment(circle[i], circle[a], circle[b]);
            assert!(d <= tolerance + 1e-6, "point {i} is {d} from its chord");
        }
    }

    #[test]
    fn a_stroke_there_and_back_keeps_three_points() {
        let line: Vec<Vec3> = (0..10)
            .chain((0..10).rev())
            .map(|k| Vec3::new(k as f32, 0.0, 0.0))
            .collect();
        assert_eq!(simplify_loop(&line, 0.5).len(), 3);
        assert_eq!(length(&SQUARE, true), 4.0);
        assert_eq!(length(&SQUARE, false), 3.0);
    }
}
