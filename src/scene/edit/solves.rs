//! The scene's side of the solves: which model is shown, which disk map is
//! asked for, the mirror, and the jobs a closed region needs (a harmonic
//! map, the exact plate) — run at once where this build has the solver, or
//! handed to a shell that runs them elsewhere (the browser's worker) and
//! brings the answers back.

use super::region::{self, Plan, RegionPart, SolvedField};
use crate::geometry::mirror::{Axis, MirrorPlane};
use crate::plate::{Edge, InPlane, Load};
use crate::scene::{
    MapChoice, MapKind, Model, Refine, Scene, SceneError, Settings, Shading, SolveMode,
};
use crate::solve::job::{Domain, LargeSpec, RegionJob, RegionSolution, SolveFailure};
use glam::{DVec2, DVec3};

impl Scene {
    /// Shows (and will apply) `model`; the region's weights follow, once
    /// what the model needs is solved.
    pub fn set_model(&mut self, model: Model) -> Result<(), SceneError> {
        self.settings.model = model;
        self.reweigh();
        self.solve_inline()
    }

    /// Holds the region's edge clamped or simply supported: the closed
    /// forms take its shape at once, the solves are made again.
    pub fn set_edge(&mut self, edge: Edge) -> Result<(), SceneError> {
        self.settings.edge = edge;
        self.reweigh();
        self.solve_inline()
    }

    /// Holds the edge in its plane or lets it slide (the large plate is
    /// solved again).
    pub fn set_in_plane(&mut self, in_plane: InPlane) -> Result<(), SceneError> {
        self.settings.in_plane = in_plane;
        self.reweigh();
        self.solve_inline()
    }

    /// What the closed region is shown and solved for now.
    pub fn plan(&self) -> Plan {
        let (axis, load, normal_load) = match self.load {
            Load::Fixed(q) => (q.normalize_or(DVec3::Z), q.length(), false),
            Load::Normal(q) => (DVec3::Z, q, true),
        };
        Plan {
            model: self.settings.model,
            shading: self.settings.shading,
            edge: self.settings.edge,
            poisson_ratio: self.material.poisson_ratio(),
            large: LargeSpec {
                youngs_modulus: self.material.youngs_modulus(),
                thickness: self.material.thickness(),
                load,
                axis,
                in_plane: self.settings.in_plane,
                paint: self.paint.key(),
            },
            normal_load,
            mirror: self.settings.mirror.map(Axis::unit),
            paint: self.paint.key(),
        }
    }

    /// After the plate's parameters change: the shapes that depend on
    /// them (the simply supported closed form on μ, the large plate on
    /// all) are shown and solved again.
    pub(crate) fn plate_changed(&mut self) {
        let plan = self.plan();
        let stale = self.closed.as_ref().is_some_and(|r| {
            plan.edge == Edge::SimplySupported
                || r.parts.iter().any(|p| {
                    (p.large.is_some() && !p.large_current(&plan))
                        || (p.exact.is_some() && !p.exact_current(&plan))
                })
        });
        if stale {
            self.reweigh();
            // A failure is the part's to show (Scene::solve_failure); the
            // parameters themselves were accepted.
            let _ = self.solve_inline();
        }
    }

    /// Whether the shown weights depend on the plate's parameters beyond
    /// m (the simply supported shape on μ, the large plate on all), so
    /// that a shell uploads them again after a slider.
    pub fn weights_follow_plate(&self) -> bool {
        self.closed.is_some()
            && (self.settings.edge == Edge::SimplySupported || self.settings.model == Model::Large)
    }

    /// Asks for a disk map; a closed region closes again with it (and on
    /// failure, the map choice and the region stay as they were).
    pub fn set_map_choice(&mut self, choice: MapChoice) -> Result<(), SceneError> {
        let before = self.settings.map;
        self.settings.map = choice;
        self.reclose().inspect_err(|_| self.settings.map = before)
    }

    /// Turns the mirror on across `axis` (through the surface's or the
    /// mesh's centre) or off; a closed region closes again with it, and on
    /// failure (an asymmetric surface, an overlap) nothing changes.
    pub fn set_mirror(&mut self, axis: Option<Axis>) -> Result<(), SceneError> {
        if let (Some(axis), Some(surface)) = (axis, self.base_surface()) {
            surface.mirror_chart(axis).map_err(SceneError::Mirror)?;
        }
        let before = self.settings.mirror;
        self.settings.mirror = axis;
        self.reclose()
            .inspect_err(|_| self.settings.mirror = before)
    }

    /// The axis the mirror uses when turned on without one: x on the
    /// built-in surfaces (the one every surface but the wave and the plane's
    /// z is symmetric across, y for the wave), the longest horizontal
    /// extent of a mesh.
    pub fn default_mirror_axis(&self) -> Axis {
        match self.base_surface() {
            Some(surface) => [Axis::X, Axis::Y]
                .into_iter()
                .find(|&a| surface.mirror_chart(a).is_ok())
                .unwrap_or(Axis::X),
            None => {
                let (lo, hi) = self.mesh.bounds();
                MirrorPlane::for_box(lo.as_dvec3(), hi.as_dvec3(), None).axis
            }
        }
    }

    /// Colours by the displacement, or by the difference from the exact
    /// plate (which is then solved).
    pub fn set_shading(&mut self, shading: Shading) -> Result<(), SceneError> {
        self.settings.shading = shading;
        self.reweigh();
        self.solve_inline()
    }

    /// Also solves the exact plate when another model is shown (to compare).
    pub fn set_compare(&mut self, compare: bool) -> Result<(), SceneError> {
        self.settings.compare = compare;
        self.solve_inline()
    }

    /// Runs solves at once or hands them out; [`SolveMode::Inline`] needs
    /// a build with the solver.
    pub fn set_solve_mode(&mut self, mode: SolveMode) {
        self.solve_mode = mode;
    }

    /// Sets the vertices of a chart region's solve mesh (for the next close).
    pub fn set_solve_vertices(&mut self, vertices: u32) {
        self.settings.solve_vertices = vertices.clamp(64, crate::solve::job::MAX_SOLVE_VERTICES);
    }

    /// Sets how small regions on a mesh are refined (from the next close).
    pub fn set_refine(&mut self, refine: Refine) {
        self.settings.refine = match refine {
            Refine::Vertices(n) => Refine::Vertices(n.clamp(1, Refine::MAX_VERTICES)),
            other => other,
        };
    }

    /// Sets every setting that differs from the scene's, one after the
    /// other through its own setter (the refinement and the solve mesh,
    /// then compare, model, map, mirror and shading), so that a closed
    /// region is solved, reweighed or closed again only for what changed.
    /// Stops at the first setting refused (an asymmetric surface for the
    /// mirror, a map the region cannot take); those before it stay set.
    pub fn set_settings(&mut self, settings: Settings) -> Result<(), SceneError> {
        let Settings {
            model,
            map,
            mirror,
            shading,
            compare,
            solve_vertices,
            refine,
            edge,
            in_plane,
            tool,
            brush_radius,
        } = settings;
        // The shells' input, not the scene's: kept, nothing to redo.
        self.settings.tool = tool;
        self.settings.brush_radius = brush_radius;
        let now = self.settings;
        if refine != now.refine {
            self.set_refine(refine);
        }
        if solve_vertices != now.solve_vertices {
            self.set_solve_vertices(solve_vertices);
        }
        if compare != now.compare {
            self.set_compare(compare)?;
        }
        if model != now.model {
            self.set_model(model)?;
        }
        if edge != now.edge {
            self.set_edge(edge)?;
        }
        if in_plane != now.in_plane {
            self.set_in_plane(in_plane)?;
        }
        if map != now.map {
            self.set_map_choice(map)?;
        }
        if mirror != now.mirror {
            self.set_mirror(mirror)?;
        }
        if shading != now.shading {
            self.set_shading(shading)?;
        }
        Ok(())
    }

    /// True while the region waits for a solve the model needs.
    pub fn solving(&self) -> bool {
        let plan = self.plan();
        self.closed.as_ref().is_some_and(|r| {
            r.solving(&plan)
                || ((self.settings.compare || self.settings.shading.needs_exact())
                    && r.parts
                        .iter()
                        .any(|p| p.exact_for(&plan).is_none() && p.failure.is_none()))
                || (self.settings.compare
                    && r.parts
                        .iter()
                        .any(|p| !p.large_current(&plan) && p.failure.is_none()))
        })
    }

    /// The solves the closed region still needs, as (region generation,
    /// part) pairs: what [`Scene::jobs`] would build, without building it
    /// (a shell asks after every edit, and a job copies the surface).
    pub fn job_keys(&self) -> Vec<(u64, u32)> {
        let Some(region) = &self.closed else {
            return Vec::new();
        };
        self.pending()
            .into_iter()
            .map(|p| (region.generation, p.part as u32))
            .collect()
    }

    /// The solves the closed region still needs, as jobs to run elsewhere.
    pub fn jobs(&self) -> Vec<RegionJob> {
        self.pending()
            .into_iter()
            .filter_map(|p| self.job_for(p))
            .collect()
    }

    /// The job for part `part` of region `generation`, if it still needs one.
    pub fn job(&self, generation: u64, part: u32) -> Option<RegionJob> {
        let region = self.closed.as_ref()?;
        if region.generation != generation {
            return None;
        }
        self.pending()
            .into_iter()
            .find(|p| p.part == part as usize)
            .and_then(|p| self.job_for(p))
    }

    /// Which parts of the closed region need a solve, and of what.
    fn pending(&self) -> Vec<Pending> {
        let Some(region) = &self.closed else {
            return Vec::new();
        };
        let plan = self.plan();
        // The large model's readouts compare it with the linear plate.
        let want_exact = self.settings.model.is_solved()
            || self.settings.compare
            || self.settings.shading.needs_exact();
        let want_large = self.settings.model == Model::Large || self.settings.compare;
        region
            .parts
            .iter()
            .enumerate()
            .filter_map(|(k, p)| {
                let harmonic = p.kind == MapKind::Harmonic && p.harmonic.is_none();
                // (Solved again for new moments when only μ changed, and
                // for a newly painted load: the φ shown meanwhile is the
                // last one.)
                let exact = want_exact && !p.exact_current(&plan);
                let large = want_large && !p.large_current(&plan);
                if p.failure.is_some() || !(harmonic || exact || large) {
                    return None;
                }
                Some(Pending {
                    part: k,
                    exact,
                    large,
                })
            })
            .collect()
    }

    fn job_for(&self, pending: Pending) -> Option<RegionJob> {
        let region = self.closed.as_ref()?;
        let plan = self.plan();
        let p = region.parts.get(pending.part)?;
        // A solve answers both at once; a second one repeats the map.
        let harmonic = p.kind == MapKind::Harmonic;
        let domain = match &p.chart.faces {
            Some(faces) => self.mesh_domain(p, faces),
            None => Domain::Chart {
                polygon: p.chart.boundary.points().to_vec(),
                surface: self.sculpted()?.clone(),
            },
        };
        Some(RegionJob {
            generation: region.generation,
            part: pending.part as u32,
            harmonic,
            exact: pending.exact,
            targets: if p.chart.faces.is_some() {
                Vec::new()
            } else {
                p.target_charts(&self.mesh)
            },
            domain,
            solve_vertices: self.settings.solve_vertices,
            support: plan.support_for(p),
            large: pending.large.then(|| plan.large_for(p)),
            paint: self.paint.clone(),
        })
    }

    fn mesh_domain(&self, part: &RegionPart, faces: &[u32]) -> Domain {
        let local = |v: u32| {
            part.targets
                .binary_search(&v)
                .map(|i| i as u32)
                .unwrap_or(0)
        };
        let positions = part
            .targets
            .iter()
            .map(|&v| self.mesh.positions()[v as usize].as_dvec3())
            .collect();
        let triangles = faces
            .iter()
            .map(|&f| self.mesh.triangles()[f as usize].map(local))
            .collect();
        let boundary = match &part.chart.trace {
            crate::map::outline::Trace::Vertices(loop_) => {
                loop_.iter().map(|&v| local(v)).collect()
            }
            crate::map::outline::Trace::Chart(_) => Vec::new(),
        };
        Domain::Mesh {
            positions,
            triangles,
            boundary,
            chart: part.target_charts(&self.mesh),
        }
    }

    /// Takes a solve's answer: true if it was for the current region (an
    /// answer for an older boundary is dropped and changes nothing).
    pub fn finish(&mut self, solution: RegionSolution) -> Result<bool, SceneError> {
        let Some(region) = &mut self.closed else {
            return Ok(false);
        };
        if solution.generation != region.generation {
            return Ok(false);
        }
        let Some(part) = region.parts.get_mut(solution.part as usize) else {
            return Ok(false);
        };
        if !answers_part(&solution, part.targets.len()) {
            return Err(SceneError::Solve(
                "the solver's answer does not fit the region (other vertices, or numbers that are not finite)".into(),
            ));
        }
        let field = SolvedField::new(solution.field);
        if let Some(h) = solution.harmonic {
            part.rho = Some(
                h.targets
                    .iter()
                    .map(|uv| uv.length().min(2.0) as f32)
                    .collect(),
            );
            part.harmonic = Some(h);
            if part.kind == MapKind::Harmonic {
                let centre_chart = part.centre_chart();
                part.estimate = region::estimate_for(&part.chart, centre_chart, None);
            }
        }
        if let Some(e) = solution.exact {
            part.exact = Some(e);
        }
        if let Some(l) = solution.large {
            part.large = Some(l);
        }
        part.field = Some(field);
        part.exact_centre = part.read_exact_centre();
        self.reweigh();
        Ok(true)
    }

    /// Takes a solve's failure: the region shows what it can, and the
    /// message is the scene's to say.
    pub fn fail(&mut self, failure: SolveFailure) -> bool {
        let Some(region) = &mut self.closed else {
            return false;
        };
        if failure.generation != region.generation {
            return false;
        }
        match region.parts.get_mut(failure.part as usize) {
            Some(part) => {
                part.failure = Some(failure.message);
                true
            }
            None => false,
        }
    }

    /// Why a solve failed for the current region, if one did.
    pub fn solve_failure(&self) -> Option<&str> {
        self.closed
            .as_ref()?
            .parts
            .iter()
            .find_map(|p| p.failure.as_deref())
    }

    /// Recomputes the shown weights (after a model, a shading or an answer).
    pub(super) fn reweigh(&mut self) {
        let plan = self.plan();
        if let Some(region) = &mut self.closed {
            region.reweigh(&self.mesh, &plan);
        }
    }

    /// Closes a closed region again (after a map or mirror change).
    fn reclose(&mut self) -> Result<(), SceneError> {
        if self.closed.is_none() {
            return Ok(());
        }
        self.close()
    }

    /// Runs what the region needs now, in a build with the solver and in
    /// [`SolveMode::Inline`]; else leaves it to [`Scene::jobs`].
    pub(super) fn solve_inline(&mut self) -> Result<(), SceneError> {
        if self.solve_mode != SolveMode::Inline {
            return Ok(());
        }
        #[cfg(feature = "solver")]
        {
            for job in self.jobs() {
                match crate::solve::run::run(&job, clock(), &mut |_| true) {
                    Ok(solution) => {
                        self.finish(solution)?;
                    }
                    Err(failure) => {
                        let message = failure.message.clone();
                        self.fail(failure);
                        return Err(SceneError::Solve(message));
                    }
                }
            }
        }
        Ok(())
    }
}

/// Seconds since some fixed moment, where the platform has a clock the
/// standard library can read (not the browser's wasm32).
#[cfg(feature = "solver")]
fn clock() -> Option<fn() -> f64> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        fn seconds() -> f64 {
            use std::time::Instant;
            thread_local!(static START: Instant = Instant::now());
            START.with(|s| s.elapsed().as_secs_f64())
        }
        Some(seconds)
    }
    #[cfg(target_arch = "wasm32")]
    {
        None
    }
}

/// Whether a solution fits a part of `targets` vertices: one value per
/// target and per field vertex, triangles within the field, finite numbers
/// (an answer from elsewhere is checked before any of it is indexed).
fn answers_part(solution: &RegionSolution, targets: usize) -> bool {
    let field = &solution.field;
    let n = field.chart.len();
    let finite2 = |v: &[DVec2]| v.iter().all(|p| p.is_finite());
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let mesh_ok = finite2(&field.chart)
        && field
            .triangles
            .iter()
            .all(|t| t.iter().all(|&i| (i as usize) < n));
    let harmonic_ok = solution.harmonic.as_ref().is_none_or(|h| {
        h.targets.len() == targets
            && h.field.len() == n
            && finite2(&h.targets)
            && finite2(&h.field)
            && h.centre_point.is_finite()
            && h.centre_chart.is_finite()
    });
    let exact_ok = solution.exact.as_ref().is_none_or(|e| {
        e.targets.len() == targets
            && e.field.len() == n
            && finite(&e.targets)
            && finite(&e.field)
            && e.max.is_finite()
            && e.max_at.is_finite()
            && e.max_chart.is_finite()
            && e.moment_max.is_finite()
            && e.moment_targets.len() == targets
            && finite(&e.moment_targets)
    });
    let large_ok = solution.large.as_ref().is_none_or(|l| {
        l.targets.len() == targets
            && l.field.len() == n
            && finite(&l.targets)
            && finite(&l.field)
            && l.max.is_finite()
            && l.max_at.is_finite()
            && l.moment_max.is_finite()
            && l.moment_targets.len() == targets
            && finite(&l.moment_targets)
    });
    mesh_ok && harmonic_ok && exact_ok && large_ok
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use crate::solve::job::{ExactAnswer, Field};
    use glam::DVec3;

    #[test]
    fn settings_set_together_change_in_order_and_stop_at_the_first_refusal() {
        // The wave is not symmetric across x: its mirror is refused after
        // the model is set and before the shading.
        let mut scene = Scene::new(BuiltinSurface::Wave, 16);
        scene.set_solve_mode(SolveMode::Deferred);
        let settings = Settings {
            model: Model::SizeAware,
            mirror: Some(Axis::X),
            shading: Shading::Difference,
            solve_vertices: 10,
            ..Settings::default()
        };
        let err = scene.set_settings(settings).unwrap_err();
        assert!(matches!(err, SceneError::Mirror(_)), "{err}");
        assert_eq!(scene.model(), Model::SizeAware);
        assert_eq!(scene.solve_vertices(), 64, "clamped as its own setter does");
        assert_eq!(scene.mirror(), None);
        assert_eq!(scene.shading(), Shading::Displacement);
        let fine = Settings {
            mirror: Some(Axis::Y),
            ..settings
        };
        scene.set_settings(fine).unwrap();
        assert_eq!(
            scene.settings(),
            Settings {
                solve_vertices: 64,
                ..fine
            }
        );
    }

    /// A deferred scene with a closed triangle waiting for its exact plate.
    fn waiting() -> (Scene, RegionJob) {
        let mut scene = Scene::new(BuiltinSurface::Plane, 16);
        scene.set_solve_mode(SolveMode::Deferred);
        scene.set_model(Model::Exact).unwrap();
        for p in [[-0.5, -0.4], [0.5, -0.4], [0.0, 0.5]] {
            scene.add_chart_point(DVec2::from_array(p)).unwrap();
        }
        scene.close().unwrap();
        let job = scene.jobs().pop().expect("the exact plate is a job");
        (scene, job)
    }

    fn answer(
        job: &RegionJob,
        field_values: usize,
        triangle: [u32; 3],
        value: f64,
    ) -> RegionSolution {
        RegionSolution {
            generation: job.generation,
            part: job.part,
            field: Field {
                chart: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
                triangles: vec![triangle],
            },
            harmonic: None,
            exact: Some(ExactAnswer {
                targets: vec![value; job.targets.len()],
                field: vec![value; field_values],
                max: 1.0,
                max_chart: DVec2::ZERO,
                max_at: DVec3::ZERO,
                vertices: 3,
                seconds: 0.0,
                support: job.support,
                moment_max: 0.0,
                moment_at: DVec3::ZERO,
                moment_targets: vec![0.0; job.targets.len()],
                paint: job.paint.key(),
                load_total: 1.0,
                load_max: 1.0,
            }),
            large: None,
        }
    }

    #[test]
    fn an_answer_that_does_not_fit_is_refused_and_the_region_keeps_waiting() {
        let (mut scene, job) = waiting();
        for bad in [
            answer(&job, 2, [0, 1, 2], 0.01),
            answer(&job, 3, [0, 1, 3], 0.01),
            answer(&job, 3, [0, 1, 2], f64::NAN),
        ] {
            let err = scene.finish(bad).unwrap_err();
            assert!(err.to_string().contains("does not fit the region"), "{err}");
            assert!(scene.solving());
        }
        assert!(scene.finish(answer(&job, 3, [0, 1, 2], 0.01)).unwrap());
        assert!(!scene.solving());
    }

    #[cfg(feature = "solver")]
    #[test]
    fn the_centre_read_when_the_answer_comes_is_the_fields_value_there() {
        let (mut scene, job) = waiting();
        let solution = crate::solve::run::run(&job, None, &mut |_| true).unwrap();
        assert!(scene.finish(solution).unwrap());
        let part = &scene.region().unwrap().parts[0];
        let centre = part.exact_centre.expect("read with the answer");
        let indexed = part.exact_at(part.centre_chart()).unwrap();
        assert!(
            centre > 0.0 && (centre - indexed).abs() < 1e-12 * indexed,
            "{centre} vs {indexed}"
        );
    }
}

/// A part of the closed region that needs a solve: which, and of what (the
/// harmonic map goes with any solve of a harmonic part).
#[derive(Debug, Clone, Copy)]
struct Pending {
    part: usize,
    exact: bool,
    large: bool,
}
