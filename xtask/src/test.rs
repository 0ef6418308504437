//! `cargo xtask test`: every check, in three lanes side by side so that the
//! two cores are kept busy — the browser's (wasm builds, dist/, the browser
//! suites two at a time: Chromium's on WebGPU and WebGL2, then Firefox's and
//! WebKit's on WebGL2 under Xvfb; the budgets), the native one (clippy on the Rust
//! test build, the Python package's wheel, the Rust tests, clippy for
//! wasm32), the fuzz smoke and the Python package's (its environments,
//! pytest once the native lane has built the wheel, then the notebook
//! widget's once the browser lane has written dist/); the browsers run
//! unable to raise their priority above the other lanes'; then the
//! first frame alone; a table of every stage's time at the end.
//!
//! `cargo xtask test --suite NAME --backend webgpu|webgl2` is the quick
//! loop: the modules into www/pkg and that browser suite only (NAME
//! `firefox`, `webkit` or `engines` for the other engines);
//! `cargo xtask test --python` the Python package's lane alone.

use crate::stages::Stages;
use crate::{fuzz, lint, python, tools, wasm};
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

/// The priority of the lanes nothing waits for (the fuzz build, the Python
/// lane's pip and pytest): a little below the browser's lane. Only a
/// little: on a machine busy with other work, a lane at nice 10 waits for
/// every other build there (seen: clippy on the crate was not done after 30 minutes).
/// The native lane runs at the browser lane's priority: the Python lane
/// waits for its wheel, and niced it got the cores only when the browser
/// suites left them, so in a fresh clone its test build ended at minute 20
/// of 26 and the wheel, the Rust tests and the Python tests ran after every
/// browser suite, one after another.
const BACKGROUND_NICE: u8 = 3;

/// Browser suites run at the same time (each has its own server and Chromium).
pub const SUITES_AT_ONCE: usize = 2;

/// The browser's backends, as `--backend` and the harness
/// (PLATE_SCULPT_BACKEND) name them.
#[derive(Clone, Copy, Debug, PartialEq, clap::ValueEnum)]
pub enum Backend {
    /// WebGPU (on SwiftShader), the WebGPU-only module.
    Webgpu,
    /// Without WebGPU: the WebGL2 module.
    Webgl2,
}

impl Backend {
    fn name(self) -> &'static str {
        match self {
            Backend::Webgpu => "webgpu",
            Backend::Webgl2 => "webgl2",
        }
    }
}

/// What `cargo xtask test` is asked for.
pub struct Options {
    /// One browser suite (its file's name without `.test.mjs`): the quick loop.
    pub suite: Option<String>,
    /// One backend for the browser suites: the quick loop.
    pub backend: Option<Backend>,
    /// Browser suites at the same time.
    pub at_once: usize,
    /// Only the Python package's lane.
    pub python: bool,
}

/// Runs the whole test, or the quick loop when a suite or a backend is
/// named; prints the table of stages at the end either way.
pub fn run(options: &Options) -> Result<(), String> {
    let root = crate::root();
    let stages = Stages::new(root.join("target/xtask/logs"));
    let result = if options.python {
        python_lane(&root, &stages, || built_for_python(&root, &stages)).and_then(|widget| {
            // The widget needs dist/'s modules: written here (the wasm
            // builds are cargo's, so cheap once built), in `full` by the
            // browser lane.
            let dist = wasm::dist(&stages)?;
            widget_lane(&root, &stages, &widget, &dist)
        })
    } else if options.suite.is_some() || options.backend.is_some() {
        quick(&root, &stages, options)
    } else {
        full(&root, &stages, options)
    };
    eprintln!("\n{}", stages.table());
    match result {
        Ok(()) => {
            eprintln!("All tests passed");
            Ok(())
        }
        Err(e) => Err(e),
    }
}

fn full(root: &Path, stages: &Stages, options: &Options) -> Result<(), String> {
    stages.run("lint: cargo fmt --check", || lint::fmt(root))?;
    // Once, before the lanes: two rustups adding it at once would collide.
    tools::ensure_wasm_target()?;
    let results = std::thread::scope(|scope| {
        // The Rust tests read the bunny the browser tests' npm packages
        // hold, and the glTF files their tools make of it; only the tests
        // themselves, not their build, so the native lane waits for them
        // just before running them (in a fresh clone, 50 s at the start
        // that nothing else did).
        let test_data = scope.spawn(|| {
            stages.run(
                "npm packages (browser tests), the bunny as OBJ and glTF",
                || {
                    tools::bunny_obj(root)?;
                    tools::gltf_fixtures(root).map(|_| ())
                },
            )
        });
        // The Python lane's wheel is built by the native lane, right after
        // the test build: both hold the target folder's lock while they
        // compile, and `cargo test` holds it while the tests run too, so a
        // wheel built in its own lane waited for the whole native lane.
        let (built, wheel_wait) = std::sync::mpsc::channel::<ForPython>();
        let native = scope.spawn(|| native(root, test_data, stages, built));
        let fuzz = scope.spawn(|| fuzz_smoke(root, stages));
        // The widget ships the dist/ the browser lane writes, and its wheel
        // is packed from python/plate_sculpt/, which the Python lane's own
        // wheel clears: it runs in that lane, after it, once dist/ is
        // written (beside the browser suites, not after them).
        let (dist_written, dist_wait) = std::sync::mpsc::channel::<bool>();
        let python = scope.spawn(move || {
            tools::niced(BACKGROUND_NICE, || {
                let widget = python_lane(root, stages, || {
                    // The native lane failed before the wheel: its error is the run's.
                    wheel_wait
                        .recv()
                        .map_err(|_| "no wheel: the native lane failed".to_string())
                })?;
                match dist_wait.recv() {
                    Ok(true) => widget_lane(root, stages, &widget, &root.join("dist")),
                    // The browser lane failed: its error is the run's.
                    _ => Ok(()),
                }
            })
        });
        // The send fails only when the Python lane has already ended in an
        // error: then nothing waits for it.
        let browser = browser(root, stages, options, |written| {
            let _ = dist_written.send(written);
        });
        vec![
            browser,
            native.join().expect("the native lane does not panic"),
            fuzz.join().expect("the fuzz lane does not panic"),
            python.join().expect("the Python lane does not panic"),
        ]
    });
    wasm::first_error(results)?;
    let dist = root.join("dist");
    // Alone, as it measures how soon the page draws.
    let chromium = tools::ensure_chromium()?;
    stages.run("first frame (dist/; printed, not asserted)", || {
        tools::step("First frame (dist/; printed, not asserted)");
        tools::run(node(root, &chromium, Some(&dist), None).arg("first-frame.mjs"))
    })?;
    Ok(())
}

/// The step that writes the bunny and its glTF files, running.
type TestData<'scope> = std::thread::ScopedJoinHandle<'scope, Result<(), String>>;

/// Clippy natively on the Rust test build, the Python lane's wheel and
/// command line (sent on `built`), the Rust tests (unit,
/// integration, CLI, benchmarks once, the bunny and the tools' glTF files,
/// the doc tests), then
/// clippy for wasm32 (after the native builds: it shares their folder for
/// the build scripts and macros).
fn native(
    root: &Path,
    test_data: TestData<'_>,
    stages: &Stages,
    built: std::sync::mpsc::Sender<ForPython>,
) -> Result<(), String> {
    // The paths the step will write, known before it has: the test build
    // and the tests get the same environment (a changed one would rebuild).
    let (bunny, gltf) = (tools::bunny_path(root), tools::gltf_fixtures_path(root));
    let cargo = |args: &[&str]| -> Result<Command, String> {
        let mut command = workspace_cargo(root)?;
        command
            .args(args)
            .env("PLATE_SCULPT_BUNNY", &bunny)
            .env("PLATE_SCULPT_GLTF", &gltf);
        Ok(command)
    };
    stages.logged(
        "lint + build: clippy native (all targets) on the Rust test build",
        || {
            tools::step(
                "Lint: clippy (native, all targets, warnings are errors), building the tests",
            );
            tools::run(&mut cargo(&[
                "test",
                "--workspace",
                "--all-targets",
                "--no-run",
            ])?)
        },
    )?;
    // The Python lane waits for these; a send fails only when that lane has
    // already ended in an error.
    let _ = built.send(built_for_python(root, stages)?);
    test_data
        .join()
        .expect("the npm packages' step does not panic")?;
    stages.logged(
        "Rust tests (unit, integration, CLI, benchmarks once)",
        || {
            tools::step("Rust tests");
            tools::run(&mut cargo(&["test", "--workspace", "--all-targets"])?)
        },
    )?;
    // The bunny's tests are ignored in a plain `cargo test`, which has no
    // bunny (nor its glTF files). `--workspace` as above: without it the
    // features are unified over this package alone, which rebuilds the
    // library and the suite (a minute of CPU; two on a busy machine).
    stages.logged("Rust tests: the bunny, its glTF files", || {
        tools::run(&mut cargo(&[
            "test",
            "--workspace",
            "--test",
            "suite",
            "--",
            "bunny",
            "gltf_tools",
            "--include-ignored",
        ])?)
    })?;
    stages.logged("Rust doc tests", || {
        tools::run(&mut cargo(&["test", "--workspace", "--doc"])?)
    })?;
    for (name, features, targets) in lint::WASM {
        let what = targets.words();
        stages.logged(&format!("lint: clippy wasm32 {name} ({what})"), || {
            lint::wasm(root, name, features, targets)
        })?;
    }
    Ok(())
}

/// What the Python tests need built.
struct ForPython {
    /// The wheel in the test build's profile.
    wheel: PathBuf,
    /// The command line the package is compared with.
    cli: PathBuf,
}

/// Builds what the Python tests need: the wheel, and the command line (the
/// native lane's own first build, the same command, so the same features
/// and fingerprints: nothing to do once that lane has run it).
fn built_for_python(root: &Path, stages: &Stages) -> Result<ForPython, String> {
    let wheel = stages.logged("python: the wheel (maturin, dev profile; clippy)", || {
        python::wheel(
            root,
            &root.join("target/python/wheels"),
            python::Profile::Dev,
            None,
        )
    })?;
    let cli = stages.logged("python: the command line to compare with", || {
        tools::run(workspace_cargo(root)?.args([
            "test",
            "--workspace",
            "--all-targets",
            "--no-run",
        ]))?;
        Ok(root.join("target/debug/plate-sculpt"))
    })?;
    Ok(ForPython { wheel, cli })
}

/// cargo in `root` for the workspace's test build: linted as it compiles
/// (clippy's driver around rustc for the workspace's crates), with the
/// PyO3 settings maturin builds the wheel with, so that the two share
/// their compiled PyO3.
fn workspace_cargo(root: &Path) -> Result<Command, String> {
    let mut command = tools::cargo();
    command.current_dir(root).envs(python::pyo3_env(root)?);
    lint::with_clippy(&mut command)?;
    Ok(command)
}

/// The Python package: its environments (pip, while the other lanes
/// compile: the package's two and the widget's), what `built` gives (the
/// wheel and the command line; in a full run the native lane builds them),
/// then pytest on tests/python; returns the widget's environment.
fn python_lane(
    root: &Path,
    stages: &Stages,
    built: impl FnOnce() -> Result<ForPython, String>,
) -> Result<PathBuf, String> {
    let environment = stages.logged("python: environments (maturin; numpy, pytest)", || {
        python::build_environment(root)?;
        python::test_environment(root)
    })?;
    let widget = stages.logged(
        "widget: environment (jupyterlab, marimo, anywidget)",
        || python::widget_environment(root),
    )?;
    let ForPython { wheel, cli } = built()?;
    stages.logged("python: pytest tests/python", || {
        python::test(root, &environment, &wheel, &cli)
    })?;
    Ok(widget)
}

/// The notebook widget in `environment` (JupyterLab, anywidget): the
/// test build's wheel again with `dist`'s modules and scripts inside (the
/// compile is the Python lane's, so only the packing is new), pytest on
/// tests/widget, then the widget in JupyterLab and in marimo in Chromium
/// (tests/browser/jupyter.mjs, marimo.mjs).
fn widget_lane(
    root: &Path,
    stages: &Stages,
    environment: &Path,
    dist: &Path,
) -> Result<(), String> {
    let wheel = stages.logged("widget: the wheel with dist/'s modules", || {
        python::wheel(
            root,
            &root.join("target/python/widget-wheels"),
            python::Profile::Dev,
            Some(dist),
        )
    })?;
    stages.logged("widget: pytest tests/widget", || {
        python::install(environment, &wheel)?;
        tools::step("Widget: pytest tests/widget");
        tools::run(&mut python::pytest(environment, &root.join("tests/widget")))
    })?;
    stages.run("npm packages (browser tests)", || {
        tools::ensure_npm_packages(&root.join("tests/browser"))
    })?;
    let chromium = stages.run("Chromium (installed if missing)", tools::ensure_chromium)?;
    stages.run("widget: JupyterLab in Chromium", || {
        tools::step("Widget: JupyterLab in Chromium (tests/browser/jupyter.mjs)");
        tools::run(
            node(root, &chromium, Some(dist), None)
                .env("PLATE_SCULPT_JUPYTER", environment.join("bin/jupyter"))
                .arg("jupyter.mjs"),
        )
    })?;
    stages.run("widget: marimo in Chromium", || {
        tools::step("Widget: marimo in Chromium (tests/browser/marimo.mjs)");
        tools::run(
            node(root, &chromium, Some(dist), None)
                .env("PLATE_SCULPT_MARIMO", environment.join("bin/marimo"))
                .arg("marimo.mjs"),
        )
    })
}

/// A few seconds of every fuzz target: the seeds, the regressions and what
/// the fuzzer finds from them in that time (the campaign is
/// docs/hardening.md's). The install and the build take what the other
/// lanes leave; the fuzzing itself runs at full priority (its time is the
/// clock's).
fn fuzz_smoke(root: &Path, stages: &Stages) -> Result<(), String> {
    tools::niced(BACKGROUND_NICE, || {
        stages.logged(
            "fuzz: nightly, cargo-fuzz (installed if missing)",
            fuzz::install,
        )?;
        stages.logged("fuzz: build the targets", || fuzz::build(root))
    })?;
    let targets = fuzz::targets(root)?;
    let targets: Vec<&str> = targets.iter().map(String::as_str).collect();
    stages.logged(
        &format!(
            "fuzz smoke: {} targets, {} s each, 2 at a time",
            targets.len(),
            fuzz::SMOKE_SECONDS
        ),
        || {
            fuzz::fuzz(
                root,
                &targets,
                &fuzz::Options {
                    seconds: fuzz::SMOKE_SECONDS,
                    parallel: 2,
                    runs: None,
                    target: None,
                },
            )
        },
    )
}

/// The wasm modules, www/pkg and the TypeScript check, dist/ and its sizes,
/// then every browser suite on both backends from dist/ and the budgets;
/// `dist_written` hears whether dist/ was written as soon as it is known
/// (the widget's tests wait for it).
fn browser(
    root: &Path,
    stages: &Stages,
    options: &Options,
    dist_written: impl FnOnce(bool),
) -> Result<(), String> {
    let dist = compiled_into_dist(root, stages);
    dist_written(dist.is_ok());
    let (dist, chromium) = dist?;
    suites(
        root,
        stages,
        &chromium,
        Some(&dist),
        None,
        &[all_suites(root)?, ENGINES.map(String::from).into()].concat(),
        options.at_once,
    )?;
    // Bytes, not times: the other lanes may still run.
    stages.run("budgets (dist/, gzipped)", || {
        tools::step("Budgets: what the browser fetched per page load, gzipped (dist/)");
        tools::run(node(root, &chromium, Some(&dist), None).arg("budget.mjs"))
    })
}

/// The wasm modules, www/pkg and the TypeScript check, dist/ and its
/// sizes; dist/'s path and Chromium's.
fn compiled_into_dist(root: &Path, stages: &Stages) -> Result<(PathBuf, PathBuf), String> {
    let (modules, chromium) = std::thread::scope(|scope| {
        // One thread for both: two apt-gets at once would collide.
        let chromium = scope.spawn(|| {
            let chromium =
                stages.logged("Chromium (installed if missing)", tools::ensure_chromium)?;
            stages.logged(
                "Firefox, WebKit, Xvfb (installed if missing)",
                tools::ensure_engines,
            )?;
            Ok::<_, String>(chromium)
        });
        let npm = scope.spawn(|| {
            stages.logged("npm packages (build tools)", || {
                tools::ensure_npm_packages(&root.join("xtask"))
            })
        });
        let modules = wasm::compile_all(root, stages);
        let chromium = chromium.join().expect("the Chromium thread does not panic");
        let npm = npm.join().expect("the npm thread does not panic");
        let (modules, chromium) = (modules?, chromium?);
        npm.map(|()| (modules, chromium))
    })?;
    stages.logged("wasm-bindgen into www/pkg", || {
        for (build, module) in &modules {
            wasm::bindgen(root, module, &root.join("www/pkg"), *build, false)?;
        }
        Ok(())
    })?;
    stages.logged("lint: TypeScript check of www/", || lint::types(root))?;
    let dist = stages.logged("dist/: wasm-opt, terser, npm package", || {
        wasm::package(root, &modules)
    })?;
    stages.run("sizes of dist/'s files", || {
        tools::step("Sizes of dist/'s files");
        crate::size::report(&dist)
    })?;
    Ok((dist, chromium))
}

/// The quick loop: the modules into www/pkg (dist/ too for the package
/// suite) and the named suite, or every suite, on the named backend, or both.
fn quick(root: &Path, stages: &Stages, options: &Options) -> Result<(), String> {
    let all = all_suites(root)?;
    let engines: Vec<String> = ENGINES.map(String::from).into();
    let chosen = match &options.suite {
        Some(name) => {
            let name = name.trim_end_matches(".mjs").trim_end_matches(".test");
            if name == "engines" {
                engines
            } else if all.iter().chain(&engines).any(|s| s == name) {
                vec![name.to_string()]
            } else {
                return Err(format!(
                    "no browser suite {name}; choose one of {}, {} or engines (both)",
                    all.join(", "),
                    ENGINES.join(", ")
                ));
            }
        }
        None => [all, engines].concat(),
    };
    stages.run("npm packages (browser tests)", || {
        tools::ensure_npm_packages(&root.join("tests/browser"))
    })?;
    let chromium = stages.run("Chromium (installed if missing)", tools::ensure_chromium)?;
    if chosen.iter().any(|s| ENGINES.contains(&s.as_str())) {
        stages.run(
            "Firefox, WebKit, Xvfb (installed if missing)",
            tools::ensure_engines,
        )?;
    }
    // The package suite installs dist/package/; the others serve www/.
    let dist = if chosen.iter().any(|s| s == "package") {
        Some(wasm::dist(stages)?)
    } else {
        wasm::build(stages)?;
        None
    };
    suites(
        root,
        stages,
        &chromium,
        dist.as_deref(),
        options.backend,
        &chosen,
        options.at_once,
    )
}

/// The engines the engine suite (tests/browser/engines/engines.test.mjs)
/// runs in, each a suite of its own by that name: on the WebGL2 module in a
/// window under Xvfb (neither offers WebGPU here; Firefox offers WebGL2
/// only in a window).
pub const ENGINES: [&str; 2] = ["firefox", "webkit"];

/// The Chromium suites: every `tests/browser/NAME.test.mjs`, by NAME.
fn all_suites(root: &Path) -> Result<Vec<String>, String> {
    let dir = root.join("tests/browser");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("cannot list {}: {e}", dir.display()))?
        .filter_map(|entry| {
            let name = entry.ok()?.file_name().into_string().ok()?;
            name.strip_suffix(".test.mjs").map(String::from)
        })
        .collect();
    names.sort();
    Ok(names)
}

/// Where the last run's time of each suite is kept: the longest start first.
fn times_file(root: &Path) -> PathBuf {
    root.join("target/xtask/suite-seconds.txt")
}

/// Each suite's seconds (both backends) as measured on the 2-core machine
/// in a fresh clone's full run (3484129, two suites at a time), for a clone
/// that has no run of its own on record: there the longrun suite, started
/// last by name, ran alone for minutes at the end.
const MEASURED_SECONDS: [(&str, f64); 13] = [
    ("longrun", 256.0),
    ("page", 196.0),
    ("mesh", 111.0),
    ("embed", 111.0),
    ("exact", 100.0),
    ("webkit", 87.0),
    ("figures", 74.0),
    ("element", 69.0),
    ("firefox", 45.0),
    ("lazy", 43.0),
    ("regions", 32.0),
    ("package", 20.0),
    ("a11y", 10.0),
];

/// The suites in the order to start them: longest first by the last run's
/// times, else by [`MEASURED_SECONDS`] (suites in neither first, by name),
/// so that two at a time end together.
fn longest_first(root: &Path, suites: &[String]) -> Vec<String> {
    let mut known = read_times(root);
    for (name, seconds) in MEASURED_SECONDS {
        if !known.iter().any(|(n, _)| n == name) {
            known.push((name.to_string(), seconds));
        }
    }
    let mut ordered = suites.to_vec();
    ordered.sort_by(|a, b| {
        let time = |s: &String| known.iter().find(|(n, _)| n == s).map(|(_, t)| *t);
        match (time(a), time(b)) {
            (Some(x), Some(y)) => y.total_cmp(&x),
            (None, Some(_)) => std::cmp::Ordering::Less,
            (Some(_), None) => std::cmp::Ordering::Greater,
            (None, None) => a.cmp(b),
        }
    });
    ordered
}

fn read_times(root: &Path) -> Vec<(String, f64)> {
    std::fs::read_to_string(times_file(root))
        .unwrap_or_default()
        .lines()
        .filter_map(|line| {
            let (name, seconds) = line.split_once(' ')?;
            Some((name.to_string(), seconds.parse().ok()?))
        })
        .collect()
}

fn write_times(root: &Path, times: &[(String, f64)]) {
    let mut all = read_times(root);
    for (name, seconds) in times {
        all.retain(|(n, _)| n != name);
        all.push((name.clone(), *seconds));
    }
    let text: String = all.iter().map(|(n, s)| format!("{n} {s:.1}\n")).collect();
    // Only the order of the next run depends on it.
    let _ = std::fs::write(times_file(root), text);
}

/// Runs `suites`, `at_once` at a time, each a stage of its own; from
/// `dist` if given (else www/), on `backend` if given (else both).
fn suites(
    root: &Path,
    stages: &Stages,
    chromium: &Path,
    dist: Option<&Path>,
    backend: Option<Backend>,
    suites: &[String],
    at_once: usize,
) -> Result<(), String> {
    let queue = Mutex::new(VecDeque::from(longest_first(root, suites)));
    let times = Mutex::new(Vec::new());
    let on = backend.map_or("WebGPU and WebGL2", |b| b.name());
    let results = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..at_once.max(1))
            .map(|_| {
                scope.spawn(|| -> Result<(), String> {
                    loop {
                        let Some(suite) = queue.lock().expect("no worker panics").pop_front()
                        else {
                            return Ok(());
                        };
                        let started = std::time::Instant::now();
                        if ENGINES.contains(&suite.as_str()) {
                            if backend == Some(Backend::Webgpu) {
                                continue;
                            }
                            stages.logged(&format!("browser: {suite} (WebGL2, Xvfb)"), || {
                                tools::run(&mut engine(root, chromium, dist, &suite))
                            })?;
                        } else {
                            stages.logged(&format!("browser: {suite} ({on})"), || {
                                tools::run(
                                    node(root, chromium, dist, backend)
                                        .args(["--test", "--test-reporter=spec"])
                                        .arg(format!("{suite}.test.mjs")),
                                )
                            })?;
                        }
                        times
                            .lock()
                            .expect("no worker panics")
                            .push((suite, started.elapsed().as_secs_f64()));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .map(|w| w.join().expect("a suite worker does not panic"))
            .collect::<Vec<_>>()
    });
    if backend.is_none() {
        write_times(root, &times.into_inner().expect("no worker panics"));
    }
    wasm::first_error(results).map(|_| ())
}

/// The engine suite in `engine` (one of [`ENGINES`]): `node --test` under
/// `xvfb-run` (a server of its own, a screen large enough for the windows),
/// with the harness's settings and a timeout per test.
fn engine(root: &Path, chromium: &Path, dist: Option<&Path>, engine: &str) -> Command {
    let node = node(root, chromium, dist, Some(Backend::Webgl2));
    let mut command = tools::at_most_normal_priority("xvfb-run");
    command
        .args(["-a", "-s", "-screen 0 1280x1024x24", "node"])
        // A test's try gets 60 s and one more try after a hang
        // (engines.test.mjs: WebKit's WebDriver has left a call unanswered
        // under load, and once the suite waited 20 minutes); the whole file
        // 15 minutes (node's --test-timeout is also the file's).
        .args(["--test", "--test-reporter=spec", "--test-timeout=900000"])
        .arg("engines/engines.test.mjs")
        .env("PLATE_SCULPT_ENGINE", engine)
        .current_dir(root.join("tests/browser"));
    for (key, value) in node.get_envs() {
        if let Some(value) = value {
            command.env(key, value);
        }
    }
    command
}

/// `node` in tests/browser with the harness's settings: Chromium, www/,
/// dist/ if given, the one backend if given.
fn node(root: &Path, chromium: &Path, dist: Option<&Path>, backend: Option<Backend>) -> Command {
    let mut command = tools::at_most_normal_priority("node");
    command
        .env("CHROMIUM", chromium)
        .env("PLATE_SCULPT_WWW", root.join("www"))
        .current_dir(root.join("tests/browser"));
    if let Some(dist) = dist {
        command.env("PLATE_SCULPT_DIST", dist);
    }
    if let Some(backend) = backend {
        command.env("PLATE_SCULPT_BACKEND", backend.name());
    }
    command
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_browser_suite_is_found_by_name() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let suites = all_suites(root).unwrap();
        assert!(suites.contains(&"page".to_string()), "{suites:?}");
        assert!(suites.contains(&"longrun".to_string()), "{suites:?}");
        assert!(suites.iter().all(|s| !s.ends_with(".mjs")), "{suites:?}");
    }

    #[test]
    fn a_clone_with_no_times_starts_the_longest_suite_first() {
        let empty = std::env::temp_dir().join(format!("xtask-no-times-{}", std::process::id()));
        let suites: Vec<String> = ["element", "longrun", "package", "zzz-new"]
            .map(String::from)
            .into();
        let ordered = longest_first(&empty, &suites);
        assert_eq!(ordered, ["zzz-new", "longrun", "element", "package"]);
    }
}
