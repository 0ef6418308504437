//! A [`SceneSpec`] in a link: what the URL's hash holds, parsed strictly.
//!
//! The hash is `key=value` pairs joined by `&`, in plain ASCII:
//!
//! | key | value |
//! |---|---|
//! | `preset` | a figure id (`fig5c`); its surface, regions and parameters come first |
//! | `surface` | a built-in surface name |
//! | `res` | quads per side, 1 to 1024 |
//! | `pts` | boundary points in the surface's chart, `s,t;s,t;…`, or on a mesh in its file's units, `x,y,z;x,y,z;…` (at most 256) |
//! | `closed` | `1` when the boundary is closed |
//! | `E`, `nu`, `h` | the material (settings, parsed as numbers) |
//! | `q`, `dir` | the force and its direction (settings: `x`, `y`, `z`, `normal`) |
//! | `cam` | `yaw,pitch,zoom` (zoom: times the framing distance) |
//! | `views` | teaching views shown: `mapping,profile,formulas,colours,difference,stress` |
//! | `load` | a painted load's dabs, `x,y,z,r,a;…` (centre and radius in the source's units, amount over q; at most 64) |
//! | the settings' link keys | see [`SETTINGS`]: `model`, `map`, `mirror`, … |
//!
//! Unknown keys and unknown view names are ignored with a warning; any
//! other problem (a bad number, a repeated key, a stray character, a link
//! over 16384 characters) refuses the whole link with a message, so that the
//! page can load its default scene instead of half of one.
//!
//! Numbers are read as [`SceneSpec::to_link`] writes them, to 7
//! significant digits, so that an accepted link is exactly the scene its
//! own link (the page's Copy link) gives again.

use super::spec::{ForceSpec, SceneSpec, SpecBoundary};
use crate::geometry::surfaces::{BuiltinSurface, MAX_RESOLUTION};
use crate::plate::ForceDirection;
use crate::scene::controls::{PlatePart, Rule, SETTINGS};
use glam::{DVec2, DVec3};
use std::fmt::Write;

/// The longest hash accepted: more than [`SceneSpec::to_link`] writes for
/// any spec (at most [`MAX_POINTS`] points of 31 characters and about a
/// thousand for the rest), so that every link the page shares is read back.
pub const MAX_LENGTH: usize = 16384;
/// The most boundary points a link carries.
pub const MAX_POINTS: usize = 256;
/// The most painted-load dabs a link carries ([`crate::scene::LINK_DABS`]).
pub const MAX_DABS: usize = crate::scene::LINK_DABS;
/// The teaching views a link can name.
pub const VIEWS: [&str; 6] = [
    "mapping",
    "profile",
    "formulas",
    "colours",
    "difference",
    "stress",
];

/// The largest chart coordinate a link's boundary point may have: the
/// built-in charts span a few units, and beyond this a surface point would
/// not survive the GPU's single precision.
pub const MAX_COORDINATE: f64 = 1e6;

/// Why a link was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkError {
    /// Longer than [`MAX_LENGTH`].
    #[error("the link's scene is too long ({0} characters; at most 16384)")]
    TooLong(usize),
    /// A character outside the format's alphabet.
    #[error("the link's scene has an unexpected character at position {0}")]
    BadCharacter(usize),
    /// A pair without `=`.
    #[error("the link's scene has \"{0}\" where a key=value pair belongs")]
    NotAPair(String),
    /// The same key twice.
    #[error("the link's scene gives \"{0}\" twice")]
    Repeated(String),
    /// A value that does not parse.
    #[error("the link's scene has a bad {key}: {why}")]
    BadValue {
        /// The key.
        key: &'static str,
        /// What is wrong with its value.
        why: String,
    },
}

impl SceneSpec {
    /// Parses a link's hash (without its leading `#`); returns the spec and
    /// the warnings about what was ignored.
    pub fn from_link(hash: &str) -> Result<(SceneSpec, Vec<String>), LinkError> {
        if hash.len() > MAX_LENGTH {
            return Err(LinkError::TooLong(hash.len()));
        }
        if let Some(at) = hash
            .bytes()
            .position(|b| !(b.is_ascii_alphanumeric() || b"=&,;.-_".contains(&b)))
        {
            return Err(LinkError::BadCharacter(at + 1));
        }
        let mut scene = SceneSpec::default();
        let (mut q, mut direction) = (None, None);
        let mut warnings = Vec::new();
        let mut seen: Vec<&str> = Vec::new();
        for pair in hash.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = pair
                .split_once('=')
                .ok_or_else(|| LinkError::NotAPair(clip(pair)))?;
            if seen.contains(&key) {
                return Err(LinkError::Repeated(clip(key)));
            }
            seen.push(key);
            if let Some(setting) = SETTINGS.iter().find(|s| s.link == Some(key)) {
                let key = setting.key;
                if value.is_empty() {
                    return Err(bad(key, "it has no value".into()));
                }
                match setting.rule {
                    Rule::Plate(PlatePart::YoungsModulus) => {
                        scene.material[0] = Some(number(key, value)?)
                    }
                    Rule::Plate(PlatePart::PoissonRatio) => {
                        scene.material[1] = Some(number(key, value)?)
                    }
                    Rule::Plate(PlatePart::Thickness) => {
                        scene.material[2] = Some(number(key, value)?)
                    }
                    Rule::Plate(PlatePart::Force) => q = Some(number(key, value)?),
                    Rule::Plate(PlatePart::Direction) => {
                        direction = Some(
                            value
                                .parse::<ForceDirection>()
                                .map_err(|_| bad(key, "it must be x, y, z or normal".into()))?,
                        )
                    }
                    Rule::Scene { apply, .. } => {
                        let value = setting.check(value).map_err(|e| bad(key, e.to_string()))?;
                        apply(&mut scene.settings, &value).map_err(|e| bad(key, e.to_string()))?;
                    }
                }
                continue;
            }
            match key {
                "preset" => scene.preset = Some(word("preset", value)?),
                "surface" => scene.surface = Some(word("surface", value)?),
                "res" => {
                    let n: u32 = value.parse().map_err(|_| {
                        bad("res", format!("\"{}\" is not a whole number", clip(value)))
                    })?;
                    BuiltinSurface::check_resolution(n)
                        .map_err(|_| bad("res", format!("{n} is outside 1 to {MAX_RESOLUTION}")))?;
                    scene.resolution = Some(n);
                }
                "pts" => scene.boundary = points(value)?,
                "load" => scene.load = dabs(value)?,
                "closed" => {
                    scene.closed = match value {
                        "1" => true,
                        "0" => false,
                        _ => return Err(bad("closed", "it must be 0 or 1".into())),
                    }
                }
                "cam" => {
                    let parts: Vec<f64> = value
                        .split(',')
                        .map(|v| number("cam", v))
                        .collect::<Result<_, _>>()?;
                    match parts[..] {
                        [yaw, pitch, zoom] if zoom > 0.0 => scene.camera = Some([yaw, pitch, zoom]),
                        [_, _, _] => return Err(bad("cam", "its zoom must be positive".into())),
                        _ => return Err(bad("cam", "it needs yaw,pitch,zoom".into())),
                    }
                }
                "views" => {
                    let mut views = Vec::new();
                    for name in value.split(',').filter(|v| !v.is_empty()) {
                        match VIEWS.iter().find(|v| **v == name) {
                            Some(v) if !views.contains(v) => views.push(*v),
                            Some(_) => {}
                            None => warnings.push(format!(
                                "ignored the unknown view \"{}\" in the link",
                                clip(name)
                            )),
                        }
                    }
                    scene.views = Some(views);
                }
                other => warnings.push(format!(
                    "ignored the unknown key \"{}\" in the link",
                    clip(other)
                )),
            }
        }
        scene.force = ForceSpec::Along { q, direction };
        if scene.closed && scene.boundary.len() < 3 {
            return Err(bad(
                "closed",
                "a closed boundary needs at least 3 points".into(),
            ));
        }
        Ok((scene, warnings))
    }

    /// The link's hash for this spec (without `#`), numbers rounded to what
    /// the page shows; [`SceneSpec::from_link`] reads it back. Only chart
    /// points can be linked, and only a force along one direction.
    pub fn to_link(&self) -> String {
        let mut out = String::new();
        let mut put = |key: &str, value: &str| {
            if !out.is_empty() {
                out.push('&');
            }
            let _ = write!(out, "{key}={value}");
        };
        if let Some(p) = &self.preset {
            put("preset", p);
        }
        if let Some(s) = &self.surface {
            put("surface", s);
        }
        if let Some(r) = self.resolution {
            put("res", &r.to_string());
        }
        let pts: Vec<String> = match &self.boundary {
            SpecBoundary::Chart(points) => points
                .iter()
                .take(MAX_POINTS)
                .map(|p| format!("{},{}", short(p.x), short(p.y)))
                .collect(),
            SpecBoundary::Near(points) => points
                .iter()
                .take(MAX_POINTS)
                .map(|p| format!("{},{},{}", short(p.x), short(p.y), short(p.z)))
                .collect(),
        };
        if !pts.is_empty() {
            put("pts", &pts.join(";"));
        }
        if self.closed {
            put("closed", "1");
        }
        for (key, value) in ["E", "nu", "h"].iter().zip(self.material) {
            if let Some(v) = value {
                put(key, &short(v));
            }
        }
        if let ForceSpec::Along { q, direction } = self.force {
            if let Some(q) = q {
                put("q", &short(q));
            }
            if let Some(d) = direction {
                put("dir", d.name());
            }
        }
        if let Some([yaw, pitch, zoom]) = self.camera {
            put(
                "cam",
                &format!("{},{},{}", short(yaw), short(pitch), short(zoom)),
            );
        }
        if let Some(views) = &self.views {
            put("views", &views.join(","));
        }
        if !self.load.is_empty() && self.load.len() <= MAX_DABS {
            let dabs: Vec<String> = self
                .load
                .iter()
                .map(|d| {
                    [d.at.x, d.at.y, d.at.z, d.radius, d.amount]
                        .map(short)
                        .join(",")
                })
                .collect();
            put("load", &dabs.join(";"));
        }
        // The scene's settings that a link carries, where they are not the
        // start's (every start has the defaults), so that links stay short.
        for setting in SETTINGS {
            if let (Some(link), Rule::Scene { current, .. }) = (setting.link, setting.rule) {
                let value = current(&self.settings);
                if value != setting.default {
                    put(link, &value);
                }
            }
        }
        out
    }
}

/// A painted load's dabs, `x,y,z,r,a;…`.
fn dabs(value: &str) -> Result<Vec<crate::plate::Dab>, LinkError> {
    let items: Vec<&str> = value.split(';').filter(|d| !d.is_empty()).collect();
    if items.len() > MAX_DABS {
        return Err(bad(
            "load",
            format!("{} dabs, at most {MAX_DABS}", items.len()),
        ));
    }
    items
        .iter()
        .map(|item| {
            let v: Vec<f64> = item
                .split(',')
                .map(|x| number("load", x))
                .collect::<Result<_, _>>()?;
            match v[..] {
                [x, y, z, radius, amount]
                    if radius > 0.0 && [x, y, z].iter().all(|c| c.abs() <= MAX_COORDINATE) =>
                {
                    Ok(crate::plate::Dab {
                        at: DVec3::new(x, y, z),
                        radius,
                        amount,
                    })
                }
                [_, _, _, _, _] => Err(bad(
                    "load",
                    format!(
                        "\"{}\" has a radius of zero or less, or is out of range",
                        clip(item)
                    ),
                )),
                _ => Err(bad(
                    "load",
                    format!("\"{}\" is not x,y,z,radius,amount", clip(item)),
                )),
            }
        })
        .collect()
}

fn short(v: f64) -> String {
    crate::names::short_number(v)
}

fn bad(key: &'static str, why: String) -> LinkError {
    LinkError::BadValue { key, why }
}

/// A value as the user might see it in a message: at most 24 characters.
fn clip(text: &str) -> String {
    let mut out: String = text.chars().take(24).collect();
    if text.chars().count() > 24 {
        out.push('…');
    }
    out
}

fn word(key: &'static str, value: &str) -> Result<String, LinkError> {
    if value.is_empty()
        || value.len() > 32
        || !value
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'-')
    {
        return Err(bad(key, format!("\"{}\" is not a name", clip(value))));
    }
    Ok(value.to_string())
}

fn number(key: &'static str, value: &str) -> Result<f64, LinkError> {
    // Rust's parser also takes "inf" and "NaN"; a link's numbers are plain.
    let plain = !value.is_empty()
        && value
            .bytes()
            .all(|b| b.is_ascii_digit() || b"-.".contains(&b));
    match value.parse::<f64>() {
        // Beyond f32's range the value would become infinite on the GPU (a
        // camera angle of 1e39 put NaN into the eye position). Taken as the
        // link writes it: with more digits a region could hold a vertex that
        // its own link, rounded, puts on the boundary.
        Ok(v) if plain && v.abs() <= f32::MAX as f64 => {
            Ok(short(v).parse().expect("short writes a plain decimal"))
        }
        Ok(v) if plain && v.is_finite() => Err(bad(key, format!("{} is too large", clip(value)))),
        _ => Err(bad(key, format!("\"{}\" is not a number", clip(value)))),
    }
}

/// A chart coordinate of a boundary point: a number within ±[`MAX_COORDINATE`].
fn coordinate(value: &str) -> Result<f64, LinkError> {
    let v = number("pts", value)?;
    if v.abs() > MAX_COORDINATE {
        return Err(bad("pts", format!("{} is out of range", clip(value))));
    }
    Ok(v)
}

/// The boundary: chart points `s,t`, or points in space `x,y,z` (on a
/// mesh, in its file's units); all of one kind.
fn points(value: &str) -> Result<SpecBoundary, LinkError> {
    let items: Vec<&str> = value.split(';').filter(|p| !p.is_empty()).collect();
    if items.len() > MAX_POINTS {
        return Err(bad(
            "pts",
            format!("{} points; at most {MAX_POINTS}", items.len()),
        ));
    }
    let in_space = items.first().is_some_and(|i| i.split(',').count() == 3);
    if in_space {
        items
            .iter()
            .map(|item| match item.split(',').collect::<Vec<_>>()[..] {
                [x, y, z] => Ok(DVec3::new(coordinate(x)?, coordinate(y)?, coordinate(z)?)),
                _ => Err(bad(
                    "pts",
                    format!("\"{}\" is not x,y,z like the first point", clip(item)),
                )),
            })
            .collect::<Result<_, _>>()
            .map(SpecBoundary::Near)
    } else {
        items
            .iter()
            .map(|item| match item.split(',').collect::<Vec<_>>()[..] {
                [s, t] => Ok(DVec2::new(coordinate(s)?, coordinate(t)?)),
                _ => Err(bad("pts", format!("\"{}\" is not s,t", clip(item)))),
            })
            .collect::<Result<_, _>>()
            .map(SpecBoundary::Chart)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Settings;

    #[test]
    fn a_scene_round_trips() {
        let scene = SceneSpec {
            preset: None,
            surface: Some("dome".into()),
            resolution: Some(96),
            boundary: SpecBoundary::Chart(vec![
                DVec2::new(0.25, 0.3),
                DVec2::new(0.75, -1.5e-3),
                DVec2::new(0.5, 0.8),
            ]),
            closed: true,
            material: [Some(20000.0), Some(0.6), Some(0.15)],
            force: ForceSpec::Along {
                q: Some(-120.0),
                direction: Some(ForceDirection::Normal),
            },
            camera: Some([-0.5, 0.62, 1.25]),
            views: Some(vec!["mapping", "colours"]),
            settings: Settings {
                model: crate::scene::Model::Exact,
                map: crate::scene::MapChoice::Harmonic,
                mirror: Some(crate::geometry::mirror::Axis::X),
                ..Settings::default()
            },
            load: Vec::new(),
        };
        let hash = scene.to_link();
        assert_eq!(
            hash,
            "surface=dome&res=96&pts=0.25,0.3;0.75,-0.0015;0.5,0.8&closed=1&E=20000&nu=0.6&h=0.15&q=-120&dir=normal&cam=-0.5,0.62,1.25&views=mapping,colours&model=exact&map=harmonic&mirror=x"
        );
        assert_eq!(SceneSpec::from_link(&hash), Ok((scene, vec![])));
    }

    #[test]
    fn unknown_keys_and_views_are_ignored_with_a_warning() {
        let (scene, warnings) =
            SceneSpec::from_link("q=50&colour=red&views=mapping,sparkles").unwrap();
        assert_eq!(
            scene.force,
            ForceSpec::Along {
                q: Some(50.0),
                direction: None
            }
        );
        assert_eq!(scene.views, Some(vec!["mapping"]));
        assert_eq!(warnings.len(), 2);
        assert!(warnings[0].contains("\"colour\"") && warnings[1].contains("\"sparkles\""));
    }

    #[test]
    fn bad_links_are_refused_whole() {
        let refused = |hash: &str, says: &str| {
            let err = SceneSpec::from_link(hash).unwrap_err();
            assert!(err.to_string().contains(says), "{hash}: {err}");
        };
        refused("E=abc", "bad E");
        refused("E=NaN", "bad E");
        refused("nu=inf", "bad nu");
        refused("E=1&E=2", "twice");
        refused("q=1&pts=1,2;1,2,3", "is not s,t");
        refused("q=1&pts=1,2,3;1,2", "is not x,y,z like the first point");
        refused("q=1&pts=1,2,3,4", "is not s,t");
        refused("closed=1&pts=0,0;1,0", "at least 3 points");
        refused("res=5000", "outside 1 to 1024");
        refused("cam=0,0,-1", "zoom must be positive");
        refused("dir=sideways", "x, y, z or normal");
        refused("surface=<script>", "unexpected character");
        refused("preset", "key=value");
        refused(&"q=1&".repeat(5000), "too long");
        let many: Vec<String> = (0..300).map(|i| format!("{i},0")).collect();
        refused(&format!("pts={}", many.join(";")), "at most 256");
        refused("pts=0,0;1e7,0;0,1", "bad pts");
        refused("pts=0,0;10000000,0;0,1", "out of range");
        refused(
            "model=real",
            "bad model: unknown model \"real\"; choose one of paper, size-aware, exact",
        );
        refused("map=conformal", "choose one of auto, radial, harmonic");
        refused("mirror=w", "bad mirror");
    }

    #[test]
    fn a_number_beyond_single_precision_is_refused_with_its_key() {
        // 1 followed by 39 zeros: finite as f64, infinite as f32.
        let yaw = format!("1{}", "0".repeat(39));
        let err = SceneSpec::from_link(&format!("cam={yaw},0,1")).unwrap_err();
        assert!(
            err.to_string().contains("bad cam") && err.to_string().contains("too large"),
            "{err}"
        );
        let err = SceneSpec::from_link(&format!("q={yaw}")).unwrap_err();
        assert!(err.to_string().contains("bad q"), "{err}");
        // A large but representable angle is accepted (and wrapped by the camera).
        let (spec, _) = SceneSpec::from_link("cam=100000000,0.5,1").unwrap();
        assert_eq!(spec.camera, Some([1e8, 0.5, 1.0]));
    }

    #[test]
    fn the_longest_link_a_spec_makes_is_read_back() {
        // 15 characters, the most a coordinate takes.
        let wide = -0.000_001_234_567_8;
        let scene = SceneSpec {
            preset: Some("a".repeat(32)),
            surface: Some("b".repeat(32)),
            resolution: Some(1024),
            boundary: SpecBoundary::Chart(vec![DVec2::splat(wide); MAX_POINTS]),
            closed: true,
            material: [Some(-(f32::MAX as f64)); 3],
            force: ForceSpec::Along {
                q: Some(-(f32::MAX as f64)),
                direction: Some(ForceDirection::Normal),
            },
            camera: Some([-(f32::MAX as f64), -(f32::MAX as f64), f32::MAX as f64]),
            views: Some(VIEWS.to_vec()),
            settings: Settings {
                model: crate::scene::Model::SizeAware,
                map: crate::scene::MapChoice::Harmonic,
                mirror: Some(crate::geometry::mirror::Axis::X),
                ..Settings::default()
            },
            load: vec![
                crate::plate::Dab {
                    at: DVec3::splat(wide),
                    radius: -wide,
                    amount: wide,
                };
                MAX_DABS
            ],
        };
        let link = scene.to_link();
        assert_eq!(link.len(), 13_761);
        assert!(link.len() < MAX_LENGTH);
        let (back, warnings) = SceneSpec::from_link(&link).unwrap();
        assert!(warnings.is_empty());
        assert_eq!(back.to_link(), link);
    }

    #[test]
    fn more_digits_than_a_link_writes_are_rounded_to_its_seven() {
        // Found by fuzzing: at 12 quads per side the vertex (1, 0.5) lies
        // 5.5e-8 inside this triangle, and on the edge of the one its own
        // link (1.00000011 rounded to 1) gave, which then had no vertex.
        let (spec, _) = SceneSpec::from_link("pts=0,0;1,0;1.00000011,1&closed=1").unwrap();
        assert_eq!(
            spec.boundary,
            SpecBoundary::Chart(vec![DVec2::ZERO, DVec2::X, DVec2::ONE])
        );
        let (spec, _) = SceneSpec::from_link("E=12345.678&cam=0.12345678,0,1").unwrap();
        assert_eq!(spec.material[0], Some(12345.68));
        assert_eq!(spec.camera, Some([0.1234568, 0.0, 1.0]));
    }

    #[test]
    fn numbers_are_short_and_exact_enough() {
        assert_eq!(short(10000.0), "10000");
        assert_eq!(short(0.3), "0.3");
        assert_eq!(short(1.70625), "1.70625");
        assert_eq!(short(-0.000123456789), "-0.0001234568");
        assert_eq!(short(-0.0), "0");
        assert_eq!(short(std::f64::consts::PI), "3.141593");
    }
}
