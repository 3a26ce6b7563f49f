//! Integration tests: gnss (RINEX readers and writers, single-point positioning), checked
//! against programs nobody here wrote: RTKLIB's rnx2rtkp and georinex.
use super::common;
use coopnav::frames::{ecef_to_geodetic, Geodetic, GpsTime, LocalFrame};
use coopnav::gnss::observation::{light_time_geometry, Atmosphere};
use coopnav::gnss::orbit::sat_state;
use coopnav::gnss::rinex::{read_nav, read_obs, write_nav, write_obs, ObsWriteOptions};
use coopnav::gnss::{NavData, ObsEpoch, ObsHeader, ObsLog, SatId, SatObs, System, Systems, C_MPS};
use coopnav::testkit::{KLOBUCHAR_ALPHA as ALPHA, KLOBUCHAR_BETA as BETA};
use nalgebra::Vector3;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Done-when budget of issue 3: coopnav spp's mean position on a real receiver's file agrees
/// with RTKLIB's within 0.1 m horizontally.
const MAX_MEAN_HORIZONTAL_OFFSET_VS_RTKLIB_M: f64 = 0.1;
/// Same models as RTKLIB on the same file: the mean vertical offset should be as small as
/// the horizontal one (measured 0.0001 m); 0.1 m leaves room for rounding of the .pos file.
const MAX_MEAN_VERTICAL_OFFSET_VS_RTKLIB_M: f64 = 0.1;
/// Synthetic files whose pseudo-ranges carry exactly the broadcast models' delays: RTKLIB
/// and coopnav use the same models, so they agree to the .pos file's 0.1 mm resolution
/// (measured 0.0000 m); 1 cm leaves room for RTKLIB's own rounding of the RINEX values.
const MAX_SYNTHETIC_RTKLIB_VS_COOPNAV_M: f64 = 0.01;
/// ... and both recover the true static position to within the pseudo-ranges' 1 mm
/// rounding and the second-order terms of the linearised Sagnac correction (measured
/// 1.6 mm).
const MAX_SYNTHETIC_ERROR_VS_TRUTH_M: f64 = 0.01;

/// RTKLIB's configuration for GPS L1 single-point positioning with the broadcast iono and
/// Saastamoinen tropo corrections (its defaults leave both off).
fn rtklib_conf(dir: &Path, mask_deg: f64) -> PathBuf {
    let p = dir.join("spp.conf");
    std::fs::write(
        &p,
        format!(
            "pos1-posmode       =single\npos1-frequency     =l1\npos1-soltype       =forward\n\
             pos1-elmask        ={mask_deg}\npos1-ionoopt       =brdc\npos1-tropopt       =saas\n\
             pos1-sateph        =brdc\npos1-navsys        =1\nout-solformat      =xyz\n\
             out-outhead        =on\nout-timesys        =gpst\nout-timeform       =tow\n"
        ),
    )
    .unwrap();
    p
}

/// The key epochs are matched by: seconds of week on a 0.1 s grid (the emulator's 10 Hz).
/// RTKLIB tags a solution with the receiver time minus the estimated clock bias (0759's
/// receiver clock runs several milliseconds off), coopnav with the receiver's time tag.
fn epoch_key(tow_s: f64) -> i64 {
    (tow_s * 10.0).round() as i64
}

/// An RTKLIB solution file (`out-solformat=xyz`): epoch key -> ECEF position.
fn read_rtklib_pos(path: &Path) -> BTreeMap<i64, Vector3<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = BTreeMap::new();
    for l in text
        .lines()
        .filter(|l| !l.starts_with('%') && !l.trim().is_empty())
    {
        let f: Vec<&str> = l.split_whitespace().collect();
        // "YYYY/MM/DD HH:MM:SS.SSS x y z ..." (hms) or "WEEK TOW x y z ..." (tow).
        let (tow, rest) = if f[0].contains('/') {
            let hms: Vec<f64> = f[1].split(':').map(|v| v.parse().unwrap()).collect();
            let ymd: Vec<u32> = f[0].split('/').map(|v| v.parse().unwrap()).collect();
            let t = GpsTime::from_calendar(
                ymd[0] as i64,
                ymd[1],
                ymd[2],
                hms[0] as u32,
                hms[1] as u32,
                hms[2],
            );
            (t.tow_s, &f[2..])
        } else {
            (f[1].parse::<f64>().unwrap(), &f[2..])
        };
        let p: Vec<f64> = rest[..3].iter().map(|v| v.parse().unwrap()).collect();
        out.insert(epoch_key(tow), Vector3::new(p[0], p[1], p[2]));
    }
    out
}

/// coopnav spp's CSV: epoch key -> (ECEF position, num_sats, hdop).
fn read_spp_csv(path: &Path) -> BTreeMap<i64, (Vector3<f64>, usize, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "gps_week",
        "gps_tow_s",
        "x_ecef_m",
        "y_ecef_m",
        "z_ecef_m",
        "lat_deg",
        "lon_deg",
        "height_m",
        "num_sats",
        "hdop",
    ] {
        assert!(head.contains(&col), "column {col} missing from {head:?}");
    }
    let idx = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let mut out = BTreeMap::new();
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let v = |n: &str| f[idx(n)].parse::<f64>().unwrap();
        for x in &f {
            assert!(
                !x.contains("NaN") && !x.contains("inf"),
                "non-finite value in {l}"
            );
        }
        out.insert(
            epoch_key(v("gps_tow_s")),
            (
                Vector3::new(v("x_ecef_m"), v("y_ecef_m"), v("z_ecef_m")),
                v("num_sats") as usize,
                v("hdop"),
            ),
        );
    }
    out
}

fn mean(v: impl Iterator<Item = Vector3<f64>>) -> Vector3<f64> {
    let (s, n) = v.fold((Vector3::zeros(), 0usize), |(s, n), p| (s + p, n + 1));
    s / n as f64
}

fn run_spp(obs: &Path, navs: &[&Path], out: &Path, mask: f64) {
    let (code, _, err) = common::run(
        common::coopnav()
            .arg("spp")
            .arg(obs)
            .args(navs)
            .arg("--out")
            .arg(out)
            .arg("--elevation-mask")
            .arg(mask.to_string()),
    );
    assert_eq!(code, 0, "coopnav spp failed: {err}");
}

/// Compares coopnav spp with RTKLIB's stored solution of a real file; returns the mean
/// offset (E, N, U) in metres and the epoch counts.
fn compare_real(obs: &Path, nav: &Path, rtklib: &Path, name: &str) -> (Vector3<f64>, usize, usize) {
    let c = compare_real_navs(obs, &[nav], &[nav], rtklib, "spp.conf", name);
    (c.mean_enu_m, c.ours, c.theirs)
}

/// coopnav spp against RTKLIB on one real file.
struct RealComparison {
    /// Mean of coopnav's fixes minus mean of RTKLIB's, on RTKLIB's epochs (E, N, U; m).
    mean_enu_m: Vector3<f64>,
    /// Mean over RTKLIB's epochs of the 3-D distance between the two fixes (m).
    mean_distance_m: f64,
    /// Largest such distance (m).
    max_distance_m: f64,
    /// Epochs coopnav solved.
    ours: usize,
    /// Epochs RTKLIB solved.
    theirs: usize,
}

/// [`compare_real`] with the navigation files `navs` for coopnav and `rtklib_navs` for the
/// fresh RTKLIB run (checked against the stored solution `rtklib`, made with `conf` beside
/// it).
fn compare_real_navs(
    obs: &Path,
    navs: &[&Path],
    rtklib_navs: &[&Path],
    rtklib: &Path,
    conf: &str,
    name: &str,
) -> RealComparison {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join(format!("{name}.csv"));
    run_spp(obs, navs, &csv, 15.0);
    let ours = read_spp_csv(&csv);
    let theirs = read_rtklib_pos(rtklib);
    // The stored solution is what the installed rnx2rtkp computes with the stored config.
    let conf = rtklib.parent().unwrap().join(conf);
    let fresh = dir.path().join(format!("{name}_rtklib.pos"));
    let (code, _, err) = common::run(
        std::process::Command::new("rnx2rtkp")
            .arg("-k")
            .arg(&conf)
            .arg("-o")
            .arg(&fresh)
            .arg(obs)
            .args(rtklib_navs),
    );
    assert_eq!(code, 0, "rnx2rtkp failed: {err}");
    let fresh = read_rtklib_pos(&fresh);
    assert_eq!(
        fresh.len(),
        theirs.len(),
        "{name}: installed RTKLIB differs from the stored solution"
    );
    for (k, p) in &fresh {
        assert!(
            (p - theirs[k]).norm() < 1e-3,
            "{name}: installed RTKLIB differs at {k}"
        );
    }
    let missing: Vec<_> = theirs.keys().filter(|k| !ours.contains_key(k)).collect();
    assert!(
        missing.is_empty(),
        "{name}: epochs RTKLIB solves but coopnav does not: {missing:?}"
    );
    let m_ours = mean(theirs.keys().map(|k| ours[k].0));
    let m_theirs = mean(theirs.values().copied());
    let frame = LocalFrame::new(ecef_to_geodetic(&m_theirs));
    let d = frame.rotate_to_enu(&(m_ours - m_theirs));
    let dist: Vec<f64> = theirs.iter().map(|(k, p)| (ours[k].0 - p).norm()).collect();
    let c = RealComparison {
        mean_enu_m: d,
        mean_distance_m: dist.iter().sum::<f64>() / dist.len() as f64,
        max_distance_m: dist.iter().copied().fold(0.0, f64::max),
        ours: ours.len(),
        theirs: theirs.len(),
    };
    eprintln!(
        "{name}: coopnav {} epochs, RTKLIB {}; mean offset E {:.4} N {:.4} U {:.4} m; 3-D \
         distance mean {:.4} m, max {:.4} m",
        c.ours, c.theirs, d.x, d.y, d.z, c.mean_distance_m, c.max_distance_m
    );
    c
}

/// Issue 15's target: GPS + Galileo fixes agree with RTKLIB's (navsys = 9) within this in
/// the mean, on the same epochs (m).
const MAX_MEAN_GPS_GALILEO_DISTANCE_VS_RTKLIB_M: f64 = 0.1;

/// What separates coopnav's GPS + Galileo model from RTKLIB 2.4.3's when both use the same
/// group delays: RTKLIB's 0.1 mm output rounding (m).
const SAME_MODEL_DISTANCE_M: f64 = 1e-3;

/// GPS + Galileo on the real NYA1 file with its GPS and Galileo NAV files: coopnav spp agrees
/// with RTKLIB 2.4.3 (`spp_gps_gal.conf`, navsys = 9) within 0.1 m in the mean. The remaining
/// difference is one thing: RTKLIB takes each Galileo satellite's BGD from its first record
/// in the NAV data (`gettgd`), coopnav from the record it selects (the BGDs of NYA1's day
/// change by up to 0.7 ns across records). With the NAV file rewritten so that every record
/// carries RTKLIB's BGD, the two agree to RTKLIB's output rounding: the orbit, clock,
/// ephemeris selection, inter-system bias, weights and validation are the same.
#[test]
#[cfg_attr(
    any(coopnav_no_testdata, coopnav_no_rnx2rtkp),
    ignore = "needs ../shared/testdata beside the checkout and RTKLIB's rnx2rtkp"
)]
fn spp_gps_galileo_agrees_with_rtklib_on_the_real_mixed_file() {
    common::require_rnx2rtkp();
    let td = common::testdata();
    let r = td.join("rinex/nya1_2024124");
    let obs = r.join("NYA100NOR_S_20241240000_01H_30S_MO.rnx");
    let gn = r.join("NYA100NOR_S_20241240000_01D_GN.rnx");
    let en = r.join("NYA100NOR_S_20241240000_01D_EN.rnx");
    let stored = td.join("rinex/rtklib_baseline/nya1_spp_gps_gal_xyz.pos");
    let navs = [gn.as_path(), en.as_path()];
    let c = compare_real_navs(&obs, &navs, &navs, &stored, "spp_gps_gal.conf", "nya1 G+E");
    assert!(c.ours >= c.theirs);
    assert!(
        c.mean_distance_m < MAX_MEAN_GPS_GALILEO_DISTANCE_VS_RTKLIB_M,
        "mean 3-D difference {} m",
        c.mean_distance_m
    );
    // The GPS + Galileo fixes use Galileo: they differ from the GPS-only ones.
    let gps_only = read_rtklib_pos(&td.join("rinex/rtklib_baseline/nya1_spp_xyz.pos"));
    let both = read_rtklib_pos(&stored);
    assert!(both.iter().any(|(k, p)| (p - gps_only[k]).norm() > 0.1));

    // RTKLIB's BGDs: each satellite's first record in its order (transmission time, toe).
    let mut nav = read_nav(&en).unwrap();
    let key = |e: &coopnav::gnss::Ephemeris| {
        (
            e.week as f64 * 604_800.0 + e.transmission_time_s,
            e.week as f64 * 604_800.0 + e.toe_s,
        )
    };
    let mut first: BTreeMap<SatId, ((f64, f64), f64, f64)> = BTreeMap::new();
    for e in &nav.ephemerides {
        let f = first.entry(e.sat).or_insert((key(e), e.tgd_s, e.iodc));
        if key(e) < f.0 {
            *f = (key(e), e.tgd_s, e.iodc);
        }
    }
    for e in &mut nav.ephemerides {
        (e.tgd_s, e.iodc) = (first[&e.sat].1, first[&e.sat].2);
    }
    let dir = tempfile::tempdir().unwrap();
    let en2 = dir.path().join("EN_rtklib_bgd.rnx");
    write_nav(std::fs::File::create(&en2).unwrap(), &nav).unwrap();
    let c = compare_real_navs(
        &obs,
        &[gn.as_path(), en2.as_path()],
        &navs,
        &stored,
        "spp_gps_gal.conf",
        "nya1 G+E, RTKLIB's BGD",
    );
    assert!(
        c.max_distance_m < SAME_MODEL_DISTANCE_M,
        "largest 3-D difference {} m",
        c.max_distance_m
    );
    // --systems G on the same files is the GPS-only solution.
    let csv = dir.path().join("g.csv");
    let (code, _, err) = common::run(
        common::coopnav()
            .arg("spp")
            .arg(&obs)
            .args(navs)
            .args(["--systems", "G", "--out"])
            .arg(&csv),
    );
    assert_eq!(code, 0, "{err}");
    let g = read_spp_csv(&csv);
    for (k, p) in &gps_only {
        assert!((g[k].0 - p).norm() < SAME_MODEL_DISTANCE_M, "epoch {k}");
    }
}

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn spp_agrees_with_rtklib_on_real_rinex2_file() {
    let td = common::testdata();
    let r = td.join("rinex");
    let (d, ours, theirs) = compare_real(
        &r.join("rtklib_0759/07590920.05o"),
        &r.join("rtklib_0759/07590920.05n"),
        &r.join("rtklib_baseline/0759_spp_xyz.pos"),
        "0759",
    );
    assert!(ours >= theirs);
    assert!(
        d.xy().norm() < MAX_MEAN_HORIZONTAL_OFFSET_VS_RTKLIB_M,
        "{d}"
    );
    assert!(d.z.abs() < MAX_MEAN_VERTICAL_OFFSET_VS_RTKLIB_M, "{d}");
}

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn spp_agrees_with_rtklib_on_real_rinex3_mixed_file() {
    let td = common::testdata();
    let r = td.join("rinex/nya1_2024124");
    let (d, ours, theirs) = compare_real(
        &r.join("NYA100NOR_S_20241240000_01H_30S_MO.rnx"),
        &r.join("NYA100NOR_S_20241240000_01D_GN.rnx"),
        &td.join("rinex/rtklib_baseline/nya1_spp_xyz.pos"),
        "nya1",
    );
    assert!(ours >= theirs);
    assert!(
        d.xy().norm() < MAX_MEAN_HORIZONTAL_OFFSET_VS_RTKLIB_M,
        "{d}"
    );
    assert!(d.z.abs() < MAX_MEAN_VERTICAL_OFFSET_VS_RTKLIB_M, "{d}");
}

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn real_files_read_as_rinex_says() {
    let td = common::testdata();
    let r = td.join("rinex");
    let o2 = read_obs(r.join("rtklib_0759/07590920.05o")).unwrap();
    assert_eq!(o2.epochs.len(), 120);
    assert_eq!(o2.header.gps_obs_types, ["L1", "C1", "L2", "P2"]);
    let first = &o2.epochs[0];
    assert_eq!(first.sats.len(), 8);
    assert_eq!(
        (first.sats[0].sat.prn, first.sats[0].pseudorange_m),
        (3, 24_767_686.375)
    );
    let o3 = read_obs(r.join("nya1_2024124/NYA100NOR_S_20241240000_01H_30S_MO.rnx")).unwrap();
    assert_eq!(o3.epochs.len(), 120);
    // 36 satellites in the first epoch, 12 of them GPS and 8 Galileo (E1 code C1X; GLONASS
    // and BeiDou skipped).
    let sats = &o3.epochs[0].sats;
    let count = |sys| sats.iter().filter(|s| s.sat.system == sys).count();
    assert_eq!((count(System::Gps), count(System::Galileo)), (12, 8));
    assert_eq!(sats.len(), 20);
    assert_eq!(sats[0].sat, SatId::gps(27));
    assert_eq!(sats[0].doppler_hz, Some(314.898));
    let e02 = sats.iter().find(|s| s.sat == SatId::galileo(2)).unwrap();
    // RTKLIB reads the same E1 code (rnx2rtkp -x 4 trace of the first epoch).
    assert_eq!(e02.pseudorange_m, 25_291_799.656);
    assert_eq!(o3.header.galileo_obs_types.len(), 20);
    // The day's Galileo NAV file (RINEX 3.03): GAL ionosphere header and the I/NAV records.
    let ne = read_nav(r.join("nya1_2024124/NYA100NOR_S_20241240000_01D_EN.rnx")).unwrap();
    assert_eq!(ne.iono_gal, Some([139.5, -5.8594e-2, 1.4221e-2]));
    assert_eq!(ne.iono_alpha, None);
    assert_eq!(ne.ephemerides.len(), 711);
    let e08 = &ne.ephemerides[0];
    assert_eq!(e08.sat, SatId::galileo(8));
    assert_eq!(
        (
            e08.af0_s,
            e08.toe_s,
            e08.week,
            e08.codes_l2,
            e08.sv_accuracy_m
        ),
        (-2.645077765919e-4, 431_400.0, 2312, 513.0, 3.12)
    );
    assert_eq!(
        (e08.tgd_s, e08.iodc),
        (-5.587935447693e-9, -4.423782229424e-9)
    );
    // A GPS file and a Galileo file read together (coopnav spp NAV NAV).
    let mut both = read_nav(r.join("nya1_2024124/NYA100NOR_S_20241240000_01D_GN.rnx")).unwrap();
    both.merge(ne);
    assert_eq!(both.systems(), Systems::ALL);
    assert!(both.iono_alpha.is_some() && both.iono_gal.is_some());
    let n3 = read_nav(r.join("nya1_2024124/NYA100NOR_S_20241240000_01D_GN.rnx")).unwrap();
    assert_eq!(n3.leap_seconds, Some(18));
    assert_eq!(n3.iono_alpha.unwrap()[0], 1.9558e-08);
    let g27 = &n3.ephemerides[0];
    assert_eq!(
        (g27.sat.prn, g27.iode, g27.week, g27.toe_s),
        (27, 42.0, 2312, 439_200.0)
    );
    assert_eq!(g27.fit_interval_h, 4.0);
    let n2 = read_nav(r.join("rtklib_0759/07590920.05n")).unwrap();
    assert_eq!(n2.iono_beta.unwrap()[0], 8.806e4);
    assert_eq!(n2.ephemerides[0].sat.prn, 1);
    assert_eq!(n2.ephemerides[0].af0_s, 3.966595977540e-04);
}

// ---------------------------------------------------------------------------------------
// Synthetic files written by write_obs / write_nav, read by RTKLIB and georinex.

/// Where the synthetic receiver stands (a static antenna near Berlin).
fn receiver() -> Geodetic {
    Geodetic::from_degrees(52.52, 13.40, 45.0)
}

const T0_WEEK: i32 = 2312;
/// Epoch interval of the synthetic log (s).
const SYNTHETIC_DT_S: f64 = 0.1;
const T0_TOW_S: f64 = 432_000.0;
/// The test constellation at the start of the synthetic log.
fn synthetic_nav() -> NavData {
    coopnav::testkit::constellation(GpsTime::new(T0_WEEK, T0_TOW_S))
}

/// Exact pseudo-ranges of a static receiver whose clock is `clock_m` ahead: light time solved by
/// iteration, the satellite rotated by the Earth's turn during the travel, satellite clock
/// (with TGD), and the broadcast Klobuchar and Saastamoinen delays as the models give them.
fn synthetic_obs(nav: &NavData, n_epochs: usize, dt_s: f64, clock_m: f64) -> ObsLog {
    let rx_geo = receiver();
    let rx = rx_geo.to_ecef();
    let frame = LocalFrame::new(rx_geo);
    let atmosphere = Atmosphere::new(nav, true, true);
    let mut epochs = Vec::new();
    for k in 0..n_epochs {
        let t = GpsTime::new(T0_WEEK, T0_TOW_S + 600.0 + dt_s * k as f64);
        // The time tag carries the receiver clock error, as in a real receiver: the signal
        // arrives at the true time t - clock / c.
        let t_true = t.add_s(-clock_m / C_MPS);
        let mut sats = Vec::new();
        for e in &nav.ephemerides {
            let (st, rho, _) = light_time_geometry(e, &t_true, &rx);
            let l = frame.rotate_to_enu(&(st.pos_m - rx).normalize());
            let el = l.z.asin();
            let az = l.x.atan2(l.y);
            if el < 10f64.to_radians() {
                continue;
            }
            let (iono, tropo) = atmosphere.delays_m(&rx_geo, az, el, t.tow_s);
            let pr = rho + clock_m - C_MPS * st.clock_s + iono + tropo;
            sats.push(SatObs {
                sat: e.sat,
                pseudorange_m: (pr * 1000.0).round() / 1000.0,
                doppler_hz: Some(-1000.0 + e.sat.prn as f64 * 37.125),
                snr_dbhz: Some(30.0 + (e.sat.prn % 20) as f64),
            });
        }
        epochs.push(ObsEpoch {
            time: t,
            flag: 0,
            sats,
        });
    }
    ObsLog {
        header: ObsHeader {
            marker_name: "SYNTH".into(),
            approx_position_m: Some([rx.x, rx.y, rx.z]),
            interval_s: Some(dt_s),
            ..Default::default()
        },
        epochs,
        zero_pseudoranges: 0,
    }
}

/// Writes the synthetic OBS and NAV into `dir`; returns their paths and the log.
fn write_synthetic(dir: &Path) -> (PathBuf, PathBuf, ObsLog, NavData) {
    let nav = synthetic_nav();
    // 10 Hz, the emulator's default rate: fractional epoch seconds must survive both readers.
    let log = synthetic_obs(&nav, 30, SYNTHETIC_DT_S, 3_000.0);
    let obs_path = dir.join("SYNTH00XXX_R_20241240010_01M_01S_GO.rnx");
    let nav_path = dir.join("SYNTH00XXX_R_20241240000_01H_GN.rnx");
    let mut f = coopnav::util::AtomicFile::create(&obs_path).unwrap();
    write_obs(&mut f, &log, &ObsWriteOptions::default()).unwrap();
    f.commit().unwrap();
    let mut f = coopnav::util::AtomicFile::create(&nav_path).unwrap();
    write_nav(&mut f, &nav).unwrap();
    f.commit().unwrap();
    (obs_path, nav_path, log, nav)
}

#[test]
fn rtklib_solves_our_rinex_like_coopnav_and_the_truth() {
    let dir = tempfile::tempdir().unwrap();
    let (obs, nav, log, _) = write_synthetic(dir.path());
    let truth = receiver().to_ecef();
    let csv = dir.path().join("spp.csv");
    run_spp(&obs, &[nav.as_path()], &csv, 15.0);
    let ours = read_spp_csv(&csv);
    assert_eq!(
        ours.len(),
        log.epochs.len(),
        "coopnav must solve every synthetic epoch"
    );
    for (p, n, hdop) in ours.values() {
        assert!(
            (p - truth).norm() < MAX_SYNTHETIC_ERROR_VS_TRUTH_M,
            "coopnav off truth by {}",
            (p - truth).norm()
        );
        assert!(*n >= 6 && *hdop > 0.0 && *hdop < 5.0);
    }
    let conf = rtklib_conf(dir.path(), 15.0);
    let pos = dir.path().join("rtklib.pos");
    let (code, _, err) = common::run(
        std::process::Command::new("rnx2rtkp")
            .arg("-k")
            .arg(&conf)
            .arg("-o")
            .arg(&pos)
            .arg(&obs)
            .arg(&nav),
    );
    assert_eq!(code, 0, "rnx2rtkp failed: {err}");
    let theirs = read_rtklib_pos(&pos);
    assert_eq!(
        theirs.len(),
        log.epochs.len(),
        "RTKLIB solved {} of {} epochs",
        theirs.len(),
        log.epochs.len()
    );
    let mut worst: f64 = 0.0;
    let worst_truth_ours = ours
        .values()
        .map(|(p, ..)| (p - truth).norm())
        .fold(0.0, f64::max);
    let worst_truth_rtklib = theirs
        .values()
        .map(|p| (p - truth).norm())
        .fold(0.0, f64::max);
    eprintln!("synthetic: worst error vs truth: coopnav {worst_truth_ours:.4} m, RTKLIB {worst_truth_rtklib:.4} m");
    for (tow, p) in &theirs {
        assert!(
            (p - truth).norm() < MAX_SYNTHETIC_ERROR_VS_TRUTH_M,
            "RTKLIB off truth by {}",
            (p - truth).norm()
        );
        let q = ours.get(tow).expect("epoch missing from coopnav").0;
        worst = worst.max((p - q).norm());
    }
    eprintln!("synthetic: RTKLIB vs coopnav worst epoch {worst:.4} m");
    assert!(worst < MAX_SYNTHETIC_RTKLIB_VS_COOPNAV_M);
}

#[test]
#[cfg_attr(
    coopnav_no_venv,
    ignore = "needs the Python virtualenv (.ci/install.sh, or COOPNAV_VENV)"
)]
fn georinex_reads_our_rinex_to_the_same_values() {
    let venv = common::venv();
    let dir = tempfile::tempdir().unwrap();
    let (obs, nav, log, navdata) = write_synthetic(dir.path());
    let out = dir.path().join("georinex.json");
    let (code, _, err) = common::run(
        std::process::Command::new(venv.join("bin/python"))
            .arg("-W")
            .arg("ignore")
            .arg(common::root().join("tests/py/georinex_dump.py"))
            .arg(&obs)
            .arg(&nav)
            .arg(&out),
    );
    assert_eq!(code, 0, "georinex failed: {err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    // Observations: (epoch index, PRN) -> C1C, D1C, S1C.
    let rows = v["obs"].as_array().unwrap();
    let n_expected: usize = log.epochs.iter().map(|e| e.sats.len()).sum();
    assert_eq!(
        rows.len(),
        n_expected,
        "georinex found a different number of observations"
    );
    let t0 = log.epochs[0].time;
    for r in rows {
        // georinex may truncate fractional seconds by up to 1 ms: round to the epoch grid.
        let k = ((r["t_unix_s"].as_f64().unwrap() - unix_s(&t0)) / SYNTHETIC_DT_S).round() as usize;
        let prn: u8 = r["sv"].as_str().unwrap()[1..].parse().unwrap();
        let s = log.epochs[k]
            .sats
            .iter()
            .find(|s| s.sat.prn == prn)
            .expect("satellite not written");
        assert!(
            (r["C1C"].as_f64().unwrap() - s.pseudorange_m).abs() < 5e-4,
            "{r}"
        );
        assert!(
            (r["D1C"].as_f64().unwrap() - s.doppler_hz.unwrap()).abs() < 5e-4,
            "{r}"
        );
        assert!(
            (r["S1C"].as_f64().unwrap() - s.snr_dbhz.unwrap()).abs() < 5e-4,
            "{r}"
        );
    }
    // Ephemerides: every field georinex names, relative agreement 1e-11 (D19.12 keeps 13
    // significant digits).
    let ephs = v["nav"].as_array().unwrap();
    assert_eq!(ephs.len(), navdata.ephemerides.len());
    for g in ephs {
        let prn: u8 = g["sv"].as_str().unwrap()[1..].parse().unwrap();
        let e = navdata
            .ephemerides
            .iter()
            .find(|e| e.sat.prn == prn)
            .unwrap();
        let pairs = [
            ("SVclockBias", e.af0_s),
            ("SVclockDrift", e.af1),
            ("SVclockDriftRate", e.af2),
            ("IODE", e.iode),
            ("Crs", e.crs_m),
            ("DeltaN", e.delta_n_rad_s),
            ("M0", e.m0_rad),
            ("Cuc", e.cuc_rad),
            ("Eccentricity", e.e),
            ("Cus", e.cus_rad),
            ("sqrtA", e.sqrt_a),
            ("Toe", e.toe_s),
            ("Cic", e.cic_rad),
            ("Omega0", e.omega0_rad),
            ("Cis", e.cis_rad),
            ("Io", e.i0_rad),
            ("Crc", e.crc_m),
            ("omega", e.omega_rad),
            ("OmegaDot", e.omega_dot_rad_s),
            ("IDOT", e.idot_rad_s),
            ("GPSWeek", e.week as f64),
            ("SVacc", e.sv_accuracy_m),
            ("health", e.sv_health),
            ("TGD", e.tgd_s),
            ("IODC", e.iodc),
            ("TransTime", e.transmission_time_s),
        ];
        for (name, want) in pairs {
            let got = g[name]
                .as_f64()
                .unwrap_or_else(|| panic!("georinex has no {name}: {g}"));
            assert!(
                (got - want).abs() <= 1e-11 * want.abs().max(1e-20),
                "G{prn:02} {name}: georinex {got}, ours {want}"
            );
        }
    }
    let alpha: Vec<f64> = v["alpha"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let beta: Vec<f64> = v["beta"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(alpha, ALPHA);
    assert_eq!(beta, BETA);
}

/// A GPS time as Unix seconds in the GPS scale (what georinex's datetime64 epochs hold).
fn unix_s(t: &GpsTime) -> f64 {
    315_964_800.0 + t.total_s()
}

#[test]
fn written_files_are_byte_identical_for_the_same_data() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let (oa, na, ..) = write_synthetic(a.path());
    let (ob, nb, ..) = write_synthetic(b.path());
    assert_eq!(std::fs::read(oa).unwrap(), std::fs::read(ob).unwrap());
    assert_eq!(std::fs::read(na).unwrap(), std::fs::read(nb).unwrap());
}

// ---------------------------------------------------------------------------------------
// Malformed RINEX: file:line errors, exit code 2, never a panic.

fn data(name: &str) -> PathBuf {
    common::root().join("tests/data/rinex").join(name)
}

/// (file, the line the error must name, a phrase the message must contain)
const MALFORMED_OBS: &[(&str, usize, &str)] = &[
    ("obs_truncated_epoch.rnx", 0, "truncated"),
    ("obs_bad_column.rnx", 0, "observation value"),
    ("obs_unknown_version.rnx", 1, "supported RINEX version"),
    ("obs_no_end_of_header.rnx", 0, "END OF HEADER"),
    ("obs_nan.rnx", 0, "finite number"),
    ("obs_v2_truncated.11o", 0, "truncated"),
    ("obs_bad_epoch_flag.rnx", 0, "epoch flag"),
];

#[test]
fn malformed_rinex_gives_file_line_errors_and_exit_2() {
    let nav_ok = data("nav_ok.rnx");
    for &(name, _, phrase) in MALFORMED_OBS {
        let path = data(name);
        let (code, out, err) = common::run(common::coopnav().arg("spp").arg(&path).arg(&nav_ok));
        assert_eq!(code, 2, "{name}: exit {code}, stderr {err}");
        assert!(out.is_empty());
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{name}: not one line: {err}");
        let msg = lines[0];
        assert!(msg.starts_with("coopnav: error: "), "{msg}");
        let loc = format!("{}:{}", path.display(), expected_line(&path, name));
        assert!(msg.contains(&loc), "{name}: '{msg}' does not name {loc}");
        assert!(msg.contains(phrase), "{name}: '{msg}' lacks '{phrase}'");
        assert!(!msg.contains("panicked"));
    }
}

/// The line a malformed test file's error must name: given in the file itself as a COMMENT
/// `expect error at line N` (or the table's number when non-zero).
fn expected_line(path: &Path, name: &str) -> usize {
    if let Some(&(_, l, _)) = MALFORMED_OBS
        .iter()
        .chain(MALFORMED_NAV)
        .find(|(n, l, _)| *n == name && *l > 0)
    {
        return l;
    }
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .find_map(|l| l.split("expect error at line ").nth(1))
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{name}: no 'expect error at line N' comment"))
}

const MALFORMED_NAV: &[(&str, usize, &str)] = &[
    ("nav_truncated.rnx", 0, "truncated"),
    ("nav_bad_column.rnx", 0, "orbit parameter"),
    ("nav_unknown_version.rnx", 1, "supported RINEX version"),
    ("nav_no_end_of_header.rnx", 0, "END OF HEADER"),
    ("nav_nan.rnx", 0, "finite number"),
];

#[test]
fn malformed_nav_gives_file_line_errors_and_exit_2() {
    let obs_ok = data("obs_ok.rnx");
    for &(name, _, phrase) in MALFORMED_NAV {
        let path = data(name);
        let (code, _, err) = common::run(common::coopnav().arg("spp").arg(&obs_ok).arg(&path));
        assert_eq!(code, 2, "{name}: exit {code}, stderr {err}");
        let msg = err.trim_end();
        assert_eq!(msg.lines().count(), 1, "{msg}");
        let loc = format!("{}:{}", path.display(), expected_line(&path, name));
        assert!(msg.contains(&loc), "{name}: '{msg}' does not name {loc}");
        assert!(msg.contains(phrase), "{name}: '{msg}' lacks '{phrase}'");
    }
}

#[test]
fn tolerant_reader_accepts_what_real_receivers_write() {
    // Event records, header lines inside the data, cycle slip records, COMMENTs in the
    // header, `.000` missing values, other systems (GLONASS skipped, Galileo kept with its
    // own observation types), D exponents: all in one file each.
    let o = read_obs(data("obs_tolerant.rnx")).unwrap();
    assert_eq!(o.epochs.len(), 2, "{:?}", o.epochs);
    assert_eq!(
        o.epochs[0]
            .sats
            .iter()
            .map(|s| s.sat.to_string())
            .collect::<Vec<_>>(),
        ["G01", "E11", "G03"]
    );
    let e11 = o.epochs[0].sats[1];
    assert_eq!(
        (e11.pseudorange_m, e11.snr_dbhz),
        (23_000_000.0, Some(42.0))
    );
    assert_eq!(o.header.galileo_obs_types, ["C1X", "L1X", "S1X"]);
    assert_eq!(o.epochs[1].sats.len(), 2);
    assert_eq!(o.epochs[1].sats[1].doppler_hz, None);
    let o2 = read_obs(data("obs_tolerant_v2.11o")).unwrap();
    assert_eq!(o2.epochs.len(), 2);
    assert_eq!(o2.epochs[0].sats.len(), 13);
    assert_eq!(o2.epochs[1].sats.len(), 1);
    // Two GPS records and one Galileo record kept, the GLONASS record skipped.
    let n = read_nav(data("nav_ok.rnx")).unwrap();
    assert_eq!(n.ephemerides.len(), 3);
    assert_eq!(n.systems(), Systems::ALL);
    let n2 = read_nav(data("nav_tolerant_v2.11n")).unwrap();
    assert_eq!(n2.ephemerides.len(), 1);
    assert_eq!(n2.ephemerides[0].sqrt_a, 5153.63647842);
}

/// Satellite positions and clocks of the first epoch of 07590920.05o as RTKLIB 2.4.3 computes
/// them (`rnx2rtkp -x 4` trace, `satposs`): PRN, transmission time (seconds of week 1316,
/// printed to 1 us), ECEF position (m), clock without TGD (ns).
const RTKLIB_SATPOS_0759: &[(u8, f64, [f64; 3], f64)] = &[
    (
        3,
        518_399.917287,
        [-24_595_184.341, -10_320_589.582, 1_244_218.674],
        96_721.355,
    ),
    (
        7,
        518_399.918873,
        [10_026_487.690, 18_601_864.069, 16_597_421.854],
        -136_066.263,
    ),
    (
        8,
        518_399.921947,
        [-683_949.793, 26_351_230.765, 79_787.480],
        -25_143.048,
    ),
    (
        11,
        518_399.932038,
        [-14_822_915.660, 8_930_208.368, 20_079_386.097],
        210_127.473,
    ),
    (
        19,
        518_399.924589,
        [-23_358_517.500, -5_407_967.004, 11_505_396.179],
        -17_455.662,
    ),
    (
        20,
        518_399.928139,
        [-23_036_169.086, 13_172_079.739, 766_984.165],
        -75_357.307,
    ),
    (
        24,
        518_399.925688,
        [-4_410_870.939, 25_703_724.499, 4_806_330.195],
        5_949.333,
    ),
    (
        28,
        518_399.928092,
        [-2_383_676.578, 17_483_698.398, 19_982_740.575],
        46_887.234,
    ),
];
/// The trace prints times to 1 us: at 4 km/s that is up to 2 mm of along-track position;
/// positions are printed to 1 mm.
const MAX_SATPOS_VS_RTKLIB_M: f64 = 0.005;
/// Clocks are printed to 1 ps; the 1 us time rounding changes a clock by far less.
const MAX_SATCLOCK_VS_RTKLIB_NS: f64 = 0.002;

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn orbits_and_clocks_match_rtklib_on_a_real_nav_file() {
    let td = common::testdata();
    let nav = read_nav(td.join("rinex/rtklib_0759/07590920.05n")).unwrap();
    for &(prn, tow, pos, dts_ns) in RTKLIB_SATPOS_0759 {
        let t = GpsTime::new(1316, tow);
        let eph = coopnav::gnss::orbit::select_ephemeris(
            &nav.ephemerides,
            coopnav::gnss::SatId::gps(prn),
            &t,
        )
        .unwrap();
        let s = sat_state(eph, &t);
        let d = (s.pos_m - Vector3::from(pos)).norm();
        assert!(d < MAX_SATPOS_VS_RTKLIB_M, "G{prn:02}: {d} m from RTKLIB");
        let clock_ns = (s.clock_s + eph.tgd_s) * 1e9;
        assert!(
            (clock_ns - dts_ns).abs() < MAX_SATCLOCK_VS_RTKLIB_NS,
            "G{prn:02}: clock {clock_ns} ns, RTKLIB {dts_ns}"
        );
    }
}

/// With the height held to 5 cm, a fix's height may move from the constraint only by the
/// constraint's share of the vertical error: sigma_c^2 / (sigma_c^2 + sigma_v^2) times a few
/// metres, about 1 cm for NYA1's ~1 m vertical sigma; 0.1 m is that with margin.
const MAX_CONSTRAINED_HEIGHT_DEVIATION_M: f64 = 0.1;
/// The constrained fixes' mean stays on the station: RTKLIB's free mean is 0.07 m from the
/// header position horizontally (testdata README), the constraint moved it by 0.07 m.
const MAX_CONSTRAINED_MEAN_HORIZONTAL_VS_HEADER_M: f64 = 0.3;

#[test]
#[cfg_attr(
    coopnav_no_testdata,
    ignore = "needs ../shared/testdata beside the checkout"
)]
fn spp_height_constraint_holds_the_maps_height_on_a_real_file() {
    let td = common::testdata();
    let r = td.join("rinex/nya1_2024124");
    let obs = r.join("NYA100NOR_S_20241240000_01H_30S_MO.rnx");
    let header = Vector3::from(read_obs(&obs).unwrap().header.approx_position_m.unwrap());
    let h0 = ecef_to_geodetic(&header).height_m;
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("h.csv");
    let (code, _, err) = common::run(
        common::coopnav()
            .arg("spp")
            .arg(&obs)
            .arg(r.join("NYA100NOR_S_20241240000_01D_GN.rnx"))
            .arg("--out")
            .arg(&csv)
            .arg("--height")
            .arg(format!("{h0:.4}"))
            .arg("--height-sigma")
            .arg("0.05"),
    );
    assert_eq!(code, 0, "{err}");
    let fixes = read_spp_csv(&csv);
    assert_eq!(fixes.len(), 120);
    for (p, ..) in fixes.values() {
        let h = ecef_to_geodetic(p).height_m;
        assert!(
            (h - h0).abs() < MAX_CONSTRAINED_HEIGHT_DEVIATION_M,
            "height {h} vs {h0}"
        );
    }
    let m = mean(fixes.values().map(|(p, ..)| *p));
    let d = LocalFrame::new(ecef_to_geodetic(&header)).rotate_to_enu(&(m - header));
    assert!(
        d.xy().norm() < MAX_CONSTRAINED_MEAN_HORIZONTAL_VS_HEADER_M,
        "{d}"
    );
}
