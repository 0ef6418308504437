//! Mirror planes: the reflection across x = 0, y = 0 or z = 0 (through a
//! centre), of points, directions and, on the built-in surfaces that are
//! symmetric across it, of chart points.

use crate::geometry::surfaces::BuiltinSurface;
use crate::names::UnknownName;
use glam::{DVec2, DVec3};
use std::f64::consts::PI;

/// A coordinate axis, naming the plane perpendicular to it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The plane x = const.
    X,
    /// The plane y = const.
    Y,
    /// The plane z = const.
    Z,
}

impl Axis {
    /// Every axis.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// "x", "y" or "z".
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    /// The unit vector along the axis.
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

impl std::str::FromStr for Axis {
    type Err = UnknownName;

    /// The axis with this [`Axis::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("mirror plane", name, &Self::ALL, Self::name)
    }
}

/// The plane through `centre` perpendicular to `axis`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorPlane {
    /// The plane's normal.
    pub axis: Axis,
    /// A point on the plane.
    pub centre: DVec3,
}

impl MirrorPlane {
    /// The plane through the origin perpendicular to `axis` (the built-in
    /// surfaces are centred there).
    pub fn through_origin(axis: Axis) -> Self {
        MirrorPlane {
            axis,
            centre: DVec3::ZERO,
        }
    }

    /// The plane for a mesh whose bounding box is (lower, upper): through its
    /// centre, across its longest horizontal (x or y) extent unless `axis` is given.
    pub fn for_box(lower: DVec3, upper: DVec3, axis: Option<Axis>) -> Self {
        let size = upper - lower;
        let axis = axis.unwrap_or(if size.y > size.x { Axis::Y } else { Axis::X });
        MirrorPlane {
            axis,
            centre: (lower + upper) * 0.5,
        }
    }

    /// The mirror image of a point.
    pub fn point(&self, p: DVec3) -> DVec3 {
        let mut q = p;
        let i = self.axis.index();
        q[i] = 2.0 * self.centre[i] - p[i];
        q
    }

    /// The mirror image of a direction (a force, a displacement).
    pub fn direction(&self, v: DVec3) -> DVec3 {
        let mut w = v;
        w[self.axis.index()] = -v[self.axis.index()];
        w
    }
}

impl BuiltinSurface {
    /// The chart point whose surface point is the mirror image of `st`'s
    /// across the plane through the origin perpendicular to `axis`, on the
    /// surfaces that are symmetric across it; else why not.
    pub fn mirror_chart(self, axis: Axis) -> Result<fn(DVec2) -> DVec2, String> {
        use Axis::*;
        use BuiltinSurface::*;
        let map: Option<fn(DVec2) -> DVec2> = match (self, axis) {
            (Plane, X) => Some(|st| DVec2::new(-st.x, st.y)),
            (Plane | Wave, Y) => Some(|st| DVec2::new(st.x, -st.y)),
            (Dome, X) => Some(|st| DVec2::new(1.0 - st.x, st.y)),
            (Dome, Y) => Some(|st| DVec2::new(st.x, 1.0 - st.y)),
            // Longitude s: x ∝ cos s, y ∝ sin s; t the latitude or tube angle.
            (Sphere | Torus | Bust, X) => Some(|st| DVec2::new(PI - st.x, st.y)),
            (Sphere | Torus, Y) => Some(|st| DVec2::new(-st.x, st.y)),
            (Sphere | Torus, Z) => Some(|st| DVec2::new(st.x, -st.y)),
            _ => None,
        };
        map.ok_or_else(|| {
            let symmetric: Vec<&str> = Axis::ALL
                .into_iter()
                .filter(|&a| a != axis && self.mirror_chart_exists(a))
                .map(Axis::name)
                .collect();
            let instead = match symmetric.as_slice() {
                [] => String::new(),
                names => format!("; mirror across {} = 0 instead", names.join(" = 0 or ")),
            };
            if (self, axis) == (Plane, Z) {
                format!("the plane lies in z = 0, so its mirror image is itself{instead}")
            } else {
                format!(
                    "the {} is not symmetric across {} = 0{instead}",
                    self.name(),
                    axis.name()
                )
            }
        })
    }

    fn mirror_chart_exists(self, axis: Axis) -> bool {
        use Axis::*;
        use BuiltinSurface::*;
        matches!(
            (self, axis),
            (Plane, X | Y) | (Wave, Y) | (Dome, X | Y) | (Sphere | Torus, _) | (Bust, X)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::Parametrization;

    #[test]
    fn chart_mirrors_land_on_the_mirror_image() {
        for surface in BuiltinSurface::ALL {
            let (lo, hi) = surface.domain();
            for axis in Axis::ALL {
                let plane = MirrorPlane::through_origin(axis);
                match surface.mirror_chart(axis) {
                    Ok(mirror) => {
                        for (u, v) in [(0.2, 0.3), (0.7, 0.45), (0.55, 0.9)] {
                            let st = lo + (hi - lo) * DVec2::new(u, v);
                            let there = surface.point(mirror(st));
                            let expected = plane.point(surface.point(st));
                            assert!(
                                (there - expected).length() < 1e-9,
                                "{surface:?} across {axis:?}: {there} vs {expected}"
                            );
                        }
                        assert!(surface.mirror_chart_exists(axis));
                    }
                    Err(why) => {
                        assert!(
                            why.contains("not symmetric") || why.contains("itself"),
                            "{why}"
                        );
                        assert!(!surface.mirror_chart_exists(axis), "{surface:?} {axis:?}");
                    }
                }
            }
        }
        let why = BuiltinSurface::Wave.mirror_chart(Axis::X).unwrap_err();
        assert_eq!(
            why,
            "the wave is not symmetric across x = 0; mirror across y = 0 instead"
        );
    }

    #[test]
    fn a_mesh_mirrors_across_its_longest_horizontal_extent() {
        let plane =
            MirrorPlane::for_box(DVec3::new(0.0, 0.0, 0.0), DVec3::new(2.0, 6.0, 9.0), None);
        assert_eq!(plane.axis, Axis::Y);
        assert_eq!(
            plane.point(DVec3::new(1.0, 1.0, 1.0)),
            DVec3::new(1.0, 5.0, 1.0)
        );
        assert_eq!(
            plane.direction(DVec3::new(1.0, 1.0, 1.0)),
            DVec3::new(1.0, -1.0, 1.0)
        );
        assert_eq!("z".parse::<Axis>(), Ok(Axis::Z));
        assert!(
            "w".parse::<Axis>()
                .unwrap_err()
                .to_string()
                .contains("choose one of x, y, z")
        );
    }
}
