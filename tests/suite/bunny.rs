//! A real scanned mesh: the Stanford bunny of the npm package `bunny`, which
//! `cargo xtask test` converts to OBJ before running these (no copy is
//! committed) and names in PLATE_SCULPT_BUNNY. Run by hand with
//! `node tests/browser/bunny-obj.mjs FILE` and
//! `PLATE_SCULPT_BUNNY=FILE cargo test --test suite bunny -- --include-ignored`.

#![cfg(not(target_arch = "wasm32"))]

use glam::{DVec3, Vec3};
use plate_sculpt::io::{self, MeshFormat};
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::scene::{Scene, Source};

const NEEDS: &str = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)";

fn bunny() -> (Scene, Vec<u8>) {
    let path = std::env::var("PLATE_SCULPT_BUNNY").expect(NEEDS);
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
    let imported = io::import(&bytes, "bunny.obj").unwrap();
    (Scene::imported(imported, "bunny.obj"), bytes)
}

/// The bunny without refinement: for the tests of the file's own vertices.
fn coarse_bunny() -> (Scene, Vec<u8>) {
    let (mut scene, bytes) = bunny();
    scene.set_refine(plate_sculpt::scene::Refine::Off);
    (scene, bytes)
}

/// The top of the bunny's back, in the package's coordinates (y is up, the
/// head is towards −x), and a spot lower on its flank.
const BACK: Vec3 = Vec3::new(2.0, 6.1, 1.2);
const FLANK: Vec3 = Vec3::new(1.0, 4.0, 3.2);

/// A ring of points round the top of the bunny's back, in world units.
fn on_its_back(scene: &Scene) -> Vec<Vec3> {
    ring(scene, BACK)
}

fn ring(scene: &Scene, centre: Vec3) -> Vec<Vec3> {
    let Source::Imported { placement, .. } = scene.source() else {
        unreachable!()
    };
    let top = centre;
    (0..7)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / 7.0;
            placement.to_world(top + 1.1 * Vec3::new(a.cos(), 0.0, a.sin()))
        })
        .collect()
}

#[test]
#[ignore = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)"]
fn a_region_on_its_back_bulges_and_nothing_else_moves() {
    let (mut scene, _) = coarse_bunny();
    let (vertices, triangles) = (scene.mesh().vertex_count(), scene.mesh().triangle_count());
    assert!(
        vertices > 1500 && triangles > 3000,
        "{vertices} vertices, {triangles} triangles"
    );
    for p in on_its_back(&scene) {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    let r = scene.readouts();
    assert!(
        r.region_vertices >= 20,
        "{} vertices in the region",
        r.region_vertices
    );
    let m = r.amplitude.length();
    assert!((m - 1.70625).abs() < 1e-12);
    // The largest displacement is |m| up to the mesh's sampling of O.
    assert!(
        r.max_displacement <= m && r.max_displacement > 0.8 * m,
        "max {} of {m}",
        r.max_displacement
    );
    let before = scene.mesh().positions().to_vec();
    let after = scene.deformed_positions();
    let samples = scene.region().unwrap().weights().samples();
    let mut moved = 0;
    for ((p, q), s) in before.iter().zip(&after).zip(samples) {
        if s.is_inside() {
            moved += 1;
            // Near the boundary the plate leaves flat: vertices there hardly move.
            if s.rho > 0.95 {
                assert!((*q - *p).length() < 0.01 * m as f32);
            }
        } else {
            assert_eq!(p, q, "a vertex outside the region moved");
        }
    }
    assert_eq!(moved, r.region_vertices);
    // The boundary's own points stay put.
    for point in scene.points() {
        let v = point.vertex.unwrap() as usize;
        assert!((after[v] - before[v]).length() < 0.05 * m as f32);
    }
    let exported = scene.export_mesh().unwrap();
    assert_eq!(
        (exported.vertex_count(), exported.triangle_count()),
        (vertices, triangles)
    );
}

#[test]
#[ignore = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)"]
fn apply_undo_redo_give_back_the_exact_positions() {
    let (mut scene, _) = bunny();
    let loaded = scene.mesh().positions().to_vec();
    for (load, spot) in [
        (Load::Fixed(DVec3::new(0.0, 0.0, 60.0)), BACK),
        (Load::Normal(-40.0), FLANK),
    ] {
        scene.set_plate(Material::PAPER_BASE, load).unwrap();
        for p in ring(&scene, spot) {
            scene.add_point_near(p).unwrap();
        }
        scene.close().unwrap();
        let bulged = scene.deformed_positions();
        scene.apply().unwrap();
        assert_eq!(scene.mesh().positions(), &bulged[..]);
    }
    let twice = scene.mesh().positions().to_vec();
    assert!(scene.undo() && scene.undo());
    assert_eq!(scene.mesh().positions(), &loaded[..]);
    assert!(scene.redo() && scene.redo());
    assert_eq!(scene.mesh().positions(), &twice[..]);
    assert_eq!(scene.reset(), 2);
    assert_eq!(scene.mesh().positions(), &loaded[..]);
}

#[test]
#[ignore = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)"]
fn exports_load_back_in_the_files_own_units() {
    let (mut scene, bytes) = coarse_bunny();
    let original = io::import(&bytes, "bunny.obj").unwrap().mesh;
    let Source::Imported { placement, .. } = scene.source() else {
        unreachable!()
    };
    let scale = placement.scale;
    for p in on_its_back(&scene) {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    // How far each vertex moves, in world units: 0 outside the region.
    let before = scene.mesh().positions().to_vec();
    let moves: Vec<f64> = scene
        .deformed_positions()
        .iter()
        .zip(&before)
        .map(|(q, p)| f64::from(q.distance(*p)))
        .collect();
    scene.apply().unwrap();
    let sculpted = scene.export_mesh().unwrap();
    for format in MeshFormat::ALL {
        let file = io::export(&sculpted, format);
        let back = io::import(&file, &format!("bunny.{}", format.extension()))
            .unwrap()
            .mesh;
        assert_eq!(back.vertex_count(), original.vertex_count(), "{format}");
        assert_eq!(back.triangle_count(), original.triangle_count(), "{format}");
        // Formats number vertices their own way (STL has no shared ones):
        // compare the triangles' corners.
        let mut changed = 0;
        for (t, (a, b)) in back
            .triangles()
            .iter()
            .zip(sculpted.triangles())
            .enumerate()
        {
            for k in 0..3 {
                let (p, q) = (
                    back.positions()[a[k] as usize],
                    sculpted.positions()[b[k] as usize],
                );
                assert!(
                    (p - q).length() <= 1e-6 * q.length().max(1.0),
                    "{format}: triangle {t}: {p} vs {q}"
                );
                if (q - original.positions()[b[k] as usize]).length() > 1e-4 {
                    changed += 1;
                }
            }
        }
        assert!(
            changed >= 20,
            "{format}: the sculpted corners are in the file ({changed})"
        );
    }
    // Every exported vertex is the file's own moved by what the sculpting
    // moved it, in file units: exactly where it was outside the region.
    // Within the rounding of the placement there and back in single
    // precision (a few units in the last place of the coordinates).
    let mut inside = 0;
    for (v, (p, o)) in sculpted
        .positions()
        .iter()
        .zip(original.positions())
        .enumerate()
    {
        let (moved, expected) = (f64::from(p.distance(*o)), moves[v] / scale);
        let tolerance = 1e-6 * f64::from(o.length().max(1.0));
        inside += usize::from(expected > 0.0);
        assert!(
            (moved - expected).abs() <= tolerance,
            "vertex {v} of the export is {moved} from the file's, not {expected} (± {tolerance:.1e})"
        );
    }
    assert!(inside >= 20, "{inside} vertices of the file moved");
}

/// Runs the command line on `file` with boundary `points` (in the file's
/// units), writing `out`; returns the stats.
fn deform_file(
    file: &std::path::Path,
    points: &[Vec3],
    out: &std::path::Path,
) -> serde_json::Value {
    let boundary: Vec<String> = points
        .iter()
        .map(|p| format!("{},{},{}", p.x, p.y, p.z))
        .collect();
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_plate-sculpt"))
        .args(["deform", "--input"])
        .arg(file)
        .args([
            "--boundary",
            &boundary.join(";"),
            "--force",
            "0,50,0",
            // The file's own vertices, compared one for one.
            "--refine",
            "off",
            "--out",
        ])
        .arg(out)
        .args(["--stats", "-"])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

/// The largest distance a vertex moved between two files of one mesh.
fn largest_move(before: &[u8], after: &[u8], name: &str) -> f64 {
    let a = io::import(before, name).unwrap().mesh;
    let b = io::import(after, name).unwrap().mesh;
    assert_eq!(a.vertex_count(), b.vertex_count());
    a.positions()
        .iter()
        .zip(b.positions())
        .map(|(p, q)| p.as_dvec3().distance(q.as_dvec3()))
        .fold(0.0, f64::max)
}

#[test]
#[ignore = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)"]
fn the_command_line_speaks_the_files_units() {
    let path = std::env::var("PLATE_SCULPT_BUNNY").expect(NEEDS);
    let dir = std::env::temp_dir().join(format!("plate-sculpt-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A ring on the back, in the package's own coordinates.
    let ring: Vec<Vec3> = (0..7)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / 7.0;
            BACK + 1.1 * Vec3::new(a.cos(), 0.0, a.sin())
        })
        .collect();
    let original = std::fs::read(&path).unwrap();
    let out = dir.join("bunny-out.obj");
    let stats = deform_file(std::path::Path::new(&path), &ring, &out);
    let moved = largest_move(&original, &std::fs::read(&out).unwrap(), "bunny.obj");
    let max = stats["max_displacement"].as_f64().unwrap();
    assert!(max > 0.3, "the back moves visibly in file units: {max}");
    assert!(
        (moved - max).abs() <= 1e-4 * max,
        "the stats' largest displacement {max} is the file's {moved}"
    );
    // The boundary snapped near the points given, in the file's units.
    for (p, b) in ring.iter().zip(stats["boundary"].as_array().unwrap()) {
        let b = Vec3::new(
            b[0].as_f64().unwrap() as f32,
            b[1].as_f64().unwrap() as f32,
            b[2].as_f64().unwrap() as f32,
        );
        assert!(p.distance(b) < 0.6, "{p} snapped to {b}");
    }

    // The same bunny in units a thousand times smaller: the same shape, scaled.
    let mesh = io::import(&original, "bunny.obj").unwrap().mesh;
    let big: Vec<Vec3> = mesh.positions().iter().map(|p| *p * 1000.0).collect();
    let scaled =
        plate_sculpt::geometry::mesh::Mesh::new(big, mesh.triangles().to_vec(), None).unwrap();
    let file = dir.join("bunny-mm.obj");
    std::fs::write(&file, io::export(&scaled, MeshFormat::Obj)).unwrap();
    let ring_mm: Vec<Vec3> = ring.iter().map(|p| *p * 1000.0).collect();
    let out_mm = dir.join("bunny-mm-out.obj");
    let stats_mm = deform_file(&file, &ring_mm, &out_mm);
    let ratio = |key: &str| stats_mm[key].as_f64().unwrap() / stats[key].as_f64().unwrap();
    assert!(
        (ratio("max_displacement") - 1000.0).abs() < 1e-3 * 1000.0,
        "{}",
        ratio("max_displacement")
    );
    assert!((ratio("scale") - 1e-3).abs() < 1e-9);
    assert_eq!(stats_mm["region_vertices"], stats["region_vertices"]);
    for axis in 0..3 {
        let (a, b) = (
            stats["centre"][axis].as_f64().unwrap(),
            stats_mm["centre"][axis].as_f64().unwrap(),
        );
        assert!((b - 1000.0 * a).abs() < 1e-2, "centre {axis}: {a} vs {b}");
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
#[ignore = "needs the bunny as OBJ in PLATE_SCULPT_BUNNY (cargo xtask test provides it)"]
fn a_small_region_is_refined_and_undo_takes_the_refinement_back() {
    let (mut scene, _) = bunny();
    let (vertices, triangles) = (scene.mesh().vertex_count(), scene.mesh().triangle_count());
    let original = scene.mesh().positions().to_vec();
    let original_triangles = scene.mesh().triangles().to_vec();
    // A small ring on the flank: about 40 vertices inside.
    const RADIUS: f32 = 1.4;
    let Source::Imported { placement, .. } = scene.source() else {
        unreachable!()
    };
    let ring: Vec<Vec3> = (0..6)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / 6.0;
            placement.to_world(FLANK + RADIUS * Vec3::new(a.cos(), a.sin(), 0.0))
        })
        .collect();
    scene.set_refine(plate_sculpt::scene::Refine::Off);
    for &p in &ring {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    let coarse = scene.readouts().region_vertices;
    assert!(
        (30..=60).contains(&coarse),
        "a small region: {coarse} vertices"
    );
    scene.clear();
    scene.set_refine(plate_sculpt::scene::Refine::Auto);
    for &p in &ring {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    let fine = scene.readouts().region_vertices;
    assert!(
        fine >= plate_sculpt::scene::Refine::AUTO_VERTICES,
        "refined to {fine} vertices"
    );
    assert!(scene.mesh().vertex_count() > vertices);
    assert_eq!(
        &scene.mesh().positions()[..vertices],
        &original[..],
        "no vertex of the file moved"
    );
    // A new boundary takes the unapplied refinement back.
    scene.clear();
    assert_eq!(scene.mesh().vertex_count(), vertices);
    for &p in &ring {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    let bulged = scene.deformed_positions();
    scene.apply().unwrap();
    assert_eq!(scene.mesh().positions(), &bulged[..]);
    let refined_count = scene.mesh().vertex_count();
    // The export after the apply holds the refinement and loads elsewhere.
    let obj = io::export(&scene.export_mesh().unwrap(), MeshFormat::Obj);
    let (models, _) = tobj::load_obj_buf(
        &mut std::io::Cursor::new(&obj),
        &tobj::LoadOptions::default(),
        |_| Ok(Default::default()),
    )
    .unwrap();
    assert_eq!(models[0].mesh.positions.len() / 3, refined_count);
    assert!(scene.undo());
    assert_eq!(scene.mesh().vertex_count(), vertices);
    assert_eq!(scene.mesh().triangle_count(), triangles);
    assert_eq!(scene.mesh().positions(), &original[..]);
    assert_eq!(scene.mesh().triangles(), &original_triangles[..]);
    assert!(scene.redo());
    assert_eq!(
        scene.mesh().positions(),
        &bulged[..],
        "redo lands where the apply did"
    );
}
