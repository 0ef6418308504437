//! The stages of a run: each one timed and printed as it ends, and at the
//! end (after a failure too) a table of them all with the total, so that
//! where the time goes is in every run's output.
//!
//! Stages may run side by side (threads); those write their commands'
//! output to a log of their own (`target/xtask/logs/STAGE.log`), print a
//! summary when they end and the end of their log when they fail.

use crate::tools;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How a stage ended.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Outcome {
    /// It passed.
    Passed,
    /// It failed (and stopped the others).
    Failed,
    /// Stopped because another stage failed.
    Stopped,
}

/// One stage's record: when it started (since the run began) and how long it took.
#[derive(Clone, Debug)]
pub struct Record {
    /// What the table calls it.
    pub name: String,
    /// Since the run began.
    pub start: Duration,
    /// How long it ran.
    pub took: Duration,
    /// How it ended.
    pub outcome: Outcome,
}

/// The stages of one run.
pub struct Stages {
    started: Instant,
    records: Mutex<Vec<Record>>,
    logs: PathBuf,
}

/// Lines of a side-by-side stage's log worth printing when it passes: the
/// test counts (Rust's and node's) and the fuzz targets' figures.
fn summary_line(line: &str) -> bool {
    let line = line.trim_start();
    line.starts_with("test result:")
        || line.starts_with("ℹ tests")
        || line.starts_with("ℹ pass")
        || line.starts_with("ℹ fail")
        || line.starts_with("ℹ skipped")
        || line.starts_with("wrote ")
        || line.contains(" executions (")
        // pytest's last line: "18 passed in 35.10s".
        || line.contains(" passed in ")
}

/// The lines of a log printed when its stage fails.
const FAILURE_TAIL: usize = 120;

impl Stages {
    /// A run starting now; side-by-side stages log under `logs`.
    pub fn new(logs: PathBuf) -> Self {
        Stages {
            started: Instant::now(),
            records: Mutex::new(Vec::new()),
            logs,
        }
    }

    /// Runs a stage whose commands print to the terminal as they go.
    pub fn run<T>(
        &self,
        name: &str,
        work: impl FnOnce() -> Result<T, String>,
    ) -> Result<T, String> {
        if tools::stopping() {
            return Err(tools::STOPPED.into());
        }
        let start = self.started.elapsed();
        let result = work();
        self.finish(name, start, &result);
        result
    }

    /// Runs a stage beside others: its commands write to its own log, and
    /// the terminal gets one line when it starts and its summary when it
    /// ends (the end of its log if it fails).
    pub fn logged<T>(
        &self,
        name: &str,
        work: impl FnOnce() -> Result<T, String>,
    ) -> Result<T, String> {
        if tools::stopping() {
            return Err(tools::STOPPED.into());
        }
        std::fs::create_dir_all(&self.logs)
            .map_err(|e| format!("cannot create {}: {e}", self.logs.display()))?;
        let path = self.logs.join(format!("{}.log", slug(name)));
        let log = std::fs::File::create(&path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let start = self.started.elapsed();
        eprintln!("--> {name} (log: {})", path.display());
        let result = tools::logged_to(log, work);
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        match &result {
            Ok(_) => {
                let summary: Vec<&str> = text.lines().filter(|l| summary_line(l)).collect();
                if !summary.is_empty() {
                    eprintln!("    {name}: {}", summary.join("\n    "));
                }
            }
            Err(e) if e == tools::STOPPED => {}
            Err(_) => {
                let lines: Vec<&str> = text.lines().collect();
                let tail = &lines[lines.len().saturating_sub(FAILURE_TAIL)..];
                eprintln!(
                    "\n==> {name} failed; the end of its log ({}):\n{}",
                    path.display(),
                    tail.join("\n")
                );
            }
        }
        self.finish(name, start, &result);
        result
    }

    fn finish<T>(&self, name: &str, start: Duration, result: &Result<T, String>) {
        let took = self.started.elapsed() - start;
        let outcome = match result {
            Ok(_) => Outcome::Passed,
            Err(e) if e == tools::STOPPED => Outcome::Stopped,
            Err(_) => Outcome::Failed,
        };
        if outcome == Outcome::Failed {
            tools::stop_all();
        }
        let said = match outcome {
            Outcome::Passed => "done",
            Outcome::Failed => "FAILED",
            Outcome::Stopped => "stopped",
        };
        eprintln!("<-- {name}: {said} in {}", clock(took));
        self.records
            .lock()
            .expect("no stage panics while holding the records")
            .push(Record {
                name: name.to_string(),
                start,
                took,
                outcome,
            });
    }

    /// Every stage so far, in the order they started.
    pub fn records(&self) -> Vec<Record> {
        let mut records = self
            .records
            .lock()
            .expect("no stage panics while holding the records")
            .clone();
        records.sort_by_key(|r| r.start);
        records
    }

    /// The table of the stages so far and the time since the run began.
    pub fn table(&self) -> String {
        table(&self.records(), self.started.elapsed())
    }
}

/// The table: one line per stage (its start, its length, how it ended), then the total.
pub fn table(records: &[Record], total: Duration) -> String {
    let mut out = String::from(
        "==> Stages (minutes:seconds from the start; stages that ran side by side overlap)\n",
    );
    out.push_str(&format!(
        "{:>7} {:>7}  {:<7}  stage\n",
        "start", "took", "result"
    ));
    for r in records {
        let result = match r.outcome {
            Outcome::Passed => "ok",
            Outcome::Failed => "FAILED",
            Outcome::Stopped => "stopped",
        };
        out.push_str(&format!(
            "{:>7} {:>7}  {:<7}  {}\n",
            clock(r.start),
            clock(r.took),
            result,
            r.name
        ));
    }
    out.push_str(&format!(
        "{:>7} {:>7}  {:<7}  total\n",
        "",
        clock(total),
        ""
    ));
    out
}

/// m:ss.s
pub fn clock(d: Duration) -> String {
    let tenths = (d.as_secs_f64() * 10.0).round() as u64;
    format!("{}:{:02}.{}", tenths / 600, tenths / 10 % 60, tenths % 10)
}

/// A file name for a stage: its letters and digits, dashes between words.
fn slug(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
    }
    out.trim_end_matches('-').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_reads_minutes_seconds_and_tenths() {
        assert_eq!(clock(Duration::from_millis(0)), "0:00.0");
        assert_eq!(clock(Duration::from_millis(61_240)), "1:01.2");
        assert_eq!(clock(Duration::from_millis(1_079_960)), "18:00.0");
    }

    #[test]
    fn the_table_lists_stages_in_order_and_the_total() {
        let record = |name: &str, start, took, outcome| Record {
            name: name.into(),
            start: Duration::from_secs(start),
            took: Duration::from_secs(took),
            outcome,
        };
        let text = table(
            &[
                record("lint", 0, 12, Outcome::Passed),
                record("Rust tests", 12, 95, Outcome::Failed),
                record("fuzz smoke", 20, 30, Outcome::Stopped),
            ],
            Duration::from_secs(107),
        );
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 6, "{text}");
        assert_eq!(lines[2], " 0:00.0  0:12.0  ok       lint");
        assert_eq!(lines[3], " 0:12.0  1:35.0  FAILED   Rust tests");
        assert_eq!(lines[4], " 0:20.0  0:30.0  stopped  fuzz smoke");
        assert_eq!(lines[5], "         1:47.0           total");
    }

    #[test]
    fn slugs_are_file_names() {
        assert_eq!(
            slug("Lint: clippy (wasm32, webgl)"),
            "lint-clippy-wasm32-webgl"
        );
        assert_eq!(slug("browser: page.test.mjs"), "browser-page-test-mjs");
    }

    #[test]
    fn summaries_keep_counts_only() {
        assert!(summary_line(
            "test result: ok. 12 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out"
        ));
        assert!(summary_line("ℹ pass 24"));
        assert!(summary_line("18 passed in 35.10s"));
        assert!(!summary_line("   Compiling naga v27.0.0"));
        assert!(!summary_line("test closes_the_ring ... ok"));
    }
}
