//! Integration tests: `coopnav emulate` end to end — the run directory, identical bytes for any
//! thread count, one-line errors, and RTKLIB's single-point solution of an emulated log
//! against the ground truth.
use super::common::{self, coopnav, run};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A 1 km straight two-lane road without projection, and an FCD trace of `n` vehicles driving
/// east at 12 m/s for `secs` seconds (1 s steps), written as SUMO writes them.
fn scenario(dir: &Path, n: usize, secs: usize) -> (PathBuf, PathBuf) {
    let net = dir.join("road.net.xml");
    std::fs::write(
        &net,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1000.00,0.00" origBoundary="0.00,0.00,1000.00,0.00" projParameter="!"/>
    <edge id="E0" from="J0" to="J1" priority="-1">
        <lane id="E0_0" index="0" speed="13.89" length="1000.00" shape="0.00,-4.80 1000.00,-4.80"/>
        <lane id="E0_1" index="1" speed="13.89" length="1000.00" shape="0.00,-1.60 1000.00,-1.60"/>
    </edge>
    <junction id="J0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="J1" type="dead_end" x="1000.00" y="0.00" incLanes="E0_0 E0_1" intLanes="" shape="1000.00,-6.40 1000.00,0.00"/>
</net>
"#,
    )
    .unwrap();
    let mut fcd = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fcd-export>\n");
    for s in 0..=secs {
        fcd += &format!("    <timestep time=\"{s}.00\">\n");
        for i in 0..n {
            let x = 20.0 + 15.0 * i as f64 + 12.0 * s as f64;
            let lane = i % 2;
            let y = if lane == 0 { -4.8 } else { -1.6 };
            fcd += &format!(
                "        <vehicle id=\"veh{i}\" x=\"{x:.2}\" y=\"{y:.2}\" angle=\"90.00\" type=\"DEFAULT_VEHTYPE\" speed=\"12.00\" pos=\"{x:.2}\" lane=\"E0_{lane}\" slope=\"0.00\"/>\n"
            );
        }
        fcd += "    </timestep>\n";
    }
    fcd += "</fcd-export>\n";
    let fcd_path = dir.join("road.fcd.xml");
    std::fs::write(&fcd_path, fcd).unwrap();
    (net, fcd_path)
}

fn read_dir_bytes(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for sub in ["", "obs", "truth"] {
        for e in std::fs::read_dir(dir.join(sub)).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_file() {
                out.insert(
                    format!("{sub}/{}", e.file_name().to_string_lossy()),
                    std::fs::read(e.path()).unwrap(),
                );
            }
        }
    }
    out
}

#[test]
fn emulate_writes_the_run_directory_with_identical_bytes_for_any_thread_count() {
    let tmp = tempfile::tempdir().unwrap();
    let (net, fcd) = scenario(tmp.path(), 4, 20);
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let out = tmp.path().join(format!("run{threads}"));
        let (code, stdout, stderr) = run(coopnav()
            .env("RAYON_NUM_THREADS", threads)
            .args(["emulate", "--net"])
            .arg(&net)
            .arg("--fcd")
            .arg(&fcd)
            .args([
                "--preset",
                "paper-multipath",
                "--seed",
                "5",
                "--quiet",
                "--out",
            ])
            .arg(&out));
        assert_eq!(code, 0, "{stderr}");
        assert!(stdout.contains("emulated 4 vehicles"), "{stdout}");
        outs.push(read_dir_bytes(&out));
    }
    assert_eq!(outs[0], outs[1], "bytes depend on the thread count");
    let files: Vec<&String> = outs[0].keys().collect();
    for f in [
        "/manifest.json",
        "/nav.rnx",
        "obs/veh0.obs",
        "obs/veh3.obs",
        "truth/vehicles.csv",
        "truth/common_bias.csv",
        "truth/multipath.csv",
    ] {
        assert!(outs[0].contains_key(f), "{f} missing from {files:?}");
    }
    let m: serde_json::Value = serde_json::from_slice(&outs[0]["/manifest.json"]).unwrap();
    assert_eq!(m["scenario"], "road");
    assert_eq!(m["seed"], 5);
    assert_eq!(m["preset"], "paper-multipath");
    assert_eq!(m["config"]["max_satellites"], 6);
    assert_eq!(m["config"]["multipath"]["probability"], 0.25);
    assert_eq!(m["vehicle_epochs"], 4 * 201);
    assert_eq!(m["coopnav_version"], env!("CARGO_PKG_VERSION"));
    let obs = String::from_utf8(outs[0]["obs/veh0.obs"].clone()).unwrap();
    assert!(obs.contains("GROUND_CRAFT"));
    assert!(obs.starts_with("     3.04"));
    // The truth reads back with the library reader.
    let truth = coopnav::gnss::truth::read_truth(&tmp.path().join("run1")).unwrap();
    assert_eq!(truth.samples.len(), 4 * 201);
}

/// With Galileo the truth records each receiver's inter-system bias (`truth/receivers.csv`),
/// and it is what the emulator added: the same run with the bias spread set to 0 (its own
/// random stream, so every other draw stays) has every Galileo pseudo-range shorter by the
/// recorded value (to the 1 mm of RINEX and the 0.1 mm of the table) and every GPS one
/// equal. A GPS-only run has no such file.
#[test]
fn the_truth_records_the_inter_system_bias_the_emulator_added() {
    use coopnav::gnss::rinex::read_obs;
    use coopnav::gnss::truth::read_truth;
    use coopnav::gnss::System;
    let tmp = tempfile::tempdir().unwrap();
    let (net, fcd) = scenario(tmp.path(), 4, 30);
    let zero = tmp.path().join("zero.toml");
    std::fs::write(&zero, "[receiver_clock]\ngalileo_isb_sigma_m = 0.0\n").unwrap();
    let emulate = |out: &str, extra: &[&str]| -> PathBuf {
        let dir = tmp.path().join(out);
        let mut args = vec![
            "emulate".to_string(),
            "--net".into(),
            net.display().to_string(),
            "--fcd".into(),
            fcd.display().to_string(),
            "--seed".into(),
            "5".into(),
            "--out".into(),
            dir.display().to_string(),
            "--quiet".into(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let (code, _, err) = run(coopnav().args(&args));
        assert_eq!(code, 0, "{err}");
        dir
    };
    let ge = emulate("ge", &["--systems", "GE"]);
    let ge0 = emulate(
        "ge0",
        &["--systems", "GE", "--config", zero.to_str().unwrap()],
    );
    let g = emulate("g", &[]);
    assert!(!g.join("truth/receivers.csv").exists());
    assert!(read_truth(&g).unwrap().receivers.is_empty());
    let text = std::fs::read_to_string(ge.join("truth/receivers.csv")).unwrap();
    assert!(text.starts_with("vehicle,galileo_isb_m\n"), "{text}");
    let receivers = read_truth(&ge).unwrap().receivers;
    let zeros = read_truth(&ge0).unwrap().receivers;
    let ids: Vec<&str> = receivers.iter().map(|r| r.vehicle.as_str()).collect();
    assert_eq!(ids, ["veh0", "veh1", "veh2", "veh3"]);
    assert!(zeros.iter().all(|r| r.galileo_isb_m == 0.0), "{zeros:?}");
    for r in &receivers {
        assert!(
            r.galileo_isb_m != 0.0 && r.galileo_isb_m.abs() < 20.0,
            "{r:?}"
        );
        let file = format!("obs/{}.obs", r.vehicle);
        let (a, b) = (
            read_obs(ge.join(&file)).unwrap(),
            read_obs(ge0.join(&file)).unwrap(),
        );
        assert_eq!(a.epochs.len(), b.epochs.len());
        let mut galileo = 0;
        for (ea, eb) in a.epochs.iter().zip(&b.epochs) {
            assert_eq!(ea.sats.len(), eb.sats.len());
            for (sa, sb) in ea.sats.iter().zip(&eb.sats) {
                assert_eq!(sa.sat, sb.sat);
                let d = sa.pseudorange_m - sb.pseudorange_m;
                if sa.sat.system == System::Galileo {
                    galileo += 1;
                    assert!(
                        (d - r.galileo_isb_m).abs() <= 0.00105 + 0.00005,
                        "{} {} {}: {d} m added, {} m recorded",
                        r.vehicle,
                        ea.time.tow_s,
                        sa.sat,
                        r.galileo_isb_m
                    );
                } else {
                    assert_eq!(d, 0.0, "{} {}", r.vehicle, sa.sat);
                }
            }
        }
        assert!(
            galileo > 100,
            "{}: {galileo} Galileo pseudo-ranges",
            r.vehicle
        );
    }
}

#[test]
fn emulate_errors_are_one_line_with_exit_2() {
    let tmp = tempfile::tempdir().unwrap();
    let (net, fcd) = scenario(tmp.path(), 1, 2);
    let bad_cfg = tmp.path().join("bad.toml");
    std::fs::write(&bad_cfg, "[noise]\nsigma_z_m = -1.0\n").unwrap();
    let bad_poly = tmp.path().join("bad.poly.xml");
    std::fs::write(
        &bad_poly,
        "<additional>\n  <poly id=\"a\" type=\"building\" shape=\"0,5 10,5 10,15\">\n    \
         <param key=\"height\" value=\"tall\"/>\n  </poly>\n</additional>\n",
    )
    .unwrap();
    let urban = |preset: &str| -> Vec<std::ffi::OsString> {
        vec![
            "--net".into(),
            net.clone().into(),
            "--fcd".into(),
            fcd.clone().into(),
            "--preset".into(),
            preset.into(),
            "--buildings".into(),
            bad_poly.clone().into(),
        ]
    };
    let cases: Vec<(Vec<std::ffi::OsString>, &str)> = vec![
        (urban("urban"), "bad.poly.xml:3:"),
        (urban("realistic"), "--buildings needs the urban model"),
        (
            vec![
                "--net".into(),
                tmp.path().join("missing.net.xml").into(),
                "--fcd".into(),
                fcd.clone().into(),
            ],
            "missing.net.xml",
        ),
        (
            vec![
                "--net".into(),
                net.clone().into(),
                "--fcd".into(),
                fcd.clone().into(),
                "--config".into(),
                bad_cfg.clone().into(),
            ],
            "noise.sigma_z_m must be a non-negative number",
        ),
        (
            vec![
                "--net".into(),
                net.clone().into(),
                "--fcd".into(),
                net.clone().into(),
            ],
            "road.net.xml",
        ),
    ];
    for (args, want) in cases {
        let (code, _, stderr) = run(coopnav()
            .arg("emulate")
            .args(&args)
            .arg("--out")
            .arg(tmp.path().join("out")));
        assert_eq!(code, 2, "{stderr}");
        assert!(stderr.starts_with("coopnav: error: "), "{stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(want), "{stderr} lacks {want}");
    }
}

/// RTKLIB single-point positioning of an emulated vehicle agrees with the ground truth within
/// the emulated error budget. `realistic`: SIS 0.6 m, ionosphere residual ~25 % of a few
/// metres, noise 0.5 m / sin(el), multipath ~1 m at low elevation; with PDOP about 2 the
/// horizontal RMS error stays well below 5 m and the mean below 3 m. Those are budgets with
/// margin, not fits: a wrong sign of the Earth rotation or clock term costs tens of metres.
const HORIZONTAL_RMS_BUDGET_M: f64 = 5.0;
/// See [`HORIZONTAL_RMS_BUDGET_M`].
const HORIZONTAL_MEAN_BUDGET_M: f64 = 3.0;

#[test]
#[cfg_attr(
    coopnav_no_rnx2rtkp,
    ignore = "needs RTKLIB's rnx2rtkp (.ci/install.sh)"
)]
fn rtklib_solves_an_emulated_log_within_the_error_budget() {
    common::require_rnx2rtkp();
    let tmp = tempfile::tempdir().unwrap();
    let (net, fcd) = scenario(tmp.path(), 2, 60);
    let out = tmp.path().join("run");
    let (code, _, stderr) = run(coopnav()
        .args(["emulate", "--net"])
        .arg(&net)
        .arg("--fcd")
        .arg(&fcd)
        .args(["--preset", "realistic", "--seed", "3", "--quiet", "--out"])
        .arg(&out));
    assert_eq!(code, 0, "{stderr}");
    let pos = rtklib_spp(tmp.path(), &out.join("obs/veh0.obs"), &out.join("nav.rnx"));
    let truth = coopnav::gnss::truth::read_truth(&out).unwrap();
    let by_time: BTreeMap<i64, &coopnav::gnss::truth::TruthSample> = truth
        .samples
        .iter()
        .filter(|s| s.vehicle == "veh0")
        .map(|s| ((s.time.tow_s * 10.0).round() as i64, s))
        .collect();
    let (mut n, mut se, mut sn, mut s2) = (0usize, 0.0, 0.0, 0.0);
    for l in std::fs::read_to_string(&pos).unwrap().lines() {
        if l.starts_with('%') || l.trim().is_empty() {
            continue;
        }
        let f: Vec<f64> = l
            .split_whitespace()
            .take(5)
            .map(|x| x.parse().unwrap())
            .collect();
        let t = by_time[&((f[1] * 10.0).round() as i64)];
        let g =
            coopnav::frames::Geodetic::from_degrees(t.lat_lon_h[0], t.lat_lon_h[1], t.lat_lon_h[2]);
        let frame = coopnav::frames::LocalFrame::new(g);
        let d = frame.ecef_to_enu(&nalgebra::Vector3::new(f[2], f[3], f[4]));
        n += 1;
        se += d.x;
        sn += d.y;
        s2 += d.x * d.x + d.y * d.y;
    }
    assert_eq!(
        n,
        by_time.len(),
        "RTKLIB solved {n} of {} epochs",
        by_time.len()
    );
    let rms = (s2 / n as f64).sqrt();
    let mean = ((se / n as f64).powi(2) + (sn / n as f64).powi(2)).sqrt();
    eprintln!(
        "RTKLIB vs truth: horizontal RMS {rms:.2} m, mean offset {mean:.2} m over {n} epochs"
    );
    assert!(rms < HORIZONTAL_RMS_BUDGET_M, "{rms}");
    assert!(mean < HORIZONTAL_MEAN_BUDGET_M, "{mean}");
}

/// RTKLIB single-point positioning of `obs` with `nav` (broadcast iono, Saastamoinen, GPS L1,
/// 10 degree mask, ECEF output with GPS week/tow), written into `dir`; returns the .pos path.
fn rtklib_spp(dir: &Path, obs: &Path, nav: &Path) -> PathBuf {
    rtklib_spp_systems(dir, obs, nav, 1)
}

/// [`rtklib_spp`] with RTKLIB's `navsys` (1 GPS, 9 GPS + Galileo).
fn rtklib_spp_systems(dir: &Path, obs: &Path, nav: &Path, navsys: u32) -> PathBuf {
    let conf = dir.join("spp.conf");
    std::fs::write(
        &conf,
        format!(
            "pos1-posmode=single\npos1-frequency=l1\npos1-ionoopt=brdc\npos1-tropopt=saas\n\
             pos1-sateph=brdc\npos1-navsys={navsys}\npos1-elmask=10\nout-solformat=xyz\n\
             out-timesys=gpst\nout-timeform=tow\n"
        ),
    )
    .unwrap();
    let pos = dir.join(format!(
        "{}.pos",
        obs.file_stem().unwrap().to_string_lossy()
    ));
    let o = std::process::Command::new("rnx2rtkp")
        .arg("-k")
        .arg(&conf)
        .arg("-o")
        .arg(&pos)
        .arg(obs)
        .arg(nav)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "rnx2rtkp failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    pos
}

/// How closely coopnav `spp` must reproduce RTKLIB's fixes on the same emulated files (m):
/// both apply the same broadcast models, so only rounding in RTKLIB's output (0.1 mm) and
/// iteration stopping rules separate them; the issue aims at a few centimetres.
const SPP_VS_RTKLIB_BUDGET_M: f64 = 0.02;

/// The shipped intersection, emulated with the paper's multipath preset, is read by three
/// programs: RTKLIB's rnx2rtkp and coopnav `spp` must give the same fixes, and georinex must
/// read the same pseudo-ranges and ephemerides as coopnav's reader.
#[test]
#[cfg_attr(
    any(coopnav_no_rnx2rtkp, coopnav_no_venv),
    ignore = "needs RTKLIB's rnx2rtkp and the Python virtualenv (.ci/install.sh)"
)]
fn emulated_intersection_logs_read_alike_by_rtklib_georinex_and_coopnav() {
    read_alike("paper-multipath", "G", 1, 600);
}

/// The same under the `urban` preset (the city-block model's buildings along the
/// intersection's arms: NLOS pseudo-ranges tens of metres long, lost satellites, C/N0 with
/// noise): RTKLIB still reads every file and gives coopnav's fixes, georinex reads the same
/// pseudo-ranges and C/N0. Blocked satellites leave about 15 % of the vehicle's epochs with
/// fewer than four satellites, which neither program solves: 500 common fixes of 700 epochs
/// are asked for.
#[test]
#[cfg_attr(
    any(coopnav_no_rnx2rtkp, coopnav_no_venv),
    ignore = "needs RTKLIB's rnx2rtkp and the Python virtualenv (.ci/install.sh)"
)]
fn emulated_urban_logs_read_alike_by_rtklib_georinex_and_coopnav() {
    read_alike("urban", "G", 1, 500);
}

/// The same with Galileo (`emulate --systems GE`): mixed RINEX 3.04 OBS (C1C, D1C, S1C for
/// both systems) and NAV (Galileo I/NAV records, GAL ionosphere header) are read by RTKLIB
/// (navsys = 9, whose fixes coopnav spp reproduces with both systems and an inter-system
/// bias) and by georinex (every GPS and Galileo pseudo-range and ephemeris).
#[test]
#[cfg_attr(
    any(coopnav_no_rnx2rtkp, coopnav_no_venv),
    ignore = "needs RTKLIB's rnx2rtkp and the Python virtualenv (.ci/install.sh)"
)]
fn emulated_mixed_gps_galileo_logs_read_alike_by_rtklib_georinex_and_coopnav() {
    read_alike("paper-multipath", "GE", 9, 600);
}

/// Emulates the intersection under `preset` with `systems` and checks that RTKLIB
/// (`navsys`), coopnav spp and georinex read the files alike, with at least `min_common`
/// fixes from both programs.
fn read_alike(preset: &str, systems: &str, navsys: u32, min_common: usize) {
    common::require_rnx2rtkp();
    let venv = common::venv();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("run");
    let root = common::root();
    let (code, _, stderr) = run(coopnav()
        .arg("emulate")
        .arg("--net")
        .arg(root.join("maps/intersection.net.xml"))
        .arg("--fcd")
        .arg(root.join("traces/intersection.fcd.xml"))
        .args([
            "--preset",
            preset,
            "--seed",
            "7",
            "--quiet",
            "--systems",
            systems,
            "--out",
        ])
        .arg(&out));
    assert_eq!(code, 0, "{stderr}");
    let obs = out.join("obs/east.obs");
    let nav = out.join("nav.rnx");
    let log = coopnav::gnss::rinex::read_obs(&obs).unwrap();
    let galileo = systems.contains('E');
    assert_eq!(log.systems().galileo, galileo);
    assert_eq!(
        std::fs::read_to_string(&nav).unwrap().contains("GAL  "),
        galileo,
        "GAL ionosphere header"
    );

    // coopnav spp and RTKLIB on the same files, same mask and models.
    let csv = tmp.path().join("spp.csv");
    let (code, _, stderr) = run(coopnav()
        .arg("spp")
        .arg(&obs)
        .arg(&nav)
        .args(["--elevation-mask", "10", "--out"])
        .arg(&csv));
    assert_eq!(code, 0, "{stderr}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (tow, x, y, z) = (
        col("gps_tow_s"),
        col("x_ecef_m"),
        col("y_ecef_m"),
        col("z_ecef_m"),
    );
    let ours: BTreeMap<i64, [f64; 3]> = lines
        .map(|l| {
            let f: Vec<f64> = l
                .split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect();
            ((f[tow] * 10.0).round() as i64, [f[x], f[y], f[z]])
        })
        .collect();
    let pos = rtklib_spp_systems(tmp.path(), &obs, &nav, navsys);
    let (mut n, mut worst) = (0usize, 0.0f64);
    for l in std::fs::read_to_string(&pos).unwrap().lines() {
        if l.starts_with('%') || l.trim().is_empty() {
            continue;
        }
        let f: Vec<f64> = l
            .split_whitespace()
            .take(5)
            .map(|v| v.parse().unwrap())
            .collect();
        let k = (f[1] * 10.0).round() as i64;
        let p = ours
            .get(&k)
            .unwrap_or_else(|| panic!("coopnav spp has no fix at tow {}", f[1]));
        let d = ((p[0] - f[2]).powi(2) + (p[1] - f[3]).powi(2) + (p[2] - f[4]).powi(2)).sqrt();
        worst = worst.max(d);
        n += 1;
    }
    eprintln!(
        "coopnav spp vs RTKLIB: {n} common epochs ({} ours), worst 3-D difference {worst:.4} m",
        ours.len()
    );
    assert!(
        n >= ours.len() * 99 / 100 && n > min_common,
        "RTKLIB solved {n}, coopnav {}",
        ours.len()
    );
    assert!(worst < SPP_VS_RTKLIB_BUDGET_M, "worst difference {worst} m");

    // georinex reads the same pseudo-ranges and ephemerides.
    let json = tmp.path().join("georinex.json");
    let (code, _, err) = run(std::process::Command::new(venv.join("bin/python"))
        .args(["-W", "ignore"])
        .arg(root.join("tests/py/georinex_dump.py"))
        .arg(&obs)
        .arg(&nav)
        .arg(&json));
    assert_eq!(code, 0, "georinex failed: {err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let t0 = log.epochs[0].time;
    let unix0 = t0.unix_utc_ns(0) as f64 / 1e9;
    let rows = v["obs"].as_array().unwrap();
    let n_obs: usize = log.epochs.iter().map(|e| e.sats.len()).sum();
    assert_eq!(
        rows.len(),
        n_obs,
        "georinex found a different number of pseudo-ranges"
    );
    // Epochs by their 0.1 s step from the first (an epoch without satellites is not written).
    let by_step: BTreeMap<i64, &coopnav::gnss::ObsEpoch> = (log.epochs.iter())
        .map(|e| ((e.time.diff_s(&t0) / 0.1).round() as i64, e))
        .collect();
    for r in rows {
        // georinex may truncate fractional seconds by up to 1 ms: round to the 0.1 s grid.
        let k = ((r["t_unix_s"].as_f64().unwrap() - unix0) / 0.1).round() as i64;
        let sat = coopnav::gnss::SatId::parse(r["sv"].as_str().unwrap()).unwrap();
        let s = by_step[&k]
            .sats
            .iter()
            .find(|s| s.sat == sat)
            .expect("satellite not in coopnav's read");
        assert!(
            (r["C1C"].as_f64().unwrap() - s.pseudorange_m).abs() < 5e-4,
            "{r}"
        );
        if let Some(snr) = s.snr_dbhz {
            assert!((r["S1C"].as_f64().unwrap() - snr).abs() < 5e-4, "{r}");
        }
    }
    let nav_data = coopnav::gnss::rinex::read_nav(&nav).unwrap();
    assert_eq!(
        v["nav"].as_array().unwrap().len(),
        nav_data.ephemerides.len()
    );
    let galileo_records = (v["nav"].as_array().unwrap().iter())
        .filter(|r| r["sv"].as_str().unwrap().starts_with('E') && r["SISA"].as_f64().is_some())
        .count();
    let ours = (nav_data.ephemerides.iter())
        .filter(|e| e.sat.system == coopnav::gnss::System::Galileo)
        .count();
    assert_eq!(galileo_records, ours);
    assert_eq!(ours > 0, galileo);
}

/// Longest the grid emulation may take before the kill test gives up (it takes ~6 s on one
/// idle core in release builds; this leaves room for a loaded machine and debug builds).
const KILL_TEST_LIMIT: std::time::Duration = std::time::Duration::from_secs(600);

/// Hashes of the files under `dir` whose names are final (not hidden), by relative path.
fn final_file_hashes(dir: &Path) -> BTreeMap<String, u64> {
    use std::hash::{Hash, Hasher};
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, u64>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') {
                continue;
            }
            if e.file_type().unwrap().is_dir() {
                walk(base, &e.path(), out);
            } else {
                let mut h = std::collections::hash_map::DefaultHasher::new();
                std::fs::read(e.path()).unwrap().hash(&mut h);
                let rel = e.path().strip_prefix(base).unwrap().display().to_string();
                out.insert(rel, h.finish());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Issue 6, section 3: `coopnav emulate` of the shipped grid (200 vehicles, ~100 MB of RINEX)
/// killed with SIGKILL (no clean-up can run) while it writes its files leaves no run directory
/// and no file that looks finished: only its temporary directory `.grid.tmp-PID`, which the
/// run finder skips, whose files with final names are complete, and which the rerun removes.
/// The kill waits for the first observation file to be committed (polled, no fixed sleep); if
/// the emulation ends before the poll sees it, it is tried again.
#[test]
fn a_killed_emulate_leaves_nothing_that_looks_finished() {
    use std::process::Stdio;
    use std::time::{Duration, Instant};
    let root = common::root();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("grid");
    let args = |out: &Path| {
        let mut c = coopnav();
        c.arg("emulate")
            .arg("--net")
            .arg(root.join("maps/grid.net.xml"))
            .arg("--fcd")
            .arg(root.join("traces/grid.fcd.xml.gz"))
            .args(["--preset", "realistic", "--seed", "3", "--quiet", "--out"])
            .arg(out)
            .stdout(Stdio::null())
            .stderr(Stdio::null());
        c
    };
    let listing = || -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    let mut killed = None;
    for _attempt in 0..3 {
        let mut child = args(&out).spawn().unwrap();
        let staging = tmp.path().join(format!(".grid.tmp-{}", child.id()));
        let t0 = Instant::now();
        let committed = || {
            std::fs::read_dir(staging.join("obs")).is_ok_and(|rd| {
                rd.filter_map(|e| e.ok())
                    .any(|e| !e.file_name().to_string_lossy().starts_with('.'))
            })
        };
        let was_killed = loop {
            if child.try_wait().unwrap().is_some() {
                break false;
            }
            if committed() {
                child.kill().unwrap();
                child.wait().unwrap();
                break true;
            }
            if t0.elapsed() > KILL_TEST_LIMIT {
                let _ = child.kill();
                let _ = child.wait();
                panic!("emulate wrote no observation file in {KILL_TEST_LIMIT:?}");
            }
            std::thread::sleep(Duration::from_millis(1));
        };
        if was_killed {
            killed = Some(staging);
            break;
        }
        // It finished first: start again from nothing.
        std::fs::remove_dir_all(&out).unwrap();
    }
    let staging = killed.expect("emulate finished three times before it could be killed");
    let name = staging.file_name().unwrap().to_string_lossy().into_owned();

    // Nothing with a final name beside the temporary directory; no manifest anywhere; no run
    // for the run finder.
    assert_eq!(
        listing(),
        std::slice::from_ref(&name),
        "the killed emulate left more"
    );
    assert!(!out.exists());
    let before = final_file_hashes(&staging);
    assert!(!before.contains_key("manifest.json"));
    assert!(
        coopnav::pipeline::find_runs(tmp.path()).unwrap().is_empty(),
        "the temporary directory passes for a run"
    );
    // The rerun removes the dead process's directory and writes the complete run; every file
    // the killed one had committed is byte-identical to the rerun's.
    let (code, _, err) = run(args(&out).stderr(Stdio::piped()));
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        listing(),
        ["grid"],
        "the stale temporary directory was not removed"
    );
    let after = final_file_hashes(&out);
    assert!(after.contains_key("manifest.json"));
    assert!(!before.is_empty());
    for (f, h) in &before {
        assert_eq!(after.get(f), Some(h), "{f} was committed incomplete");
    }
}

/// The first `secs` seconds of the FCD trace `fcd` (plain or gzipped) written to `out`.
fn truncated_fcd(fcd: &Path, secs: f64, out: &Path) {
    use std::io::{BufRead, Read};
    let mut raw = Vec::new();
    std::fs::File::open(fcd)
        .unwrap()
        .read_to_end(&mut raw)
        .unwrap();
    let text = if fcd.extension().is_some_and(|e| e == "gz") {
        let mut s = String::new();
        flate2::read::GzDecoder::new(&raw[..])
            .read_to_string(&mut s)
            .unwrap();
        s
    } else {
        String::from_utf8(raw).unwrap()
    };
    let mut w = String::new();
    for line in text.as_bytes().lines() {
        let line = line.unwrap();
        if let Some(rest) = line.trim_start().strip_prefix("<timestep time=\"") {
            let t: f64 = rest.split('"').next().unwrap().parse().unwrap();
            if t > secs {
                break;
            }
        }
        if line.trim_start().starts_with("</fcd-export") {
            break;
        }
        w.push_str(&line);
        w.push('\n');
    }
    w.push_str("</fcd-export>\n");
    std::fs::write(out, w).unwrap();
}

/// Every number-like token of every file under `dir` is finite (no NaN or infinity in the
/// RINEX, CSV or JSON outputs); returns how many files were read.
fn assert_no_nan(dir: &Path) -> usize {
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            n += assert_no_nan(&e.path());
            continue;
        }
        let text = std::fs::read_to_string(e.path()).unwrap();
        for tok in text.split(|c: char| c == ',' || c == ':' || c.is_whitespace()) {
            if let Ok(v) = tok.parse::<f64>() {
                assert!(v.is_finite(), "{}: {tok:?}", e.path().display());
            }
        }
        n += 1;
    }
    n
}

/// `emulate --preset urban` works on every shipped scenario (the first 30 s of its trace),
/// with no NaN or infinity in any file: the motorway with the buildings of its OSM source
/// (`maps/motorway.poly.xml`, recorded in the manifest), the others with the city-block
/// model, whose streets give NLOS pseudo-ranges on the grid and the city.
#[test]
fn urban_preset_emulates_every_shipped_scenario() {
    let root = common::root();
    let tmp = tempfile::tempdir().unwrap();
    let mut names: Vec<String> = std::fs::read_dir(root.join("maps"))
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            n.strip_suffix(".net.xml").map(str::to_string)
        })
        .collect();
    names.sort();
    assert_eq!(names.len(), 7, "{names:?}");
    for name in &names {
        let fcd = ["xml", "xml.gz"]
            .iter()
            .map(|e| root.join(format!("traces/{name}.fcd.{e}")))
            .find(|p| p.is_file())
            .unwrap();
        let short = tmp.path().join(format!("{name}.fcd.xml"));
        truncated_fcd(&fcd, 30.0, &short);
        let out = tmp.path().join(name);
        let (code, _, stderr) = run(coopnav()
            .arg("emulate")
            .arg("--net")
            .arg(root.join(format!("maps/{name}.net.xml")))
            .arg("--fcd")
            .arg(&short)
            .args(["--preset", "urban", "--seed", "2", "--quiet", "--out"])
            .arg(&out));
        assert_eq!(code, 0, "{name}: {stderr}");
        assert!(assert_no_nan(&out) > 4, "{name}");
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap())
                .unwrap();
        let poly = root.join(format!("maps/{name}.poly.xml")).is_file();
        assert_eq!(m.get("buildings_path").is_some(), poly, "{name}");
        assert!(m["config"]["urban"].is_object(), "{name}");
        let truth = coopnav::gnss::truth::read_truth(&out).unwrap();
        if name == "grid" || name == "city" {
            assert!(truth.has_nlos(), "{name}: no NLOS pseudo-range");
        }
    }
}
