//! How an imported mesh sits in view: centred and scaled so that every
//! file arrives about as big as the built-in surfaces, whatever its units.

use glam::{DVec3, Vec3};

/// How an imported mesh was placed in view: world = (file − centre) × scale,
/// so that every mesh arrives about as big as the built-in surfaces, and
/// exports go back to the file's own units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// The file's bounding-box centre.
    pub centre: DVec3,
    /// World units per file unit.
    pub scale: f64,
}

impl Placement {
    /// Half the diagonal of the view box meshes are scaled to fit.
    const RADIUS: f64 = 3.0;

    /// The placement of a built-in surface: its units are the view's.
    pub const IDENTITY: Placement = Placement {
        centre: DVec3::ZERO,
        scale: 1.0,
    };

    /// The placement that centres `positions` and scales them to fit.
    pub fn fitting(positions: &[Vec3]) -> Self {
        let (lo, hi) = positions.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(p.as_dvec3()), hi.max(p.as_dvec3())),
        );
        let half = (hi - lo).length() * 0.5;
        Placement {
            centre: (lo + hi) * 0.5,
            scale: if half > 0.0 && half.is_finite() {
                Self::RADIUS / half
            } else {
                1.0
            },
        }
    }

    /// File units → world.
    pub fn to_world(&self, p: Vec3) -> Vec3 {
        ((p.as_dvec3() - self.centre) * self.scale).as_vec3()
    }

    /// World → file units.
    pub fn to_file(&self, p: Vec3) -> Vec3 {
        self.point_to_file(p.as_dvec3()).as_vec3()
    }

    /// A point in file units → world.
    pub fn point_to_world(&self, p: DVec3) -> DVec3 {
        (p - self.centre) * self.scale
    }

    /// A point in world units → file units.
    pub fn point_to_file(&self, p: DVec3) -> DVec3 {
        p / self.scale + self.centre
    }

    /// A displacement (or any difference of points) in world units → file units.
    pub fn vector_to_file(&self, v: DVec3) -> DVec3 {
        v / self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mesh_fits_the_view_and_comes_back_in_its_units() {
        let positions = [Vec3::new(1000.0, 0.0, 0.0), Vec3::new(3000.0, 2000.0, 0.0)];
        let placement = Placement::fitting(&positions);
        assert_eq!(placement.centre, DVec3::new(2000.0, 1000.0, 0.0));
        // Half the diagonal, sqrt(2) * 1000, becomes 3.
        assert!((placement.scale - 3.0 / (2.0f64.sqrt() * 1000.0)).abs() < 1e-15);
        let p = DVec3::new(1500.0, 250.0, 7.0);
        let back = placement.point_to_file(placement.point_to_world(p));
        assert!((back - p).length() < 1e-9);
        let v = DVec3::new(0.0, 0.0, 0.5);
        assert!((placement.vector_to_file(v) * placement.scale - v).length() < 1e-15);
        assert_eq!(Placement::IDENTITY.point_to_world(p), p);
    }
}
