//! Finding and installing the tools the build needs, and running commands:
//! to the terminal, or to the log of the stage a thread is running, at the
//! priority that thread asks for, and stopped when another stage fails.

use std::cell::RefCell;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// What `run` answers for a command it did not start, or killed, because
/// another stage failed.
pub const STOPPED: &str = "stopped: another stage failed";

/// Set once a stage fails: commands still running are killed, no new one starts.
static STOP: AtomicBool = AtomicBool::new(false);

/// Stops every command `run` started, in every thread, and any it would start.
pub fn stop_all() {
    STOP.store(true, Ordering::SeqCst);
}

/// Whether a stage has failed.
pub fn stopping() -> bool {
    STOP.load(Ordering::SeqCst)
}

/// Where this thread's commands write and how nice they are.
#[derive(Default)]
struct Context {
    log: Option<File>,
    nice: u8,
}

thread_local! {
    static CONTEXT: RefCell<Context> = RefCell::new(Context::default());
}

/// Runs `work` with this thread's commands and notes written to `log`
/// instead of the terminal (for stages running side by side).
pub fn logged_to<T>(log: File, work: impl FnOnce() -> T) -> T {
    let before = CONTEXT.with(|c| c.borrow_mut().log.replace(log));
    let result = work();
    CONTEXT.with(|c| c.borrow_mut().log = before);
    result
}

/// Runs `work` with this thread's commands started under `nice -n level`:
/// work nothing waits for takes the cores only when the rest leaves them.
pub fn niced<T>(level: u8, work: impl FnOnce() -> T) -> T {
    let before = CONTEXT.with(|c| std::mem::replace(&mut c.borrow_mut().nice, level));
    let result = work();
    CONTEXT.with(|c| c.borrow_mut().nice = before);
    result
}

/// A thread's log and priority, handed to a thread it starts.
pub struct Inherited {
    log: Option<File>,
    nice: u8,
}

/// This thread's log and priority, for a thread it is about to start.
pub fn inherit() -> Inherited {
    CONTEXT.with(|c| {
        let c = c.borrow();
        Inherited {
            log: c.log.as_ref().and_then(|f| f.try_clone().ok()),
            nice: c.nice,
        }
    })
}

impl Inherited {
    /// Runs `work` in this thread with the log and priority of the thread
    /// that made `self`.
    pub fn apply<T>(self, work: impl FnOnce() -> T) -> T {
        let nice = self.nice;
        match self.log {
            Some(log) => logged_to(log, || niced(nice, work)),
            None => niced(nice, work),
        }
    }
}

/// Prints a line: to this thread's log if it has one, else to stderr.
pub fn say(line: &str) {
    CONTEXT.with(|c| match c.borrow_mut().log.as_mut() {
        Some(log) => {
            // A log that cannot be written loses a note, not the run.
            let _ = writeln!(log, "{line}");
        }
        None => eprintln!("{line}"),
    });
}

/// Prints a step heading.
pub fn step(title: &str) {
    say(&format!("\n==> {title}"));
}

/// The cargo that runs us.
pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// Runs a command, failing with its name if it fails; killed if another
/// stage fails meanwhile.
pub fn run(command: &mut Command) -> Result<(), String> {
    if stopping() {
        return Err(STOPPED.into());
    }
    let (log, nice) = CONTEXT.with(|c| {
        let c = c.borrow();
        (c.log.as_ref().map(File::try_clone), c.nice)
    });
    let mut niced;
    let command = if nice > 0 {
        niced = with_nice(command, nice);
        &mut niced
    } else {
        command
    };
    if let Some(log) = log {
        let log = log.map_err(|e| format!("cannot write the log: {e}"))?;
        let err = log
            .try_clone()
            .map_err(|e| format!("cannot write the log: {e}"))?;
        command.stdout(log).stderr(err);
    }
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot start {:?}: {e}", command.get_program()))?;
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if stopping() => {
                // Its own children (rustc, Chromium) end with their work.
                let _ = child.kill();
                let _ = child.wait();
                return Err(STOPPED.into());
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(50)),
            Err(e) => return Err(format!("cannot wait for {:?}: {e}", command.get_program())),
        }
    };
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

/// The same command under `nice -n level`: its program, arguments,
/// environment and folder.
fn with_nice(command: &Command, level: u8) -> Command {
    let mut niced = Command::new("nice");
    niced
        .arg("-n")
        .arg(level.to_string())
        .arg(command.get_program())
        .args(command.get_args());
    for (key, value) in command.get_envs() {
        match value {
            Some(value) => niced.env(key, value),
            None => niced.env_remove(key),
        };
    }
    if let Some(dir) = command.get_current_dir() {
        niced.current_dir(dir);
    }
    niced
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
    // Unoptimised: measured on the 2-core build machine, its build took
    // 74 s (121 s of CPU) against 163 s (292 s) optimised, and it then
    // writes the three modules' bindings in 2.5 s instead of 0.6 s, the
    // same bytes.
    run(cargo().args([
        "install",
        "wasm-bindgen-cli",
        "--debug",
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

/// Runs `apt-get update` and `apt-get install` of `packages`, one caller
/// at a time: the lanes of `cargo xtask test` may each need a Debian
/// package on a fresh machine, and two apt-gets at once fail on dpkg's lock.
fn apt_install(packages: &[&str]) -> Result<(), String> {
    static APT: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one_at_a_time = APT.lock().unwrap_or_else(|e| e.into_inner());
    run(Command::new("apt-get")
        .arg("update")
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    run(Command::new("apt-get")
        .args(["install", "-y", "--no-install-recommends"])
        .args(packages)
        .env("DEBIAN_FRONTEND", "noninteractive"))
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
    apt_install(&["chromium"])?;
    Ok(path)
}

/// What the engine suite (tests/browser/engines/) runs on: Debian's Firefox
/// ESR, WebKitGTK's MiniBrowser and its WebDriver, and Xvfb for their windows.
const ENGINE_FILES: [(&str, &str); 5] = [
    ("/usr/bin/firefox-esr", "firefox-esr"),
    ("/usr/bin/WebKitWebDriver", "webkit2gtk-driver"),
    (
        "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser",
        "webkit2gtk-driver",
    ),
    ("/usr/bin/xvfb-run", "xvfb"),
    ("/usr/bin/xauth", "xauth"),
];

/// Debian's Firefox ESR, WebKitGTK (MiniBrowser and WebKitWebDriver) and
/// Xvfb, installed with apt-get when running as root and missing.
pub fn ensure_engines() -> Result<(), String> {
    let mut missing: Vec<&str> = ENGINE_FILES
        .iter()
        .filter(|(path, _)| !Path::new(path).exists())
        .map(|(_, package)| *package)
        .collect();
    missing.dedup();
    if missing.is_empty() {
        return Ok(());
    }
    let is_root = output(Command::new("id").arg("-u")).is_some_and(|u| u.trim() == "0");
    if !is_root {
        return Err(format!(
            "the Firefox and WebKit tests need Debian's {}: install them (apt-get install {})",
            missing.join(", "),
            missing.join(" ")
        ));
    }
    step(&format!(
        "Installing Firefox, WebKit and Xvfb from Debian (apt-get install {})",
        missing.join(" ")
    ));
    apt_install(&missing)
}

/// A Python 3 that can make virtual environments: Debian's python3-venv
/// is installed with apt-get when running as root and `python3 -m venv`
/// would fail (Debian's python3 has no ensurepip without it). `PYTHON`
/// overrides the interpreter.
pub fn ensure_python() -> Result<PathBuf, String> {
    let python = std::env::var_os("PYTHON").map_or_else(|| "python3".into(), PathBuf::from);
    let can_venv =
        || output(Command::new(&python).args(["-c", "import ensurepip, venv"])).is_some();
    if can_venv() {
        return Ok(python);
    }
    let is_root = output(Command::new("id").arg("-u")).is_some_and(|u| u.trim() == "0");
    if !is_root || std::env::var_os("PYTHON").is_some() {
        return Err(format!(
            "{} cannot make virtual environments: install Python 3.9 or later with its venv \
             module (Debian: apt-get install python3-venv), or set PYTHON to one",
            python.display()
        ));
    }
    step("Installing Python's venv from Debian (apt-get install python3-venv)");
    apt_install(&["python3-venv"])?;
    if can_venv() {
        Ok(python)
    } else {
        Err("python3-venv was installed but python3 still cannot make environments".into())
    }
}

/// `program`, unable to raise its own priority (or its children's) above
/// the others'. Chromium raises its GPU process to nice -8 where it may (as
/// root, here and in CI), and under SwiftShader that process does the
/// rendering: beside two browser suites the native lane's test build took
/// 23:51 of a fresh clone's 28:42 run (4:27 alone), and the run ended with
/// that lane alone.
/// Where the process may change priorities (CAP_SYS_NICE) and util-linux's
/// `setpriv` is there, `program` runs under it without that capability;
/// elsewhere nothing can raise a priority, and `program` runs as it is.
pub fn at_most_normal_priority(program: &str) -> Command {
    // CAP_SYS_NICE is capability 23 (linux/capability.h).
    let may_renice = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            let hex = status.lines().find_map(|l| l.strip_prefix("CapEff:"))?;
            u64::from_str_radix(hex.trim(), 16).ok()
        })
        .is_some_and(|effective| effective & (1 << 23) != 0);
    let setpriv = Path::new("/usr/bin/setpriv");
    if may_renice && setpriv.exists() {
        let mut command = Command::new(setpriv);
        command
            .args(["--bounding-set", "-sys_nice", "--inh-caps", "-sys_nice"])
            .arg(program);
        command
    } else {
        Command::new(program)
    }
}

/// `npm ci` in `dir` unless node_modules already matches package-lock.json.
pub fn ensure_npm_packages(dir: &Path) -> Result<(), String> {
    let lock = std::fs::read(dir.join("package-lock.json"))
        .map_err(|e| format!("cannot read package-lock.json: {e}"))?;
    let installed = std::fs::read(dir.join("node_modules/.package-lock.json")).unwrap_or_default();
    if npm_installed(&lock, &installed) {
        return Ok(());
    }
    step("Installing npm packages for the browser tests (npm ci)");
    run(Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(dir))
}

/// Whether `installed` (npm's node_modules/.package-lock.json) holds every
/// package of `lock` as locked. npm leaves out the optional packages of
/// other platforms (sharp's builds for macOS, musl, ARM), so a package
/// missing there is installed as far as npm ci is concerned when the lock
/// marks it optional; comparing the two files whole ran npm ci on every
/// call (three times a run, 20 s each).
fn npm_installed(lock: &[u8], installed: &[u8]) -> bool {
    let packages = |bytes: &[u8]| {
        serde_json::from_slice::<serde_json::Value>(bytes)
            .ok()
            .and_then(|v| v.get("packages")?.as_object().cloned())
    };
    let (Some(locked), Some(installed)) = (packages(lock), packages(installed)) else {
        return false;
    };
    locked
        .iter()
        // The root entry (the project itself) is not in node_modules.
        .filter(|(path, _)| !path.is_empty())
        .all(|(path, entry)| match installed.get(path) {
            Some(there) => there == entry,
            None => entry.get("optional").and_then(|o| o.as_bool()) == Some(true),
        })
}

/// Where [`bunny_obj`] writes the bunny.
pub fn bunny_path(root: &Path) -> PathBuf {
    root.join("target/test-data/bunny.obj")
}

/// Where [`gltf_fixtures`] writes the glTF files.
pub fn gltf_fixtures_path(root: &Path) -> PathBuf {
    root.join("target/test-data/gltf")
}

/// Installs the browser tests' npm packages and converts the Stanford bunny
/// they hold (the npm package `bunny`) to OBJ under target/test-data, for the
/// Rust tests and benchmarks; returns the OBJ's path.
pub fn bunny_obj(root: &Path) -> Result<PathBuf, String> {
    let browser_tests = root.join("tests/browser");
    ensure_npm_packages(&browser_tests)?;
    let bunny = bunny_path(root);
    run(Command::new("node")
        .arg("bunny-obj.mjs")
        .arg(&bunny)
        .current_dir(&browser_tests))?;
    Ok(bunny)
}

/// The bunny as glTF files the way people's tools write them (obj2gltf,
/// gltf-transform, gltfpack: tests/browser/gltf-fixtures.mjs), made once
/// under target/test-data/gltf for the Rust and browser tests; the folder.
pub fn gltf_fixtures(root: &Path) -> Result<PathBuf, String> {
    let browser_tests = root.join("tests/browser");
    ensure_npm_packages(&browser_tests)?;
    let dir = gltf_fixtures_path(root);
    run(Command::new("node")
        .arg("gltf-fixtures.mjs")
        .arg(&dir)
        .current_dir(&browser_tests))?;
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::npm_installed;

    const LOCK: &str = r#"{"packages": {
        "": {"name": "browser-tests"},
        "node_modules/sharp": {"version": "0.34.1", "integrity": "sha512-a"},
        "node_modules/@img/sharp-darwin-arm64": {"version": "0.34.1", "optional": true}
    }}"#;

    #[test]
    fn the_other_platforms_optional_packages_need_not_be_there() {
        let installed = r#"{"packages": {
            "node_modules/sharp": {"version": "0.34.1", "integrity": "sha512-a"}
        }}"#;
        assert!(npm_installed(LOCK.as_bytes(), installed.as_bytes()));
    }

    #[test]
    fn a_missing_or_other_package_needs_npm_ci() {
        let missing = r#"{"packages": {}}"#;
        let other = r#"{"packages": {
            "node_modules/sharp": {"version": "0.33.0", "integrity": "sha512-b"}
        }}"#;
        assert!(!npm_installed(LOCK.as_bytes(), missing.as_bytes()));
        assert!(!npm_installed(LOCK.as_bytes(), other.as_bytes()));
        assert!(!npm_installed(LOCK.as_bytes(), b""));
    }
}
