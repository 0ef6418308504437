//! Edge conditions, moments and large deflections from the command line
//! as a user runs it, against the plate tables (μ = 0.3, D = E h³ / (12 (1
//! − μ²))): the simply supported closed form, Roark's and Timoshenko &
//! Woinowsky-Krieger's maxima and moments, Way's large-deflection disk;
//! and the links that carry the new settings.
#![cfg(all(not(target_arch = "wasm32"), feature = "solver"))]

use crate::support::{self, assert_relative};
use plate_sculpt::scene::spec::SceneSpec;

const MU: f64 = 0.3;

/// D of E 10000, h 0.1, μ 0.3 (the defaults).
fn rigidity(e: f64, h: f64) -> f64 {
    e * h.powi(3) / (12.0 * (1.0 - MU * MU))
}

/// The CLI's stats on a coarse display grid (the solves have their own mesh).
fn deform(args: &[&str]) -> serde_json::Value {
    support::deform_stats(["--resolution", "32"].iter().chain(args))
}

fn number(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The unit circle as `n` boundary points: a smooth curve.
fn circle(n: usize) -> String {
    support::boundary_loop(n, |t| [t.cos(), t.sin(), 0.0])
}

const SQUARE: &str = "-0.5,-0.5,0;0.5,-0.5,0;0.5,0.5,0;-0.5,0.5,0";

#[test]
fn the_papers_formula_simply_supported_is_the_closed_form() {
    let stats = deform(&[
        "--boundary",
        &circle(64),
        "--edge",
        "simply-supported",
        "--query",
        "0,0,0",
    ]);
    let m = 100.0 / (64.0 * rigidity(1e4, 0.1));
    let centre = number(&stats["query"][0]["displacement"][2]);
    assert_relative(centre, m * (5.0 + MU) / (1.0 + MU), 1e-9, "centre");
    // And clamped (the default) it is m itself.
    let stats = deform(&["--boundary", &circle(64), "--query", "0,0,0"]);
    assert_relative(
        number(&stats["query"][0]["displacement"][2]),
        m,
        1e-9,
        "clamped centre",
    );
}

#[test]
fn the_exact_disk_matches_roark_for_both_edges() {
    let (q, d) = (100.0, rigidity(1e4, 0.1));
    let args = |edge: &'static str| {
        [
            "--boundary".to_string(),
            circle(128),
            "--model".into(),
            "exact".into(),
            "--compare".into(),
            "--solve-vertices".into(),
            "3000".into(),
            "--edge".into(),
            edge.into(),
        ]
    };
    let run = |edge| {
        let a = args(edge);
        deform(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let ss = run("simply-supported");
    let exact = &ss["exact"];
    assert_eq!(exact["edge"], "simply-supported");
    assert_relative(
        number(&exact["centre"]),
        (5.0 + MU) * q / (64.0 * (1.0 + MU) * d),
        0.01,
        "SS disk centre",
    );
    // Roark 11.11 10a: the centre moment (3 + μ) q a² / 16 is the largest.
    assert_relative(
        number(&exact["moment_max"]),
        (3.0 + MU) * q / 16.0,
        0.03,
        "SS disk centre moment",
    );
    assert_relative(
        number(&exact["stress_max"]),
        6.0 * (3.0 + MU) * q / 16.0 / 0.01,
        0.03,
        "SS disk stress",
    );
    let clamped = run("clamped");
    let exact = &clamped["exact"];
    assert_eq!(exact["edge"], "clamped");
    assert_relative(
        number(&exact["centre"]),
        q / (64.0 * d),
        0.01,
        "clamped centre",
    );
    // The clamped disk's largest moment is the edge's −q a² / 8.
    assert_relative(
        number(&exact["moment_max"]),
        -q / 8.0,
        0.03,
        "clamped disk edge moment",
    );
}

#[test]
fn the_exact_square_matches_the_plate_tables() {
    let (q, d) = (100.0, rigidity(1e4, 0.1));
    let run = |edge: &str| {
        deform(&[
            "--boundary",
            SQUARE,
            "--model",
            "exact",
            "--compare",
            "--solve-vertices",
            "4000",
            "--edge",
            edge,
        ])
    };
    // Timoshenko & Woinowsky-Krieger, Tables 8 and 35 (b/a = 1).
    let ss = run("simply-supported");
    assert_relative(
        number(&ss["exact"]["max"]),
        0.004_062_4 * q / d,
        0.01,
        "SS square w_max",
    );
    assert_relative(
        number(&ss["exact"]["moment_max"]),
        0.0479 * q,
        0.03,
        "SS square centre moment",
    );
    let clamped = run("clamped");
    assert_relative(
        number(&clamped["exact"]["max"]),
        0.001_265_3 * q / d,
        0.01,
        "clamped square w_max",
    );
    // The largest: the edge's middle, −0.0513 q a².
    assert_relative(
        number(&clamped["exact"]["moment_max"]).abs(),
        0.0513 * q,
        0.03,
        "clamped square edge moment",
    );
}

#[test]
fn ways_large_deflection_disk() {
    let stats = deform(&[
        "--boundary",
        &circle(96),
        "--model",
        "large",
        "--force",
        "0,0,10",
        "--solve-vertices",
        "1200",
    ]);
    let large = &stats["large"];
    // Way (1934), clamped and held: w/h = 1.05195; the linear plate 1.70625.
    assert_relative(number(&large["max"]), 0.105_195, 0.01, "large max");
    assert_relative(
        number(&large["linear_ratio"]),
        0.170_625 / 0.105_195,
        0.015,
        "linear over large",
    );
    assert_relative(number(&large["w_over_h"]), 1.051_95, 0.01, "w/h");
    assert!(number(&large["newton_steps"]) >= 4.0);
    assert!(number(&large["membrane_max"]) > 0.0);
    assert_relative(number(&stats["w_over_h"]), 1.051_95, 0.02, "shown w/h");
    assert_eq!(stats["model"], "large");
    assert!(stats["validity"].is_null(), "{}", stats["validity"]);
}

#[test]
fn a_small_load_gives_the_linear_plate_and_no_validity_note() {
    let stats = deform(&[
        "--boundary",
        &circle(96),
        "--model",
        "large",
        "--force",
        "0,0,0.01",
        "--solve-vertices",
        "1200",
    ]);
    assert_relative(
        number(&stats["large"]["max"]),
        number(&stats["exact"]["max"]),
        5e-3,
        "large vs linear at q = 0.01",
    );
    assert_relative(number(&stats["large"]["linear_ratio"]), 1.0, 5e-3, "ratio");
    // Its own moments too: the linear plate's bending stress in the limit.
    assert_relative(
        number(&stats["large"]["stress_max"]),
        number(&stats["exact"]["stress_max"]),
        0.01,
        "large vs linear bending stress at q = 0.01",
    );
    // The paper's formula at the paper's settings: w/h = 17, far outside.
    let paper = deform(&["--boundary", &circle(64)]);
    assert!(number(&paper["w_over_h"]) > 17.0);
    let note = paper["validity"].as_str().unwrap();
    assert!(note.contains("beyond small-deflection theory"), "{note}");
}

#[test]
fn links_carry_the_edge_the_in_plane_edge_and_the_large_model() {
    let hash = "surface=plane&res=16&model=large&edge=simply-supported&inplane=sliding";
    let (spec, warnings) = SceneSpec::from_link(hash).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    let s = spec.settings;
    assert_eq!(s.edge, plate_sculpt::plate::Edge::SimplySupported);
    assert_eq!(s.in_plane, plate_sculpt::plate::InPlane::Sliding);
    assert_eq!(s.model, plate_sculpt::scene::Model::Large);
    let again = spec.to_link();
    assert!(
        again.contains("model=large&edge=simply-supported&inplane=sliding"),
        "{again}"
    );
    assert_eq!(SceneSpec::from_link(&again).unwrap().0, spec);
    // Absent means clamped and held, and such a link writes neither.
    let (old, _) = SceneSpec::from_link("surface=plane&res=16&model=exact").unwrap();
    assert_eq!(old.settings.edge, plate_sculpt::plate::Edge::Clamped);
    assert_eq!(old.settings.in_plane, plate_sculpt::plate::InPlane::Held);
    assert_eq!(old.to_link(), "surface=plane&res=16&model=exact");
    assert!(
        SceneSpec::from_link("edge=pinned").is_err() || {
            let (_, w) = SceneSpec::from_link("edge=pinned").unwrap();
            !w.is_empty()
        }
    );
}

/// The stress view's colour at the mesh vertex nearest `chart` (a point of
/// the region), and that vertex's distance from it.
fn colour_near(scene: &plate_sculpt::scene::Scene, chart: glam::DVec2) -> (f32, f64) {
    let region = scene.region().expect("a closed region");
    let charts = scene.mesh().chart().expect("a chart");
    let samples = region.weights().samples();
    let part = &region.parts()[0];
    part.targets
        .iter()
        .map(|&v| {
            (
                samples[v as usize].colour,
                charts[v as usize].as_dvec2().distance(chart),
            )
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("targets")
}

#[test]
fn the_stress_view_colours_the_clamped_square_by_its_moments() {
    use glam::DVec2;
    use plate_sculpt::scene::Shading;
    // The square [−1, 1]² on a fine plane: the edge's middle carries the
    // largest moment, −0.0513 q a², the centre 0.0229 q a² (Timoshenko &
    // Woinowsky-Krieger, Table 35), so the centre's colour is 0.0229 / 0.0513.
    let mut scene = exact_square();
    let (displaced_centre, _) = colour_near(&scene, DVec2::ZERO);
    let (displaced_edge, _) = colour_near(&scene, DVec2::new(0.0, -0.97));
    assert!(
        displaced_centre > 0.98,
        "the displacement's colour peaks at the centre: {displaced_centre}"
    );
    assert!(
        displaced_edge < 0.05,
        "and is nearly 0 by the edge: {displaced_edge}"
    );
    scene.set_shading(Shading::Stress).unwrap();
    let (centre, off) = colour_near(&scene, DVec2::ZERO);
    assert!(off < 0.02, "a vertex {off} from the centre");
    assert_relative(
        centre as f64,
        0.0229 / 0.0513,
        0.05,
        "stress colour at the centre",
    );
    let (edge, off) = colour_near(&scene, DVec2::new(0.0, -0.97));
    assert!(off < 0.02, "a vertex {off} from the edge's middle");
    assert!(
        edge > 0.8,
        "the stress colour by the edge's middle is near its largest: {edge}"
    );
    // Back to the displacement: the colours are the displacement's again.
    scene.set_shading(Shading::Displacement).unwrap();
    assert_eq!(colour_near(&scene, DVec2::ZERO).0, displaced_centre);
}

/// The clamped plate's φ does not depend on μ, its moments do: at the
/// square's centre Mx = My = −D (1 + μ) w_xx, while at an edge's middle
/// (w = w_t = w_tt = 0) M_n = −D w_nn whatever μ. So with μ from 0.3 to 0
/// the stress view's centre goes from 0.0229 / 0.0513 to that over 1.3,
/// solved again for the moments, and matches a scene made at μ = 0.
#[test]
fn a_change_of_mu_alone_recomputes_the_clamped_plates_moments() {
    use glam::DVec2;
    use plate_sculpt::plate::Material;
    use plate_sculpt::scene::Shading;
    let square = |mu: f64| {
        let mut scene = exact_square();
        scene.set_shading(Shading::Stress).unwrap();
        let load = scene.load();
        scene
            .set_plate(Material::new(10_000.0, mu, 0.1).unwrap(), load)
            .unwrap();
        scene
    };
    let mut scene = square(0.3);
    let (at_03, _) = colour_near(&scene, DVec2::ZERO);
    assert_relative(at_03 as f64, 0.0229 / 0.0513, 0.05, "centre at μ 0.3");
    let load = scene.load();
    scene
        .set_plate(Material::new(10_000.0, 0.0, 0.1).unwrap(), load)
        .unwrap();
    let (at_0, _) = colour_near(&scene, DVec2::ZERO);
    assert_relative(
        at_0 as f64 / at_03 as f64,
        1.0 / 1.3,
        0.01,
        "the centre's moment over (1 + μ)",
    );
    let fresh = square(0.0);
    assert_relative(
        at_0 as f64,
        colour_near(&fresh, DVec2::ZERO).0 as f64,
        1e-6,
        "the same as a scene made at μ 0",
    );
}

/// The square [−1, 1]² on a fine plane, closed, in the exact model (8000
/// solve vertices).
fn exact_square() -> plate_sculpt::scene::Scene {
    use glam::DVec2;
    use plate_sculpt::geometry::surfaces::BuiltinSurface;
    use plate_sculpt::scene::{Model, Scene};
    let mut scene = Scene::new(BuiltinSurface::Plane, 192);
    scene.set_solve_vertices(8_000);
    for p in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        scene.add_chart_point(DVec2::new(p.0, p.1)).unwrap();
    }
    scene.close().unwrap();
    scene.set_model(Model::Exact).unwrap();
    scene
}
