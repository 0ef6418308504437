//! The large-deflection plate against an independent reference: the
//! axisymmetric von Kármán equations of the circular plate, an ODE in the
//! radius, solved here by finite differences and Newton's method (no code
//! of the crate). The ODE is first held to the closed forms (the linear
//! limit, both edges) and to Way's (1934) series solution; then the
//! crate's finite elements, through the CLI as a user runs it, must come
//! within 1 % of it for the edges no table gives: a clamped edge that
//! slides in-plane, and a simply supported edge, held or sliding; and, with
//! Marguerre's initial height, for a region round the sphere's equator (a
//! spherical cap), where the shell is several times stiffer than the flat
//! plate.
//!
//! The ODE (Timoshenko & Woinowsky-Krieger §96–97): with φ = w′,
//! ε_r = u′ + ½ φ², ε_θ = u / r, N_r = C (ε_r + μ ε_θ), N_θ = C (ε_θ + μ ε_r),
//! C = E h / (1 − μ²),
//!
//! ```text
//!   D ((r φ)′ / r)′ − N_r φ = q r / 2      (vertical equilibrium, integrated once)
//!   (r N_r)′ − N_θ = 0                      (radial equilibrium)
//! ```
//!
//! φ(0) = u(0) = 0; clamped φ(a) = 0, simply supported φ′ + μ φ / a = 0;
//! held u(a) = 0, sliding N_r(a) = 0; and w(0) = −∫₀ᵃ φ dr.
#![cfg(all(not(target_arch = "wasm32"), feature = "solver"))]

use crate::support::{self, assert_relative};

/// The plate of Way's test: radius 1, E 10000, h 0.1, μ 0.3.
const E: f64 = 1e4;
const H: f64 = 0.1;
const MU: f64 = 0.3;

/// The edge conditions of one ODE solve.
#[derive(Clone, Copy)]
struct Edges {
    clamped: bool,
    held: bool,
}

/// The initial shape: a flat plate, or Marguerre's shallow shell over a
/// spherical cap of this radius, w₀ = √(R² − r²) (only w₀′ enters).
type Cap = Option<f64>;

/// The centre deflection w(0) of the axisymmetric plate under q, on `n`
/// equal intervals of the radius.
fn centre_deflection(q: f64, edges: Edges, n: usize) -> f64 {
    shell_centre_deflection(q, edges, None, n)
}

/// The same for the shallow shell over `cap` (Marguerre: the membrane
/// strain gains w₀′ φ, and the membrane force acts on the whole slope
/// φ + w₀′).
fn shell_centre_deflection(q: f64, edges: Edges, cap: Cap, n: usize) -> f64 {
    let slope0 = |r: f64| cap.map_or(0.0, |big| -r / (big * big - r * r).sqrt());
    let d = E * H.powi(3) / (12.0 * (1.0 - MU * MU));
    let c = E * H / (1.0 - MU * MU);
    let dr = 1.0 / n as f64;
    let r = |i: usize| i as f64 * dr;
    // x = [φ₀ … φₙ, u₀ … uₙ].
    let residual = |x: &[f64], load: f64, out: &mut [f64]| {
        let (phi, u) = x.split_at(n + 1);
        let (bend, stretch) = out.split_at_mut(n + 1);
        // N_r between nodes i and i + 1.
        let nr_mid = |i: usize| {
            let rm = r(i) + 0.5 * dr;
            let slope = 0.5 * (phi[i] + phi[i + 1]);
            let er = (u[i + 1] - u[i]) / dr + slope0(rm) * slope + 0.5 * slope * slope;
            let et = 0.5 * (u[i] + u[i + 1]) / rm;
            c * (er + MU * et)
        };
        // (r φ)′ / r between nodes i and i + 1.
        let psi = |i: usize| (r(i + 1) * phi[i + 1] - r(i) * phi[i]) / (dr * (r(i) + 0.5 * dr));
        bend[0] = phi[0];
        stretch[0] = u[0];
        for i in 1..n {
            let w0 = slope0(r(i));
            let er = (u[i + 1] - u[i - 1]) / (2.0 * dr) + w0 * phi[i] + 0.5 * phi[i] * phi[i];
            let et = u[i] / r(i);
            let nr = c * (er + MU * et);
            let nt = c * (et + MU * er);
            bend[i] = d * (psi(i) - psi(i - 1)) / dr - nr * (phi[i] + w0) - load * r(i) / 2.0;
            stretch[i] =
                ((r(i) + 0.5 * dr) * nr_mid(i) - (r(i) - 0.5 * dr) * nr_mid(i - 1)) / dr - nt;
        }
        // Second-order one-sided derivatives at the edge.
        let edge_slope = |v: &[f64]| (3.0 * v[n] - 4.0 * v[n - 1] + v[n - 2]) / (2.0 * dr);
        bend[n] = if edges.clamped {
            phi[n]
        } else {
            d * (edge_slope(phi) + MU * phi[n])
        };
        stretch[n] = if edges.held {
            u[n]
        } else {
            c * (edge_slope(u) + (slope0(1.0) + 0.5 * phi[n]) * phi[n] + MU * u[n])
        };
    };
    let size = 2 * (n + 1);
    let mut x = vec![0.0; size];
    let (mut f, mut shifted) = (vec![0.0; size], vec![0.0; size]);
    for step in 1..=8 {
        let load = q * step as f64 / 8.0;
        for iteration in 0.. {
            residual(&x, load, &mut f);
            let norm = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm <= 1e-9 * load.abs().max(1e-300) {
                break;
            }
            assert!(
                iteration < 30,
                "the ODE's Newton iteration stalled at {norm:e}"
            );
            // The Jacobian by forward differences, column by column.
            let mut jacobian = vec![vec![0.0; size]; size];
            for j in 0..size {
                let step = 1e-7 * x[j].abs().max(1e-3);
                let keep = x[j];
                x[j] = keep + step;
                residual(&x, load, &mut shifted);
                x[j] = keep;
                for (row, (a, b)) in jacobian.iter_mut().zip(shifted.iter().zip(&f)) {
                    row[j] = (a - b) / step;
                }
            }
            let dx = solve_dense(jacobian, f.iter().map(|v| -v).collect());
            x.iter_mut().zip(&dx).for_each(|(x, d)| *x += d);
        }
    }
    // w(a) = 0 and w(0) = −∫ φ, by the trapezoid rule.
    -(0..n).map(|i| 0.5 * (x[i] + x[i + 1]) * dr).sum::<f64>()
}

/// Gaussian elimination with partial pivoting.
fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
            .unwrap();
        a.swap(k, p);
        b.swap(k, p);
        let pivot = a[k][k];
        assert!(pivot != 0.0, "a singular Jacobian");
        for i in k + 1..n {
            let factor = a[i][k] / pivot;
            if factor == 0.0 {
                continue;
            }
            let (top, bottom) = a.split_at_mut(i);
            for (x, y) in bottom[0][k..].iter_mut().zip(&top[k][k..]) {
                *x -= factor * y;
            }
            b[i] -= factor * b[k];
        }
    }
    let mut x = vec![0.0; n];
    for k in (0..n).rev() {
        let tail: f64 = (k + 1..n).map(|j| a[k][j] * x[j]).sum();
        x[k] = (b[k] - tail) / a[k][k];
    }
    x
}

const CLAMPED_HELD: Edges = Edges {
    clamped: true,
    held: true,
};

/// Intervals of the reference: its error is far below the 1 % asked.
const N: usize = 160;

#[test]
fn the_ode_gives_the_closed_forms_in_the_linear_limit_and_ways_disk() {
    let d = E * H.powi(3) / (12.0 * (1.0 - MU * MU));
    let q = 1e-4;
    let linear = q / (64.0 * d);
    for held in [true, false] {
        let clamped = centre_deflection(
            q,
            Edges {
                clamped: true,
                held,
            },
            N,
        );
        assert_relative(clamped, linear, 1e-4, "clamped disk, linear limit");
        let supported = centre_deflection(
            q,
            Edges {
                clamped: false,
                held,
            },
            N,
        );
        assert_relative(
            supported,
            linear * (5.0 + MU) / (1.0 + MU),
            1e-4,
            "simply supported disk, linear limit",
        );
    }
    // Way (1934): w/h = 1.05195 at q = 10, clamped and held.
    let way = centre_deflection(10.0, CLAMPED_HELD, N);
    assert_relative(way, 0.105_195, 2e-3, "Way's disk");
    // Second order: halving the intervals cuts the difference by about 4.
    let coarse = centre_deflection(10.0, CLAMPED_HELD, N / 4);
    let mid = centre_deflection(10.0, CLAMPED_HELD, N / 2);
    let ratio = (coarse - mid) / (mid - way);
    assert!((3.0..5.0).contains(&ratio), "convergence ratio {ratio}");
}

/// The crate's large-deflection plate on the unit disk (96 boundary
/// points, read as a smooth edge), through the CLI.
fn finite_elements(edge: &str, inplane: &str) -> f64 {
    let circle = support::boundary_loop(96, |t| [t.cos(), t.sin(), 0.0]);
    let stats = support::deform_stats([
        "--resolution",
        "32",
        "--boundary",
        &circle,
        "--model",
        "large",
        "--force",
        "0,0,10",
        "--solve-vertices",
        "2000",
        "--edge",
        edge,
        "--inplane",
        inplane,
    ]);
    stats["large"]["max"].as_f64().expect("a large max")
}

#[test]
fn the_large_plate_matches_the_ode_for_every_edge() {
    for (edge, inplane, edges) in [
        (
            "clamped",
            "sliding",
            Edges {
                clamped: true,
                held: false,
            },
        ),
        (
            "simply-supported",
            "held",
            Edges {
                clamped: false,
                held: true,
            },
        ),
        (
            "simply-supported",
            "sliding",
            Edges {
                clamped: false,
                held: false,
            },
        ),
    ] {
        let reference = centre_deflection(10.0, edges, N);
        let ours = finite_elements(edge, inplane);
        eprintln!("{edge}, {inplane}: the ODE {reference:.6}, the finite elements {ours:.6}");
        assert_relative(ours, reference, 0.01, &format!("{edge}, {inplane}"));
    }
}

#[test]
fn a_spherical_cap_matches_the_shallow_shell_ode() {
    // The sphere's radius (2.5) and a circle of radius 1 round (2.5, 0, 0),
    // seen along x: its heights over that plane are the cap √(R² − r²).
    let (big, a) = (2.5_f64, 1.0_f64);
    let x = (big * big - a * a).sqrt();
    let circle = support::boundary_loop(96, |t| [x, a * t.cos(), a * t.sin()]);
    let stats = support::deform_stats([
        "--surface",
        "sphere",
        "--resolution",
        "64",
        "--boundary",
        &circle,
        "--model",
        "large",
        "--force",
        "10,0,0",
        "--solve-vertices",
        "2000",
    ]);
    let ours = stats["large"]["max"].as_f64().expect("a large max");
    let reference = shell_centre_deflection(10.0, CLAMPED_HELD, Some(big), N);
    let flat = centre_deflection(10.0, CLAMPED_HELD, N);
    eprintln!(
        "spherical cap: the ODE {reference:.6}, the finite elements {ours:.6}, a flat plate {flat:.6}"
    );
    assert!(
        flat > 3.0 * reference,
        "the cap is stiffer than the flat plate: {reference} against {flat}"
    );
    assert_relative(ours, reference, 0.01, "spherical cap, clamped and held");
}

#[test]
fn the_validity_notes_disk_estimate_follows_the_ode_for_every_edge() {
    use plate_sculpt::plate::{Edge, InPlane};
    use plate_sculpt::scene::derived::readouts::disk_large_estimate;
    let d = E * H.powi(3) / (12.0 * (1.0 - MU * MU));
    for (edge, in_plane, clamped, held) in [
        (Edge::Clamped, InPlane::Held, true, true),
        (Edge::Clamped, InPlane::Sliding, true, false),
        (Edge::SimplySupported, InPlane::Held, false, true),
        (Edge::SimplySupported, InPlane::Sliding, false, false),
    ] {
        let factor = if clamped {
            1.0
        } else {
            (5.0 + MU) / (1.0 + MU)
        };
        // Fitted at q = 10; held to the ODE from a third to three times that.
        for q in [3.0, 10.0, 30.0] {
            let linear = factor * q / (64.0 * d);
            let estimate = disk_large_estimate(linear, H, edge, in_plane);
            let reference = centre_deflection(q, Edges { clamped, held }, N / 2);
            eprintln!(
                "{edge:?} {in_plane:?} q {q}: estimate {estimate:.6}, the ODE {reference:.6}, linear {linear:.6}"
            );
            assert_relative(
                estimate,
                reference,
                0.03,
                &format!("{edge:?}, {in_plane:?}, q = {q}"),
            );
        }
    }
}
