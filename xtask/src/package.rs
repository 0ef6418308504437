//! dist/package/: the npm package for documentation authors — the element
//! and view modules (minified, from dist/), both wasm builds and their glue,
//! the stylesheet, the TypeScript declarations, a README, and a
//! package.json whose version is the crate's.

use std::path::Path;

/// What the package holds, as paths in dist/ (and in the package); the
/// Python widget ships the same files but the declarations
/// ([`crate::python`]).
pub const FILES: [&str; 24] = [
    "plate-sculpt.js",
    "element.js",
    "fetch-mesh.js",
    "meshopt.js",
    "meshopt-decoder.js",
    "draco.js",
    "draco-decoder.js",
    "draco-decoder.wasm",
    "controls.generated.js",
    "view.js",
    "loader.js",
    "gestures.js",
    "format.js",
    "solver.js",
    "solver-worker.js",
    "plate-sculpt.css",
    "plate-sculpt.d.ts",
    "pkg/plate_sculpt.js",
    "pkg/plate_sculpt_bg.wasm",
    "pkg/plate_sculpt.d.ts",
    "pkg/plate_sculpt_webgl2.js",
    "pkg/plate_sculpt_webgl2_bg.wasm",
    "pkg/plate_sculpt_solver.js",
    "pkg/plate_sculpt_solver_bg.wasm",
];

/// Writes `dist/package/` from the files already in `dist`.
pub fn write(root: &Path, dist: &Path) -> Result<(), String> {
    let out = dist.join("package");
    std::fs::create_dir_all(out.join("pkg"))
        .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    for file in FILES {
        std::fs::copy(dist.join(file), out.join(file))
            .map_err(|e| format!("cannot copy {file} into the package: {e}"))?;
    }
    let readme = root.join("docs/package-readme.md");
    std::fs::copy(&readme, out.join("README.md"))
        .map_err(|e| format!("cannot copy {}: {e}", readme.display()))?;
    let manifest = std::fs::read_to_string(root.join("Cargo.toml"))
        .map_err(|e| format!("cannot read Cargo.toml: {e}"))?;
    let field = |name: &str| {
        package_field(&manifest, name).ok_or(format!("Cargo.toml's [package] has no {name}"))
    };
    // In this order: tools read package.json top to bottom, and in `exports`
    // the first condition that matches wins (`types` must come first).
    let text = |value: &str| serde_json::Value::from(value).to_string();
    let entries = [
        ("name", text("plate-sculpt")),
        ("version", text(&field("version")?)),
        ("description", text(&field("description")?)),
        ("license", text(&field("license")?)),
        ("type", text("module")),
        ("main", text("./plate-sculpt.js")),
        ("types", text("./plate-sculpt.d.ts")),
        (
            "exports",
            r#"{
    ".": { "types": "./plate-sculpt.d.ts", "default": "./plate-sculpt.js" },
    "./plate-sculpt.css": "./plate-sculpt.css",
    "./package.json": "./package.json"
  }"#
            .to_string(),
        ),
        ("files", serde_json::Value::from(FILES.to_vec()).to_string()),
        // Importing the package defines <plate-sculpt>: bundlers must keep it.
        (
            "sideEffects",
            serde_json::Value::from(vec!["./plate-sculpt.js"]).to_string(),
        ),
        (
            "keywords",
            serde_json::Value::from(vec![
                "webgpu",
                "webgl2",
                "wasm",
                "web-component",
                "thin-plate",
            ])
            .to_string(),
        ),
    ];
    let body: Vec<String> = entries
        .iter()
        .map(|(key, value)| format!("  {}: {value}", text(key)))
        .collect();
    std::fs::write(
        out.join("package.json"),
        format!("{{\n{}\n}}\n", body.join(",\n")),
    )
    .map_err(|e| format!("cannot write package.json: {e}"))?;
    crate::tools::say(&format!("wrote {} (npm pack it there)", out.display()));
    Ok(())
}

/// A string field of Cargo.toml's `[package]` table (`name = "value"`).
fn package_field(manifest: &str, name: &str) -> Option<String> {
    let mut in_package = false;
    for line in manifest.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_package = line == "[package]";
        } else if in_package
            && let Some((key, value)) = line.split_once('=')
            && key.trim() == name
        {
            return Some(value.trim().trim_matches('"').to_string());
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::FILES;
    use super::package_field;
    use crate::wasm::SHIPPED;

    #[test]
    fn reads_fields_of_the_package_table_only() {
        let manifest = "[workspace]\nversion = \"9\"\n[package]\nname = \"a\"\nversion = \"1.2.3\"\n[dependencies]\nversion = \"0\"\n";
        assert_eq!(package_field(manifest, "version").as_deref(), Some("1.2.3"));
        assert_eq!(package_field(manifest, "name").as_deref(), Some("a"));
        assert_eq!(package_field(manifest, "license"), None);
    }

    /// The relative ES module imports of a script: `from './x.js'`.
    fn imports(script: &str) -> Vec<String> {
        script
            .split("from './")
            .skip(1)
            .filter_map(|rest| rest.split_once('\'').map(|(name, _)| name.to_string()))
            .collect()
    }

    /// A script the package or dist/ holds imports only what they hold too
    /// (a module left out loads in www/ and fails in dist/).
    #[test]
    fn every_shipped_script_has_what_it_imports() {
        let www = crate::root().join("www");
        for (list, files) in [("dist/", &SHIPPED[..]), ("the npm package", &FILES[..])] {
            for file in files
                .iter()
                .filter(|f| f.ends_with(".js") && !f.starts_with("pkg/"))
            {
                let script = std::fs::read_to_string(www.join(file)).unwrap();
                for imported in imports(&script) {
                    if imported.starts_with("pkg/") {
                        continue;
                    }
                    assert!(
                        files.contains(&imported.as_str()),
                        "{file} imports ./{imported}, which {list} does not hold"
                    );
                }
            }
        }
    }
}
