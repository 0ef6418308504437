//! A deformation asked for, built into a [`Scene`] through a
//! [`SceneSpec`] (the same rules as a link's); every refusal worded as the
//! command line words it, naming the flag (`--boundary point 2: …`).

use crate::geometry::mesh::Mesh;
use crate::io::{self, Imported, MeshFormat};
use crate::plate::{Dab, ForceDirection};
use crate::scene::controls::{PlatePart, Rule, Setting, SettingError};
use crate::scene::spec::{ForceSpec, SpecBoundary, SpecError};
use crate::scene::{Scene, SceneSpec, Settings};
use glam::{DVec3, Vec3};
use std::path::PathBuf;

/// The grid when the request does not say (quads per side): coarser than
/// the page's, for quick runs.
pub const DEFAULT_RESOLUTION: u32 = 128;

/// A mesh to sculpt instead of a built-in surface.
#[derive(Debug, Clone)]
pub enum MeshInput {
    /// A mesh file (OBJ, STL, PLY or GLB), read when the request is built.
    File(PathBuf),
    /// Vertices and triangles given directly, in their own units (no
    /// welding: the vertices keep their indices).
    Arrays {
        /// Vertex positions.
        vertices: Vec<[f64; 3]>,
        /// Triangles, as vertex indices.
        faces: Vec<[u32; 3]>,
    },
}

/// Everything `deform` takes, already parsed from its text (or its arrays).
#[derive(Debug, Clone, Default)]
pub struct DeformRequest {
    /// One of the paper's figures.
    pub preset: Option<String>,
    /// A built-in surface's name.
    pub surface: Option<String>,
    /// A mesh instead of a built-in surface.
    pub input: Option<MeshInput>,
    /// Quads per side of a built-in surface (default [`DEFAULT_RESOLUTION`]).
    pub resolution: Option<u32>,
    /// Boundary points, snapped to the surface, closed from the last to the first.
    pub boundary: Vec<DVec3>,
    /// The load vector (per unit area).
    pub force: Option<DVec3>,
    /// The load's signed magnitude along its direction (the start's direction).
    pub q: Option<f64>,
    /// A load along the surface normal instead of a vector.
    pub normal_force: Option<f64>,
    /// The settings of the table given, each with its value as text.
    pub settings: Vec<(&'static Setting, String)>,
    /// Also solve the exact plate to compare.
    pub compare: bool,
    /// Vertices of the solve mesh on a built-in surface.
    pub solve_vertices: Option<u32>,
    /// A painted load's dabs, in the units of the surface or the mesh file
    /// (empty: uniform); see [`load_from_json`].
    pub load: Vec<Dab>,
}

/// The most bytes of a `--load` file read: [`crate::plate::paint::MAX_DABS`]
/// dabs at about a hundred characters each, with room to spare.
pub const MAX_LOAD_BYTES: usize = 1 << 20;

/// A painted load's dabs from JSON: `{"dabs": [{"at": [x, y, z], "radius":
/// r, "amount": a}, …]}` or the list alone; each dab adds `a` times q
/// under a bump of radius r round its point. The message names the dab
/// that is wrong.
pub fn load_from_json(text: &str) -> Result<Vec<Dab>, String> {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct DabJson {
        at: [f64; 3],
        radius: f64,
        amount: f64,
    }
    #[derive(serde::Deserialize)]
    #[serde(untagged)]
    enum LoadJson {
        Wrapped { dabs: Vec<DabJson> },
        List(Vec<DabJson>),
    }
    if text.len() > MAX_LOAD_BYTES {
        return Err(format!(
            "the file has {} bytes, more than the {MAX_LOAD_BYTES} a load may take",
            text.len()
        ));
    }
    let parsed: LoadJson = serde_json::from_str(text).map_err(|e| {
        format!(
            "not a load ({e}); expected {{\"dabs\": [{{\"at\": [x, y, z], \"radius\": r, \"amount\": a}}, …]}}"
        )
    })?;
    let dabs = match parsed {
        LoadJson::Wrapped { dabs } | LoadJson::List(dabs) => dabs,
    };
    let dabs: Vec<Dab> = dabs
        .into_iter()
        .map(|d| Dab {
            at: DVec3::from_array(d.at),
            radius: d.radius,
            amount: d.amount,
        })
        .collect();
    // The same checks as the scene's, before any is built.
    crate::plate::PaintedLoad::new(dabs.clone()).map_err(|e| e.to_string())?;
    Ok(dabs)
}

impl DeformRequest {
    /// The scene the request describes, or the command line's one-line
    /// message for why not.
    pub fn build(&self) -> Result<Scene, String> {
        if let Some(i) = self.boundary.iter().position(|p| !p.is_finite()) {
            let bad = self.boundary[i]
                .to_array()
                .into_iter()
                .find(|v| !v.is_finite());
            return Err(format!(
                "--boundary: point {}: \"{}\" is not a finite number",
                i + 1,
                bad.unwrap_or(f64::NAN)
            ));
        }
        let force = self.force_spec()?;
        let mut material = [None; 3];
        // The request's own settings, then the table's over them.
        let mut settings = Settings {
            compare: self.compare,
            solve_vertices: self
                .solve_vertices
                .unwrap_or(Settings::default().solve_vertices),
            ..Settings::default()
        };
        for (setting, value) in &self.settings {
            let flag = setting.flag.unwrap_or(setting.key);
            let value = setting.check(value).map_err(|e| format!("--{flag}: {e}"))?;
            match setting.rule {
                Rule::Plate(part) => {
                    let slot = match part {
                        PlatePart::YoungsModulus => 0,
                        PlatePart::PoissonRatio => 1,
                        PlatePart::Thickness => 2,
                        // The force is a vector or a normal force, not a slider.
                        PlatePart::Force | PlatePart::Direction => continue,
                    };
                    material[slot] = value.parse().ok();
                }
                // An empty value's meaning depends on the scene, which is not
                // built yet: the request must give the value itself.
                Rule::Scene { .. } if value.is_empty() => {
                    return Err(format!("--{flag}: {}", SettingError::Empty(setting.label)));
                }
                Rule::Scene { apply, .. } => {
                    apply(&mut settings, &value).map_err(|e| format!("--{flag}: {e}"))?
                }
            }
        }
        let spec = SceneSpec {
            preset: self.preset.clone(),
            surface: self.surface.clone(),
            resolution: match (&self.preset, &self.input) {
                (None, None) => Some(self.resolution.unwrap_or(DEFAULT_RESOLUTION)),
                _ => None,
            },
            closed: !self.boundary.is_empty(),
            boundary: SpecBoundary::Near(self.boundary.clone()),
            material,
            force,
            camera: None,
            views: None,
            settings,
            load: self.load.clone(),
        };
        let built = match &self.input {
            Some(input) => {
                let (imported, name) = read(input)?;
                spec.build_on(Scene::imported(imported, name))
            }
            None => spec.build(),
        };
        built.map(|b| b.scene).map_err(|e| match e {
            SpecError::Resolution(e) => format!("--resolution: {e}"),
            SpecError::Point { index, error } => format!("--boundary point {index}: {error}"),
            SpecError::Close(e) => format!("cannot deform: {e}"),
            SpecError::Setting(e) => format!("cannot deform: {e}"),
            SpecError::Load(e) => format!("--load: {e}"),
            e => e.to_string(),
        })
    }

    fn force_spec(&self) -> Result<ForceSpec, String> {
        let finite = |flag: &str, q: f64| {
            if q.is_finite() {
                Ok(q)
            } else {
                Err(format!("--{flag}: \"{q}\" is not a finite number"))
            }
        };
        Ok(match (self.force, self.q, self.normal_force) {
            (Some(_), _, Some(_)) | (Some(_), Some(_), _) | (None, Some(_), Some(_)) => {
                return Err(
                    "give one of the force vector, q and the normal force, not several".into(),
                );
            }
            (Some(v), None, None) => {
                if let Some(bad) = v.to_array().into_iter().find(|c| !c.is_finite()) {
                    return Err(format!("--force: \"{bad}\" is not a finite number"));
                }
                ForceSpec::Vector(v)
            }
            (None, Some(q), None) => ForceSpec::Along {
                q: Some(finite("q", q)?),
                direction: None,
            },
            (None, None, Some(q)) => ForceSpec::Along {
                q: Some(finite("normal-force", q)?),
                direction: Some(ForceDirection::Normal),
            },
            (None, None, None) => ForceSpec::default(),
        })
    }
}

/// The mesh and the name it is known by.
fn read(input: &MeshInput) -> Result<(Imported, String), String> {
    match input {
        MeshInput::File(path) => {
            let bytes =
                std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            // A .gltf's buffer files are read beside it, as its URIs say.
            let beside = path.parent().unwrap_or(std::path::Path::new("."));
            let imported = io::import_with_buffers(&bytes, &name, &mut |uri| {
                std::fs::read(beside.join(uri)).map_err(|e| e.to_string())
            })
            .map_err(|e| e.to_string())?;
            Ok((imported, name))
        }
        MeshInput::Arrays { vertices, faces } => {
            let positions = vertices
                .iter()
                .map(|v| DVec3::from_array(*v).as_vec3())
                .collect::<Vec<Vec3>>();
            let mesh = Mesh::new(positions, faces.clone(), None)
                .map_err(|e| format!("cannot read the mesh: {e}"))?;
            let imported = Imported {
                mesh,
                format: MeshFormat::Obj,
                welded_vertices: 0,
                frame: None,
            };
            Ok((imported, "mesh".to_owned()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::{Deformed, Stats, StatsRequest};

    fn triangle() -> Vec<DVec3> {
        vec![
            DVec3::new(-2.0, -1.5, 0.0),
            DVec3::new(2.0, -1.5, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        ]
    }

    #[test]
    fn a_mesh_given_as_arrays_keeps_its_vertices() {
        let n = 12;
        let vertices: Vec<[f64; 3]> = (0..=n)
            .flat_map(|j| (0..=n).map(move |i| [i as f64 / 2.0 - 3.0, j as f64 / 2.0 - 3.0, 0.0]))
            .collect();
        let faces: Vec<[u32; 3]> = (0..n)
            .flat_map(|j| {
                (0..n).flat_map(move |i| {
                    let a = (j * (n + 1) + i) as u32;
                    let row = (n + 1) as u32;
                    [[a, a + 1, a + row + 1], [a, a + row + 1, a + row]]
                })
            })
            .collect();
        let refine = crate::scene::controls::setting("refine").unwrap();
        let request = DeformRequest {
            input: Some(MeshInput::Arrays {
                vertices: vertices.clone(),
                faces: faces.clone(),
            }),
            boundary: triangle(),
            settings: vec![(refine, "off".into())],
            ..DeformRequest::default()
        };
        let scene = request.build().unwrap();
        let deformed = Deformed::of(&scene);
        assert_eq!(deformed.vertices.len(), vertices.len());
        assert_eq!(deformed.faces, faces);
        let stats = Stats::of(&scene, StatsRequest::default());
        assert_eq!(stats.surface, "imported");
        assert_eq!(deformed.region.len(), stats.region_vertices);
        assert!(stats.region_vertices > 0);
    }

    #[test]
    fn refusals_name_the_flag_as_the_command_line_does() {
        let mut boundary = triangle();
        boundary[1].y = f64::NAN;
        let request = DeformRequest {
            boundary,
            ..DeformRequest::default()
        };
        assert_eq!(
            request.build().unwrap_err(),
            "--boundary: point 2: \"NaN\" is not a finite number"
        );
        let request = DeformRequest {
            boundary: triangle(),
            q: Some(50.0),
            normal_force: Some(50.0),
            ..DeformRequest::default()
        };
        assert!(request.build().unwrap_err().contains("not several"));
        let request = DeformRequest {
            boundary: triangle(),
            q: Some(-50.0),
            ..DeformRequest::default()
        };
        let scene = request.build().unwrap();
        let stats = Stats::of(&scene, StatsRequest::default());
        assert!((stats.m[2] + 1.70625 / 2.0).abs() < 1e-12, "{:?}", stats.m);
    }
}
