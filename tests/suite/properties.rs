//! Properties over random inputs (proptest): the disk map on random
//! star-shaped polygons (near-degenerate ones included), apply, undo, redo
//! and reset against a replay from scratch, and links against the scenes
//! they describe. The cases are the same on every run (a fixed seed, so
//! that CI never depends on luck); `PLATE_SCULPT_PROPTEST_SEED=N` draws
//! others. A failing case is shrunk and printed.
//!
//! Native only: proptest's random numbers need an OS (the wasm build never
//! sees this file or the crate).
#![cfg(not(target_arch = "wasm32"))]

use crate::support::position_bits;
use glam::{DVec2, DVec3};
use plate_sculpt::geometry::mirror::Axis;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::map::radial::RadialMap;
use plate_sculpt::map::region::{Boundary, Region};
use plate_sculpt::plate::{ForceDirection, Load, Material, weight, weight_slope};
use plate_sculpt::scene::spec::{ForceSpec, SpecBoundary};
use plate_sculpt::scene::{MapChoice, Model, Scene, SceneSpec, Settings};
use plate_sculpt::session::{Session, Viewport};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::f64::consts::TAU;

/// `cases` cases from the fixed seed, or from `PLATE_SCULPT_PROPTEST_SEED`.
fn config(cases: u32) -> ProptestConfig {
    let seed = std::env::var("PLATE_SCULPT_PROPTEST_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_1234);
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A polygon star-shaped from a point: corners at increasing angles (every
/// gap under half a turn) and radii between 0.2 and 1 times `scale`, round
/// `origin`; some corners are made near-degenerate (see [`Damage`]).
#[derive(Debug, Clone)]
struct Star {
    origin: DVec2,
    scale: f64,
    corners: Vec<(f64, f64)>,
    damage: Vec<Damage>,
}

/// What makes a polygon near-degenerate.
#[derive(Debug, Clone, Copy)]
enum Damage {
    /// A corner between two others, off their line by 1e-12 of the size.
    AlmostCollinear(usize),
    /// A corner 1e-9 of the size from the one before (an edge of 1e-9).
    TinyEdge(usize),
}

fn star() -> impl Strategy<Value = Star> {
    let origin = prop_oneof![
        Just(DVec2::ZERO),
        (-3.0..3.0f64, -3.0..3.0f64).prop_map(|(x, y)| DVec2::new(x, y)),
        // Coordinates of a million.
        (-1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y)| DVec2::new(1e6 + x, -1e6 + y)),
    ];
    let scale = prop_oneof![Just(1.0), 1e-3..10.0f64, Just(1e6)];
    let corners = (3usize..24).prop_flat_map(|n| {
        (
            proptest::collection::vec(0.05..1.0f64, n),
            proptest::collection::vec(0.2..1.0f64, n),
        )
    });
    let damage = proptest::collection::vec(
        prop_oneof![
            (0usize..64).prop_map(Damage::AlmostCollinear),
            (0usize..64).prop_map(Damage::TinyEdge),
        ],
        0..3,
    );
    // Gaps between corners, as shares of a full turn: none reaching half,
    // so that the polygon is star-shaped from its origin.
    let corners = corners.prop_filter("a gap of half a turn", |(gaps, _)| {
        let total: f64 = gaps.iter().sum();
        gaps.iter().all(|g| g / total < 0.45)
    });
    (origin, scale, corners, damage).prop_map(|(origin, scale, (gaps, radii), damage)| {
        let total: f64 = gaps.iter().sum();
        let mut angle = 0.0;
        let corners = gaps
            .iter()
            .zip(&radii)
            .map(|(gap, r)| {
                let corner = (angle, *r);
                angle += TAU * gap / total;
                corner
            })
            .collect();
        Star {
            origin,
            scale,
            corners,
            damage,
        }
    })
}

impl Star {
    fn points(&self) -> Vec<DVec2> {
        // Near-degenerate corners only near 0: a million from it, an edge of
        // 1e-9 is 8 units in the last place and its direction is noise.
        let damage = if self.origin.length() < 10.0 {
            &self.damage[..]
        } else {
            &[]
        };
        let mut points: Vec<DVec2> = self
            .corners
            .iter()
            .map(|&(a, r)| self.origin + DVec2::from_angle(a) * r * self.scale)
            .collect();
        for damage in damage {
            let n = points.len();
            match *damage {
                Damage::AlmostCollinear(i) => {
                    let (a, b) = (points[i % n], points[(i + 1) % n]);
                    let off = (b - a).perp().normalize_or_zero() * 1e-12 * self.scale;
                    points.insert(i % n + 1, a.lerp(b, 0.37) + off);
                }
                Damage::TinyEdge(i) => {
                    let a = points[i % n];
                    let toward = (points[(i + 1) % n] - a).normalize_or_zero();
                    points.insert(i % n + 1, a + toward * 1e-9 * self.scale);
                }
            }
        }
        points
    }
}

proptest! {
    #![proptest_config(config(1024))]

    /// The boundary goes to ρ = 1, the centre to 0, ρ grows along every ray
    /// (linearly: ρ(O + t (P − O)) = t), and w and dw/dρ are 0 on the
    /// boundary and of second and first order next to it.
    #[test]
    fn the_disk_map_of_a_star_shaped_polygon(star in star()) {
        let points = star.points();
        let boundary = Boundary::new(points.clone());
        // Near-degenerate corners may be merged; what remains must still
        // make a region, since the polygon is star-shaped.
        let boundary = boundary.unwrap_or_else(|e| panic!("{e}: {points:?}"));
        // Star-shaped from its origin, but the map's centre is the area
        // centroid: only those star-shaped from it too are regions.
        let region = Region::new(boundary);
        prop_assume!(region.is_ok());
        let region = region.unwrap();
        let map = RadialMap::new(&region);
        let centre = map.centre();
        // ρ is exact to the uncertainty of its input times its own slope:
        // boundary points closer than 1e-9 of the size are one point (and a
        // point next to an edge that short may be read in its neighbour's
        // sector), and coordinates far from 0 carry their rounding. The slope
        // is large where an edge is seen almost edge-on from O: a polygon a
        // million from 0 then loses 6.5e-7.
        let (lo, hi) = region.boundary().bounding_box();
        let size = (hi - lo).max_element();
        let uncertainty = 1e-8 * size + 4e-16 * centre.length();
        let slope = |x: DVec2| {
            let h = 1e-6 * size;
            [DVec2::X, DVec2::Y, -DVec2::X, -DVec2::Y]
                .iter()
                .map(|&e| (map.rho(x + e * h) - map.rho(x)).abs() / h)
                .fold(0.0, f64::max)
        };
        let tolerance_at = |x: DVec2| 4.0 * uncertainty * slope(x) + 1e-12;
        prop_assert_eq!(map.rho(centre), 0.0);
        for (i, &p) in region.boundary().points().iter().enumerate() {
            let next = region.boundary().points()[(i + 1) % region.boundary().len()];
            for q in [p, p.lerp(next, 0.5), p.lerp(next, 0.999)] {
                let tolerance = (1..=16)
                    .map(|k| tolerance_at(centre + (q - centre) * (k as f64 / 16.0)))
                    .fold(0.0, f64::max);
                let rho = map.rho(q);
                prop_assert!((rho - 1.0).abs() <= tolerance, "ρ = {} on the boundary at {:?}", rho, q);
                prop_assert!(weight(rho) <= 4.0 * tolerance * tolerance, "w = {}", weight(rho));
                prop_assert!(weight_slope(rho).abs() <= 8.0 * tolerance, "dw/dρ = {}", weight_slope(rho));
                // Along the ray O → q: increasing, and equal to the fraction.
                let mut last = 0.0;
                for k in 1..=16 {
                    let t = k as f64 / 16.0;
                    let r = map.rho(centre + (q - centre) * t);
                    prop_assert!(r > last, "ρ falls along the ray to {:?}: {} then {}", q, last, r);
                    prop_assert!((r - t).abs() <= tolerance, "ρ = {} at t = {}", r, t);
                    last = r;
                }
                // Just inside: w of second order, dw/dρ of first.
                let inside = map.rho(centre + (q - centre) * (1.0 - 1e-3));
                prop_assert!((1.0 - inside - 1e-3).abs() <= tolerance);
                let gap = 1.0 - inside;
                prop_assert!(weight(inside) <= 4.0 * gap * gap && weight_slope(inside).abs() <= 8.0 * gap);
            }
        }
    }
}

/// One edit of the history.
#[derive(Debug, Clone)]
enum Step {
    /// A triangle round a chart point, with a force q_z (or along the normal).
    Apply {
        at: (f64, f64),
        size: f64,
        q: f64,
        normal: bool,
    },
    Undo,
    Redo,
    Reset,
}

fn steps() -> impl Strategy<Value = Vec<Step>> {
    let apply = (
        -0.5..0.5f64,
        -0.5..0.5f64,
        0.2..0.6f64,
        -150.0..150.0f64,
        any::<bool>(),
    )
        .prop_map(|(x, y, size, q, normal)| Step::Apply {
            at: (x, y),
            size,
            q,
            normal,
        });
    proptest::collection::vec(
        prop_oneof![4 => apply, 3 => Just(Step::Undo), 2 => Just(Step::Redo), 1 => Just(Step::Reset)],
        1..24,
    )
}

/// Draws and applies one step's region on `scene` (false if it is refused).
fn apply(scene: &mut Scene, surface: BuiltinSurface, step: &Step) -> bool {
    let Step::Apply {
        at,
        size,
        q,
        normal,
    } = *step
    else {
        unreachable!()
    };
    let (lo, hi) = surface.domain();
    let middle = (lo + hi) * 0.5;
    let span = hi - lo;
    for k in 0..3 {
        let a = TAU * k as f64 / 3.0 + 0.3;
        let p = middle + span * (DVec2::new(at.0, at.1) * 0.5 + DVec2::from_angle(a) * size * 0.5);
        scene.add_chart_point(p).unwrap();
    }
    let load = if normal {
        Load::Normal(q)
    } else {
        Load::Fixed(DVec3::new(0.0, 0.0, q))
    };
    scene.set_plate(Material::PAPER_BASE, load).unwrap();
    if scene.close().is_err() {
        scene.clear();
        return false;
    }
    scene.apply().unwrap();
    true
}

proptest! {
    #![proptest_config(config(256))]

    /// After any sequence of applies, undos, redos and resets, the mesh is
    /// bit for bit the mesh a fresh scene gets from applying, in order,
    /// only the steps still done.
    #[test]
    fn history_equals_a_replay_from_scratch(surface in 0usize..3, steps in steps()) {
        let surface = [BuiltinSurface::Plane, BuiltinSurface::Dome, BuiltinSurface::Wave][surface];
        let mut scene = Scene::new(surface, 24);
        let (mut done, mut undone): (Vec<&Step>, Vec<&Step>) = (Vec::new(), Vec::new());
        for step in &steps {
            match step {
                Step::Apply { .. } => {
                    if apply(&mut scene, surface, step) {
                        done.push(step);
                        undone.clear();
                    }
                }
                Step::Undo => {
                    prop_assert_eq!(scene.undo(), !done.is_empty());
                    undone.extend(done.pop());
                }
                Step::Redo => {
                    prop_assert_eq!(scene.redo(), !undone.is_empty());
                    done.extend(undone.pop());
                }
                Step::Reset => {
                    prop_assert_eq!(scene.reset(), done.len());
                    while let Some(s) = done.pop() {
                        undone.push(s);
                    }
                }
            }
            prop_assert_eq!((scene.undo_depth(), scene.redo_depth()), (done.len(), undone.len()));
        }
        let mut replay = Scene::new(surface, 24);
        for step in &done {
            prop_assert!(apply(&mut replay, surface, step));
        }
        prop_assert!(position_bits(&scene) == position_bits(&replay), "the history and the replay differ");
    }
}

/// A number of at most 7 significant digits with no exponent: what a link
/// writes, so that it reads back as itself.
fn short(lo: i64, hi: i64, scale: f64) -> impl Strategy<Value = f64> {
    (lo..=hi).prop_map(move |n| n as f64 / scale)
}

/// Specs whose boundary points lie within ±`reach` in the chart.
fn spec(reach: i64) -> impl Strategy<Value = SceneSpec> {
    let start = prop_oneof![
        (0usize..6, proptest::option::of(1u32..=48)).prop_map(|(s, res)| (
            None,
            Some(BuiltinSurface::ALL[s].name().to_string()),
            res
        )),
        (0usize..4).prop_map(|p| (
            Some(["fig3", "fig4c", "fig5c", "fig6a"][p].to_string()),
            None,
            None
        )),
    ];
    let coordinate = move || short(-reach, reach, 1000.0);
    let points = proptest::collection::vec((coordinate(), coordinate()), 0..8).prop_map(|p| {
        p.into_iter()
            .map(|(x, y)| DVec2::new(x, y))
            .collect::<Vec<_>>()
    });
    let material = (
        proptest::option::of(short(1, 1_000_000, 10.0)),
        proptest::option::of(short(-999, 999, 1000.0)),
        proptest::option::of(short(1, 9999, 10000.0)),
    );
    let force = (
        proptest::option::of(short(-500_000, 500_000, 1000.0)),
        proptest::option::of(0usize..4),
    );
    let camera = proptest::option::of((
        short(-3141, 3141, 1000.0),
        short(-1500, 1500, 1000.0),
        short(1, 5000, 1000.0),
    ));
    let views = proptest::option::of(proptest::sample::subsequence(
        plate_sculpt::scene::link::VIEWS.to_vec(),
        0..=plate_sculpt::scene::link::VIEWS.len(),
    ));
    let region = (
        proptest::sample::select(Model::ALL.to_vec()),
        proptest::sample::select(MapChoice::ALL.to_vec()),
        proptest::option::of(proptest::sample::select(Axis::ALL.to_vec())),
    );
    (
        start,
        points,
        any::<bool>(),
        material,
        force,
        camera,
        views,
        region,
    )
        .prop_map(
            |(
                (preset, surface, resolution),
                points,
                closed,
                (e, nu, h),
                (q, dir),
                camera,
                views,
                (model, map, mirror),
            )| {
                SceneSpec {
                    preset,
                    surface,
                    resolution,
                    closed: closed && points.len() >= 3,
                    boundary: SpecBoundary::Chart(points),
                    material: [e, nu, h],
                    force: ForceSpec::Along {
                        q,
                        direction: dir.map(|d| ForceDirection::ALL[d]),
                    },
                    camera: camera.map(|(y, p, z)| [y, p, z]),
                    views,
                    settings: Settings {
                        model,
                        map,
                        mirror,
                        ..Settings::default()
                    },
                    // tests/suite/paint.rs has the painted load's round trip.
                    load: Vec::new(),
                }
            },
        )
}

proptest! {
    #![proptest_config(config(256))]

    /// A scene's link reads back as the same scene.
    #[test]
    fn a_scene_through_its_link_is_the_same_scene(spec in spec(3000)) {
        let link = spec.to_link();
        let (back, warnings) = SceneSpec::from_link(&link).unwrap_or_else(|e| panic!("{link}: {e}"));
        prop_assert!(warnings.is_empty());
        prop_assert_eq!(back, spec, "{}", link);
    }
}

proptest! {
    #![proptest_config(config(96))]

    /// Every link the page accepts gives the same readouts again through
    /// the link the page then shares (Copy link). The points stay within
    /// ±1.5 so that none is moved to another period of a wrapping chart
    /// (which is the same point, written with other digits).
    #[test]
    fn an_accepted_link_reproduces_its_readouts(spec in spec(1500)) {
        // No figure (each has its own grid) and a coarse grid: speed.
        let spec = SceneSpec { preset: None, resolution: Some(spec.resolution.unwrap_or(16).min(16)), ..spec };
        // The large model's Newton solve at the default 20 000 solve
        // vertices takes minutes in a debug build: its links are checked
        // by the round trip above and by edges.rs, here it stands in as the
        // linear plate.
        let spec = match spec.settings.model {
            Model::Large => SceneSpec { settings: Settings { model: Model::Exact, ..spec.settings }, ..spec },
            _ => spec,
        };
        let link = spec.to_link();
        let viewport = Viewport::new(640.0, 480.0, 1.0);
        let mut first = Session::new(BuiltinSurface::Plane, viewport);
        if first.load_state(&link).is_err() {
            return Ok(());
        }
        let shared = first.share_state("mapping,colours");
        let mut second = Session::new(BuiltinSurface::Plane, viewport);
        second.load_state(&shared).unwrap_or_else(|e| panic!("{link} shared as {shared}: {e}"));
        prop_assert_eq!(timeless(first.readouts()), timeless(second.readouts()), "{} shared as {}", link, shared);
    }
}

/// Readouts without the exact solve's wall-clock time, the one field two
/// equal scenes may differ in.
fn timeless(mut readouts: plate_sculpt::scene::Readouts) -> plate_sculpt::scene::Readouts {
    if let Some(exact) = readouts.exact.as_mut() {
        exact.seconds = 0.0;
    }
    if let Some(large) = readouts.large.as_mut() {
        large.seconds = 0.0;
    }
    readouts
}
