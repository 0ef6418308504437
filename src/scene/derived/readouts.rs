//! The numbers a shell shows beside the sliders, as one list of named
//! entries, and the sentence that describes the scene for the canvas's
//! text alternative.
//!
//! A new readout is one field and one entry here, its line in
//! [`crate::scene::controls::READOUTS`] (its key, unit and doc; a test holds the
//! two lists equal), plus the element that shows it: the browser's
//! conversion and the page's display go over [`Readouts::entries`] by name.

use crate::plate::{Amplitude, Edge, ForceDirection, InPlane};
use crate::scene::edit::region::{ExactSummary, LargeSummary};
use crate::scene::{MapKind, Model, Placement, Scene, Source};
use glam::DVec3;

/// The numbers shown beside the sliders.
#[derive(Debug, Clone, PartialEq)]
pub struct Readouts {
    /// Flexural rigidity D.
    pub rigidity: f64,
    /// Where O moves: m for a fixed load, m along O's normal for a normal
    /// one (zero-length direction before a region is closed).
    pub amplitude: DVec3,
    /// The signed m of a load along the normal.
    pub normal_amplitude: Option<f64>,
    /// The largest displacement of any mesh vertex.
    pub max_displacement: f64,
    /// Vertices strictly inside the region (0 while the boundary is open).
    pub region_vertices: usize,
    /// The region's centre O on the surface, once the boundary is closed.
    pub centre: Option<DVec3>,
    /// Things that are allowed but worth saying (non-physical μ).
    pub warnings: Vec<String>,
    /// Boundary points placed.
    pub points: usize,
    /// Applied deformations that can be undone.
    pub undo: usize,
    /// Undone deformations that can be redone.
    pub redo: usize,
    /// The units the lengths above are in, in words.
    pub units: String,
    /// The model asked for.
    pub model: Model,
    /// The model the displacement shows (the paper's while the asked one
    /// is being solved).
    pub shown: Model,
    /// The drawn region's disk map, once closed.
    pub map: Option<MapKind>,
    /// Vertices in each region (the drawn one, then its mirror image).
    pub regions: Vec<usize>,
    /// True while a solve the model or the views need is running.
    pub solving: bool,
    /// The paper's largest displacement, |m| times its largest w.
    pub paper_max: f64,
    /// The size-aware estimate of the largest displacement, |m| R⁴.
    pub estimate: Option<f64>,
    /// Why the estimate is poor here, if it is (a region that is not convex).
    pub estimate_warning: Option<String>,
    /// The exact plate, once solved: its weights (times m: lengths).
    pub exact: Option<ExactSummary>,
    /// Why a solve failed, if one did.
    pub failure: Option<String>,
    /// The large-deflection plate, once solved.
    pub large: Option<LargeSummary>,
    /// The shown model's largest displacement over the thickness h.
    pub w_over_h: f64,
    /// The large-deflection plate shown is an earlier solve's, scaled to
    /// the new load, while it is solved again.
    pub updating: bool,
    /// The shown plate's largest bending stress 6 |M| / h²: the large
    /// plate's where it is shown, else the linear plate's, once solved.
    pub stress: Option<f64>,
    /// Why the shown model is outside its theory here (None where it is
    /// within it); in words by its `Display`.
    pub validity: Option<Validity>,
    /// The total load `∫ q (1 + s) dA` over the region, once the linear
    /// plate is solved (q times the area for a uniform load).
    pub load: Option<f64>,
    /// The largest pressure `q (1 + s)` on the region, with `load`.
    pub load_max: Option<f64>,
}

/// Why the shown model is outside its theory: w/h past the small-deflection
/// limit, and what the large-deflection plate makes of the same load. Kept
/// as numbers, put in words only where it is shown (a slider's change reads
/// the readouts every time, and the words are most of their cost).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Validity {
    /// The shown model's largest displacement over the thickness h.
    pub w_over_h: f64,
    /// The large-deflection plate's largest displacement under the same load.
    pub large: f64,
    /// `large` is the solved large-deflection plate's (else the disk's estimate).
    pub solved: bool,
    /// How many times the shown model overstates `large`.
    pub ratio: f64,
}

impl std::fmt::Display for Validity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let how = if self.solved {
            "the large-deflection plate (solved)"
        } else {
            "the disk's large deflection with this edge (an estimate)"
        };
        write!(
            f,
            "w/h = {:.2}: beyond small-deflection theory (w/h ≲ {SMALL_DEFLECTION_LIMIT}); \
             {how} moves {}, so this model overstates it {:.2}×",
            self.w_over_h,
            significant(self.large, 4),
            self.ratio
        )
    }
}

/// Beyond this w/h the small-deflection plate (and the paper's formula,
/// its disk) overstates the deflection by more than about 4 % (Way's
/// clamped disk: 1.04 at w/h = 0.3).
pub const SMALL_DEFLECTION_LIMIT: f64 = 0.3;

/// The linear plate's largest bending stress 6 |M| / h² under the load
/// q: M = q M₁ for the unit load's moment M₁.
pub fn linear_stress(exact: ExactSummary, load: f64, thickness: f64) -> f64 {
    6.0 * (load * exact.moment_max).abs() / (thickness * thickness)
}

/// The cubic coefficient k of the disk's large-deflection relation
/// `w/h + k (w/h)³ = w_linear/h` for each edge: fitted to the
/// axisymmetric von Kármán ODE (tests/suite/axisymmetric.rs, which holds it
/// to Way's series) at q a⁴/(E h⁴) = 10, μ = 0.3, where the ODE gives w/h =
/// 1.05195 (clamped, held), 1.30998 (clamped, sliding), 1.37997 (simply
/// supported, held) and 2.50159 (simply supported, sliding) against the
/// linear 1.70625 and 6.95625. (Timoshenko & Woinowsky-Krieger's energy
/// estimate for the clamped held disk has k = 0.488, 3 % high at w/h = 1.)
pub fn disk_cubic_coefficient(edge: Edge, in_plane: InPlane) -> f64 {
    match (edge, in_plane) {
        (Edge::Clamped, InPlane::Held) => 0.5621,
        (Edge::Clamped, InPlane::Sliding) => 0.1763,
        (Edge::SimplySupported, InPlane::Held) => 2.1220,
        (Edge::SimplySupported, InPlane::Sliding) => 0.2846,
    }
}

/// The large deflection w of the disk held by `edge` and `in_plane` whose
/// linear deflection is `linear`, for thickness h: the one real root of
/// `w/h + k (w/h)³ = w_linear/h` ([`disk_cubic_coefficient`]; k > 0), in
/// closed form. With x = w/h and t = w_linear/h the depressed cubic
/// x³ + x/k − t/k = 0 has x = 2 sinh(asinh(3t √(3k) / 2) / 3) / √(3k), the
/// hyperbolic form of Cardano's root, which keeps its digits as t → 0
/// (where Cardano's two cube roots cancel); one Newton step polishes the
/// last bits. (It was 60 Newton steps, most of a slider change's time.)
pub fn disk_large_estimate(linear: f64, thickness: f64, edge: Edge, in_plane: InPlane) -> f64 {
    let k = disk_cubic_coefficient(edge, in_plane);
    let target = (linear / thickness).abs();
    let s = (3.0 * k).sqrt();
    let mut x = 2.0 * ((1.5 * target * s).asinh() / 3.0).sinh() / s;
    x -= (x + k * x * x * x - target) / (1.0 + 3.0 * k * x * x);
    x * thickness * linear.signum()
}

/// One readout's value, as a shell shows it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A measured number.
    Number(f64),
    /// A count.
    Count(usize),
    /// Yes or no.
    Flag(bool),
    /// A vector.
    Vector(DVec3),
    /// A point that may not exist yet.
    Point(Option<DVec3>),
    /// Sentences.
    Texts(Vec<String>),
    /// A word or phrase.
    Text(String),
    /// Counts.
    Counts(Vec<usize>),
    /// Not known (yet): shown as nothing.
    Missing,
}

impl Readouts {
    /// These readouts in the units of the scene's source (`placement`): a
    /// mesh file's own units, in which the exported file is written.
    /// Displacements and points change; D and counts do not.
    pub fn in_units(&self, placement: Placement) -> Readouts {
        Readouts {
            amplitude: placement.vector_to_file(self.amplitude),
            normal_amplitude: self.normal_amplitude.map(|m| m / placement.scale),
            max_displacement: self.max_displacement / placement.scale,
            centre: self.centre.map(|c| placement.point_to_file(c)),
            paper_max: self.paper_max / placement.scale,
            estimate: self.estimate.map(|e| e / placement.scale),
            exact: self.exact.map(|e| ExactSummary {
                at: placement.point_to_file(e.at),
                moment_at: placement.point_to_file(e.moment_at),
                ..e
            }),
            large: self.large.map(|l| LargeSummary {
                max: l.max / placement.scale,
                at: placement.point_to_file(l.at),
                ..l
            }),
            ..self.clone()
        }
    }

    /// The signed m along `direction`, as the force slider's readout shows it.
    pub fn signed_amplitude(&self, direction: ForceDirection) -> f64 {
        self.normal_amplitude
            .unwrap_or_else(|| self.amplitude.dot(direction.axis()))
    }

    /// Every readout by the name shells and pages use (`data-readout="D"`),
    /// with m signed along `direction`.
    pub fn entries(&self, direction: ForceDirection) -> Vec<(&'static str, Value)> {
        vec![
            ("D", Value::Number(self.rigidity)),
            ("m", Value::Number(self.signed_amplitude(direction))),
            ("amplitude", Value::Vector(self.amplitude)),
            ("max", Value::Number(self.max_displacement)),
            ("region", Value::Count(self.region_vertices)),
            ("closed", Value::Flag(self.centre.is_some())),
            ("centre", Value::Point(self.centre)),
            ("warnings", Value::Texts(self.warnings.clone())),
            ("points", Value::Count(self.points)),
            ("undo", Value::Count(self.undo)),
            ("redo", Value::Count(self.redo)),
            ("units", Value::Text(self.units.clone())),
            ("model", Value::Text(self.model.name().into())),
            ("shown", Value::Text(self.shown.name().into())),
            (
                "map",
                self.map
                    .map_or(Value::Missing, |m| Value::Text(m.name().into())),
            ),
            ("regions", Value::Counts(self.regions.clone())),
            ("solving", Value::Flag(self.solving)),
            ("paper", Value::Number(self.paper_max)),
            (
                "estimate",
                self.estimate
                    .map_or(Value::Missing, |e| Value::Number(e * self.sign(direction))),
            ),
            (
                "estimateNote",
                self.estimate_warning
                    .clone()
                    .map_or(Value::Missing, Value::Text),
            ),
            ("exact", self.exact_number(direction, |e| e.weight_max)),
            (
                "exactCentre",
                self.exact_number(direction, |e| e.centre_weight),
            ),
            (
                "ratio",
                self.exact
                    .map_or(Value::Missing, |e| Value::Number(e.ratio)),
            ),
            (
                "shape",
                self.exact
                    .map_or(Value::Missing, |e| Value::Number(e.shape_linf)),
            ),
            ("exactAt", Value::Point(self.exact.map(|e| e.at))),
            (
                "exactVertices",
                self.exact
                    .map_or(Value::Missing, |e| Value::Count(e.vertices)),
            ),
            (
                "exactSeconds",
                self.exact
                    .map_or(Value::Missing, |e| Value::Number(e.seconds)),
            ),
            (
                "failure",
                self.failure.clone().map_or(Value::Missing, Value::Text),
            ),
            (
                "large",
                self.large.map_or(Value::Missing, |l| {
                    Value::Number(l.max.abs() * self.sign(direction))
                }),
            ),
            ("w-over-h", Value::Number(self.w_over_h)),
            ("updating", Value::Flag(self.updating)),
            ("stress", self.stress.map_or(Value::Missing, Value::Number)),
            (
                "membrane",
                self.large
                    .map_or(Value::Missing, |l| Value::Number(l.membrane_max)),
            ),
            (
                "validity",
                self.validity
                    .map_or(Value::Missing, |v| Value::Text(v.to_string())),
            ),
            ("load", self.load.map_or(Value::Missing, Value::Number)),
        ]
    }

    /// +1 or −1: the sign of m along `direction` (a push is negative).
    pub fn sign(&self, direction: ForceDirection) -> f64 {
        if self.signed_amplitude(direction) < 0.0 {
            -1.0
        } else {
            1.0
        }
    }

    /// |m| times a weight of the exact plate, signed like m along `direction`.
    fn exact_number(
        &self,
        direction: ForceDirection,
        pick: impl Fn(&ExactSummary) -> f64,
    ) -> Value {
        self.exact.as_ref().map_or(Value::Missing, |e| {
            Value::Number(pick(e) * self.amplitude_magnitude() * self.sign(direction))
        })
    }

    /// |m|.
    pub fn amplitude_magnitude(&self) -> f64 {
        self.normal_amplitude
            .map_or(self.amplitude.length(), f64::abs)
    }
}

impl Readouts {
    /// w/h, the stress and the validity note, from the rest and the plate.
    fn with_theory(mut self, scene: &Scene) -> Self {
        let h = scene.material().thickness();
        let plan = scene.plan();
        self.w_over_h = self.max_displacement / h;
        let q = plan.large.load.abs();
        self.load = self.exact.map(|e| q * e.load_total);
        self.load_max = self.exact.map(|e| q * e.load_max);
        let shown = self.shown;
        let settings = scene.settings();
        self.updating = shown == Model::Large && self.large.is_some_and(|l| !l.current);
        self.stress = match self.large.filter(|_| shown == Model::Large) {
            Some(l) => Some(l.stress_max),
            None => self.exact.map(|e| linear_stress(e, plan.large.load, h)),
        };
        self.validity = match (shown, self.centre) {
            (Model::Large, _) | (_, None) => None,
            _ if self.w_over_h <= SMALL_DEFLECTION_LIMIT => None,
            _ => {
                let linear = self.max_displacement;
                let (large, how_solved) = match self.large.filter(|l| l.current) {
                    Some(l) => (l.max.abs(), true),
                    None => (
                        disk_large_estimate(linear, h, settings.edge, settings.in_plane),
                        false,
                    ),
                };
                Some(Validity {
                    w_over_h: self.w_over_h,
                    large,
                    solved: how_solved,
                    ratio: linear / large.max(f64::MIN_POSITIVE),
                })
            }
        };
        self
    }
}

impl Scene {
    /// The numbers for the readouts.
    pub fn readouts(&self) -> Readouts {
        let region = self.region();
        let magnitude = self.amplitude().magnitude();
        let paper_weight = region.map_or(0.0, |r| r.summary.paper_weight);
        let normal = region.map_or(DVec3::ZERO, |r| r.centre_normal());
        Readouts {
            rigidity: self.material().rigidity(),
            amplitude: self.amplitude().at(normal),
            normal_amplitude: match self.amplitude() {
                Amplitude::Normal(m) => Some(m),
                Amplitude::Fixed(_) => None,
            },
            max_displacement: region.map_or(0.0, |r| {
                r.weights.max_displacement(self.amplitude().magnitude())
            }),
            region_vertices: region.map_or(0, |r| r.weights.region_vertices()),
            centre: region.map(|r| r.centre()),
            warnings: self
                .material
                .warnings()
                .iter()
                .map(ToString::to_string)
                .chain(
                    (self.painted_load().dabs().len() > crate::scene::LINK_DABS).then(|| {
                        format!(
                            "the link leaves out the painted load: it has {} dabs, and a link \
                             carries at most {}",
                            self.painted_load().dabs().len(),
                            crate::scene::LINK_DABS
                        )
                    }),
                )
                .collect(),
            points: self.points().len(),
            undo: self.undo_depth(),
            redo: self.redo_depth(),
            units: self.units(),
            model: self.model(),
            shown: region.map_or(self.model(), |r| r.shown),
            map: region.map(|r| r.parts()[0].kind),
            regions: region.map_or(Vec::new(), |r| r.summary.counts.clone()),
            solving: self.solving(),
            paper_max: paper_weight * magnitude,
            estimate: region.map(|r| {
                r.parts()
                    .iter()
                    .map(|p| p.estimate.factor)
                    .fold(0.0, f64::max)
                    * magnitude
            }),
            estimate_warning: region
                .filter(|r| r.parts().iter().any(|p| !p.estimate.convex))
                .map(|_| {
                    "the region is not convex: the size-aware estimate can be far off there \
                     (0.2 times the exact plate on an L, 1.5 times on a star)"
                        .to_string()
                }),
            exact: region.and_then(|r| r.summary.exact),
            failure: self.solve_failure().map(str::to_string),
            large: region.and_then(|r| r.summary.large),
            w_over_h: 0.0,
            updating: false,
            stress: None,
            validity: None,
            load: None,
            load_max: None,
        }
        .with_theory(self)
    }

    /// The units lengths are shown in: the surface's own, or, on a mesh
    /// file placed in view, how many of the file's units one view unit is.
    pub fn units(&self) -> String {
        match self.source() {
            Source::Builtin(_) => "surface units".into(),
            Source::Imported { placement, .. } => {
                let per_view = 1.0 / placement.scale;
                format!(
                    "view units (the mesh is scaled to fit the view: 1 view unit = {} file units)",
                    significant(per_view, 4)
                )
            }
        }
    }

    /// A sentence describing the scene for the canvas's text alternative:
    /// the surface, the region and how far it moves, and what is applied.
    pub fn describe(&self, direction: ForceDirection) -> String {
        let surface = match self.source() {
            Source::Imported { name, .. } => format!("the mesh {name}"),
            Source::Builtin(_) => self
                .base_surface()
                .map_or("a surface", |s| s.label())
                .to_lowercase(),
        };
        let r = self.readouts();
        let along = match direction {
            ForceDirection::Normal => "along its normals".to_string(),
            d => format!("along {}", d.name()),
        };
        let region = if r.centre.is_some() {
            format!(
                "a closed region of {} vertices is displaced {along} by up to {:.4} (m = {:.6})",
                r.region_vertices,
                r.max_displacement,
                r.signed_amplitude(direction)
            )
        } else {
            match r.points {
                0 => "no boundary is drawn".to_string(),
                1 => "one boundary point is placed".to_string(),
                n => format!("{n} boundary points are placed, not yet closed"),
            }
        };
        let applied = match r.undo {
            0 => String::new(),
            n => format!("; {n} deformation{} applied", if n == 1 { "" } else { "s" }),
        };
        format!("3D view of {surface}: {region}{applied}.")
    }
}

impl Scene {
    /// The status line under the view: what to do next, and on a closed
    /// region how far it moves; `long` for the demo page, short for an
    /// embedded element. The one copy of it: both shells show this.
    pub fn status(&self, direction: ForceDirection, long: bool) -> String {
        let r = self.readouts();
        let mesh = match self.source() {
            Source::Imported { name, .. } => format!("{name}: "),
            Source::Builtin(_) => String::new(),
        };
        let text = if r.centre.is_some() {
            let (n, max) = (r.region_vertices, plain(r.max_displacement));
            if r.updating {
                // The surface is an earlier solve's, scaled: not yet the answer.
                format!(
                    "Updating: the large-deflection plate is solved again; {n} vertices show the last solve, scaled (up to {max})."
                )
            } else if long {
                format!(
                    "Region closed: {n} vertices move by up to {max}. Drag the sliders, or click to start a new boundary."
                )
            } else {
                let m = plain(r.signed_amplitude(direction));
                format!("m = {m}; {n} vertices move by up to {max}.")
            }
        } else if r.points == 0 {
            if long {
                "Click on the surface to place boundary points.".to_string()
            } else {
                "Click the surface to draw a boundary.".to_string()
            }
        } else {
            let placed = match r.points {
                1 => "1 point".to_string(),
                n => format!("{n} points"),
            };
            if long {
                format!("{placed} placed. Press Enter or click the first point to close.")
            } else {
                format!("{placed}; Enter or a long press closes.")
            }
        };
        format!("{mesh}{text}")
    }
}

/// A number as the readouts show it: 6 significant digits, then the
/// shortest form that reads back (JavaScript's `String(Number(x.toPrecision(6)))`).
pub fn plain(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let rounded: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    let size = rounded.abs();
    if rounded == 0.0 {
        "0".into()
    } else if (1e-6..1e21).contains(&size) {
        format!("{rounded}")
    } else {
        // JavaScript's exponent form: 1.5e-7, 1e+21.
        let text = format!("{rounded:e}");
        match text.split_once('e') {
            Some((mantissa, exp)) if !exp.starts_with('-') => format!("{mantissa}e+{exp}"),
            _ => text,
        }
    }
}

/// `x` to `digits` significant digits, without an exponent for everyday sizes.
fn significant(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let decimals = (digits - 1 - x.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{x:.decimals$}")
}

#[cfg(test)]
mod tests {
    /// The closed form is the cubic's root to rounding, from a thousandth
    /// of a thickness to a thousand, for every edge.
    #[test]
    fn the_disks_large_deflection_is_the_cubics_root() {
        for (edge, in_plane) in [
            (Edge::Clamped, InPlane::Held),
            (Edge::Clamped, InPlane::Sliding),
            (Edge::SimplySupported, InPlane::Held),
            (Edge::SimplySupported, InPlane::Sliding),
        ] {
            let k = disk_cubic_coefficient(edge, in_plane);
            for e in -30..=30 {
                let t = 10f64.powf(e as f64 / 10.0);
                let x = disk_large_estimate(t * 0.01, 0.01, edge, in_plane) / 0.01;
                let residual = (x + k * x * x * x - t) / t;
                assert!(residual.abs() < 1e-13, "t {t}: x {x}, residual {residual}");
                assert_eq!(
                    disk_large_estimate(-t, 1.0, edge, in_plane),
                    -disk_large_estimate(t, 1.0, edge, in_plane)
                );
            }
        }
        assert_eq!(
            disk_large_estimate(0.0, 0.01, Edge::Clamped, InPlane::Held),
            0.0
        );
    }

    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use glam::DVec2;

    #[test]
    fn the_description_follows_the_edits() {
        let mut scene = Scene::new(BuiltinSurface::Plane, 32);
        assert_eq!(
            scene.describe(ForceDirection::Z),
            "3D view of plane: no boundary is drawn."
        );
        scene.add_chart_point(DVec2::new(-2.0, -1.5)).unwrap();
        assert!(
            scene
                .describe(ForceDirection::Z)
                .contains("one boundary point")
        );
        scene.add_chart_point(DVec2::new(2.0, -1.5)).unwrap();
        scene.add_chart_point(DVec2::new(0.0, 2.0)).unwrap();
        assert!(
            scene
                .describe(ForceDirection::Z)
                .contains("3 boundary points are placed")
        );
        scene.close().unwrap();
        let closed = scene.describe(ForceDirection::Z);
        assert!(
            closed.contains("displaced along z") && closed.contains("(m = 1.706250)"),
            "{closed}"
        );
        scene.apply().unwrap();
        assert!(
            scene
                .describe(ForceDirection::Z)
                .ends_with("; 1 deformation applied.")
        );
    }

    #[test]
    fn the_status_line_follows_the_edits() {
        let mut scene = Scene::new(BuiltinSurface::Plane, 32);
        let both = |scene: &Scene| [true, false].map(|long| scene.status(ForceDirection::Z, long));
        assert_eq!(
            both(&scene),
            [
                "Click on the surface to place boundary points.",
                "Click the surface to draw a boundary."
            ]
        );
        scene.add_chart_point(DVec2::new(-2.0, -1.5)).unwrap();
        assert_eq!(both(&scene)[1], "1 point; Enter or a long press closes.");
        scene.add_chart_point(DVec2::new(2.0, -1.5)).unwrap();
        scene.add_chart_point(DVec2::new(0.0, 2.0)).unwrap();
        assert_eq!(
            both(&scene)[0],
            "3 points placed. Press Enter or click the first point to close."
        );
        scene.close().unwrap();
        let [long, short] = both(&scene);
        assert!(
            long.starts_with("Region closed: ") && long.contains(" vertices move by up to 1.70"),
            "{long}"
        );
        assert!(short.starts_with("m = 1.70625; "), "{short}");
    }

    #[test]
    fn plain_numbers_are_as_javascript_writes_them() {
        assert_eq!(plain(1.706250001), "1.70625");
        assert_eq!(plain(0.9157509157), "0.915751");
        assert_eq!(plain(4513.0), "4513");
        assert_eq!(plain(123456789.0), "123457000");
        assert_eq!(plain(-0.000123456789), "-0.000123457");
        assert_eq!(plain(1.5e-7), "1.5e-7");
        assert_eq!(plain(2.5e22), "2.5e+22");
        assert_eq!(plain(0.0), "0");
    }

    #[test]
    fn entries_name_every_readout_once_in_the_tables_order() {
        let scene = Scene::new(BuiltinSurface::Plane, 8);
        let entries = scene.readouts().entries(ForceDirection::Z);
        let names: Vec<_> = entries.iter().map(|(n, _)| *n).collect();
        let table: Vec<_> = crate::scene::controls::READOUTS
            .iter()
            .map(|r| r.key)
            .collect();
        assert_eq!(names, table);
        assert!(entries.contains(&("D", Value::Number(Material::PAPER_BASE.rigidity()))));
    }

    use crate::plate::Material;

    #[test]
    fn units_say_how_a_mesh_was_scaled() {
        assert_eq!(
            Scene::new(BuiltinSurface::Plane, 4).units(),
            "surface units"
        );
        assert_eq!(significant(23.6257, 4), "23.63");
        assert_eq!(significant(0.00423456, 3), "0.00423");
        assert_eq!(significant(1234.6, 4), "1235");
    }
}
