//! The sculpting force q and the amplitude m = q / (64 D) it gives: along a
//! fixed direction, or along the surface normal at every point.

use super::material::{Material, PlateError};
use crate::names::UnknownName;
use glam::DVec3;

/// The largest |m| accepted: displacements beyond this are not a sculpt
/// (the built-in surfaces are 6 units across) and lose f32 precision on the GPU.
pub const MAX_AMPLITUDE: f64 = 1e6;
/// The sculpting force per unit area q: along one fixed direction (one
/// component per axis), or along the surface normal at every point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Load {
    /// q_x, q_y, q_z.
    Fixed(DVec3),
    /// q along each point's own normal (negative pushes in).
    Normal(f64),
}

/// Where a force acts, as the page's menu and links name it: along one
/// axis, or along the surface normal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceDirection {
    /// Along x.
    X,
    /// Along y.
    Y,
    /// Along z.
    Z,
    /// Along each point's own normal.
    Normal,
}

impl ForceDirection {
    /// Every direction, in menu order.
    pub const ALL: [ForceDirection; 4] = [Self::Z, Self::X, Self::Y, Self::Normal];

    /// "x", "y", "z" or "normal".
    pub fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
            Self::Normal => "normal",
        }
    }

    /// The unit axis (z for the normal, whose own direction varies).
    pub fn axis(self) -> DVec3 {
        match self {
            Self::X => DVec3::X,
            Self::Y => DVec3::Y,
            Self::Z | Self::Normal => DVec3::Z,
        }
    }

    /// The load of magnitude q in this direction.
    pub fn load(self, q: f64) -> Load {
        match self {
            Self::Normal => Load::Normal(q),
            axis => Load::Fixed(q * axis.axis()),
        }
    }

    /// The direction a load acts along: the normal, or its first non-zero axis.
    pub fn of(load: Load) -> Self {
        match load {
            Load::Normal(_) => Self::Normal,
            Load::Fixed(q) => [Self::X, Self::Y, Self::Z]
                .into_iter()
                .find(|d| q.dot(d.axis()) != 0.0)
                .unwrap_or(Self::Z),
        }
    }

    /// The signed q of a load along this direction.
    pub fn magnitude(self, load: Load) -> f64 {
        match load {
            Load::Normal(q) => q,
            Load::Fixed(q) => q.dot(self.axis()),
        }
    }
}

impl std::str::FromStr for ForceDirection {
    type Err = UnknownName;

    /// The direction with this [`ForceDirection::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("force direction", name, &Self::ALL, Self::name)
    }
}

/// The amplitude m = q / (64 D) of a [`Load`]: a vector for a fixed load, a
/// signed length along the normal otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Amplitude {
    /// Every point moves by w m.
    Fixed(DVec3),
    /// Every point moves by w m along its own normal.
    Normal(f64),
}

impl Amplitude {
    /// The displacement direction times m at a point with unit `normal`:
    /// what w multiplies there.
    pub fn at(&self, normal: DVec3) -> DVec3 {
        match *self {
            Amplitude::Fixed(m) => m,
            Amplitude::Normal(m) => normal * m,
        }
    }

    /// |m|.
    pub fn magnitude(&self) -> f64 {
        match *self {
            Amplitude::Fixed(m) => m.length(),
            Amplitude::Normal(m) => m.abs(),
        }
    }
}

impl Material {
    /// The centre deflection m = q / (64 D) for a uniform load q (one
    /// component per axis). Fails for a non-finite load or if m overflows.
    pub fn amplitude(&self, load: DVec3) -> Result<DVec3, PlateError> {
        for (name, value) in [
            ("force q_x", load.x),
            ("force q_y", load.y),
            ("force q_z", load.z),
        ] {
            if !value.is_finite() {
                return Err(PlateError::NotFinite { name, value });
            }
        }
        let m = load / (64.0 * self.rigidity());
        if !(m.is_finite() && m.length() <= MAX_AMPLITUDE) {
            return Err(PlateError::AmplitudeOverflow(load.length()));
        }
        Ok(m)
    }

    /// The amplitude of either kind of load; fails as [`Material::amplitude`].
    pub fn amplitude_of(&self, load: Load) -> Result<Amplitude, PlateError> {
        match load {
            Load::Fixed(q) => self.amplitude(q).map(Amplitude::Fixed),
            Load::Normal(q) => self
                .amplitude(DVec3::new(0.0, 0.0, q))
                .map(|m| Amplitude::Normal(m.z)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amplitude_rejects_nan_and_overflow() {
        let m = Material::PAPER_BASE;
        assert!(matches!(
            m.amplitude(DVec3::new(0.0, f64::NAN, 0.0)),
            Err(PlateError::NotFinite { .. })
        ));
        let tiny = Material::new(1e-10, 0.0, 1e-10).unwrap();
        assert!(matches!(
            tiny.amplitude(DVec3::new(0.0, 0.0, 1e300)),
            Err(PlateError::AmplitudeOverflow(_))
        ));
    }
}
