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
        (p.as_dvec3() / self.scale + self.centre).as_vec3()
    }
}
