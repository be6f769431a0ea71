//! Benchmarks of headless frames on whatever adapter there is (lavapipe on a CPU-only machine).

use criterion::{Criterion, criterion_group, criterion_main};
use orthoglide::figure::{Caption, Figures, encode_png};
use orthoglide::physics::workspace::{DEFAULT_MIN_INVERSE_CONDITION, conditioned_cube};
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams};
use orthoglide::scene::{OrbitCamera, comparison_scene};

fn frames(c: &mut Criterion) {
    let params = RobotParams::default();
    let comparison = Comparison::run(&params, &MotionRequest::paper(), &CaseSpec::PAPER).unwrap();
    let workspace = Some(conditioned_cube(
        &params.geometry,
        DEFAULT_MIN_INVERSE_CONDITION,
    ));
    let mut figures = Figures::new().expect("an adapter");
    eprintln!("adapter: {:?}", figures.adapter_info());
    let camera = OrbitCamera::default();
    let size = [1280, 720];
    let mut group = c.benchmark_group("render 1280x720");
    group.sample_size(20);
    group.bench_function("scene + overlay + readback", |b| {
        let scene = comparison_scene(&params, &comparison, 0.5, workspace);
        b.iter(|| {
            figures
                .scene_frame(&scene, &camera, size, &Caption::default())
                .unwrap()
        })
    });
    group.bench_function("scene + overlay + readback + PNG", |b| {
        b.iter(|| {
            let scene = comparison_scene(&params, &comparison, 0.5, workspace);
            let image = figures
                .scene_frame(&scene, &camera, size, &Caption::default())
                .unwrap();
            let mut png = Vec::new();
            encode_png(&image, &mut png).unwrap();
            png
        })
    });
    group.finish();
}

criterion_group!(benches, frames);
criterion_main!(benches);
