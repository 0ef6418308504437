//! Built-in parametric surfaces S(s, t) and their tessellation into meshes
//! that keep (s, t) per vertex as their chart.

use crate::geometry::mesh::Mesh;
use crate::names::UnknownName;
use glam::{DVec2, DVec3, Vec2};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Something that maps chart coordinates (s, t) to points in space.
pub trait Parametrization {
    /// The surface point S(s, t).
    fn point(&self, st: DVec2) -> DVec3;

    /// True when the chart is the surface itself up to a rigid motion and a
    /// uniform scale, so that lengths and areas may be measured in the
    /// chart; false makes them be measured in 3D.
    fn is_flat(&self) -> bool {
        false
    }

    /// The period of s and of t, for charts that wrap around (a sphere's
    /// longitude); None for coordinates that do not.
    fn periods(&self) -> [Option<f64>; 2] {
        [None, None]
    }
}

/// The surfaces a visitor can pick without bringing a mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BuiltinSurface {
    /// The square [-3, 3] × [-3, 3] in x, y at z = 0; (s, t) = (x, y).
    Plane,
    /// A gentle dome: a bicubic Bézier patch over [-3, 3]², 0.9 high in the
    /// middle; (s, t) ∈ [0, 1]², x and y linear in s and t.
    Dome,
    /// A height field z = 0.45 sin(0.9 x) cos(0.7 y) over [-3, 3]²; (s, t) = (x, y).
    Wave,
    /// A sphere of radius 2.5; s is the longitude (periodic), t the latitude.
    Sphere,
    /// A torus of radii 2.2 and 0.9; s goes round the axis, t round the tube (both periodic).
    Torus,
    /// A procedural bust (waist, chest, shoulders, neck), a stand-in for the
    /// paper's scanned chest; s goes round the body (periodic), t up it; it
    /// faces −y.
    Bust,
}

/// Heights of the dome's 4 × 4 Bézier control net; x and y of the control
/// points are evenly spaced over [-3, 3], so x and y are linear in s and t.
/// Edit these to reshape the dome.
pub const DOME_HEIGHTS: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 1.6, 1.6, 0.0],
    [0.0, 1.6, 1.6, 0.0],
    [0.0, 0.0, 0.0, 0.0],
];

/// The finest grid of a built-in surface, in quads per side: 1 025² ≈ 1.05
/// million vertices, the most the page and the command line are measured at.
pub const MAX_RESOLUTION: u32 = 1024;

/// The grid a surface is tessellated at when nobody says: fine enough that a
/// region of a tenth of the surface holds a few thousand vertices.
pub const DEFAULT_RESOLUTION: u32 = 160;

/// A grid resolution outside 1 to [`MAX_RESOLUTION`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("resolution {0} is outside 1 to {max} quads per side", max = MAX_RESOLUTION)]
pub struct ResolutionError(pub u32);

impl std::str::FromStr for BuiltinSurface {
    type Err = UnknownName;

    /// The surface with this [`BuiltinSurface::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("surface", name, &Self::ALL, Self::name)
    }
}

const SPHERE_RADIUS: f64 = 2.5;
const TORUS_RADII: (f64, f64) = (2.2, 0.9);

impl BuiltinSurface {
    /// Every built-in surface, in menu order.
    pub const ALL: [BuiltinSurface; 6] = [
        Self::Plane,
        Self::Dome,
        Self::Wave,
        Self::Sphere,
        Self::Torus,
        Self::Bust,
    ];

    /// The name used on the command line and in URLs.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "plane",
            Self::Dome => "dome",
            Self::Wave => "wave",
            Self::Sphere => "sphere",
            Self::Torus => "torus",
            Self::Bust => "bust",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            Self::Plane => "Plane",
            Self::Dome => "Dome (Bézier patch)",
            Self::Wave => "Wave (height field)",
            Self::Sphere => "Sphere",
            Self::Torus => "Torus",
            Self::Bust => "Bust (procedural torso)",
        }
    }

    /// `resolution` if it is a grid this crate tessellates (1 to
    /// [`MAX_RESOLUTION`] quads per side), else why not.
    pub fn check_resolution(resolution: u32) -> Result<u32, ResolutionError> {
        if (1..=MAX_RESOLUTION).contains(&resolution) {
            Ok(resolution)
        } else {
            Err(ResolutionError(resolution))
        }
    }

    /// The parameter domain: (lower (s, t), upper (s, t)).
    pub fn domain(self) -> (DVec2, DVec2) {
        match self {
            Self::Plane | Self::Wave => (DVec2::splat(-3.0), DVec2::splat(3.0)),
            Self::Dome => (DVec2::ZERO, DVec2::ONE),
            Self::Sphere => (DVec2::new(0.0, -FRAC_PI_2), DVec2::new(TAU, FRAC_PI_2)),
            Self::Torus => (DVec2::ZERO, DVec2::splat(TAU)),
            Self::Bust => (DVec2::ZERO, DVec2::new(TAU, 1.0)),
        }
    }

    /// Why a boundary that goes all the way round a periodic chart
    /// coordinate (`axis` 0 for s, 1 for t) cannot bound a region here.
    pub fn wrap_message(self, axis: usize) -> String {
        match (self, axis) {
            (Self::Sphere, _) => "the boundary goes all the way round the sphere, so its region holds a pole, \
                where the sphere's longitude–latitude chart is singular; draw a region that leaves both poles out"
                .into(),
            (Self::Torus, 0) => "the boundary goes all the way round the torus's axis: such a loop does not \
                enclose a disk-shaped region; draw one that stays on one side"
                .into(),
            (Self::Torus, _) => "the boundary goes all the way round the torus's tube: such a loop does not \
                enclose a disk-shaped region; draw one that stays on one side"
                .into(),
            _ => "the boundary goes all the way round the body, so it does not enclose a disk-shaped region; \
                draw one that stays on one side"
                .into(),
        }
    }

    /// The position [`BuiltinSurface::tessellate`] gives vertex (i, j) of
    /// its grid of `n` quads per side, bit for bit (a sphere's pole rows
    /// are each one point: their first vertex's).
    pub(crate) fn grid_position(self, n: usize, i: usize, j: usize) -> glam::Vec3 {
        let (lo, hi) = self.domain();
        let [wrap_s, wrap_t] = self.periods().map(|p| p.is_some());
        let pole = self == Self::Sphere && (j == 0 || j == n);
        let i = if pole { 0 } else { i };
        let st = lo + (hi - lo) * DVec2::new(i as f64, j as f64) / n as f64;
        // The far edge of a periodic coordinate is the near edge again:
        // evaluate there so the two copies are bit-identical.
        let at = DVec2::new(
            if wrap_s && i == n { lo.x } else { st.x },
            if wrap_t && j == n { lo.y } else { st.y },
        );
        self.point(at).as_vec3()
    }

    /// A grid of `resolution` × `resolution` quads, two triangles each, over
    /// the domain, with (s, t) as the chart. Resolution is clamped to
    /// 1 to [`MAX_RESOLUTION`].
    ///
    /// Where the chart wraps round (a seam) or collapses (a pole), the grid
    /// keeps separate vertices for the two sides so that (s, t) stays
    /// continuous inside every triangle, gives them bit-identical positions
    /// and tells the mesh they are one point, so normals and gradients are
    /// shared across the seam.
    pub fn tessellate(self, resolution: u32) -> Mesh {
        let n = resolution.clamp(1, MAX_RESOLUTION) as usize;
        let (lo, hi) = self.domain();
        let [wrap_s, wrap_t] = self.periods().map(|p| p.is_some());
        let side = n + 1;
        let index = |i: usize, j: usize| (j * side + i) as u32;
        let mut positions = Vec::with_capacity(side * side);
        let mut chart = Vec::with_capacity(side * side);
        for j in 0..side {
            for i in 0..side {
                let st = lo + (hi - lo) * DVec2::new(i as f64, j as f64) / n as f64;
                positions.push(self.grid_position(n, i, j));
                chart.push(Vec2::new(st.x as f32, st.y as f32));
            }
        }
        let mut seams = Vec::new();
        for j in 0..side {
            for i in 0..side {
                let (ri, rj) = (
                    if wrap_s && i == n { 0 } else { i },
                    if wrap_t && j == n { 0 } else { j },
                );
                if (ri, rj) != (i, j) {
                    seams.push([index(i, j), index(ri, rj)]);
                }
            }
        }
        if self == Self::Sphere {
            // Each pole row is one point.
            for j in [0, n] {
                let pole = positions[index(0, j) as usize];
                for i in 1..side {
                    positions[index(i, j) as usize] = pole;
                    if !(wrap_s && i == n) {
                        seams.push([index(i, j), index(0, j)]);
                    }
                }
            }
        }
        let mut triangles = Vec::with_capacity(2 * n * n);
        for j in 0..n {
            for i in 0..n {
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
        Mesh::with_seams(positions, triangles, Some(chart), seams)
            .expect("a tessellated grid is a valid mesh")
    }
}

impl Parametrization for BuiltinSurface {
    fn point(&self, st: DVec2) -> DVec3 {
        let (s, t) = (st.x, st.y);
        match self {
            Self::Plane => DVec3::new(s, t, 0.0),
            Self::Wave => DVec3::new(s, t, 0.45 * (0.9 * s).sin() * (0.7 * t).cos()),
            Self::Dome => {
                let (bs, bt) = (bernstein3(s), bernstein3(t));
                let mut z = 0.0;
                for (i, row) in DOME_HEIGHTS.iter().enumerate() {
                    for (j, h) in row.iter().enumerate() {
                        z += bs[i] * bt[j] * h;
                    }
                }
                DVec3::new(-3.0 + 6.0 * s, -3.0 + 6.0 * t, z)
            }
            Self::Sphere => {
                let (ss, cs) = s.sin_cos();
                let (st, ct) = t.sin_cos();
                SPHERE_RADIUS * DVec3::new(ct * cs, ct * ss, st)
            }
            Self::Torus => {
                let (big, small) = TORUS_RADII;
                let (ss, cs) = s.sin_cos();
                let (st, ct) = t.sin_cos();
                let r = big + small * ct;
                DVec3::new(r * cs, r * ss, small * st)
            }
            Self::Bust => bust(s, t),
        }
    }

    fn is_flat(&self) -> bool {
        *self == Self::Plane
    }

    fn periods(&self) -> [Option<f64>; 2] {
        match self {
            Self::Sphere | Self::Bust => [Some(TAU), None],
            Self::Torus => [Some(TAU), Some(TAU)],
            _ => [None, None],
        }
    }
}

fn bernstein3(t: f64) -> [f64; 4] {
    let u = 1.0 - t;
    [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t]
}

/// Heights t and the half-width, half-depth of the body there, from waist to neck.
const BUST_PROFILE: [(f64, f64, f64); 8] = [
    (0.0, 1.35, 0.95),
    (0.3, 1.28, 0.9),
    (0.55, 1.55, 1.02),
    (0.72, 1.9, 0.98),
    (0.8, 1.85, 0.85),
    (0.87, 1.1, 0.6),
    (0.92, 0.5, 0.45),
    (1.0, 0.42, 0.4),
];

/// The bust: elliptic cross-sections following [`BUST_PROFILE`], with two
/// chest bumps on the front (−y side).
fn bust(s: f64, t: f64) -> DVec3 {
    let (width, depth) = bust_profile(t.clamp(0.0, 1.0));
    let front = 1.5 * PI; // −y
    let bump = |centre: f64| {
        // Wrapped angular distance, so the bumps are periodic in s.
        let ds = (s - centre + PI).rem_euclid(TAU) - PI;
        let dt = t - 0.6;
        (-(ds * ds) / (2.0 * 0.33 * 0.33) - (dt * dt) / (2.0 * 0.085 * 0.085)).exp()
    };
    let swell = 1.0 + 0.16 * (bump(front - 0.48) + bump(front + 0.48));
    let (ss, cs) = s.sin_cos();
    DVec3::new(width * swell * cs, depth * swell * ss, -2.6 + 5.2 * t)
}

/// Half-width and half-depth at height t: a Catmull–Rom spline through the profile.
fn bust_profile(t: f64) -> (f64, f64) {
    let k = BUST_PROFILE
        .iter()
        .rposition(|p| p.0 <= t)
        .unwrap_or(0)
        .min(BUST_PROFILE.len() - 2);
    let at = |i: isize| BUST_PROFILE[i.clamp(0, BUST_PROFILE.len() as isize - 1) as usize];
    let (p0, p1, p2, p3) = (
        at(k as isize - 1),
        at(k as isize),
        at(k as isize + 1),
        at(k as isize + 2),
    );
    let u = (t - p1.0) / (p2.0 - p1.0);
    let h = p2.0 - p1.0;
    // Tangents from the neighbours, scaled to this interval (non-uniform knots).
    let tangent = |a: (f64, f64, f64), b: (f64, f64, f64), pick: fn((f64, f64, f64)) -> f64| {
        if b.0 > a.0 {
            (pick(b) - pick(a)) / (b.0 - a.0) * h
        } else {
            0.0
        }
    };
    let hermite = |pick: fn((f64, f64, f64)) -> f64| {
        let (m1, m2) = (tangent(p0, p2, pick), tangent(p1, p3, pick));
        let (u2, u3) = (u * u, u * u * u);
        (2.0 * u3 - 3.0 * u2 + 1.0) * pick(p1)
            + (u3 - 2.0 * u2 + u) * m1
            + (-2.0 * u3 + 3.0 * u2) * pick(p2)
            + (u3 - u2) * m2
    };
    (hermite(|p| p.1), hermite(|p| p.2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for s in BuiltinSurface::ALL {
            assert_eq!(s.name().parse::<BuiltinSurface>(), Ok(s));
        }
        let err = "klein-bottle".parse::<BuiltinSurface>().unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown surface \"klein-bottle\"; choose one of plane, dome, wave, sphere, torus, bust"
        );
        assert_eq!(BuiltinSurface::check_resolution(1024), Ok(1024));
        assert!(BuiltinSurface::check_resolution(0).is_err());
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

    #[test]
    fn closed_surfaces_have_outward_normals_across_their_seams() {
        for surface in [BuiltinSurface::Sphere, BuiltinSurface::Torus] {
            let mesh = surface.tessellate(48);
            for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
                let outward = match surface {
                    BuiltinSurface::Sphere => *p / SPHERE_RADIUS as f32,
                    _ => {
                        let ring =
                            glam::Vec3::new(p.x, p.y, 0.0).normalize() * TORUS_RADII.0 as f32;
                        (*p - ring).normalize()
                    }
                };
                assert!(n.dot(outward) > 0.99, "{surface:?} at {p}: normal {n}");
            }
        }
    }

    #[test]
    fn bust_is_a_closed_ring_round_its_axis() {
        let b = BuiltinSurface::Bust;
        for t in [0.0, 0.3, 0.6, 0.85, 1.0] {
            let a = b.point(DVec2::new(0.0, t));
            let c = b.point(DVec2::new(TAU, t));
            assert!((a - c).length() < 1e-12);
        }
        // Shoulders wider than the neck, the chest pushed forward (−y).
        assert!(b.point(DVec2::new(0.0, 0.74)).x > 3.0 * b.point(DVec2::new(0.0, 0.97)).x);
        let front = b.point(DVec2::new(1.5 * PI - 0.48, 0.6)).y;
        let back = b.point(DVec2::new(0.5 * PI + 0.48, 0.6)).y;
        assert!(-front > 1.1 * back, "chest {front} vs back {back}");
    }
}
