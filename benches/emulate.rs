//! Emulation speed in vehicle-epochs per second: 200 vehicles for 60 s at 10 Hz on a
//! synthetic two-way straight road (120 600 vehicle-epochs), `realistic` preset (all
//! satellites above 10 deg, about 6-9 per epoch).
//!
//! The shipped grid scenario (`maps/grid.net.xml`, `traces/grid.fcd.xml.gz`: 200 vehicles,
//! 135 510 vehicle-epochs) under `realistic` and under `urban` (the city-block model's
//! buildings, a line-of-sight test per satellite and epoch, facade reflections): the cost of
//! the urban canyons.
//!
//! `cargo bench --bench emulate` (criterion reports the throughput in elements/s = vehicle-
//! epochs/s).
use coopnav::frames::{NetLocation, NetProjection};
use coopnav::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};
use coopnav::map::{EdgeFunction, Lane, RoadMap};
use coopnav::sumo::{FcdSample, Trajectories, VehicleTrack};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};

fn scenario(n: usize, secs: usize) -> (Trajectories, RoadMap) {
    let vehicles = (0..n)
        .map(|i| {
            let east = i % 2 == 0;
            VehicleTrack {
                id: format!("veh{i}"),
                has_z: false,
                samples: (0..=secs)
                    .map(|s| {
                        let d = 15.0 * (i / 2) as f64 + 12.0 * s as f64;
                        FcdSample {
                            time_s: s as f64,
                            x_m: if east { d } else { 5000.0 - d },
                            y_m: if east { -1.6 } else { 1.6 },
                            z_m: 0.0,
                            angle_deg: if east { 90.0 } else { 270.0 },
                            speed_mps: 12.0,
                            lane: if east { 0 } else { 1 },
                        }
                    })
                    .collect(),
            }
        })
        .collect();
    let lane = |id: &str, shape: Vec<[f64; 2]>| Lane {
        id: id.into(),
        edge_id: id[..2].into(),
        function: EdgeFunction::Normal,
        index: 0,
        width_m: 3.2,
        speed_mps: 13.9,
        length_m: 5000.0,
        shape,
        z_m: vec![],
        allows_vehicles: true,
    };
    let map = RoadMap {
        location: NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        },
        lanes: vec![
            lane("E0_0", vec![[0.0, -1.6], [5000.0, -1.6]]),
            lane("E1_0", vec![[5000.0, 1.6], [0.0, 1.6]]),
        ],
        ..Default::default()
    };
    (
        Trajectories {
            vehicles,
            lane_ids: vec!["E0_0".into(), "E1_0".into()],
            timesteps: secs + 1,
        },
        map,
    )
}

fn bench(c: &mut Criterion) {
    let (traj, map) = scenario(200, 60);
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    let cfg = EmulatorConfig::realistic();
    let nav = synthetic_nav_for(&traj, &cfg);
    let epochs = emulate(&traj, &map, &proj, &nav, &cfg, 1)
        .unwrap()
        .truth
        .samples
        .len();
    let mut g = c.benchmark_group("emulate");
    g.sample_size(10);
    g.throughput(Throughput::Elements(epochs as u64));
    g.bench_function("realistic_200_vehicles_60s_10hz", |b| {
        b.iter(|| emulate(&traj, &map, &proj, &nav, &cfg, 1).unwrap())
    });
    g.finish();

    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = coopnav::sumo::read_net(&root.join("maps/grid.net.xml")).unwrap();
    let traj = coopnav::sumo::read_fcd(&root.join("traces/grid.fcd.xml.gz")).unwrap();
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    let mut g = c.benchmark_group("emulate_grid");
    g.sample_size(10);
    for preset in ["realistic", "urban"] {
        let cfg = EmulatorConfig::preset(preset).unwrap();
        let nav = synthetic_nav_for(&traj, &cfg);
        let epochs = emulate(&traj, &map, &proj, &nav, &cfg, 1)
            .unwrap()
            .truth
            .samples
            .len();
        g.throughput(Throughput::Elements(epochs as u64));
        g.bench_function(preset, |b| {
            b.iter(|| emulate(&traj, &map, &proj, &nav, &cfg, 1).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
