//! Arguments, dispatch, and the one-line error convention.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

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
    Deform(Box<crate::deform::DeformArgs>),
    /// Draw one of the paper's figures (see `presets`) as a PNG file.
    Figure(crate::figure::FigureArgs),
    /// Draw every figure into a folder, one PNG each.
    Figures(crate::figure::FiguresArgs),
    /// List the figures: id and title.
    Presets,
}

pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e)
            if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp
                    | clap::error::ErrorKind::DisplayVersion
                    | clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) =>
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
        Command::Deform(args) => crate::deform::run(*args),
        Command::Figure(args) => crate::figure::run_one(args),
        Command::Figures(args) => crate::figure::run_all(args),
        Command::Presets => {
            for p in plate_sculpt::scene::presets::all() {
                println!("{:<6} {}", p.id, p.title);
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("plate-sculpt: {message}");
            ExitCode::FAILURE
        }
    }
}
