//! What the suite's modules share: tolerance checks with messages that say
//! what was compared, the shapes they draw regions with, and the binary's
//! counting allocator.

// On wasm32 the native-only modules (the CLI, the renderer, proptest, the
// generated files) are not compiled, and some helpers only they use are idle.
#![cfg_attr(target_arch = "wasm32", allow(dead_code))]

pub mod alloc;

use glam::{DVec2, DVec3};
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::map::region::{Boundary, Region};
use plate_sculpt::scene::Scene;
use std::f64::consts::TAU;

/// |a − b| / |b|.
pub fn relative_error(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Asserts that `actual` is within `tolerance` of `expected`, relatively.
#[track_caller]
pub fn assert_relative(actual: f64, expected: f64, tolerance: f64, what: &str) {
    let error = relative_error(actual, expected);
    assert!(
        error <= tolerance,
        "{what}: {actual} vs {expected} (relative error {error:.3e} > {tolerance:.1e})"
    );
}

/// Equal to 6 significant digits, as the readouts show numbers.
pub fn six_digits(a: f64, b: f64) -> bool {
    (a - b).abs() <= 5e-6 * b.abs()
}

/// Chart points from pairs.
pub fn points(pairs: &[(f64, f64)]) -> Vec<DVec2> {
    pairs.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// A closed boundary through `pairs`.
pub fn boundary(pairs: &[(f64, f64)]) -> Boundary {
    Boundary::new(points(pairs)).unwrap()
}

/// The radial map of the polygon through `pairs`, centred at its area centroid.
pub fn polygon_map(pairs: &[(f64, f64)]) -> RadialMap {
    RadialMap::new(&Region::new(boundary(pairs)).unwrap())
}

/// `n` points of the ellipse with semi-axes `radii` round `centre`, the
/// first on the positive x side, counter-clockwise.
pub fn ellipse(centre: (f64, f64), radii: (f64, f64), n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            DVec2::new(centre.0 + radii.0 * t.cos(), centre.1 + radii.1 * t.sin())
        })
        .collect()
}

/// The paper's Figure 3 triangle on the plane, as (x, y) pairs.
pub const TRIANGLE: [(f64, f64); 3] = [(-2.0, -1.5), (2.0, -1.5), (0.0, 2.0)];

/// A U on the plane's chart, as (x, y) pairs: not star-shaped from its
/// centroid, so the radial map refuses it and the harmonic map takes it.
pub const U: [(f64, f64); 8] = [
    (-1.5, -1.5),
    (1.5, -1.5),
    (1.5, 1.5),
    (0.5, 1.5),
    (0.5, -0.5),
    (-0.5, -0.5),
    (-0.5, 1.5),
    (-1.5, 1.5),
];

/// The scene's vertex positions as bits, for comparisons that must be exact.
pub fn position_bits(scene: &Scene) -> Vec<[u32; 3]> {
    scene
        .mesh()
        .positions()
        .iter()
        .map(|p| p.to_array().map(f32::to_bits))
        .collect()
}

/// The base case's amplitude m along z (E 10000, μ 0.3, h 0.1, q 100).
pub const M_BASE: DVec3 = DVec3::new(0.0, 0.0, 1.70625);

/// A scene on `surface` at `resolution` with the chart boundary `boundary` closed.
pub fn closed_scene(surface: BuiltinSurface, resolution: u32, boundary: &[DVec2]) -> Scene {
    let mut scene = Scene::new(surface, resolution);
    for &p in boundary {
        scene.add_chart_point(p).unwrap();
    }
    scene.close().unwrap_or_else(|e| panic!("{surface:?}: {e}"));
    scene
}

/// `plate-sculpt deform ARGS --stats -`: the stats JSON, after asserting
/// that the command succeeded (its standard error in the message if not).
#[cfg(not(target_arch = "wasm32"))]
pub fn deform_stats<I, S>(args: I) -> serde_json::Value
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let args: Vec<std::ffi::OsString> = args.into_iter().map(|a| a.as_ref().into()).collect();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_plate-sculpt"))
        .arg("deform")
        .args(&args)
        .args(["--stats", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `n` points of a closed curve as `--boundary` takes them: `point(t)` for
/// t = 2πk/n.
pub fn boundary_loop(n: usize, point: impl Fn(f64) -> [f64; 3]) -> String {
    (0..n)
        .map(|k| {
            let [x, y, z] = point(std::f64::consts::TAU * k as f64 / n as f64);
            format!("{x},{y},{z}")
        })
        .collect::<Vec<_>>()
        .join(";")
}
