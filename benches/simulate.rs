//! Benchmarks of the physics core: the paper's two cases at 1001 samples, and the writers.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use orthoglide::export;
use orthoglide::physics::sampling::simulate_into;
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

criterion_group!(benches, cases, writers);
criterion_main!(benches);
