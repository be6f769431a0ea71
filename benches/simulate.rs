//! Benchmarks of the physics core: the paper's two cases at 1001 samples, and the writers.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use orthoglide::export;
use orthoglide::physics::map::{MapSpec, Plane, map_plane, map_plane_with};
use orthoglide::physics::sampling::{Detail, simulate_into};
use orthoglide::physics::sweep::case_peaks;
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams};

fn cases(c: &mut Criterion) {
    let params = RobotParams::default();
    let request = MotionRequest::paper();
    let mut group = c.benchmark_group("simulate");
    group.throughput(Throughput::Elements(request.samples as u64));
    let mut buffer = Vec::new();
    for spec in CaseSpec::PAPER {
        group.bench_function(spec.to_string(), |b| {
            b.iter(|| simulate_into(&params, &request, &spec, &mut buffer).unwrap())
        });
    }
    group.throughput(Throughput::Elements(2 * request.samples as u64));
    group.bench_function("paper comparison (both cases, allocating)", |b| {
        b.iter(|| Comparison::run(&params, &request, &CaseSpec::PAPER).unwrap())
    });
    group.finish();
}

fn writers(c: &mut Criterion) {
    let request = MotionRequest {
        samples: 100_000,
        ..MotionRequest::paper()
    };
    let comparison = Comparison::run(&RobotParams::default(), &request, &CaseSpec::PAPER).unwrap();
    let mut group = c.benchmark_group("export 2 x 100k samples");
    group.sample_size(10);
    group.throughput(Throughput::Elements(2 * request.samples as u64));
    group.bench_function("json", |b| {
        b.iter(|| export::json::write(&comparison, std::io::sink()).unwrap())
    });
    group.bench_function("csv", |b| {
        b.iter(|| export::csv::write(&comparison, std::io::sink()).unwrap())
    });
    group.bench_function("simulate", |b| {
        b.iter(|| Comparison::run(&RobotParams::default(), &request, &CaseSpec::PAPER).unwrap())
    });
    group.finish();
}

/// The sweep path: peaks only, no stored samples, no actuator forces; and the map.
fn sweeps(c: &mut Criterion) {
    let params = RobotParams::default();
    let request = MotionRequest::paper();
    let mut group = c.benchmark_group("peaks");
    group.throughput(Throughput::Elements(request.samples as u64));
    for spec in CaseSpec::PAPER {
        group.bench_function(spec.to_string(), |b| {
            b.iter(|| case_peaks(&params, &params, &request, &spec).unwrap())
        });
    }
    group.finish();
    let mut group = c.benchmark_group("map");
    group.sample_size(10);
    let spec = MapSpec {
        plane: Plane::Xy,
        at_m: 0.0,
        extent_m: 0.12,
        resolution: 41,
    };
    let request = MotionRequest {
        samples: 201,
        ..MotionRequest::paper()
    };
    group.throughput(Throughput::Elements((41 * 41 * 2 * 201) as u64));
    group.bench_function("41x41 x 2 cases x 201 samples", |b| {
        b.iter(|| map_plane(&params, &params, &request, &CaseSpec::PAPER, &spec).unwrap())
    });
    // The Map tab's actuator power colours: the full samples streamed, none stored.
    group.bench_function("41x41 x 2 cases x 201 samples, actuator power too", |b| {
        b.iter(|| {
            map_plane_with(
                &params,
                &params,
                &request,
                &CaseSpec::PAPER,
                &spec,
                Detail::Full,
            )
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, cases, writers, sweeps);
criterion_main!(benches);
