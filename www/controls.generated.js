// Generated from src/scene/controls.rs by tests/suite/generated.rs: do not edit.
// Regenerate with `PLATE_SCULPT_REGENERATE=1 cargo test --test suite generated`.
// The settings a visitor can change and the readouts, as data, so that the
// element and the page have them before the wasm module loads.

/**
 * Every setting: `key` (what `view.set(key, value)` takes, and the page's
 * `data-setting` hook), `kind`, the sliders' `min`, `max` and `step`, `default`,
 * `choices`, the `link` key, the element's `attribute`, the command line's `flag`,
 * and what an `empty` value means where one is allowed.
 */
export const SETTINGS = Object.freeze([
  { key: "E", label: "Young's modulus E", kind: "number", min: 1000, max: 50000, step: 100, default: "10000", choices: [], group: "material", link: "E", attribute: null, flag: "E", empty: null },
  { key: "nu", label: "Poisson's ratio μ", kind: "number", min: -0.9, max: 0.95, step: 0.01, default: "0.3", choices: [], group: "material", link: "nu", attribute: null, flag: "nu", empty: null },
  { key: "h", label: "thickness h", kind: "number", min: 0.02, max: 0.3, step: 0.005, default: "0.1", choices: [], group: "material", link: "h", attribute: null, flag: "h", empty: null },
  { key: "q", label: "force q", kind: "number", min: -300, max: 300, step: 1, default: "100", choices: [], group: "force", link: "q", attribute: null, flag: null, empty: null },
  { key: "dir", label: "force direction", kind: "choice", min: null, max: null, step: null, default: "z", choices: ["z", "x", "y", "normal"], group: "force", link: "dir", attribute: null, flag: null, empty: null },
  { key: "model", label: "model", kind: "choice", min: null, max: null, step: null, default: "paper", choices: ["paper", "size-aware", "exact", "large"], group: null, link: "model", attribute: "model", flag: "model", empty: null },
  { key: "edge", label: "Edge", kind: "choice", min: null, max: null, step: null, default: "clamped", choices: ["clamped", "simply-supported"], group: null, link: "edge", attribute: "edge", flag: "edge", empty: null },
  { key: "inplane", label: "In-plane edge", kind: "choice", min: null, max: null, step: null, default: "held", choices: ["held", "sliding"], group: null, link: "inplane", attribute: "inplane", flag: "inplane", empty: null },
  { key: "map", label: "disk map", kind: "choice", min: null, max: null, step: null, default: "auto", choices: ["auto", "radial", "harmonic"], group: null, link: "map", attribute: "map", flag: "map", empty: null },
  { key: "mirror", label: "mirror plane", kind: "choice", min: null, max: null, step: null, default: "off", choices: ["off", "x", "y", "z"], group: null, link: "mirror", attribute: "mirror", flag: "mirror", empty: "the surface's own plane" },
  { key: "tool", label: "Tool", kind: "choice", min: null, max: null, step: null, default: "points", choices: ["points", "lasso", "circle", "load"], group: null, link: "tool", attribute: "tool", flag: null, empty: null },
  { key: "brush", label: "Brush radius", kind: "number", min: 0.05, max: 2, step: 0.05, default: "0.4", choices: [], group: null, link: "brush", attribute: "brush-radius", flag: null, empty: null },
  { key: "refine", label: "refinement", kind: "choice-or-count", min: null, max: null, step: null, default: "auto", choices: ["auto", "off"], group: null, link: null, attribute: null, flag: "refine", empty: null },
]);

/** The setting each of the element's setting attributes sets, by attribute. */
export const SETTING_ATTRIBUTES = Object.freeze({
  "model": "model",
  "edge": "edge",
  "inplane": "inplane",
  "map": "map",
  "mirror": "mirror",
  "tool": "tool",
  "brush-radius": "brush",
});

/** The setting called `key`. */
export const setting = (/** @type {string} */ key) => SETTINGS.find((s) => s.key === key);

/** Every readout's key, as the readouts object and `data-readout` name it. */
export const READOUTS = Object.freeze([
  "D",
  "m",
  "amplitude",
  "max",
  "region",
  "closed",
  "centre",
  "warnings",
  "points",
  "undo",
  "redo",
  "units",
  "model",
  "shown",
  "map",
  "regions",
  "solving",
  "paper",
  "estimate",
  "estimateNote",
  "exact",
  "exactCentre",
  "ratio",
  "shape",
  "exactAt",
  "exactVertices",
  "exactSeconds",
  "failure",
  "large",
  "w-over-h",
  "updating",
  "stress",
  "membrane",
  "validity",
  "load",
]);
