//! The renderer natively, offscreen (wgpu's GL backend over EGL, or Vulkan,
//! on the CPU where there is no GPU): real pixels of a deformed region.
#![cfg(not(target_arch = "wasm32"))]

use glam::{Vec2, Vec3};
use plate_sculpt::geometry::camera::OrbitCamera;
use plate_sculpt::geometry::surfaces::BuiltinSurface;
use plate_sculpt::plate::Amplitude;
use plate_sculpt::render::{Gpu, Offscreen, View};
use plate_sculpt::scene::Scene;
use plate_sculpt::session::draw;

const SIZE: (u32, u32) = (320, 240);

fn pixel(image: &[u8], x: u32, y: u32) -> [u8; 3] {
    let i = ((y * SIZE.0 + x) * 4) as usize;
    [image[i], image[i + 1], image[i + 2]]
}

#[test]
fn a_deformed_region_shows_up_in_the_pixels() {
    let gpu = pollster::block_on(Gpu::headless())
        .expect("an offscreen adapter (GL over EGL, or Vulkan) is available");
    let mut scene = Scene::new(BuiltinSurface::Plane, 96);
    for p in [
        Vec3::new(-2.0, -1.5, 0.0),
        Vec3::new(2.0, -1.5, 0.0),
        Vec3::new(0.0, 2.0, 0.0),
    ] {
        scene.add_point_near(p).unwrap();
    }
    scene.close().unwrap();
    let mut target = Offscreen::new(&gpu, SIZE.0, SIZE.1);
    target
        .renderer
        .set_mesh(scene.mesh(), glam::Vec2::splat(0.5));
    target
        .renderer
        .set_weights(scene.region().unwrap().weights().samples());
    target
        .renderer
        .set_overlay(draw::overlay(&scene, draw::OverlayOptions::default()).instances());
    let camera = OrbitCamera::framing(Vec3::new(-3.0, -3.0, 0.0), Vec3::new(3.0, 3.0, 0.0));
    let view = View::from_camera(&camera, Vec2::new(SIZE.0 as f32, SIZE.1 as f32), 1.0);

    target
        .renderer
        .set_amplitude(Amplitude::Fixed(glam::DVec3::ZERO));
    let flat = target.render(&view).unwrap();
    target.renderer.set_amplitude(scene.amplitude());
    let bulged = target.render(&view).unwrap();

    // The corners show the background, unchanged by the deformation.
    for (x, y) in [
        (0, 0),
        (SIZE.0 - 1, 0),
        (0, SIZE.1 - 1),
        (SIZE.0 - 1, SIZE.1 - 1),
    ] {
        assert_eq!(pixel(&flat, x, y), pixel(&bulged, x, y));
        assert_eq!(
            pixel(&flat, x, y),
            [231, 235, 240],
            "background at ({x}, {y})"
        );
    }
    // The region is tinted orange (red well above blue) where it lies.
    let centre = camera
        .project(
            scene.region().unwrap().centre().as_vec3(),
            Vec2::new(SIZE.0 as f32, SIZE.1 as f32),
        )
        .unwrap();
    let [r, _, b] = pixel(&flat, centre.x as u32, centre.y as u32);
    assert!(
        r as i32 - b as i32 > 60,
        "region tint at {centre}: {:?}",
        pixel(&flat, centre.x as u32, centre.y as u32)
    );
    // The bulge changes many pixels.
    let changed = flat
        .chunks(4)
        .zip(bulged.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 2000, "only {changed} pixels changed");
}
