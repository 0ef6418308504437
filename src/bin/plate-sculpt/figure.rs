//! `plate-sculpt figure` and `figures`: presets drawn offscreen with the
//! same renderer as the browser (wgpu natively: Vulkan, or GL over EGL;
//! on the CPU through lavapipe or llvmpipe where there is no GPU).

use crate::parse;
use clap::Args;
use plate_sculpt::render::Gpu;
use plate_sculpt::scene::presets::{self, Preset};
use plate_sculpt::session::figure;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct FigureArgs {
    /// The figure's id, e.g. fig5c (see `plate-sculpt presets`).
    preset: String,
    /// The PNG file to write.
    #[arg(long)]
    out: PathBuf,
    /// Image size in pixels, WxH.
    #[arg(long, default_value = "800x600")]
    size: String,
}

#[derive(Args)]
pub struct FiguresArgs {
    /// The folder to write <id>.png files into (created if missing).
    #[arg(long)]
    out_dir: PathBuf,
    /// Image size in pixels, WxH.
    #[arg(long, default_value = "800x600")]
    size: String,
}

pub fn run_one(args: FigureArgs) -> Result<(), String> {
    let size = parse::size(&args.size).map_err(|e| format!("--size: {e}"))?;
    let preset = presets::find(&args.preset).map_err(|e| e.to_string())?;
    let gpu = open_gpu()?;
    draw(&gpu, &preset, size, &args.out)
}

pub fn run_all(args: FiguresArgs) -> Result<(), String> {
    let size = parse::size(&args.size).map_err(|e| format!("--size: {e}"))?;
    std::fs::create_dir_all(&args.out_dir)
        .map_err(|e| format!("cannot create {}: {e}", args.out_dir.display()))?;
    let gpu = open_gpu()?;
    for preset in presets::all() {
        let path = args.out_dir.join(format!("{}.png", preset.id));
        draw(&gpu, &preset, size, &path)?;
        println!("{}", path.display());
    }
    Ok(())
}

fn open_gpu() -> Result<Gpu, String> {
    pollster::block_on(Gpu::headless()).map_err(|e| {
        format!(
            "{e}; figures need a Vulkan or OpenGL (EGL) driver, such as Mesa's lavapipe or llvmpipe"
        )
    })
}

fn draw(
    gpu: &Gpu,
    preset: &Preset,
    (width, height): (u32, u32),
    path: &Path,
) -> Result<(), String> {
    let pixels = figure::render_preset(gpu, preset.id, width, height)
        .map_err(|e| format!("{}: {e}", preset.id))?;
    let file = std::fs::File::create(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    encoder
        .write_header()
        .and_then(|mut writer| writer.write_image_data(&pixels))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
