//! Large deflections against Way (1934) and the linear plate.

use super::*;
use crate::plate::exact::test_meshes::disk;
use crate::plate::exact::{BoundaryShape, supported_solution};

/// Way's plate: E 10000, h 0.1, μ 0.3 (D = 0.91575).
fn way() -> Material {
    Material::new(10_000.0, 0.3, 0.1).unwrap()
}

fn problem(mesh: &PlateMesh, load: f64) -> LargeDeflection<'_> {
    LargeDeflection {
        mesh,
        support: Support::clamped(),
        in_plane: InPlane::Held,
        material: way(),
        load,
        load_shape: None,
        initial_height: None,
    }
}

/// Way (1934), clamped and held unit disk at q = 10: centre 0.105195, where
/// the linear plate gives q / (64 D) = 0.170625; and our own shooting
/// solution of the axisymmetric equations.
#[test]
fn ways_clamped_held_disk() {
    let mesh = disk(16);
    let solution = solve_large_deflection(&problem(&mesh, 10.0)).unwrap();
    let centre = solution.w[0];
    assert!((centre / 0.105_195 - 1.0).abs() < 0.01, "centre {centre}");
    let shooting = axisymmetric_centre(10_000.0, 0.3, 0.1, 10.0);
    assert!(
        (centre / shooting - 1.0).abs() < 0.01,
        "centre {centre}, ODE {shooting}"
    );
    assert_eq!(solution.steps.len(), 4);
    assert!(solution.newton_iterations() < 40);
    // The edge is held in the plane: stretching, not drawing in.
    let rim = mesh.positions.len() - 1;
    assert_eq!(solution.u[rim], DVec2::ZERO);
}

/// On a mesh fine enough for a coarse guess (3169 vertices) Newton's method
/// starts at the full load from the coarse mesh's solution: one load step,
/// a few iterations, and still Way's centre and the shooting solution's.
#[test]
fn a_fine_mesh_starts_from_a_coarser_meshs_solution() {
    let mesh = disk(32);
    assert!(mesh.positions.len() >= coarse::FINE);
    let solution = solve_large_deflection(&problem(&mesh, 10.0)).unwrap();
    let centre = solution.w[0];
    assert!((centre / 0.105_195 - 1.0).abs() < 0.005, "centre {centre}");
    let shooting = axisymmetric_centre(10_000.0, 0.3, 0.1, 10.0);
    assert!(
        (centre / shooting - 1.0).abs() < 0.005,
        "centre {centre}, ODE {shooting}"
    );
    assert_eq!(solution.steps.len(), 1);
    assert_eq!(solution.steps[0].load_fraction, 1.0);
    assert!(solution.newton_iterations() <= 6, "{:?}", solution.steps);
    // A sliding edge: the coarse guess's rigid motion is taken out at the
    // pins, and the plate is softer than the held one.
    let mut sliding = problem(&mesh, 10.0);
    sliding.in_plane = InPlane::Sliding;
    let slid = solve_large_deflection(&sliding).unwrap();
    assert_eq!(slid.steps.len(), 1);
    assert!(slid.newton_iterations() <= 8, "{:?}", slid.steps);
    assert!(slid.w[0] > 1.05 * centre && slid.w[0] < 10.0 / (64.0 * way().rigidity()));
}

/// The simply supported, held disk (its rim read as the smooth circle)
/// against the shooting solution with `M_r = 0` at the rim: 0.13800 at
/// q = 10, where the linear plate gives (5 + μ) / (1 + μ) · q / (64 D) =
/// 0.6956. (On a 20k-vertex mesh of it the first load step, 1/8, used to
/// stall at a relative residual of 1.4e-9, its own rounding, and each
/// halving of the load only raised that floor against it, down to 1/2048.)
#[test]
fn a_simply_supported_held_disk_matches_its_shooting_solution() {
    let mesh = disk(16);
    let mut plate = problem(&mesh, 10.0);
    plate.support = Support::simply_supported(BoundaryShape::Smooth, 0.3);
    let solution = solve_large_deflection(&plate).unwrap();
    let centre = solution.w[0];
    let shooting = axisymmetric(10_000.0, 0.3, 0.1, 10.0, true);
    assert!((shooting / 0.138_00 - 1.0).abs() < 1e-4, "ODE {shooting}");
    assert!(
        (centre / shooting - 1.0).abs() < 0.01,
        "centre {centre}, ODE {shooting}"
    );
    let linear = (5.3 / 1.3) * 10.0 / (64.0 * way().rigidity());
    assert!(
        (axisymmetric(10_000.0, 0.3, 0.1, 1e-4, true) / 1e-4 / (linear / 10.0) - 1.0).abs() < 1e-5
    );
}

/// A small load is the linear plate's.
#[test]
fn small_loads_agree_with_the_linear_plate() {
    let mesh = disk(12);
    let q = 0.01;
    let large = solve_large_deflection(&problem(&mesh, q)).unwrap();
    let phi = supported_solution(&mesh, &Support::clamped()).unwrap().phi;
    let linear = q / way().rigidity() * phi[0];
    assert!((large.w[0] / linear - 1.0).abs() < 0.005);
    assert!((linear / (q / (64.0 * way().rigidity())) - 1.0).abs() < 0.02);
}

/// Marguerre with a tilted flat plate for w₀: the tilt is a rigid rotation
/// of the flat plate, so the deflection is the flat plate's and the
/// in-plane displacement differs by −w ∇w₀ (u + w ∇w₀ solves the flat
/// problem with the same held edge).
#[test]
fn a_tilted_initial_plane_changes_only_the_in_plane_field() {
    let mesh = disk(8);
    let tilt = DVec2::new(0.3, -0.2);
    let w0: Vec<f64> = mesh
        .positions
        .iter()
        .map(|p| tilt.dot(DVec2::new(p.x, p.y)))
        .collect();
    let flat = solve_large_deflection(&problem(&mesh, 10.0)).unwrap();
    let mut shell = problem(&mesh, 10.0);
    shell.initial_height = Some(&w0);
    let tilted = solve_large_deflection(&shell).unwrap();
    for v in 0..mesh.positions.len() {
        assert!((tilted.w[v] - flat.w[v]).abs() < 1e-7, "w at {v}");
        let shifted = tilted.u[v] + tilted.w[v] * tilt;
        assert!((shifted - flat.u[v]).length() < 1e-7, "u at {v}");
    }
}

/// A sliding edge cannot stretch the membrane as a held one does: the
/// plate is softer, and at the same load deflects more.
#[test]
fn a_sliding_edge_is_softer_than_a_held_one() {
    let mesh = disk(8);
    let held = solve_large_deflection(&problem(&mesh, 10.0)).unwrap();
    let mut sliding = problem(&mesh, 10.0);
    sliding.in_plane = InPlane::Sliding;
    let slid = solve_large_deflection(&sliding).unwrap();
    assert!(
        slid.w[0] > 1.05 * held.w[0],
        "{} vs {}",
        slid.w[0],
        held.w[0]
    );
    let linear = 10.0 / (64.0 * way().rigidity());
    assert!(slid.w[0] < linear);
}

/// The progress callback sees every iteration and can stop the solve.
#[test]
fn progress_reports_and_cancels() {
    let mesh = disk(6);
    let mut seen = Vec::new();
    let result =
        solve_large_deflection_with(&problem(&mesh, 10.0), &NewtonOptions::default(), &mut |p| {
            seen.push(*p);
            seen.len() < 3
        });
    assert_eq!(result, Err(LargeError::Cancelled(0.125)));
    assert_eq!(seen.len(), 3);
    assert!(seen[1].residual < seen[0].residual);
}

/// Where a coarser mesh gives the first guess, its iterations are reported
/// first, and a cancel there stops the whole solve.
#[test]
fn a_cancel_during_the_coarse_guess_stops_the_solve() {
    let mesh = disk(32);
    let mut seen = Vec::new();
    let result =
        solve_large_deflection_with(&problem(&mesh, 10.0), &NewtonOptions::default(), &mut |p| {
            seen.push(*p);
            false
        });
    assert_eq!(result, Err(LargeError::Cancelled(0.125)));
    assert_eq!(seen.len(), 1);
    assert_eq!(seen[0].iteration, 1);
}

/// The axisymmetric von Kármán equations of a clamped, held disk of radius
/// 1 (Timoshenko & Woinowsky-Krieger §97), with θ = w', ψ = Δw,
/// T = (r² N_r)' / r:
/// `D ψ' = N_r θ + q r / 2`, `θ' = ψ − θ / r`, `N_r' = (T − 2 N_r) / r`,
/// `T' = −E h θ² / (2 r)`; at the rim θ = 0 and the hoop strain vanishes,
/// `N_θ − μ N_r = T − (1 + μ) N_r = 0`. Shooting on (θ'(0), N_r(0)) with
/// RK4; returns the centre deflection `−∫₀¹ θ dr`.
fn axisymmetric_centre(e: f64, mu: f64, h: f64, q: f64) -> f64 {
    axisymmetric(e, mu, h, q, false)
}

/// [`axisymmetric_centre`], or with `simply_supported` the simply supported
/// held disk: at the rim `M_r = −D (θ' + μ θ / r) = 0`, that is
/// `ψ − (1 − μ) θ = 0`, in place of θ = 0. Its shooting is continued in the
/// load from the linear plate's curvature at a ten-thousandth of q.
fn axisymmetric(e: f64, mu: f64, h: f64, q: f64, simply_supported: bool) -> f64 {
    let d = e * h * h * h / (12.0 * (1.0 - mu * mu));
    let steps = 4000;
    let shoot = |a: f64, n0: f64, q: f64| -> ([f64; 2], f64) {
        // y = [θ, ψ, N, T, ∫θ]; start just off the axis from the series.
        let r0 = 1e-6;
        let mut y = [a * r0, 2.0 * a, n0, 2.0 * n0, 0.5 * a * r0 * r0];
        let f = |r: f64, y: &[f64; 5]| {
            [
                y[1] - y[0] / r,
                (y[2] * y[0] + q * r / 2.0) / d,
                (y[3] - 2.0 * y[2]) / r,
                -e * h * y[0] * y[0] / (2.0 * r),
                y[0],
            ]
        };
        let dr = (1.0 - r0) / steps as f64;
        let mut r = r0;
        for _ in 0..steps {
            let add = |y: &[f64; 5], k: &[f64; 5], s: f64| {
                let mut out = *y;
                for i in 0..5 {
                    out[i] += s * k[i];
                }
                out
            };
            let k1 = f(r, &y);
            let k2 = f(r + dr / 2.0, &add(&y, &k1, dr / 2.0));
            let k3 = f(r + dr / 2.0, &add(&y, &k2, dr / 2.0));
            let k4 = f(r + dr, &add(&y, &k3, dr));
            for i in 0..5 {
                y[i] += dr / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            r += dr;
        }
        let bending = if simply_supported {
            y[1] - (1.0 - mu) * y[0]
        } else {
            y[0]
        };
        ([bending, y[3] - (1.0 + mu) * y[2]], -y[4])
    };
    // The linear plate's w''(0): −4 q / (64 D) clamped, −2 (1 + k) q /
    // (64 D) simply supported with k = (5 + μ) / (1 + μ).
    let (loads, curvature) = if simply_supported {
        (24, -2.0 * (1.0 + (5.0 + mu) / (1.0 + mu)))
    } else {
        (0, -4.0)
    };
    let first = q * 1e-4f64.powf(f64::from(u8::from(loads > 0)));
    let (mut a, mut n0) = (curvature * first / (64.0 * d), 0.0);
    for t in 0..=loads {
        let load = if loads == 0 {
            q
        } else {
            first * (q / first).powf(f64::from(t) / f64::from(loads))
        };
        // Newton on the two rim conditions.
        for _ in 0..50 {
            let (r, _) = shoot(a, n0, load);
            let (da, dn) = (1e-7 * a.abs().max(1e-3), 1e-7 * n0.abs().max(1e-3));
            let (ra, _) = shoot(a + da, n0, load);
            let (rn, _) = shoot(a, n0 + dn, load);
            let j = [
                [(ra[0] - r[0]) / da, (rn[0] - r[0]) / dn],
                [(ra[1] - r[1]) / da, (rn[1] - r[1]) / dn],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let step_a = (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            let step_n = (j[0][0] * r[1] - j[1][0] * r[0]) / det;
            a -= step_a;
            n0 -= step_n;
            if step_a.abs() < 1e-12 * a.abs() && step_n.abs() < 1e-12 * n0.abs().max(1.0) {
                break;
            }
        }
    }
    shoot(a, n0, q).1
}

/// The shooting solution reproduces Way's number, so the mesh is checked
/// against two independent references.
#[test]
fn the_axisymmetric_equations_give_ways_centre() {
    let centre = axisymmetric_centre(10_000.0, 0.3, 0.1, 10.0);
    assert!((centre / 0.105_195 - 1.0).abs() < 2e-3, "centre {centre}");
    let linear = axisymmetric_centre(10_000.0, 0.3, 0.1, 1e-4) / 1e-4;
    assert!((linear / (1.0 / (64.0 * way().rigidity())) - 1.0).abs() < 1e-6);
}
