//! The shells' rules, tested natively: what a click does, links in and
//! out, what is refused and what is kept.

use super::*;
use crate::geometry::mirror::Axis;
use crate::plate::Load;
use crate::session::stroke;
use glam::{DVec3, Vec3};

fn viewport() -> Viewport {
    Viewport::new(800.0, 600.0, 1.0)
}

/// The canvas pixel of the plane's chart point (s, t).
fn pixel(session: &Session, s: f32, t: f32) -> Vec2 {
    session.project(Vec3::new(s, t, 0.0)).unwrap()
}

fn triangle(session: &mut Session) {
    for (s, t) in [(-2.0, -1.5), (2.0, -1.5), (0.0, 2.0)] {
        let at = pixel(session, s, t);
        assert_eq!(session.click(at), Ok(Click::Added));
    }
}

#[test]
fn a_click_on_the_first_point_closes_the_boundary() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    triangle(&mut session);
    let first = pixel(&session, -2.0, -1.5) + Vec2::new(CLOSE_RADIUS - 1.0, 0.0);
    assert_eq!(session.click(first), Ok(Click::Closed));
    let r = session.readouts();
    assert!((r.amplitude.z - 1.70625).abs() < 1e-9 && r.region_vertices > 100);
    // A click after closing starts a new boundary.
    let inside = pixel(&session, 0.0, 0.0);
    assert_eq!(session.click(inside), Ok(Click::Added));
    assert!(session.scene().region().is_none());
    assert_eq!(session.click(Vec2::new(1.0, 1.0)), Ok(Click::Missed));
    assert_eq!(session.click(Vec2::NAN), Err(SessionError::BadPixel));
}

#[test]
fn edits_say_what_the_renderer_must_upload() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    assert!(session.take_changes().everything);
    session.set_force(50.0, ForceDirection::Z).unwrap();
    let changes = session.take_changes();
    assert!(changes.amplitude && !changes.weights && !changes.everything);
    triangle(&mut session);
    session.take_changes();
    session.close().unwrap();
    assert!(session.take_changes().weights);
    session.apply().unwrap();
    let changes = session.take_changes();
    assert!(changes.vertices.is_some() && changes.weights && changes.overlay);
    assert_eq!(session.take_changes(), Changes::default());
}

#[test]
fn a_zero_force_keeps_its_direction() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session.set_force(0.0, ForceDirection::Y).unwrap();
    assert_eq!(session.plate().direction, ForceDirection::Y);
    assert_eq!(session.plate().q, 0.0);
    assert_eq!(session.scene().load(), Load::Fixed(DVec3::ZERO));
}

#[test]
fn refused_edits_keep_the_session() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    triangle(&mut session);
    session.close().unwrap();
    let before = session.readouts();
    assert!(matches!(
        session.set_material(10000.0, 1.0, 0.1),
        Err(SessionError::Plate(_))
    ));
    let err = session.set_surface("teapot", None).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("unknown surface \"teapot\"; choose one of plane")
    );
    assert!(session.set_surface("dome", Some(5000)).is_err());
    assert!(session.import_mesh(b"solid nothing", "broken.stl").is_err());
    assert!(
        session
            .export_mesh("3mf")
            .unwrap_err()
            .to_string()
            .contains("choose one of obj, stl, ply, glb")
    );
    assert_eq!(session.readouts(), before);
}

#[test]
fn a_link_round_trips_the_scene() {
    let mut session = Session::new(BuiltinSurface::Dome, viewport());
    for (s, t) in [(0.3, 0.3), (0.7, 0.3), (0.5, 0.7)] {
        session
            .scene
            .add_chart_point(glam::DVec2::new(s, t))
            .unwrap();
    }
    session.close().unwrap();
    session.set_force(-60.0, ForceDirection::Normal).unwrap();
    session.orbit(40.0, -20.0);
    let hash = session.share_state("profile,colours,sparkles");
    assert!(
        hash.starts_with("surface=dome&pts=0.3,0.3;0.7,0.3;0.5,0.7&closed=1&E=10000"),
        "{hash}"
    );
    assert!(hash.ends_with("&views=profile,colours"), "{hash}");
    let mut other = Session::new(BuiltinSurface::Plane, viewport());
    let outcome = other.load_state(&hash).unwrap();
    assert_eq!(outcome.views, Some(vec!["profile", "colours"]));
    assert!(outcome.warnings.is_empty());
    assert_eq!(other.readouts(), session.readouts());
    assert_eq!(other.plate(), session.plate());
    assert!((other.camera().yaw - session.camera().yaw).abs() < 1e-5);
    assert_eq!(other.share_state("profile,colours"), hash);
}

#[test]
fn the_page_link_carries_every_choice_the_table_gives_a_link_key() {
    use crate::scene::controls::{Kind, SETTINGS};
    // Each choice setting set away from its default, one at a time: the
    // page's link names it and opens a session with the same setting.
    for setting in SETTINGS {
        let (Some(key), Kind::Choice(choices)) = (setting.link, setting.kind) else {
            continue;
        };
        let mut carried = 0;
        for value in choices.iter().filter(|v| **v != setting.default) {
            let mut session = Session::new(BuiltinSurface::Plane, viewport());
            triangle(&mut session);
            // The scene may refuse a value here (the plane's own mirror plane).
            if session.set_setting(setting.key, value).is_err() {
                continue;
            }
            carried += 1;
            let hash = session.share_state("");
            assert!(
                hash.contains(&format!("{key}={value}")),
                "{}={value}: {hash}",
                setting.key
            );
            let mut other = Session::new(BuiltinSurface::Dome, viewport());
            other.load_state(&hash).unwrap();
            assert_eq!(other.setting(setting.key).unwrap(), *value, "{hash}");
        }
        assert!(
            carried > 0,
            "{}: no value other than the default was taken",
            setting.key
        );
    }
}

#[test]
fn a_bad_link_says_why_in_the_links_terms_and_keeps_the_scene() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    let before = session.share_state("");
    let said =
        |session: &mut Session, hash: &str| session.load_state(hash).unwrap_err().to_string();
    assert_eq!(
        said(&mut session, "preset=fig99"),
        "the link names an unknown figure \"fig99\""
    );
    assert!(said(&mut session, "nu=1").starts_with("the link's plate: Poisson's ratio"));
    assert!(said(&mut session, "pts=0,0;1,0;2,0&closed=1").starts_with("the link's boundary:"));
    assert!(said(&mut session, "E=1e-30&q=1").contains("bad E"));
    let huge = format!("cam=1{},0,1", "0".repeat(39));
    assert!(said(&mut session, &huge).contains("bad cam"));
    assert_eq!(session.share_state(""), before);
}

#[test]
fn a_huge_but_finite_camera_angle_still_gives_a_view() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session
        .load_state("cam=300000000000000000000000000000000000,0.5,1")
        .unwrap();
    let view = session.view();
    assert!(view.view_projection.is_finite() && view.eye.is_finite());
    assert!(session.camera().yaw.abs() <= std::f32::consts::PI);
}

#[test]
fn a_figure_shows_its_own_parameters_and_direction() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session.load_preset("fig6b").unwrap();
    let plate = session.plate();
    assert_eq!(plate.direction, ForceDirection::Y);
    assert_eq!(plate.q, -40.0);
    assert!(session.share_state("").starts_with("preset=fig6b&"));
    let err = session.load_preset("fig9").unwrap_err().to_string();
    assert!(
        err.starts_with("unknown preset \"fig9\"; choose one of fig3, fig4a"),
        "{err}"
    );
    // A new surface is no longer the figure.
    session.set_surface("torus", Some(32)).unwrap();
    assert!(session.share_state("").starts_with("surface=torus&"));
}

#[test]
fn the_teaching_data_follows_the_boundary() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    assert!(session.mapping_view().is_err());
    triangle(&mut session);
    let open = session.mapping_view().unwrap().boundary.len();
    assert_eq!(
        open, 4,
        "drawn before closing, closed back to the first point"
    );
    session.close().unwrap();
    let profile = session.profile().unwrap();
    assert!(profile.weight.iter().cloned().fold(0.0, f64::max) > 0.9);
    let clamped = session.mapping_view().unwrap().disk_profile.clone();
    assert_eq!(clamped[0], 1.0);
    // A simply supported edge: the profile is the paper's simply supported
    // shape, (5 + μ)/(1 + μ) at the centre, and the inset's disk shading
    // keeps a slope at the rim where the clamped one has none.
    session.set_setting("edge", "simply-supported").unwrap();
    let peak = session
        .profile()
        .unwrap()
        .weight
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    let mu = session.scene().material().poisson_ratio();
    assert!(
        (peak - (5.0 + mu) / (1.0 + mu)).abs() < 0.02 * peak,
        "peak {peak}"
    );
    let supported = &session.mapping_view().unwrap().disk_profile;
    let n = supported.len();
    assert_eq!(supported[0], 1.0);
    assert!(
        supported[n - 2] > 5.0 * clamped[n - 2],
        "{} against {}",
        supported[n - 2],
        clamped[n - 2]
    );
}

#[test]
fn the_viewport_stays_usable_whatever_the_page_says() {
    let v = Viewport::new(f32::NAN, -5.0, 100.0);
    assert_eq!(v.css, Vec2::ONE);
    assert_eq!(v.pixel_ratio, 4.0);
    assert_eq!(Viewport::new(300.0, 200.0, 2.0).device_pixels(), (600, 400));
}

/// The U from the plane's chart: not star-shaped from its centroid.
#[cfg(feature = "solver")]
const U: [(f64, f64); 8] = [
    (-1.5, -1.5),
    (1.5, -1.5),
    (1.5, 1.5),
    (0.5, 1.5),
    (0.5, -0.5),
    (-0.5, -0.5),
    (-0.5, 1.5),
    (-1.5, 1.5),
];

#[cfg(feature = "solver")]
#[test]
fn a_deferred_solve_goes_out_as_bytes_and_comes_back() {
    use crate::solve::{RegionJob, run::run};
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session.set_solve_mode(crate::scene::SolveMode::Deferred);
    for (s, t) in U {
        session
            .scene
            .add_chart_point(glam::DVec2::new(s, t))
            .unwrap();
    }
    session.close().unwrap();
    let r = session.readouts();
    assert!(
        r.solving && r.region_vertices == 0,
        "nothing moves until the map is solved"
    );
    assert!(session.mapping_view().unwrap_err().contains("being solved"));
    let jobs = session.jobs();
    assert_eq!(jobs.len(), 1);
    // The shell's cheap question names the same job, and builds the same bytes.
    let key = (jobs[0].generation, jobs[0].part);
    assert_eq!(session.job_keys(), vec![key]);
    assert_eq!(session.job_bytes(key.0, key.1), Some(jobs[0].bytes.clone()));
    assert_eq!(
        session.job_bytes(key.0 + 1, key.1),
        None,
        "not another region's"
    );
    let job = RegionJob::decode(&jobs[0].bytes).unwrap();
    assert!(job.harmonic && !job.exact);
    let answer = run(&job, None, &mut |_| true).unwrap();
    session.take_changes();
    assert_eq!(session.finish_solve(&answer.encode()), Ok(true));
    assert!(session.take_changes().weights);
    let r = session.readouts();
    assert!(
        !r.solving && r.region_vertices > 500,
        "{}",
        r.region_vertices
    );
    assert_eq!(r.map, Some(crate::scene::MapKind::Harmonic));
    let view = session.mapping_view().unwrap();
    assert_eq!(view.map, "harmonic");
    assert!(!view.ray_curves.is_empty() && view.creases.is_empty());
    // An answer for an older boundary changes nothing.
    assert!(session.job_keys().is_empty(), "nothing left to solve");
    session.close().unwrap();
    assert_eq!(session.finish_solve(&answer.encode()), Ok(false));
    assert!(session.readouts().solving);

    // The exact model asks for the plate; its readouts come with it.
    session.set_model("exact").unwrap();
    let job = RegionJob::decode(&session.jobs()[0].bytes).unwrap();
    assert!(job.harmonic && job.exact);
    session
        .finish_solve(&run(&job, None, &mut |_| true).unwrap().encode())
        .unwrap();
    let r = session.readouts();
    assert!(!r.solving);
    let exact = r.exact.unwrap();
    assert!(exact.weight_max > 0.0 && exact.ratio > 1.0, "{exact:?}");
    assert!(
        session.profile().unwrap().exact.is_some(),
        "the profile draws both curves"
    );
}

#[test]
fn a_radial_region_shows_its_creases_and_a_mirror_doubles_it() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    triangle(&mut session);
    session.close().unwrap();
    let view = session.mapping_view().unwrap();
    assert_eq!(view.map, "radial");
    assert_eq!(
        view.creases.len(),
        3,
        "every corner of the triangle creases the surface"
    );
    let single = session.readouts().region_vertices;
    // The triangle straddles x = 0: its mirror image overlaps it.
    let err = session.set_mirror(Some("x")).unwrap_err();
    assert!(err.to_string().contains("overlap"), "{err}");
    assert_eq!(
        session.scene().mirror(),
        None,
        "a refused mirror changes nothing"
    );
    assert_eq!(session.readouts().region_vertices, single);
    session.clear_boundary();
    for (s, t) in [(0.8, -1.0), (2.4, -1.0), (2.4, 1.0), (0.8, 1.0)] {
        session
            .scene
            .add_chart_point(glam::DVec2::new(s, t))
            .unwrap();
    }
    session.set_mirror(Some("")).unwrap();
    assert_eq!(session.scene().mirror(), Some(Axis::X));
    session.close().unwrap();
    let r = session.readouts();
    assert_eq!(r.regions.len(), 2);
    assert_eq!(r.regions[0], r.regions[1]);
    // One apply moves both, one undo takes both back.
    let flat = session.scene().mesh().positions().to_vec();
    session.apply().unwrap();
    assert_eq!(session.scene().undo_depth(), 1);
    assert!(session.undo());
    assert_eq!(session.scene().mesh().positions(), &flat[..]);
    assert!(session.share_state("").ends_with("&mirror=x"));
}

#[test]
fn a_mirrored_fixed_force_moves_the_image_the_mirror_way() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session.set_force(100.0, ForceDirection::X).unwrap();
    session.set_mirror(Some("x")).unwrap();
    for (s, t) in [(0.8, -1.0), (2.4, -1.0), (2.4, 1.0), (0.8, 1.0)] {
        session
            .scene
            .add_chart_point(glam::DVec2::new(s, t))
            .unwrap();
    }
    session.close().unwrap();
    let moved: Vec<(Vec3, Vec3)> = session
        .scene()
        .mesh()
        .positions()
        .iter()
        .copied()
        .zip(session.scene().deformed_positions())
        .filter(|(a, b)| a != b)
        .collect();
    assert!(
        moved.iter().any(|(a, b)| a.x > 0.0 && b.x > a.x),
        "the drawn region moves +x"
    );
    assert!(
        moved.iter().any(|(a, b)| a.x < 0.0 && b.x < a.x),
        "its image moves −x"
    );
    assert!(moved.iter().all(|(a, b)| (a.x > 0.0) == (b.x > a.x)));
}

/// A link made on a mesh file carries its boundary in the file's units and
/// opens the same scene on the same file in another session.
#[test]
fn a_link_on_a_mesh_carries_its_boundary_to_the_same_mesh() {
    // The plane, written as an OBJ scaled by 100: its own units are not the view's.
    let mut plane = Session::new(BuiltinSurface::Plane, viewport());
    plane.set_surface("plane", Some(48)).unwrap();
    let obj = String::from_utf8(plane.export_mesh("obj").unwrap()).unwrap();
    let scaled: String = obj
        .lines()
        .map(|line| match line.strip_prefix("v ") {
            Some(xyz) => {
                let v: Vec<f64> = xyz.split_whitespace().map(|c| c.parse().unwrap()).collect();
                format!("v {} {} {}\n", 100.0 * v[0], 100.0 * v[1], 100.0 * v[2])
            }
            None => format!("{line}\n"),
        })
        .collect();
    let open = || {
        let mut session = Session::new(BuiltinSurface::Plane, viewport());
        session.import_mesh(scaled.as_bytes(), "plane.obj").unwrap();
        session
    };
    let mut first = open();
    first
        .load_state("pts=-200,-150,0;200,-150,0;0,200,0&closed=1&q=50")
        .unwrap();
    let a = first.scene().readouts();
    assert!(a.region_vertices > 100, "{} vertices", a.region_vertices);
    let link = first.share_state("");
    assert!(
        link.contains("pts=") && link.contains("closed=1") && !link.contains("surface="),
        "{link}"
    );
    let mut second = open();
    second.load_state(&link).unwrap();
    let b = second.scene().readouts();
    assert_eq!(b.region_vertices, a.region_vertices);
    assert_eq!(b.max_displacement, a.max_displacement);
    assert_eq!(
        second.share_state(""),
        link,
        "and the link reads back the same"
    );
    // On a built-in surface the same link has no mesh to apply to: the
    // plane's chart is not the file's space, and the points are refused.
    assert!(plane.load_state(&link).is_err());
}

/// Pulling the handle: the paper's O follows the pointer along the force's
/// axis (its m is the height), the largest displacement is the height, and
/// below O the force pushes.
#[test]
fn the_handle_follows_the_pointer_along_the_force() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    triangle(&mut session);
    session.close().unwrap();
    let handle = session.handle().unwrap();
    let tip = session.project(handle.tip.as_vec3()).unwrap();
    assert!(session.on_handle(tip + Vec2::new(5.0, -5.0)));
    assert!(!session.on_handle(tip + Vec2::new(30.0, 0.0)));
    let up = tip - Vec2::new(0.0, 40.0);
    session.pull_handle(up).unwrap();
    let pulled = session.handle().unwrap();
    let at = session.project(pulled.tip.as_vec3()).unwrap();
    // (At the pointer's height: the line's image leans a little in perspective.)
    assert!(
        (at.y - up.y).abs() < 0.2 && at.distance(up) < 1.5,
        "the handle is drawn at the pointer: {at} against {up}"
    );
    let r = session.readouts();
    let height = (pulled.tip - pulled.base).dot(pulled.axis);
    assert!(height > handle.tip.z - handle.base.z, "it rose: {height}");
    // The largest displacement is the pointer's height; O's marker rides on
    // m, above it by the share the mesh's nearest vertex misses of w(0) = 1.
    assert!(
        (r.max_displacement - height).abs() < 1e-3 * height,
        "max {} against {height}",
        r.max_displacement
    );
    // Below O: a push, q negative.
    let base = session.project(handle.base.as_vec3()).unwrap();
    session.pull_handle(base + Vec2::new(0.0, 30.0)).unwrap();
    assert!(session.plate().q < 0.0, "q {}", session.plate().q);
    // Seen from straight above, the line is end on: refused, q kept.
    let q = session.plate().q;
    session.look_from("top").unwrap();
    assert!(session.pull_handle(base).is_err());
    assert_eq!(session.plate().q, q);
}

/// The lasso and the circle close regions of the areas drawn: a stroke
/// round a circle of radius 1 on the plane holds the vertices of its area
/// (±5 %), the circle tool the radius asked; a stroke that crosses itself
/// is refused with the clicked points' message and the region before it stays.
#[test]
fn the_lasso_and_the_circle_close_the_regions_drawn() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    let quads = session.scene().sculpted().unwrap().quads() as f64;
    // The plane is 6 across: vertices per unit area.
    let density = (quads / 6.0).powi(2);
    let ring = |session: &Session, c: (f32, f32), r: f32, n: usize| -> Vec<Vec2> {
        (0..=n)
            .map(|k| {
                let t = std::f32::consts::TAU * k as f32 / n as f32;
                pixel(session, c.0 + r * t.cos(), c.1 + r * t.sin())
            })
            .collect()
    };
    let stroke = ring(&session, (0.0, 0.0), 1.0, 200);
    session.lasso(&stroke).unwrap();
    let lassoed = session.readouts().region_vertices as f64;
    let expected = std::f64::consts::PI * density;
    assert!(
        (lassoed / expected - 1.0).abs() < 0.05,
        "lasso: {lassoed} vertices against {expected:.0}"
    );
    assert!(session.scene().points().len() <= stroke::LASSO_POINTS);
    session
        .circle(pixel(&session, 0.5, 0.5), pixel(&session, 1.3, 0.5))
        .unwrap();
    let circled = session.readouts().region_vertices as f64;
    let expected = std::f64::consts::PI * 0.64 * density;
    assert!(
        (circled / expected - 1.0).abs() < 0.05,
        "circle: {circled} vertices against {expected:.0}"
    );
    // A figure of eight crosses itself: refused, the circle stays.
    let eight: Vec<Vec2> = (0..=200)
        .map(|k| {
            let t = std::f32::consts::TAU * k as f32 / 200.0;
            pixel(&session, 1.5 * t.sin(), 0.8 * (2.0 * t).sin())
        })
        .collect();
    let err = session.lasso(&eight).unwrap_err();
    assert!(err.to_string().contains("crosses itself"), "{err}");
    assert_eq!(session.readouts().region_vertices as f64, circled);
}

/// A lasso drawn round a square keeps little more than its corners (not
/// the 48 evenly spaced points it kept before it was simplified), and
/// still closes the square's area (±5 %).
#[test]
fn a_lasso_round_a_square_keeps_its_corners() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    let quads = session.scene().sculpted().unwrap().quads() as f64;
    let density = (quads / 6.0).powi(2);
    let corners = [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let stroke: Vec<Vec2> = (0..=200)
        .map(|k| {
            let side = (k / 50) % 4;
            let f = (k % 50) as f32 / 50.0;
            let (a, b) = (corners[side], corners[(side + 1) % 4]);
            pixel(&session, a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
        })
        .collect();
    session.lasso(&stroke).unwrap();
    let kept = session.scene().points().len();
    // The corners fall between the even samples: one or two points each.
    assert!((4..=12).contains(&kept), "{kept} points kept of a square");
    let region = session.readouts().region_vertices as f64;
    assert!(
        (region / (4.0 * density) - 1.0).abs() < 0.05,
        "{region} vertices against {:.0}",
        4.0 * density
    );
}

/// Opens a built-in surface's own mesh as a file (no chart: the circle is
/// geodesic on it).
fn as_file(surface: &str, resolution: u32) -> Session {
    let mut maker = Session::new(BuiltinSurface::Plane, viewport());
    maker.set_surface(surface, Some(resolution)).unwrap();
    let obj = maker.export_mesh("obj").unwrap();
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session
        .import_mesh(&obj, &format!("{surface}.obj"))
        .unwrap();
    assert!(session.scene().base_surface().is_none());
    session
}

/// Where a canvas pixel meets the session's surface, in space.
fn hit(session: &Session, at: Vec2) -> Vec3 {
    let ray = session.camera.ray_through(at, session.viewport.css);
    crate::geometry::pick::raycast(session.scene().mesh(), &ray)
        .unwrap()
        .position
}

/// On a mesh file the circle tool draws a geodesic circle: on a sphere's
/// mesh the boundary is the edge point's arc from the centre (±2 % on
/// average, each point within half an edge),
/// on a plane's the region holds the vertices of π r² (±5 %); a circle that
/// runs off the mesh is refused and the region before it stays.
#[test]
fn the_circle_on_a_mesh_file_is_geodesic() {
    let mut ball = as_file("sphere", 96);
    let (lo, hi) = ball.scene().mesh().bounds();
    let middle = (lo + hi) / 2.0;
    let radius = (hi.x - lo.x) / 2.0;
    let (c, e) = (Vec2::new(400.0, 300.0), Vec2::new(470.0, 300.0));
    let (pc, pe) = (hit(&ball, c), hit(&ball, e));
    let arc = |p: Vec3| {
        radius
            * ((p - middle)
                .normalize()
                .dot((pc - middle).normalize())
                .clamp(-1.0, 1.0))
            .acos()
    };
    let asked = arc(pe);
    ball.circle(c, e).unwrap();
    let points = ball.scene().points();
    assert!(
        points.len() > stroke::CIRCLE_POINTS * 3 / 4,
        "{} points",
        points.len()
    );
    // A boundary point on a mesh is a vertex: the circle's nearest, so up
    // to half an edge off it; on average the circle.
    let mesh = ball.scene().mesh();
    let edge = mesh
        .triangles()
        .iter()
        .flat_map(|t| (0..3).map(move |i| (t[i], t[(i + 1) % 3])))
        .map(|(a, b)| mesh.positions()[a as usize].distance(mesh.positions()[b as usize]))
        .fold(0.0f32, f32::max);
    let arcs: Vec<f32> = points.iter().map(|p| arc(p.position)).collect();
    for got in &arcs {
        assert!(
            (got - asked).abs() <= edge / 2.0 + 0.01 * asked,
            "a boundary point {got} from the centre, not {asked} (edges up to {edge})"
        );
    }
    let mean = arcs.iter().sum::<f32>() / arcs.len() as f32;
    assert!(
        (mean / asked - 1.0).abs() < 0.02,
        "the boundary is {mean} from the centre on average, not {asked}"
    );
    let mut plane = as_file("plane", 120);
    let (lo, hi) = plane.scene().mesh().bounds();
    let density = plane.scene().mesh().vertex_count() as f32 / ((hi.x - lo.x) * (hi.y - lo.y));
    let (c, e) = (Vec2::new(400.0, 300.0), Vec2::new(480.0, 320.0));
    let r = hit(&plane, c).distance(hit(&plane, e));
    plane.circle(c, e).unwrap();
    let region = plane.readouts().region_vertices as f32;
    let expected = std::f32::consts::PI * r * r * density;
    assert!(
        (region / expected - 1.0).abs() < 0.05,
        "{region} vertices against {expected:.0}"
    );
    // From the middle to the mesh's corner: the circle would run off it.
    let corner = plane.project(hi).unwrap();
    let err = plane.circle(c, corner - Vec2::splat(2.0)).unwrap_err();
    assert!(err.to_string().contains("edge"), "{err}");
    assert_eq!(plane.readouts().region_vertices as f32, region);
}

/// A boundary given whole in space (the notebook widget's `boundary`) closes
/// the same region as the clicked triangle, reads back as it was given,
/// and a refused one (two points, a NaN, a loop that crosses itself)
/// leaves the region before it.
#[test]
fn a_boundary_given_in_space_closes_and_reads_back() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    let given = [
        DVec3::new(-2.0, -1.5, 0.0),
        DVec3::new(2.0, -1.5, 0.0),
        DVec3::new(0.0, 2.0, 0.0),
    ];
    session.set_boundary(&given).unwrap();
    let r = session.readouts();
    assert!(
        (r.amplitude.z - 1.70625).abs() < 1e-9,
        "m {}",
        r.amplitude.z
    );
    let vertices = r.region_vertices;
    let back = session.boundary_points();
    assert_eq!(back.len(), 3);
    for (b, g) in back.iter().zip(&given) {
        assert!(b.distance(*g) < 1e-6, "{b} against {g}");
    }
    let bowtie = [
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
    ];
    for (bad, says) in [
        (&given[..2], "at least 3 points"),
        (
            &[given[0], DVec3::NAN, given[2]][..],
            "point 2 is not three numbers",
        ),
        (&bowtie[..], "crosses itself"),
    ] {
        let err = session.set_boundary(bad).unwrap_err().to_string();
        assert!(err.contains(says), "{err}");
        assert_eq!(session.readouts().region_vertices, vertices);
        assert_eq!(session.boundary_points().len(), 3);
    }
}

#[test]
fn the_brush_paints_where_the_pointer_is_and_its_outline_is_the_radius() {
    let mut session = Session::new(BuiltinSurface::Plane, viewport());
    session.set_setting("model", "exact").unwrap();
    session.set_setting("brush", "0.5").unwrap();
    // Without a region the brush is refused, and nothing is painted.
    let centre = pixel(&session, 0.0, 0.0);
    assert!(matches!(
        session.paint_load(centre, false),
        Err(SessionError::Scene(crate::scene::SceneError::Paint(_)))
    ));
    triangle(&mut session);
    session.close().unwrap();
    assert_eq!(session.paint_load(centre, false), Ok(true));
    assert_eq!(session.paint_load(Vec2::new(1.0, 1.0), false), Ok(false));
    assert_eq!(
        session.paint_load(Vec2::NAN, false),
        Err(SessionError::BadPixel)
    );
    let dabs = session.scene().painted_load().dabs().to_vec();
    assert_eq!(dabs.len(), 1);
    assert!(dabs[0].at.length() < 1e-3 && dabs[0].radius == 0.5);
    // The outline: a closed ring round the pointer, where the circle of
    // the brush's radius on the plane round the painted point is drawn.
    assert!(session.preview_brush(Some(centre)));
    let ring = session.stroke_preview().to_vec();
    assert!(ring.len() > 30 && ring[0].distance(*ring.last().unwrap()) < 1e-4);
    let at = dabs[0].at.as_vec3();
    let circle: Vec<Vec2> = (0..720)
        .map(|k| {
            let t = std::f32::consts::TAU * k as f32 / 720.0;
            pixel(&session, at.x + 0.5 * t.cos(), at.y + 0.5 * t.sin())
        })
        .collect();
    for p in &ring {
        let on_screen = session.project(*p).unwrap();
        let off = circle
            .iter()
            .map(|c| c.distance(on_screen))
            .fold(f32::MAX, f32::min);
        assert!(off < 0.5, "{on_screen} is {off} px off the circle");
    }
    assert!(!session.preview_brush(Some(Vec2::new(1.0, 1.0))));
    assert!(session.stroke_preview().is_empty());
    session.reset_load();
    assert!(session.scene().painted_load().is_uniform());
}
