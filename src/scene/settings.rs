//! The scene's settings: what a visitor chooses beside the plate — the
//! model shown, the disk map asked for, the mirror, the colour map's view,
//! whether the exact plate is solved to compare, the solve mesh's size and
//! how small mesh regions are refined — each as its own type, and all of
//! them together as [`Settings`], the one list that a scene holds and a
//! [`crate::scene::SceneSpec`] carries.

use crate::geometry::mirror::Axis;
use crate::names::UnknownName;
use crate::plate::{Edge, InPlane};
use crate::solve::job::DEFAULT_SOLVE_VERTICES;

/// The settings of a scene, all together. Every scene starts with
/// [`Settings::default`]: a built-in surface, a mesh file and every figure
/// of the paper alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The model shown and applied.
    pub model: Model,
    /// The disk map asked for.
    pub map: MapChoice,
    /// The mirror plane, if the mirror is on.
    pub mirror: Option<Axis>,
    /// What the colour map shows.
    pub shading: Shading,
    /// Also solve the exact plate when another model is shown (to compare).
    pub compare: bool,
    /// Vertices of a chart region's solve mesh.
    pub solve_vertices: u32,
    /// How small regions on a mesh are refined.
    pub refine: Refine,
    /// How the region's edge holds the plate: clamped or simply supported
    /// (every model: the closed forms and the solves).
    pub edge: Edge,
    /// How the edge holds the plate in its own plane (the large-deflection
    /// model's membrane; the others have none).
    pub in_plane: InPlane,
    /// How the pointer draws a boundary or paints the load (the shells'
    /// input; the scene itself does not use it).
    pub tool: Tool,
    /// The load brush's radius, in the scene's units (a dab's size:
    /// [`crate::scene::Scene::paint_load`]).
    pub brush_radius: f64,
}

/// The load brush's radius when nobody says: a fifth of a unit-sized
/// region's width, about what a finger covers on the built-in surfaces.
pub const DEFAULT_BRUSH_RADIUS: f64 = 0.4;

impl Default for Settings {
    fn default() -> Self {
        Settings {
            model: Model::default(),
            map: MapChoice::default(),
            mirror: None,
            shading: Shading::default(),
            compare: false,
            solve_vertices: DEFAULT_SOLVE_VERTICES,
            refine: Refine::default(),
            edge: Edge::default(),
            in_plane: InPlane::default(),
            tool: Tool::default(),
            brush_radius: DEFAULT_BRUSH_RADIUS,
        }
    }
}

/// How the pointer draws a boundary, or paints the load.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tool {
    /// A click places a point.
    #[default]
    Points,
    /// Press and draw round the region in one stroke; it closes on release.
    Lasso,
    /// Press at the centre and drag out the radius (built-in surfaces).
    Circle,
    /// Brush over a closed region to add pressure (with Alt, take it
    /// away): the exact and the large-deflection plates answer it.
    Load,
}

impl Tool {
    /// Every tool, in menu order.
    pub const ALL: [Tool; 4] = [Tool::Points, Tool::Lasso, Tool::Circle, Tool::Load];

    /// "points", "lasso", "circle" or "load".
    pub fn name(self) -> &'static str {
        match self {
            Tool::Points => "points",
            Tool::Lasso => "lasso",
            Tool::Circle => "circle",
            Tool::Load => "load",
        }
    }
}

impl std::str::FromStr for Tool {
    type Err = UnknownName;

    /// The tool with this [`Tool::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("tool", name, &Self::ALL, Self::name)
    }
}

/// Which deformation is shown (and applied).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Model {
    /// The paper's closed form through the disk map: m (ρ² − 1)².
    #[default]
    Paper,
    /// The paper's shape scaled to the region's size: m R⁴ (ρ² − 1)².
    SizeAware,
    /// The linear (small-deflection) plate solved on the region itself.
    Exact,
    /// The plate solved on the region with its membrane stretching (von
    /// Kármán; Marguerre on a curved surface): what a plate does once its
    /// deflection is more than a fraction of its thickness.
    Large,
}

impl Model {
    /// Every model, in menu order.
    pub const ALL: [Model; 4] = [Model::Paper, Model::SizeAware, Model::Exact, Model::Large];

    /// "paper", "size-aware", "exact" or "large".
    pub fn name(self) -> &'static str {
        match self {
            Model::Paper => "paper",
            Model::SizeAware => "size-aware",
            Model::Exact => "exact",
            Model::Large => "large",
        }
    }

    /// True for the models whose shape is solved on the region (not a
    /// closed form through the disk map).
    pub fn is_solved(self) -> bool {
        matches!(self, Model::Exact | Model::Large)
    }
}

impl std::str::FromStr for Model {
    type Err = UnknownName;

    /// The model with this [`Model::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("model", name, &Self::ALL, Self::name)
    }
}

/// Which disk map a region is asked to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapChoice {
    /// The paper's rays from the centre; refused where the region is not
    /// star-shaped from it.
    Radial,
    /// The harmonic map on the region's triangulation, any simple region.
    Harmonic,
    /// Radial where the region is star-shaped from its centre, else harmonic.
    #[default]
    Auto,
}

impl MapChoice {
    /// Every choice, in menu order.
    pub const ALL: [MapChoice; 3] = [MapChoice::Auto, MapChoice::Radial, MapChoice::Harmonic];

    /// "radial", "harmonic" or "auto".
    pub fn name(self) -> &'static str {
        match self {
            MapChoice::Radial => "radial",
            MapChoice::Harmonic => "harmonic",
            MapChoice::Auto => "auto",
        }
    }
}

impl std::str::FromStr for MapChoice {
    type Err = UnknownName;

    /// The choice with this [`MapChoice::name`].
    fn from_str(name: &str) -> Result<Self, UnknownName> {
        crate::names::lookup("disk map", name, &Self::ALL, Self::name)
    }
}

/// The map a part ended up with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapKind {
    /// The paper's radial map.
    Radial,
    /// The harmonic map.
    Harmonic,
}

impl MapKind {
    /// "radial" or "harmonic".
    pub fn name(self) -> &'static str {
        match self {
            MapKind::Radial => "radial",
            MapKind::Harmonic => "harmonic",
        }
    }
}

/// What the colour map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shading {
    /// The displacement of the model shown, over its largest.
    #[default]
    Displacement,
    /// |w_paper − w_exact| over the exact plate's largest w: how far the
    /// paper's surface is from the real plate's (once solved).
    Difference,
    /// The largest principal bending stress 6 |M| / h² over its largest:
    /// the large plate's where it is shown, else the linear plate's (once
    /// solved).
    Stress,
}

impl Shading {
    /// Every shading, in the order the page lists them.
    pub const ALL: [Shading; 3] = [Shading::Displacement, Shading::Difference, Shading::Stress];

    /// "displacement", "difference" or "stress".
    pub fn name(self) -> &'static str {
        match self {
            Shading::Displacement => "displacement",
            Shading::Difference => "difference",
            Shading::Stress => "stress",
        }
    }

    /// The shading named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Whether it needs the linear plate solved whatever model is shown.
    pub fn needs_exact(self) -> bool {
        self != Shading::Displacement
    }
}

/// How small regions on a mesh are refined before they deform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Refine {
    /// To [`Refine::AUTO_VERTICES`] where a region holds fewer.
    #[default]
    Auto,
    /// Never.
    Off,
    /// To this many vertices where a region holds fewer.
    Vertices(usize),
}

impl Refine {
    /// The vertices "auto" refines a region to: enough for a bulge that
    /// looks smooth at the page's size (about 40 vertices across).
    pub const AUTO_VERTICES: usize = 1500;

    /// The most vertices a region may be refined to.
    pub const MAX_VERTICES: usize = 1_000_000;

    /// The vertex count a region is refined to, if any.
    pub fn target(self) -> Option<usize> {
        match self {
            Refine::Auto => Some(Self::AUTO_VERTICES),
            Refine::Off => None,
            Refine::Vertices(n) => Some(n),
        }
    }

    /// "auto", "off" or the count.
    pub fn name(self) -> String {
        match self {
            Refine::Auto => "auto".into(),
            Refine::Off => "off".into(),
            Refine::Vertices(n) => n.to_string(),
        }
    }
}

impl std::str::FromStr for Refine {
    type Err = UnknownName;

    /// "auto", "off" or a vertex count from 1 to a million.
    fn from_str(text: &str) -> Result<Self, UnknownName> {
        match text {
            "auto" => Ok(Refine::Auto),
            "off" => Ok(Refine::Off),
            n => match n.parse::<usize>() {
                Ok(n) if (1..=Self::MAX_VERTICES).contains(&n) => Ok(Refine::Vertices(n)),
                _ => Err(UnknownName::new(
                    "refinement",
                    text,
                    ["auto", "off", "a vertex count"],
                )),
            },
        }
    }
}

/// Where the scene's solves run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveMode {
    /// At once, in the edit that needs them (a build with the solver).
    Inline,
    /// Elsewhere: [`crate::scene::Scene::jobs`] says what to run,
    /// [`crate::scene::Scene::finish`] takes
    /// the answer.
    Deferred,
}

impl Default for SolveMode {
    fn default() -> Self {
        if cfg!(feature = "solver") {
            SolveMode::Inline
        } else {
            SolveMode::Deferred
        }
    }
}
