//! FCD import throughput (MB/s of XML): the streaming reader alone, and the full import into
//! `Trajectories`, over a trace generated here in SUMO's exact FCD layout (1,000 vehicles on a
//! grid, 0.1 s steps, 20 s: 200,000 vehicle records, about 28 MB).
use coopnav::sumo::{parse_fcd, FcdReader, FcdTimestep};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::fmt::Write;

/// A trace in the layout SUMO 1.28 writes with `--fcd-output` (same attributes, order and
/// number formatting), deterministic.
fn generated_fcd(vehicles: usize, steps: usize) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n<fcd-export xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation=\"http://sumo.dlr.de/xsd/fcd_file.xsd\">\n",
    );
    for k in 0..steps {
        let t = k as f64 * 0.1;
        writeln!(s, "    <timestep time=\"{t:.2}\">").unwrap();
        for v in 0..vehicles {
            let row = v % 10;
            let x = 200.0 * (v / 10 % 10) as f64 + 14.0 * t;
            let y = 200.0 * row as f64 - 1.6;
            let pos = (14.0 * t) % 200.0;
            writeln!(
                s,
                "        <vehicle id=\"veh{v}\" x=\"{x:.2}\" y=\"{y:.2}\" angle=\"90.00\" type=\"DEFAULT_VEHTYPE\" speed=\"14.00\" pos=\"{pos:.2}\" lane=\"E{row}E{}_0\" slope=\"0.00\"/>",
                row + 1
            )
            .unwrap();
        }
        writeln!(s, "    </timestep>").unwrap();
    }
    s.push_str("</fcd-export>\n");
    s
}

fn bench(c: &mut Criterion) {
    let text = generated_fcd(1000, 200);
    let mut g = c.benchmark_group("fcd_import");
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.sample_size(10);
    g.bench_function("stream_timesteps", |b| {
        b.iter(|| {
            let mut r = FcdReader::new(text.as_bytes(), "bench.fcd.xml");
            let mut step = FcdTimestep::default();
            let mut n = 0usize;
            while r.read_timestep(&mut step).unwrap() {
                n += step.vehicles.len();
            }
            assert_eq!(n, 200_000);
        })
    });
    g.bench_function("read_trajectories", |b| {
        b.iter(|| {
            let t = parse_fcd(text.as_bytes(), "bench.fcd.xml").unwrap();
            assert_eq!(t.vehicles.len(), 1000);
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
