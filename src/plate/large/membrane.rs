//! The membrane energy of one linear triangle in the von Kármán (or, with
//! an initial height w₀, Marguerre) plate, with its exact gradient and
//! Hessian in the triangle's nine unknowns (u₁, u₂, w at each corner).
//!
//! With b_k the gradient of corner k's hat function, g = ∇w and G = g +
//! ∇w₀ (all constant on the triangle), the strain is
//! `ε = sym(∇u) + ½ g gᵀ + sym(∇w₀ gᵀ)`, the stress resultant
//! `N = c ((1 − μ) ε + μ tr(ε) I)` with `c = E h / (1 − μ²)` and the
//! energy `A ½ N:ε`. The strain's first derivatives are `sym(e_α b_kᵀ)`
//! for u_kα and `sym(G b_kᵀ)` for w_k; its only second derivatives are
//! `sym(b_k b_lᵀ)` for (w_k, w_l), so the Hessian is
//! `A (dε_a : C dε_b + N : d²ε_ab)`: symmetric, and exact.

use glam::DVec2;

/// A symmetric 2 × 2 tensor as (xx, yy, xy).
type Sym = [f64; 3];

/// The membrane force N = c ((1 − μ) ε + μ tr ε I) of strain `e`, for the
/// stiffness `c = E h / (1 − μ²)`.
fn stress(e: &Sym, c: f64, mu: f64) -> Sym {
    let trace = e[0] + e[1];
    [
        c * ((1.0 - mu) * e[0] + mu * trace),
        c * ((1.0 - mu) * e[1] + mu * trace),
        c * (1.0 - mu) * e[2],
    ]
}

/// One triangle's fixed data: area, hat gradients and ∇w₀.
#[derive(Debug, Clone, Copy)]
pub(super) struct Element {
    area: f64,
    b: [DVec2; 3],
    initial_slope: DVec2,
}

impl Element {
    /// The element on corners `p` (in the plane) with initial heights `w0`;
    /// None for a triangle without area.
    pub(super) fn new(p: [DVec2; 3], w0: [f64; 3]) -> Option<Self> {
        let twice = (p[1] - p[0]).perp_dot(p[2] - p[0]);
        let longest = [p[1] - p[0], p[2] - p[1], p[0] - p[2]]
            .iter()
            .map(|e| e.length_squared())
            .fold(0.0, f64::max);
        // NaN corners fail this too.
        if twice.abs().is_nan() || twice.abs() <= 1e-12 * longest {
            return None;
        }
        // b_k = perp(edge opposite k) / 2A, pointing into the triangle.
        let b = [
            DVec2::new(p[1].y - p[2].y, p[2].x - p[1].x) / twice,
            DVec2::new(p[2].y - p[0].y, p[0].x - p[2].x) / twice,
            DVec2::new(p[0].y - p[1].y, p[1].x - p[0].x) / twice,
        ];
        let initial_slope = b[0] * w0[0] + b[1] * w0[1] + b[2] * w0[2];
        Some(Self {
            area: twice.abs() / 2.0,
            b,
            initial_slope,
        })
    }

    /// The stress resultant N (xx, yy, xy) for the local unknowns `x`, as
    /// [`Element::evaluate`] reads them.
    pub(super) fn force(&self, x: &[f64; 9], c: f64, mu: f64) -> [f64; 3] {
        stress(&self.strain(x).0, c, mu)
    }

    /// The membrane strain (xx, yy, xy) of the local unknowns `x`, and the
    /// slope ∇w it was made with.
    fn strain(&self, x: &[f64; 9]) -> (Sym, DVec2) {
        let b = &self.b;
        let mut grad_u = [[0.0; 2]; 2]; // [α][β] = ∂u_α/∂x_β
        let mut g = DVec2::ZERO;
        for k in 0..3 {
            for alpha in 0..2 {
                grad_u[alpha][0] += x[3 * k + alpha] * b[k].x;
                grad_u[alpha][1] += x[3 * k + alpha] * b[k].y;
            }
            g += b[k] * x[3 * k + 2];
        }
        let g0 = self.initial_slope;
        let strain = [
            grad_u[0][0] + 0.5 * g.x * g.x + g0.x * g.x,
            grad_u[1][1] + 0.5 * g.y * g.y + g0.y * g.y,
            0.5 * (grad_u[0][1] + grad_u[1][0]) + 0.5 * g.x * g.y + 0.5 * (g0.x * g.y + g0.y * g.x),
        ];
        (strain, g)
    }

    /// Energy, gradient and (when asked) Hessian for the local unknowns
    /// `x = [u₁, u₂, w] per corner`, in the membrane of stiffness `c = E h /
    /// (1 − μ²)` and Poisson ratio μ.
    pub(super) fn evaluate(
        &self,
        x: &[f64; 9],
        c: f64,
        mu: f64,
        gradient: &mut [f64; 9],
        hessian: Option<&mut [[f64; 9]; 9]>,
    ) -> f64 {
        let b = &self.b;
        let (strain, g) = self.strain(x);
        let big = g + self.initial_slope;
        let stress = |e: &Sym| stress(e, c, mu);
        let contract = |n: &Sym, e: &Sym| n[0] * e[0] + n[1] * e[1] + 2.0 * n[2] * e[2];
        let n = stress(&strain);
        let mut d: [Sym; 9] = [[0.0; 3]; 9];
        for k in 0..3 {
            d[3 * k] = [b[k].x, 0.0, 0.5 * b[k].y];
            d[3 * k + 1] = [0.0, b[k].y, 0.5 * b[k].x];
            d[3 * k + 2] = [
                big.x * b[k].x,
                big.y * b[k].y,
                0.5 * (big.x * b[k].y + big.y * b[k].x),
            ];
        }
        for a in 0..9 {
            gradient[a] = self.area * contract(&n, &d[a]);
        }
        if let Some(h) = hessian {
            let cd: [Sym; 9] = d.map(|e| stress(&e));
            for a in 0..9 {
                for bb in 0..9 {
                    h[a][bb] = self.area * contract(&cd[a], &d[bb]);
                }
            }
            for k in 0..3 {
                for l in 0..3 {
                    let second: Sym = [
                        b[k].x * b[l].x,
                        b[k].y * b[l].y,
                        0.5 * (b[k].x * b[l].y + b[k].y * b[l].x),
                    ];
                    h[3 * k + 2][3 * l + 2] += self.area * contract(&n, &second);
                }
            }
        }
        0.5 * self.area * contract(&n, &strain)
    }

    /// The change of the energy from `x` to `x + dx`, formed from the
    /// strain's change `Δε = sym(∇du) + sym((g + ∇w₀) dgᵀ) + ½ dg dgᵀ` as
    /// `A (N:Δε + ½ C Δε:Δε)`: no difference of two nearly equal energies,
    /// so a line search can still tell a descent when the change is 10⁻¹⁵
    /// of the energy.
    pub(super) fn energy_change(&self, x: &[f64; 9], dx: &[f64; 9], c: f64, mu: f64) -> f64 {
        let b = &self.b;
        let (strain, g) = self.strain(x);
        let big = g + self.initial_slope;
        let mut grad_du = [[0.0; 2]; 2];
        let mut dg = DVec2::ZERO;
        for k in 0..3 {
            for alpha in 0..2 {
                grad_du[alpha][0] += dx[3 * k + alpha] * b[k].x;
                grad_du[alpha][1] += dx[3 * k + alpha] * b[k].y;
            }
            dg += b[k] * dx[3 * k + 2];
        }
        let change = [
            grad_du[0][0] + big.x * dg.x + 0.5 * dg.x * dg.x,
            grad_du[1][1] + big.y * dg.y + 0.5 * dg.y * dg.y,
            0.5 * (grad_du[0][1] + grad_du[1][0])
                + 0.5 * (big.x * dg.y + big.y * dg.x)
                + 0.5 * dg.x * dg.y,
        ];
        let contract = |n: &Sym, e: &Sym| n[0] * e[0] + n[1] * e[1] + 2.0 * n[2] * e[2];
        let n = stress(&strain, c, mu);
        let dn = stress(&change, c, mu);
        self.area * (contract(&n, &change) + 0.5 * contract(&dn, &change))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tilted triangle with an initial shape, and a state of it.
    fn sample() -> (Element, [f64; 9]) {
        let p = [
            DVec2::new(0.1, 0.0),
            DVec2::new(1.0, 0.2),
            DVec2::new(0.3, 0.9),
        ];
        let e = Element::new(p, [0.05, -0.1, 0.2]).unwrap();
        (e, [0.01, -0.02, 0.3, 0.015, 0.005, -0.1, -0.01, 0.02, 0.25])
    }

    /// The gradient and Hessian agree with central differences of the
    /// energy and of the gradient.
    #[test]
    fn derivatives_match_finite_differences() {
        let (e, x) = sample();
        let (c, mu) = (1000.0, 0.3);
        let mut g = [0.0; 9];
        let mut h = [[0.0; 9]; 9];
        e.evaluate(&x, c, mu, &mut g, Some(&mut h));
        let step = 1e-6;
        for a in 0..9 {
            let (mut xp, mut xm) = (x, x);
            xp[a] += step;
            xm[a] -= step;
            let (mut gp, mut gm) = ([0.0; 9], [0.0; 9]);
            let fp = e.evaluate(&xp, c, mu, &mut gp, None);
            let fm = e.evaluate(&xm, c, mu, &mut gm, None);
            let fd = (fp - fm) / (2.0 * step);
            assert!(
                (fd - g[a]).abs() < 1e-6 * (1.0 + g[a].abs()),
                "gradient {a}"
            );
            for bb in 0..9 {
                let fd = (gp[bb] - gm[bb]) / (2.0 * step);
                assert!(
                    (fd - h[bb][a]).abs() < 1e-5 * (1.0 + h[bb][a].abs()),
                    "hessian {a} {bb}"
                );
                assert!((h[a][bb] - h[bb][a]).abs() < 1e-12 * (1.0 + h[a][bb].abs()));
            }
        }
    }

    /// The energy's change matches the difference of two energies.
    #[test]
    fn energy_change_is_the_difference_of_energies() {
        let (e, x) = sample();
        let dx = [
            0.003, 0.001, -0.05, -0.002, 0.004, 0.07, 0.001, -0.003, 0.02,
        ];
        let (c, mu) = (1000.0, 0.3);
        let mut g = [0.0; 9];
        let before = e.evaluate(&x, c, mu, &mut g, None);
        let moved: [f64; 9] = std::array::from_fn(|a| x[a] + dx[a]);
        let after = e.evaluate(&moved, c, mu, &mut g, None);
        let change = e.energy_change(&x, &dx, c, mu);
        assert!(
            (change - (after - before)).abs() < 1e-12 * before.abs().max(after.abs()),
            "{change} vs {}",
            after - before
        );
    }

    /// A uniform stretch ε = s I of a unit-area triangle stores
    /// `½ · 2 c (1 + μ) s²`.
    #[test]
    fn uniform_stretch_has_its_closed_form_energy() {
        let p = [DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(0.0, 1.0)];
        let e = Element::new(p, [0.0; 3]).unwrap();
        let s = 1e-3;
        let mut x = [0.0; 9];
        for (k, q) in p.iter().enumerate() {
            x[3 * k] = s * q.x;
            x[3 * k + 1] = s * q.y;
        }
        let (c, mu) = (1000.0, 0.3);
        let energy = e.evaluate(&x, c, mu, &mut [0.0; 9], None);
        assert!((energy - c * (1.0 + mu) * s * s).abs() < 1e-15);
    }
}
