//! The exact clamped-plate solver against closed forms and reference
//! maxima, its convergence order, symmetry, boundary behaviour, curved
//! surfaces and its refusals of bad meshes.
//!
//! The default resolution is [`VERTICES`] = 20 000 mesh vertices (about
//! 19 500 unknowns): the table's rows come within 0.1 % there, well inside
//! the 0.5 % asked, and a solve takes a fraction of a second even in debug.

#![cfg(feature = "solver")]

use crate::support::{self, points};
use glam::{DVec2, DVec3};
use plate_sculpt::geometry::triangulate::{ChartMesh, area_centroid};
use plate_sculpt::plate::Material;
use plate_sculpt::plate::estimate;
use plate_sculpt::plate::exact::{
    ExactError, ExactSolution, PlateMesh, SolveOptions, Stage, unit_load_solution,
    unit_load_solution_with,
};
use plate_sculpt::solve::{flat_plate_mesh, plate_mesh};
use std::collections::HashMap;
use std::f64::consts::TAU;

/// Mesh vertices of the default solve resolution.
const VERTICES: usize = 20_000;

/// The paper's base material: D = 0.915751.
fn base() -> Material {
    Material::PAPER_BASE
}

/// `n` points of the ellipse with semi-axes `a`, `b` round the origin.
fn ellipse(a: f64, b: f64, n: usize) -> Vec<DVec2> {
    support::ellipse((0.0, 0.0), (a, b), n)
}

/// Circumradius 1, centred at the origin, a vertex up.
fn equilateral() -> Vec<DVec2> {
    (0..3)
        .map(|k| {
            let t = TAU / 4.0 + TAU * k as f64 / 3.0;
            DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

fn right_triangle() -> Vec<DVec2> {
    points(&[(0.0, 0.0), (2.0, 0.0), (0.0, 2.0)])
}

fn unit_square() -> Vec<DVec2> {
    points(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
}

struct Solved {
    chart: ChartMesh,
    mesh: PlateMesh,
    solution: ExactSolution,
}

fn solve_flat(polygon: &[DVec2], vertices: usize) -> Solved {
    let chart = ChartMesh::with_vertices(polygon, vertices).expect("meshable polygon");
    let mesh = flat_plate_mesh(&chart);
    let solution = unit_load_solution(&mesh).expect("solvable plate");
    Solved {
        chart,
        mesh,
        solution,
    }
}

fn solve_spacing(polygon: &[DVec2], spacing: f64) -> Solved {
    let chart = ChartMesh::new(polygon, spacing).expect("meshable polygon");
    let mesh = flat_plate_mesh(&chart);
    let solution = unit_load_solution(&mesh).expect("solvable plate");
    Solved {
        chart,
        mesh,
        solution,
    }
}

/// The largest deflection (refined) and where, for load q on `material`.
fn max_deflection(s: &Solved, q: f64, material: Material) -> (f64, DVec2) {
    let peak = s.solution.refined_max(&s.mesh).expect("a maximum");
    (
        q / material.rigidity() * peak.value,
        peak.position.truncate(),
    )
}

/// One row of the reference table.
struct Row {
    name: &'static str,
    polygon: Vec<DVec2>,
    material: Material,
    q: f64,
    exact: f64,
    at: DVec2,
}

#[test]
fn reference_maxima_within_half_a_percent() {
    let thick = Material::new(30_000.0, 0.3, 0.1).unwrap();
    let (a, b): (f64, f64) = (2.0, 1.0);
    let ellipse_exact =
        200.0 / (thick.rigidity() * (24.0 / a.powi(4) + 16.0 / (a * a * b * b) + 24.0 / b.powi(4)));
    // Region, material, load, reference maximum, where it is.
    let row = |name, polygon, material, q, exact, at| Row {
        name,
        polygon,
        material,
        q,
        exact,
        at,
    };
    let rows = [
        row(
            "unit disk",
            ellipse(1.0, 1.0, 2048),
            base(),
            100.0,
            1.70625,
            DVec2::ZERO,
        ),
        row(
            "disk r = 2",
            ellipse(2.0, 2.0, 2048),
            base(),
            100.0,
            27.3,
            DVec2::ZERO,
        ),
        row(
            "ellipse 2 × 1",
            ellipse(a, b, 2048),
            thick,
            200.0,
            ellipse_exact,
            DVec2::ZERO,
        ),
        row(
            "equilateral",
            equilateral(),
            base(),
            100.0,
            0.164781,
            DVec2::ZERO,
        ),
        row(
            "right triangle",
            right_triangle(),
            base(),
            100.0,
            0.324805,
            DVec2::splat(0.604),
        ),
    ];
    for Row {
        name,
        polygon,
        material,
        q,
        exact,
        at,
    } in rows
    {
        let s = solve_flat(&polygon, VERTICES);
        let (w, position) = max_deflection(&s, q, material);
        let error = w / exact - 1.0;
        println!(
            "{name}: {} unknowns, max {w:.6} vs {exact:.6} ({:+.3} %) at {position:.4}",
            s.solution.stats.unknowns,
            100.0 * error
        );
        assert!(error.abs() < 0.005, "{name}: {w} vs {exact}");
        // Half a percent in value; the position within about a spacing.
        assert!(
            position.distance(at) < 0.01 + s.chart.spacing,
            "{name}: at {position}"
        );
    }
}

#[test]
fn right_triangle_peaks_off_its_centroid() {
    let s = solve_flat(&right_triangle(), VERTICES);
    let peak = s.solution.refined_max(&s.mesh).unwrap();
    let at = peak.position.truncate();
    assert!(at.distance(DVec2::splat(0.604)) < 0.005, "{at}");
    // Symmetric about y = x, and a measurable way from (2/3, 2/3).
    assert!((at.x - at.y).abs() < 0.005, "{at}");
    let centroid = DVec2::splat(2.0 / 3.0);
    assert!(at.distance(centroid) > 0.05);
    let at_centroid = s
        .chart
        .locator()
        .interpolate(&s.solution.phi, centroid)
        .unwrap();
    assert!(
        at_centroid < peak.value * (1.0 - 5e-3),
        "{at_centroid} {}",
        peak.value
    );
}

/// The error of the unit square's centre φ against the series value
/// 1.26532e-3 (q = D = 1) for spacings h, h/2, h/4: second order.
#[test]
fn second_order_convergence() {
    let square_exact = 1.26532e-3;
    let disk_exact = 1.0 / 64.0;
    for (name, polygon, exact, h) in [
        ("square", unit_square(), square_exact, 1.0 / 16.0),
        ("disk", ellipse(1.0, 1.0, 2048), disk_exact, 1.0 / 8.0),
    ] {
        let errors: Vec<f64> = (0..4)
            .map(|k| {
                let s = solve_spacing(&polygon, h / 2f64.powi(k));
                let peak = s.solution.vertex_max(&s.mesh).unwrap();
                (peak.value / exact - 1.0).abs()
            })
            .collect();
        let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
        let shown: Vec<String> = errors.iter().map(|e| format!("{e:.3e}")).collect();
        println!("{name}: errors {shown:?}, orders {orders:.2?}");
        let overall = (errors[0] / errors[3]).log2() / 3.0;
        assert!(overall > 1.7, "{name}: order {overall}");
        assert!(orders.iter().all(|&p| p > 1.5), "{name}: orders {orders:?}");
    }
}

#[test]
fn symmetric_region_gives_mirror_symmetric_values() {
    let square = points(&[(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]);
    let s = solve_flat(&square, 8_000);
    let key = |p: DVec2| ((p.x * 1e9).round() as i64, (p.y * 1e9).round() as i64);
    let index: HashMap<(i64, i64), usize> = s
        .chart
        .points
        .iter()
        .enumerate()
        .map(|(i, &p)| (key(p), i))
        .collect();
    let phi = &s.solution.phi;
    let max = phi.iter().copied().fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for (i, &p) in s.chart.points.iter().enumerate() {
        for mirror in [DVec2::new(-p.x, p.y), DVec2::new(p.x, -p.y), -p] {
            let j = *index.get(&key(mirror)).expect("the point set is symmetric");
            worst = worst.max((phi[i] - phi[j]).abs());
        }
    }
    println!("largest mirror mismatch {:.2e} of the maximum", worst / max);
    // Delaunay ties (four points on a circle) may be split either way, which
    // changes the mesh but not the answer beyond its discretisation error.
    assert!(worst < 1e-3 * max, "{worst} vs {max}");
}

/// φ is 0 on the boundary, and its one-sided slope from each boundary vertex
/// to its inner neighbours shrinks like h (∂φ/∂n = 0 weakly).
#[test]
fn clamped_boundary_value_and_slope() {
    let slope = |h: f64| {
        let s = solve_spacing(&ellipse(1.0, 1.0, 2048), h);
        let mask = s.chart.boundary_mask();
        for &b in &s.chart.boundary {
            assert_eq!(s.solution.phi[b as usize], 0.0);
        }
        let mut steepest: f64 = 0.0;
        for t in &s.chart.triangles {
            for &b in t.iter().filter(|&&v| mask[v as usize]) {
                for &i in t.iter().filter(|&&v| !mask[v as usize]) {
                    let d = s.chart.points[i as usize].distance(s.chart.points[b as usize]);
                    steepest = steepest.max(s.solution.phi[i as usize] / d);
                }
            }
        }
        steepest
    };
    let (coarse, fine) = (slope(0.04), slope(0.02));
    // The interior's slope scale is φ_max / a = 1/64.
    println!(
        "boundary slopes {coarse:.3e}, {fine:.3e} (interior scale {:.3e})",
        1.0 / 64.0
    );
    assert!(fine < 0.6 * coarse, "{coarse} {fine}");
    assert!(fine < 0.15 / 64.0, "{fine}");
}

#[test]
fn deflection_is_linear_in_the_load_and_scales_with_size() {
    let s = solve_spacing(&ellipse(1.0, 1.0, 512), 0.05);
    let d = base().rigidity();
    let (w1, w2, w3) = (
        s.solution.deflection(30.0, d),
        s.solution.deflection(70.0, d),
        s.solution.deflection(100.0, d),
    );
    for k in 0..w1.len() {
        assert!((w1[k] + w2[k] - w3[k]).abs() <= 1e-12 * w3[k].abs().max(1e-300));
    }
    // Δ²φ = 1 on a region twice the size: φ(2x) = 16 φ(x).
    let big: Vec<DVec2> = ellipse(1.0, 1.0, 512).iter().map(|&p| 2.0 * p).collect();
    let t = solve_spacing(&big, 0.1);
    let (small, large) = (
        s.solution.vertex_max(&s.mesh).unwrap().value,
        t.solution.vertex_max(&t.mesh).unwrap().value,
    );
    assert!(
        (large / (16.0 * small) - 1.0).abs() < 1e-9,
        "{large} {small}"
    );
}

#[test]
fn disk_matches_the_closed_form_for_several_materials() {
    let s = solve_flat(&ellipse(1.0, 1.0, 2048), VERTICES);
    for (e, nu, h, q) in [
        (10_000.0, 0.3, 0.1, 100.0),
        (30_000.0, 0.0, 0.05, 20.0),
        (2e5, 0.45, 0.2, -500.0),
    ] {
        let material = Material::new(e, nu, h).unwrap();
        let m = material.amplitude(DVec3::new(0.0, 0.0, q)).unwrap().z;
        let w = s.solution.deflection(q, material.rigidity());
        let worst = s
            .chart
            .points
            .iter()
            .zip(&w)
            .map(|(p, w)| (w - m * (1.0 - p.length_squared()).powi(2)).abs())
            .fold(0.0, f64::max);
        println!(
            "E {e}, μ {nu}, h {h}, q {q}: worst error {:.3e} of m",
            worst / m.abs()
        );
        assert!(worst < 5e-3 * m.abs(), "{worst} vs {m}");
    }
}

/// A disk of chart radius 1 lifted onto a sphere of radius ρ (vertical
/// projection, a spherical cap): the Laplace–Beltrami solve is finite and
/// positive inside, and tends to the flat answer like 1/ρ².
#[test]
fn spherical_cap_tends_to_the_flat_plate() {
    let chart = ChartMesh::new(&ellipse(1.0, 1.0, 1024), 0.04).unwrap();
    let solve = |rho: f64| {
        let mesh = plate_mesh(&chart, |p| {
            p.extend((rho * rho - p.length_squared()).sqrt() - rho)
        });
        let solution = unit_load_solution(&mesh).unwrap();
        let mask = chart.boundary_mask();
        for (v, &phi) in solution.phi.iter().enumerate() {
            assert!(phi.is_finite());
            assert!(mask[v] || phi > 0.0, "vertex {v}: {phi}");
        }
        solution.vertex_max(&mesh).unwrap().value
    };
    let flat = unit_load_solution(&flat_plate_mesh(&chart))
        .unwrap()
        .vertex_max(&flat_plate_mesh(&chart))
        .unwrap()
        .value;
    let (near, far) = (solve(4.0) / flat - 1.0, solve(8.0) / flat - 1.0);
    println!(
        "cap vs flat: ρ = 4 {near:+.3e}, ρ = 8 {far:+.3e}, ratio {:.2}",
        near / far
    );
    assert!(near.abs() > 1e-3, "curvature must show: {near}");
    let ratio = near / far;
    assert!((3.0..5.0).contains(&ratio), "1/ρ² decay: ratio {ratio}");
}

#[test]
fn estimate_against_the_solver() {
    let m = base().amplitude(DVec3::new(0.0, 0.0, 100.0)).unwrap().z;
    let check = |name: &str, polygon: &[DVec2], exact: f64, expected: f64| {
        let est = estimate::estimated_max(polygon, area_centroid(polygon), m).unwrap();
        let ratio = est / exact;
        println!("{name}: estimate {est:.5}, exact {exact:.5}, ratio {ratio:.3}");
        assert!(
            (ratio - expected).abs() < 0.01,
            "{name}: {ratio} vs {expected}"
        );
    };
    check("disk", &ellipse(1.0, 1.0, 4096), 1.70625, 1.0);
    let thick = Material::new(30_000.0, 0.3, 0.1).unwrap();
    let m_thick = thick.amplitude(DVec3::new(0.0, 0.0, 200.0)).unwrap().z;
    let est = estimate::estimated_max(&ellipse(2.0, 1.0, 4096), DVec2::ZERO, m_thick).unwrap();
    assert!((est / 2.46779 - 1.0).abs() < 1e-4, "{est}");
    check("equilateral", &equilateral(), 0.164781, 1.164);
    check("right triangle", &right_triangle(), 0.324805, 0.94);
    // Shapes without a reference value: against this solver.
    let solved = |polygon: &[DVec2]| max_deflection(&solve_flat(polygon, 12_000), 100.0, base()).0;
    let l_shape = points(&[
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 2.0),
    ]);
    let trapezoid = points(&[(-1.0, 0.0), (1.0, 0.0), (0.4, 1.0), (-0.4, 1.0)]);
    let star: Vec<DVec2> = (0..10)
        .map(|k| {
            let t = TAU / 4.0 + TAU * k as f64 / 10.0;
            let r = if k % 2 == 0 { 1.0 } else { 0.5 };
            DVec2::new(r * t.cos(), r * t.sin())
        })
        .collect();
    for (name, polygon) in [("L", l_shape), ("trapezoid", trapezoid), ("star", star)] {
        let exact = solved(&polygon);
        let est = estimate::estimated_max(&polygon, area_centroid(&polygon), m).unwrap();
        println!(
            "{name}: estimate {est:.5}, solver {exact:.5}, ratio {:.3}, convex {}",
            est / exact,
            estimate::is_convex(&polygon)
        );
        assert!(est.is_finite() && est > 0.0);
    }
}

fn two_triangles() -> PlateMesh {
    PlateMesh {
        positions: vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::Y,
            DVec3::new(0.5, 0.5, 0.0),
        ],
        triangles: vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        fixed: vec![true, true, true, true, false],
    }
}

#[test]
fn bad_meshes_are_errors_not_panics() {
    let good = two_triangles();
    assert!(unit_load_solution(&good).unwrap().phi[4] > 0.0);

    let mut nan = good.clone();
    nan.positions[2].y = f64::NAN;
    assert_eq!(
        unit_load_solution(&nan),
        Err(ExactError::NotFinite { vertex: 2 })
    );

    let mut out_of_range = good.clone();
    out_of_range.triangles[1][2] = 9;
    assert_eq!(
        unit_load_solution(&out_of_range),
        Err(ExactError::IndexOutOfRange { triangle: 1 })
    );

    let mut repeated = good.clone();
    repeated.triangles[0] = [0, 0, 4];
    assert_eq!(
        unit_load_solution(&repeated),
        Err(ExactError::RepeatedVertex { triangle: 0 })
    );

    let mut flags = good.clone();
    flags.fixed.pop();
    assert!(matches!(
        unit_load_solution(&flags),
        Err(ExactError::FixedLength { .. })
    ));

    let mut all_fixed = good.clone();
    all_fixed.fixed[4] = true;
    assert_eq!(
        unit_load_solution(&all_fixed),
        Err(ExactError::NoFreeVertex)
    );

    // A fin: a third triangle on the edge 0–4.
    let mut fin = good.clone();
    fin.positions.push(DVec3::new(0.3, 0.2, 1.0));
    fin.fixed.push(true);
    fin.triangles.push([0, 4, 5]);
    assert_eq!(
        unit_load_solution(&fin),
        Err(ExactError::NonManifoldEdge {
            a: 0,
            b: 4,
            triangles: 3
        })
    );

    // A second fan, free all round: it floats.
    let mut floating = good.clone();
    let offset = DVec3::new(5.0, 0.0, 0.0);
    floating
        .positions
        .extend(good.positions.iter().map(|&p| p + offset));
    floating.fixed.extend([false; 5]);
    floating
        .triangles
        .extend(good.triangles.iter().map(|t| t.map(|i| i + 5)));
    assert!(matches!(
        unit_load_solution(&floating),
        Err(ExactError::Floating { .. })
    ));

    let error = unit_load_solution(&fin).unwrap_err().to_string();
    assert!(error.contains("not a surface"), "{error}");
}

#[test]
fn zero_area_triangles_are_skipped() {
    // A sliver with three collinear corners inside the fan: its cotangents
    // would be infinite.
    let mut mesh = two_triangles();
    mesh.positions.push(DVec3::new(0.75, 0.75, 0.0));
    mesh.fixed.push(false);
    mesh.triangles[1] = [1, 2, 5];
    mesh.triangles.push([1, 5, 4]);
    mesh.triangles.push([4, 5, 2]); // collinear: 4, 5, 2 on y = x
    let solution = unit_load_solution(&mesh).unwrap();
    assert_eq!(solution.stats.skipped_triangles, 1);
    assert!(solution.phi.iter().all(|p| p.is_finite()));
    assert!(solution.phi[4] > 0.0 && solution.phi[5] > 0.0);
}

#[test]
fn progress_reports_each_stage_and_can_cancel() {
    let mesh = two_triangles();
    let mut seen = Vec::new();
    unit_load_solution_with(&mesh, &SolveOptions::default(), &mut |s| {
        seen.push(s);
        true
    })
    .unwrap();
    assert_eq!(
        seen,
        [Stage::Assemble, Stage::Analyse, Stage::Factor, Stage::Solve]
    );
    let cancelled =
        unit_load_solution_with(&mesh, &SolveOptions::default(), &mut |s| s != Stage::Factor);
    assert_eq!(cancelled, Err(ExactError::Cancelled(Stage::Factor)));
}

/// The cotangent Laplacian's rows sum to 0, and at inner vertices of a flat
/// mesh it is exact on linear functions; the masses add up to the area.
#[test]
fn operators_are_consistent() {
    let chart = ChartMesh::new(&ellipse(1.0, 1.0, 256), 0.1).unwrap();
    let mesh = flat_plate_mesh(&chart);
    let ops = plate_sculpt::plate::exact::operators(&mesh, Default::default()).unwrap();
    let mask = chart.boundary_mask();
    let ones = vec![1.0; chart.points.len()];
    let linear: Vec<f64> = chart.points.iter().map(|p| 3.0 * p.x - 2.0 * p.y).collect();
    let (l1, lx) = (ops.laplacian.mul_vec(&ones), ops.laplacian.mul_vec(&linear));
    for v in 0..chart.points.len() {
        assert!(l1[v].abs() < 1e-12);
        assert!(mask[v] || lx[v].abs() < 1e-12, "vertex {v}: {}", lx[v]);
    }
    let area: f64 = ops.mass.iter().sum();
    let polygon_area = chart
        .boundary
        .iter()
        .zip(chart.boundary.iter().cycle().skip(1))
        .map(|(&a, &b)| chart.points[a as usize].perp_dot(chart.points[b as usize]) / 2.0)
        .sum::<f64>();
    assert!((area - polygon_area).abs() < 1e-12, "{area} {polygon_area}");
}
