//! What the property tests and the fuzzers found, each as the smallest
//! case that showed it, kept as a plain test beside the fix.

use glam::{DVec2, DVec3};
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::scene::Scene;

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

fn bits(scene: &Scene) -> Vec<[u32; 3]> {
    scene
        .mesh()
        .positions()
        .iter()
        .map(|p| p.to_array().map(f32::to_bits))
        .collect()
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
    assert!(bits(&scene) == bits(&replay));
}
