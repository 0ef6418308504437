//! The paper's figures: every preset's readouts equal the reference table,
//! the undeformed variants do not move, and every preset builds.

use plate_sculpt::scene::presets;

/// (preset, D, m) from the reference table (docs/method.md).
const TABLE: [(&str, f64, f64); 8] = [
    ("fig3", 0.915751, 1.706250),
    ("fig4b", 0.915751, 1.706250),
    ("fig4c", 1.831502, 0.853125),
    ("fig4d", 1.302083, 1.200000),
    ("fig4e", 3.090659, 0.505556),
    ("fig5b", 2.747253, 0.284375),
    ("fig5c", 2.747253, 1.137500),
    ("fig5d", 2.747253, -0.682500),
];

use crate::support::six_digits;

#[test]
fn readouts_equal_the_table() {
    for (id, d, m) in TABLE {
        let scene = presets::find(id).unwrap().scene().unwrap();
        let r = scene.readouts();
        assert!(six_digits(r.rigidity, d), "{id}: D = {} vs {d}", r.rigidity);
        assert!(
            six_digits(r.amplitude.z, m),
            "{id}: m = {} vs {m}",
            r.amplitude.z
        );
        assert_eq!((r.amplitude.x, r.amplitude.y), (0.0, 0.0));
        // A vertex lies close to O, so the largest displacement is nearly m.
        assert!(
            r.max_displacement <= m.abs() * (1.0 + 1e-9) && r.max_displacement > 0.95 * m.abs(),
            "{id}: max {}",
            r.max_displacement
        );
        assert!(
            r.region_vertices > 500,
            "{id}: {} vertices",
            r.region_vertices
        );
    }
}

#[test]
fn undeformed_variants_do_not_move() {
    for id in ["fig4a", "fig5a"] {
        let scene = presets::find(id).unwrap().scene().unwrap();
        let r = scene.readouts();
        assert_eq!(r.amplitude.length(), 0.0, "{id}");
        assert_eq!(r.max_displacement, 0.0, "{id}");
        assert!(r.region_vertices > 500, "{id} still shows its region");
        assert_eq!(scene.deformed_positions(), scene.mesh().positions(), "{id}");
    }
    let bust = presets::find("fig6a").unwrap().scene().unwrap();
    assert!(bust.region().is_none() && bust.undo_depth() == 0);
}

#[test]
fn the_non_physical_figure_says_so() {
    let r = presets::find("fig4d").unwrap().scene().unwrap().readouts();
    assert_eq!(r.warnings.len(), 1);
    assert!(r.warnings[0].contains("non-physical"));
    assert!(
        presets::find("fig4b")
            .unwrap()
            .scene()
            .unwrap()
            .readouts()
            .warnings
            .is_empty()
    );
}

#[test]
fn the_bust_takes_several_regions_in_turn() {
    let e = presets::find("fig6e").unwrap().scene().unwrap();
    assert_eq!(e.undo_depth(), 2, "chest and shoulder applied, belly live");
    let a = presets::find("fig6a").unwrap().scene().unwrap();
    let moved = e
        .mesh()
        .positions()
        .iter()
        .zip(a.mesh().positions())
        .filter(|(p, q)| p != q)
        .count();
    assert!(moved > 500, "{moved} vertices moved by the applied regions");
    let r = e.readouts();
    assert!(r.amplitude.y > 0.0 && r.max_displacement > 0.0);
}
