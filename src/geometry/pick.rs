//! Where a ray meets a mesh, and which mesh point is closest to a point in
//! space: both as a triangle and barycentric coordinates, so that anything
//! stored per vertex (the chart, above all) can be read off at the hit.

use crate::geometry::camera::Ray;
use crate::geometry::mesh::Mesh;
use glam::{Vec2, Vec3};

/// A point on a mesh triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The triangle's index.
    pub triangle: u32,
    /// Barycentric weights of its three vertices (summing to 1).
    pub barycentric: Vec3,
    /// The point in space.
    pub position: Vec3,
}

impl SurfacePoint {
    /// Interpolates a per-vertex quantity at this point.
    pub fn interpolate<T>(&self, mesh: &Mesh, values: &[T]) -> T
    where
        T: Copy + std::ops::Mul<f32, Output = T> + std::ops::Add<Output = T>,
    {
        let [a, b, c] = mesh.triangles()[self.triangle as usize];
        let w = self.barycentric;
        values[a as usize] * w.x + values[b as usize] * w.y + values[c as usize] * w.z
    }

    /// The chart coordinates at this point, if the mesh has a chart.
    pub fn chart(&self, mesh: &Mesh) -> Option<Vec2> {
        mesh.chart().map(|chart| self.interpolate(mesh, chart))
    }
}

/// The first point where the ray enters the mesh (either side of a triangle
/// counts), found by testing every triangle.
pub fn raycast(mesh: &Mesh, ray: &Ray) -> Option<SurfacePoint> {
    let positions = mesh.positions();
    let mut best: Option<(f32, u32, Vec2)> = None;
    for (index, &[a, b, c]) in mesh.triangles().iter().enumerate() {
        let (pa, pb, pc) = (
            positions[a as usize],
            positions[b as usize],
            positions[c as usize],
        );
        // Möller–Trumbore.
        let (e1, e2) = (pb - pa, pc - pa);
        let p = ray.direction.cross(e2);
        let det = e1.dot(p);
        if det.abs() < 1e-12 {
            continue;
        }
        let inv = 1.0 / det;
        let s = ray.origin - pa;
        let u = s.dot(p) * inv;
        if !(0.0..=1.0).contains(&u) {
            continue;
        }
        let q = s.cross(e1);
        let v = ray.direction.dot(q) * inv;
        if v < 0.0 || u + v > 1.0 {
            continue;
        }
        let t = e2.dot(q) * inv;
        if t > 0.0 && best.is_none_or(|(bt, _, _)| t < bt) {
            best = Some((t, index as u32, Vec2::new(u, v)));
        }
    }
    best.map(|(t, triangle, uv)| SurfacePoint {
        triangle,
        barycentric: Vec3::new(1.0 - uv.x - uv.y, uv.x, uv.y),
        position: ray.origin + t * ray.direction,
    })
}

/// The mesh point closest to `point`.
pub fn closest_point(mesh: &Mesh, point: Vec3) -> SurfacePoint {
    let positions = mesh.positions();
    let mut best = (f32::INFINITY, 0u32, Vec3::X);
    for (index, &[a, b, c]) in mesh.triangles().iter().enumerate() {
        let tri = [
            positions[a as usize],
            positions[b as usize],
            positions[c as usize],
        ];
        let bary = closest_on_triangle(point, tri);
        let q = tri[0] * bary.x + tri[1] * bary.y + tri[2] * bary.z;
        let d = q.distance_squared(point);
        if d < best.0 {
            best = (d, index as u32, bary);
        }
    }
    let [a, b, c] = mesh.triangles()[best.1 as usize];
    let w = best.2;
    SurfacePoint {
        triangle: best.1,
        barycentric: w,
        position: positions[a as usize] * w.x
            + positions[b as usize] * w.y
            + positions[c as usize] * w.z,
    }
}

/// Barycentric coordinates of the point of triangle `t` closest to `p`
/// (Ericson, Real-Time Collision Detection, 5.1.5).
fn closest_on_triangle(p: Vec3, t: [Vec3; 3]) -> Vec3 {
    let [a, b, c] = t;
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return Vec3::X;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return Vec3::Y;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return Vec3::new(1.0 - v, v, 0.0);
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return Vec3::Z;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return Vec3::new(1.0 - w, 0.0, w);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return Vec3::new(0.0, 1.0 - w, w);
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    Vec3::new(1.0 - v - w, v, w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;

    #[test]
    fn ray_down_hits_the_plane_where_aimed() {
        let mesh = BuiltinSurface::Plane.tessellate(10);
        let ray = Ray {
            origin: Vec3::new(0.7, -1.3, 5.0),
            direction: -Vec3::Z,
        };
        let hit = raycast(&mesh, &ray).unwrap();
        assert!((hit.position - Vec3::new(0.7, -1.3, 0.0)).length() < 1e-5);
        assert!((hit.chart(&mesh).unwrap() - Vec2::new(0.7, -1.3)).length() < 1e-5);
        let miss = Ray {
            origin: Vec3::new(5.0, 0.0, 5.0),
            direction: -Vec3::Z,
        };
        assert!(raycast(&mesh, &miss).is_none());
    }

    #[test]
    fn closest_point_snaps_onto_the_surface() {
        let mesh = BuiltinSurface::Plane.tessellate(6);
        let hit = closest_point(&mesh, Vec3::new(1.25, 0.5, 2.0));
        assert!((hit.position - Vec3::new(1.25, 0.5, 0.0)).length() < 1e-5);
        let outside = closest_point(&mesh, Vec3::new(9.0, 0.5, 0.0));
        assert!((outside.position - Vec3::new(3.0, 0.5, 0.0)).length() < 1e-5);
    }
}
