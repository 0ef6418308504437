//! A static file server for www/, enough for the demo: correct MIME types
//! (browsers refuse wasm streaming without application/wasm), no caching,
//! and nothing outside the folder.

use std::path::{Component, Path, PathBuf};

/// Serves `dir` on host:port until interrupted.
pub fn serve(dir: &Path, host: &str, port: u16) -> Result<(), String> {
    let server = tiny_http::Server::http((host, port))
        .map_err(|e| format!("cannot listen on {host}:{port}: {e}"))?;
    let shown = if host == "0.0.0.0" { "localhost" } else { host };
    println!(
        "Serving {} at http://{shown}:{port}/ (Ctrl+C to stop)",
        dir.display()
    );
    for request in server.incoming_requests() {
        let response = match resolve(dir, request.url()) {
            Some(path) => match std::fs::read(&path) {
                Ok(body) => tiny_http::Response::from_data(body)
                    .with_header(header("Content-Type", mime_type(&path)))
                    .with_header(header("Cache-Control", "no-store")),
                Err(_) => not_found(),
            },
            None => not_found(),
        };
        // A client that went away is not our problem.
        let _ = request.respond(response);
    }
    Ok(())
}

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes())
        .expect("static header names and values are valid")
}

fn not_found() -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    tiny_http::Response::from_string("not found").with_status_code(404)
}

/// The file a URL names inside `dir`, refusing anything that climbs out.
fn resolve(dir: &Path, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("/");
    let mut file = dir.to_path_buf();
    for component in Path::new(path.trim_start_matches('/')).components() {
        match component {
            Component::Normal(part) => file.push(part),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if file.is_dir() {
        file.push("index.html");
    }
    file.is_file().then_some(file)
}

fn mime_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("obj") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}
