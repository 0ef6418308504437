//! Every setting a visitor can change and every readout a shell shows,
//! declared once: [`SETTINGS`] and [`READOUTS`].
//!
//! The link's keys ([`super::link`]), the element's observed attributes,
//! the command line's setting flags, the page's control wiring, the
//! TypeScript declarations and the tables in `docs/embedding.md` and
//! `docs/cli.md` all come from these two tables: read at run time (the
//! link, the command line, `Session::set_setting`) or generated from them
//! (`www/controls.generated.js` and the marked sections of
//! `www/plate-sculpt.d.ts` and the docs; `tests/suite/generated.rs` fails
//! when one is stale, and
//! `PLATE_SCULPT_REGENERATE=1 cargo test --test suite generated` writes
//! them again).
//!
//! A new setting of the scene is one field of [`Settings`], one entry in
//! [`SETTINGS`] (its [`Rule::Scene`] reads and writes that field; the
//! scene's own rule for it runs when [`Scene::set_settings`] applies it),
//! and where the page lays it out (an element with `data-setting="key"` in
//! `www/index.html`).

use super::{Scene, SceneError, Settings};
use crate::geometry::mirror::Axis;
use crate::names::UnknownName;
use crate::plate::{Edge, InPlane, PlateError};

/// What values a setting takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A number; `min`, `max` and `step` are the sliders' (the rule may
    /// accept more, as a link or a number box can give).
    Number {
        /// The slider's lowest value.
        min: f64,
        /// The slider's highest value.
        max: f64,
        /// The slider's step.
        step: f64,
    },
    /// One of these names.
    Choice(&'static [&'static str]),
    /// One of these names, or a whole number (`what` says what it counts).
    ChoiceOrCount(&'static [&'static str], &'static str),
}

/// The plate's parameters, which are validated together (a material, a
/// load along a direction) and so are set through the session's plate
/// rule rather than one at a time on the scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlatePart {
    /// Young's modulus E.
    YoungsModulus,
    /// Poisson's ratio μ.
    PoissonRatio,
    /// Thickness h.
    Thickness,
    /// The force's signed magnitude q along its direction.
    Force,
    /// The force's direction.
    Direction,
}

/// How a setting acts.
#[derive(Debug, Clone, Copy)]
pub enum Rule {
    /// One of the plate's parameters.
    Plate(PlatePart),
    /// A setting of the scene, one field of its [`Settings`]: `apply`
    /// writes a value into the settings, `current` reads it back in the
    /// same words. The scene's own rules run when the settings are applied
    /// to it ([`Scene::set_settings`]), so `apply` only parses.
    Scene {
        /// Writes the value (not empty) into the settings.
        apply: fn(&mut Settings, &str) -> Result<(), SettingError>,
        /// The settings' value, as `apply` takes it.
        current: fn(&Settings) -> String,
        /// What an empty value (an attribute present without a value)
        /// means on this scene, where the setting allows one (see
        /// [`Setting::empty`]).
        on_empty: Option<fn(&Scene) -> String>,
    },
}

/// One setting a visitor can change.
#[derive(Debug, Clone, Copy)]
pub struct Setting {
    /// Its name: what `set(key, value)` takes, and the page's
    /// `data-setting` hook.
    pub key: &'static str,
    /// Its label, as the page shows it.
    pub label: &'static str,
    /// Its values.
    pub kind: Kind,
    /// Its value when nothing set it.
    pub default: &'static str,
    /// Its key in a link, if a link carries it.
    pub link: Option<&'static str>,
    /// The `<plate-sculpt>` attribute that sets it, if any.
    pub attribute: Option<&'static str>,
    /// The command line's flag (without `--`), if `deform` takes it.
    pub flag: Option<&'static str>,
    /// What an empty value means, where one is allowed (an attribute
    /// present without a value).
    pub empty: Option<&'static str>,
    /// One line for the docs and the command line's help.
    pub doc: &'static str,
    /// How it acts.
    pub rule: Rule,
}

/// Why a setting's value was refused; the message is meant for the visitor.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingError {
    /// No setting has this key.
    #[error("{0}")]
    UnknownKey(UnknownName),
    /// A name that is not one of the setting's.
    #[error("{0}")]
    Name(#[from] UnknownName),
    /// A number setting given something else.
    #[error("the {label} \"{value}\" is not a number")]
    NotANumber {
        /// The setting's label.
        label: &'static str,
        /// The value given (clipped).
        value: String,
    },
    /// A number outside what the setting takes.
    #[error("the {label} {value} is out of range: it must be {range}")]
    Range {
        /// The setting's label.
        label: &'static str,
        /// The value given (clipped).
        value: String,
        /// What it must be, in words.
        range: &'static str,
    },
    /// An empty value where the setting has no meaning for one.
    #[error("the {0} needs a value")]
    Empty(&'static str),
    /// The scene refused it.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// The plate refused it.
    #[error("{0}")]
    Plate(#[from] PlateError),
}

/// A table's prose, kept natively (the command line's help, the generated
/// `.d.ts` and docs tables, and the tests that hold them to the table) and
/// empty in the page's modules, which never show it: the settings' and
/// readouts' doc lines and TypeScript types are 4 KB that would otherwise
/// be in every visitor's download. Evaluated in the tables' constants, so
/// that the page's module holds no copy of the text.
const fn native_only(text: &'static str) -> &'static str {
    if cfg!(target_arch = "wasm32") {
        ""
    } else {
        text
    }
}

const MODELS: &[&str] = &["paper", "size-aware", "exact", "large"];
const EDGES: &[&str] = &["clamped", "simply-supported"];
const IN_PLANES: &[&str] = &["held", "sliding"];
const MAPS: &[&str] = &["auto", "radial", "harmonic"];
const MIRRORS: &[&str] = &["off", "x", "y", "z"];
const DIRECTIONS: &[&str] = &["z", "x", "y", "normal"];
const REFINEMENTS: &[&str] = &["auto", "off"];
const TOOLS: &[&str] = &["points", "lasso", "circle", "load"];

/// Every setting a visitor can change, in the order the docs list them
/// (and a link writes the scene's own, after the plate's).
pub const SETTINGS: &[Setting] = &[
    Setting {
        key: "E",
        label: "Young's modulus E",
        kind: Kind::Number {
            min: 1000.0,
            max: 50000.0,
            step: 100.0,
        },
        default: "10000",
        link: Some("E"),
        attribute: None,
        flag: Some("E"),
        empty: None,
        doc: native_only("Young's modulus E (> 0)."),
        rule: Rule::Plate(PlatePart::YoungsModulus),
    },
    Setting {
        key: "nu",
        label: "Poisson's ratio μ",
        kind: Kind::Number {
            min: -0.9,
            max: 0.95,
            step: 0.01,
        },
        default: "0.3",
        link: Some("nu"),
        attribute: None,
        flag: Some("nu"),
        empty: None,
        doc: native_only(
            "Poisson's ratio μ (-1 < μ < 1; 0.5 and above is accepted as non-physical).",
        ),
        rule: Rule::Plate(PlatePart::PoissonRatio),
    },
    Setting {
        key: "h",
        label: "thickness h",
        kind: Kind::Number {
            min: 0.02,
            max: 0.3,
            step: 0.005,
        },
        default: "0.1",
        link: Some("h"),
        attribute: None,
        flag: Some("h"),
        empty: None,
        doc: native_only("Thickness h (> 0)."),
        rule: Rule::Plate(PlatePart::Thickness),
    },
    Setting {
        key: "q",
        label: "force q",
        kind: Kind::Number {
            min: -300.0,
            max: 300.0,
            step: 1.0,
        },
        default: "100",
        link: Some("q"),
        attribute: None,
        flag: None,
        empty: None,
        doc: native_only("The force per unit area along its direction (negative pushes)."),
        rule: Rule::Plate(PlatePart::Force),
    },
    Setting {
        key: "dir",
        label: "force direction",
        kind: Kind::Choice(DIRECTIONS),
        default: "z",
        link: Some("dir"),
        attribute: None,
        flag: None,
        empty: None,
        doc: native_only("The force's direction: an axis, or each point's own normal."),
        rule: Rule::Plate(PlatePart::Direction),
    },
    Setting {
        key: "model",
        label: "model",
        kind: Kind::Choice(MODELS),
        default: "paper",
        link: Some("model"),
        attribute: Some("model"),
        flag: Some("model"),
        empty: None,
        doc: native_only(
            "The deformation shown and applied: the paper's closed form through the disk map, \
              the same scaled by the region's size (an estimate), the linear (small-deflection) \
              plate solved on the region, or the plate solved with its membrane stretching \
              (large deflection).",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.model = value.parse()?;
                Ok(())
            },
            current: |settings| settings.model.name().into(),
            on_empty: None,
        },
    },
    Setting {
        key: "edge",
        label: "Edge",
        kind: Kind::Choice(EDGES),
        default: "clamped",
        link: Some("edge"),
        attribute: Some("edge"),
        flag: Some("edge"),
        empty: None,
        doc: native_only(
            "How the region's edge holds the plate, in every model: clamped (built in: no \
              deflection, no slope) or simply supported (no deflection, free to turn).",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.edge = crate::names::lookup("edge", value, &Edge::ALL, Edge::name)?;
                Ok(())
            },
            current: |settings| settings.edge.name().into(),
            on_empty: None,
        },
    },
    Setting {
        key: "inplane",
        label: "In-plane edge",
        kind: Kind::Choice(IN_PLANES),
        default: "held",
        link: Some("inplane"),
        attribute: Some("inplane"),
        flag: Some("inplane"),
        empty: None,
        doc: native_only(
            "How the edge holds the plate in its own plane, for the large-deflection model: \
              held (it cannot draw in) or sliding (free in the plane).",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.in_plane =
                    crate::names::lookup("in-plane edge", value, &InPlane::ALL, InPlane::name)?;
                Ok(())
            },
            current: |settings| settings.in_plane.name().into(),
            on_empty: None,
        },
    },
    Setting {
        key: "map",
        label: "disk map",
        kind: Kind::Choice(MAPS),
        default: "auto",
        link: Some("map"),
        attribute: Some("map"),
        flag: Some("map"),
        empty: None,
        doc: native_only(
            "The disk map: radial where the region allows it, the paper's rays \
              (star-shaped regions only), or harmonic (any simple region).",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.map = value.parse()?;
                Ok(())
            },
            current: |settings| settings.map.name().into(),
            on_empty: None,
        },
    },
    Setting {
        key: "mirror",
        label: "mirror plane",
        kind: Kind::Choice(MIRRORS),
        default: "off",
        link: Some("mirror"),
        attribute: Some("mirror"),
        flag: Some("mirror"),
        empty: Some("the surface's own plane"),
        doc: native_only(
            "Deforms the boundary's mirror image too, across the plane x = 0, y = 0 or z = 0 \
              through the surface's (or the mesh's) centre.",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.mirror = match value {
                    "off" => None,
                    name => Some(name.parse::<Axis>()?),
                };
                Ok(())
            },
            current: |settings| settings.mirror.map_or("off", Axis::name).into(),
            on_empty: Some(|scene| scene.default_mirror_axis().name().into()),
        },
    },
    Setting {
        key: "tool",
        label: "Tool",
        kind: Kind::Choice(TOOLS),
        default: "points",
        link: Some("tool"),
        attribute: Some("tool"),
        flag: None,
        empty: None,
        doc: native_only(
            "How the pointer draws a boundary: points (a click each), lasso (press and draw \
              round the region in one stroke, closed on release) or circle (press at the centre, \
              drag out the radius; built-in surfaces); or load: brush over the closed region to \
              paint pressure on it (Alt takes it away), which the exact and large-deflection \
              plates answer.",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.tool = value.parse()?;
                Ok(())
            },
            current: |settings| settings.tool.name().into(),
            on_empty: None,
        },
    },
    Setting {
        key: "brush",
        label: "Brush radius",
        kind: Kind::Number {
            min: 0.05,
            max: 2.0,
            step: 0.05,
        },
        default: "0.4",
        link: Some("brush"),
        attribute: Some("brush-radius"),
        flag: None,
        empty: None,
        doc: native_only(
            "The load brush's radius, in the surface's units (built-in surfaces are 6 units \
              across; a mesh file is placed to fit the view).",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                let radius: f64 = value.trim().parse().unwrap_or(f64::NAN);
                if !(radius.is_finite() && radius > 0.0 && radius <= 100.0) {
                    return Err(SettingError::Range {
                        label: "Brush radius",
                        value: value.chars().take(24).collect(),
                        range: "above 0 and at most 100",
                    });
                }
                settings.brush_radius = radius;
                Ok(())
            },
            current: |settings| crate::names::short_number(settings.brush_radius),
            on_empty: None,
        },
    },
    Setting {
        key: "refine",
        label: "refinement",
        kind: Kind::ChoiceOrCount(REFINEMENTS, "vertices"),
        default: "auto",
        link: None,
        attribute: None,
        flag: Some("refine"),
        empty: None,
        doc: native_only(
            "How a small region on a mesh file is refined before it deforms: \
              to 1500 vertices where it has fewer, not at all, or to this many vertices.",
        ),
        rule: Rule::Scene {
            apply: |settings, value| {
                settings.refine = value.parse()?;
                Ok(())
            },
            current: |settings| settings.refine.name(),
            on_empty: None,
        },
    },
];

/// The setting called `key`, or the list of those there are.
pub fn setting(key: &str) -> Result<&'static Setting, SettingError> {
    SETTINGS.iter().find(|s| s.key == key).ok_or_else(|| {
        SettingError::UnknownKey(UnknownName::new(
            "setting",
            key,
            SETTINGS.iter().map(|s| s.key),
        ))
    })
}

impl Setting {
    /// Checks `value` against the setting's kind and gives it back as the
    /// rule takes it (a number in plain form).
    pub fn check<'v>(&self, value: &'v str) -> Result<std::borrow::Cow<'v, str>, SettingError> {
        if value.is_empty() {
            return match self.empty {
                Some(_) => Ok(value.into()),
                None => Err(SettingError::Empty(self.label)),
            };
        }
        match self.kind {
            // A non-finite number is the rule's to refuse, in its words.
            Kind::Number { .. } => match value.trim().parse::<f64>() {
                Ok(_) => Ok(value.trim().to_string().into()),
                Err(_) => Err(SettingError::NotANumber {
                    label: self.label,
                    value: value.chars().take(24).collect(),
                }),
            },
            Kind::Choice(names) if names.contains(&value) => Ok(value.into()),
            Kind::ChoiceOrCount(names, _)
                if names.contains(&value)
                    || (value.bytes().all(|b| b.is_ascii_digit()) && value.len() < 10) =>
            {
                Ok(value.into())
            }
            Kind::Choice(names) | Kind::ChoiceOrCount(names, _) => {
                Err(UnknownName::new(self.label, value, names.iter().copied()).into())
            }
        }
    }

    /// The settings a page applies together with this one, as a rule
    /// takes them together: `material` (E, μ, h) or `force` (q and its
    /// direction); None for a setting that stands alone.
    pub fn group(&self) -> Option<&'static str> {
        match self.rule {
            Rule::Plate(
                PlatePart::YoungsModulus | PlatePart::PoissonRatio | PlatePart::Thickness,
            ) => Some("material"),
            Rule::Plate(PlatePart::Force | PlatePart::Direction) => Some("force"),
            Rule::Scene { .. } => None,
        }
    }

    /// The names it takes, if it is a choice.
    pub fn choices(&self) -> &'static [&'static str] {
        match self.kind {
            Kind::Choice(names) | Kind::ChoiceOrCount(names, _) => names,
            Kind::Number { .. } => &[],
        }
    }
}

/// What a readout's value is measured in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// A length in the scene's units.
    Length,
    /// A length per unit of force (m's unit; the displacement is a length).
    Rigidity,
    /// Vertices, points or steps.
    Count,
    /// No unit: a ratio, a yes or no, a name or sentences.
    None,
    /// Seconds.
    Seconds,
}

impl Unit {
    /// The unit in words, for the docs.
    pub fn name(self) -> &'static str {
        match self {
            Unit::Length => "length",
            Unit::Rigidity => "force × length",
            Unit::Count => "count",
            Unit::None => "—",
            Unit::Seconds => "s",
        }
    }
}

/// One number or word a shell shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Readout {
    /// Its key in the browser's readouts object and the page's
    /// `data-readout` hook.
    pub key: &'static str,
    /// Its key in the command line's stats JSON, where the stats report it
    /// under a name of their own (the stats predate this table, and other
    /// tools read them).
    pub stats: Option<&'static str>,
    /// Its TypeScript type.
    pub ts: &'static str,
    /// What it is measured in.
    pub unit: Unit,
    /// One line for the docs.
    pub doc: &'static str,
}

const fn readout(
    key: &'static str,
    stats: Option<&'static str>,
    ts: &'static str,
    unit: Unit,
    doc: &'static str,
) -> Readout {
    Readout {
        key,
        stats,
        ts: native_only(ts),
        unit,
        doc: native_only(doc),
    }
}

const MODEL_TS: &str = "'paper' | 'size-aware' | 'exact' | 'large'";
const POINT_TS: &str = "[number, number, number] | null";

/// Every readout, in the order [`super::Readouts::entries`] gives them.
pub const READOUTS: &[Readout] = &[
    readout(
        "D",
        Some("D"),
        "number",
        Unit::Rigidity,
        "Flexural rigidity D = E h³ / (12 (1 − μ²)).",
    ),
    readout(
        "m",
        None,
        "number",
        Unit::Length,
        "The amplitude m = q / (64 D), signed along the force's direction.",
    ),
    readout(
        "amplitude",
        Some("m"),
        "[number, number, number]",
        Unit::Length,
        "Where the region's centre O moves: m as a vector.",
    ),
    readout(
        "max",
        Some("max_displacement"),
        "number",
        Unit::Length,
        "The largest displacement of any vertex.",
    ),
    readout(
        "region",
        Some("region_vertices"),
        "number",
        Unit::Count,
        "Vertices strictly inside the region (0 while the boundary is open).",
    ),
    readout(
        "closed",
        None,
        "boolean",
        Unit::None,
        "Whether the boundary is closed.",
    ),
    readout(
        "centre",
        Some("centre"),
        POINT_TS,
        Unit::Length,
        "The region's centre O, once closed.",
    ),
    readout(
        "warnings",
        Some("warnings"),
        "string[]",
        Unit::None,
        "What is allowed but worth saying (a non-physical μ).",
    ),
    readout(
        "points",
        None,
        "number",
        Unit::Count,
        "Boundary points placed.",
    ),
    readout(
        "undo",
        Some("applied"),
        "number",
        Unit::Count,
        "Applied deformations that can be undone.",
    ),
    readout(
        "redo",
        None,
        "number",
        Unit::Count,
        "Undone deformations that can be redone.",
    ),
    readout(
        "units",
        None,
        "string",
        Unit::None,
        "The units lengths are in, in words.",
    ),
    readout(
        "model",
        Some("model"),
        MODEL_TS,
        Unit::None,
        "The model asked for.",
    ),
    readout(
        "shown",
        None,
        MODEL_TS,
        Unit::None,
        "The model the displacement shows (the paper's while the asked one is solved).",
    ),
    readout(
        "map",
        Some("map"),
        "'radial' | 'harmonic' | null",
        Unit::None,
        "The drawn region's disk map, once closed.",
    ),
    readout(
        "regions",
        Some("regions"),
        "number[]",
        Unit::Count,
        "Vertices in each region: the drawn one, then its mirror image.",
    ),
    readout(
        "solving",
        None,
        "boolean",
        Unit::None,
        "Whether a solve the model or the views need is running.",
    ),
    readout(
        "paper",
        None,
        "number",
        Unit::Length,
        "The paper's largest displacement.",
    ),
    readout(
        "estimate",
        None,
        "number | null",
        Unit::Length,
        "The size-aware estimate m R⁴, signed along the force.",
    ),
    readout(
        "estimateNote",
        None,
        "string | null",
        Unit::None,
        "Why the estimate is poor here (a region that is not convex).",
    ),
    readout(
        "exact",
        None,
        "number | null",
        Unit::Length,
        "The exact plate's largest displacement, signed along the force.",
    ),
    readout(
        "exactCentre",
        None,
        "number | null",
        Unit::Length,
        "The exact plate's displacement at O.",
    ),
    readout(
        "ratio",
        None,
        "number | null",
        Unit::None,
        "The paper's largest displacement over the exact one's.",
    ),
    readout(
        "shape",
        None,
        "number | null",
        Unit::None,
        "The L∞ distance of the two shapes, each over its own maximum.",
    ),
    readout(
        "exactAt",
        None,
        POINT_TS,
        Unit::Length,
        "Where the exact plate moves most.",
    ),
    readout(
        "exactVertices",
        None,
        "number | null",
        Unit::Count,
        "Vertices of the exact plate's solve mesh.",
    ),
    readout(
        "exactSeconds",
        None,
        "number | null",
        Unit::Seconds,
        "How long the exact solve took.",
    ),
    readout(
        "failure",
        None,
        "string | null",
        Unit::None,
        "Why a solve failed, if one did.",
    ),
    // Not a stats key of its own: the stats' "large" object (with
    // --model large or --compare) has its max and more.
    readout(
        "large",
        None,
        "number | null",
        Unit::Length,
        "The large-deflection plate's largest displacement, signed along the force \
         (the model large, or compared).",
    ),
    readout(
        "w-over-h",
        Some("w_over_h"),
        "number",
        Unit::None,
        "The shown model's largest displacement over the thickness h.",
    ),
    readout(
        "updating",
        None,
        "boolean",
        Unit::None,
        "Whether the large-deflection plate shown is an earlier solve's, scaled to the new \
         load, while it is solved again.",
    ),
    readout(
        "stress",
        None,
        "number | null",
        Unit::None,
        "The shown plate's largest bending stress 6 |M| / h² (force per area): the \
         large-deflection plate's where it is shown, else the linear plate's, once solved.",
    ),
    // Not a stats key of its own: the stats' "large" has membrane_max.
    readout(
        "membrane",
        None,
        "number | null",
        Unit::None,
        "The large-deflection plate's largest principal membrane force N (force per \
         length): what the stretching carries.",
    ),
    readout(
        "validity",
        Some("validity"),
        "string | null",
        Unit::None,
        "Why the shown model is outside its theory here (w/h beyond about 0.3 for the \
         paper's formula and the linear plate), with what the large-deflection plate gives; \
         null within it.",
    ),
    // Not a stats key of its own: the stats' "load" object has the total
    // and the largest pressure.
    readout(
        "load",
        None,
        "number | null",
        Unit::None,
        "The total load ∫ q (1 + s) dA on the region (force), painted or uniform (q times \
         the area), once the linear plate is solved.",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use crate::plate::ForceDirection;
    use crate::scene::{MapChoice, Model};

    #[test]
    fn keys_links_attributes_and_flags_are_each_unique() {
        for names in [
            SETTINGS.iter().map(|s| Some(s.key)).collect::<Vec<_>>(),
            SETTINGS.iter().map(|s| s.link).collect(),
            SETTINGS.iter().map(|s| s.attribute).collect(),
            SETTINGS.iter().map(|s| s.flag).collect(),
            READOUTS.iter().map(|r| Some(r.key)).collect(),
            READOUTS.iter().map(|r| r.stats).collect(),
        ] {
            let mut names: Vec<_> = names.into_iter().flatten().collect();
            let count = names.len();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), count, "{names:?}");
        }
    }

    #[test]
    fn the_choices_are_the_rules_own_names() {
        let names = |all: &[&'static str]| all.to_vec();
        assert_eq!(
            names(MODELS),
            Model::ALL.map(Model::name).to_vec(),
            "models"
        );
        let mut maps = MapChoice::ALL.map(MapChoice::name).to_vec();
        maps.sort_unstable();
        let mut ours = names(MAPS);
        ours.sort_unstable();
        assert_eq!(ours, maps);
        let mut directions = ForceDirection::ALL.map(ForceDirection::name).to_vec();
        directions.sort_unstable();
        let mut ours = names(DIRECTIONS);
        ours.sort_unstable();
        assert_eq!(ours, directions);
        assert_eq!(&MIRRORS[1..], Axis::ALL.map(Axis::name));
        assert_eq!(names(EDGES), Edge::ALL.map(Edge::name).to_vec());
        assert_eq!(names(IN_PLANES), InPlane::ALL.map(InPlane::name).to_vec());
    }

    #[test]
    fn every_default_is_a_value_its_rule_takes_and_the_scene_starts_with() {
        // The sphere is symmetric across every mirror plane.
        let scene = Scene::new(BuiltinSurface::Sphere, 8);
        for s in SETTINGS {
            s.check(s.default).unwrap();
            if let Rule::Scene {
                apply,
                current,
                on_empty,
            } = s.rule
            {
                assert_eq!(current(&scene.settings()), s.default, "{}", s.key);
                let mut settings = scene.settings();
                apply(&mut settings, s.default).unwrap();
                assert_eq!(settings, scene.settings(), "{}", s.key);
                for &choice in s.choices() {
                    let mut settings = scene.settings();
                    if let Err(e) = apply(&mut settings, choice) {
                        panic!("{} {choice}: {e}", s.key);
                    }
                    assert_eq!(current(&settings), choice, "{}", s.key);
                    let mut scene = scene.clone();
                    if let Err(e) = scene.set_settings(settings) {
                        panic!("{} {choice}: {e}", s.key);
                    }
                    assert_eq!(scene.settings(), settings, "{} {choice}", s.key);
                }
                // An empty value is allowed where it has a meaning, and
                // means one of the setting's own values.
                assert_eq!(on_empty.is_some(), s.empty.is_some(), "{}", s.key);
                if let Some(on_empty) = on_empty {
                    let value = on_empty(&scene);
                    assert!(s.choices().contains(&value.as_str()), "{}", s.key);
                }
            }
        }
    }

    #[test]
    fn values_are_checked_against_the_kind() {
        let model = setting("model").unwrap();
        assert_eq!(
            model.check("real").unwrap_err().to_string(),
            "unknown model \"real\"; choose one of paper, size-aware, exact, large"
        );
        assert_eq!(
            setting("E").unwrap().check("abc").unwrap_err().to_string(),
            "the Young's modulus E \"abc\" is not a number"
        );
        assert_eq!(setting("refine").unwrap().check("4000").unwrap(), "4000");
        assert_eq!(setting("mirror").unwrap().check("").unwrap(), "");
        assert!(setting("map").unwrap().check("").is_err());
        assert_eq!(
            setting("colour").unwrap_err().to_string(),
            "unknown setting \"colour\"; choose one of E, nu, h, q, dir, model, edge, inplane, map, mirror, tool, brush, refine"
        );
    }
}
