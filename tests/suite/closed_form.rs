//! The closed-form plate solution against the reference table of
//! docs/method.md and the invariants that make it a clamped plate.

use glam::{DVec2, DVec3};
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::map::region::{Boundary, Region};
use plate_sculpt::plate::{self, Material};

use crate::support::{self, M_BASE as M, TRIANGLE, polygon_map as polygon, relative_error};

/// E, μ, h, q, D as an exact fraction, m as an exact fraction, the table's D, the table's m.
type Row = (f64, f64, f64, f64, f64, f64, f64, f64);

const TABLE: [Row; 7] = [
    (
        10000.0,
        0.3,
        0.1,
        100.0,
        250.0 / 273.0,
        1.70625,
        0.915751,
        1.706250,
    ),
    (
        20000.0,
        0.3,
        0.1,
        100.0,
        500.0 / 273.0,
        0.853125,
        1.831502,
        0.853125,
    ),
    (
        10000.0,
        0.6,
        0.1,
        100.0,
        125.0 / 96.0,
        1.2,
        1.302083,
        1.200000,
    ),
    (
        10000.0,
        0.3,
        0.15,
        100.0,
        1125.0 / 364.0,
        91.0 / 180.0,
        3.090659,
        0.505556,
    ),
    (
        30000.0,
        0.3,
        0.1,
        50.0,
        250.0 / 91.0,
        0.284375,
        2.747253,
        0.284375,
    ),
    (
        30000.0,
        0.3,
        0.1,
        200.0,
        250.0 / 91.0,
        1.1375,
        2.747253,
        1.137500,
    ),
    (
        30000.0,
        0.3,
        0.1,
        -120.0,
        250.0 / 91.0,
        -0.6825,
        2.747253,
        -0.682500,
    ),
];

#[test]
fn rigidity_and_amplitude_match_every_row_of_the_table() {
    for (e, nu, h, q, d_exact, m_exact, d_table, m_table) in TABLE {
        let material = Material::new(e, nu, h).unwrap();
        let d = material.rigidity();
        let m = material.amplitude(DVec3::new(0.0, 0.0, q)).unwrap().z;
        assert!(
            relative_error(d, d_exact) <= 1e-12,
            "D({e}, {nu}, {h}) = {d}, exactly {d_exact}"
        );
        assert!(
            relative_error(m, m_exact) <= 1e-12,
            "m = {m}, exactly {m_exact}"
        );
        // The table rounds to six decimals.
        assert!((d - d_table).abs() <= 5e-7, "D = {d} vs table {d_table}");
        assert!((m - m_table).abs() <= 5e-7, "m = {m} vs table {m_table}");
    }
}

#[test]
fn poisson_ratio_0_6_is_accepted_but_flagged() {
    let material = Material::new(10000.0, 0.6, 0.1).unwrap();
    assert_eq!(material.warnings().len(), 1);
    assert!(Material::PAPER_BASE.warnings().is_empty());
}

fn ellipse(a: f64, b: f64, n: usize) -> RadialMap {
    let boundary = Boundary::new(support::ellipse((0.0, 0.0), (a, b), n)).unwrap();
    RadialMap::new(&Region::new(boundary).unwrap())
}

fn displacement(map: &RadialMap, x: DVec2, m: DVec3) -> DVec3 {
    plate::weight(map.rho(x)) * m
}

#[test]
fn centre_moves_by_exactly_m() {
    for map in [polygon(&TRIANGLE), ellipse(2.0, 1.0, 256)] {
        assert_eq!(displacement(&map, map.centre(), M), M);
    }
}

#[test]
fn boundary_does_not_move_and_leaves_with_zero_slope() {
    let map = polygon(&[
        (-2.0, -1.5),
        (2.0, -1.5),
        (1.0, 1.0),
        (0.0, 2.0),
        (-1.5, 0.5),
    ]);
    let o = map.centre();
    for k in 0..72 {
        let dir = DVec2::from_angle(k as f64 * 5f64.to_radians());
        // The boundary point on this ray: ρ is linear along it.
        let p = o + dir / map.rho(o + dir);
        assert!((map.rho(p) - 1.0).abs() < 1e-12);
        assert!(displacement(&map, p, M).length() < 1e-20);
        // Slope across the boundary by central differences shrinks with the
        // step (zero slope), while well inside it does not.
        let slope = |h: f64| {
            (displacement(&map, p - dir * h, M) - displacement(&map, p + dir * h, M)).z / (2.0 * h)
        };
        let (coarse, fine) = (slope(1e-2), slope(1e-3));
        assert!(
            fine.abs() < 1e-2 && fine.abs() < coarse.abs() / 5.0,
            "slope {coarse} then {fine}"
        );
        let mid = o + (p - o) * 0.5;
        let inside = (displacement(&map, mid - dir * 1e-3, M)
            - displacement(&map, mid + dir * 1e-3, M))
        .z / 2e-3;
        assert!(inside.abs() > 0.1, "the interior is not flat: {inside}");
    }
}

#[test]
fn displacement_is_linear_in_the_load() {
    let map = polygon(&TRIANGLE);
    let material = Material::PAPER_BASE;
    let q = DVec3::new(10.0, -20.0, 100.0);
    let m1 = material.amplitude(q).unwrap();
    let m2 = material.amplitude(2.5 * q).unwrap();
    let m3 = material.amplitude(-q).unwrap();
    for x in [
        DVec2::new(0.3, -0.2),
        DVec2::new(-1.0, -1.0),
        DVec2::new(0.0, 1.5),
    ] {
        let d1 = displacement(&map, x, m1);
        assert!((displacement(&map, x, m2) - 2.5 * d1).length() <= 1e-12 * d1.length());
        assert!((displacement(&map, x, m3) + d1).length() <= 1e-12 * d1.length());
    }
}

#[test]
fn ellipse_region_gives_the_exact_ellipse_plate() {
    // For an ellipse the radial map's ρ² is x²/a² + y²/b², so the closed
    // form is m (1 − x²/4 − y²)², the exact clamped elliptic plate shape.
    let map = ellipse(2.0, 1.0, 720);
    let m = DVec3::new(0.0, 0.0, 0.284375);
    let mut checked = 0;
    for i in -20..=20 {
        for j in -10..=10 {
            let (x, y) = (i as f64 * 0.1, j as f64 * 0.1);
            let s = 1.0 - x * x / 4.0 - y * y;
            if s <= 0.0 {
                continue;
            }
            let got = displacement(&map, DVec2::new(x, y), m).z;
            assert!(
                (got - m.z * s * s).abs() <= 1e-3 * m.z,
                "({x}, {y}): {got} vs {}",
                m.z * s * s
            );
            checked += 1;
        }
    }
    assert!(checked > 500);
}
