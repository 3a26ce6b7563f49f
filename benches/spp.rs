//! Speed of one single-point fix (coopnav::gnss::spp::solve_epoch): the estimators call it
//! per vehicle per epoch.
use coopnav::frames::{Geodetic, GpsTime};
use coopnav::gnss::orbit::sat_state;
use coopnav::gnss::spp::{solve_epoch, SppConfig};
use coopnav::gnss::{NavData, ObsEpoch, SatObs, C_MPS};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn setup() -> (NavData, ObsEpoch, nalgebra::Vector3<f64>) {
    let t = GpsTime::new(2312, 432_000.0);
    let nav = coopnav::testkit::constellation(t);
    let rx = Geodetic::from_degrees(52.52, 13.40, 45.0).to_ecef();
    let up = rx.normalize();
    let te = t.add_s(900.0);
    let sats = nav
        .ephemerides
        .iter()
        .filter_map(|e| {
            let s = sat_state(e, &te.add_s(-0.075));
            let d = s.pos_m - rx;
            (d.normalize().dot(&up) > 0.2).then(|| SatObs {
                sat: e.sat,
                pseudorange_m: d.norm() - C_MPS * s.clock_s + 5.0,
                doppler_hz: None,
                snr_dbhz: None,
            })
        })
        .collect();
    (
        nav,
        ObsEpoch {
            time: te,
            flag: 0,
            sats,
        },
        rx,
    )
}

fn bench(c: &mut Criterion) {
    let (nav, epoch, rx) = setup();
    let cfg = SppConfig {
        chi2_test: false,
        ..SppConfig::default()
    };
    assert!(solve_epoch(&epoch, &nav, &cfg, None).is_ok());
    c.bench_function("spp_solve_epoch_prior", |b| {
        b.iter(|| solve_epoch(black_box(&epoch), &nav, &cfg, Some(rx)))
    });
    c.bench_function("spp_solve_epoch_cold", |b| {
        b.iter(|| solve_epoch(black_box(&epoch), &nav, &cfg, None))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
