//! Large deflections against Way (1934) and the linear plate.

use super::*;
use crate::plate::exact::supported_solution;
use crate::plate::exact::test_meshes::disk;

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
        initial_height: None,
    }
}

/// Way (1934), clamped and held unit disk at q = 10: centre 0.105195, where
/// the linear plate gives q / (64 D) = 0.170625.
#[test]
fn ways_clamped_held_disk() {
    let mesh = disk(16);
    let solution = solve_large_deflection(&problem(&mesh, 10.0)).unwrap();
    let centre = solution.w[0];
    assert!((centre / 0.105_195 - 1.0).abs() < 0.01, "centre {centre}");
    assert_eq!(solution.steps.len(), 4);
    assert!(solution.newton_iterations() < 40);
    // The edge is held in the plane: stretching, not drawing in.
    let rim = mesh.positions.len() - 1;
    assert_eq!(solution.u[rim], DVec2::ZERO);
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
