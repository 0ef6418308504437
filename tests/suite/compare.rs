//! The exact plate beside the paper's, from the command line as a user runs
//! it: `--compare` reproduces the reference maxima of docs/method.md, and
//! `--model`, `--map` and `--mirror` change what `--out` writes.
#![cfg(all(not(target_arch = "wasm32"), feature = "solver"))]

use crate::support::{self, assert_relative};
use std::f64::consts::TAU;
use std::process::Command;

fn deform(args: &[&str]) -> serde_json::Value {
    support::deform_stats(args)
}

/// "x,y,0;…" for an ellipse of `n` points.
fn ellipse(a: f64, b: f64, n: usize) -> String {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            format!("{},{},0", a * t.cos(), b * t.sin())
        })
        .collect::<Vec<_>>()
        .join(";")
}

fn number(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn the_exact_model_reproduces_every_reference_maximum_and_compare_reports_it() {
    let triangle = (0..3)
        .map(|k| {
            let t = std::f64::consts::FRAC_PI_2 + TAU * k as f64 / 3.0;
            format!("{},{},0", t.cos(), t.sin())
        })
        .collect::<Vec<_>>()
        .join(";");
    // (boundary, extra arguments, exact max, the paper's m over it)
    let rows: [(String, &[&str], f64, f64); 5] = [
        (ellipse(1.0, 1.0, 256), &[], 1.70625, 1.0),
        (ellipse(2.0, 2.0, 256), &[], 27.3, 0.0625),
        (
            ellipse(2.0, 1.0, 256),
            &["--E", "30000", "--force", "0,0,200"],
            2.46779,
            0.461,
        ),
        (triangle.clone(), &[], 0.164781, 10.35),
        ("0,0,0;2,0,0;0,2,0".into(), &[], 0.324805, 5.25),
    ];
    // The exact model shows the solved plate: its largest displacement is
    // the reference. (Not --compare for each: that solves the
    // large-deflection plate too, minutes in a test build at the 2 m disk's
    // w/h of 273.)
    for (boundary, extra, max, ratio) in rows {
        let mut args = vec![
            "--resolution",
            "256",
            "--boundary",
            &boundary,
            "--model",
            "exact",
        ];
        args.extend_from_slice(extra);
        let stats = deform(&args);
        let shown = number(&stats["max_displacement"]);
        assert_relative(shown, max, 5e-3, &format!("exact max of {boundary:.40}"));
        assert_relative(
            number(&stats["m"][2]) / shown,
            ratio,
            1e-2,
            "paper's m over the exact max",
        );
        assert_eq!(stats["model"], "exact");
    }
    // --compare on the triangle: the paper's deformation shown, the exact
    // plate and the size-aware estimate beside it.
    let stats = deform(&["--resolution", "256", "--boundary", &triangle, "--compare"]);
    let exact = &stats["exact"];
    assert_relative(
        number(&exact["max"]),
        0.164781,
        5e-3,
        "--compare's exact max",
    );
    assert_relative(
        number(&exact["ratio"]),
        10.35,
        1e-2,
        "paper's m over the exact max",
    );
    assert!(number(&exact["vertices"]) >= 15000.0);
    assert!(exact["seconds"].as_f64().is_some());
    assert_eq!(
        stats["model"], "paper",
        "the paper's deformation is still the one shown"
    );
    assert!(
        stats["size_aware"]["warning"].is_null(),
        "convex regions have no warning"
    );
    assert!(
        stats["large"]["max"].as_f64().is_some(),
        "and the large plate"
    );
}

#[test]
fn the_right_triangles_maximum_is_off_its_centroid() {
    let stats = deform(&[
        "--resolution",
        "256",
        "--boundary",
        "0,0,0;2,0,0;0,2,0",
        "--compare",
    ]);
    let at = &stats["exact"]["at"];
    assert!(
        (number(&at[0]) - 0.604).abs() < 0.01 && (number(&at[1]) - 0.604).abs() < 0.01,
        "{at}"
    );
    // The centroid (2/3, 2/3) is lower than the peak.
    let centre = number(&stats["exact"]["centre"]);
    assert!(centre < number(&stats["exact"]["max"]) * 0.999, "{centre}");
    // A push gives the same shape downwards, signed along the force.
    let pushed = deform(&[
        "--resolution",
        "128",
        "--boundary",
        "0,0,0;2,0,0;0,2,0",
        "--compare",
        "--force",
        "0,0,-100",
    ]);
    assert!(number(&pushed["exact"]["max"]) < 0.0);
    assert!(number(&pushed["size_aware"]["max"]) < 0.0);
}

#[test]
fn the_model_chooses_what_out_writes_and_queries_gain_the_exact_value() {
    let dir = std::env::temp_dir().join(format!("plate-sculpt-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("exact.obj");
    let boundary = ellipse(2.0, 2.0, 128);
    let stats = deform(&[
        "--resolution",
        "128",
        "--boundary",
        &boundary,
        "--model",
        "exact",
        "--query",
        "0,0,0;1,0,0;2.9,2.9,0",
        "--compare",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(stats["model"], "exact");
    // The disk of radius 2: w = q (4 − r²)² / (64 D), 27.3 at the centre.
    let max = number(&stats["max_displacement"]);
    assert_relative(
        max,
        27.3,
        1e-2,
        "the exact plate's largest vertex displacement",
    );
    let obj = std::fs::read_to_string(&path).unwrap();
    let highest = obj
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| l.split_whitespace().nth(2).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert_relative(
        highest,
        max,
        1e-4,
        "the written file moved by the stats' largest displacement",
    );
    let query = stats["query"].as_array().unwrap();
    let centre_exact = number(&query[0]["exact"][2]);
    assert_relative(
        centre_exact,
        27.3,
        5e-3,
        "the exact displacement at the centre",
    );
    assert_relative(
        number(&query[0]["displacement"][2]),
        centre_exact,
        1e-12,
        "exact is shown",
    );
    // r = 1: 27.3 (1 − 1/4)² = 15.356.
    assert_relative(
        number(&query[1]["exact"][2]),
        27.3 * 0.5625,
        5e-3,
        "the exact plate at r = 1",
    );
    assert!(query[2]["exact"].is_null(), "outside: {}", query[2]);

    let size_aware = deform(&[
        "--resolution",
        "128",
        "--boundary",
        &boundary,
        "--model",
        "size-aware",
    ]);
    assert_eq!(size_aware["model"], "size-aware");
    // Exact for a disk: m R⁴ with R = 2, up to the grid's sampling near O.
    assert_relative(
        number(&size_aware["max_displacement"]),
        27.3,
        1e-2,
        "the size-aware disk",
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_u_deforms_with_the_harmonic_map() {
    let dir = std::env::temp_dir().join(format!("plate-sculpt-u-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("u.obj");
    let u =
        "-1.5,-1.5,0;1.5,-1.5,0;1.5,1.5,0;0.5,1.5,0;0.5,-0.5,0;-0.5,-0.5,0;-0.5,1.5,0;-1.5,1.5,0";
    let stats = deform(&[
        "--resolution",
        "120",
        "--boundary",
        u,
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(stats["map"], "harmonic");
    assert!(number(&stats["region_vertices"]) > 500.0);
    // The plane's grid: every vertex strictly inside the U moves up, the
    // rest (the boundary, the notch, outside) stays at z = 0.
    let inside_u = |x: f64, y: f64| {
        let e = 1e-6;
        let outer = x.abs() < 1.5 - e && y.abs() < 1.5 - e;
        let notch = x.abs() < 0.5 + e && y > -0.5 - e;
        outer && !notch
    };
    let obj = std::fs::read_to_string(&path).unwrap();
    let mut checked = 0;
    for line in obj.lines().filter_map(|l| l.strip_prefix("v ")) {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|c| c.parse().unwrap())
            .collect();
        if inside_u(v[0], v[1]) {
            assert!(
                v[2] > 0.0,
                "an interior vertex of the U did not move: {v:?}"
            );
            checked += 1;
        } else {
            assert_eq!(v[2], 0.0, "a vertex outside the U moved: {v:?}");
        }
    }
    assert!(checked > 500);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_mirror_deforms_the_image_too() {
    let stats = deform(&[
        "--resolution",
        "100",
        "--boundary",
        "0.8,-1,0;2.4,-1,0;2.4,1,0;0.8,1,0",
        "--mirror",
        "x",
    ]);
    let regions = stats["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 2);
    assert_eq!(
        regions[0], regions[1],
        "the plane's grid is symmetric across x = 0"
    );
    assert_eq!(
        number(&stats["region_vertices"]),
        number(&regions[0]) + number(&regions[1])
    );
    let overlapping = Command::new(env!("CARGO_BIN_EXE_plate-sculpt"))
        .args([
            "deform",
            "--boundary",
            "-1,-1,0;1,-1,0;1,1,0;-1,1,0",
            "--mirror",
            "x",
        ])
        .output()
        .unwrap();
    assert!(!overlapping.status.success());
    assert!(String::from_utf8_lossy(&overlapping.stderr).contains("overlap"));
}

#[test]
fn the_us_display_image_has_no_flipped_triangle() {
    use glam::{DVec2, Vec2};
    use plate_sculpt::geometry::surfaces::BuiltinSurface;
    use plate_sculpt::scene::{MapKind, Scene};
    let mut scene = Scene::new(BuiltinSurface::Plane, 96);
    for (s, t) in support::U {
        scene.add_chart_point(DVec2::new(s, t)).unwrap();
    }
    scene.close().unwrap();
    let region = scene.region().unwrap();
    let part = &region.parts()[0];
    assert_eq!(part.kind, MapKind::Harmonic);
    let uv = &part.harmonic.as_ref().unwrap().targets;
    let mut at = vec![None; scene.mesh().vertex_count()];
    for (k, &v) in part.targets.iter().enumerate() {
        at[v as usize] = Some(uv[k]);
    }
    // Every display triangle with its three corners inside keeps the
    // orientation its chart triangle has: the image does not fold.
    let chart: &[Vec2] = scene.mesh().chart().unwrap();
    let (mut checked, mut flipped) = (0, 0);
    for t in scene.mesh().triangles() {
        let (Some(a), Some(b), Some(c)) = (at[t[0] as usize], at[t[1] as usize], at[t[2] as usize])
        else {
            continue;
        };
        let [p, q, r] = t.map(|v| chart[v as usize].as_dvec2());
        let chart_sign = (q - p).perp_dot(r - p).signum();
        let image = (b - a).perp_dot(c - a);
        checked += 1;
        if image * chart_sign <= 0.0 {
            flipped += 1;
        }
    }
    assert!(checked > 1000, "{checked} triangles inside");
    assert_eq!(flipped, 0, "flipped image triangles");
    // Positive everywhere inside, nothing on the boundary.
    let samples = region.weights().samples();
    for (k, &v) in part.targets.iter().enumerate() {
        assert!(
            uv[k].length() < 1.0 && samples[v as usize].weight > 0.0,
            "vertex {v}"
        );
    }
}
