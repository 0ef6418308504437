//! The plate's material — Young's modulus E, Poisson's ratio μ, thickness h —
//! validated, and its flexural rigidity D = E h³ / (12 (1 − μ²)).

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
}

impl Default for Material {
    fn default() -> Self {
        Self::PAPER_BASE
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
}
