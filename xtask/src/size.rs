//! The sizes of dist/'s files, raw and gzipped.

use std::io::Write;
use std::path::Path;

/// Prints each file's size and gzipped size. The budgets are measured
/// from what the browser fetches (tests/browser/budget.mjs), not from here.
pub fn report(dir: &Path) -> Result<(), String> {
    let mut files = Vec::new();
    collect(dir, dir, &mut files)?;
    files.sort();
    println!("{:<40} {:>10} {:>10}", "file", "bytes", "gzipped");
    for relative in &files {
        let bytes = std::fs::read(dir.join(relative))
            .map_err(|e| format!("cannot read {relative}: {e}"))?;
        let gzipped = gzip_size(&bytes)?;
        println!("{relative:<40} {:>10} {:>10}", bytes.len(), gzipped);
    }
    Ok(())
}

fn collect(root: &Path, dir: &Path, out: &mut Vec<String>) -> Result<(), String> {
    for entry in
        std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?
    {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.is_dir() {
            collect(root, &path, out)?;
        } else if let Ok(relative) = path.strip_prefix(root) {
            out.push(relative.to_string_lossy().into_owned());
        }
    }
    Ok(())
}

/// The size gzip -9 would produce, from the system's gzip (no dependency
/// for one number).
fn gzip_size(bytes: &[u8]) -> Result<u64, String> {
    let mut child = std::process::Command::new("gzip")
        .args(["-9", "-c"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run gzip: {e}"))?;
    let mut stdin = child.stdin.take().ok_or("gzip has no stdin")?;
    let input = bytes.to_vec();
    let writer = std::thread::spawn(move || stdin.write_all(&input));
    let output = child.wait_with_output().map_err(|e| e.to_string())?;
    writer
        .join()
        .map_err(|_| "writing to gzip failed")?
        .map_err(|e| e.to_string())?;
    Ok(output.stdout.len() as u64)
}
