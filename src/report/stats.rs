//! The stats of a deformed scene: the command line's `--stats` JSON, key
//! for key (docs/cli.md lists them), in the file's own units.

use crate::plate::{ForceDirection, Load};
use crate::scene::derived::readouts::linear_stress;
use crate::scene::{Model, Scene};
use glam::DVec3;
use serde::Serialize;

/// What the stats say beside the scene itself: how it was asked for.
#[derive(Debug, Clone, Copy, Default)]
pub struct StatsRequest<'a> {
    /// The figure the scene is, if any.
    pub preset: Option<&'a str>,
    /// The mesh file read, as given.
    pub input: Option<&'a str>,
    /// Whether the exact plate was solved to compare (adds `exact`,
    /// `size_aware` and each query's `exact`).
    pub compare: bool,
    /// Surface points to evaluate the displacement at (file units).
    pub queries: Option<&'a [DVec3]>,
}

/// The stats of one scene, serialised as the command line writes them.
#[derive(Debug, Clone, Serialize)]
pub struct Stats {
    /// The figure, if the scene is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// The built-in surface's name, or "imported".
    pub surface: &'static str,
    /// The mesh file, as given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<String>,
    /// Vertices of the mesh.
    pub vertices: usize,
    /// Young's modulus E.
    #[serde(rename = "E")]
    pub youngs_modulus: f64,
    /// Poisson's ratio μ.
    pub nu: f64,
    /// Thickness h.
    pub h: f64,
    /// The load vector (null for a normal force).
    pub force: Option<[f64; 3]>,
    /// The load along the normal (null for a load vector).
    pub normal_force: Option<f64>,
    /// Flexural rigidity D.
    #[serde(rename = "D")]
    pub rigidity: f64,
    /// Where O moves: m, or m along O's normal for a normal force.
    pub m: [f64; 3],
    /// m along O's normal, for a normal force.
    pub m_normal: Option<f64>,
    /// The largest displacement of any vertex.
    pub max_displacement: f64,
    /// Vertices strictly inside the region.
    pub region_vertices: usize,
    /// The region's centre O (null without a region).
    pub centre: Option<[f64; 3]>,
    /// View units per file unit (1 on a built-in surface).
    pub scale: f64,
    /// The boundary points, snapped to the surface.
    pub boundary: Vec<[f64; 3]>,
    /// Applied deformations.
    pub applied: usize,
    /// What is allowed but worth saying.
    pub warnings: Vec<String>,
    /// The model the deformation shows.
    pub model: &'static str,
    /// The disk map of the drawn region (null without one).
    pub map: Option<&'static str>,
    /// Vertices in each region: the drawn one, then its mirror image.
    pub regions: Vec<usize>,
    /// The exact plate beside the model (with `compare`, or the large model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<ExactStats>,
    /// The size-aware estimate (with `compare`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size_aware: Option<SizeAwareStats>,
    /// The large-deflection plate (with `compare`, or the large model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub large: Option<LargeStats>,
    /// The shown model's largest displacement over h.
    pub w_over_h: f64,
    /// Why the shown model is outside its theory, if it is.
    pub validity: Option<String>,
    /// The load on the region, once the linear plate is solved (null
    /// before, and for the paper's and the size-aware models alone).
    pub load: Option<LoadStats>,
    /// The queries' answers, where queries were asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub query: Option<Vec<QueryResult>>,
}

/// The exact (linear) plate's numbers.
#[derive(Debug, Clone, Serialize)]
pub struct ExactStats {
    /// The largest deflection, signed along the force.
    pub max: f64,
    /// Where it is.
    pub at: [f64; 3],
    /// The deflection at the region's centre, signed along the force.
    pub centre: f64,
    /// The paper's largest over the exact one's.
    pub ratio: f64,
    /// The L∞ distance of the two shapes, each over its own maximum.
    pub shape_linf: f64,
    /// Vertices of the solve mesh.
    pub vertices: usize,
    /// Seconds the solve took.
    pub seconds: f64,
    /// The edge condition's name.
    pub edge: &'static str,
    /// The principal bending moment of largest magnitude (per length).
    pub moment_max: f64,
    /// Where it is.
    pub moment_at: [f64; 3],
    /// The largest bending stress, 6 |M| / h².
    pub stress_max: f64,
}

/// The load on the region: uniform q, or painted q (1 + s).
#[derive(Debug, Clone, Serialize)]
pub struct LoadStats {
    /// `∫ q (1 + s) dA` over the region (q times its area when uniform).
    pub total: f64,
    /// The largest pressure `q (1 + s)`.
    pub max: f64,
    /// Brush dabs painted (0: uniform).
    pub dabs: usize,
}

/// The large-deflection plate's numbers.
#[derive(Debug, Clone, Serialize)]
pub struct LargeStats {
    /// The largest deflection, signed along the force.
    pub max: f64,
    /// Where it is.
    pub at: [f64; 3],
    /// max over h.
    pub w_over_h: f64,
    /// The linear plate's largest over the large one's (null without it).
    pub linear_ratio: Option<f64>,
    /// Newton iterations.
    pub newton_steps: usize,
    /// Seconds the solve took.
    pub seconds: f64,
    /// The largest principal membrane force (per length).
    pub membrane_max: f64,
    /// The largest bending stress 6 |M| / h² of the large plate's own moments.
    pub stress_max: f64,
}

/// The size-aware estimate's numbers.
#[derive(Debug, Clone, Serialize)]
pub struct SizeAwareStats {
    /// m R⁴, signed along the force.
    pub max: f64,
    /// Null, or a sentence where the region is not convex.
    pub warning: Option<String>,
}

/// One query's answer.
#[derive(Debug, Clone, Serialize)]
pub struct QueryResult {
    /// The surface point (file units).
    pub point: [f64; 3],
    /// Its disk radius (null outside).
    pub rho: Option<f64>,
    /// The displacement there.
    pub displacement: [f64; 3],
    /// The exact plate's displacement there (with `compare`; null outside).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<Option<[f64; 3]>>,
}

impl Stats {
    /// The stats of `scene`, everything in the file's own units: they
    /// describe exactly the mesh an export writes.
    pub fn of(scene: &Scene, request: StatsRequest<'_>) -> Stats {
        let compare = request.compare;
        let placement = scene.placement();
        let readouts = scene.readouts().in_units(placement);
        let material = scene.material();
        // Signed along the force: the axis it acts along (the normal's sign
        // for a normal force).
        let sign = readouts.sign(ForceDirection::of(scene.load()));
        let magnitude = readouts.amplitude_magnitude();
        let large_model = scene.model() == Model::Large;
        // The load's magnitude along the force (q of a normal load).
        let q = match scene.load() {
            Load::Fixed(q) => q.length(),
            Load::Normal(q) => q,
        };
        Stats {
            preset: request.preset.map(str::to_owned),
            surface: scene.base_surface().map_or("imported", |s| s.name()),
            input: request.input.map(str::to_owned),
            vertices: scene.mesh().vertex_count(),
            youngs_modulus: material.youngs_modulus(),
            nu: material.poisson_ratio(),
            h: material.thickness(),
            force: match scene.load() {
                Load::Fixed(q) => Some(q.to_array()),
                Load::Normal(_) => None,
            },
            normal_force: match scene.load() {
                Load::Normal(q) => Some(q),
                Load::Fixed(_) => None,
            },
            rigidity: readouts.rigidity,
            m: readouts.amplitude.to_array(),
            m_normal: readouts.normal_amplitude,
            max_displacement: readouts.max_displacement,
            region_vertices: readouts.region_vertices,
            centre: readouts.centre.map(|c| c.to_array()),
            scale: placement.scale,
            boundary: scene
                .points()
                .iter()
                .map(|p| placement.point_to_file(p.position.as_dvec3()).to_array())
                .collect(),
            applied: scene.undo_depth(),
            model: readouts.model.name(),
            map: readouts.map.map(|m| m.name()),
            regions: readouts.regions.clone(),
            exact: if compare || large_model {
                readouts.exact.map(|e| ExactStats {
                    max: e.weight_max * magnitude * sign,
                    at: e.at.to_array(),
                    centre: e.centre_weight * magnitude * sign,
                    ratio: e.ratio,
                    shape_linf: e.shape_linf,
                    vertices: e.vertices,
                    seconds: e.seconds,
                    edge: e.edge.name(),
                    // The moment of the load along the force: q times the unit load's.
                    moment_max: e.moment_max * q,
                    moment_at: e.moment_at.to_array(),
                    stress_max: linear_stress(e, q, material.thickness()),
                })
            } else {
                None
            },
            large: if compare || large_model {
                readouts.large.map(|l| {
                    let linear = readouts.exact.map(|e| e.weight_max * magnitude);
                    LargeStats {
                        max: l.max.abs() * sign,
                        at: l.at.to_array(),
                        w_over_h: l.max.abs() / material.thickness(),
                        linear_ratio: linear.map(|w| w / l.max.abs()),
                        newton_steps: l.newton_steps,
                        seconds: l.seconds,
                        membrane_max: l.membrane_max,
                        stress_max: l.stress_max,
                    }
                })
            } else {
                None
            },
            w_over_h: readouts.w_over_h,
            validity: readouts.validity.map(|v| v.to_string()),
            load: readouts
                .load
                .zip(readouts.load_max)
                .map(|(total, max)| LoadStats {
                    total,
                    max,
                    dabs: scene.painted_load().dabs().len(),
                }),
            size_aware: compare.then(|| SizeAwareStats {
                max: readouts.estimate.unwrap_or(0.0) * sign,
                warning: readouts.estimate_warning.clone(),
            }),
            warnings: readouts.warnings.clone(),
            query: request.queries.map(|points| {
                points
                    .iter()
                    .map(|p| {
                        let q = scene.query_in_file_units(*p);
                        QueryResult {
                            point: q.point.to_array(),
                            rho: q.rho,
                            displacement: q.displacement.to_array(),
                            exact: compare.then(|| q.exact.map(|e| e.to_array())),
                        }
                    })
                    .collect()
            }),
        }
    }

    /// The JSON the command line writes (pretty, no trailing newline).
    pub fn to_json(&self) -> Result<String, String> {
        serde_json::to_string_pretty(self).map_err(|e| e.to_string())
    }

    /// The same as a JSON value (what the Python package turns into a dict).
    pub fn to_value(&self) -> Result<serde_json::Value, String> {
        serde_json::to_value(self).map_err(|e| e.to_string())
    }
}
