//! Running a [`RegionJob`]: triangulate and lift (a chart domain) or take
//! the mesh as it is, then the harmonic map and the exact plate on it, and
//! read both at the display vertices. The same code runs natively and in
//! the browser's solver worker.

use super::job::{
    Domain, ExactAnswer, Field, HarmonicAnswer, LargeAnswer, MAX_SOLVE_VERTICES, RegionJob,
    RegionSolution, SolveFailure, SupportSpec,
};
use crate::geometry::locate::Locator;
use crate::geometry::surfaces::Parametrization;
use crate::geometry::triangulate::ChartMesh;
use crate::map::harmonic::{HarmonicMap, Weighting, chart_turning};
use crate::plate::Edge;
use crate::plate::exact::moments::{CurvatureRecovery, peak_moment};
use crate::plate::exact::{
    BoundaryShape, FactoredPlate, PlateMesh, SolveOptions, Stage, Support, factor_supported,
};
use crate::plate::large::{
    LargeDeflection, NewtonOptions, membrane_max, solve_large_deflection_with,
};
use crate::plate::material::Material;
use glam::{DVec2, DVec3};
use std::f64::consts::TAU;

/// The ρ of the rings the mapping inset draws.
pub const RINGS: [f64; 3] = [0.25, 0.5, 0.75];
/// Rays the mapping inset draws, evenly spaced in disk angle.
pub const RAYS: usize = 8;

/// Where a running job is, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// Meshing the region.
    Mesh,
    /// Solving for the harmonic map.
    Harmonic,
    /// A stage of the exact solve.
    Exact(Stage),
    /// A Newton iteration of the large-deflection solve (from 1).
    Large(u32),
    /// Reading the answers at the display vertices.
    Evaluate,
}

impl Progress {
    /// A rough fraction of the whole job done when this step starts.
    pub fn fraction(self) -> f64 {
        match self {
            Progress::Mesh => 0.0,
            Progress::Harmonic => 0.15,
            Progress::Exact(Stage::Assemble) => 0.3,
            Progress::Exact(Stage::Analyse) => 0.4,
            Progress::Exact(Stage::Factor) => 0.5,
            Progress::Exact(Stage::Solve) => 0.9,
            // Way's disk takes about 17 iterations: the bar creeps on past them.
            Progress::Large(k) => 0.5 + 0.4 * (1.0 - 0.9f64.powi(k as i32)),
            Progress::Evaluate => 0.95,
        }
    }

    /// What the step is, for a status line.
    pub fn label(self) -> &'static str {
        match self {
            Progress::Mesh => "meshing the region",
            Progress::Harmonic => "solving for the harmonic map",
            Progress::Exact(Stage::Assemble) => "assembling the plate's bi-Laplacian",
            Progress::Exact(Stage::Analyse) => "ordering the unknowns",
            Progress::Exact(Stage::Factor) => "factoring (sparse Cholesky)",
            Progress::Exact(Stage::Solve) => "solving",
            Progress::Large(_) => "Newton iterations of the large-deflection plate",
            Progress::Evaluate => "reading the solution at the display vertices",
        }
    }
}

/// The solve mesh of a job: positions, triangles, boundary loop and chart.
#[derive(Clone)]
struct SolveMesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    boundary: Vec<u32>,
    chart: Vec<DVec2>,
    /// True when the surface is its chart (a plane not yet sculpted).
    flat: bool,
}

/// Runs `job`. `clock` (seconds) times it where the platform has one;
/// `progress` is told each step and stops the job by returning false.
pub fn run(
    job: &RegionJob,
    clock: Option<fn() -> f64>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RegionSolution, SolveFailure> {
    Runner::default().run(job, clock, progress)
}

/// Runs jobs and keeps what the last region's solve built — its mesh, its
/// map, its factored plate — so that the next job for the same region that
/// differs only in its load (a painted stroke, a new q for the large plate)
/// skips the meshing and the factorisation: the exact plate is then two
/// triangular solves. The browser's worker holds one for its lifetime.
#[derive(Default)]
pub struct Runner {
    kept: Option<Kept>,
}

/// What a [`Runner`] keeps of a region.
struct Kept {
    /// The job's bytes with what may change between its solves cleared.
    key: Vec<u8>,
    mesh: SolveMesh,
    locator: Locator,
    harmonic: Option<HarmonicAnswer>,
    /// The factored plate, with the support it holds.
    factored: Option<(Support, FactoredPlate)>,
    /// The moments' recovery on the flattened mesh, with the edge and the
    /// load's axis (which sets the plane) it was built for.
    recovery: Option<(Edge, DVec3, CurvatureRecovery)>,
}

/// What makes two jobs the same region: all but the load, the parameters
/// and what is asked.
fn region_key(job: &RegionJob) -> Vec<u8> {
    RegionJob {
        harmonic: false,
        exact: false,
        large: None,
        support: SupportSpec::default(),
        paint: crate::plate::PaintedLoad::UNIFORM,
        ..job.clone()
    }
    .encode()
}

impl Runner {
    /// Runs `job` as [`run`] does, reusing what this runner kept where the
    /// job is for the same region.
    pub fn run(
        &mut self,
        job: &RegionJob,
        clock: Option<fn() -> f64>,
        progress: &mut dyn FnMut(Progress) -> bool,
    ) -> Result<RegionSolution, SolveFailure> {
        let key = region_key(job);
        if self.kept.as_ref().is_some_and(|k| k.key != key) {
            self.kept = None; // another region: free its factor first.
        }
        let result = run_kept(job, key, &mut self.kept, clock, progress);
        if result.is_err() {
            self.kept = None;
        }
        result
    }
}

fn run_kept(
    job: &RegionJob,
    key: Vec<u8>,
    kept: &mut Option<Kept>,
    clock: Option<fn() -> f64>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RegionSolution, SolveFailure> {
    let fail = |message: String| SolveFailure {
        generation: job.generation,
        part: job.part,
        message,
    };
    let cancelled = || fail("the solve was cancelled".into());
    let now = || clock.map_or(0.0, |c| c());
    let started = now();
    if !progress(Progress::Mesh) {
        return Err(cancelled());
    }
    if kept.is_none() {
        let mesh = solve_mesh(job).map_err(&fail)?;
        let locator = Field {
            chart: mesh.chart.clone(),
            triangles: mesh.triangles.clone(),
        }
        .locator();
        *kept = Some(Kept {
            key,
            mesh,
            locator,
            harmonic: None,
            factored: None,
            recovery: None,
        });
    }
    let Some(kept) = kept.as_mut() else {
        return Err(fail("the solve mesh was not kept".into()));
    };
    let mesh = &kept.mesh;
    let locator = &kept.locator;
    let mesh_targets = matches!(job.domain, Domain::Mesh { .. });
    let mut harmonic = None;
    if job.harmonic && kept.harmonic.is_some() {
        harmonic = kept.harmonic.clone();
    } else if job.harmonic {
        if !progress(Progress::Harmonic) {
            return Err(cancelled());
        }
        let turning = chart_turning(&mesh.chart, &mesh.boundary);
        let map = HarmonicMap::with_turning(
            &mesh.positions,
            &mesh.triangles,
            &mesh.boundary,
            Weighting::MeanValue,
            turning,
        )
        .map_err(|e| fail(format!("the harmonic map: {e}")))?;
        let uv = map.uv().to_vec();
        let targets = if mesh_targets {
            uv.clone()
        } else {
            job.targets
                .iter()
                .map(|&p| locator.interpolate_with(&uv, p).unwrap_or(OUTSIDE))
                .collect()
        };
        let centre = map.centre();
        let tri = mesh.triangles[centre.triangle as usize];
        let w = centre.barycentric;
        let centre_chart = mesh.chart[tri[0] as usize] * w.x
            + mesh.chart[tri[1] as usize] * w.y
            + mesh.chart[tri[2] as usize] * w.z;
        let rings = RINGS
            .iter()
            .map(|&r| map.ring_of(r, &mesh.chart).unwrap_or_default())
            .collect();
        let rays = (0..RAYS)
            .map(|k| {
                map.ray_of(TAU * k as f64 / RAYS as f64, &mesh.chart)
                    .unwrap_or_default()
            })
            .collect();
        harmonic = Some(HarmonicAnswer {
            targets,
            field: uv,
            centre_chart,
            centre_point: centre.position,
            rings,
            rays,
        });
        kept.harmonic = harmonic.clone();
    }
    let fixed = fixed_mask(mesh.positions.len(), &mesh.boundary);
    let plate = PlateMesh {
        positions: mesh.positions.clone(),
        triangles: mesh.triangles.clone(),
        fixed,
    };
    let support = support_of(&job.support);
    // The moments and the large plate read the mesh in a plane: the one
    // across its mean normal (the chart itself for a flat surface).
    let axis = job.large.map_or(DVec3::Z, |l| l.axis);
    let plane = Plane::of(&plate, axis);
    let flat = plane.flatten(&plate);
    let wants_moments = job.exact || job.large.is_some();
    if wants_moments
        && !kept
            .recovery
            .as_ref()
            .is_some_and(|(edge, at, _)| *edge == job.support.edge && *at == axis)
    {
        kept.recovery = Some((
            job.support.edge,
            axis,
            CurvatureRecovery::new(&flat.mesh, job.support.edge),
        ));
    }
    let read = |values: &[f64]| -> Vec<f64> {
        if mesh_targets {
            values.to_vec()
        } else {
            job.targets
                .iter()
                .map(|&p| locator.interpolate(values, p).unwrap_or(0.0))
                .collect()
        }
    };
    // The load's factor at each solve vertex (None: uniform).
    let shape = job.paint.factors(&mesh.positions);
    let mut exact = None;
    if job.exact {
        let options = SolveOptions {
            clock,
            ..SolveOptions::default()
        };
        let reuse = kept
            .factored
            .as_ref()
            .is_some_and(|(held, _)| *held == support);
        if !reuse {
            kept.factored = None; // its memory before the next factor's.
            let factored = factor_supported(&plate, &support, &options, &mut |stage| {
                progress(Progress::Exact(stage))
            })
            .map_err(|e| fail(format!("the exact plate: {e}")))?;
            kept.factored = Some((support.clone(), factored));
        }
        let Some((_, factored)) = kept.factored.as_ref() else {
            return Err(fail("the exact plate's factor was not kept".into()));
        };
        if !progress(Progress::Exact(Stage::Solve)) {
            return Err(cancelled());
        }
        let phi = factored
            .phi(shape.as_deref())
            .map_err(|e| fail(format!("the exact plate: {e}")))?;
        let solution = crate::plate::exact::ExactSolution {
            phi,
            timings: factored.timings,
            stats: factored.stats,
        };
        if !progress(Progress::Evaluate) {
            return Err(cancelled());
        }
        let peak = solution
            .refined_max(&plate)
            .ok_or_else(|| fail("the exact plate has no free vertex".into()))?;
        let max_chart = if mesh.flat {
            peak.position.truncate()
        } else {
            mesh.chart[peak.vertex as usize]
        };
        // w = (q / D) φ, so φ with D = 1 gives the moments of a unit load.
        let Some((_, _, recovery)) = kept.recovery.as_ref() else {
            return Err(fail("the moments' recovery was not kept".into()));
        };
        let unit = recovery.moments(&solution.phi, 1.0, job.support.poisson_ratio);
        let unit = along_boundary_mean(&unit, &mesh.boundary);
        let moment = peak_moment(&flat.mesh, &unit);
        exact = Some(ExactAnswer {
            targets: read(&solution.phi),
            moment_targets: read(&largest_principal(&unit)),
            field: solution.phi,
            max: peak.value,
            max_chart,
            max_at: peak.position,
            vertices: mesh.positions.len() as u32,
            seconds: now() - started,
            support: job.support,
            moment_max: moment.map_or(0.0, |m| m.moment),
            moment_at: moment.map_or(DVec3::ZERO, |m| mesh.positions[m.vertex as usize]),
            paint: job.paint.key(),
            load_total: factored.load_integral(shape.as_deref()),
            load_max: shape
                .as_deref()
                .map_or(1.0, |s| s.iter().copied().fold(0.0, f64::max)),
        });
    }
    let mut large = None;
    if let Some(spec) = job.large {
        let large_started = now();
        let material = Material::new(
            spec.youngs_modulus,
            job.support.poisson_ratio,
            spec.thickness,
        )
        .map_err(|e| fail(format!("the large-deflection plate: {e}")))?;
        let problem = LargeDeflection {
            mesh: &flat.mesh,
            support: support.clone(),
            in_plane: spec.in_plane,
            material,
            load: spec.load * plane.along,
            load_shape: shape.as_deref(),
            initial_height: flat.height.as_deref(),
        };
        let solution =
            solve_large_deflection_with(&problem, &NewtonOptions::default(), &mut |step| {
                progress(Progress::Large(step.iteration as u32))
            })
            .map_err(|e| fail(format!("the large-deflection plate: {e}")))?;
        if !progress(Progress::Evaluate) {
            return Err(cancelled());
        }
        let (vertex, &max) = solution
            .w
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .ok_or_else(|| fail("the large-deflection plate has no vertex".into()))?;
        // The large plate's own moments: D and μ are the solve's, w its answer.
        let Some((_, _, recovery)) = kept.recovery.as_ref() else {
            return Err(fail("the moments' recovery was not kept".into()));
        };
        let bending = recovery.moments(&solution.w, material.rigidity(), job.support.poisson_ratio);
        let bending = along_boundary_mean(&bending, &mesh.boundary);
        let moment = peak_moment(&flat.mesh, &bending);
        large = Some(LargeAnswer {
            targets: read(&solution.w),
            moment_targets: read(&largest_principal(&bending)),
            moment_max: moment.map_or(0.0, |m| m.moment),
            membrane_max: membrane_max(&problem, &solution),
            newton_steps: solution.newton_iterations() as u32,
            field: solution.w,
            max,
            max_chart: mesh.chart[vertex],
            max_at: mesh.positions[vertex],
            seconds: now() - large_started,
            support: job.support,
            spec,
        });
    }
    Ok(RegionSolution {
        generation: job.generation,
        part: job.part,
        field: Field {
            chart: mesh.chart.clone(),
            triangles: mesh.triangles.clone(),
        },
        harmonic,
        exact,
        large,
    })
}

/// The moments with each boundary vertex's replaced by the mean of it and
/// its two neighbours on either side along the loop (why: on the solve mesh's resampled
/// boundary the recovered edge moment scatters from vertex to vertex by
/// about ten percent, each vertex's mass and cotangents their own; the
/// scatter averages out along the edge, the smooth edge moment does not).
fn along_boundary_mean(
    moments: &[crate::plate::exact::moments::Moment],
    boundary: &[u32],
) -> Vec<crate::plate::exact::moments::Moment> {
    let mut out = moments.to_vec();
    let n = boundary.len();
    if n < 5 {
        return out;
    }
    for k in 0..n {
        let at = |j: usize| {
            moments
                .get(boundary[j] as usize)
                .copied()
                .unwrap_or_default()
        };
        let window = [n - 2, n - 1, 0, 1, 2].map(|d| at((k + d) % n));
        if let Some(m) = out.get_mut(boundary[k] as usize) {
            m.mx = window.iter().map(|w| w.mx).sum::<f64>() / 5.0;
            m.my = window.iter().map(|w| w.my).sum::<f64>() / 5.0;
            m.mxy = window.iter().map(|w| w.mxy).sum::<f64>() / 5.0;
        }
    }
    out
}

/// Each vertex's principal moment of largest magnitude, signed; 0 where
/// the fit had no answer (a degenerate neighbourhood's NaN would make the
/// page refuse the whole solve).
fn largest_principal(moments: &[crate::plate::exact::moments::Moment]) -> Vec<f64> {
    moments
        .iter()
        .map(|m| m.largest_principal())
        .map(|m| if m.is_finite() { m } else { 0.0 })
        .collect()
}

/// The plate library's support for a job's.
fn support_of(spec: &SupportSpec) -> Support {
    Support {
        edge: spec.edge,
        shape: if spec.smooth {
            BoundaryShape::Smooth
        } else {
            BoundaryShape::Polygon
        },
        poisson_ratio: spec.poisson_ratio,
    }
}

/// The plane a solve mesh is read in: through its centroid, across its
/// mean normal turned towards the load's axis.
struct Plane {
    origin: DVec3,
    normal: DVec3,
    e1: DVec3,
    e2: DVec3,
    /// The cosine between the load's axis and the normal: the share of the
    /// load that acts across the plate.
    along: f64,
}

/// A mesh in a plane, with each vertex's height above it.
struct Flat {
    mesh: PlateMesh,
    /// None where every height is zero (a flat plate).
    height: Option<Vec<f64>>,
}

impl Plane {
    fn of(mesh: &PlateMesh, axis: DVec3) -> Self {
        let p = &mesh.positions;
        let mut normal = DVec3::ZERO;
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| p.get(i as usize).copied().unwrap_or_default());
            normal += (b - a).cross(c - a);
        }
        let mut normal = normal.try_normalize().unwrap_or(DVec3::Z);
        if normal.dot(axis) < 0.0 {
            normal = -normal;
        }
        let origin = p.iter().sum::<DVec3>() / p.len().max(1) as f64;
        let (e1, e2) = if normal.abs_diff_eq(DVec3::Z, 1e-12) {
            (DVec3::X, DVec3::Y) // the chart's own axes on the plane
        } else {
            normal.any_orthonormal_pair()
        };
        Plane {
            origin,
            normal,
            e1,
            e2,
            along: axis.normalize_or_zero().dot(normal),
        }
    }

    fn flatten(&self, mesh: &PlateMesh) -> Flat {
        let mut largest: f64 = 0.0;
        let mut extent: f64 = 0.0;
        let mut heights = Vec::with_capacity(mesh.positions.len());
        let positions = mesh
            .positions
            .iter()
            .map(|&q| {
                let d = q - self.origin;
                let h = d.dot(self.normal);
                largest = largest.max(h.abs());
                extent = extent.max(d.length());
                heights.push(h);
                DVec3::new(d.dot(self.e1), d.dot(self.e2), 0.0)
            })
            .collect();
        Flat {
            mesh: PlateMesh {
                positions,
                triangles: mesh.triangles.clone(),
                fixed: mesh.fixed.clone(),
            },
            height: (largest > 1e-9 * extent).then_some(heights),
        }
    }
}

/// The disk point a target outside the solve mesh gets: off the disk.
pub const OUTSIDE: DVec2 = DVec2::new(2.0, 0.0);

fn fixed_mask(n: usize, boundary: &[u32]) -> Vec<bool> {
    let mut fixed = vec![false; n];
    for &v in boundary {
        if let Some(f) = fixed.get_mut(v as usize) {
            *f = true;
        }
    }
    fixed
}

fn solve_mesh(job: &RegionJob) -> Result<SolveMesh, String> {
    match &job.domain {
        Domain::Chart { polygon, surface } => {
            let target = job.solve_vertices.clamp(64, MAX_SOLVE_VERTICES) as usize;
            let chart = ChartMesh::with_vertices(polygon, target)
                .map_err(|e| format!("meshing the region: {e}"))?;
            let positions = chart.lift(|st| surface.point(st));
            Ok(SolveMesh {
                positions,
                triangles: chart.triangles,
                boundary: chart.boundary,
                chart: chart.points,
                flat: surface.is_flat(),
            })
        }
        Domain::Mesh {
            positions,
            triangles,
            boundary,
            chart,
        } => {
            if chart.len() != positions.len() {
                return Err("the region's chart does not match its vertices".into());
            }
            Ok(SolveMesh {
                positions: positions.clone(),
                triangles: triangles.clone(),
                boundary: boundary.clone(),
                chart: chart.clone(),
                flat: false,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::sculpted::SculptedSurface;
    use crate::geometry::surfaces::BuiltinSurface;

    fn plane_job(polygon: Vec<DVec2>, targets: Vec<DVec2>) -> RegionJob {
        RegionJob {
            generation: 1,
            part: 0,
            harmonic: true,
            exact: true,
            domain: Domain::Chart {
                polygon,
                surface: SculptedSurface::new(BuiltinSurface::Plane, 8),
            },
            targets,
            solve_vertices: 4000,
            support: SupportSpec::default(),
            large: None,
            paint: crate::plate::PaintedLoad::UNIFORM,
        }
    }

    #[test]
    fn a_disk_gives_the_closed_form_and_the_identity_map() {
        let polygon: Vec<DVec2> = (0..128)
            .map(|k| DVec2::from_angle(TAU * k as f64 / 128.0))
            .collect();
        let targets = vec![DVec2::ZERO, DVec2::new(0.5, 0.0), DVec2::new(3.0, 0.0)];
        let job = plane_job(polygon, targets);
        let solution = RegionSolution::decode(
            &run(
                &RegionJob::decode(&job.encode()).unwrap(),
                None,
                &mut |_| true,
            )
            .unwrap()
            .encode(),
        )
        .unwrap();
        let exact = solution.exact.unwrap();
        // Δ²φ = 1 on the unit disk: φ = (1 − r²)² / 64.
        assert!((64.0 * exact.max - 1.0).abs() < 5e-3, "{}", exact.max);
        assert!((64.0 * exact.targets[1] - 0.5625).abs() < 5e-3);
        assert_eq!(exact.targets[2], 0.0, "outside the region");
        let harmonic = solution.harmonic.unwrap();
        assert!(harmonic.targets[0].length() < 1e-2);
        assert!((harmonic.targets[1] - DVec2::new(0.5, 0.0)).length() < 1e-2);
        assert_eq!(harmonic.targets[2], OUTSIDE);
        assert!(harmonic.centre_chart.length() < 1e-2);
        assert_eq!(harmonic.rings.len(), 3);
        assert_eq!(harmonic.rays.len(), RAYS);
    }

    #[test]
    fn a_job_stops_when_told() {
        let square = vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        let job = plane_job(square, Vec::new());
        let err = run(&job, None, &mut |p| {
            !matches!(p, Progress::Exact(Stage::Factor))
        })
        .unwrap_err();
        assert!(err.message.contains("cancelled"), "{}", err.message);
        let bad = plane_job(vec![DVec2::ZERO, DVec2::X], Vec::new());
        assert!(
            run(&bad, None, &mut |_| true)
                .unwrap_err()
                .message
                .starts_with("meshing the region")
        );
    }
}
