//! Preimages of circles |uv| = r and rays θ = const, marched over the image
//! triangulation and carried back to the mesh by each image triangle's
//! barycentric coordinates (the map is linear on every triangle, so its
//! inverse is too).
//!
//! Crossing points on an edge are computed from the edge in one fixed
//! direction (smaller vertex index first), so the two triangles sharing an
//! edge find bit-identical points and the pieces chain up exactly.

use super::Attribute;
use crate::geometry::polygon::barycentric;
use glam::{DVec2, DVec3};
use std::collections::HashMap;
use std::f64::consts::TAU;

/// Longest circle arc drawn as one chord (radians): finer only where the
/// circle spans a large angle of one triangle, near the centre.
const MAX_ARC_STEP: f64 = TAU / 96.0;

/// A circle-edge crossing: the edge (smaller, larger vertex) and which of
/// its up to two crossings, in order along the edge.
type CrossingId = (u32, u32, u8);

/// One crossing point of the circle with a triangle's edge.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    id: CrossingId,
    /// Fraction along the edge from its smaller vertex.
    along: f64,
    /// Disk angle of the point, in [0, 2π).
    angle: f64,
    /// True where the circle, run counter-clockwise, enters the triangle.
    entering: bool,
}

/// A piece of the circle inside one triangle, running counter-clockwise
/// (increasing disk angle) from where it enters to where it leaves.
#[derive(Debug, Clone, Copy)]
struct Arc {
    from: Crossing,
    to: Crossing,
    triangle: u32,
}

/// Where the edge from `p` (t = 0) to `q` (t = 1) crosses the circle
/// |x|² = r², as fractions t ascending, each with whether |x| grows there.
///
/// Which crossings exist follows from the ends alone, a vertex being
/// inside when |x|² < r² and outside otherwise (one on the circle counts as
/// just outside): one crossing when the ends differ, none when both are
/// inside, and none or two when both are outside. So every triangle sees
/// an even number of crossings, entries and exits alternating round the
/// circle, however close a vertex is to it; only the fractions are rounded.
fn circle_crossings(p: DVec2, q: DVec2, r: f64) -> ([Option<f64>; 2], [bool; 2]) {
    let d = q - p;
    let a = d.length_squared();
    let b = p.dot(d);
    let (fp, fq) = (p.length_squared() - r * r, q.length_squared() - r * r);
    let disc = b * b - a * fp;
    let roots = || {
        // The stable form of the quadratic's roots (no cancellation).
        let big = -b - disc.max(0.0).sqrt().copysign(b);
        let (x, y) = if big == 0.0 {
            (0.0, 0.0)
        } else {
            (big / a, fp / big)
        };
        (x.min(y).clamp(0.0, 1.0), x.max(y).clamp(0.0, 1.0))
    };
    match (fp < 0.0, fq < 0.0) {
        (true, true) => ([None, None], [false; 2]),
        (true, false) => ([Some(roots().1), None], [true, false]),
        (false, true) => ([Some(roots().0), None], [false, false]),
        (false, false) => {
            // Both outside: the edge dips inside only if the nearest point
            // to the centre is strictly between its ends and inside.
            if a > 0.0 && -b > 0.0 && -b < a && disc > 0.0 {
                let (t1, t2) = roots();
                ([Some(t1), Some(t2)], [false, true])
            } else {
                ([None, None], [false; 2])
            }
        }
    }
}

/// The preimage of the circle |uv| = radius as polylines of the attribute.
pub(super) fn ring<T: Attribute>(
    uv: &[DVec2],
    triangles: &[[u32; 3]],
    radius: f64,
    attribute: &[T],
) -> Vec<Vec<T>> {
    if !(radius > 0.0 && radius.is_finite()) {
        return Vec::new();
    }
    let mut arcs = Vec::new();
    for (t, tri) in triangles.iter().enumerate() {
        let corners = tri.map(|v| uv[v as usize]);
        let crossings = triangle_crossings(uv, tri, radius);
        if crossings.is_empty() {
            // The whole circle may sit inside this one triangle (a tiny ring).
            let probe = barycentric(corners, DVec2::X * radius);
            if probe.min_element() >= 0.0 {
                return vec![whole_circle(tri, corners, radius, attribute)];
            }
            continue;
        }
        arcs_in_triangle(crossings, t as u32, &mut arcs);
    }
    chain(&arcs, uv, triangles, radius, attribute)
}

/// The crossings of the circle with the three edges of one triangle.
fn triangle_crossings(uv: &[DVec2], tri: &[u32; 3], radius: f64) -> Vec<Crossing> {
    let [a, b, c] = tri.map(|v| uv[v as usize]);
    let winding = (b - a).perp_dot(c - a);
    let mut out = Vec::new();
    for k in 0..3 {
        let (x, y) = (tri[k], tri[(k + 1) % 3]);
        let (lo, hi) = (x.min(y), x.max(y));
        let (p, q) = (uv[lo as usize], uv[hi as usize]);
        let (roots, growing) = circle_crossings(p, q, radius);
        for (i, t) in roots.into_iter().enumerate() {
            let Some(t) = t else { continue };
            let at = p.lerp(q, t);
            // Run counter-clockwise, the circle enters a counter-clockwise
            // triangle where |x| grows along the edge's own direction.
            let forward = x == lo;
            out.push(Crossing {
                id: (lo, hi, i as u8),
                along: t,
                angle: at.y.atan2(at.x).rem_euclid(TAU),
                entering: (growing[i] == forward) == (winding > 0.0),
            });
        }
    }
    out
}

/// Joins each entry of the circle into a triangle to the next crossing
/// counter-clockwise, its exit. A tie in angle means a vertex on the
/// circle, which the circle passes just inside of: entry first.
fn arcs_in_triangle(mut crossings: Vec<Crossing>, triangle: u32, arcs: &mut Vec<Arc>) {
    crossings.sort_by(|x, y| {
        x.angle
            .total_cmp(&y.angle)
            .then(y.entering.cmp(&x.entering))
    });
    let n = crossings.len();
    for i in 0..n {
        let (from, to) = (crossings[i], crossings[(i + 1) % n]);
        if from.entering && !to.entering {
            arcs.push(Arc { from, to, triangle });
        }
    }
}

/// Joins the arcs end to start into polylines: open ones first (a ring that
/// leaves the image polygon between two boundary vertices), then closed
/// ones, which repeat their first point at the end.
fn chain<T: Attribute>(
    arcs: &[Arc],
    uv: &[DVec2],
    triangles: &[[u32; 3]],
    radius: f64,
    attribute: &[T],
) -> Vec<Vec<T>> {
    let starting: HashMap<CrossingId, usize> = arcs
        .iter()
        .enumerate()
        .map(|(i, a)| (a.from.id, i))
        .collect();
    let ending: HashMap<CrossingId, usize> =
        arcs.iter().enumerate().map(|(i, a)| (a.to.id, i)).collect();
    let mut used = vec![false; arcs.len()];
    let open = (0..arcs.len()).filter(|&i| !ending.contains_key(&arcs[i].from.id));
    let starts: Vec<usize> = open.chain(0..arcs.len()).collect();
    let mut lines = Vec::new();
    for first in starts {
        if used[first] {
            continue;
        }
        let mut line = vec![at_crossing(arcs[first].from, attribute)];
        let mut next = Some(first);
        while let Some(i) = next.filter(|&i| !used[i]) {
            used[i] = true;
            push_arc(&arcs[i], uv, triangles, radius, attribute, &mut line);
            next = starting.get(&arcs[i].to.id).copied();
        }
        lines.push(line);
    }
    lines
}

/// The attribute at a crossing point.
fn at_crossing<T: Attribute>(c: Crossing, attribute: &[T]) -> T {
    let (lo, hi, _) = c.id;
    attribute[lo as usize] * (1.0 - c.along) + attribute[hi as usize] * c.along
}

/// Appends an arc's inner samples (where it spans a large angle) and its end.
fn push_arc<T: Attribute>(
    arc: &Arc,
    uv: &[DVec2],
    triangles: &[[u32; 3]],
    radius: f64,
    attribute: &[T],
    line: &mut Vec<T>,
) {
    let tri = triangles[arc.triangle as usize];
    let corners = tri.map(|v| uv[v as usize]);
    let span = (arc.to.angle - arc.from.angle).rem_euclid(TAU);
    let steps = (span / MAX_ARC_STEP).ceil() as usize;
    for k in 1..steps {
        let p = DVec2::from_angle(arc.from.angle + span * k as f64 / steps as f64) * radius;
        let w = barycentric(corners, p);
        line.push(combine(&tri, w, attribute));
    }
    line.push(at_crossing(arc.to, attribute));
}

/// A circle inside one triangle, as a closed polyline.
fn whole_circle<T: Attribute>(
    tri: &[u32; 3],
    corners: [DVec2; 3],
    radius: f64,
    attribute: &[T],
) -> Vec<T> {
    let steps = (TAU / MAX_ARC_STEP) as usize;
    (0..=steps)
        .map(|k| {
            let p = DVec2::from_angle(TAU * k as f64 / steps as f64) * radius;
            combine(tri, barycentric(corners, p), attribute)
        })
        .collect()
}

/// The attribute at barycentric coordinates `w` of a triangle.
pub(super) fn combine<T: Attribute>(tri: &[u32; 3], w: DVec3, attribute: &[T]) -> T {
    attribute[tri[0] as usize] * w.x
        + attribute[tri[1] as usize] * w.y
        + attribute[tri[2] as usize] * w.z
}

/// A point of a ray: its distance from the disk's centre and where it is
/// on the mesh (an edge and the fraction along it from its first vertex).
#[derive(Debug, Clone, Copy)]
pub(super) struct RayPoint {
    /// Distance from the disk centre along the ray.
    pub t: f64,
    /// The edge's first and second vertex.
    pub edge: (u32, u32),
    /// Fraction along the edge from its first vertex.
    pub along: f64,
}

/// Where the ray from the disk centre at angle θ crosses mesh edges, by
/// increasing distance from the centre, each point once.
pub(super) fn ray_crossings(uv: &[DVec2], triangles: &[[u32; 3]], theta: f64) -> Vec<RayPoint> {
    let d = DVec2::from_angle(theta);
    // Signed distance to the ray's line; a vertex on it counts as the positive side.
    let side = |v: u32| d.perp_dot(uv[v as usize]);
    let mut points = Vec::new();
    for tri in triangles {
        for c in 0..3 {
            // Smaller vertex first: both triangles of an edge find the same
            // point, bit for bit, and the duplicate goes below.
            let (x, y) = (tri[c].min(tri[(c + 1) % 3]), tri[c].max(tri[(c + 1) % 3]));
            push_ray_point(uv, d, (x, y), side(x), side(y), &mut points);
        }
    }
    points.sort_by(|p, q| p.t.total_cmp(&q.t));
    // An edge seen twice, or a vertex on the ray reached through several edges.
    points.dedup_by(|p, q| (p.t - q.t).abs() <= 1e-13);
    points
}

fn push_ray_point(
    uv: &[DVec2],
    d: DVec2,
    edge: (u32, u32),
    fx: f64,
    fy: f64,
    points: &mut Vec<RayPoint>,
) {
    if (fx >= 0.0) == (fy >= 0.0) {
        return;
    }
    let along = fx / (fx - fy);
    let p = uv[edge.0 as usize].lerp(uv[edge.1 as usize], along);
    let t = d.dot(p);
    if t >= 0.0 {
        points.push(RayPoint { t, edge, along });
    }
}
