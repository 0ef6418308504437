//! The files generated from the settings and readouts table
//! (`src/scene/controls.rs`): `www/controls.generated.js`, and the marked
//! sections of `www/plate-sculpt.d.ts`, `src/web/js.rs` (the `Readouts`
//! declaration), `docs/embedding.md` and `docs/cli.md`. Each test fails when
//! its file is stale; `PLATE_SCULPT_REGENERATE=1 cargo test --test suite generated`
//! writes them again.
#![cfg(not(target_arch = "wasm32"))]

use plate_sculpt::scene::controls::{Kind, READOUTS, SETTINGS, Setting};
use std::path::Path;

const REGENERATE: &str = "PLATE_SCULPT_REGENERATE=1 cargo test --test suite generated";

/// A string as a JavaScript literal.
fn js(text: &str) -> String {
    serde_json::to_string(text).expect("a string serialises")
}

fn js_or_null(text: Option<&str>) -> String {
    text.map_or("null".into(), js)
}

fn kind_name(s: &Setting) -> &'static str {
    match s.kind {
        Kind::Number { .. } => "number",
        Kind::Choice(_) => "choice",
        Kind::ChoiceOrCount(..) => "choice-or-count",
    }
}

fn controls_js() -> String {
    let mut out = format!(
        "// Generated from src/scene/controls.rs by tests/suite/generated.rs: do not edit.\n\
         // Regenerate with `{REGENERATE}`.\n\
         // The settings a visitor can change and the readouts, as data, so that the\n\
         // element and the page have them before the wasm module loads.\n\n\
         /**\n * Every setting: `key` (what `view.set(key, value)` takes, and the page's\n\
         \x20* `data-setting` hook), `kind`, the sliders' `min`, `max` and `step`, `default`,\n\
         \x20* `choices`, the `link` key, the element's `attribute`, the command line's `flag`,\n\
         \x20* and what an `empty` value means where one is allowed.\n */\n\
         export const SETTINGS = Object.freeze([\n"
    );
    for s in SETTINGS {
        let (min, max, step) = match s.kind {
            Kind::Number { min, max, step } => (min.to_string(), max.to_string(), step.to_string()),
            _ => ("null".into(), "null".into(), "null".into()),
        };
        let choices: Vec<String> = s.choices().iter().map(|c| js(c)).collect();
        out += &format!(
            "  {{ key: {}, label: {}, kind: {}, min: {min}, max: {max}, step: {step}, default: {}, choices: [{}], group: {}, link: {}, attribute: {}, flag: {}, empty: {} }},\n",
            js(s.key),
            js(s.label),
            js(kind_name(s)),
            js(s.default),
            choices.join(", "),
            js_or_null(s.group()),
            js_or_null(s.link),
            js_or_null(s.attribute),
            js_or_null(s.flag),
            js_or_null(s.empty),
        );
    }
    out +=
        "]);\n\n/** The setting each of the element's setting attributes sets, by attribute. */\n";
    out += "export const SETTING_ATTRIBUTES = Object.freeze({\n";
    for s in SETTINGS {
        if let Some(a) = s.attribute {
            out += &format!("  {}: {},\n", js(a), js(s.key));
        }
    }
    out += "});\n\n/** The setting called `key`. */\n";
    out += "export const setting = (/** @type {string} */ key) => SETTINGS.find((s) => s.key === key);\n\n";
    out += "/** Every readout's key, as the readouts object and `data-readout` name it. */\n";
    out += "export const READOUTS = Object.freeze([\n";
    for r in READOUTS {
        out += &format!("  {},\n", js(r.key));
    }
    out += "]);\n";
    out
}

/// A setting's TypeScript value type, as `set` takes it.
fn ts_value(s: &Setting) -> String {
    let names = |names: &[&str]| {
        names
            .iter()
            .map(|n| format!("'{n}'"))
            .collect::<Vec<_>>()
            .join(" | ")
    };
    match s.kind {
        Kind::Number { .. } => "number | string".into(),
        Kind::Choice(n) if s.empty.is_some() => format!("{} | ''", names(n)),
        Kind::Choice(n) => names(n),
        Kind::ChoiceOrCount(n, _) => format!("{} | number | `${{number}}`", names(n)),
    }
}

fn settings_ts() -> String {
    let keys: Vec<String> = SETTINGS.iter().map(|s| format!("'{}'", s.key)).collect();
    let attributes: Vec<String> = SETTINGS
        .iter()
        .filter_map(|s| s.attribute.map(|a| format!("'{a}'")))
        .collect();
    let mut out = format!(
        "/** A setting's key (`SETTINGS` in controls.generated.js). */\n\
         export type SettingKey = {};\n\
         /** The element's attributes that set a setting. */\n\
         export type SettingAttribute = {};\n\
         /** The values each setting takes, as `set(key, value)` takes them. */\n\
         export interface SettingValues {{\n",
        keys.join(" | "),
        attributes.join(" | ")
    );
    for s in SETTINGS {
        out += &format!(
            "  /** {} Default {}. */\n  {}: {};\n",
            s.doc,
            s.default,
            s.key,
            ts_value(s)
        );
    }
    out += "}\n";
    out
}

fn readouts_ts() -> String {
    let mut out = String::from(
        "/** The readouts; `m` is signed along the force's direction. */\nexport interface Readouts {\n",
    );
    for r in READOUTS {
        // A key that is not an identifier (`w-over-h`) is quoted.
        let key = if r.key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            r.key.to_string()
        } else {
            format!("'{}'", r.key)
        };
        out += &format!("  /** {} */\n  {key}: {};\n", r.doc, r.ts);
    }
    out += "}\n";
    out
}

fn code(text: &str) -> String {
    format!("`{text}`")
}

fn values_md(s: &Setting) -> String {
    match s.kind {
        Kind::Number { min, max, .. } => format!("a number (slider {min} to {max})"),
        Kind::Choice(names) => {
            let mut list: Vec<String> = names.iter().map(|n| code(n)).collect();
            if let Some(empty) = s.empty {
                list.push(format!("empty: {empty}"));
            }
            list.join(", ")
        }
        Kind::ChoiceOrCount(names, what) => {
            let list: Vec<String> = names.iter().map(|n| code(n)).collect();
            format!("{} or a number of {what}", list.join(", "))
        }
    }
}

fn dash(text: Option<&str>, wrap: impl Fn(&str) -> String) -> String {
    text.map_or("—".into(), wrap)
}

fn settings_md() -> String {
    let mut out = String::from(
        "| setting (`set(key, …)`) | values | default | link key | attribute | command line | what |\n|---|---|---|---|---|---|---|\n",
    );
    for s in SETTINGS {
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            code(s.key),
            values_md(s),
            code(s.default),
            dash(s.link, code),
            dash(s.attribute, code),
            dash(s.flag, |f| code(&format!("--{f}"))),
            s.doc
        );
    }
    out
}

fn readouts_md() -> String {
    let mut out = String::from(
        "| readout (`data-readout`) | stats key (command line) | unit | what |\n|---|---|---|---|\n",
    );
    for r in READOUTS {
        out += &format!(
            "| {} | {} | {} | {} |\n",
            code(r.key),
            dash(r.stats, code),
            r.unit.name(),
            r.doc
        );
    }
    out
}

fn flags_md() -> String {
    let mut out = String::from("| flag | values | default | what |\n|---|---|---|---|\n");
    for s in SETTINGS {
        if let Some(flag) = s.flag {
            out += &format!(
                "| {} | {} | {} | {} |\n",
                code(&format!("--{flag}")),
                values_md(s),
                code(s.default),
                s.doc
            );
        }
    }
    out
}

fn stats_md() -> String {
    let mut out =
        String::from("| stats key | the page's readout | unit | what |\n|---|---|---|---|\n");
    for r in READOUTS {
        if let Some(stats) = r.stats {
            out += &format!(
                "| {} | {} | {} | {} |\n",
                code(stats),
                code(r.key),
                r.unit.name(),
                r.doc
            );
        }
    }
    out
}

/// `text` with the section `name` between its markers replaced by `body`;
/// `comment` wraps a marker line as the file's comments go.
fn with_section(text: &str, name: &str, body: &str, comment: fn(&str) -> String) -> String {
    let open = comment(&format!(
        "generated from src/scene/controls.rs: {name} (regenerate: {REGENERATE})"
    ));
    let close = comment(&format!("end of generated {name}"));
    let start = text
        .find(&open)
        .unwrap_or_else(|| panic!("the marker {open:?} is missing"));
    let end = text
        .find(&close)
        .unwrap_or_else(|| panic!("the marker {close:?} is missing"));
    format!("{}{open}\n{body}{}", &text[..start], &text[end..])
}

fn html(line: &str) -> String {
    format!("<!-- {line} -->")
}

fn slashes(line: &str) -> String {
    format!("// {line}")
}

/// Compares `path` (from the crate's root) with `want`, or writes it when
/// regenerating.
fn check(path: &str, want: String) {
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    let have = std::fs::read_to_string(&full).unwrap_or_default();
    if std::env::var_os("PLATE_SCULPT_REGENERATE").is_some() {
        if have != want {
            std::fs::write(&full, want).unwrap();
        }
        return;
    }
    assert!(
        have == want,
        "{path} is stale: it differs from what src/scene/controls.rs gives; run `{REGENERATE}`"
    );
}

fn read(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

#[test]
fn generated_controls_module() {
    check("www/controls.generated.js", controls_js());
}

#[test]
fn generated_type_declarations() {
    let dts = with_section(
        &read("www/plate-sculpt.d.ts"),
        "settings",
        &settings_ts(),
        slashes,
    );
    check("www/plate-sculpt.d.ts", dts);
    let shapes = with_section(&read("src/web/js.rs"), "readouts", &readouts_ts(), slashes);
    check("src/web/js.rs", shapes);
}

#[test]
fn generated_docs() {
    let embedding = read("docs/embedding.md");
    let embedding = with_section(&embedding, "settings", &settings_md(), html);
    let embedding = with_section(&embedding, "readouts", &readouts_md(), html);
    check("docs/embedding.md", embedding);
    let cli = read("docs/cli.md");
    let cli = with_section(&cli, "flags", &flags_md(), html);
    let cli = with_section(&cli, "stats", &stats_md(), html);
    check("docs/cli.md", cli);
}
