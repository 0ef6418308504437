//! A painted load: the uniform pressure q made uneven by brush dabs, so
//! that the pressure at a point x is `q (1 + s(x))` with
//!
//! `s(x) = Σ_k a_k (1 − |x − c_k|² / r_k²)²` for `|x − c_k| < r_k`,
//!
//! each dab k centred at `c_k` with radius `r_k` adding `a_k` (negative
//! takes pressure away) under a smooth bump that is 1 at its centre and
//! meets 0 with zero slope at its rim. The factor `1 + s` is held at 0 or
//! above: painting away more than there was leaves no pressure there, it
//! does not pull. The plate stays linear in q: the factor is a shape, the
//! slider still scales it.
//!
//! Reference (docs/method.md): one dab of radius a and amount f at the
//! centre of the clamped unit disk raises the centre's deflection from m to
//! `m (1 + f a² (48 − 25 a² + 24 a² ln a) / 36)` (`m (1 + 23 f / 36)` for
//! a = 1), from the plate's Green's function at the centre.
//!
//! Part of layer 1 (see [`crate::plate`]): plain Rust and glam.

use glam::DVec3;

/// The most dabs a painted load holds (a long stroke is a few hundred).
pub const MAX_DABS: usize = 4000;

/// What one dab of a stroke adds at its centre, as a fraction of q: a slow
/// brush, so that a stroke builds the load up pass by pass.
pub const DAB_AMOUNT: f64 = 0.25;

/// One brush dab.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dab {
    /// Its centre, on the surface, in the scene's units.
    pub at: DVec3,
    /// Its radius (> 0), in the same units.
    pub radius: f64,
    /// What it adds at its centre, as a fraction of q (negative removes).
    pub amount: f64,
}

/// Why a painted load was refused; the message is meant for the visitor.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PaintError {
    /// A centre, radius or amount that is not a finite number.
    #[error("load dab {0} has a centre, radius or amount that is not a finite number")]
    NotFinite(usize),
    /// A radius of zero or less.
    #[error("load dab {0} has a radius of zero or less (it must be > 0)")]
    Radius(usize),
    /// More than [`MAX_DABS`] dabs.
    #[error("the painted load has {0} dabs, more than the {MAX_DABS} it may hold")]
    TooMany(usize),
}

/// The bump under a dab at squared distance `d2` for radius squared `r2`:
/// `(1 − d²/r²)²` inside, 0 outside.
pub fn bump(d2: f64, r2: f64) -> f64 {
    if d2 >= r2 {
        0.0
    } else {
        let t = 1.0 - d2 / r2;
        t * t
    }
}

/// A load's shape: the uniform load and the dabs painted on it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PaintedLoad {
    dabs: Vec<Dab>,
}

impl PaintedLoad {
    /// The uniform load (no dab).
    pub const UNIFORM: PaintedLoad = PaintedLoad { dabs: Vec::new() };

    /// A load of these dabs, each checked.
    pub fn new(dabs: Vec<Dab>) -> Result<Self, PaintError> {
        if dabs.len() > MAX_DABS {
            return Err(PaintError::TooMany(dabs.len()));
        }
        for (k, d) in dabs.iter().enumerate() {
            if !(d.at.is_finite() && d.radius.is_finite() && d.amount.is_finite()) {
                return Err(PaintError::NotFinite(k));
            }
            if d.radius <= 0.0 {
                return Err(PaintError::Radius(k));
            }
        }
        Ok(Self { dabs })
    }

    /// The dabs, in the order they were painted.
    pub fn dabs(&self) -> &[Dab] {
        &self.dabs
    }

    /// Whether no dab is painted: the load is q everywhere.
    pub fn is_uniform(&self) -> bool {
        self.dabs.is_empty()
    }

    /// This load with `dab` painted on it; refused (and this load kept)
    /// when the dab is not valid or the load is full.
    pub fn with(&self, dab: Dab) -> Result<Self, PaintError> {
        let mut dabs = self.dabs.clone();
        dabs.push(dab);
        Self::new(dabs)
    }

    /// The factor `1 + s(x)` at `x`, held at 0 or above.
    pub fn factor_at(&self, x: DVec3) -> f64 {
        let s: f64 = self
            .dabs
            .iter()
            .map(|d| d.amount * bump(x.distance_squared(d.at), d.radius * d.radius))
            .sum();
        (1.0 + s).max(0.0)
    }

    /// The factor at each point; None for the uniform load (every factor
    /// 1), so that a solve keeps its plain right-hand side.
    pub fn factors(&self, points: &[DVec3]) -> Option<Vec<f64>> {
        if self.is_uniform() {
            return None;
        }
        Some(points.iter().map(|&x| self.factor_at(x)).collect())
    }

    /// A number that differs between loads that differ (0 for the
    /// uniform one): what a solve's answer records of the load it was
    /// solved for, so that the scene can tell a stale answer without
    /// keeping the dabs twice.
    pub fn key(&self) -> u64 {
        if self.is_uniform() {
            return 0;
        }
        // FNV-1a over the dabs' bits: exact, and cheap next to a solve.
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: f64| {
            for byte in x.to_bits().to_le_bytes() {
                hash ^= u64::from(byte);
                hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
            }
        };
        for d in &self.dabs {
            for x in [d.at.x, d.at.y, d.at.z, d.radius, d.amount] {
                eat(x);
            }
        }
        hash.max(1)
    }
}

/// The centre's deflection of the clamped disk of radius 1 under q with
/// one dab of radius `a` (≤ 1) and amount `f` at its centre, over the
/// uniform load's m: `1 + f a² (48 − 25 a² + 24 a² ln a) / 36` (the
/// Green's function of the clamped disk at its centre, `(2 r² ln r + 1 −
/// r²) / (16 π D)`, integrated against the bump).
pub fn centred_dab_on_clamped_disk(a: f64, f: f64) -> f64 {
    1.0 + f * a * a * (48.0 - 25.0 * a * a + 24.0 * a * a * a.ln()) / 36.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_factor_is_one_plus_the_bumps_and_never_below_zero() {
        let load = PaintedLoad::new(vec![
            Dab {
                at: DVec3::ZERO,
                radius: 0.5,
                amount: 1.0,
            },
            Dab {
                at: DVec3::X,
                radius: 0.5,
                amount: -3.0,
            },
        ])
        .unwrap();
        assert_eq!(load.factor_at(DVec3::ZERO), 2.0);
        assert_eq!(load.factor_at(DVec3::new(0.25, 0.0, 0.0)), 1.5625);
        assert_eq!(load.factor_at(DVec3::X), 0.0, "held at zero");
        assert_eq!(load.factor_at(DVec3::new(0.0, 0.6, 0.0)), 1.0);
        let points = [DVec3::ZERO, DVec3::new(0.25, 0.0, 0.0), DVec3::X, DVec3::Y];
        let factors = load.factors(&points).unwrap();
        for (p, f) in points.iter().zip(&factors) {
            assert_eq!(*f, load.factor_at(*p));
        }
        assert_eq!(PaintedLoad::UNIFORM.factors(&points), None);
    }

    #[test]
    fn bad_dabs_are_refused_and_keys_tell_loads_apart() {
        let dab = Dab {
            at: DVec3::ZERO,
            radius: 0.5,
            amount: 0.25,
        };
        let one = PaintedLoad::UNIFORM.with(dab).unwrap();
        assert_eq!(
            one.with(Dab { radius: 0.0, ..dab })
                .unwrap_err()
                .to_string(),
            "load dab 1 has a radius of zero or less (it must be > 0)"
        );
        assert_eq!(
            one.with(Dab {
                amount: f64::NAN,
                ..dab
            }),
            Err(PaintError::NotFinite(1))
        );
        assert!(PaintedLoad::new(vec![dab; MAX_DABS + 1]).is_err());
        assert_eq!(PaintedLoad::UNIFORM.key(), 0);
        let two = one.with(dab).unwrap();
        assert!(one.key() != 0 && one.key() != two.key());
        assert_eq!(one.key(), PaintedLoad::new(vec![dab]).unwrap().key());
    }

    #[test]
    fn the_centred_dab_reference_is_the_greens_function_integrated() {
        // ∫₀ᵃ (1 − r²/a²)² (2 r³ ln r + r − r³) dr by the midpoint rule,
        // against the closed form (w(0) = (q / 8D) ∫ p(r)/q (…) dr).
        for a in [0.3, 0.5, 1.0] {
            let n = 200_000;
            let h = a / n as f64;
            let integral: f64 = (0..n)
                .map(|k| {
                    let r = (k as f64 + 0.5) * h;
                    bump(r * r, a * a) * (2.0 * r.powi(3) * r.ln() + r - r.powi(3)) * h
                })
                .sum();
            let expected = centred_dab_on_clamped_disk(a, 1.0) - 1.0;
            assert!((8.0 * integral - expected).abs() < 1e-9, "{a}");
        }
        assert!((centred_dab_on_clamped_disk(1.0, 1.0) - (1.0 + 23.0 / 36.0)).abs() < 1e-15);
    }
}
