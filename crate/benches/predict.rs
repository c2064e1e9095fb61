//! Closed-form speed: V(T), S(T) at one time (the core of `predict`), the full
//! prediction (with peaks over [0, T]) and curves per point.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

fn scenario() -> rotmod::Scenario {
    let mut s = rotmod::Scenario::table2();
    s.scale_factor = nalgebra::Vector3::new(3e-4, 2e-4, -1e-4);
    s.misalignment.xz = 1e-4;
    s.misalignment.yx = -2e-4;
    s.angle_error = 1e-4;
    s
}

fn benches(c: &mut Criterion) {
    let s = scenario();
    c.bench_function("closed_form_at_T", |b| {
        b.iter(|| rotmod::models::open_loop::closed_form::at(black_box(&s), black_box(s.duration)))
    });
    c.bench_function("rotating_and_fixed_by_source", |b| {
        b.iter(|| {
            let s = black_box(&s);
            (
                rotmod::models::open_loop::closed_form::by_source(s, s.duration),
                rotmod::models::open_loop::closed_form::by_source_with(s, 0.0, s.duration),
            )
        })
    });
    // The paper's case: a horizontal bias alone, the vertical channel zero.
    let table2 = rotmod::Scenario::table2();
    c.bench_function("predict_table2", |b| {
        b.iter(|| rotmod::predict(black_box(&table2)))
    });
    c.bench_function("predict_full", |b| {
        b.iter(|| rotmod::predict(black_box(&s)))
    });
    // The INS model on the paper's case at 50° latitude with a gyro bias:
    // the exact response, its peaks over [0, T] and the breakdown.
    let doc = serde_json::json!({
        "duration": 5400.0, "omega": 0.63, "bias": [0.023, 0.0, 0.013],
        "specific_force": [0.0, 9.80665, 0.0],
        "ins": {"latitude": 0.88, "gyro": {"bias": [2.4e-6, 0.0, 0.0]}}
    });
    let (ins_s, ins) = rotmod::input::split_ins(doc).unwrap();
    let ins = ins.unwrap();
    c.bench_function("ins_predict_table2", |b| {
        b.iter(|| rotmod::models::ins::predict(black_box(&ins_s), black_box(&ins)))
    });
    let mut g = c.benchmark_group("curves");
    g.throughput(Throughput::Elements(10_000));
    g.bench_function("10k_points", |b| {
        b.iter(|| rotmod::curves(black_box(&s), 10_000).unwrap())
    });
    g.finish();
}

criterion_group!(predict, benches);
criterion_main!(predict);
