//! The Python package (`python/`, `import plate_sculpt`): its wheel, built
//! by maturin, and its tests (pytest on `tests/python/`), each in a
//! virtual environment of its own under `target/python/` that this module
//! creates and fills from PyPI with pip, so that nothing is installed by
//! hand.

use crate::tools;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What the wheel's build environment holds.
const BUILD_PACKAGES: &[&str] = &["maturin>=1.5,<2"];

/// What the tests' environment holds beside the wheel.
const TEST_PACKAGES: &[&str] = &["numpy", "pytest"];

/// What the widget's environment holds beside the wheel: JupyterLab,
/// marimo and anywidget (the widget's tests, tests/browser/jupyter.mjs and
/// marimo.mjs), pytest.
const WIDGET_PACKAGES: &[&str] = &["numpy", "pytest", "jupyterlab", "marimo", "anywidget>=0.9"];

/// The files of dist/ the widget ships in the wheel (`plate_sculpt/web/`):
/// the npm package's scripts, style and modules, without its TypeScript
/// declarations (plate_sculpt/widget.py sends whatever web/ holds).
fn widget_files_of_dist() -> impl Iterator<Item = &'static str> {
    crate::package::FILES
        .into_iter()
        .filter(|file| !file.ends_with(".d.ts"))
}

/// How the wheel is compiled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Profile {
    /// Optimised (dist/python/).
    Release,
    /// The test build's profile: its dependencies are already built by the
    /// Rust tests, and the solvers' crates are optimised in it anyway.
    Dev,
}

/// The test's lanes may ask at once (the native lane builds the wheel
/// while the Python lane makes its environments): one venv and one pip at
/// a time.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// `target/python/NAME`, a virtual environment with `packages` installed
/// (made when missing; pip leaves what is already there). Returns its
/// folder.
pub fn environment(root: &Path, name: &str, packages: &[&str]) -> Result<PathBuf, String> {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let dir = venv(root, name)?;
    tools::run(pip_install(&dir).args(packages))?;
    Ok(dir)
}

/// `target/python/NAME`, a virtual environment (made when missing, with
/// nothing installed in it).
fn venv(root: &Path, name: &str) -> Result<PathBuf, String> {
    let dir = root.join("target/python").join(name);
    if !python(&dir).exists() {
        tools::step(&format!(
            "Python: a virtual environment in {}",
            dir.display()
        ));
        tools::run(
            Command::new(tools::ensure_python()?)
                .args(["-m", "venv"])
                .arg(&dir),
        )?;
    }
    Ok(dir)
}

/// The environment in which maturin builds PyO3: its interpreter and that
/// interpreter's signature (`cpython-3.11-64bit`), as maturin sets them
/// for cargo. PyO3's build script is run again whenever either changes,
/// and PyO3, numpy and the package's crate are compiled again after it, so
/// every cargo command that builds the workspace sets them too: without,
/// the test build, the wheel and the command line's build compiled PyO3
/// one after another, three times. Makes the build environment's
/// interpreter if it is missing (without maturin: that is pip's, later).
pub fn pyo3_env(root: &Path) -> Result<[(&'static str, String); 2], String> {
    let interpreter = {
        let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
        python(&venv(root, "build")?)
    };
    let out = Command::new(&interpreter)
        .args([
            "-c",
            "import struct, sys; v = sys.version_info; \
             print(f'{sys.implementation.name}-{v.major}.{v.minor}-{struct.calcsize(\"P\") * 8}bit')",
        ])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", interpreter.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} could not say its version: {}",
            interpreter.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok([
        ("PYO3_PYTHON", interpreter.display().to_string()),
        (
            "PYO3_ENVIRONMENT_SIGNATURE",
            String::from_utf8_lossy(&out.stdout).trim().to_string(),
        ),
    ])
}

/// The environment's interpreter.
fn python(environment: &Path) -> PathBuf {
    environment.join("bin/python")
}

/// The wheel's build environment (maturin).
pub fn build_environment(root: &Path) -> Result<PathBuf, String> {
    environment(root, "build", BUILD_PACKAGES)
}

/// Builds the wheel into `out` (emptied of older wheels first) and returns
/// its path. With `dist` (a written dist/), the widget's files go in too;
/// without, the wheel has no widget (`Widget()` says so).
pub fn wheel(
    root: &Path,
    out: &Path,
    profile: Profile,
    dist: Option<&Path>,
) -> Result<PathBuf, String> {
    let build = build_environment(root)?;
    widget_files(root, dist)?;
    if out.exists() {
        for old in wheels(out)? {
            std::fs::remove_file(&old)
                .map_err(|e| format!("cannot remove {}: {e}", old.display()))?;
        }
    }
    tools::step(&format!(
        "Python: the wheel ({profile:?}) into {}",
        out.display()
    ));
    let mut command = Command::new(build.join("bin/maturin"));
    command
        .args(["build", "--manifest-path"])
        .arg(root.join("python/Cargo.toml"))
        .arg("--out")
        .arg(out)
        // The interpreter only names the platform: the wheel is abi3.
        .arg("--interpreter")
        .arg(python(&build))
        .current_dir(root);
    match profile {
        Profile::Release => command.arg("--release"),
        // The tests' build is linted as it compiles, as the Rust tests are
        // (clippy's driver around rustc for the workspace's crates).
        // `test-build`: the test build's features in the shared
        // dependencies, so that none is compiled again (python/Cargo.toml).
        Profile::Dev => crate::lint::with_clippy(command.args([
            "--profile",
            "dev",
            "--features",
            "test-build",
        ]))?,
    };
    tools::run(&mut command)?;
    let mut built = wheels(out)?;
    match (built.pop(), built.is_empty()) {
        (Some(wheel), true) => Ok(wheel),
        _ => Err(format!("maturin left no single wheel in {}", out.display())),
    }
}

/// Fills `python/plate_sculpt/web/` (ignored by git) from `dist`, or
/// empties it: maturin packs what python/plate_sculpt/ holds.
fn widget_files(root: &Path, dist: Option<&Path>) -> Result<(), String> {
    let web = root.join("python/plate_sculpt/web");
    if web.exists() {
        std::fs::remove_dir_all(&web)
            .map_err(|e| format!("cannot clear {}: {e}", web.display()))?;
    }
    let Some(dist) = dist else { return Ok(()) };
    std::fs::create_dir_all(web.join("pkg"))
        .map_err(|e| format!("cannot create {}: {e}", web.display()))?;
    for file in widget_files_of_dist() {
        std::fs::copy(dist.join(file), web.join(file)).map_err(|e| {
            format!("cannot copy dist/{file} for the widget (is dist/ written?): {e}")
        })?;
    }
    Ok(())
}

fn wheels(dir: &Path) -> Result<Vec<PathBuf>, String> {
    Ok(std::fs::read_dir(dir)
        .map_err(|e| format!("cannot list {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "whl"))
        .collect())
}

/// The tests' environment, ready but for the wheel (made beside the
/// wheel's build: pip and the builds share no lock).
pub fn test_environment(root: &Path) -> Result<PathBuf, String> {
    environment(root, "test", TEST_PACKAGES)
}

/// The widget's environment (JupyterLab, anywidget), ready but for the
/// wheel.
pub fn widget_environment(root: &Path) -> Result<PathBuf, String> {
    environment(root, "widget", WIDGET_PACKAGES)
}

/// Installs `wheel` (its dependencies are in the environment already).
pub fn install(environment: &Path, wheel: &Path) -> Result<(), String> {
    tools::run(
        pip_install(environment)
            .args(["--force-reinstall", "--no-deps"])
            .arg(wheel),
    )
}

/// `pip install`, quietly, with `environment`'s interpreter, writing no
/// bytecode: Python compiles a module when it is first imported, so only
/// what the tests import is compiled, not all of JupyterLab's and marimo's
/// sources at install time.
fn pip_install(environment: &Path) -> Command {
    let mut command = Command::new(python(environment));
    command.args([
        "-m",
        "pip",
        "install",
        "--quiet",
        "--disable-pip-version-check",
        "--no-compile",
    ]);
    command
}

/// pytest on `tests` with `environment`'s interpreter, from that folder
/// (the installed wheel, not python/'s sources).
pub fn pytest(environment: &Path, tests: &Path) -> Command {
    let mut command = Command::new(python(environment));
    command
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .arg(tests)
        .current_dir(environment);
    command
}

/// Installs `wheel` into the tests' environment and runs pytest on
/// tests/python; `cli` is the command line's binary the tests compare with.
pub fn test(root: &Path, environment: &Path, wheel: &Path, cli: &Path) -> Result<(), String> {
    install(environment, wheel)?;
    tools::step("Python: pytest tests/python");
    tools::run(pytest(environment, &root.join("tests/python")).env("PLATE_SCULPT_CLI", cli))
}
