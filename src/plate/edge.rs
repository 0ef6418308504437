//! How the plate is held along its boundary, and the closed forms of the
//! simply supported disk that the solvers are checked against.
//!
//! A clamped edge holds the deflection and the slope (w = ∂w/∂n = 0); a
//! simply supported one holds the deflection and lets the edge turn freely,
//! so the bending moment normal to it vanishes (w = 0, M_n = 0, that is
//! `w_nn + μ κ w_n = 0` on an edge of curvature κ). See `docs/method.md`.

use std::fmt;
use std::str::FromStr;

/// The edge condition of a plate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Edge {
    /// Built in: w = 0 and ∂w/∂n = 0.
    #[default]
    Clamped,
    /// Resting on a knife edge: w = 0 and the normal moment is zero.
    SimplySupported,
}

impl Edge {
    /// Every edge condition, in a stable order.
    pub const ALL: [Edge; 2] = [Edge::Clamped, Edge::SimplySupported];

    /// The name used in files, URLs and the CLI: "clamped" or
    /// "simply-supported".
    pub fn name(self) -> &'static str {
        match self {
            Edge::Clamped => "clamped",
            Edge::SimplySupported => "simply-supported",
        }
    }

    /// The edge named `name` (as [`Edge::name`] writes it); None otherwise.
    pub fn from_name(name: &str) -> Option<Edge> {
        Edge::ALL.into_iter().find(|e| e.name() == name)
    }

    /// The centre deflection of the unit disk under a uniform load, in units
    /// of m = q a⁴ / (64 D): 1 clamped, (5 + μ) / (1 + μ) simply supported.
    pub fn disk_centre(self, poisson_ratio: f64) -> f64 {
        match self {
            Edge::Clamped => 1.0,
            Edge::SimplySupported => simply_supported_centre(poisson_ratio),
        }
    }
}

impl fmt::Display for Edge {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What holds the plate's edge in its own plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InPlane {
    /// u = 0 on the fixed vertices: the edge cannot draw in.
    #[default]
    Held,
    /// The edge slides freely in the plane; only the rigid motions are
    /// removed (one vertex pinned, a second one held across the line
    /// between them).
    Sliding,
}

impl InPlane {
    /// Every in-plane edge condition, in menu order.
    pub const ALL: [InPlane; 2] = [InPlane::Held, InPlane::Sliding];

    /// "held" or "sliding": the name in links and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            InPlane::Held => "held",
            InPlane::Sliding => "sliding",
        }
    }
}

/// The error of parsing an [`Edge`] from a name it does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown edge condition {0:?} (expected \"clamped\" or \"simply-supported\")")]
pub struct UnknownEdge(pub String);

impl FromStr for Edge {
    type Err = UnknownEdge;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Edge::from_name(s).ok_or_else(|| UnknownEdge(s.to_owned()))
    }
}

/// The simply supported disk's profile in units of m = q a⁴ / (64 D):
/// `(1 − ρ²) ((5 + μ) / (1 + μ) − ρ²)` for ρ < 1, 0 outside (Timoshenko &
/// Woinowsky-Krieger §15, eq. 68).
pub fn simply_supported_weight(rho: f64, poisson_ratio: f64) -> f64 {
    if rho < 1.0 {
        let r2 = rho * rho;
        (1.0 - r2) * (simply_supported_centre(poisson_ratio) - r2)
    } else {
        0.0
    }
}

/// dw/dρ of [`simply_supported_weight`]: `2ρ (2ρ² − 1 − (5 + μ)/(1 + μ))`.
pub fn simply_supported_slope(rho: f64, poisson_ratio: f64) -> f64 {
    if rho < 1.0 {
        2.0 * rho * (2.0 * rho * rho - 1.0 - simply_supported_centre(poisson_ratio))
    } else {
        0.0
    }
}

/// The simply supported disk's centre deflection in units of m:
/// `(5 + μ) / (1 + μ)` (4.0769 at μ = 0.3).
pub fn simply_supported_centre(poisson_ratio: f64) -> f64 {
    (5.0 + poisson_ratio) / (1.0 + poisson_ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scene finds the largest w of a region at its least ρ: each
    /// edge's shape must not rise anywhere along ρ.
    #[test]
    fn both_shapes_never_rise_with_rho() {
        for mu in [-0.9, -0.3, 0.0, 0.3, 0.49, 0.9, 0.999] {
            let mut last = (f64::INFINITY, f64::INFINITY);
            for k in 0..=3000 {
                let rho = k as f64 / 1000.0;
                let now = (crate::plate::weight(rho), simply_supported_weight(rho, mu));
                assert!(now.0 <= last.0 && now.1 <= last.1, "μ {mu}, ρ {rho}");
                assert!(now.0 >= 0.0 && now.1 >= 0.0, "μ {mu}, ρ {rho}");
                last = now;
            }
        }
    }

    #[test]
    fn names_round_trip_and_unknown_names_fail() {
        for e in Edge::ALL {
            assert_eq!(Edge::from_name(e.name()), Some(e));
            assert_eq!(e.to_string().parse::<Edge>(), Ok(e));
        }
        assert_eq!(Edge::SimplySupported.name(), "simply-supported");
        assert!("pinned".parse::<Edge>().is_err());
    }

    /// The profile solves Δ²w = 64 with w = 0 and the radial moment
    /// `w'' + μ w' / ρ = 0` at ρ = 1 (checked by finite differences).
    #[test]
    fn simply_supported_disk_closed_form_satisfies_the_plate_equation() {
        let mu = 0.3;
        assert!((simply_supported_centre(mu) - 5.3 / 1.3).abs() < 1e-15);
        assert!((simply_supported_weight(0.0, mu) - 4.076_923_076_923).abs() < 1e-9);
        assert_eq!(simply_supported_weight(1.0, mu), 0.0);
        let w = |r: f64| {
            let r2 = r * r;
            (1.0 - r2) * (simply_supported_centre(mu) - r2)
        };
        let h = 1e-3;
        let d1 = |r: f64| (w(r + h) - w(r - h)) / (2.0 * h);
        let d2 = |r: f64| (w(r + h) - 2.0 * w(r) + w(r - h)) / (h * h);
        assert!((d1(1.0) - simply_supported_slope(1.0 - 1e-12, mu)).abs() < 1e-5);
        assert!(
            (d2(1.0) + mu * d1(1.0)).abs() < 1e-5,
            "radial moment at the rim"
        );
        // The axisymmetric Laplacian twice: Δf = f'' + f'/ρ.
        let lap = |f: &dyn Fn(f64) -> f64, r: f64| {
            (f(r + h) - 2.0 * f(r) + f(r - h)) / (h * h) + (f(r + h) - f(r - h)) / (2.0 * h * r)
        };
        let lap_w = |r: f64| lap(&w, r);
        for r in [0.3, 0.6, 0.9] {
            assert!((lap(&lap_w, r) - 64.0).abs() < 1e-2, "Δ²w at {r}");
        }
        assert!((Edge::SimplySupported.disk_centre(mu) - 4.0769).abs() < 1e-4);
        assert_eq!(Edge::Clamped.disk_centre(mu), 1.0);
    }
}
