//! `plate-sculpt deform`: a scene from a surface and boundary (or a
//! preset), its statistics as JSON, queries, and the deformed mesh. The
//! scene and the stats are the library's (`plate_sculpt::report`, which
//! the Python package calls too); this file parses the text and writes.

use crate::parse;
use crate::settings::SettingArgs;
use clap::Args;
use plate_sculpt::io::{self, MeshFormat};
use plate_sculpt::report::{DeformRequest, MeshInput, Stats, StatsRequest};
use plate_sculpt::scene::Scene;
use std::path::{Path, PathBuf};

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
    /// A mesh file to sculpt instead: OBJ, STL, PLY, GLB or glTF (its .bin
    /// files read beside it). Boundary and query points, the stats and
    /// --out are all in the file's own units.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Quads per side of the surface's grid (1 to 1024; default 128).
    #[arg(long, conflicts_with = "input")]
    resolution: Option<u32>,
    /// Boundary points "x,y,z;x,y,z;...", snapped to the surface, closed from the last to the first.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "preset")]
    boundary: Option<String>,
    /// Force per unit area "qx,qy,qz" (default 0,0,100).
    #[arg(long, allow_hyphen_values = true)]
    force: Option<String>,
    /// Force per unit area along the surface normal at every point, instead
    /// of --force (negative pushes in).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "force")]
    normal_force: Option<f64>,
    /// Write the deformed mesh; the format follows the extension: .obj, .stl
    /// (binary), .ply (binary), .glb or .gltf (its buffer embedded).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write statistics as JSON to a file, or "-" for standard output.
    #[arg(long)]
    stats: Option<String>,
    /// Evaluate the displacement at surface points "x,y,z;..." from the map itself.
    #[arg(long, allow_hyphen_values = true)]
    query: Option<String>,
    /// Also solve the exact plate and report it beside the model: the
    /// stats gain "exact" and "size_aware", each query an "exact".
    #[arg(long)]
    compare: bool,
    /// Vertices of the exact plate's and the harmonic map's solve mesh on a
    /// built-in surface (default 20000).
    #[arg(long)]
    solve_vertices: Option<u32>,
    /// A painted load on the region, from a JSON file: brush dabs
    /// `{"dabs": [{"at": [x, y, z], "radius": r, "amount": a}, ...]}`, each
    /// adding a·q under a bump of radius r round its point (file units); the
    /// exact and large models answer it (docs/cli.md).
    #[arg(long, value_name = "FILE.json")]
    load: Option<PathBuf>,
    /// The settings' flags (--E, --nu, --h, --model, --map, --mirror,
    /// --refine), from the library's table.
    #[command(flatten)]
    settings: SettingArgs,
}

pub fn run(args: DeformArgs) -> Result<(), String> {
    let queries = args
        .query
        .as_deref()
        .map(parse::points)
        .transpose()
        .map_err(|e| format!("--query: {e}"))?;
    let scene = request(&args)?.build()?;
    if let Some(path) = &args.out {
        write_mesh(&scene, path)?;
    }
    if let Some(target) = &args.stats {
        let input = args.input.as_ref().map(|p| p.display().to_string());
        let stats = Stats::of(
            &scene,
            StatsRequest {
                preset: args.preset.as_deref(),
                input: input.as_deref(),
                compare: args.compare,
                queries: queries.as_deref(),
            },
        );
        let json = stats.to_json()?;
        if target == "-" {
            println!("{json}");
        } else {
            std::fs::write(target, json + "\n")
                .map_err(|e| format!("cannot write {target}: {e}"))?;
        }
    }
    Ok(())
}

/// The arguments as the library's [`DeformRequest`] (which builds the scene
/// by the same rules as a link's).
fn request(args: &DeformArgs) -> Result<DeformRequest, String> {
    let force = args
        .force
        .as_deref()
        .map(parse::vector)
        .transpose()
        .map_err(|e| format!("--force: {e}"))?;
    let boundary = match &args.boundary {
        Some(text) => parse::points(text).map_err(|e| format!("--boundary: {e}"))?,
        None => Vec::new(),
    };
    Ok(DeformRequest {
        preset: args.preset.clone(),
        surface: args.surface.clone(),
        input: args.input.clone().map(MeshInput::File),
        resolution: args.resolution,
        boundary,
        force,
        q: None,
        normal_force: args.normal_force,
        settings: args.settings.given.clone(),
        compare: args.compare,
        solve_vertices: args.solve_vertices,
        load: match &args.load {
            Some(path) => {
                let size = std::fs::metadata(path).map_or(0, |m| m.len());
                if size > plate_sculpt::report::request::MAX_LOAD_BYTES as u64 {
                    return Err(format!(
                        "--load {}: the file has {size} bytes, more than the {} a load may take",
                        path.display(),
                        plate_sculpt::report::request::MAX_LOAD_BYTES
                    ));
                }
                let text = std::fs::read_to_string(path)
                    .map_err(|e| format!("--load: cannot read {}: {e}", path.display()))?;
                plate_sculpt::report::request::load_from_json(&text)
                    .map_err(|e| format!("--load {}: {e}", path.display()))?
            }
            None => Vec::new(),
        },
    })
}

/// Writes the deformed mesh in the format its extension names; as glTF,
/// in the frame of the node that placed the input file's mesh, if it was a
/// glTF file with one (a quantized file's dequantizing transform stays the
/// node's).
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
    std::fs::write(path, io::export_in_frame(&mesh, format, scene.file_frame()))
        .map_err(|e| format!("cannot write {name}: {e}"))
}
