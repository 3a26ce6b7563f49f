//! Throughput of the output and scoring stages on a synthetic run (4 vehicles x 600 epochs at
//! 10 Hz, 6 satellites): writing a method's results directory (CSV, MCAP, TUM) and scoring it.
use coopnav::estimate::{CommonBiasEstimate, Diagnostics, VehicleEstimate};
use coopnav::frames::{GpsTime, NetProjection};
use coopnav::gnss::truth::{Truth, TruthCommonBias, TruthSample};
use coopnav::map::RoadMap;
use coopnav::output::{write_method_results, MethodOutput, OutputSet, RunInfo};
use coopnav::score::{score_run, RunInput, ScoreParams};
use criterion::{criterion_group, criterion_main, Criterion};

const VEHICLES: usize = 4;
const EPOCHS: usize = 600;

fn data() -> (
    RoadMap,
    Truth,
    Vec<VehicleEstimate>,
    Vec<CommonBiasEstimate>,
) {
    let map = coopnav::testkit::one_lane_map(1000.0);
    let t0 = GpsTime::new(2312, 1000.0);
    let mut truth = Truth::default();
    let mut est = Vec::new();
    let mut bias = Vec::new();
    for k in 0..EPOCHS {
        let time = t0.add_s(0.1 * k as f64);
        for v in 0..VEHICLES {
            let x = 10.0 * v as f64 + 0.8 * k as f64;
            let s = TruthSample {
                vehicle: format!("veh{v}"),
                time,
                pos_m: [x, 0.0, 260.0],
                lat_lon_h: [42.3, -83.7, 260.0],
                vel_mps: [8.0, 0.0],
                lane: Some("e_0".into()),
                clock_bias_m: 0.0,
                clock_drift_mps: 0.0,
            };
            est.push(VehicleEstimate {
                vehicle: s.vehicle.clone(),
                time,
                pos_m: [x + 0.3 * ((k * 7 + v) % 11) as f64 / 11.0, 0.2, 260.0],
                vel_mps: [8.0, 0.0],
                clock_bias_m: 0.0,
                clock_drift_mps: 0.0,
                cov_xy_m2: [0.2, 0.0, 0.0, 0.2],
                lane: Some("e_0".into()),
                diag: Diagnostics::default(),
            });
            truth.samples.push(s);
        }
        for prn in 1..=6u8 {
            truth.common_bias.push(TruthCommonBias {
                time,
                sat: coopnav::gnss::SatId::gps(prn),
                common_m: prn as f64,
            });
            bias.push(CommonBiasEstimate {
                time,
                sat: coopnav::gnss::SatId::gps(prn),
                bias_m: prn as f64 + 0.1,
                sigma_m: 0.2,
            });
        }
    }
    (map, truth, est, bias)
}

fn bench(c: &mut Criterion) {
    let (map, truth, est, bias) = data();
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let info = RunInfo {
        method: "rbpf".into(),
        run: "bench".into(),
        noise_model: None,
        seed: None,
        run_time_s: None,
        epochs: EPOCHS,
        configuration: serde_json::Value::Null,
        coopnav_version: env!("CARGO_PKG_VERSION").into(),
        fault_exclusions: Default::default(),
        outputs: OutputSet::all(),
        systems: Default::default(),
    };
    let mut g = c.benchmark_group("output");
    g.sample_size(10);
    g.bench_function("write_method_results_4x600", |b| {
        b.iter(|| {
            let data = MethodOutput {
                estimates: &est,
                common_bias: &bias,
                truth: Some(&truth),
            };
            write_method_results(dir.path(), &info, &data, &map, &proj, OutputSet::all()).unwrap()
        })
    });
    g.bench_function("score_run_4x600", |b| {
        b.iter(|| {
            score_run(
                &RunInput {
                    noise_model: "nm",
                    method: "rbpf",
                    run: "bench",
                    seed: None,
                    estimates: &est,
                    common_bias: &bias,
                    truth: &truth,
                    map: &map,
                    run_time_s: None,
                },
                &ScoreParams::default(),
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
