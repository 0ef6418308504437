//! Built-in parametric surfaces S(s, t) and their tessellation into meshes
//! that keep (s, t) per vertex as their chart.

use crate::mesh::Mesh;
use glam::{DVec2, DVec3, Vec2};

/// The surfaces a visitor can pick without bringing a mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BuiltinSurface {
    /// The square [-3, 3] × [-3, 3] in x, y at z = 0; (s, t) = (x, y).
    Plane,
    /// A gentle dome: a bicubic Bézier patch over [-3, 3]², 0.9 high in the middle.
    Dome,
    /// A height field z = 0.45 sin(0.9 x) cos(0.7 y) over [-3, 3]²; (s, t) = (x, y).
    Wave,
}

/// Heights of the dome's 4 × 4 Bézier control net; x and y of the control
/// points are evenly spaced over [-3, 3], so x and y are linear in s and t.
const DOME_HEIGHTS: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 1.6, 1.6, 0.0],
    [0.0, 1.6, 1.6, 0.0],
    [0.0, 0.0, 0.0, 0.0],
];

impl BuiltinSurface {
    /// Every built-in surface, in menu order.
    pub const ALL: [BuiltinSurface; 3] = [Self::Plane, Self::Dome, Self::Wave];

    /// The name used on the command line and in URLs.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "plane",
            Self::Dome => "dome",
            Self::Wave => "wave",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            Self::Plane => "Plane",
            Self::Dome => "Dome (Bézier patch)",
            Self::Wave => "Wave (height field)",
        }
    }

    /// Looks a surface up by [`BuiltinSurface::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The parameter domain: (lower (s, t), upper (s, t)).
    pub fn domain(self) -> (DVec2, DVec2) {
        match self {
            Self::Plane | Self::Wave => (DVec2::splat(-3.0), DVec2::splat(3.0)),
            Self::Dome => (DVec2::ZERO, DVec2::ONE),
        }
    }

    /// The surface point S(s, t).
    pub fn point(self, st: DVec2) -> DVec3 {
        match self {
            Self::Plane => DVec3::new(st.x, st.y, 0.0),
            Self::Wave => DVec3::new(st.x, st.y, 0.45 * (0.9 * st.x).sin() * (0.7 * st.y).cos()),
            Self::Dome => {
                let (bs, bt) = (bernstein3(st.x), bernstein3(st.y));
                let mut z = 0.0;
                for (i, row) in DOME_HEIGHTS.iter().enumerate() {
                    for (j, h) in row.iter().enumerate() {
                        z += bs[i] * bt[j] * h;
                    }
                }
                DVec3::new(-3.0 + 6.0 * st.x, -3.0 + 6.0 * st.y, z)
            }
        }
    }

    /// A grid of `resolution` × `resolution` quads, two triangles each, over
    /// the domain, with (s, t) as the chart. Resolution is clamped to
    /// [1, 4096].
    pub fn tessellate(self, resolution: u32) -> Mesh {
        let n = resolution.clamp(1, 4096);
        let (lo, hi) = self.domain();
        let side = n as usize + 1;
        let mut positions = Vec::with_capacity(side * side);
        let mut chart = Vec::with_capacity(side * side);
        for j in 0..side {
            for i in 0..side {
                let st = lo + (hi - lo) * DVec2::new(i as f64, j as f64) / n as f64;
                positions.push(self.point(st).as_vec3());
                chart.push(Vec2::new(st.x as f32, st.y as f32));
            }
        }
        let mut triangles = Vec::with_capacity(2 * (n as usize) * (n as usize));
        let index = |i: usize, j: usize| (j * side + i) as u32;
        for j in 0..n as usize {
            for i in 0..n as usize {
                let (a, b, c, d) = (
                    index(i, j),
                    index(i + 1, j),
                    index(i + 1, j + 1),
                    index(i, j + 1),
                );
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
        // The grid is finite and its indices are in range by construction.
        Mesh::new(positions, triangles, Some(chart)).expect("a tessellated grid is a valid mesh")
    }
}

fn bernstein3(t: f64) -> [f64; 4] {
    let u = 1.0 - t;
    [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for s in BuiltinSurface::ALL {
            assert_eq!(BuiltinSurface::from_name(s.name()), Some(s));
        }
        assert_eq!(BuiltinSurface::from_name("klein-bottle"), None);
    }

    #[test]
    fn plane_is_the_square_at_z0() {
        let mesh = BuiltinSurface::Plane.tessellate(4);
        assert_eq!(mesh.vertex_count(), 25);
        assert_eq!(mesh.triangle_count(), 32);
        let (lo, hi) = mesh.bounds();
        assert_eq!(
            (lo, hi),
            (
                glam::Vec3::new(-3.0, -3.0, 0.0),
                glam::Vec3::new(3.0, 3.0, 0.0)
            )
        );
        assert!(mesh.normals().iter().all(|n| n.z > 0.999));
    }

    #[test]
    fn dome_rises_to_0_9_and_is_clamped_at_its_rim() {
        let s = BuiltinSurface::Dome;
        assert!((s.point(DVec2::splat(0.5)).z - 0.9).abs() < 1e-12);
        assert_eq!(s.point(DVec2::new(0.0, 0.3)).z, 0.0);
        assert!(
            (s.point(DVec2::new(0.25, 0.75)).truncate() - DVec2::new(-1.5, 1.5)).length() < 1e-12
        );
    }
}
