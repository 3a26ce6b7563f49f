//! `coopnav spp OBS NAV...`: single-point positioning of every epoch of a RINEX observation
//! file (GPS, Galileo or both), written as CSV.
use anyhow::Context;
use coopnav::frames::ecef_to_geodetic;
use coopnav::frames::GpsTime;
use coopnav::gnss::rinex::{read_nav, read_obs};
use coopnav::gnss::spp::{solve_epoch, EphemerisCoverage, SppConfig, SppError};
use coopnav::gnss::{NavData, ObsLog, Systems};
use std::io::Write;
use std::path::Path;
use std::path::PathBuf;

/// Arguments of `coopnav spp`.
#[derive(Debug, clap::Args)]
pub struct SppArgs {
    /// RINEX observation file (2.1x or 3.0x; `.gz` accepted).
    pub obs: PathBuf,
    /// RINEX navigation file(s) with the broadcast ephemerides: one mixed file, or a GPS and
    /// a Galileo file of the same day (`..._GN.rnx ..._EN.rnx`), read together.
    #[arg(required = true, num_args = 1..)]
    pub nav: Vec<PathBuf>,
    /// Satellite systems to use: G (GPS), E (Galileo) or GE. Default: every system that both
    /// the observation file and the navigation files carry.
    #[arg(long, value_parser = Systems::parse)]
    pub systems: Option<Systems>,
    /// Output CSV file (written atomically); standard output when absent.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Elevation mask (degrees).
    #[arg(long, default_value_t = 15.0)]
    pub elevation_mask: f64,
    /// Fix the ellipsoidal height (m) with a pseudo-measurement of `--height-sigma`.
    #[arg(long)]
    pub height: Option<f64>,
    /// Standard deviation of the height constraint (m).
    #[arg(long, default_value_t = 0.1)]
    pub height_sigma: f64,
}

/// The CSV header `coopnav spp` writes (other tools read these names).
/// `excluded` lists the satellites fault detection left out of the epoch (`G05 G12`; empty
/// when none).
pub const CSV_HEADER: &str = "gps_week,gps_tow_s,x_ecef_m,y_ecef_m,z_ecef_m,lat_deg,lon_deg,height_m,clock_bias_m,num_sats,gdop,pdop,hdop,vdop,excluded";

fn config(args: &SppArgs) -> anyhow::Result<SppConfig> {
    if !(args.elevation_mask.is_finite() && (-10.0..90.0).contains(&args.elevation_mask)) {
        anyhow::bail!(
            "--elevation-mask must be between -10 and 90 degrees, got {}",
            args.elevation_mask
        );
    }
    let height_constraint = match args.height {
        Some(h) => {
            if !(h.is_finite() && args.height_sigma.is_finite() && args.height_sigma > 0.0) {
                anyhow::bail!("--height and --height-sigma must be finite, sigma positive");
            }
            Some((h, args.height_sigma))
        }
        None => None,
    };
    Ok(SppConfig {
        elevation_mask_deg: args.elevation_mask,
        height_constraint,
        ..SppConfig::default()
    })
}

/// Reads the navigation files into one [`NavData`] (ephemerides of all, header values of the
/// first file that has them).
pub fn read_navs(paths: &[PathBuf]) -> anyhow::Result<NavData> {
    let mut nav = NavData::default();
    for p in paths {
        let n = read_nav(p).context("reading the navigation file")?;
        nav.merge(n);
    }
    Ok(nav)
}

/// The systems `coopnav spp` uses: `--systems`, else those both the observations and the
/// navigation data carry (the observations' when they share none, so that the ephemeris check
/// says what is missing).
fn systems_used(asked: Option<Systems>, obs: &ObsLog, nav: &NavData) -> Systems {
    if let Some(s) = asked {
        return s;
    }
    let (o, n) = (obs.systems(), nav.systems());
    let both = Systems {
        gps: o.gps && n.gps,
        galileo: o.galileo && n.galileo,
    };
    if both.gps || both.galileo {
        both
    } else if o.gps || o.galileo {
        o
    } else {
        Systems::GPS
    }
}

/// Runs `coopnav spp`.
pub fn run(args: SppArgs) -> anyhow::Result<()> {
    let mut cfg = config(&args)?;
    let obs = read_obs(&args.obs).context("reading the observation file")?;
    let nav = read_navs(&args.nav)?;
    cfg.systems = systems_used(args.systems, &obs, &nav);
    let obs = obs.only(cfg.systems);
    let nav_names: Vec<String> = args.nav.iter().map(|p| p.display().to_string()).collect();
    check_ephemerides(
        "spp",
        std::slice::from_ref(&obs),
        std::slice::from_ref(&args.obs),
        &args.obs,
        &nav,
        Path::new(&nav_names.join(" + ")),
    )?;
    let mut csv = String::with_capacity(64 + 160 * obs.epochs.len());
    csv += CSV_HEADER;
    csv.push('\n');
    let mut prior = None;
    let mut solved = 0usize;
    let (mut exclusions, mut epochs_with_exclusions) = (0usize, 0usize);
    let mut failures: std::collections::BTreeMap<&'static str, usize> = Default::default();
    for ep in &obs.epochs {
        match solve_epoch(ep, &nav, &cfg, prior) {
            Ok(fix) => {
                let g = ecef_to_geodetic(&fix.pos_ecef_m);
                let p = fix.pos_ecef_m;
                let excluded: Vec<String> =
                    fix.excluded_sats.iter().map(|s| s.to_string()).collect();
                exclusions += excluded.len();
                epochs_with_exclusions += usize::from(!excluded.is_empty());
                csv += &format!(
                    "{},{:.3},{:.4},{:.4},{:.4},{:.9},{:.9},{:.4},{:.4},{},{:.3},{:.3},{:.3},{:.3},{}\n",
                    ep.time.week,
                    ep.time.tow_s,
                    p.x,
                    p.y,
                    p.z,
                    g.lat_deg(),
                    g.lon_deg(),
                    g.height_m,
                    fix.clock_bias_m,
                    fix.num_sats,
                    fix.dop.gdop,
                    fix.dop.pdop,
                    fix.dop.hdop,
                    fix.dop.vdop,
                    excluded.join(" ")
                );
                prior = Some(fix.pos_ecef_m);
                solved += 1;
            }
            Err(e) => *failures.entry(failure_kind(&e)).or_default() += 1,
        }
    }
    match &args.out {
        Some(path) => coopnav::util::write_atomic(path, csv.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?,
        None => std::io::stdout()
            .lock()
            .write_all(csv.as_bytes())
            .context("writing to standard output")?,
    }
    let why: Vec<String> = failures.iter().map(|(k, n)| format!("{n} {k}")).collect();
    eprintln!(
        "coopnav spp: {solved} of {} epochs solved ({}){}{}",
        obs.epochs.len(),
        args.obs.display(),
        if exclusions == 0 {
            String::new()
        } else {
            format!(
                "; fault exclusion left out {exclusions} satellites in {epochs_with_exclusions} \
                 epochs (column excluded)"
            )
        },
        if why.is_empty() {
            String::new()
        } else {
            format!("; unsolved: {}", why.join(", "))
        }
    );
    Ok(())
}

/// `YYYY-MM-DD HH:MM:SS` (GPS time).
fn calendar(t: &GpsTime) -> String {
    let (y, mo, d, h, mi, s) = t.to_calendar();
    format!(
        "{y:04}-{mo:02}-{d:02} {h:02}:{mi:02}:{:02}",
        s.floor() as u32
    )
}

/// `FIRST to LAST` of some times, or `none`.
fn span(times: impl Iterator<Item = GpsTime>) -> String {
    let mut v: Vec<GpsTime> = times.collect();
    v.sort_by(|a, b| a.diff_s(b).total_cmp(&0.0));
    match (v.first(), v.last()) {
        (Some(a), Some(b)) => format!("{} to {}", calendar(a), calendar(b)),
        _ => "none".into(),
    }
}

/// Checks the observed satellites of `logs` (read from `obs_path`, one per file of
/// `obs_files`) against `nav` (from `nav_path`): an error when none of them has a usable
/// ephemeris (nothing could be solved), else one warning line on stderr per file with dropped
/// pseudo-ranges and per satellite without an ephemeris (`coopnav COMMAND: warning:`).
pub fn check_ephemerides(
    command: &str,
    logs: &[ObsLog],
    obs_files: &[PathBuf],
    obs_path: &Path,
    nav: &NavData,
    nav_path: &Path,
) -> anyhow::Result<EphemerisCoverage> {
    let obs = ObsCheck {
        coverage: EphemerisCoverage::of(logs, nav),
        spans: (logs.iter())
            .filter_map(|l| Some((l.epochs.first()?.time, l.epochs.last()?.time)))
            .collect(),
        gps_only: (logs.iter()).all(|l| !l.systems().galileo),
        dropped: coopnav::gnss::observation::dropped_pseudorange_warnings(obs_files, logs),
    };
    check_coverage(command, obs, obs_path, nav, nav_path)
}

/// What [`check_coverage`] needs of a set of observation files.
pub struct ObsCheck {
    /// Their satellites' ephemeris coverage.
    pub coverage: EphemerisCoverage,
    /// Each file's first and last epoch.
    pub spans: Vec<(coopnav::frames::GpsTime, coopnav::frames::GpsTime)>,
    /// Whether they hold GPS observations only.
    pub gps_only: bool,
    /// The dropped pseudo-range warnings, one per file.
    pub dropped: Vec<String>,
}

/// [`check_ephemerides`] on what a reading of the files found.
pub fn check_coverage(
    command: &str,
    obs: ObsCheck,
    obs_path: &Path,
    nav: &NavData,
    nav_path: &Path,
) -> anyhow::Result<EphemerisCoverage> {
    let cov = obs.coverage;
    if cov.none_usable() {
        let why = if cov.missing.iter().any(|m| m.in_nav) {
            format!(
                "no ephemeris is healthy and valid at the observation times (observations {}, \
                 ephemerides {})",
                span(obs.spans.iter().flat_map(|&(a, b)| [a, b])),
                span(nav.ephemerides.iter().map(|e| e.toc)),
            )
        } else {
            "it has no ephemeris of any of them".to_string()
        };
        anyhow::bail!(
            "{}: no usable ephemeris for any of the {} {}satellites observed in {}: {why}; \
             nothing solved, nothing written",
            nav_path.display(),
            cov.observed,
            if obs.gps_only { "GPS " } else { "" },
            obs_path.display()
        );
    }
    for w in obs.dropped {
        eprintln!("coopnav {command}: warning: {w}");
    }
    for m in &cov.missing {
        eprintln!(
            "coopnav {command}: warning: {} is observed ({} epochs in {}) but not used: {} ({})",
            m.sat,
            m.epochs,
            obs_path.display(),
            m.reason(),
            nav_path.display()
        );
    }
    Ok(cov)
}

fn failure_kind(e: &SppError) -> &'static str {
    match e {
        SppError::TooFewSatellites { .. } => "too few satellites",
        SppError::Singular => "singular geometry",
        SppError::NotConverged { .. } => "not converged",
        SppError::Gdop { .. } => "GDOP above the limit",
        SppError::Chi2 { .. } => "chi-square test failed",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_resolve_into_a_config() {
        let mut a = SppArgs {
            obs: "o".into(),
            nav: vec!["n".into()],
            systems: None,
            out: None,
            elevation_mask: 10.0,
            height: Some(100.0),
            height_sigma: 0.5,
        };
        let c = config(&a).unwrap();
        assert_eq!(c.elevation_mask_deg, 10.0);
        assert_eq!(c.height_constraint, Some((100.0, 0.5)));
        a.elevation_mask = f64::NAN;
        assert!(config(&a).is_err());
    }
}
