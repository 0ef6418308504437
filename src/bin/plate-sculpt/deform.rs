//! `plate-sculpt deform`: a scene from a surface and boundary (or a
//! preset), its statistics as JSON, queries, and the deformed mesh.

use crate::parse;
use clap::Args;
use plate_sculpt::io::{self, MeshFormat};
use plate_sculpt::plate::{Load, Material};
use plate_sculpt::presets;
use plate_sculpt::scene::Scene;
use plate_sculpt::surfaces::BuiltinSurface;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Largest grid accepted on the command line (quads per side).
const MAX_RESOLUTION: u32 = 2048;

#[derive(Args)]
pub struct DeformArgs {
    /// One of the paper's figures (see `plate-sculpt presets`): its surface,
    /// regions and parameters; E, nu, h and force given here override the
    /// figure's live region.
    #[arg(long, conflicts_with_all = ["surface", "boundary", "resolution", "input"])]
    preset: Option<String>,
    /// Built-in surface: plane, dome, wave, sphere, torus or bust.
    #[arg(long, conflicts_with = "input")]
    surface: Option<String>,
    /// A mesh file to sculpt instead: OBJ, STL, PLY or GLB. It is centred and
    /// scaled into a 3-unit sphere; boundary points are in those units, and
    /// --out writes the file's own units.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Quads per side of the surface's grid (default 128).
    #[arg(long, conflicts_with = "input")]
    resolution: Option<u32>,
    /// Boundary points "x,y,z;x,y,z;...", snapped to the surface, closed from the last to the first.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "preset")]
    boundary: Option<String>,
    /// Young's modulus E (> 0; default 10000).
    #[arg(long = "E", allow_hyphen_values = true)]
    youngs_modulus: Option<f64>,
    /// Poisson's ratio μ (-1 < μ < 1; 0.5 and above is accepted as non-physical; default 0.3).
    #[arg(long = "nu", allow_hyphen_values = true)]
    poisson_ratio: Option<f64>,
    /// Thickness h (> 0; default 0.1).
    #[arg(long = "h", allow_hyphen_values = true)]
    thickness: Option<f64>,
    /// Force per unit area "qx,qy,qz" (default 0,0,100).
    #[arg(long, allow_hyphen_values = true)]
    force: Option<String>,
    /// Force per unit area along the surface normal at every point, instead
    /// of --force (negative pushes in).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "force")]
    normal_force: Option<f64>,
    /// Write the deformed mesh; the format follows the extension: .obj, .stl
    /// (binary), .ply (binary) or .glb.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write statistics as JSON to a file, or "-" for standard output.
    #[arg(long)]
    stats: Option<String>,
    /// Evaluate the displacement at surface points "x,y,z;..." from the map itself.
    #[arg(long, allow_hyphen_values = true)]
    query: Option<String>,
}

#[derive(Serialize)]
struct Stats {
    #[serde(skip_serializing_if = "Option::is_none")]
    preset: Option<String>,
    surface: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    input: Option<String>,
    vertices: usize,
    #[serde(rename = "E")]
    youngs_modulus: f64,
    nu: f64,
    h: f64,
    force: Option<[f64; 3]>,
    normal_force: Option<f64>,
    #[serde(rename = "D")]
    rigidity: f64,
    /// Where O moves: m, or m along O's normal for a normal force.
    m: [f64; 3],
    m_normal: Option<f64>,
    max_displacement: f64,
    region_vertices: usize,
    centre: Option<[f64; 3]>,
    boundary: Vec<[f64; 3]>,
    applied: usize,
    warnings: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    query: Option<Vec<QueryResult>>,
}

#[derive(Serialize)]
struct QueryResult {
    point: [f64; 3],
    rho: Option<f64>,
    displacement: [f64; 3],
}

pub fn run(args: DeformArgs) -> Result<(), String> {
    let queries = args
        .query
        .as_deref()
        .map(parse::points)
        .transpose()
        .map_err(|e| format!("--query: {e}"))?;
    let scene = build(&args)?;
    if let Some(path) = &args.out {
        write_mesh(&scene, path)?;
    }
    if let Some(target) = &args.stats {
        let readouts = scene.readouts();
        let material = scene.material();
        let stats = Stats {
            preset: args.preset.clone(),
            surface: scene.base_surface().map_or("imported", |s| s.name()),
            input: args.input.as_ref().map(|p| p.display().to_string()),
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
            boundary: scene
                .points()
                .iter()
                .map(|p| p.position.as_dvec3().to_array())
                .collect(),
            applied: scene.undo_depth(),
            warnings: readouts.warnings,
            query: queries.map(|points| {
                points
                    .iter()
                    .map(|p| {
                        let q = scene.query(p.as_vec3());
                        QueryResult {
                            point: q.point.to_array(),
                            rho: q.rho,
                            displacement: q.displacement.to_array(),
                        }
                    })
                    .collect()
            }),
        };
        let json = serde_json::to_string_pretty(&stats).map_err(|e| e.to_string())?;
        if target == "-" {
            println!("{json}");
        } else {
            std::fs::write(target, json + "\n")
                .map_err(|e| format!("cannot write {target}: {e}"))?;
        }
    }
    Ok(())
}

/// The scene the arguments describe, closed and with its parameters set.
fn build(args: &DeformArgs) -> Result<Scene, String> {
    let mut scene = match (&args.preset, &args.input) {
        (Some(id), _) => {
            let preset = presets::find(id).ok_or_else(|| {
                let ids: Vec<_> = presets::all().iter().map(|p| p.id).collect();
                format!("unknown preset \"{id}\"; choose one of {}", ids.join(", "))
            })?;
            preset
                .scene()
                .map_err(|e| format!("cannot build {id}: {e}"))?
        }
        (None, Some(path)) => {
            let bytes =
                std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            let imported = io::import(&bytes, &name).map_err(|e| e.to_string())?;
            Scene::imported(imported, name)
        }
        (None, None) => {
            let name = args.surface.as_deref().unwrap_or("plane");
            let surface = BuiltinSurface::from_name(name).ok_or_else(|| {
                let names: Vec<_> = BuiltinSurface::ALL.iter().map(|s| s.name()).collect();
                format!(
                    "unknown surface \"{name}\"; choose one of {}",
                    names.join(", ")
                )
            })?;
            let resolution = args.resolution.unwrap_or(128);
            if !(1..=MAX_RESOLUTION).contains(&resolution) {
                return Err(format!(
                    "--resolution {resolution} is outside 1 to {MAX_RESOLUTION}"
                ));
            }
            Scene::new(surface, resolution)
        }
    };
    let current = scene.material();
    let material = Material::new(
        args.youngs_modulus.unwrap_or(current.youngs_modulus()),
        args.poisson_ratio.unwrap_or(current.poisson_ratio()),
        args.thickness.unwrap_or(current.thickness()),
    )
    .map_err(|e| e.to_string())?;
    let load = match (&args.force, args.normal_force) {
        (Some(text), _) => Load::Fixed(parse::vector(text).map_err(|e| format!("--force: {e}"))?),
        (None, Some(q)) if !q.is_finite() => {
            return Err(format!("--normal-force: \"{q}\" is not a finite number"));
        }
        (None, Some(q)) => Load::Normal(q),
        (None, None) => scene.load(),
    };
    scene.set_plate(material, load).map_err(|e| e.to_string())?;
    if let Some(text) = &args.boundary {
        let boundary = parse::points(text).map_err(|e| format!("--boundary: {e}"))?;
        for (i, p) in boundary.iter().enumerate() {
            scene
                .add_point_near(p.as_vec3())
                .map_err(|e| format!("--boundary point {}: {e}", i + 1))?;
        }
        scene.close().map_err(|e| format!("cannot deform: {e}"))?;
    }
    Ok(scene)
}

/// Writes the deformed mesh in the format its extension names.
fn write_mesh(scene: &Scene, path: &Path) -> Result<(), String> {
    let name = path.display().to_string();
    let format = MeshFormat::from_file_name(&name).ok_or_else(|| {
        let kinds: Vec<_> = MeshFormat::ALL
            .iter()
            .map(|f| format!(".{}", f.extension()))
            .collect();
        format!(
            "--out {name}: unknown extension; use one of {}",
            kinds.join(", ")
        )
    })?;
    let mesh = scene.export_mesh().map_err(|e| e.to_string())?;
    std::fs::write(path, io::export(&mesh, format)).map_err(|e| format!("cannot write {name}: {e}"))
}
