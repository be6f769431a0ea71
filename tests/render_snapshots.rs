//! Snapshot tests of fixed scenes on the software adapter, and the renderer against the physics.
//!
//! Regenerate the references with `UPDATE_SNAPSHOTS=1 cargo test --test render_snapshots`
//! (on Mesa's lavapipe, Debian package mesa-vulkan-drivers). A failing comparison writes the
//! actual frame and a difference image to target/snapshot-failures/.

use std::path::PathBuf;

use image::RgbaImage;
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams, Vec3};
use orthoglide::render::headless::HeadlessGpu;
use orthoglide::render::{MeshDetail, RendererSettings, SceneRenderer};
use orthoglide::scene::robot::{self, RobotLook};
use orthoglide::scene::{self, OrbitCamera, Scene, SceneOptions, palette};

const SIZE: [u32; 2] = [480, 270];
/// A pixel differs when a channel moves by more than this (8-bit counts).
const CHANNEL_TOLERANCE: u8 = 16;
/// A frame matches when at most this fraction of its pixels differ.
const PIXEL_FRACTION_TOLERANCE: f64 = 0.002;

struct Renderer {
    gpu: HeadlessGpu,
    scene: SceneRenderer,
}

impl Renderer {
    fn new() -> Self {
        let gpu = HeadlessGpu::new().expect("a wgpu adapter (install mesa-vulkan-drivers)");
        let scene = SceneRenderer::new(&gpu.device, RendererSettings::default());
        Self { gpu, scene }
    }

    fn render(&mut self, scene: &Scene, camera: &OrbitCamera) -> RgbaImage {
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.scene.render(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            scene,
            camera,
            SIZE,
        );
        self.gpu.queue.submit([encoder.finish()]);
        let (texture, _) = self.scene.output().unwrap();
        let pixels = self.gpu.read_rgba(texture).unwrap();
        RgbaImage::from_raw(SIZE[0], SIZE[1], pixels).unwrap()
    }
}

fn comparison(from: Vec3, to: Vec3, cases: &[CaseSpec]) -> Comparison {
    let request = MotionRequest {
        from_m: from,
        to_m: to,
        duration_s: 1.0,
        samples: 201,
    };
    Comparison::run(&RobotParams::default(), &request, cases).unwrap()
}

fn paper(cases: &[CaseSpec]) -> Comparison {
    comparison(Vec3::zeros(), Vec3::new(-0.1, 0.07, -0.11), cases)
}

fn scene_at(comparison: &Comparison, time_s: f64) -> Scene {
    scene::comparison_scene(&comparison.params, comparison, time_s, None)
}

/// Fraction of pixels with a channel further apart than the tolerance, and a difference image.
fn difference(actual: &RgbaImage, expected: &RgbaImage) -> (f64, RgbaImage) {
    assert_eq!(actual.dimensions(), expected.dimensions());
    let mut diff = RgbaImage::new(actual.width(), actual.height());
    let mut differing = 0usize;
    for ((a, e), d) in actual
        .pixels()
        .zip(expected.pixels())
        .zip(diff.pixels_mut())
    {
        let gap = (0..4).map(|c| a[c].abs_diff(e[c])).max().unwrap_or(0);
        if gap > CHANNEL_TOLERANCE {
            differing += 1;
            *d = image::Rgba([255, 0, 0, 255]);
        } else {
            *d = image::Rgba([e[0] / 3 + 170, e[1] / 3 + 170, e[2] / 3 + 170, 255]);
        }
    }
    (
        differing as f64 / (actual.width() * actual.height()) as f64,
        diff,
    )
}

fn snapshot_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(format!("{name}.png"))
}

fn matches_snapshot(name: &str, actual: &RgbaImage) -> Result<(), String> {
    let path = snapshot_path(name);
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        actual.save(&path).unwrap();
        return Ok(());
    }
    let expected = image::open(&path)
        .map_err(|err| {
            format!(
                "{}: {err}; regenerate with UPDATE_SNAPSHOTS=1",
                path.display()
            )
        })?
        .to_rgba8();
    let (fraction, diff) = difference(actual, &expected);
    if fraction <= PIXEL_FRACTION_TOLERANCE {
        return Ok(());
    }
    let failures = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("snapshot-failures");
    std::fs::create_dir_all(&failures).unwrap();
    actual
        .save(failures.join(format!("{name}.actual.png")))
        .unwrap();
    diff.save(failures.join(format!("{name}.diff.png")))
        .unwrap();
    Err(format!(
        "{name}: {:.3} % of pixels differ (allowed {:.3} %); see {}",
        fraction * 100.0,
        PIXEL_FRACTION_TOLERANCE * 100.0,
        failures.display()
    ))
}

/// The fixed scenes, each with its reference image.
fn fixed_scenes() -> Vec<(&'static str, Scene)> {
    let home = comparison(Vec3::zeros(), Vec3::zeros(), &CaseSpec::PAPER[1..]);
    let both = paper(&CaseSpec::PAPER);
    let near_singular_pose = Vec3::new(0.0, 0.2, 0.2);
    let near_singular = comparison(
        near_singular_pose,
        near_singular_pose,
        &CaseSpec::PAPER[..1],
    );
    vec![
        ("home", scene_at(&home, 0.0)),
        ("paper_end_pose", scene_at(&both, 1.0)),
        (
            "mid_platform_line_quintic",
            scene_at(&paper(&CaseSpec::PAPER[..1]), 0.5),
        ),
        (
            "mid_com_line_bang_bang",
            scene_at(&paper(&CaseSpec::PAPER[1..]), 0.5),
        ),
        ("near_singular", scene_at(&near_singular, 0.0)),
    ]
}

#[test]
fn fixed_scenes_match_their_snapshots() {
    let mut renderer = Renderer::new();
    let camera = OrbitCamera::default();
    let failures: Vec<String> = fixed_scenes()
        .iter()
        .filter_map(|(name, scene)| matches_snapshot(name, &renderer.render(scene, &camera)).err())
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A cheap frame asks for fewer path pieces: each case's path is cut into
/// ceil((n - 1) / stride) straight pieces with stride = ceil(n / segments), each a cylinder
/// drawn twice (solid, and its see-through twin); nothing else in the scene changes. (A piece
/// shorter than 10 um, at the start of a motion from rest, is left out: one per case and
/// setting at most.)
#[test]
fn fewer_path_segments_cut_each_path_into_fewer_pieces() {
    use orthoglide::scene::{Layer, Shape};
    let both = paper(&CaseSpec::PAPER);
    let samples = both.cases[0].samples.len();
    let pieces = |segments: usize| (samples - 1).div_ceil(samples.div_ceil(segments));
    let cylinders = |segments: usize| {
        let options = SceneOptions {
            path_segments: segments,
            ..SceneOptions::for_cases(2, 0.5)
        };
        let scene = scene::comparison_scene_with(&both.params, &both, &options);
        let count = |layer| {
            scene
                .solids
                .iter()
                .filter(|s| s.shape == Shape::Cylinder && s.layer == layer)
                .count()
        };
        (
            count(Layer::Opaque),
            count(Layer::Overlay),
            scene.solids.len(),
        )
    };
    let (fine_opaque, fine_overlay, fine_all) = cylinders(scene::build::PATH_SEGMENTS);
    let (coarse_opaque, coarse_overlay, coarse_all) = cylinders(scene::build::PATH_SEGMENTS / 4);
    let fewer = 2 * (pieces(scene::build::PATH_SEGMENTS) - pieces(scene::build::PATH_SEGMENTS / 4));
    assert!(fewer > 100, "{fewer}");
    let about = |removed: usize| (fewer - 2..=fewer + 2).contains(&removed);
    assert!(
        about(fine_opaque - coarse_opaque),
        "{fine_opaque} -> {coarse_opaque}"
    );
    assert!(
        about(fine_overlay - coarse_overlay),
        "{fine_overlay} -> {coarse_overlay}"
    );
    assert_eq!(
        fine_all - coarse_all,
        (fine_opaque - coarse_opaque) + (fine_overlay - coarse_overlay)
    );
}

/// The lowered quality's coarse meshes change silhouettes, not the picture: against the fine
/// frame only edge pixels differ, under a quarter of what 0.1 s of the motion changes; and
/// switching back gives the fine frame exactly.
#[test]
fn coarse_meshes_soften_silhouettes_only() {
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        return;
    }
    let mut renderer = Renderer::new();
    let camera = OrbitCamera::default();
    let both = paper(&CaseSpec::PAPER);
    let scene = scene_at(&both, 0.5);
    let fine = renderer.render(&scene, &camera);
    renderer.scene.set_mesh_detail(MeshDetail::Coarse);
    let coarse = renderer.render(&scene, &camera);
    renderer.scene.set_mesh_detail(MeshDetail::Fine);
    let fine_again = renderer.render(&scene, &camera);
    let (coarse_fraction, _) = difference(&coarse, &fine);
    let (moved_fraction, _) = difference(&renderer.render(&scene_at(&both, 0.6), &camera), &fine);
    assert!(
        coarse_fraction > 0.0,
        "the coarse meshes were not drawn: the frame equals the fine one"
    );
    assert!(
        coarse_fraction < 0.25 * moved_fraction,
        "coarse meshes changed {:.2} % of pixels, 0.1 s of motion {:.2} %",
        coarse_fraction * 100.0,
        moved_fraction * 100.0
    );
    assert_eq!(
        fine_again, fine,
        "back at Fine the frame is not the fine one"
    );
}

/// The app's single-sample renderer is made from the 4x one's shader (on WebGL2 that reuses its
/// GL programs): it must draw what a renderer of its own would, with its own sample count.
#[test]
fn a_sibling_renderer_draws_what_a_new_one_with_its_settings_draws() {
    let mut full = Renderer::new();
    let camera = OrbitCamera::default();
    let scene = scene_at(&paper(&CaseSpec::PAPER), 0.5);
    let multisampled = full.render(&scene, &camera);
    let one_sample = RendererSettings { sample_count: 1 };
    let sibling = full.scene.sibling(&full.gpu.device, one_sample);
    let fresh = SceneRenderer::new(&full.gpu.device, one_sample);
    let mut draw = |renderer: SceneRenderer| {
        full.scene = renderer;
        full.render(&scene, &camera)
    };
    let (from_sibling, from_fresh) = (draw(sibling), draw(fresh));
    assert!(
        from_sibling == from_fresh,
        "the sibling's frame differs from a new renderer's"
    );
    let (edges, _) = difference(&from_sibling, &multisampled);
    assert!(
        edges > 0.0,
        "the sibling drew with 4 samples: its frame equals the multisampled one"
    );
}

#[test]
fn a_scene_with_one_leg_moved_fails_its_comparison() {
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        return;
    }
    let mut renderer = Renderer::new();
    let camera = OrbitCamera::default();
    let comparison = paper(&CaseSpec::PAPER[1..]);
    let samples = &comparison.cases[0].samples;
    let view = scene::CaseView {
        name: &comparison.cases[0].name,
        samples,
        colour: palette::case_colour(0),
    };
    // The same scene as the snapshot, but the robot added by hand with the x slider 2 cm out.
    let options = SceneOptions {
        robots: Vec::new(),
        ..SceneOptions::for_cases(1, 0.5)
    };
    let mut scene = scene::build_scene(&comparison.params, &[view], &options);
    let mut pose = scene::build::pose_at(&comparison.params, samples, 0.5).unwrap();
    pose.actuators.x += 0.02;
    robot::add_robot(&mut scene, &pose, palette::case_colour(0), RobotLook::Solid);
    let result = matches_snapshot("mid_com_line_bang_bang", &renderer.render(&scene, &camera));
    assert!(result.is_err(), "moving a slider by 2 cm went unnoticed");
    // And the untouched scene still passes, so it is the leg that made the difference.
    matches_snapshot(
        "mid_com_line_bang_bang",
        &renderer.render(&scene_at(&comparison, 0.5), &camera),
    )
    .unwrap();
}

#[test]
fn the_com_marker_sits_at_the_projection_of_the_computed_com() {
    let mut renderer = Renderer::new();
    let params = RobotParams::default();
    let comparison = paper(&CaseSpec::PAPER[1..]);
    // Sample 60 of 201: t = 0.3 s exactly, so the drawn pose is the sample itself.
    let sample = comparison.cases[0].samples[60];
    let scene = scene_at(&comparison, sample.t_s);
    // The COM from eq. (12), recomputed from the platform pose alone.
    let com = orthoglide::physics::ComModel::new(&params)
        .com(&sample.platform_m)
        .unwrap();
    for camera in [
        OrbitCamera::default(),
        OrbitCamera {
            azimuth_deg: 130.0,
            elevation_deg: 35.0,
            distance_m: 0.8,
            ..OrbitCamera::default()
        },
    ] {
        let image = renderer.render(&scene, &camera);
        let (mut sum_x, mut sum_y, mut count) = (0.0, 0.0, 0.0);
        for (x, y, pixel) in image.enumerate_pixels() {
            let [r, g, b, _] = pixel.0;
            // The marker's magenta, nowhere else in the scene.
            if r > 150 && g < 90 && b > 70 && r > b {
                sum_x += x as f64 + 0.5;
                sum_y += y as f64 + 0.5;
                count += 1.0;
            }
        }
        assert!(count > 20.0, "the COM marker is not visible ({count} px)");
        let expected = camera
            .project(
                glam::Vec3::new(com.x as f32, com.y as f32, com.z as f32),
                SIZE[0] as f32,
                SIZE[1] as f32,
            )
            .unwrap();
        let found = [sum_x / count, sum_y / count];
        let gap = ((found[0] - expected[0] as f64).powi(2)
            + (found[1] - expected[1] as f64).powi(2))
        .sqrt();
        assert!(
            gap < 1.0,
            "marker at {found:?}, projection at {expected:?} ({gap:.2} px apart)"
        );
    }
}
