//! How fast the readers and the link parser are on a fuzz campaign's
//! corpora, for docs/hardening.md: every input of `target/fuzz/corpus/TARGET`
//! (or of the folder in `PLATE_SCULPT_FUZZ_CORPUS`), turned into a file as
//! the byte-level target turns it (`tests/fuzz/src/oracle.rs`). For each
//! target, `corpus/TARGET` reads the whole corpus (its throughput is the
//! mean speed); `slowest/TARGET` reads the input that took longest in a
//! first pass (each input's best of three), and `slowest-per-mib/TARGET`
//! the one that took the most time per MiB there, inputs under 1 KiB
//! counted as 1 KiB (its throughput is the figure held against the limit
//! of 1 s per MiB). Targets without a corpus are skipped, so that
//! without a campaign this measures nothing:
//! `cargo xtask fuzz` first, then `cargo bench --bench corpora`.

#[path = "../tests/fuzz/src/oracle.rs"]
#[allow(dead_code)]
mod oracle;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The targets that take bytes: every file of `tests/fuzz/fuzz_targets/`
/// but the scene target (which takes edits).
fn byte_targets() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/fuzz_targets");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let path = e.unwrap().path();
            let stem = path.file_stem()?.to_str()?.to_string();
            (path.extension()? == "rs" && stem != "scene").then_some(stem)
        })
        .collect();
    names.sort();
    names
}

fn corpus_root() -> PathBuf {
    std::env::var_os("PLATE_SCULPT_FUZZ_CORPUS").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz/corpus"),
        PathBuf::from,
    )
}

/// Reads one input as `target` does: a file import, or a link.
fn read(target: &str, data: &[u8]) {
    match oracle::file(target, data) {
        Some((file, name)) => {
            let _ = black_box(plate_sculpt::io::import(&file, name));
        }
        None => {
            let _ = black_box(plate_sculpt::scene::SceneSpec::from_link(
                &String::from_utf8_lossy(data),
            ));
        }
    }
}

/// The size an input counts as per MiB: at least 1 KiB.
fn counted(data: &[u8]) -> u64 {
    data.len().max(1024) as u64
}

fn corpora(c: &mut Criterion) {
    let root = corpus_root();
    for target in &byte_targets() {
        let Ok(entries) = std::fs::read_dir(root.join(target)) else {
            continue;
        };
        let inputs: Vec<Vec<u8>> = entries
            .map(|e| std::fs::read(e.unwrap().path()).unwrap())
            .collect();
        if inputs.is_empty() {
            continue;
        }
        let mut group = c.benchmark_group("corpus");
        group.sample_size(10);
        group.throughput(Throughput::Bytes(
            inputs.iter().map(|d| d.len() as u64).sum(),
        ));
        group.bench_function(target.as_str(), |b| {
            b.iter(|| {
                for data in &inputs {
                    read(target, data);
                }
            })
        });
        group.finish();
        // A first pass finds the inputs to measure; criterion measures them.
        let best_of_three = |data: &[u8]| {
            (0..3)
                .map(|_| {
                    let start = Instant::now();
                    read(target, data);
                    start.elapsed().as_secs_f64()
                })
                .fold(f64::INFINITY, f64::min)
        };
        let times: Vec<f64> = inputs.iter().map(|data| best_of_three(data)).collect();
        let worst = |key: &dyn Fn(usize) -> f64| {
            (0..inputs.len())
                .max_by(|&a, &b| key(a).total_cmp(&key(b)))
                .unwrap()
        };
        let slowest = &inputs[worst(&|i| times[i])];
        let per_mib = &inputs[worst(&|i| times[i] / counted(&inputs[i]) as f64)];
        let mut group = c.benchmark_group("slowest");
        group.throughput(Throughput::Bytes(slowest.len() as u64));
        group.bench_function(target.as_str(), |b| b.iter(|| read(target, slowest)));
        group.finish();
        let mut group = c.benchmark_group("slowest-per-mib");
        group.throughput(Throughput::Bytes(counted(per_mib)));
        group.bench_function(target.as_str(), |b| b.iter(|| read(target, per_mib)));
        group.finish();
        println!(
            "{target}: {} inputs, {} bytes; the slowest has {} bytes, the slowest per MiB {}",
            inputs.len(),
            inputs.iter().map(Vec::len).sum::<usize>(),
            slowest.len(),
            per_mib.len()
        );
    }
}

criterion_group!(benches, corpora);
criterion_main!(benches);
