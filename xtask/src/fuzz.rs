//! `cargo xtask fuzz [--seconds N] [--parallel J] [TARGET]`: the libFuzzer
//! targets of `tests/fuzz` (cargo-fuzz, on the nightly toolchain, both
//! installed when missing), built once without a sanitizer and each run for
//! N seconds, J at a time; `cargo xtask test` runs every one for a few
//! seconds. The fuzz crate is its own workspace, so the project's own
//! builds never see it.
//!
//! Each target's corpus grows in `target/fuzz/corpus/TARGET` on top of the
//! committed seeds (`tests/fuzz/seeds/TARGET`) and the inputs that once
//! failed (`tests/fuzz/regressions/TARGET`), which only are read. An input
//! that fails is written to `target/fuzz/artifacts/TARGET/` and the run
//! stops with its path; the whole log is in `target/fuzz/logs/TARGET.log`.

use crate::tools;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// Every target, by name, in the order they run: one per file of
/// `tests/fuzz/fuzz_targets/` (the files `cargo fuzz` builds), so that a new
/// target is one file and its `[[bin]]` entry.
pub fn targets(root: &Path) -> Result<Vec<String>, String> {
    let dir = root.join("tests/fuzz/fuzz_targets");
    let entries =
        std::fs::read_dir(&dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    let mut names = Vec::new();
    for entry in entries {
        let path = entry
            .map_err(|e| format!("cannot list {}: {e}", dir.display()))?
            .path();
        if let (Some("rs"), Some(stem)) = (
            path.extension().and_then(|x| x.to_str()),
            path.file_stem().and_then(|s| s.to_str()),
        ) {
            names.push(stem.to_string());
        }
    }
    names.sort();
    Ok(names)
}

/// Seconds each target runs inside `cargo xtask test`.
pub const SMOKE_SECONDS: u64 = 4;

/// The cargo-fuzz release installed when it is missing.
const CARGO_FUZZ_VERSION: &str = "0.13";

/// What a run asks for.
pub struct Options {
    /// Seconds per target (0: every input of the corpora once).
    pub seconds: u64,
    /// Targets run at the same time.
    pub parallel: usize,
    /// Executions after which a target stops, if sooner than `seconds`.
    pub runs: Option<u64>,
    /// One target, or all.
    pub target: Option<String>,
}

/// The longest input each target is given, and the dictionary it uses.
fn settings(target: &str) -> (usize, Option<&'static str>) {
    match target {
        "obj" => (64 * 1024, Some("obj.dict")),
        "stl_ascii" | "stl_binary" => (64 * 1024, Some("stl.dict")),
        "ply_ascii" | "ply_binary_le" | "ply_binary_be" => (64 * 1024, Some("ply.dict")),
        "glb" | "gltf" => (64 * 1024, Some("glb.dict")),
        // Past the link's 16 384-character limit
        // (`plate_sculpt::scene::link::MAX_LENGTH`), to see it refused.
        "link" => (16_500, Some("link.dict")),
        _ => (16 * 1024, None),
    }
}

/// Installs what fuzzing needs, builds the targets once and runs them.
pub fn run(root: &Path, options: &Options) -> Result<(), String> {
    let all = targets(root)?;
    let targets: Vec<&str> = match &options.target {
        Some(t) => vec![
            all.iter()
                .map(String::as_str)
                .find(|x| x == t)
                .ok_or_else(|| format!("no fuzz target {t}; choose one of {}", all.join(", ")))?,
        ],
        None => all.iter().map(String::as_str).collect(),
    };
    let started = std::time::Instant::now();
    install()?;
    let installed = started.elapsed();
    build(root)?;
    let built = started.elapsed();
    let result = fuzz(root, &targets, options);
    tools::say(&format!(
        "fuzz: {:.0} s installing, {:.0} s building, {:.0} s fuzzing",
        installed.as_secs_f64(),
        (built - installed).as_secs_f64(),
        (started.elapsed() - built).as_secs_f64()
    ));
    result
}

/// The nightly toolchain and cargo-fuzz, each installed if missing.
pub fn install() -> Result<(), String> {
    ensure_nightly()?;
    ensure_cargo_fuzz()
}

/// Builds every target once (`cargo fuzz build`, no sanitizer).
pub fn build(root: &Path) -> Result<(), String> {
    tools::step("Fuzz targets: build (cargo fuzz, nightly, no sanitizer)");
    tools::run(&mut fuzz_command(root, "build"))
}

/// Runs the built `targets`, `options.parallel` at a time; fails with each
/// failing target's input and log.
pub fn fuzz(root: &Path, targets: &[&str], options: &Options) -> Result<(), String> {
    let fuzz = root.join("target/fuzz");
    for dir in ["corpus", "artifacts", "logs"] {
        std::fs::create_dir_all(fuzz.join(dir)).map_err(|e| format!("cannot create {dir}: {e}"))?;
    }
    tools::step(&format!(
        "Fuzz: {} target(s), {} s each, {} at a time",
        targets.len(),
        options.seconds,
        options.parallel.max(1)
    ));
    let mut failures = Vec::new();
    for batch in targets.chunks(options.parallel.max(1)) {
        let running: Vec<_> = batch
            .iter()
            .map(|&t| start(root, t, options).map(|child| (t, child)))
            .collect::<Result<_, _>>()?;
        for (target, (mut child, log_path)) in running {
            let status = child
                .wait()
                .map_err(|e| format!("fuzz target {target}: {e}"))?;
            let log = std::fs::read_to_string(&log_path).unwrap_or_default();
            tools::say(&format!("{target:>14}: {}", Summary::of(&log).line()));
            if !status.success() {
                failures.push(failure(target, &log, &log_path));
            }
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("\n"))
    }
}

/// `cargo +nightly fuzz SUBCOMMAND` with this project's fuzz dir, build
/// folder and build settings.
fn fuzz_command(root: &Path, subcommand: &str) -> Command {
    let mut command = Command::new("cargo");
    command
        // The stable cargo that runs xtask says so in these; the nightly
        // one must not inherit them.
        .env_remove("CARGO")
        .env_remove("RUSTUP_TOOLCHAIN")
        .env_remove("RUSTC")
        .args(["+nightly", "fuzz", subcommand, "--fuzz-dir", "tests/fuzz"])
        // No sanitizer: the crate has no unsafe code, and ASan would halve
        // the executions; memory is capped by the targets' own allocator.
        .args(["--sanitizer", "none"])
        .arg("--target-dir")
        .arg(root.join("target/fuzz/build"))
        .current_dir(root);
    command
}

/// Starts one target for `seconds`, its output going to its log.
fn start(
    root: &Path,
    target: &str,
    options: &Options,
) -> Result<(std::process::Child, PathBuf), String> {
    let fuzz = root.join("target/fuzz");
    let corpus = fuzz.join("corpus").join(target);
    let artifacts = fuzz.join("artifacts").join(target);
    for dir in [&corpus, &artifacts] {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let (max_len, dict) = settings(target);
    let mut command = fuzz_command(root, "run");
    command.arg(target).arg(&corpus);
    for read_only in ["seeds", "regressions"] {
        let dir = root.join("tests/fuzz").join(read_only).join(target);
        if dir.is_dir() {
            command.arg(dir);
        }
    }
    // 0 s: run every input of the corpora once, and no more.
    let length = match (options.seconds, options.runs) {
        (0, _) => "-runs=0".to_string(),
        (s, None) => format!("-max_total_time={s}"),
        (s, Some(runs)) => format!("-max_total_time={s} -runs={runs}"),
    };
    command
        .arg("--")
        .args(length.split(' ').map(String::from))
        .args([
            format!("-max_len={max_len}"),
            // Only a hang fails: a campaign runs at the lowest priority
            // beside other work, where a 50 ms input can wait seconds for
            // the CPU. The speed per MiB is measured on the corpora
            // afterwards (benches/corpora.rs); inputs over 1 s are
            // reported here as slow.
            "-timeout=10".to_string(),
            "-report_slow_units=1".to_string(),
            "-rss_limit_mb=2560".to_string(),
            "-print_final_stats=1".to_string(),
            format!("-artifact_prefix={}/", artifacts.display()),
        ]);
    if let Some(dict) = dict {
        command.arg(format!(
            "-dict={}",
            root.join("tests/fuzz/dicts").join(dict).display()
        ));
    }
    let log_path = fuzz.join("logs").join(format!("{target}.log"));
    let log = std::fs::File::create(&log_path).map_err(|e| format!("cannot write the log: {e}"))?;
    let child = command
        .stdout(Stdio::from(
            log.try_clone().map_err(|e| format!("log: {e}"))?,
        ))
        .stderr(Stdio::from(log))
        .spawn()
        .map_err(|e| format!("cannot start cargo fuzz: {e}"))?;
    Ok((child, log_path))
}

/// The figures of one run, read from libFuzzer's log.
#[derive(Debug, Default, PartialEq)]
pub struct Summary {
    /// Inputs run.
    pub executions: Option<u64>,
    /// Edges covered (cov) and features (ft), at the end.
    pub coverage: Option<(u64, u64)>,
    /// Inputs in the corpus at the end.
    pub corpus: Option<u64>,
    /// Executions per second.
    pub per_second: Option<u64>,
    /// Peak resident memory, MiB.
    pub peak_rss_mb: Option<u64>,
    /// Slowest input seen, seconds (only reported from 1 s on).
    pub slowest_s: Option<u64>,
}

impl Summary {
    /// Reads the last status line and the final statistics.
    pub fn of(log: &str) -> Self {
        let mut s = Summary::default();
        let number = |line: &str, key: &str| -> Option<u64> {
            let at = line.find(key)? + key.len();
            line[at..]
                .trim_start()
                .split(|c: char| !c.is_ascii_digit())
                .next()?
                .parse()
                .ok()
        };
        for line in log.lines() {
            if line.starts_with('#') && line.contains(" cov: ") {
                s.coverage = number(line, "cov:").zip(number(line, "ft:"));
                s.corpus = number(line, "corp:").or(s.corpus);
            }
            if let Some(v) = number(line, "stat::number_of_executed_units:") {
                s.executions = Some(v);
            }
            if let Some(v) = number(line, "stat::average_exec_per_sec:") {
                s.per_second = Some(v);
            }
            if let Some(v) = number(line, "stat::peak_rss_mb:") {
                s.peak_rss_mb = Some(v);
            }
            if let Some(v) = number(line, "Slowest unit:") {
                s.slowest_s = Some(s.slowest_s.map_or(v, |w| w.max(v)));
            }
        }
        s
    }

    /// One line for the terminal.
    pub fn line(&self) -> String {
        let or = |v: Option<u64>| v.map_or("?".to_string(), |v| v.to_string());
        let (cov, ft) = self.coverage.map_or(("?".into(), "?".into()), |(c, f)| {
            (c.to_string(), f.to_string())
        });
        format!(
            "{} executions ({}/s), cov {cov}, ft {ft}, corpus {}, peak RSS {} MiB, slowest input {}",
            or(self.executions),
            or(self.per_second),
            or(self.corpus),
            or(self.peak_rss_mb),
            self.slowest_s
                .map_or("under 1 s".to_string(), |s| format!("{s} s")),
        )
    }
}

/// What to say about a target that failed: the input, how to run it again.
fn failure(target: &str, log: &str, log_path: &Path) -> String {
    let artifact = log
        .lines()
        .find_map(|l| l.split("Test unit written to ").nth(1))
        .map(str::trim)
        .unwrap_or("(none written)");
    let tail: Vec<&str> = log.lines().rev().take(30).collect();
    let tail: Vec<&str> = tail.into_iter().rev().collect();
    format!(
        "fuzz target {target} failed on {artifact}\n{}\n(whole log: {}; run it again with \
         `cargo +nightly fuzz run --fuzz-dir tests/fuzz -s none {target} {artifact}`, and once \
         fixed, copy the input to tests/fuzz/regressions/{target}/)",
        tail.join("\n"),
        log_path.display()
    )
}

/// Installs the nightly toolchain with rustup unless it is there.
fn ensure_nightly() -> Result<(), String> {
    let installed = Command::new("rustup")
        .args(["toolchain", "list"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
        .unwrap_or_default();
    if installed.lines().any(|l| l.starts_with("nightly")) {
        return Ok(());
    }
    tools::step("Installing the nightly toolchain (rustup), which cargo fuzz needs");
    tools::run(Command::new("rustup").args([
        "toolchain",
        "install",
        "nightly",
        "--profile",
        "minimal",
    ]))
}

/// Installs cargo-fuzz with cargo unless `cargo fuzz` runs.
fn ensure_cargo_fuzz() -> Result<(), String> {
    let runs = Command::new("cargo")
        .args(["+nightly", "fuzz", "--version"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if runs {
        return Ok(());
    }
    tools::step(&format!(
        "Installing cargo-fuzz {CARGO_FUZZ_VERSION} (cargo install)"
    ));
    // Unoptimised: it only drives cargo (22 s to build on the 2-core
    // build machine against 37 s optimised).
    tools::run(tools::cargo().args([
        "install",
        "cargo-fuzz",
        "--debug",
        "--locked",
        "--version",
        &format!("^{CARGO_FUZZ_VERSION}"),
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_target_file_is_a_bin_of_the_fuzz_crate_and_no_other_is() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let names = targets(root).unwrap();
        assert!(
            names.contains(&"scene".to_string()) && names.len() >= 9,
            "{names:?}"
        );
        let manifest = std::fs::read_to_string(root.join("tests/fuzz/Cargo.toml")).unwrap();
        let mut bins: Vec<String> = manifest
            .split("[[bin]]")
            .skip(1)
            .map(|entry| {
                let name = entry
                    .lines()
                    .find_map(|l| l.trim().strip_prefix("name = "))
                    .unwrap();
                let path = entry
                    .lines()
                    .find_map(|l| l.trim().strip_prefix("path = "))
                    .unwrap();
                let name = name.trim_matches('"').to_string();
                assert_eq!(path.trim_matches('"'), format!("fuzz_targets/{name}.rs"));
                name
            })
            .collect();
        bins.sort();
        assert_eq!(bins, names);
    }

    #[test]
    fn reads_libfuzzers_figures() {
        let log = "INFO: Seed: 1\n#2\tINITED cov: 10 ft: 11 corp: 1/1b exec/s: 0 rss: 30Mb\n\
                   #4096\tpulse  cov: 812 ft: 2950 corp: 311/40Kb lim: 4096 exec/s: 2048 rss: 51Mb\n\
                   Slowest unit: 1 s:\n\
                   stat::number_of_executed_units: 123456\nstat::average_exec_per_sec:     4115\n\
                   stat::new_units_added:          17\nstat::peak_rss_mb:              74\n";
        let s = Summary::of(log);
        assert_eq!(
            s,
            Summary {
                executions: Some(123456),
                coverage: Some((812, 2950)),
                corpus: Some(311),
                per_second: Some(4115),
                peak_rss_mb: Some(74),
                slowest_s: Some(1),
            }
        );
        assert_eq!(
            s.line(),
            "123456 executions (4115/s), cov 812, ft 2950, corpus 311, peak RSS 74 MiB, slowest input 1 s"
        );
    }
}
