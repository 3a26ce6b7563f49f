//! `coopnav emulate --net NET --fcd FCD --preset NAME --seed N --out DIR [--config FILE]`:
//! emulates the GNSS logs of every vehicle of a SUMO trace and writes a run directory (one
//! RINEX 3.04 OBS file per vehicle, a RINEX 3 NAV file, ground truth CSV, manifest.json).
use anyhow::Context;
use coopnav::frames::Geodetic;
use coopnav::gnss::emulator::{EmulatorConfig, PRESET_NAMES};
use coopnav::gnss::rinex::read_nav;
use coopnav::gnss::Systems;
use coopnav::pipeline::{
    emulate_run, preset_name, resolve_buildings, scan_trace_on_net, EmulateSpec, TraceInput,
};
use std::path::{Path, PathBuf};

/// Arguments of `coopnav emulate`.
#[derive(Debug, clap::Args)]
pub struct EmulateArgs {
    /// SUMO network (.net.xml[.gz]).
    #[arg(long)]
    pub net: PathBuf,
    /// SUMO FCD trace (.xml[.gz]) driven on that network.
    #[arg(long)]
    pub fcd: PathBuf,
    /// Error model preset: paper-multipath-free, paper-multipath, realistic or urban
    /// (realistic in urban canyons; hyphens or underscores); `--config` changes individual
    /// values on top of it.
    #[arg(long, default_value = "realistic", value_parser = preset_name)]
    pub preset: &'static str,
    /// Seed of every random process (same inputs and seed give identical files).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output run directory. It is written under a temporary name beside it
    /// (.NAME.tmp-PID) and renamed when complete, so an interrupted run leaves no run
    /// directory. One with contents is refused unless --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace a run directory with contents: the new run replaces the old one's files in
    /// one rename; files that are not the run's (e.g. your notes) are kept.
    #[arg(long)]
    pub force: bool,
    /// TOML (or .json) file with configuration values merged over the preset, e.g.
    /// `rate_hz = 5.0` or a `[multipath]` table (a table with `model` replaces the preset's).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// RINEX navigation file to use instead of the synthetic constellation (its ephemerides
    /// must cover the scenario's start, config `start`).
    #[arg(long)]
    pub nav: Option<PathBuf>,
    /// Geodetic origin LAT,LON,HEIGHT (deg, deg, m) for networks without a projection
    /// (default: 42.2995,-83.6983,260, Mcity Ann Arbor).
    #[arg(long, value_name = "LAT,LON,H")]
    pub origin: Option<String>,
    /// Satellite systems to emit: G (GPS, the default) or GE (GPS and Galileo E1 from the
    /// synthetic Galileo-like constellation, or the --nav file's Galileo records: mixed RINEX
    /// files). Overrides the configuration's `galileo`.
    #[arg(long, value_parser = parse_emulated_systems)]
    pub systems: Option<Systems>,
    /// SUMO polygon file (.poly.xml[.gz], as polyconvert writes from OSM with --net-file)
    /// whose building polygons are the urban model's buildings (needs --preset urban or an
    /// [urban] table). Default: NET_DIR/STEM.poly.xml beside NET_DIR/STEM.net.xml if it
    /// exists, else the city-block model made from the network.
    #[arg(long, value_name = "FILE.poly.xml")]
    pub buildings: Option<PathBuf>,
    /// Scenario name in the manifest (default: the FCD file's stem).
    #[arg(long)]
    pub scenario: Option<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Merges `over` into `base`: tables recursively, except a table that names a `model` (a
/// tagged enum of the configuration), which replaces the base's table whole.
fn merge(base: &mut toml::Value, over: toml::Value) {
    match (base, over) {
        (toml::Value::Table(b), toml::Value::Table(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(bv @ toml::Value::Table(_))
                        if v.as_table().is_some_and(|t| !t.contains_key("model")) =>
                    {
                        merge(bv, v)
                    }
                    _ => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, o) => *b = o,
    }
}

/// The configuration: the preset with the file's values merged over it.
pub fn resolve_config(preset: &str, file: Option<&Path>) -> anyhow::Result<EmulatorConfig> {
    let base = EmulatorConfig::preset(preset).with_context(|| {
        format!(
            "unknown preset {preset:?} (known: {})",
            PRESET_NAMES.join(", ")
        )
    })?;
    let Some(path) = file else {
        return Ok(base);
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read the configuration file {}", path.display()))?;
    let over: toml::Value = if path.extension().is_some_and(|e| e == "json") {
        let j: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: not valid JSON", path.display()))?;
        toml::Value::try_from(j).with_context(|| format!("{}: unusable JSON", path.display()))?
    } else {
        toml::Value::Table(
            toml::from_str::<toml::Table>(&text)
                .with_context(|| format!("{}: not valid TOML", path.display()))?,
        )
    };
    let mut v = toml::Value::try_from(&base).context("serializing the preset")?;
    merge(&mut v, over);
    let cfg: EmulatorConfig = v
        .try_into()
        .with_context(|| format!("{}: not an emulator configuration", path.display()))?;
    cfg.validate()
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    Ok(cfg)
}

/// Parses `LAT,LON,H` (degrees, degrees, metres).
pub fn parse_origin(s: &str) -> anyhow::Result<Geodetic> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--origin {s:?}: expected LAT,LON,HEIGHT in numbers"))?;
    match v[..] {
        [lat, lon, h]
            if (-90.0..=90.0).contains(&lat)
                && (-180.0..=360.0).contains(&lon)
                && h.is_finite() =>
        {
            Ok(Geodetic::from_degrees(lat, lon, h))
        }
        _ => anyhow::bail!("--origin {s:?}: expected LAT,LON,HEIGHT (degrees, degrees, metres)"),
    }
}

fn scenario_name(fcd: &Path) -> String {
    let name = fcd
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut s = name.as_str();
    for suffix in [".gz", ".xml", ".fcd"] {
        s = s.strip_suffix(suffix).unwrap_or(s);
    }
    s.to_string()
}

/// `--systems` of `coopnav emulate`: `G` or `GE` (the emulator always writes GPS).
fn parse_emulated_systems(text: &str) -> Result<Systems, String> {
    let s = Systems::parse(text)?;
    if !s.gps {
        return Err(format!(
            "'{text}': the emulator always writes GPS; use G or GE"
        ));
    }
    Ok(s)
}

/// Runs `coopnav emulate`.
pub fn run(args: EmulateArgs) -> anyhow::Result<()> {
    coopnav::pipeline::check_output_dir(&args.out, args.force)?;
    let mut cfg = resolve_config(args.preset, args.config.as_deref())?;
    if let Some(s) = args.systems {
        cfg.galileo = s.galileo;
    }
    let origin = args.origin.as_deref().map(parse_origin).transpose()?;
    let (map, scan) = scan_trace_on_net(&args.net, &args.fcd, origin)?;
    let buildings = resolve_buildings(&cfg, &map, args.buildings.as_deref())?;
    let nav = match &args.nav {
        Some(p) => Some(read_nav(p)?),
        None => None,
    };
    let bar = super::progress_bar(
        args.quiet,
        "emulating {bar:40} {pos}/{len} vehicles, {elapsed} elapsed, ETA {eta}",
    );
    bar.set_length(scan.vehicles.len() as u64);
    let scenario = args
        .scenario
        .clone()
        .unwrap_or_else(|| scenario_name(&args.fcd));
    let spec = EmulateSpec {
        trace: TraceInput::Stream(&scan),
        map: &map,
        fcd_path: &args.fcd,
        scenario: &scenario,
        preset: args.preset,
        cfg: &cfg,
        config_path: args.config.as_deref(),
        nav: args.nav.as_deref().zip(nav.as_ref()),
        seed: args.seed,
        buildings: (buildings.as_ref()).map(|(p, b)| (p.as_path(), b.as_slice())),
    };
    let m = emulate_run(&spec, &args.out, &|| bar.inc(1))?;
    bar.finish_and_clear();
    outln!(
        "emulated {} vehicles, {} vehicle-epochs ({} preset, seed {}) -> {}",
        m.vehicles,
        m.vehicle_epochs,
        m.preset,
        m.seed,
        args.out.display()
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use coopnav::gnss::emulator::MultipathConfig;

    #[test]
    fn config_file_merges_over_the_preset() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("c.toml");
        std::fs::write(&p, "rate_hz = 5.0\n[noise]\nsigma_z_m = 2.0\n").unwrap();
        let c = resolve_config("paper-multipath", Some(&p)).unwrap();
        assert_eq!(c.rate_hz, 5.0);
        assert_eq!(c.noise.sigma_z_m, 2.0);
        // Values the file does not name stay the preset's.
        assert!(!c.noise.elevation_dependent);
        assert_eq!(c.max_satellites, Some(6));
        assert!(matches!(c.multipath, MultipathConfig::Bernoulli { .. }));
        std::fs::write(&p, "[multipath]\nmodel = \"none\"\n").unwrap();
        let c = resolve_config("paper-multipath", Some(&p)).unwrap();
        assert_eq!(c.multipath, MultipathConfig::None);
        std::fs::write(&p, "rate_hz = -1.0\n").unwrap();
        let e = resolve_config("realistic", Some(&p)).unwrap_err();
        assert!(
            format!("{e:#}").contains("rate_hz must be a positive number"),
            "{e:#}"
        );
        std::fs::write(&p, "sigma = 1\n").unwrap();
        assert!(resolve_config("realistic", Some(&p)).is_err());
        assert!(resolve_config("paper", None).is_err());
    }

    #[test]
    fn origin_and_scenario_name() {
        let g = parse_origin("42.3,-83.7,250").unwrap();
        assert!((g.lat_deg() - 42.3).abs() < 1e-12 && g.height_m == 250.0);
        assert!(parse_origin("42.3,-83.7").is_err());
        assert!(parse_origin("north").is_err());
        assert_eq!(scenario_name(Path::new("traces/grid.fcd.xml.gz")), "grid");
        assert_eq!(scenario_name(Path::new("x.xml")), "x");
    }
}
