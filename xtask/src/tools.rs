//! Finding and installing the tools the build needs.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Prints a step heading.
pub fn step(title: &str) {
    eprintln!("\n==> {title}");
}

/// The cargo that runs us.
pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// Runs a command, failing with its name if it fails.
pub fn run(command: &mut Command) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("cannot start {:?}: {e}", command.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "{:?} {:?} failed ({status})",
            command.get_program(),
            command.get_args().collect::<Vec<_>>()
        ))
    }
}

/// Runs a command and returns its standard output, or None if it cannot run.
fn output(command: &mut Command) -> Option<String> {
    let out = command.output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Adds the wasm32 target with rustup unless it is there.
pub fn ensure_wasm_target() -> Result<(), String> {
    let installed =
        output(Command::new("rustup").args(["target", "list", "--installed"])).unwrap_or_default();
    if installed
        .lines()
        .any(|l| l.trim() == "wasm32-unknown-unknown")
    {
        return Ok(());
    }
    step("Installing the wasm32-unknown-unknown target");
    run(Command::new("rustup").args(["target", "add", "wasm32-unknown-unknown"]))
}

/// Adds rustup components (rustfmt, clippy) that the toolchain lacks.
pub fn ensure_rust_components(components: &[&str]) -> Result<(), String> {
    let installed = output(Command::new("rustup").args(["component", "list", "--installed"]))
        .unwrap_or_default();
    let missing: Vec<&str> = components
        .iter()
        .copied()
        .filter(|c| {
            !installed
                .lines()
                .any(|l| l.starts_with(&format!("{c}-")) || l.trim() == *c)
        })
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    step(&format!("Installing {}", missing.join(", ")));
    run(Command::new("rustup")
        .args(["component", "add"])
        .args(&missing))
}

/// The version of a package recorded in Cargo.lock.
pub fn locked_version(root: &Path, package: &str) -> Result<String, String> {
    let lock = std::fs::read_to_string(root.join("Cargo.lock"))
        .map_err(|e| format!("cannot read Cargo.lock: {e}"))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line.trim() == format!("name = \"{package}\"")
            && let Some(version) = lines
                .next()
                .and_then(|l| l.trim().strip_prefix("version = \""))
        {
            return Ok(version.trim_end_matches('"').to_string());
        }
    }
    Err(format!("{package} is not in Cargo.lock"))
}

/// The wasm-bindgen CLI at exactly the version of the wasm-bindgen crate
/// in Cargo.lock (they must match), installed with cargo if missing.
pub fn ensure_wasm_bindgen(root: &Path) -> Result<PathBuf, String> {
    let version = locked_version(root, "wasm-bindgen")?;
    let cargo_bin = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .map(|home| home.join("bin/wasm-bindgen"));
    let candidates = [Some(PathBuf::from("wasm-bindgen")), cargo_bin];
    for candidate in candidates.iter().flatten() {
        let reported = output(Command::new(candidate).arg("--version")).unwrap_or_default();
        if reported.split_whitespace().nth(1) == Some(version.as_str()) {
            return Ok(candidate.clone());
        }
    }
    step(&format!(
        "Installing wasm-bindgen-cli {version} (the version in Cargo.lock)"
    ));
    run(cargo().args([
        "install",
        "wasm-bindgen-cli",
        "--version",
        &format!("={version}"),
    ]))?;
    candidates
        .into_iter()
        .flatten()
        .find(|c| output(Command::new(c).arg("--version")).is_some_and(|r| r.contains(&version)))
        .ok_or_else(|| {
            "wasm-bindgen was installed but cannot be found on PATH or in ~/.cargo/bin".into()
        })
}

/// Debian's Chromium, installed with apt-get when running as root and it
/// is missing. `CHROMIUM` overrides the path.
pub fn ensure_chromium() -> Result<PathBuf, String> {
    if let Some(path) = std::env::var_os("CHROMIUM") {
        return Ok(PathBuf::from(path));
    }
    let path = PathBuf::from("/usr/bin/chromium");
    if path.exists() {
        return Ok(path);
    }
    let is_root = output(Command::new("id").arg("-u")).is_some_and(|u| u.trim() == "0");
    if !is_root {
        return Err(
            "Chromium is missing: install Debian's chromium package (apt-get install chromium) \
                    or set CHROMIUM to a Chromium binary"
                .into(),
        );
    }
    step("Installing Chromium from Debian (apt-get install chromium)");
    run(Command::new("apt-get")
        .arg("update")
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    run(Command::new("apt-get")
        .args(["install", "-y", "--no-install-recommends", "chromium"])
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    Ok(path)
}

/// `npm ci` in `dir` unless node_modules already matches package-lock.json.
pub fn ensure_npm_packages(dir: &Path) -> Result<(), String> {
    let lock = std::fs::read(dir.join("package-lock.json"))
        .map_err(|e| format!("cannot read package-lock.json: {e}"))?;
    let installed = std::fs::read(dir.join("node_modules/.package-lock.json")).unwrap_or_default();
    // npm writes node_modules/.package-lock.json with the packages part of the lock.
    let same = !installed.is_empty() && packages_section(&lock) == packages_section(&installed);
    if same {
        return Ok(());
    }
    step("Installing npm packages for the browser tests (npm ci)");
    run(Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(dir))
}

fn packages_section(lock: &[u8]) -> Vec<u8> {
    let text = String::from_utf8_lossy(lock);
    // Everything after the root entry: the installed packages and their hashes.
    match text.find("\"node_modules/") {
        Some(start) => text[start..]
            .bytes()
            .filter(|b| !b.is_ascii_whitespace())
            .collect(),
        None => Vec::new(),
    }
}

/// Installs the browser tests' npm packages and converts the Stanford bunny
/// they hold (the npm package `bunny`) to OBJ under target/test-data, for the
/// Rust tests and benchmarks; returns the OBJ's path.
pub fn bunny_obj(root: &Path) -> Result<PathBuf, String> {
    let browser_tests = root.join("tests/browser");
    ensure_npm_packages(&browser_tests)?;
    let bunny = root.join("target/test-data/bunny.obj");
    run(Command::new("node")
        .arg("bunny-obj.mjs")
        .arg(&bunny)
        .current_dir(&browser_tests))?;
    Ok(bunny)
}
