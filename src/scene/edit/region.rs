//! A closed region as the scene holds it: one part per drawn boundary (two
//! with the mirror on), each with its disk map (the paper's radial one, or
//! a harmonic one from a solve), the size-aware estimate, the exact plate
//! once solved, and the per-vertex weights of the model shown.
//!
//! Every model is "weights times m": the paper's w = (ρ² − 1)²; the
//! size-aware estimate R⁴ (ρ² − 1)²; the exact plate 64 φ, since its
//! deflection (q / D) φ is 64 m φ. So a slider still changes one number,
//! whatever the model, and switching the model recomputes the weights.

use super::placement::Placement;
use crate::geometry::locate::{self, Locator};
use crate::geometry::mesh::Mesh;
use crate::geometry::periodic::nearest_copy;
use crate::map::outline::RegionChart;
use crate::map::weights::{Entry, Weights};
use crate::plate::{self, Edge, estimate};
use crate::scene::{MapKind, Model, Shading};
use crate::solve::job::{ExactAnswer, Field, HarmonicAnswer, LargeAnswer, LargeSpec, SupportSpec};
use glam::{DVec2, DVec3, Vec2};
use std::borrow::Cow;
use std::sync::OnceLock;

/// What a region is shown and solved for: the model, the colour map, and
/// the plate as the closed forms and the solves need it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// The model asked for.
    pub model: Model,
    /// What the colour map shows.
    pub shading: Shading,
    /// Clamped or simply supported.
    pub edge: Edge,
    /// μ (the simply supported closed form and the solves read it).
    pub poisson_ratio: f64,
    /// The large-deflection plate's parameters, with the axis of the
    /// drawn part (a part reads its own with [`Plan::large_for`]).
    pub large: LargeSpec,
    /// The load acts along each point's normal (each part then has its own axis).
    pub normal_load: bool,
    /// The mirror plane's normal, if the mirror is on.
    pub mirror: Option<glam::DVec3>,
    /// The painted load's [`crate::plate::PaintedLoad::key`] (0: uniform).
    pub paint: u64,
}

impl Plan {
    /// The paper's shape w(ρ) for this edge: (ρ² − 1)² clamped,
    /// (1 − ρ²)((5 + μ)/(1 + μ) − ρ²) simply supported.
    pub fn shape(&self, rho: f64) -> f64 {
        match self.edge {
            Edge::Clamped => plate::weight(rho),
            Edge::SimplySupported => plate::edge::simply_supported_weight(rho, self.poisson_ratio),
        }
    }

    /// The support a part is solved for.
    pub fn support_for(&self, part: &RegionPart) -> SupportSpec {
        SupportSpec {
            edge: self.edge,
            smooth: is_smooth(part.chart.boundary.points()),
            poisson_ratio: self.poisson_ratio,
        }
    }

    /// The large plate's parameters for a part: the load's axis there (its
    /// own normal for a normal load, mirrored on a mirror image).
    pub fn large_for(&self, part: &RegionPart) -> LargeSpec {
        let axis = if self.normal_load {
            part.chart.centre_normal
        } else {
            match (part.mirrored, self.mirror) {
                (true, Some(n)) => self.large.axis - 2.0 * self.large.axis.dot(n) * n,
                _ => self.large.axis,
            }
        };
        LargeSpec { axis, ..self.large }
    }

    /// Whether the large plate is wanted (shown, or compared).
    fn wants_large(&self) -> bool {
        self.model == Model::Large
    }
}

/// 1 / m for the m a large answer was solved with (w = weight · m), 0
/// where it had none.
fn inverse_amplitude(l: &LargeAnswer) -> f64 {
    let rigidity = plate::Material::new(
        l.spec.youngs_modulus,
        l.support.poisson_ratio,
        l.spec.thickness,
    )
    .map_or(f64::NAN, |m| m.rigidity());
    let m = l.spec.load / (64.0 * rigidity);
    if m.is_finite() && m != 0.0 {
        1.0 / m
    } else {
        0.0
    }
}

/// True when a drawn boundary samples a smooth curve rather than a
/// polygon with corners: 13 points or more, each turning by less than 30°
/// (why: a clicked square or hexagon turns by 90° or 60° at its corners,
/// the presets' ellipses and resampled curves by a few degrees at every
/// point). docs/method.md: a polygon's sides are straight and its corners
/// pinned; a smooth curve's curvature enters a simply supported edge.
pub fn is_smooth(polygon: &[DVec2]) -> bool {
    let n = polygon.len();
    n >= 13
        && (0..n).all(|i| {
            let a = polygon[(i + n - 1) % n];
            let b = polygon[i];
            let c = polygon[(i + 1) % n];
            let (u, v) = (b - a, c - b);
            let turn = u.perp_dot(v).atan2(u.dot(v)).abs();
            turn < std::f64::consts::PI / 6.0
        })
}

/// The size-aware estimate of a part: the paper's shape times R⁴.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// R⁴ with R⁻⁴ the mean over angle of |OP|⁻⁴.
    pub factor: f64,
    /// False where the region is not convex, and the estimate poor.
    pub convex: bool,
}

/// A solve's answer kept for reading anywhere in the chart.
#[derive(Debug, Clone)]
pub struct SolvedField {
    /// The solve mesh.
    pub field: Field,
    /// A locator over it, built when first asked for: taking an answer
    /// must stay short on the browser's main thread (a 65 000-vertex
    /// mesh's index is most of it), and only queries and the teaching
    /// views read the field at many points.
    locator: OnceLock<Locator>,
}

impl SolvedField {
    /// The solve mesh, its locator not built yet.
    pub fn new(field: Field) -> Self {
        Self {
            field,
            locator: OnceLock::new(),
        }
    }

    /// The locator over the solve mesh (built on the first call).
    pub fn locator(&self) -> &Locator {
        self.locator.get_or_init(|| self.field.locator())
    }

    /// A locator over only the triangles that reach the chart's horizontal
    /// line at height `y`: what reading the field along that line needs (the
    /// profile), at a few hundred triangles' cost instead of the whole
    /// mesh's index.
    pub fn along_line(&self, y: f64) -> Cow<'_, Locator> {
        if let Some(full) = self.locator.get() {
            return Cow::Borrowed(full);
        }
        let chart = &self.field.chart;
        let reach = |t: &&[u32; 3]| {
            let ys = t.map(|i| chart.get(i as usize).map_or(f64::NAN, |p| p.y));
            let (lo, hi) = (ys[0].min(ys[1]).min(ys[2]), ys[0].max(ys[1]).max(ys[2]));
            // A little slack: a point on a triangle's edge must find it.
            let slack = 1e-9 * (1.0 + y.abs());
            lo - slack <= y && y <= hi + slack
        };
        let crossing: Vec<[u32; 3]> = self.field.triangles.iter().filter(reach).copied().collect();
        Cow::Owned(Locator::new(chart, &crossing))
    }
}

/// Reads a part's ρ and exact w at chart points of one horizontal line
/// ([`RegionPart::along_line`]); points off that line are not found.
pub struct LineReader<'a> {
    part: &'a RegionPart,
    strip: Option<Cow<'a, Locator>>,
}

impl LineReader<'_> {
    /// The ρ of the part's map there; None outside (or before a harmonic
    /// map is solved).
    pub fn rho(&self, chart: DVec2) -> Option<f64> {
        self.part.rho_in(|| self.strip.as_deref(), chart)
    }

    /// 64 φ there, once solved; None outside.
    pub fn exact(&self, chart: DVec2) -> Option<f64> {
        self.part.exact_in(self.strip.as_deref()?, chart)
    }
}

/// One region of the scene: the drawn boundary's, or its mirror image's.
#[derive(Debug, Clone)]
pub struct RegionPart {
    /// The region in its chart.
    pub chart: RegionChart,
    /// The map it uses.
    pub kind: MapKind,
    /// Whether this is the mirror image (a fixed force acts mirrored here).
    pub mirrored: bool,
    /// The display vertices the region covers (the solves are read there).
    pub targets: Vec<u32>,
    /// The chart point of each target, at its copy nearest the region;
    /// None for a radial part on a chart, whose points are the radial
    /// map's nearest copies of the targets' own ([`RegionPart::target_charts`]
    /// makes them when a solve asks: a close at a million vertices would
    /// otherwise write megabytes that the paper's model never reads).
    pub(super) target_chart: Option<Vec<DVec2>>,
    /// The paper's ρ at each target (radial parts at once, harmonic ones
    /// once solved; ≥ 1 outside).
    pub rho: Option<Vec<f32>>,
    /// The harmonic map, once solved.
    pub harmonic: Option<HarmonicAnswer>,
    /// The exact plate, once solved.
    pub exact: Option<ExactAnswer>,
    /// The large-deflection plate, once solved.
    pub large: Option<LargeAnswer>,
    /// The solve mesh of either.
    pub field: Option<SolvedField>,
    /// The exact plate's w = 64 φ at the centre O, read when the answer
    /// (or a harmonic map that moves O) comes in.
    pub exact_centre: Option<f64>,
    /// The size-aware estimate.
    pub estimate: Estimate,
    /// Why a solve failed, if it did.
    pub failure: Option<String>,
}

impl RegionPart {
    /// The region's centre O: the centroid for the radial map, the point
    /// that maps to the disk's centre for the harmonic one (once solved).
    pub fn centre(&self) -> DVec3 {
        match (&self.kind, &self.harmonic) {
            (MapKind::Harmonic, Some(h)) => h.centre_point,
            _ => self.chart.centre_point,
        }
    }

    /// O in the chart.
    pub fn centre_chart(&self) -> DVec2 {
        match (&self.kind, &self.harmonic) {
            (MapKind::Harmonic, Some(h)) => h.centre_chart,
            _ => self.chart.centroid_chart,
        }
    }

    /// The paper's ρ at a chart point of this region, from the map itself;
    /// None outside (or before a harmonic map is solved).
    pub fn rho_at(&self, chart: DVec2) -> Option<f64> {
        self.rho_in(|| self.field.as_ref().map(SolvedField::locator), chart)
    }

    /// [`RegionPart::rho_at`] through `locator` (asked for only by the
    /// harmonic map): the solve mesh's whole index, or a line's.
    fn rho_in<'a>(
        &'a self,
        locator: impl FnOnce() -> Option<&'a Locator>,
        chart: DVec2,
    ) -> Option<f64> {
        let rho = match self.kind {
            MapKind::Radial => self.chart.radial.as_ref().ok()?.rho(chart),
            MapKind::Harmonic => locator()?
                .interpolate_with(&self.harmonic.as_ref()?.field, self.near_copy(chart))?
                .length(),
        };
        (rho <= 1.0 + 1e-9).then_some(rho)
    }

    /// A chart point's copy nearest the region (periodic charts).
    fn near_copy(&self, chart: DVec2) -> DVec2 {
        nearest_copy(chart, self.chart.centroid_chart, self.chart.periods)
    }

    /// Readers of ρ and of the exact plate's w along the chart's horizontal
    /// line through `at` (the profile's line), without the solve mesh's
    /// whole index.
    pub fn along_line(&self, at: DVec2) -> LineReader<'_> {
        let near = self.near_copy(at);
        LineReader {
            part: self,
            strip: self.field.as_ref().map(|f| f.along_line(near.y)),
        }
    }

    /// 64 φ (the exact plate's w) at a chart point, once solved; None outside.
    pub fn exact_at(&self, chart: DVec2) -> Option<f64> {
        self.exact_in(self.field.as_ref()?.locator(), chart)
    }

    /// [`RegionPart::exact_at`] through `locator`.
    fn exact_in(&self, locator: &Locator, chart: DVec2) -> Option<f64> {
        let e = self.exact.as_ref()?;
        Some(64.0 * locator.interpolate(&e.field, self.near_copy(chart))?)
    }

    /// The large plate's weight (its w over the m it was solved with) at
    /// a chart point, once solved for `plan`'s support; None outside.
    pub fn large_at(&self, chart: DVec2, plan: &Plan) -> Option<f64> {
        let (l, f) = (self.large_for(plan)?, self.field.as_ref()?);
        Some(inverse_amplitude(l) * f.locator().interpolate(&l.field, self.near_copy(chart))?)
    }

    /// [`RegionPart::exact_at`] at the centre O, without building the
    /// solve mesh's locator (see [`SolvedField`]): for
    /// [`RegionPart::exact_centre`].
    pub fn read_exact_centre(&self) -> Option<f64> {
        let (e, f) = (self.exact.as_ref()?, self.field.as_ref()?);
        let near_chart = self.near_copy(self.centre_chart());
        let phi =
            locate::interpolate_once(&f.field.chart, &f.field.triangles, &e.field, near_chart)?;
        Some(64.0 * phi)
    }

    /// The chart point of each target, at its copy nearest the region, on
    /// the display mesh the part was drawn on.
    pub fn target_charts(&self, mesh: &Mesh) -> Vec<DVec2> {
        let vertex_chart = self.chart.vertex_chart_on(mesh);
        match (&self.target_chart, &self.chart.radial) {
            (Some(listed), _) => listed.clone(),
            (None, Ok(map)) => self
                .targets
                .iter()
                .map(|&v| map.nearest_copy(vertex_chart[v as usize].as_dvec2()))
                .collect(),
            // Not made: only a radial part leaves its points unlisted.
            (None, Err(_)) => Vec::new(),
        }
    }

    /// Whether the map (radial at once, harmonic once solved) is ready.
    pub fn map_ready(&self) -> bool {
        self.rho.is_some()
    }

    /// The exact answer, if it holds for `plan`'s support.
    pub fn exact_for(&self, plan: &Plan) -> Option<&ExactAnswer> {
        let support = plan.support_for(self);
        self.exact
            .as_ref()
            .filter(|e| e.support.linear_holds_for(&support))
    }

    /// Whether the exact answer is for `plan`'s μ and painted load: a
    /// clamped plate's φ holds for any μ ([`RegionPart::exact_for`]), its
    /// moments (−D (w_xx + μ w_yy), …) do not, so a μ change asks for them
    /// again; a newly painted load asks for φ again (the last one is shown
    /// meanwhile).
    pub fn exact_current(&self, plan: &Plan) -> bool {
        self.exact_for(plan)
            .is_some_and(|e| e.support.poisson_ratio == plan.poisson_ratio && e.paint == plan.paint)
    }

    /// The large answer, if it was solved for `plan`'s support (its
    /// parameters may be older: then it is shown scaled, and solved again).
    pub fn large_for(&self, plan: &Plan) -> Option<&LargeAnswer> {
        let support = plan.support_for(self);
        self.large.as_ref().filter(|l| l.support == support)
    }

    /// Whether the large answer is for exactly `plan`'s parameters.
    pub fn large_current(&self, plan: &Plan) -> bool {
        let spec = plan.large_for(self);
        self.large_for(plan).is_some_and(|l| l.spec == spec)
    }

    /// The stress view's colours: |M| over the largest |M| at every
    /// target, from the large plate's own moments where it is shown and
    /// solved, else the linear plate's (None until it is solved). The
    /// bending stress is 6 |M| / h², so the ratio is the stress's too.
    fn stress_colours(&self, plan: &Plan, model: Model) -> Option<Vec<f32>> {
        let (moments, peak) = match self.large_for(plan).filter(|_| model == Model::Large) {
            Some(l) => (&l.moment_targets, l.moment_max),
            None => self
                .exact_for(plan)
                .map(|e| (&e.moment_targets, e.moment_max))?,
        };
        let inv = 1.0 / peak.abs().max(1e-300);
        Some(
            moments
                .iter()
                .map(|m| (m.abs() * inv).min(1.0) as f32)
                .collect(),
        )
    }

    /// The entries of this part for `plan`'s model (None while what it
    /// needs is being solved), coloured by its shading.
    pub fn entries(&self, plan: &Plan, model: Model) -> Option<Vec<Entry>> {
        let rho = self.rho.as_ref()?;
        // Per target: the solved values and what turns one into the weight
        // w (the vertex moves by w m); read in the loop below, not copied
        // (this runs on the page's main thread when an answer lands).
        let solved: Option<(&[f64], f64)> = match model {
            Model::Exact => Some((&self.exact_for(plan)?.targets, 64.0)),
            Model::Large => {
                let l = self.large_for(plan)?;
                Some((&l.targets, inverse_amplitude(l)))
            }
            _ => None,
        };
        // Per target: the colour, where the shading is not the displacement.
        let colours: Option<Vec<f32>> = match plan.shading {
            Shading::Displacement => None,
            Shading::Difference => self.exact_for(plan).map(|e| {
                let inv = 1.0 / (64.0 * e.max).max(1e-300);
                rho.iter()
                    .zip(&e.targets)
                    .map(|(&r, &phi)| {
                        ((plan.shape(r as f64) - 64.0 * phi).abs() * inv).min(1.0) as f32
                    })
                    .collect()
            }),
            Shading::Stress => self.stress_colours(plan, model),
        };
        let scale = match model {
            Model::SizeAware => self.estimate.factor,
            _ => 1.0,
        };
        Some(
            self.targets
                .iter()
                .enumerate()
                .filter_map(|(k, &vertex)| {
                    let r = rho[k];
                    let (inside, weight) = match solved {
                        Some((values, to_weight)) => {
                            let w = values[k] * to_weight;
                            (w != 0.0 || r < 1.0, w)
                        }
                        None => (r < 1.0, scale * plan.shape(r as f64)),
                    };
                    inside.then(|| Entry {
                        vertex,
                        rho: r.min(0.999_999),
                        weight: weight as f32,
                        colour: colours.as_ref().map(|c| c[k]),
                        mirror: self.mirrored,
                    })
                })
                .collect(),
        )
    }
}

/// A closed region: its parts and the weights of the model shown.
#[derive(Debug, Clone)]
pub struct ClosedRegion {
    /// The parts: the drawn region first, then its mirror image.
    pub parts: Vec<RegionPart>,
    /// The weights shown (the model's where it is ready, else the paper's).
    pub weights: Weights,
    /// Which boundary this is: a solve's answer for another one is dropped.
    pub generation: u64,
    /// The model the weights show.
    pub shown: Model,
    /// A small region on a mesh refined for it, with the mesh before.
    pub refinement: Option<(crate::geometry::refine::Refinement, Mesh)>,
    /// What the readouts show of it, gathered once per change of the
    /// region (not per slider move: a slider stays O(1)).
    pub summary: Summary,
}

/// The readouts of a region that take a pass over its vertices, gathered
/// when the region changes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    /// The paper's largest w over the parts.
    pub paper_weight: f64,
    /// Vertices inside each part.
    pub counts: Vec<usize>,
    /// The exact plate's readouts, once every part is solved.
    pub exact: Option<ExactSummary>,
    /// The large-deflection plate's readouts, once every part is solved.
    pub large: Option<LargeSummary>,
}

impl ClosedRegion {
    /// The first part's map, for callers that know the region is radial.
    pub fn map(&self) -> Option<&crate::map::radial::RadialMap> {
        self.parts.first()?.chart.radial.as_ref().ok()
    }

    /// Per-vertex weights on the scene's mesh.
    pub fn weights(&self) -> &Weights {
        &self.weights
    }

    /// The centre O on the surface (before displacement) of the drawn part.
    pub fn centre(&self) -> DVec3 {
        self.parts[0].centre()
    }

    /// The surface normal at the drawn part's centroid.
    pub fn centre_normal(&self) -> DVec3 {
        self.parts[0].chart.centre_normal
    }

    /// The parts.
    pub fn parts(&self) -> &[RegionPart] {
        &self.parts
    }

    /// True while a map, the exact plate or the large one is being solved
    /// for a part (the large one also while its parameters are older
    /// than `plan`'s).
    pub fn solving(&self, plan: &Plan) -> bool {
        self.parts.iter().any(|p| {
            p.failure.is_none()
                && (!p.map_ready()
                    || (plan.model.is_solved() && !p.exact_current(plan))
                    || (plan.wants_large() && !p.large_current(plan)))
        })
    }

    /// Recomputes the weights for `plan` where every part has what it
    /// needs; else shows the paper's where the maps are ready.
    pub fn reweigh(&mut self, mesh: &Mesh, plan: &Plan) {
        let ready = |m: Model| self.parts.iter().all(|p| p.entries(plan, m).is_some());
        let shown = if ready(plan.model) {
            plan.model
        } else if ready(Model::Paper) {
            Model::Paper
        } else {
            self.weights.recompute_from(mesh, std::iter::empty());
            self.summarise(plan);
            return;
        };
        let entries: Vec<Entry> = self
            .parts
            .iter()
            .flat_map(|p| p.entries(plan, shown).unwrap_or_default())
            .collect();
        self.weights.recompute_from(mesh, entries);
        self.shown = shown;
        self.summarise(plan);
    }

    /// Gathers the readouts that need a pass over the region's vertices.
    pub fn summarise(&mut self, plan: &Plan) {
        // Either edge's shape decreases in ρ up to the boundary and is 0
        // beyond: the largest w is at the least ρ (one evaluation, not one
        // a target).
        let least_rho = self
            .parts
            .iter()
            .filter_map(|p| p.rho.as_ref())
            .flatten()
            .fold(f32::INFINITY, |least, &rho| least.min(rho));
        let paper_weight = plan.shape(least_rho as f64);
        let samples = self.weights.samples();
        let counts = self
            .parts
            .iter()
            .map(|p| {
                // A lone radial part's targets are the weights' inside
                // list: one comparison of two runs of memory, not a lookup
                // a target.
                if p.targets == self.weights.inside() {
                    return p.targets.len();
                }
                p.targets
                    .iter()
                    .filter(|&&v| samples.get(v as usize).is_some_and(|s| s.is_inside()))
                    .count()
            })
            .collect();
        self.summary = Summary {
            paper_weight,
            counts,
            exact: self.exact_summary(paper_weight, plan),
            large: self.large_summary(plan),
        };
    }

    /// The large plate's readouts, once every part is solved for `plan`'s
    /// support.
    pub fn large_summary(&self, plan: &Plan) -> Option<LargeSummary> {
        let answers: Vec<&LargeAnswer> = self
            .parts
            .iter()
            .map(|p| p.large_for(plan))
            .collect::<Option<_>>()?;
        let best = answers
            .iter()
            .copied()
            .max_by(|a, b| a.max.abs().total_cmp(&b.max.abs()))?;
        Some(LargeSummary {
            max: best.max,
            at: best.max_at,
            newton_steps: answers.iter().map(|l| l.newton_steps as usize).sum(),
            seconds: answers.iter().map(|l| l.seconds).sum(),
            membrane_max: answers.iter().map(|l| l.membrane_max).fold(0.0, f64::max),
            // σ = 6 |M| / h² at the faces, h the one each part was solved for.
            stress_max: answers
                .iter()
                .map(|l| 6.0 * l.moment_max.abs() / (l.spec.thickness * l.spec.thickness))
                .fold(0.0, f64::max),
            current: self.parts.iter().all(|p| p.large_current(plan)),
        })
    }

    /// The exact plate's readouts, once every part is solved.
    pub fn exact_summary(&self, paper_max: f64, plan: &Plan) -> Option<ExactSummary> {
        let answers: Vec<(&RegionPart, &ExactAnswer)> = self
            .parts
            .iter()
            .map(|p| Some((p, p.exact_for(plan)?)))
            .collect::<Option<_>>()?;
        let (part, best) = answers
            .iter()
            .copied()
            .max_by(|a, b| a.1.max.total_cmp(&b.1.max))?;
        let w_max = 64.0 * best.max;
        let centre = part.exact_centre.unwrap_or(0.0);
        // The shapes, each over its own largest, at every display vertex.
        let mut paper_largest: f64 = 0.0;
        let mut exact_largest: f64 = 0.0;
        for (p, e) in &answers {
            if let Some(rho) = &p.rho {
                for (k, &r) in rho.iter().enumerate() {
                    paper_largest = paper_largest.max(plan.shape(r as f64));
                    exact_largest = exact_largest.max(e.targets[k]);
                }
            }
        }
        let mut shape: f64 = 0.0;
        for (p, e) in &answers {
            if let Some(rho) = &p.rho {
                for (k, &r) in rho.iter().enumerate() {
                    let a = plan.shape(r as f64) / paper_largest.max(1e-300);
                    let b = e.targets[k] / exact_largest.max(1e-300);
                    shape = shape.max((a - b).abs());
                }
            }
        }
        Some(ExactSummary {
            weight_max: w_max,
            at: best.max_at,
            at_chart: best.max_chart,
            centre_weight: centre,
            ratio: paper_max / w_max,
            shape_linf: shape,
            vertices: answers.iter().map(|(_, e)| e.vertices as usize).sum(),
            seconds: answers.iter().map(|(_, e)| e.seconds).sum(),
            edge: plan.edge,
            moment_max: answers
                .iter()
                .map(|(_, e)| e.moment_max)
                .max_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap_or(0.0),
            moment_at: answers
                .iter()
                .max_by(|a, b| a.1.moment_max.abs().total_cmp(&b.1.moment_max.abs()))
                .map_or(DVec3::ZERO, |(_, e)| e.moment_at),
            load_total: answers.iter().map(|(_, e)| e.load_total).sum(),
            load_max: answers.iter().map(|(_, e)| e.load_max).fold(0.0, f64::max),
        })
    }
}

/// What the large-deflection plate says of a region (lengths, not weights:
/// it is not linear in the load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LargeSummary {
    /// The largest deflection, signed along the load (for the parameters
    /// it was solved with).
    pub max: f64,
    /// Where it is, on the surface.
    pub at: DVec3,
    /// Newton iterations of the solves.
    pub newton_steps: usize,
    /// Seconds the solves took.
    pub seconds: f64,
    /// The largest principal membrane force (force per length).
    pub membrane_max: f64,
    /// The largest bending stress 6 |M| / h² (force per area).
    pub stress_max: f64,
    /// False while a solve for newer parameters is under way.
    pub current: bool,
}

/// What the exact plate says of a region, in weights (times m: lengths).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactSummary {
    /// The largest 64 φ: the exact deflection's maximum over m.
    pub weight_max: f64,
    /// Where it is, on the surface.
    pub at: DVec3,
    /// Where it is, in the chart.
    pub at_chart: DVec2,
    /// 64 φ at the region's centre O.
    pub centre_weight: f64,
    /// The paper's largest weight over the exact one's: how much taller (or
    /// flatter) the paper's spike is than the real plate.
    pub ratio: f64,
    /// The L∞ distance of the two shapes, each divided by its own maximum.
    pub shape_linf: f64,
    /// Vertices of the solve meshes.
    pub vertices: usize,
    /// Seconds the solves took.
    pub seconds: f64,
    /// The edge it was solved with.
    pub edge: Edge,
    /// The principal bending moment of largest magnitude for a unit load
    /// (times q: a moment per length), signed.
    pub moment_max: f64,
    /// Where it is, on the surface.
    pub moment_at: DVec3,
    /// `∫ (1 + s) dA` over the solve meshes: the total load over q (the
    /// area for a uniform load).
    pub load_total: f64,
    /// The largest load factor `1 + s` (1 for a uniform load).
    pub load_max: f64,
}

/// The display vertices a chart region covers: those whose chart point
/// (at its copy nearest the centroid) lies strictly inside the polygon —
/// a vertex on the boundary stays put, whatever a solve's interpolation
/// gives there — with those chart points.
pub fn chart_targets(chart: &RegionChart, vertex_chart: &[Vec2]) -> (Vec<u32>, Vec<DVec2>) {
    let polygon = chart.boundary.points();
    let (lo, hi) = chart.boundary.bounding_box();
    let eps = 1e-9 * (hi - lo).max_element();
    let mut targets = Vec::new();
    let mut target_charts = Vec::new();
    for (i, c) in vertex_chart.iter().enumerate() {
        let copy_chart = nearest_copy(c.as_dvec2(), chart.centroid_chart, chart.periods);
        if copy_chart.cmplt(lo).any() || copy_chart.cmpgt(hi).any() || !copy_chart.is_finite() {
            continue;
        }
        if winding(polygon, copy_chart) != 0 && !on_boundary(polygon, copy_chart, eps) {
            targets.push(i as u32);
            target_charts.push(copy_chart);
        }
    }
    (targets, target_charts)
}

/// True when `p` lies within `eps` of an edge of the closed polygon.
fn on_boundary(polygon: &[DVec2], p: DVec2, eps: f64) -> bool {
    let n = polygon.len();
    (0..n).any(|i| {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let ab = b - a;
        let t = ((p - a).dot(ab) / ab.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        (a + ab * t).distance(p) <= eps
    })
}

/// The winding number of the closed polygon around `p`.
fn winding(polygon: &[DVec2], p: DVec2) -> i32 {
    let n = polygon.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let cross = (b - a).perp_dot(p - a);
        if a.y <= p.y {
            if b.y > p.y && cross > 0.0 {
                w += 1;
            }
        } else if b.y <= p.y && cross < 0.0 {
            w -= 1;
        }
    }
    w
}

/// The size-aware estimate of a region: R⁴ from |OP| in the chart (exact
/// for a flat chart; on a curved surface measured along it where
/// `measure` gives the surface length of the chart segment O → P).
pub fn estimate_for(
    chart: &RegionChart,
    centre: DVec2,
    measure: Option<&dyn Fn(DVec2, DVec2) -> f64>,
) -> Estimate {
    let polygon = chart.boundary.points();
    let convex = estimate::is_convex(polygon);
    let factor = match (measure, &chart.radial) {
        (Some(length), Ok(map)) => {
            let r = estimate::equivalent_radius_from_rays(
                |theta| {
                    let p = map.point_on_ray(centre + DVec2::from_angle(theta), 1.0);
                    length(centre, p)
                },
                256,
            );
            r.map(|r| r.powi(4))
        }
        _ => estimate::equivalent_radius(polygon, centre).map(|r| r.powi(4)),
    };
    Estimate {
        factor: factor.filter(|f| f.is_finite() && *f > 0.0).unwrap_or(1.0),
        convex,
    }
}

/// A region part's readouts in a mesh file's units.
pub fn in_units(value: f64, placement: Placement) -> f64 {
    value / placement.scale
}
