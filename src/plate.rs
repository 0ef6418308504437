//! The clamped circular plate: material, flexural rigidity and the closed-form
//! deflection `m (ρ² − 1)²` of the unit disk under a uniform load.
//!
//! On the unit disk the trial function `(u² + v² − 1)²` vanishes with its slope
//! on the rim and has `Δ²(u² + v² − 1)² = 64`, so the thin-plate equation
//! `Δ²ξ = q / D` is solved exactly by `ξ = m (ρ² − 1)²` with `m = q / (64 D)`.

use glam::DVec3;
use std::fmt;

/// Why a set of plate parameters cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlateError {
    /// A parameter is NaN or infinite.
    #[error("{name} is not a finite number ({value})")]
    NotFinite {
        /// The parameter's name as the user sees it.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// Young's modulus must be positive.
    #[error("Young's modulus E = {0} must be greater than 0")]
    ModulusNotPositive(f64),
    /// The plate must have a thickness.
    #[error("thickness h = {0} must be greater than 0")]
    ThicknessNotPositive(f64),
    /// D = E h³ / (12 (1 − μ²)) is undefined or negative outside −1 < μ < 1.
    #[error(
        "Poisson's ratio μ = {0} is out of range: it must lie strictly between -1 and 1 \
         (D = E h³ / (12 (1 − μ²)) is undefined or negative otherwise)"
    )]
    PoissonOutOfRange(f64),
    /// E h³ over- or underflows a double.
    #[error("the rigidity D = E h³ / (12 (1 − μ²)) = {0} is not a usable number")]
    RigidityUnusable(f64),
    /// q / (64 D) is beyond any displacement that can be drawn.
    #[error(
        "the force {0} is too large for this material: m = q / (64 D) would move the surface more than a million units"
    )]
    AmplitudeOverflow(f64),
}

/// The largest |m| accepted: displacements beyond this are not a sculpt
/// (the built-in surfaces are 6 units across) and lose f32 precision on the GPU.
pub const MAX_AMPLITUDE: f64 = 1e6;

/// A condition that is allowed but worth telling the user about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlateWarning {
    /// 0.5 ≤ μ < 1 is accepted (the paper uses μ = 0.6) but no isotropic
    /// material has it: its bulk modulus would be negative.
    NonPhysicalPoisson(f64),
}

impl fmt::Display for PlateWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonPhysicalPoisson(nu) => write!(
                f,
                "μ = {nu} is outside the physical range of an isotropic material \
                 (−1 < μ < 0.5); accepted as in the paper, but non-physical"
            ),
        }
    }
}

/// The plate's material: Young's modulus E, Poisson's ratio μ, thickness h.
///
/// Only a validated material can be constructed, so [`Material::rigidity`]
/// is always finite and positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    youngs_modulus: f64,
    poisson_ratio: f64,
    thickness: f64,
}

impl Material {
    /// The seed paper's base case: E = 10000, μ = 0.3, h = 0.1.
    pub const PAPER_BASE: Material = Material {
        youngs_modulus: 10_000.0,
        poisson_ratio: 0.3,
        thickness: 0.1,
    };

    /// Validates E > 0, −1 < μ < 1, h > 0 (all finite) and that D is a usable
    /// number. 0.5 ≤ μ < 1 is accepted; see [`Material::warnings`].
    pub fn new(
        youngs_modulus: f64,
        poisson_ratio: f64,
        thickness: f64,
    ) -> Result<Self, PlateError> {
        for (name, value) in [
            ("Young's modulus E", youngs_modulus),
            ("Poisson's ratio μ", poisson_ratio),
            ("thickness h", thickness),
        ] {
            if !value.is_finite() {
                return Err(PlateError::NotFinite { name, value });
            }
        }
        if youngs_modulus <= 0.0 {
            return Err(PlateError::ModulusNotPositive(youngs_modulus));
        }
        if thickness <= 0.0 {
            return Err(PlateError::ThicknessNotPositive(thickness));
        }
        if !(poisson_ratio > -1.0 && poisson_ratio < 1.0) {
            return Err(PlateError::PoissonOutOfRange(poisson_ratio));
        }
        let material = Material {
            youngs_modulus,
            poisson_ratio,
            thickness,
        };
        let d = material.rigidity();
        if !(d.is_finite() && d > 0.0) {
            return Err(PlateError::RigidityUnusable(d));
        }
        Ok(material)
    }

    /// Young's modulus E.
    pub fn youngs_modulus(&self) -> f64 {
        self.youngs_modulus
    }

    /// Poisson's ratio μ.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }

    /// Thickness h.
    pub fn thickness(&self) -> f64 {
        self.thickness
    }

    /// Flexural rigidity D = E h³ / (12 (1 − μ²)).
    pub fn rigidity(&self) -> f64 {
        let h = self.thickness;
        self.youngs_modulus * h * h * h / (12.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }

    /// What is accepted but non-physical about this material.
    pub fn warnings(&self) -> Vec<PlateWarning> {
        if self.poisson_ratio >= 0.5 {
            vec![PlateWarning::NonPhysicalPoisson(self.poisson_ratio)]
        } else {
            Vec::new()
        }
    }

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
}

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

    /// The direction with this [`ForceDirection::name`].
    pub fn named(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|d| d.name() == name)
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

impl Default for Material {
    fn default() -> Self {
        Self::PAPER_BASE
    }
}

/// The disk deflection profile w(ρ) = (ρ² − 1)² for ρ < 1, and 0 outside.
///
/// Multiplied by m it is the displacement; it is 1 at the centre and leaves
/// the rim with zero value and zero slope.
#[inline]
pub fn weight(rho: f64) -> f64 {
    if rho < 1.0 {
        let a = rho * rho - 1.0;
        a * a
    } else {
        0.0
    }
}

/// dw/dρ = 4 ρ (ρ² − 1) for ρ < 1, and 0 outside.
#[inline]
pub fn weight_slope(rho: f64) -> f64 {
    if rho < 1.0 {
        4.0 * rho * (rho * rho - 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_each_bad_parameter_with_its_own_error() {
        assert_eq!(
            Material::new(0.0, 0.3, 0.1),
            Err(PlateError::ModulusNotPositive(0.0))
        );
        assert_eq!(
            Material::new(1.0, 0.3, -1.0),
            Err(PlateError::ThicknessNotPositive(-1.0))
        );
        assert_eq!(
            Material::new(1.0, 1.0, 0.1),
            Err(PlateError::PoissonOutOfRange(1.0))
        );
        assert_eq!(
            Material::new(1.0, -1.0, 0.1),
            Err(PlateError::PoissonOutOfRange(-1.0))
        );
        assert!(matches!(
            Material::new(f64::NAN, 0.3, 0.1),
            Err(PlateError::NotFinite { .. })
        ));
        assert!(matches!(
            Material::new(1e300, 0.3, 1e10),
            Err(PlateError::RigidityUnusable(_))
        ));
    }

    #[test]
    fn warns_for_non_physical_poisson_ratio() {
        assert!(Material::new(1.0, 0.49, 0.1).unwrap().warnings().is_empty());
        let warnings = Material::new(1.0, 0.6, 0.1).unwrap().warnings();
        assert_eq!(warnings, vec![PlateWarning::NonPhysicalPoisson(0.6)]);
        assert!(warnings[0].to_string().contains("non-physical"));
    }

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

    #[test]
    fn weight_profile_is_one_at_centre_and_flat_at_rim() {
        assert_eq!(weight(0.0), 1.0);
        assert_eq!(weight(1.0), 0.0);
        assert_eq!(weight(1.5), 0.0);
        assert_eq!(weight_slope(1.0), 0.0);
        assert_eq!(weight_slope(0.0), 0.0);
        let (r, h) = (0.3, 1e-6);
        let fd = (weight(r + h) - weight(r - h)) / (2.0 * h);
        assert!((fd - weight_slope(r)).abs() < 1e-8);
    }
}
