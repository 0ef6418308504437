//! The command line: deform a built-in surface inside a boundary and write
//! the mesh, statistics and point queries. A thin shell over `Scene`.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

/// The command line is native only; the browser has its own shell.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use clap::{Args, Parser, Subcommand};
    use glam::DVec3;
    use plate_sculpt::mesh::Mesh;
    use plate_sculpt::plate::Material;
    use plate_sculpt::scene::Scene;
    use plate_sculpt::surfaces::BuiltinSurface;
    use serde::Serialize;
    use std::io::Write;
    use std::path::PathBuf;
    use std::process::ExitCode;

    /// Largest grid accepted on the command line (quads per side).
    const MAX_RESOLUTION: u32 = 2048;

    #[derive(Parser)]
    #[command(
        name = "plate-sculpt",
        version,
        about = "Sculpt a surface like a clamped thin elastic plate"
    )]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Deform the region inside a boundary by the closed-form plate solution.
        Deform(DeformArgs),
    }

    #[derive(Args)]
    struct DeformArgs {
        /// Built-in surface: plane, dome or wave.
        #[arg(long, default_value = "plane")]
        surface: String,
        /// Quads per side of the surface's grid.
        #[arg(long, default_value_t = 128)]
        resolution: u32,
        /// Boundary points "x,y,z;x,y,z;...", snapped to the surface, closed from the last to the first.
        #[arg(long, allow_hyphen_values = true)]
        boundary: String,
        /// Young's modulus E (> 0).
        #[arg(long = "E", default_value_t = 10000.0, allow_hyphen_values = true)]
        youngs_modulus: f64,
        /// Poisson's ratio μ (-1 < μ < 1; 0.5 and above is accepted as non-physical).
        #[arg(long = "nu", default_value_t = 0.3, allow_hyphen_values = true)]
        poisson_ratio: f64,
        /// Thickness h (> 0).
        #[arg(long = "h", default_value_t = 0.1, allow_hyphen_values = true)]
        thickness: f64,
        /// Force per unit area "qx,qy,qz".
        #[arg(long, default_value = "0,0,100", allow_hyphen_values = true)]
        force: String,
        /// Write the deformed mesh as OBJ.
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
        surface: &'static str,
        resolution: u32,
        vertices: usize,
        #[serde(rename = "E")]
        youngs_modulus: f64,
        nu: f64,
        h: f64,
        force: [f64; 3],
        #[serde(rename = "D")]
        rigidity: f64,
        m: [f64; 3],
        max_displacement: f64,
        region_vertices: usize,
        centre: [f64; 3],
        boundary: Vec<[f64; 3]>,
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

    pub fn main() -> ExitCode {
        let cli = match Cli::try_parse() {
            Ok(cli) => cli,
            Err(e)
                if matches!(
                    e.kind(),
                    clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
                ) =>
            {
                e.exit()
            }
            Err(e)
                if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand =>
            {
                e.exit()
            }
            Err(e) => {
                // One line: clap's first paragraph names the problem, on one or more lines.
                let text = e.to_string();
                let problem: Vec<&str> = text
                    .split("\n\n")
                    .next()
                    .unwrap_or_default()
                    .lines()
                    .map(str::trim)
                    .collect();
                let problem = problem.join(" ");
                eprintln!(
                    "plate-sculpt: {} (see plate-sculpt --help)",
                    problem.trim_start_matches("error: ")
                );
                return ExitCode::from(2);
            }
        };
        let result = match cli.command {
            Command::Deform(args) => deform(args),
        };
        match result {
            Ok(()) => ExitCode::SUCCESS,
            Err(message) => {
                eprintln!("plate-sculpt: {message}");
                ExitCode::FAILURE
            }
        }
    }

    fn deform(args: DeformArgs) -> Result<(), String> {
        let surface = BuiltinSurface::from_name(&args.surface).ok_or_else(|| {
            let names: Vec<_> = BuiltinSurface::ALL.iter().map(|s| s.name()).collect();
            format!(
                "unknown surface \"{}\"; choose one of {}",
                args.surface,
                names.join(", ")
            )
        })?;
        if !(1..=MAX_RESOLUTION).contains(&args.resolution) {
            return Err(format!(
                "--resolution {} is outside 1 to {MAX_RESOLUTION}",
                args.resolution
            ));
        }
        let material = Material::new(args.youngs_modulus, args.poisson_ratio, args.thickness)
            .map_err(|e| e.to_string())?;
        let force = parse_vector(&args.force).map_err(|e| format!("--force: {e}"))?;
        let boundary = parse_points(&args.boundary).map_err(|e| format!("--boundary: {e}"))?;
        let queries = args
            .query
            .as_deref()
            .map(parse_points)
            .transpose()
            .map_err(|e| format!("--query: {e}"))?;

        let mut scene = Scene::new(surface, args.resolution);
        scene
            .set_plate(material, force)
            .map_err(|e| e.to_string())?;
        for p in &boundary {
            scene.add_point_near(p.as_vec3());
        }
        scene.close().map_err(|e| format!("cannot deform: {e}"))?;

        if let Some(path) = &args.out {
            let mut mesh: Mesh = scene.mesh().clone();
            mesh.set_positions(scene.deformed_positions())
                .map_err(|e| e.to_string())?;
            let file = std::fs::File::create(path)
                .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
            let mut out = std::io::BufWriter::new(file);
            plate_sculpt::io::write_obj(&mesh, &mut out)
                .and_then(|_| out.flush())
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        if let Some(target) = &args.stats {
            let readouts = scene.readouts();
            let stats = Stats {
                surface: surface.name(),
                resolution: args.resolution,
                vertices: scene.mesh().vertex_count(),
                youngs_modulus: material.youngs_modulus(),
                nu: material.poisson_ratio(),
                h: material.thickness(),
                force: force.to_array(),
                rigidity: readouts.rigidity,
                m: readouts.amplitude.to_array(),
                max_displacement: readouts.max_displacement,
                region_vertices: readouts.region_vertices,
                centre: readouts.centre.unwrap_or_default().to_array(),
                boundary: scene
                    .points()
                    .iter()
                    .map(|p| p.position.as_dvec3().to_array())
                    .collect(),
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

    /// "x,y,z" with finite numbers.
    fn parse_vector(text: &str) -> Result<DVec3, String> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(format!(
                "\"{text}\" needs three comma-separated numbers x,y,z"
            ));
        }
        let mut v = [0.0; 3];
        for (slot, part) in v.iter_mut().zip(&parts) {
            let value: f64 = part
                .parse()
                .map_err(|_| format!("\"{part}\" is not a number"))?;
            if !value.is_finite() {
                return Err(format!("\"{part}\" is not a finite number"));
            }
            *slot = value;
        }
        Ok(DVec3::from_array(v))
    }

    /// "x,y,z;x,y,z;..." (a trailing ';' is allowed).
    fn parse_points(text: &str) -> Result<Vec<DVec3>, String> {
        text.split(';')
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .enumerate()
            .map(|(i, p)| parse_vector(p).map_err(|e| format!("point {}: {e}", i + 1)))
            .collect()
    }

    #[cfg(test)]
    mod tests {
        use super::*;

        #[test]
        fn parses_points_and_rejects_junk() {
            assert_eq!(
                parse_points("0,0,0; 1,2,3;").unwrap(),
                vec![DVec3::ZERO, DVec3::new(1.0, 2.0, 3.0)]
            );
            assert!(parse_points("0,0").unwrap_err().contains("three"));
            assert!(parse_points("0,nan,0").unwrap_err().contains("finite"));
            assert!(parse_points("0,x,0").unwrap_err().contains("not a number"));
            assert_eq!(
                parse_vector("-50,0,0").unwrap(),
                DVec3::new(-50.0, 0.0, 0.0)
            );
        }
    }
}
