//! The scene target: a list of edits in any order, with any numbers (NaN,
//! infinities, 1e308), on any surface or on a fuzzed mesh file, checked
//! after every edit.
//!
//! - Every edit either succeeds or leaves the scene exactly as it was (its
//!   points, region, plate, mesh positions and history depths).
//! - The readouts stay finite, and so do the mesh and its deformation.
//! - Undo, redo and reset give back bit-identical positions: each state is
//!   compared with a copy taken when it was last current.

use crate::oracle;
use arbitrary::Arbitrary;
use glam::{DVec2, DVec3, Vec2, Vec3};
use plate_sculpt::geometry::camera::OrbitCamera;
use plate_sculpt::geometry::mirror::Axis;
use plate_sculpt::geometry::pick;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::io::{self, MeshFormat};
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::scene::{
    HISTORY_LIMIT, MapChoice, Model, Refine, Scene, Shading, SolveMode, teaching,
};
use plate_sculpt::solve::job::{RegionJob, SolveFailure};

/// The finest grid the target builds: fine enough for regions with
/// vertices inside, coarse enough for thousands of edits a second.
const MAX_RESOLUTION: u32 = 24;

/// The most edits one input runs.
const MAX_EDITS: usize = 64;

/// One edit, as a visitor (or a caller of the API) could make it.
#[derive(Debug, Arbitrary)]
pub enum Edit {
    /// A boundary point by chart coordinates, anything at all.
    ChartPoint(f64, f64),
    /// A chart point in the built-in charts' range, to make regions likely.
    NearChartPoint(i8, i8),
    /// The surface point closest to a point in space.
    PointNear(f32, f32, f32),
    /// A click: a ray through a canvas pixel of a camera framing the mesh.
    Click {
        /// Pixel, in 1/256 of the canvas (so that most land on the mesh).
        x: u8,
        /// Pixel, in 1/256 of the canvas.
        y: u8,
        /// Camera yaw.
        yaw: i8,
        /// Camera pitch.
        pitch: i8,
    },
    /// A ray from anywhere in any direction.
    Ray([f32; 3], [f32; 3]),
    /// Close the boundary.
    Close,
    /// Backspace.
    RemoveLast,
    /// Escape.
    Clear,
    /// E, μ, h and a load: fixed (q_x, q_y, q_z) or along the normal.
    Plate {
        /// E, μ, h.
        material: [f64; 3],
        /// The load's components.
        q: [f64; 3],
        /// Along the normal (with q_z) instead of fixed.
        normal: bool,
    },
    /// A plausible plate: E in 1..=65536, μ in (-1, 1), h and q scaled.
    NicePlate(u16, i8, u8, i16),
    /// Apply.
    Apply,
    /// Undo.
    Undo,
    /// Redo.
    Redo,
    /// Reset.
    Reset,
    /// Another built-in surface at a coarse grid.
    Surface(u8, u8),
    /// A mesh file (the format by number, then its bytes).
    Import(u8, Vec<u8>),
    /// A small mesh file written by this program, then its bytes changed at one place.
    ImportDamaged(u8, u16, u8),
    /// A query at a point in space.
    Query(f32, f32, f32),
    /// A query at chart coordinates.
    QueryChart(f64, f64),
    /// The mapping inset and the profile of the boundary being drawn.
    Teaching,
    /// The mesh as a file in every format.
    Export,
    /// The model shown: paper, size-aware or exact (by number).
    Model(u8),
    /// The disk map asked for: auto, radial or harmonic (by number).
    Map(u8),
    /// The mirror across x, y or z, or (any other number) off.
    Mirror(u8),
    /// Colour by the difference from the exact plate, or by displacement.
    Difference(bool),
    /// Also solve the exact plate to compare.
    Compare(bool),
    /// Refinement of small mesh regions: auto, off, or to this many vertices.
    Refine(u16),
    /// A dab of the load brush at a point in space (taken away with the flag).
    Paint([f32; 3], bool),
    /// The uniform load again.
    ResetLoad,
    /// The solves the region needs, through the worker's byte codec and
    /// back; then one of them fails (by number), as a worker's would.
    Jobs(u8),
}

/// What must not change when an edit fails: its points, region, plate,
/// mesh positions and history depths, as Debug text (in which NaN equals NaN).
fn fingerprint(scene: &Scene) -> String {
    format!(
        "{:?}",
        (
            scene.points(),
            scene.region().is_some(),
            scene.material(),
            scene.load(),
            scene.painted_load(),
            scene.mesh().positions(),
            scene.undo_depth(),
            scene.redo_depth(),
        )
    )
}

/// The scene and copies of its mesh at every depth of its history.
struct Run {
    scene: Scene,
    /// Positions before each applied step still held (oldest first).
    done: Vec<Vec<Vec3>>,
    /// Positions after each undone step (last undone last).
    undone: Vec<Vec<Vec3>>,
}

impl Run {
    fn new(scene: Scene) -> Self {
        Run {
            scene,
            done: Vec::new(),
            undone: Vec::new(),
        }
    }

    fn positions(&self) -> Vec<Vec3> {
        self.scene.mesh().positions().to_vec()
    }

    /// The positions the history holds as current: where a region is
    /// refined, the mesh it was drawn on (the refinement is the region's,
    /// and goes with it on undo, redo and reset).
    fn current(&self) -> Vec<Vec3> {
        match self.scene.region().and_then(|r| r.refinement.as_ref()) {
            Some((_, drawn)) => drawn.positions().to_vec(),
            None => self.positions(),
        }
    }

    /// A new scene, keeping the plate as the page does.
    fn replace(&mut self, scene: Scene) {
        let mut scene = deferred(scene);
        scene
            .set_plate(self.scene.material(), self.scene.load())
            .expect("a plate usable on one scene is usable on another");
        *self = Run::new(scene);
    }
}

/// Solves left to a worker, in every build: the same edits then do the
/// same in the fuzz build (without the solver) and in `cargo test`'s
/// replay (with it), and the `Jobs` edit sees them.
fn deferred(mut scene: Scene) -> Scene {
    scene.set_solve_mode(SolveMode::Deferred);
    scene
}

/// Runs the edits and checks the scene after each.
pub fn run(edits: &[Edit]) {
    let mut run = Run::new(deferred(Scene::new(BuiltinSurface::Plane, 8)));
    for edit in edits.iter().take(MAX_EDITS) {
        step(&mut run, edit);
        check(&run.scene);
    }
}

fn check(scene: &Scene) {
    oracle::check_readouts(&scene.readouts(), "scene");
    assert!(scene.mesh().positions().iter().all(|p| p.is_finite()));
    assert!(scene.mesh().normals().iter().all(|n| n.is_finite()));
    assert!(scene.deformed_positions().iter().all(|p| p.is_finite()));
    assert_eq!(scene.undo_depth(), scene.readouts().undo);
    assert!(scene.undo_depth() <= HISTORY_LIMIT);
}

/// Runs `edit`, and if it fails, checks that nothing changed.
fn refusable<E: std::fmt::Display>(run: &mut Run, edit: impl FnOnce(&mut Scene) -> Result<(), E>) {
    attempt(run, edit);
}

/// [`refusable`], saying whether the edit was made.
fn attempt<E: std::fmt::Display>(
    run: &mut Run,
    edit: impl FnOnce(&mut Scene) -> Result<(), E>,
) -> bool {
    let before = fingerprint(&run.scene);
    match edit(&mut run.scene) {
        Ok(()) => true,
        Err(e) => {
            let message = e.to_string();
            assert!(!message.is_empty() && !message.contains('\n'), "{message}");
            assert_eq!(
                fingerprint(&run.scene),
                before,
                "a refused edit changed the scene ({message})"
            );
            false
        }
    }
}

fn step(run: &mut Run, edit: &Edit) {
    match *edit {
        Edit::ChartPoint(s, t) => refusable(run, |s_| s_.add_chart_point(DVec2::new(s, t))),
        Edit::NearChartPoint(s, t) => refusable(run, |scene| {
            scene.add_chart_point(DVec2::new(s as f64 / 32.0, t as f64 / 32.0))
        }),
        Edit::PointNear(x, y, z) => refusable(run, |s| s.add_point_near(Vec3::new(x, y, z))),
        Edit::Click { x, y, yaw, pitch } => {
            let (lo, hi) = run.scene.mesh().bounds();
            let mut camera = OrbitCamera::framing(lo, hi);
            camera.orbit(yaw as f32, pitch as f32, 100.0);
            let size = Vec2::new(256.0, 256.0);
            let ray = camera.ray_through(Vec2::new(x as f32, y as f32), size);
            if let Some(hit) = pick::raycast(run.scene.mesh(), &ray) {
                refusable(run, |s| s.add_point(hit));
            }
        }
        Edit::Ray(origin, direction) => {
            let ray = plate_sculpt::geometry::camera::Ray {
                origin: Vec3::from_array(origin),
                direction: Vec3::from_array(direction),
            };
            if let Some(hit) = pick::raycast(run.scene.mesh(), &ray) {
                refusable(run, |s| s.add_point(hit));
            }
        }
        Edit::Close => refusable(run, Scene::close),
        Edit::RemoveLast => {
            run.scene.remove_last_point();
        }
        Edit::Clear => run.scene.clear(),
        Edit::Plate {
            material: [e, nu, h],
            q,
            normal,
        } => {
            let load = if normal {
                Load::Normal(q[2])
            } else {
                Load::Fixed(DVec3::from_array(q))
            };
            refusable(run, |s| {
                let material = Material::new(e, nu, h).map_err(|e| e.to_string())?;
                s.set_plate(material, load).map_err(|e| e.to_string())
            });
        }
        Edit::NicePlate(e, nu, h, q) => {
            let material =
                Material::new(1.0 + e as f64, nu as f64 / 128.5, (1.0 + h as f64) / 256.0);
            if let Ok(material) = material {
                let load = Load::Fixed(DVec3::new(0.0, 0.0, q as f64 / 16.0));
                refusable(run, |s| s.set_plate(material, load));
            }
        }
        Edit::Apply => {
            // A refined region's refinement is part of its apply: undone,
            // the mesh is the one the region was drawn on.
            let before = run.current();
            let expected = run.scene.region().map(|_| run.scene.deformed_positions());
            // An apply is refused while the region waits for a solve.
            let applied = attempt(run, Scene::apply);
            if let (true, Some(expected)) = (applied, expected) {
                assert_eq!(
                    run.positions(),
                    expected,
                    "apply is not the deformation shown"
                );
                run.done.push(before);
                if run.done.len() > HISTORY_LIMIT {
                    run.done.remove(0);
                }
                run.undone.clear();
            }
        }
        Edit::Undo => undo(run),
        Edit::Redo => {
            let before = run.current();
            if run.scene.redo() {
                let after = run.undone.pop().expect("a redo without an undo");
                assert!(run.positions() == after, "redo gives other positions");
                run.done.push(before);
            } else {
                assert!(run.undone.is_empty());
            }
        }
        Edit::Reset => {
            let depth = run.scene.undo_depth();
            // With nothing to undo, a reset changes nothing (a refined
            // region stays drawn on its refinement).
            let mut after = if depth == 0 {
                run.positions()
            } else {
                run.current()
            };
            assert_eq!(run.scene.reset(), depth);
            // Undone one by one, last first: each step's after is the next
            // one's before.
            while let Some(before) = run.done.pop() {
                run.undone.push(after);
                after = before;
            }
            assert!(
                run.positions() == after,
                "reset does not give the first mesh back"
            );
        }
        Edit::Surface(which, resolution) => {
            let surface = BuiltinSurface::ALL[which as usize % BuiltinSurface::ALL.len()];
            let resolution = 1 + resolution as u32 % MAX_RESOLUTION;
            run.replace(Scene::new(surface, resolution));
        }
        Edit::Import(format, ref bytes) => import(run, format, bytes),
        Edit::ImportDamaged(format, at, value) => {
            let format = MeshFormat::ALL[format as usize % 4];
            let mut bytes = io::export(&BuiltinSurface::Dome.tessellate(3), format);
            let at = at as usize % bytes.len();
            bytes[at] = value;
            import(run, format as u8, &bytes);
        }
        Edit::Query(x, y, z) => {
            let q = run.scene.query(Vec3::new(x, y, z));
            assert!(q.rho.is_none_or(|r| r >= 0.0), "ρ = {:?}", q.rho);
        }
        Edit::QueryChart(s, t) => {
            let q = run.scene.query_chart(DVec2::new(s, t));
            assert!(
                q.rho.is_none_or(|r| r.is_nan() || r >= 0.0),
                "ρ = {:?}",
                q.rho
            );
        }
        Edit::Teaching => {
            if let Ok((view, profile)) = teaching::of(&run.scene) {
                assert!(view.contours.iter().flatten().all(|p| p.is_finite()));
                assert!(view.boundary.iter().all(|p| p.is_finite()));
                assert!(profile.weight.iter().all(|w| w.is_finite()));
                assert!(profile.distance.iter().all(|d| d.is_finite()));
            }
            let _ = run.scene.boundary_polyline();
            let _ = run.scene.applied_boundary_polylines();
        }
        Edit::Export => {
            let mesh = run
                .scene
                .export_mesh()
                .expect("a scene's mesh with its deformation exports");
            for format in MeshFormat::ALL {
                let bytes = io::export(&mesh, format);
                let back = io::import(&bytes, &format!("export.{}", format.extension()))
                    .unwrap_or_else(|e| panic!("an export does not read back: {e}"));
                assert_eq!(back.mesh.triangle_count(), mesh.triangle_count());
            }
        }
        Edit::Model(k) => refusable(run, |s| {
            s.set_model(Model::ALL[k as usize % Model::ALL.len()])
        }),
        Edit::Map(k) => refusable(run, |s| {
            s.set_map_choice(MapChoice::ALL[k as usize % MapChoice::ALL.len()])
        }),
        Edit::Mirror(k) => refusable(run, |s| s.set_mirror(Axis::ALL.get(k as usize).copied())),
        Edit::Difference(on) => refusable(run, |s| {
            s.set_shading(if on {
                Shading::Difference
            } else {
                Shading::Displacement
            })
        }),
        Edit::Compare(on) => refusable(run, |s| s.set_compare(on)),
        Edit::Paint(at, remove) => refusable(run, |s| {
            s.paint_load(glam::Vec3::from_array(at).as_dvec3(), remove)
        }),
        Edit::ResetLoad => run.scene.reset_load(),
        Edit::Refine(n) => run.scene.set_refine(match n {
            0 => Refine::Auto,
            1 => Refine::Off,
            // Bounded so that one close stays well under the target's timeout.
            n => Refine::Vertices(n as usize % 4096),
        }),
        Edit::Jobs(which) => {
            let jobs = run.scene.jobs();
            for job in &jobs {
                let bytes = job.encode();
                let back = RegionJob::decode(&bytes)
                    .unwrap_or_else(|e| panic!("a job does not read back: {e}"));
                assert!(back.encode() == bytes, "a job reads back as another");
            }
            if let Some(job) = jobs.get(which as usize) {
                let before = fingerprint(&run.scene);
                assert!(run.scene.fail(SolveFailure {
                    generation: job.generation,
                    part: job.part,
                    message: "the solver gave up".into(),
                }));
                assert_eq!(
                    fingerprint(&run.scene),
                    before,
                    "a failed solve changed the scene"
                );
                assert!(run.scene.solve_failure().is_some());
            }
        }
    }
}

fn undo(run: &mut Run) {
    let before = run.current();
    if run.scene.undo() {
        let expected = run.done.pop().expect("an undo without an apply");
        assert!(run.positions() == expected, "undo gives other positions");
        run.undone.push(before);
    } else {
        assert!(run.done.is_empty());
    }
}

fn import(run: &mut Run, format: u8, bytes: &[u8]) {
    let format = MeshFormat::ALL[format as usize % 4];
    let name = format!("fuzzed.{}", format.extension());
    if let Some(imported) = oracle::check_import(bytes, &name) {
        run.replace(Scene::imported(imported, name));
    }
}
