//! The painted load against its references: a dab centred on the clamped
//! unit disk (the disk's Green's function at its centre, integrated against
//! the bump: w(0) = m (1 + f a² (48 − 25 a² + 24 a² ln a) / 36)), the total
//! load ∫ q (1 + s) dA = q (π + f π a² / 3), linearity in the load's shape,
//! the worker's reuse of its factor, and the scene's, the link's and the
//! command line's rules for it.
#![cfg(all(not(target_arch = "wasm32"), feature = "solver"))]

use crate::support::{self, assert_relative};
use glam::{DVec2, DVec3};
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::plate::paint::centred_dab_on_clamped_disk;
use plate_sculpt::plate::{Dab, PaintedLoad};
use plate_sculpt::scene::spec::SceneSpec;
use plate_sculpt::scene::{Model, Scene, SceneError};
use plate_sculpt::solve::run::{Progress, Runner};
use std::f64::consts::{PI, TAU};

/// The unit disk on the plane, closed, in `model`, its exact plate at
/// `solve_vertices` vertices.
fn disk(model: Model, solve_vertices: u32) -> Scene {
    let mut scene = Scene::new(BuiltinSurface::Plane, 32);
    scene.set_solve_vertices(solve_vertices);
    scene.set_model(model).unwrap();
    for k in 0..128 {
        let t = TAU * k as f64 / 128.0;
        scene.add_chart_point(DVec2::from_angle(t)).unwrap();
    }
    scene.close().unwrap();
    scene
}

fn centre_dab(radius: f64, amount: f64) -> Dab {
    Dab {
        at: DVec3::ZERO,
        radius,
        amount,
    }
}

/// The exact plate's deflection at O and its total load.
fn centre_and_load(scene: &Scene) -> (f64, f64, f64) {
    let r = scene.readouts();
    let exact = r.exact.expect("solved");
    (
        exact.centre_weight,
        r.load.expect("a load once solved"),
        r.load_max.expect("a largest pressure once solved"),
    )
}

#[test]
fn a_centred_dab_on_the_clamped_disk_gives_the_greens_function_reference() {
    let mut scene = disk(Model::Exact, 8000);
    let (uniform, total, max) = centre_and_load(&scene);
    // m itself (64 φ = 1 at O) to the mesh's accuracy, and q times π.
    assert_relative(uniform, 1.0, 2e-3, "uniform centre over m");
    assert_relative(total, 100.0 * PI, 2e-3, "uniform total load");
    assert_eq!(max, 100.0);
    for (a, f) in [(1.0, 1.0), (0.5, 1.0), (0.5, -0.5), (0.3, 2.0)] {
        scene
            .set_painted_load(PaintedLoad::new(vec![centre_dab(a, f)]).unwrap())
            .unwrap();
        let (painted, total, max) = centre_and_load(&scene);
        // The ratio to the uniform solve on the same mesh: the mesh's own
        // error divides out.
        assert_relative(
            painted / uniform,
            centred_dab_on_clamped_disk(a, f),
            2e-3,
            &format!("centre with a dab of radius {a}, amount {f}"),
        );
        assert_relative(
            total,
            100.0 * (PI + f * PI * a * a / 3.0),
            3e-3,
            &format!("total load, radius {a}, amount {f}"),
        );
        assert_relative(max, 100.0 * (1.0 + f.max(0.0)), 1e-2, "largest pressure");
    }
    // Back to uniform: the same numbers as before.
    scene.reset_load();
    assert_eq!(centre_and_load(&scene).0, uniform);
}

#[test]
fn the_plate_is_linear_in_the_painted_shape() {
    let mut scene = disk(Model::Exact, 4000);
    let dab = centre_dab(0.6, 0.5);
    let one = |scene: &mut Scene, dabs: Vec<Dab>| {
        scene
            .set_painted_load(PaintedLoad::new(dabs).unwrap())
            .unwrap();
        centre_and_load(scene).0
    };
    let uniform = one(&mut scene, Vec::new());
    let single = one(&mut scene, vec![dab]);
    let double = one(&mut scene, vec![dab, dab]);
    // w(1 + 2s) − w(1) = 2 (w(1 + s) − w(1)).
    assert_relative(double - uniform, 2.0 * (single - uniform), 1e-9, "linear");
    let off = Dab {
        at: DVec3::new(0.5, 0.0, 0.0),
        ..dab
    };
    let both = one(&mut scene, vec![dab, off]);
    let alone = one(&mut scene, vec![off]);
    assert_relative(
        both - uniform,
        (single - uniform) + (alone - uniform),
        1e-9,
        "superposed",
    );
}

#[test]
fn a_new_load_on_the_same_region_reuses_the_factor() {
    let mut scene = disk(Model::Exact, 4000);
    scene.set_solve_mode(plate_sculpt::scene::SolveMode::Deferred);
    scene
        .set_painted_load(PaintedLoad::new(vec![centre_dab(0.4, 1.0)]).unwrap())
        .unwrap();
    let jobs = scene.jobs();
    assert_eq!(jobs.len(), 1, "the new load asks for the exact plate again");
    let mut runner = Runner::default();
    let mut stages = Vec::new();
    let first = runner
        .run(&jobs[0], None, &mut |p| {
            stages.push(p);
            true
        })
        .unwrap();
    assert!(stages.contains(&Progress::Exact(plate_sculpt::plate::exact::Stage::Factor)));
    let mut second_job = jobs[0].clone();
    second_job.paint = PaintedLoad::new(vec![centre_dab(0.4, 2.0)]).unwrap();
    stages.clear();
    let second = runner
        .run(&second_job, None, &mut |p| {
            stages.push(p);
            true
        })
        .unwrap();
    use plate_sculpt::plate::exact::Stage;
    assert!(
        !stages.contains(&Progress::Exact(Stage::Assemble))
            && !stages.contains(&Progress::Exact(Stage::Factor))
            && stages.contains(&Progress::Exact(Stage::Solve)),
        "{stages:?}"
    );
    // The same answer as a fresh solve, to the last bit.
    let fresh = plate_sculpt::solve::run::run(&second_job, None, &mut |_| true).unwrap();
    assert_eq!(second.exact, fresh.exact);
    assert_ne!(first.exact, second.exact);
    // The answer says which load it is for, and the scene takes it.
    assert!(scene.finish(first).unwrap());
    assert!(!scene.solving(), "{:?}", scene.jobs().len());
}

#[test]
fn painting_is_refused_where_it_cannot_act_and_nothing_changes() {
    let mut scene = Scene::new(BuiltinSurface::Plane, 16);
    let err = scene.paint_load(DVec3::ZERO, false).unwrap_err();
    assert!(matches!(err, SceneError::Paint(_)), "{err}");
    assert!(err.to_string().contains("close a region first"), "{err}");
    let mut paper = disk(Model::Paper, 2000);
    let before = paper.readouts();
    let err = paper.paint_load(DVec3::ZERO, false).unwrap_err();
    assert!(
        err.to_string()
            .contains("choose the exact or the large-deflection model"),
        "{err}"
    );
    assert!(paper.painted_load().is_uniform());
    assert_eq!(paper.readouts(), before);
    // A bad dab from elsewhere (a file, a link) is refused by the load.
    assert!(
        PaintedLoad::new(vec![Dab {
            radius: f64::NAN,
            ..centre_dab(1.0, 1.0)
        }])
        .is_err()
    );
    // The brush adds and Alt takes away; apply bakes the painted shape
    // and forgets the load with its region.
    let mut exact = disk(Model::Exact, 2000);
    let uniform = exact.readouts().exact.unwrap().centre_weight;
    exact.paint_load(DVec3::ZERO, false).unwrap();
    exact.paint_load(DVec3::ZERO, false).unwrap();
    let raised = exact.readouts().exact.unwrap().centre_weight;
    // Two dabs of the brush's 0.25 at its default radius 0.4.
    assert_relative(
        raised / uniform,
        centred_dab_on_clamped_disk(0.4, 0.5),
        3e-3,
        "two dabs",
    );
    exact.paint_load(DVec3::ZERO, true).unwrap();
    assert_eq!(exact.painted_load().dabs().len(), 3);
    let max_before = exact.readouts().max_displacement;
    exact.apply().unwrap();
    assert!(exact.painted_load().is_uniform());
    let (lo, hi) = exact.mesh().bounds();
    assert_relative(
        (hi.z - lo.z) as f64,
        max_before,
        1e-3,
        "the applied bulge is the painted one",
    );
}

#[test]
fn links_carry_the_painted_load_and_the_brush() {
    let hash = "surface=plane&res=32&pts=1,0;0,1;-1,0;0,-1&closed=1&model=exact\
                &load=0,0,0,0.5,1;0.25,0,0,0.3,-0.25&brush=0.6&tool=load";
    let (spec, warnings) = SceneSpec::from_link(hash).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(spec.load.len(), 2);
    assert_eq!(spec.settings.brush_radius, 0.6);
    let scene = spec.build().unwrap().scene;
    assert_eq!(scene.painted_load().dabs().len(), 2);
    assert_eq!(scene.painted_load().dabs()[1].amount, -0.25);
    // And the link says it again, word for word.
    let again = SceneSpec::from_link(&spec.to_link()).unwrap().0;
    assert_eq!(again, spec);
    for (bad, says) in [
        ("load=0,0,0,0,1", "radius of zero or less"),
        ("load=0,0,0,1", "is not x,y,z,radius,amount"),
        ("load=0,0,0,1,nan", "bad load"),
    ] {
        let err = SceneSpec::from_link(bad).unwrap_err().to_string();
        assert!(err.contains(says), "{bad}: {err}");
    }
    // A painted load on the paper's model is refused in the link's words.
    let err = SceneSpec::from_link("surface=plane&pts=1,0;0,1;-1,0&closed=1&load=0,0,0,0.5,1")
        .unwrap()
        .0
        .build()
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("the painted load: "), "{err}");
}

#[test]
fn the_command_line_reads_a_load_file_and_reports_the_load() {
    let dir = std::env::temp_dir().join(format!("plate-sculpt-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("load.json");
    std::fs::write(
        &file,
        r#"{"dabs": [{"at": [0, 0, 0], "radius": 1, "amount": 1}]}"#,
    )
    .unwrap();
    let circle = support::boundary_loop(128, |t| [t.cos(), t.sin(), 0.0]);
    let stats = |extra: &[&str]| {
        let mut args = vec![
            "--resolution",
            "32",
            "--boundary",
            &circle,
            "--model",
            "exact",
            "--solve-vertices",
            "8000",
        ];
        args.extend_from_slice(extra);
        support::deform_stats(args)
    };
    let uniform = stats(&[]);
    let painted = stats(&["--load", file.to_str().unwrap()]);
    let number = |v: &serde_json::Value| v.as_f64().unwrap();
    assert_relative(
        number(&uniform["load"]["total"]),
        100.0 * PI,
        2e-3,
        "uniform",
    );
    assert_eq!(uniform["load"]["dabs"], 0);
    assert_relative(
        number(&painted["load"]["total"]),
        100.0 * (PI + PI / 3.0),
        3e-3,
        "total",
    );
    assert_relative(number(&painted["load"]["max"]), 200.0, 1e-2, "max");
    assert_eq!(painted["load"]["dabs"], 1);
    assert_relative(
        number(&painted["max_displacement"]) / number(&uniform["max_displacement"]),
        centred_dab_on_clamped_disk(1.0, 1.0),
        2e-3,
        "the centre's rise",
    );
    // A bad file says what is wrong with it, in one line, naming the flag.
    for (text, says) in [
        ("[1, 2]", "not a load"),
        (
            r#"[{"at": [0, 0], "radius": 1, "amount": 1}]"#,
            "not a load",
        ),
        (
            r#"[{"at": [0, 0, 0], "radius": -1, "amount": 1}]"#,
            "load dab 0 has a radius of zero or less",
        ),
    ] {
        std::fs::write(&file, text).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_plate-sculpt"))
            .args([
                "deform",
                "--boundary",
                &circle,
                "--model",
                "exact",
                "--load",
            ])
            .arg(&file)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{text}");
        assert!(
            err.contains("--load") && err.contains(says),
            "{text}: {err}"
        );
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_large_plate_takes_the_painted_load_and_meets_the_linear_one_at_small_loads() {
    // q 0.1 on the clamped unit disk: w/h about 0.017, where von Kármán's
    // plate is the linear one (within 0.2 %); the painted shape then rises
    // the same in both.
    let mut scene = disk(Model::Large, 3000);
    let material = scene.material();
    scene
        .set_plate(
            material,
            plate_sculpt::plate::Load::Fixed(DVec3::new(0.0, 0.0, 0.1)),
        )
        .unwrap();
    let both = |scene: &Scene| {
        let r = scene.readouts();
        let large = r.large.expect("the large plate solved");
        let exact = r.exact.expect("the linear plate solved");
        (large.max.abs(), exact.weight_max * r.amplitude_magnitude())
    };
    let (large_uniform, linear_uniform) = both(&scene);
    assert_relative(
        large_uniform,
        linear_uniform,
        2e-3,
        "uniform: large against linear",
    );
    scene
        .set_painted_load(PaintedLoad::new(vec![centre_dab(0.5, 1.0)]).unwrap())
        .unwrap();
    let (large_painted, linear_painted) = both(&scene);
    assert_relative(
        large_painted,
        linear_painted,
        2e-3,
        "painted: large against linear",
    );
    assert_relative(
        large_painted / large_uniform,
        centred_dab_on_clamped_disk(0.5, 1.0),
        3e-3,
        "the large plate's rise under the dab",
    );
}
