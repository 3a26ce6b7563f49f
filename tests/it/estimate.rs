//! Estimators on the self-contained synthetic version of the paper's scenario (four vehicles on
//! a two-road cross, 6 circular-orbit satellites, common biases as random walks, white noise
//! sigma 1 m, optionally the paper's 25 % / 4 m multipath), seed 1, 40 s at 10 Hz.
//!
//! Budgets come from `cargo run --release --example synthetic_table -- 5 600` (5 seeds, 60 s):
//! each is the worst seed measured there plus a margin, so that a regression fails while seed
//! noise does not. The paper's Table 2 is quoted beside each for comparison.
use coopnav::estimate::synthetic::{
    evaluate, generate, run_method, Metrics, Scenario, ScenarioParams,
};
use coopnav::estimate::{EstimateError, EstimatorConfig, VehicleEstimate};

/// Epochs skipped before scoring (the first second, while filters converge).
const SKIP_EPOCHS: usize = 10;
/// rbpf_paper, multipath-free: paper 0.40 m; measured 0.43-0.93 m over 5 seeds.
const RBPF_PAPER_RMS_M: f64 = 1.0;
/// rbpf (no truth), multipath-free: paper's truth-seeded RBPF 0.40 m; measured 0.44-0.47 m
/// over 5 seeds.
const RBPF_RMS_M: f64 = 0.6;
/// rbpf (no truth) with multipath: paper's truth-seeded RBPF 0.68 m; measured 0.68-1.02 m.
const RBPF_MP_RMS_M: f64 = 1.2;
/// smoothed_static, multipath-free: paper 0.80 m; measured 0.77-1.48 m.
const SMOOTHED_RMS_M: f64 = 1.6;
/// static, multipath-free: paper 2.37 m; measured 1.57-2.38 m.
const STATIC_RMS_M: f64 = 2.6;
/// The rbpf's truth inside its 95 % ellipse: the aim is 95 %; measured 98.8-100 % (5-seed
/// means, both noise models), so 90 % allows seed noise but fails an over-confident filter.
const RBPF_CONSISTENCY_FLOOR: f64 = 0.9;

fn scenario(multipath: bool) -> Scenario {
    generate(&ScenarioParams {
        seed: 1,
        epochs: 400,
        multipath_prob: if multipath { 0.25 } else { 0.0 },
        ..Default::default()
    })
}

fn score(s: &Scenario, method: &str) -> (Metrics, Vec<VehicleEstimate>) {
    let est = run_method(s, method, &EstimatorConfig::default()).unwrap();
    for e in &est {
        assert!(
            e.pos_m.iter().chain(&e.cov_xy_m2).all(|v| v.is_finite()),
            "{method}: non-finite estimate {e:?}"
        );
    }
    (evaluate(s, &est, SKIP_EPOCHS), est)
}

#[test]
fn paper_ordering_and_budgets_multipath_free() {
    let s = scenario(false);
    let m: Vec<(String, Metrics)> = coopnav::estimate::METHODS
        .iter()
        .map(|&id| (id.to_string(), score(&s, id).0))
        .collect();
    let get = |id: &str| m.iter().find(|(k, _)| k == id).unwrap().1;
    eprintln!("{m:#?}");
    let (spp, ekf, st, sm, rb, rp) = (
        get("spp"),
        get("ekf"),
        get("static"),
        get("smoothed_static"),
        get("rbpf"),
        get("rbpf_paper"),
    );
    assert!(
        rb.rms_m < sm.rms_m && sm.rms_m < st.rms_m,
        "rbpf < smoothed < static: {m:?}"
    );
    for single in [spp, ekf] {
        assert!(single.rms_m > sm.rms_m && single.rms_m > rb.rms_m, "{m:?}");
    }
    assert!(rp.rms_m <= RBPF_PAPER_RMS_M, "rbpf_paper {}", rp.rms_m);
    assert!(rb.rms_m <= RBPF_RMS_M, "rbpf {}", rb.rms_m);
    assert!(sm.rms_m <= SMOOTHED_RMS_M, "smoothed {}", sm.rms_m);
    assert!(st.rms_m <= STATIC_RMS_M, "static {}", st.rms_m);
    assert!(
        rb.within95 >= RBPF_CONSISTENCY_FLOOR,
        "rbpf consistency {}",
        rb.within95
    );
    assert!(rb.count >= 4 * (400 - SKIP_EPOCHS));
}

#[test]
fn paper_ordering_with_multipath() {
    let s = scenario(true);
    let st = score(&s, "static").0;
    let sm = score(&s, "smoothed_static").0;
    let (rb, est) = score(&s, "rbpf");
    assert!(
        rb.rms_m < sm.rms_m && sm.rms_m < st.rms_m,
        "{rb:?} {sm:?} {st:?}"
    );
    assert!(
        rb.rms_m <= RBPF_MP_RMS_M,
        "rbpf with multipath {}",
        rb.rms_m
    );
    // Multipath is detected: on average about a quarter of the pseudo-ranges are rejected.
    let rej: f64 = est.iter().map(|e| e.diag.rejected_sats).sum::<f64>() / est.len() as f64;
    assert!(
        rej > 0.8 && rej < 2.5,
        "mean rejected per vehicle-epoch {rej} of 6 (expect ~1.5)"
    );
    assert!(est.iter().all(|e| !e.diag.uses_truth));
}

#[test]
fn rbpf_paper_needs_and_reports_the_truth() {
    let s = scenario(false);
    let proj = coopnav::frames::NetProjection::from_location(&s.location, None).unwrap();
    let ctx = coopnav::estimate::Context::new(proj, &s.map, s.ground_height_m);
    let e = coopnav::estimate::build("rbpf_paper", ctx, &EstimatorConfig::default(), None);
    assert!(matches!(e, Err(EstimateError::NeedsTruth { .. })));
    let (_, est) = score(&s, "rbpf_paper");
    assert!(est.iter().all(|e| e.diag.uses_truth));
    let proj = coopnav::frames::NetProjection::from_location(&s.location, None).unwrap();
    let ctx = coopnav::estimate::Context::new(proj, &s.map, s.ground_height_m);
    assert!(matches!(
        coopnav::estimate::build("kalman", ctx, &EstimatorConfig::default(), None),
        Err(EstimateError::UnknownMethod(_))
    ));
}

#[test]
fn rbpf_output_is_identical_for_any_thread_count() {
    let mut s = scenario(true);
    s.epochs.truncate(60);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run_method(&s, "rbpf", &EstimatorConfig::default()).unwrap())
    };
    let (a, b) = (run(1), run(3));
    assert_eq!(a, b);
}

#[test]
fn rbpf_survives_vehicles_leaving_and_satellites_rising_and_setting() {
    let mut s = scenario(false);
    let first_prn = s.epochs[0].vehicles[0].meas[0].prn;
    let last_prn = s.epochs[0].vehicles[0].meas.last().unwrap().prn;
    for (k, e) in s.epochs.iter_mut().enumerate() {
        // v3 leaves for 10 s (forgotten) and comes back.
        if (100..200).contains(&k) {
            e.vehicles.retain(|v| v.id != "v3_south");
        }
        for v in e.vehicles.iter_mut() {
            // One satellite rises at epoch 80, another sets at epoch 250.
            if k < 80 {
                v.meas.retain(|m| m.prn != first_prn);
            }
            if k >= 250 {
                v.meas.retain(|m| m.prn != last_prn);
            }
        }
    }
    let (m, est) = score(&s, "rbpf");
    assert!(
        m.rms_m <= RBPF_RMS_M * 1.3,
        "rbpf with joins and satellite changes {m:?}"
    );
    let v3: Vec<_> = est.iter().filter(|e| e.vehicle == "v3_south").collect();
    assert_eq!(v3.len(), 300, "v3 estimated before and after its absence");
}

#[test]
fn eastbound_braking_vehicle_is_tracked_by_default_rbpf() {
    let s = generate(&ScenarioParams {
        seed: 2,
        epochs: 250,
        braking: true,
        ..Default::default()
    });
    let est = run_method(&s, "rbpf", &EstimatorConfig::default()).unwrap();
    let v0: Vec<VehicleEstimate> = est.into_iter().filter(|e| e.vehicle == "v0_east").collect();
    let m = evaluate(&s, &v0, SKIP_EPOCHS);
    // Budget: the multipath-free rbpf budget; a filter that loses the braking vehicle
    // diverges by metres (DESIGN.md).
    assert!(m.rms_m <= RBPF_RMS_M, "braking vehicle {m:?}");
}

#[test]
fn config_print_shows_defaults_that_load_back() {
    use super::common::{coopnav, run};
    let (code, out, err) = run(coopnav().args(["config", "--print"]));
    assert_eq!(code, 0, "{err}");
    let back = EstimatorConfig::from_toml_str(&out, "<stdout>").unwrap();
    assert_eq!(back, EstimatorConfig::default());
    let (code, out, _) = run(coopnav().args(["config", "--print", "--paper"]));
    assert_eq!(code, 0);
    assert!(
        out.contains("weight = \"paper\"") && out.contains("lane_probability = \"monte_carlo\""),
        "{out}"
    );
}

#[test]
fn config_with_impossible_value_is_one_line_error_naming_file() {
    use super::common::{coopnav, run};
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.toml");
    std::fs::write(&p, "[rbpf]\nalpha1 = 2\n").unwrap();
    let (code, _, err) = run(coopnav().args(["config", "--config"]).arg(&p));
    assert_eq!(code, 2);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("coopnav: error:")
            && err.contains("bad.toml")
            && err.contains("rbpf.alpha1"),
        "{err}"
    );
}
