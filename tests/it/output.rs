//! Integration tests: output (MCAP, CSV, TUM) and scoring, on a synthetic intersection.
//!
//! The synthetic run is made here, with a fixed seed: four vehicles crossing a two-road
//! intersection (two braking to a stop line and starting again), ground truth, and three
//! "methods" whose estimates are the truth plus a common offset and white noise of known size
//! (standing in for the estimators, which are tested in their own module). The MCAP files are
//! checked by the independent Python reader (`tests/py/check_mcap.py`).
use super::common;
use coopnav::estimate::{CommonBiasEstimate, Diagnostics, VehicleEstimate};
use coopnav::frames::{GpsTime, NetLocation, NetProjection};
use coopnav::gnss::truth::{Truth, TruthCommonBias, TruthSample};
use coopnav::map::RoadMap;
use coopnav::output;
use coopnav::score::{self, ReportMeta, RunInput, ScoreParams, Scorer};
use coopnav::testkit::straight_lane;
use rand::{rngs::StdRng, SeedableRng};
use rand_distr::{Distribution, Normal};
use std::path::{Path, PathBuf};

const EPOCHS: usize = 300;
const DT_S: f64 = 0.1;
const START: GpsTime = GpsTime {
    week: 2312,
    tow_s: 432_000.0,
};

fn map() -> RoadMap {
    RoadMap {
        location: NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        },
        lanes: vec![
            straight_lane("eb_0", [-150.0, -1.6], [150.0, -1.6], 3.2),
            straight_lane("wb_0", [150.0, 1.6], [-150.0, 1.6], 3.2),
            straight_lane("nb_0", [1.6, -150.0], [1.6, 150.0], 3.2),
            straight_lane("sb_0", [-1.6, 150.0], [-1.6, -150.0], 3.2),
        ],
        ..Default::default()
    }
}

/// Position along the lane at time t: cruise at 8 m/s; vehicles that yield brake to a stop
/// 10 m before the junction, wait 3 s and accelerate again.
fn along(t: f64, yields: bool) -> (f64, f64) {
    let start = -100.0;
    if !yields {
        return (start + 8.0 * t, 8.0);
    }
    // cruise 0..8.75 s to s=-30 m, brake at 3.2 m/s^2 over 20 m to -10 m (2.5 s), stand 3 s,
    // then accelerate at 2 m/s^2.
    let (t1, t2, t3) = (8.75, 11.25, 14.25);
    if t < t1 {
        (start + 8.0 * t, 8.0)
    } else if t < t2 {
        let u = t - t1;
        (-30.0 + 8.0 * u - 1.6 * u * u, 8.0 - 3.2 * u)
    } else if t < t3 {
        (-10.0, 0.0)
    } else {
        let u = t - t3;
        (-10.0 + u * u, (2.0 * u).min(20.0))
    }
}

fn truth() -> Truth {
    let vehicles = [
        ("veh0", "eb_0", [1.0, 0.0], [0.0, -1.6], false),
        ("veh1", "nb_0", [0.0, 1.0], [1.6, 0.0], true),
        ("veh2", "wb_0", [-1.0, 0.0], [0.0, 1.6], false),
        ("veh3", "sb_0", [0.0, -1.0], [-1.6, 0.0], true),
    ];
    let mut samples = Vec::new();
    for (id, lane, dir, offset, yields) in vehicles {
        for k in 0..EPOCHS {
            let t = k as f64 * DT_S;
            let (s, v) = along(t, yields);
            samples.push(TruthSample {
                vehicle: id.into(),
                time: START.add_s(t),
                pos_m: [offset[0] + dir[0] * s, offset[1] + dir[1] * s, 260.0],
                lat_lon_h: [42.2995, -83.6983, 260.0],
                vel_mps: [dir[0] * v, dir[1] * v],
                lane: Some(lane.into()),
                clock_bias_m: 100.0,
                clock_drift_mps: 0.1,
            });
        }
    }
    let common_bias = (0..EPOCHS)
        .flat_map(|k| {
            (1..=6u8).map(move |prn| TruthCommonBias {
                time: START.add_s(k as f64 * DT_S),
                sat: coopnav::gnss::SatId::gps(prn),
                common_m: 2.0 * prn as f64 + 0.01 * k as f64,
            })
        })
        .collect();
    Truth {
        samples,
        common_bias,
        multipath: vec![],
        receivers: vec![],
    }
}

/// Synthetic estimates of one method: truth + common offset + white noise (sigma_m), with the
/// reported covariance `reported_sigma_m^2 I`.
fn estimates(
    truth: &Truth,
    sigma_m: f64,
    reported_sigma_m: f64,
    seed: u64,
) -> Vec<VehicleEstimate> {
    let mut rng = StdRng::seed_from_u64(seed);
    let n = Normal::new(0.0, sigma_m).unwrap();
    truth
        .samples
        .iter()
        .map(|s| {
            let e = [n.sample(&mut rng), n.sample(&mut rng)];
            // Off the lane centre by more than half a lane width: on the other lane.
            let east_west = matches!(s.lane.as_deref(), Some("eb_0") | Some("wb_0"));
            let cross = if east_west { e[1] } else { e[0] };
            let lane = if cross.abs() < 1.6 {
                s.lane.clone()
            } else {
                Some("other_0".into())
            };
            VehicleEstimate {
                vehicle: s.vehicle.clone(),
                time: s.time,
                pos_m: [s.pos_m[0] + e[0], s.pos_m[1] + e[1], s.pos_m[2]],
                vel_mps: s.vel_mps,
                clock_bias_m: s.clock_bias_m + 0.3,
                clock_drift_mps: s.clock_drift_mps,
                cov_xy_m2: [reported_sigma_m.powi(2), 0.0, 0.0, reported_sigma_m.powi(2)],
                lane,
                diag: Diagnostics {
                    used_sats: 6,
                    rejected_sats: 0.5,
                    effective_sample_size: Some(150.0),
                    reseeded: false,
                    uses_truth: false,
                    excluded_prns: Vec::new(),
                },
            }
        })
        .collect()
}

fn common_bias(truth: &Truth, sigma_m: f64, seed: u64) -> Vec<CommonBiasEstimate> {
    let mut rng = StdRng::seed_from_u64(seed);
    let n = Normal::new(0.0, sigma_m).unwrap();
    truth
        .common_bias
        .iter()
        .map(|b| CommonBiasEstimate {
            time: b.time,
            sat: b.sat,
            bias_m: b.common_m + n.sample(&mut rng),
            sigma_m,
        })
        .collect()
}

fn write_mcaps(
    dir: &Path,
    map: &RoadMap,
    truth: &Truth,
    est: &[VehicleEstimate],
    bias: &[CommonBiasEstimate],
) -> Vec<PathBuf> {
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    let info = output::RunInfo {
        method: "rbpf".into(),
        run: "seed-1".into(),
        noise_model: Some(score::PAPER_MULTIPATH_FREE.into()),
        seed: Some(1),
        run_time_s: Some(0.25),
        epochs: EPOCHS,
        configuration: serde_json::json!({"particles": 200}),
        coopnav_version: env!("CARGO_PKG_VERSION").into(),
        fault_exclusions: Default::default(),
        outputs: output::OutputSet::all(),
        systems: Default::default(),
    };
    let data = output::MethodOutput {
        estimates: est,
        common_bias: bias,
        truth: Some(truth),
    };
    let files =
        output::write_method_results(dir, &info, &data, map, &proj, output::OutputSet::all())
            .unwrap();
    let back = output::read_method_results(dir).unwrap();
    assert_eq!(
        (
            back.info,
            back.estimates.as_slice(),
            back.common_bias.as_slice()
        ),
        (
            info,
            est.iter()
                .map(output::as_written)
                .collect::<Vec<_>>()
                .as_slice(),
            bias.iter()
                .map(output::bias_as_written)
                .collect::<Vec<_>>()
                .as_slice()
        )
    );
    files
        .into_iter()
        .filter(|f| f.extension().is_some_and(|e| e == "mcap"))
        .collect()
}

/// Where to keep outputs: `$COOPNAV_TEST_OUT/NAME` when set (to look at the plots), else a
/// temporary directory.
fn out_dir(name: &str) -> (Option<tempfile::TempDir>, PathBuf) {
    match std::env::var_os("COOPNAV_TEST_OUT") {
        Some(d) => {
            let p = PathBuf::from(d).join(name);
            std::fs::create_dir_all(&p).unwrap();
            (None, p)
        }
        None => {
            let t = tempfile::tempdir().unwrap();
            let p = t.path().to_path_buf();
            (Some(t), p)
        }
    }
}

#[test]
fn mcap_files_are_deterministic() {
    let map = map();
    let truth = truth();
    let est = estimates(&truth, 0.4, 0.4, 7);
    let bias = common_bias(&truth, 0.2, 8);
    let (_keep, dir) = out_dir("mcap");
    let a = write_mcaps(&dir.join("a"), &map, &truth, &est, &bias);
    let b = write_mcaps(&dir.join("b"), &map, &truth, &est, &bias);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(
            std::fs::read(x).unwrap(),
            std::fs::read(y).unwrap(),
            "{} differs from {}",
            x.display(),
            y.display()
        );
    }
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn mcap_files_pass_the_independent_python_checks() {
    let venv = common::venv();
    let map = map();
    let truth = truth();
    let est = estimates(&truth, 0.4, 0.4, 7);
    let bias = common_bias(&truth, 0.2, 8);
    let (_keep, dir) = out_dir("mcap_checked");
    let a = write_mcaps(&dir, &map, &truth, &est, &bias);
    let mut cmd = std::process::Command::new(venv.join("bin/python"));
    cmd.arg(common::root().join("tests/py/check_mcap.py"))
        .args([
            "--require",
            "/truth/fix",
            "--require",
            "/estimate/common_bias",
            "--require",
            "/estimate/error",
        ])
        .args(&a);
    let (code, stdout, stderr) = common::run(&mut cmd);
    assert_eq!(code, 0, "check_mcap.py failed:\n{stdout}\n{stderr}");
    assert_eq!(
        stdout.lines().filter(|l| l.starts_with("OK ")).count(),
        4,
        "{stdout}"
    );
    // Per file: 300 epochs x (fix, pose, tf, state, truth fix, error, common bias) + the lanes.
    assert!(stdout.contains(": 2101 messages"), "{stdout}");
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn broken_mcap_is_caught_by_the_python_checks() {
    let venv = common::venv();
    // The checker must be able to fail: flip one byte inside the compressed data.
    let map = map();
    let truth = truth();
    let est = estimates(&truth, 0.4, 0.4, 7);
    let (_keep, dir) = out_dir("mcap_broken");
    let files = write_mcaps(&dir, &map, &truth, &est, &[]);
    let mut bytes = std::fs::read(&files[0]).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0xff;
    std::fs::write(&files[0], &bytes).unwrap();
    let mut cmd = std::process::Command::new(venv.join("bin/python"));
    cmd.arg(common::root().join("tests/py/check_mcap.py"))
        .arg(&files[0]);
    let (code, stdout, stderr) = common::run(&mut cmd);
    assert_ne!(code, 0, "a corrupted file passed:\n{stdout}\n{stderr}");
}

#[test]
fn csv_and_tum_exports_round_trip() {
    let truth = truth();
    let est = estimates(&truth, 1.0, 1.0, 3);
    let (_keep, dir) = out_dir("tables");
    let proj = NetProjection::from_location(&map().location, None).unwrap();
    let csv = dir.join("estimates.csv");
    output::write_estimates_csv(&csv, &est, Some(&proj)).unwrap();
    assert_eq!(
        output::read_estimates_csv(&csv).unwrap(),
        est.iter().map(output::as_written).collect::<Vec<_>>()
    );
    let veh0: Vec<_> = est.iter().filter(|e| e.vehicle == "veh0").collect();
    let tum = dir.join("veh0.tum");
    output::write_tum(
        &tum,
        &output::tum_from_estimates(veh0.iter().copied(), &map()),
    )
    .unwrap();
    let text = std::fs::read_to_string(&tum).unwrap();
    assert_eq!(text.lines().count(), EPOCHS);
    for l in text.lines() {
        let f: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
        assert_eq!(f.len(), 8);
        let qnorm = (f[4] * f[4] + f[5] * f[5] + f[6] * f[6] + f[7] * f[7]).sqrt();
        assert!((qnorm - 1.0).abs() < 1e-12);
    }
}

/// Budget for recovering the synthetic noise: RMS of 2-D Gaussian noise with per-axis sigma s
/// is s*sqrt(2); over 4 x 250 scored epochs the sample RMS is within 5 % of it (its relative
/// standard error is about 1/sqrt(2*1000) = 2 %).
const RMS_RELATIVE_BUDGET: f64 = 0.05;

/// Scores the synthetic runs (2 noise models x 2 seeds x 3 methods), checking each run's RMS
/// and consistency against the noise put in.
fn synthetic_scorer(map: &RoadMap, truth: &Truth) -> (Scorer, score::Report) {
    let methods = [
        ("static", 2.4, 1.0),
        ("smoothed_static", 0.8, 0.8),
        ("rbpf", 0.4, 0.4),
    ];
    let mut scorer = Scorer::new(ScoreParams::default());
    for nm in [score::PAPER_MULTIPATH_FREE, score::PAPER_MULTIPATH] {
        for seed in 1..=2u64 {
            for (i, (method, sigma, reported)) in methods.iter().enumerate() {
                let scale = if nm == score::PAPER_MULTIPATH {
                    1.5
                } else {
                    1.0
                };
                let est = estimates(truth, sigma * scale, *reported, seed * 10 + i as u64);
                let bias = if *method == "static" {
                    vec![]
                } else {
                    common_bias(truth, sigma * 0.5, seed)
                };
                let run = format!("seed-{seed}");
                let row = scorer
                    .add_run(&RunInput {
                        noise_model: nm,
                        method,
                        run: &run,
                        seed: Some(seed),
                        estimates: &est,
                        common_bias: &bias,
                        truth,
                        map,
                        run_time_s: Some(0.5),
                    })
                    .unwrap();
                let rms = row.overall.horizontal.unwrap().rms_m;
                let expected = sigma * scale * 2f64.sqrt();
                assert!(
                    (rms / expected - 1.0).abs() < RMS_RELATIVE_BUDGET,
                    "{method}: rms {rms}, expected {expected}"
                );
                // The honestly reported covariance holds the truth 95 % of the time.
                if (*reported - sigma).abs() < 1e-12 && nm == score::PAPER_MULTIPATH_FREE {
                    let c = row.overall.consistency_95.unwrap();
                    assert!((c - 0.95).abs() < 0.03, "{method}: consistency {c}");
                }
            }
        }
    }
    let report = scorer.report(&ReportMeta {
        // The paper's scenario, so the report has its Table 2.
        scenario: "intersection".into(),
        configuration: serde_json::json!({"synthetic": true}),
    });
    (scorer, report)
}

/// Writes report.json, report.md, the plots and report.html of the synthetic runs into `dir`;
/// returns the plot files.
fn write_synthetic_report(
    dir: &Path,
    map: &RoadMap,
    scorer: &Scorer,
    report: &score::Report,
) -> Vec<PathBuf> {
    score::write_report(dir, report).unwrap();
    let files = score::render_all(
        &dir.join("plots"),
        scorer.plot_data(),
        map,
        &scorer.plot_options(),
    )
    .unwrap();
    score::write_html(dir, report, &files).unwrap();
    files
}

#[test]
fn scoring_recovers_known_noise_and_writes_report_and_plots() {
    let map = map();
    let truth = truth();
    let (scorer, report) = synthetic_scorer(&map, &truth);
    let (_keep, dir) = out_dir("score");
    let files = write_synthetic_report(&dir, &map, &scorer, &report);
    assert_eq!(files.len(), 2 * 6 * 2);
    for f in &files {
        let len = std::fs::metadata(f).unwrap().len();
        assert!(len > 5_000, "{} is only {len} bytes", f.display());
    }
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(json["results"].as_array().unwrap().len(), 6);
    assert_eq!(json["seeds"], serde_json::json!([1, 2]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        md.contains("| multipath free (`paper-multipath-free`) | 2.37 |"),
        "{md}"
    );
    // Same data, added in another order: identical report and plots.
    let mut rows = scorer.rows().to_vec();
    rows.reverse();
    assert_eq!(
        score::build_report(
            rows,
            scorer.params(),
            &ReportMeta {
                // The paper's scenario, so the report has its Table 2.
                scenario: "intersection".into(),
                configuration: serde_json::json!({"synthetic": true}),
            }
        ),
        report
    );
}

/// Every `data-field` / `data-mean` cell of an HTML page: (attribute name, value, cell text).
fn number_cells(html: &str) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(i) = rest.find("<td data-") {
        rest = &rest[i + 9..];
        let (name, after) = rest.split_once("=\"").unwrap();
        let (value, after) = after.split_once('"').unwrap();
        let text_start = after.find('>').unwrap() + 1;
        let text_end = after.find("</td>").unwrap();
        out.push((
            name.to_string(),
            value.to_string(),
            after[text_start..text_end].to_string(),
        ));
        rest = &after[text_end..];
    }
    out
}

/// The numbers in a cell's text ("0.42 ± 0.01", "93.0 %", "1.20e-3 ± 4.0e-4").
fn numbers(text: &str) -> Vec<String> {
    text.split(|c: char| c == '±' || c == '%' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(String::from)
        .collect()
}

/// Whether `shown` is `value` rounded as shown (decimals, or three significant digits in
/// scientific notation).
fn shown_as(shown: &str, value: f64) -> bool {
    let parsed: f64 = shown.parse().unwrap_or(f64::NAN);
    match shown.split_once('e') {
        Some((mantissa, exp)) => {
            let digits = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
            let exp: i32 = exp.parse().unwrap();
            (parsed - value).abs() <= 0.5 * 10f64.powi(exp - digits) * 1.001
        }
        None => {
            let digits = shown.split_once('.').map_or(0, |(_, d)| d.len());
            format!("{value:.digits$}") == shown
                || (parsed - value).abs() <= 0.5 * 10f64.powi(-(digits as i32)) + 1e-12
        }
    }
}

/// Decodes an 8-bit RGB or RGBA PNG (what Chromium's screenshots are) into RGB pixels.
fn decode_png(bytes: &[u8]) -> (usize, usize, Vec<[u8; 3]>) {
    use std::io::Read;
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    let (mut w, mut h, mut channels) = (0usize, 0usize, 0usize);
    let mut idat = Vec::new();
    let mut i = 8;
    while i + 8 <= bytes.len() {
        let len = u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap()) as usize;
        let kind = &bytes[i + 4..i + 8];
        let data = &bytes[i + 8..i + 8 + len];
        match kind {
            b"IHDR" => {
                w = u32::from_be_bytes(data[0..4].try_into().unwrap()) as usize;
                h = u32::from_be_bytes(data[4..8].try_into().unwrap()) as usize;
                assert_eq!(data[8], 8, "bit depth");
                assert_eq!(data[12], 0, "interlaced");
                channels = match data[9] {
                    2 => 3,
                    6 => 4,
                    t => panic!("PNG colour type {t}"),
                };
            }
            b"IDAT" => idat.extend_from_slice(data),
            _ => {}
        }
        i += 12 + len;
    }
    let mut raw = Vec::new();
    flate2::read::ZlibDecoder::new(&idat[..])
        .read_to_end(&mut raw)
        .unwrap();
    let stride = w * channels;
    let mut prev = vec![0u8; stride];
    let mut px = Vec::with_capacity(w * h);
    for row in raw.chunks(stride + 1).take(h) {
        let (filter, line) = (row[0], &row[1..]);
        let mut cur = vec![0u8; stride];
        for x in 0..stride {
            let a = if x >= channels {
                cur[x - channels] as i32
            } else {
                0
            };
            let b = prev[x] as i32;
            let c = if x >= channels {
                prev[x - channels] as i32
            } else {
                0
            };
            let pred = match filter {
                0 => 0,
                1 => a,
                2 => b,
                3 => (a + b) / 2,
                4 => {
                    let p = a + b - c;
                    let (pa, pb, pc) = ((p - a).abs(), (p - b).abs(), (p - c).abs());
                    if pa <= pb && pa <= pc {
                        a
                    } else if pb <= pc {
                        b
                    } else {
                        c
                    }
                }
                f => panic!("PNG filter {f}"),
            };
            cur[x] = (line[x] as i32 + pred) as u8;
        }
        px.extend(cur.chunks(channels).map(|p| [p[0], p[1], p[2]]));
        prev = cur;
    }
    (w, h, px)
}

/// Runs headless Chromium (the flags this machine needs, a new empty profile) with `args`.
fn chromium(profile: &Path, args: &[&str]) -> (i32, String, String) {
    let mut cmd = std::process::Command::new("chromium");
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", profile.display()))
    .args(args);
    common::run(&mut cmd)
}

#[test]
#[cfg_attr(coopnav_no_chromium, ignore = "needs chromium (.ci/install.sh)")]
fn report_html_opens_in_chromium_with_every_image_and_the_numbers_of_report_json() {
    common::require_chromium();
    let map = map();
    let truth = truth();
    let (scorer, report) = synthetic_scorer(&map, &truth);
    let (_keep, dir) = out_dir("html");
    let files = write_synthetic_report(&dir, &map, &scorer, &report);
    let pngs = files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
        .count();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    // Self-contained: no address outside the page.
    for bad in [
        "src=\"http",
        "href=\"http",
        "url(http",
        "src=\"file",
        "src=\"plots/",
    ] {
        assert!(
            !html.contains(bad),
            "report.html refers outside itself: {bad}"
        );
    }
    // Rendered: every image loaded (checked by a script added to a copy of the page).
    let check = html.replace(
        "</body>",
        "<script>window.addEventListener('load', function () {\
         var i = Array.from(document.images);\
         var ok = i.filter(function (x) { return x.complete && x.naturalWidth > 0; }).length;\
         document.body.setAttribute('data-check', 'images ' + ok + '/' + i.length +\
         ' text ' + document.body.innerText.length);});</script></body>",
    );
    let check_path = dir.join("check.html");
    std::fs::write(&check_path, check).unwrap();
    let url = |p: &Path| format!("file://{}", p.canonicalize().unwrap().display());
    let profile = tempfile::tempdir().unwrap();
    let (code, dom, err) = chromium(profile.path(), &["--dump-dom", &url(&check_path)]);
    assert_eq!(code, 0, "chromium --dump-dom failed:\n{err}");
    let attr = dom
        .split("data-check=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .unwrap_or_else(|| {
            panic!(
                "the check script did not run:\n{}",
                &dom[..dom.len().min(2000)]
            )
        });
    let f: Vec<&str> = attr.split(' ').collect();
    assert_eq!(f[1], format!("{pngs}/{pngs}"), "images loaded: {attr}");
    assert!(f[3].parse::<usize>().unwrap() > 2000, "page text: {attr}");
    // The numbers shown (in the rendered DOM) equal report.json.
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap();
    let cells = number_cells(&dom);
    assert!(cells.len() > 100, "only {} number cells", cells.len());
    for (kind, value, text) in &cells {
        let scale: f64 = if text.contains('%') { 100.0 } else { 1.0 };
        let shown = numbers(text);
        let at = |p: &str| {
            json.pointer(p)
                .unwrap_or_else(|| panic!("{p} is not in report.json"))
                .clone()
        };
        match kind.as_str() {
            "field" => {
                let v = at(value);
                if let Some(n) = v.as_f64() {
                    assert!(
                        shown_as(&shown[0], n * scale),
                        "{value}: shown {text}, json {n}"
                    );
                } else {
                    let (m, s) = (v["mean"].as_f64().unwrap(), v["std"].as_f64().unwrap());
                    assert!(
                        shown_as(&shown[0], m * scale),
                        "{value}: shown {text}, mean {m}"
                    );
                    // One run shows the value alone: its std is 0 by definition.
                    match shown.get(1) {
                        Some(sd) => {
                            assert!(shown_as(sd, s * scale), "{value}: shown {text}, std {s}")
                        }
                        None => assert_eq!(s, 0.0, "{value}: shown {text} without its std {s}"),
                    }
                }
            }
            "mean" => {
                let vals: Vec<f64> = value.split(' ').map(|p| at(p).as_f64().unwrap()).collect();
                let m = vals.iter().sum::<f64>() / vals.len() as f64;
                assert!(
                    shown_as(&shown[0], m * scale),
                    "{value}: shown {text}, mean {m}"
                );
            }
            k => panic!("unknown cell attribute data-{k}"),
        }
    }
    // Every result row of report.json is on the page.
    for i in 0..json["results"].as_array().unwrap().len() {
        let p = format!("/results/{i}/horizontal_rms_m");
        assert!(cells.iter().any(|c| c.1 == p), "{p} not shown");
    }
    // A screenshot that is not blank.
    let shot = dir.join("report_screenshot.png");
    let (code, _, err) = chromium(
        profile.path(),
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1400,2400",
            &url(&dir.join("report.html")),
        ],
    );
    assert_eq!(code, 0, "chromium --screenshot failed:\n{err}");
    let (w, h, px) = decode_png(&std::fs::read(&shot).unwrap());
    assert_eq!((w, h), (1400, 2400));
    let ink = px.iter().filter(|p| p.iter().any(|&c| c < 200)).count();
    let colours: std::collections::BTreeSet<[u8; 3]> = px.iter().copied().collect();
    assert!(
        ink * 100 > px.len(),
        "screenshot nearly blank: {ink} dark pixels of {}",
        px.len()
    );
    assert!(
        colours.len() > 20,
        "screenshot has {} colours",
        colours.len()
    );
}

#[test]
fn foxglove_layouts_name_only_topics_and_frames_in_their_mcap() {
    let map = map();
    let truth = truth();
    let est = estimates(&truth, 0.4, 0.4, 7);
    let (_keep, dir) = out_dir("layout");
    let mcaps = write_mcaps(&dir, &map, &truth, &est, &[]);
    assert_eq!(mcaps.len(), 4);
    for mcap in &mcaps {
        let stem = mcap.file_stem().unwrap().to_str().unwrap();
        let path = dir.join(format!("{stem}.foxglove-layout.json"));
        let layout: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap())
            .unwrap_or_else(|e| panic!("{}: not JSON: {e}", path.display()));
        let bytes = std::fs::read(mcap).unwrap();
        let mut topics = std::collections::BTreeSet::new();
        let mut frames = std::collections::BTreeSet::new();
        let mut ess = 0usize;
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
            if m.channel.topic == "/tf" {
                frames.insert(v["child_frame_id"].as_str().unwrap().to_string());
            }
            if m.channel.topic == "/estimate/state" {
                ess += v["diagnostics"]["effective_sample_size"].is_number() as usize;
            }
            topics.insert(m.channel.topic.clone());
        }
        let c = &layout["configById"];
        let mut named: Vec<String> = Vec::new();
        let map_panel = &c["map!coopnav"];
        named.push(map_panel["followTopic"].as_str().unwrap().into());
        named.extend(
            map_panel["topicColors"]
                .as_object()
                .unwrap()
                .keys()
                .cloned(),
        );
        let three_d = &c["3D!coopnav"];
        named.extend(three_d["topics"].as_object().unwrap().keys().cloned());
        let mut plotted = Vec::new();
        for (id, panel) in c.as_object().unwrap() {
            if id.starts_with("Plot!") {
                for p in panel["paths"].as_array().unwrap() {
                    let path = p["value"].as_str().unwrap();
                    plotted.push(path.to_string());
                    named.push(path.split('.').next().unwrap().into());
                }
            }
        }
        for t in [
            "/estimate/fix",
            "/truth/fix",
            "/map/lanes",
            "/estimate/pose",
        ] {
            assert!(
                named.iter().any(|n| n == t),
                "{stem}: layout does not show {t}"
            );
        }
        assert!(
            plotted.contains(&"/estimate/error.horizontal_m".to_string()),
            "{plotted:?}"
        );
        assert!(
            plotted.contains(&"/estimate/state.diagnostics.effective_sample_size".to_string()),
            "{plotted:?}"
        );
        for t in &named {
            assert!(
                topics.contains(t),
                "{stem}: layout names {t}, not in the MCAP {topics:?}"
            );
        }
        let follow = three_d["followTf"].as_str().unwrap();
        assert!(
            frames.contains(follow),
            "{stem}: 3D panel follows {follow}, /tf has {frames:?}"
        );
        // The layout's panels are all placed.
        let placed = layout["layout"].to_string();
        for id in c.as_object().unwrap().keys() {
            assert!(placed.contains(id.as_str()), "{id} not in the layout tree");
        }
        assert!(ess > 0, "{stem}: no effective sample size to plot");
    }
}

#[test]
fn scoring_a_results_tree_equals_scoring_in_memory() {
    let map = map();
    let truth = truth();
    let proj = NetProjection::from_location(&map.location, None).unwrap();
    let (_keep, dir) = out_dir("results_tree");
    let mut direct = Scorer::new(ScoreParams::default());
    for seed in 1..=2u64 {
        for (i, (method, sigma)) in [("smoothed_static", 0.8), ("rbpf", 0.4)].iter().enumerate() {
            let mut est = estimates(&truth, *sigma, *sigma, seed * 100 + i as u64);
            // In time order, as `coopnav run` writes them (score reads the tables as streams).
            est.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
            let bias = common_bias(&truth, 0.3, seed);
            let run = format!("{}-seed-{seed}", score::PAPER_MULTIPATH);
            let info = output::RunInfo {
                method: method.to_string(),
                run: run.clone(),
                noise_model: Some(score::PAPER_MULTIPATH.into()),
                seed: Some(seed),
                run_time_s: Some(1.5),
                epochs: EPOCHS,
                configuration: serde_json::Value::Null,
                coopnav_version: env!("CARGO_PKG_VERSION").into(),
                fault_exclusions: Default::default(),
                outputs: output::OutputSet::all(),
                systems: Default::default(),
            };
            let data = output::MethodOutput {
                estimates: &est,
                common_bias: &bias,
                truth: None,
            };
            output::write_method_results(
                &dir.join(&run).join(method),
                &info,
                &data,
                &map,
                &proj,
                output::OutputSet::all(),
            )
            .unwrap();
            direct
                .add_run(&RunInput {
                    noise_model: score::PAPER_MULTIPATH,
                    method,
                    run: &run,
                    seed: Some(seed),
                    // What the files hold, to their written resolution.
                    estimates: &est.iter().map(output::as_written).collect::<Vec<_>>(),
                    common_bias: &bias.iter().map(output::bias_as_written).collect::<Vec<_>>(),
                    truth: &truth,
                    map: &map,
                    run_time_s: Some(1.5),
                })
                .unwrap();
        }
    }
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let from_files = score::score_results_dir(
        &dir,
        |run| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            assert!(run.ends_with("seed-1") || run.ends_with("seed-2"), "{run}");
            Ok(truth.clone())
        },
        &map,
        ScoreParams::default(),
    )
    .unwrap();
    assert_eq!(calls.into_inner(), 2, "truth read once per run");
    let meta = ReportMeta::default();
    assert_eq!(from_files.report(&meta), direct.report(&meta));
    assert_eq!(from_files.plot_data().examples, direct.plot_data().examples);
}
