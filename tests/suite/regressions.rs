//! What the property tests and the fuzzers found, each as the smallest
//! case that showed it, kept as a plain test beside the fix.

use crate::support::position_bits;
use glam::{DVec2, DVec3};
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::scene::{Scene, SceneError};
use plate_sculpt::session::{Session, Viewport};

/// Applies a small triangle round the dome's middle with the force q_z.
fn apply_triangle(scene: &mut Scene, q: f64) {
    for (s, t) in [(0.45, 0.45), (0.55, 0.45), (0.5, 0.55)] {
        scene.add_chart_point(DVec2::new(s, t)).unwrap();
    }
    scene
        .set_plate(Material::PAPER_BASE, Load::Fixed(DVec3::new(0.0, 0.0, q)))
        .unwrap();
    scene.close().unwrap();
    scene.apply().unwrap();
}

/// A step undone left the single-precision rounding of the vertices it had
/// moved in the sculpted surface, so the next region was measured on a
/// slightly other surface: 5 vertices of the dome came out 1 to 4 units in
/// the last place away from a replay of the steps still applied.
#[test]
fn a_step_undone_leaves_no_trace_on_the_surface() {
    let mut scene = Scene::new(BuiltinSurface::Dome, 24);
    apply_triangle(&mut scene, 0.0);
    assert_eq!(scene.reset(), 1);
    apply_triangle(&mut scene, 95.83781658927502);
    let mut replay = Scene::new(BuiltinSurface::Dome, 24);
    apply_triangle(&mut replay, 95.83781658927502);
    assert!(position_bits(&scene) == position_bits(&replay));
}

/// Copy link dropped the grid: a scene opened at 16 quads per side came
/// back at 160, with other readouts (1 vertex inside the region, then 34).
#[test]
fn a_shared_link_keeps_its_grid() {
    let viewport = Viewport::new(640.0, 480.0, 1.0);
    let link = "surface=plane&res=16&pts=0,0.376;0.245,0;-0.001,0&closed=1";
    let mut first = Session::new(BuiltinSurface::Plane, viewport);
    first.load_state(link).unwrap();
    assert_eq!(first.readouts().region_vertices, 1);
    let shared = first.share_state("");
    assert_eq!(
        shared,
        "surface=plane&res=16&pts=0,0.376;0.245,0;-0.001,0&closed=1&E=10000&nu=0.3&h=0.1&q=100\
         &dir=z&cam=-0.5,0.62,1&views="
    );
    let mut second = Session::new(BuiltinSurface::Plane, viewport);
    second.load_state(&shared).unwrap();
    assert_eq!(second.readouts(), first.readouts());
    // At the default grid the link says nothing of it.
    let mut default = Session::new(BuiltinSurface::Plane, viewport);
    default.load_state("surface=dome").unwrap();
    assert!(!default.share_state("").contains("res="));
}

/// A chart point on an imported mesh (which has no chart) was refused only
/// after the closed region had been dropped and the points cleared: an edit
/// refused must leave the scene as it was (the scene fuzz target's rule).
#[test]
fn a_chart_point_refused_on_a_mesh_keeps_its_region() {
    let mesh = BuiltinSurface::Plane.tessellate(8);
    let bytes = plate_sculpt::io::export(&mesh, plate_sculpt::io::MeshFormat::Ply);
    let imported = plate_sculpt::io::import(&bytes, "plane.ply").unwrap();
    let mut scene = Scene::imported(imported, "plane.ply");
    for p in [[-2.0, -1.5, 0.0], [2.0, -1.5, 0.0], [0.0, 2.0, 0.0]] {
        scene.add_point_near(glam::Vec3::from_array(p)).unwrap();
    }
    scene.close().unwrap();
    assert_eq!(
        scene.add_chart_point(DVec2::new(0.5, 0.5)),
        Err(SceneError::NoChart)
    );
    assert!(scene.region().is_some());
    assert_eq!(scene.points().len(), 3);
}
