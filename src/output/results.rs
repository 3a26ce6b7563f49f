//! The results directory of one method on one run, as `coopnav run` writes it and
//! `coopnav score` reads it:
//!
//! ```text
//! RESULTS/RUN/METHOD/
//!   run.json          RunInfo: method, run id, noise model, seed, wall time, epochs, version,
//!                     fault exclusions per vehicle, satellite systems (unless GPS by default)
//!   estimates.csv     every vehicle estimate (see output::csv)
//!   common_bias.csv   per-satellite common-bias estimates (header only for methods without)
//!   VEHICLE.mcap      one MCAP per vehicle (see output::mcap), with /truth/fix when truth is given
//!                     and the common biases of the epochs the vehicle has an estimate for
//!   VEHICLE.tum       the estimate as a TUM trajectory (see output::tum)
//!   VEHICLE.truth.tum the truth as a TUM trajectory (when truth is given)
//! ```
//!
//! `--outputs` ([`OutputSet`]) selects which of these are written; `run.json` always is.
//!
//! Vehicle ids are used in file names with every character outside `[A-Za-z0-9._-]` replaced
//! by `_`.
use super::{
    read_common_bias_csv, read_estimates_csv, write_common_bias_csv, write_estimates_csv,
    OutputError,
};
use crate::estimate::{CommonBiasEstimate, EpochDiagnostics, VehicleEstimate};
use crate::frames::NetProjection;
use crate::gnss::truth::Truth;
use crate::map::RoadMap;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A kind of output file a run or a reproduce can write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OutputKind {
    /// `estimates.csv` and `common_bias.csv` (what `score` reads).
    Csv,
    /// `VEHICLE.mcap` and its Foxglove layout, per vehicle.
    Mcap,
    /// `VEHICLE.tum` (and `VEHICLE.truth.tum` when truth is given), per vehicle.
    Tum,
    /// The scored report's plots (`plots/`; `report.html` shows them).
    Plots,
    /// Per vehicle, the GNSS diagnostics (`VEHICLE.diagnostics.csv`, `VEHICLE.dop.csv`, and
    /// the `/diagnostics/...` topics in `VEHICLE.mcap` when MCAP is written too).
    Diagnostics,
    /// `tracks.geojson`: estimate and truth tracks per vehicle and the lanes, WGS-84.
    Geojson,
}

impl OutputKind {
    /// Every kind, in the order of the `--outputs` list.
    pub const ALL: [OutputKind; 6] = [
        OutputKind::Csv,
        OutputKind::Mcap,
        OutputKind::Tum,
        OutputKind::Plots,
        OutputKind::Diagnostics,
        OutputKind::Geojson,
    ];

    /// The kind's name in `--outputs`.
    pub fn as_str(self) -> &'static str {
        match self {
            OutputKind::Csv => "csv",
            OutputKind::Mcap => "mcap",
            OutputKind::Tum => "tum",
            OutputKind::Plots => "plots",
            OutputKind::Diagnostics => "diagnostics",
            OutputKind::Geojson => "geojson",
        }
    }
}

impl std::fmt::Display for OutputKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for OutputKind {
    type Err = String;
    fn from_str(s: &str) -> Result<OutputKind, String> {
        OutputKind::ALL
            .into_iter()
            .find(|k| k.as_str() == s.trim().to_ascii_lowercase())
            .ok_or_else(|| {
                let names: Vec<&str> = OutputKind::ALL.iter().map(|k| k.as_str()).collect();
                format!("unknown output {s:?} (one of {})", names.join(", "))
            })
    }
}

/// The set of output kinds to write (`run.json` is always written: it marks a results
/// directory complete).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OutputSet(u8);

impl OutputSet {
    /// Every kind.
    pub fn all() -> OutputSet {
        OutputSet::from_kinds(&OutputKind::ALL)
    }

    /// What results written before the selection existed hold: csv, mcap, tum (and plots,
    /// the kinds there were then).
    pub fn legacy() -> OutputSet {
        OutputSet::from_kinds(&OutputKind::ALL[..4])
    }

    /// The set of `kinds`.
    pub fn from_kinds(kinds: &[OutputKind]) -> OutputSet {
        OutputSet(kinds.iter().fold(0, |m, k| m | (1 << *k as u8)))
    }

    /// Whether `kind` is written.
    pub fn has(self, kind: OutputKind) -> bool {
        self.0 & (1 << kind as u8) != 0
    }

    /// The kinds, in [`OutputKind::ALL`] order.
    pub fn kinds(self) -> Vec<OutputKind> {
        OutputKind::ALL
            .into_iter()
            .filter(|k| self.has(*k))
            .collect()
    }
}

impl Serialize for OutputSet {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.kinds().serialize(s)
    }
}

impl<'de> Deserialize<'de> for OutputSet {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<OutputSet, D::Error> {
        Ok(OutputSet::from_kinds(&Vec::<OutputKind>::deserialize(d)?))
    }
}

/// What a method's results hold, for [`write_method_results`].
#[derive(Debug, Clone, Copy)]
pub struct MethodOutput<'a> {
    /// Every vehicle estimate.
    pub estimates: &'a [VehicleEstimate],
    /// Per-satellite common-bias estimates (empty for methods without).
    pub common_bias: &'a [CommonBiasEstimate],
    /// The truth, when known: adds `/truth/fix` to the MCAP files and `VEHICLE.truth.tum`.
    pub truth: Option<&'a Truth>,
}

/// What `run.json` records about a method's run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Method name (`spp`, `ekf`, `static`, `smoothed_static`, `rbpf`, `rbpf_paper`).
    pub method: String,
    /// Run id (e.g. the logs directory name).
    pub run: String,
    /// Noise model (emulator preset) of the logs, if known.
    pub noise_model: Option<String>,
    /// Emulator seed of the logs, if known.
    pub seed: Option<u64>,
    /// Estimator wall time (s), if measured.
    pub run_time_s: Option<f64>,
    /// Epochs processed.
    pub epochs: usize,
    /// Method configuration, as the caller gives it.
    pub configuration: serde_json::Value,
    /// coopnav version that wrote the results.
    pub coopnav_version: String,
    /// The output kinds written beside `run.json` (results written before the selection
    /// existed hold every kind).
    #[serde(default = "OutputSet::legacy")]
    pub outputs: OutputSet,
    /// Per vehicle with estimates: how often fault detection left satellites out of its
    /// single-receiver fixes ([`fault_exclusions`]; absent in results written before it).
    #[serde(default)]
    pub fault_exclusions: BTreeMap<String, FaultExclusions>,
    /// The satellite systems the estimator used, and those asked for. Not written when it is
    /// GPS by default ([`RunSystems::GPS_BY_DEFAULT`], what a `run.json` without the field
    /// has always meant), so that GPS-only results keep their bytes; read back as that when
    /// absent (results written before the field may have used Galileo: see
    /// `pipeline::made_with`).
    #[serde(default, skip_serializing_if = "RunSystems::is_gps_by_default")]
    pub systems: RunSystems,
}

/// The satellite systems of a method's run, as `run.json` records them: `"systems":
/// {"used": "GE", "requested": "GE"}` (letters as `--systems` takes them; `requested` is
/// `null` without `--systems`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "RunSystemsText", into = "RunSystemsText")]
pub struct RunSystems {
    /// The systems the estimator used.
    pub used: crate::gnss::Systems,
    /// The systems asked for (`--systems`), `None` for the run's default.
    pub requested: Option<crate::gnss::Systems>,
}

impl RunSystems {
    /// GPS, without `--systems`: the record of a GPS-only run by default.
    pub const GPS_BY_DEFAULT: RunSystems = RunSystems {
        used: crate::gnss::Systems::GPS,
        requested: None,
    };

    /// Whether this is [`RunSystems::GPS_BY_DEFAULT`] (not written to `run.json`).
    pub fn is_gps_by_default(&self) -> bool {
        *self == RunSystems::GPS_BY_DEFAULT
    }
}

impl Default for RunSystems {
    fn default() -> RunSystems {
        RunSystems::GPS_BY_DEFAULT
    }
}

/// [`RunSystems`] as `run.json` spells it.
#[derive(Serialize, Deserialize)]
struct RunSystemsText {
    used: String,
    requested: Option<String>,
}

impl From<RunSystems> for RunSystemsText {
    fn from(s: RunSystems) -> RunSystemsText {
        RunSystemsText {
            used: s.used.to_string(),
            requested: s.requested.map(|r| r.to_string()),
        }
    }
}

impl TryFrom<RunSystemsText> for RunSystems {
    type Error = String;
    fn try_from(t: RunSystemsText) -> Result<RunSystems, String> {
        let parse = |what: &str, text: &str| {
            crate::gnss::Systems::parse(text).map_err(|e| format!("systems.{what}: {e}"))
        };
        Ok(RunSystems {
            used: parse("used", &t.used)?,
            requested: t
                .requested
                .as_deref()
                .map(|r| parse("requested", r))
                .transpose()?,
        })
    }
}

/// One vehicle's fault exclusions over a run ([`crate::estimate::Diagnostics::excluded_prns`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FaultExclusions {
    /// Epochs whose estimate reports excluded satellites.
    pub epochs: usize,
    /// Satellites excluded, summed over those epochs.
    pub satellites: usize,
}

/// The fault exclusions of every vehicle of `estimates` (0 for a vehicle without any), for
/// `run.json`.
pub fn fault_exclusions(estimates: &[VehicleEstimate]) -> BTreeMap<String, FaultExclusions> {
    let mut out: BTreeMap<String, FaultExclusions> = BTreeMap::new();
    for e in estimates {
        add_fault_exclusions(&mut out, e);
    }
    out
}

/// Adds one estimate to the fault exclusions of [`fault_exclusions`].
pub fn add_fault_exclusions(out: &mut BTreeMap<String, FaultExclusions>, e: &VehicleEstimate) {
    let n = e.diag.excluded_prns.len();
    if !out.contains_key(&e.vehicle) {
        out.insert(e.vehicle.clone(), FaultExclusions::default());
    }
    let v = out.get_mut(&e.vehicle).expect("inserted above");
    v.epochs += usize::from(n > 0);
    v.satellites += n;
}

/// A method's results read back from its directory.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodResults {
    /// `run.json`.
    pub info: RunInfo,
    /// `estimates.csv`.
    pub estimates: Vec<VehicleEstimate>,
    /// `common_bias.csv`.
    pub common_bias: Vec<CommonBiasEstimate>,
}

/// A [`Sink`](crate::estimate::Sink) that keeps everything an estimator pushes, ready for
/// [`write_method_results`] and for scoring.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Collector {
    /// Vehicle estimates, in the order received.
    pub estimates: Vec<VehicleEstimate>,
    /// Common-bias estimates, in the order received.
    pub common_bias: Vec<CommonBiasEstimate>,
    /// Per-vehicle diagnostics, in the order received (only when asked for).
    pub diagnostics: Vec<EpochDiagnostics>,
    /// Whether the estimator is asked for diagnostics.
    pub wants_diagnostics: bool,
}

impl Collector {
    /// A collector that asks the estimator for its diagnostics too.
    pub fn with_diagnostics() -> Collector {
        Collector {
            wants_diagnostics: true,
            ..Default::default()
        }
    }

    /// Empties the collected records (the request for diagnostics stays).
    pub fn clear(&mut self) {
        self.estimates.clear();
        self.common_bias.clear();
        self.diagnostics.clear();
    }
}

impl crate::estimate::Sink for Collector {
    fn vehicle(&mut self, estimate: &VehicleEstimate) {
        self.estimates.push(estimate.clone());
    }
    fn common_bias(&mut self, estimate: &CommonBiasEstimate) {
        self.common_bias.push(*estimate);
    }
    fn wants_diagnostics(&self) -> bool {
        self.wants_diagnostics
    }
    fn diagnostics(&mut self, diagnostics: EpochDiagnostics) {
        if self.wants_diagnostics {
            self.diagnostics.push(diagnostics);
        }
    }
}

/// A vehicle id made safe as a file name.
pub fn vehicle_file_stem(vehicle: &str) -> String {
    let s: String = vehicle
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with('.') {
        format!("_{s}")
    } else {
        s
    }
}

/// Writes the files of a method's results that `outputs` selects into `dir` (created if
/// needed), then `run.json`; returns the files written.
pub fn write_method_results(
    dir: &Path,
    info: &RunInfo,
    data: &MethodOutput,
    map: &RoadMap,
    proj: &NetProjection,
    outputs: OutputSet,
) -> Result<Vec<PathBuf>, OutputError> {
    let MethodOutput {
        estimates,
        common_bias,
        truth,
    } = *data;
    std::fs::create_dir_all(dir).map_err(|source| OutputError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut written = Vec::new();
    if outputs.has(OutputKind::Csv) {
        let p = dir.join("estimates.csv");
        write_estimates_csv(&p, estimates, Some(proj))?;
        written.push(p);
        let p = dir.join("common_bias.csv");
        write_common_bias_csv(&p, common_bias)?;
        written.push(p);
    }

    // The per-vehicle files through the streaming writers, one call per run of estimates at
    // one time, with the common biases of that time.
    let mut by_time: std::collections::HashMap<(i32, u64), Vec<CommonBiasEstimate>> =
        Default::default();
    for b in common_bias {
        (by_time
            .entry((b.time.week, b.time.tow_s.to_bits()))
            .or_default())
        .push(*b);
    }
    let truth_source = truth.map(|t| t as &dyn super::TruthSource);
    let mut w = super::ResultsWriter::per_vehicle(dir, map, proj, truth_source, outputs);
    let mut i = 0;
    while i < estimates.len() {
        let t = estimates[i].time;
        let n = estimates[i..].iter().take_while(|e| e.time == t).count();
        let b = by_time.get(&(t.week, t.tow_s.to_bits()));
        w.epoch(&estimates[i..i + n], b.map_or(&[][..], Vec::as_slice))?;
        i += n;
    }
    written.extend(w.finish()?);
    written.push(write_run_info(dir, info)?);
    Ok(written)
}

/// Writes `run.json` into `dir` (atomically): the mark of a complete results directory,
/// written last.
pub fn write_run_info(dir: &Path, info: &RunInfo) -> Result<PathBuf, OutputError> {
    let p = dir.join("run.json");
    let mut json = serde_json::to_vec_pretty(info).expect("run info serialises");
    json.push(b'\n');
    crate::util::write_atomic(&p, &json).map_err(|source| OutputError::Io {
        path: p.clone(),
        source,
    })?;
    Ok(p)
}

/// Reads only `run.json` of a method's results directory (method, run, configuration).
pub fn read_run_info(dir: &Path) -> Result<RunInfo, OutputError> {
    let p = dir.join("run.json");
    let bytes = std::fs::read(&p).map_err(|source| OutputError::Io {
        path: p.clone(),
        source,
    })?;
    let info: RunInfo = serde_json::from_slice(&bytes).map_err(|e| OutputError::Parse {
        path: p.clone(),
        line: e.line(),
        column: format!("char {}", e.column()),
        message: e.to_string(),
    })?;
    Ok(info)
}

/// Reads `run.json`, `estimates.csv` and `common_bias.csv` of a method's results directory.
pub fn read_method_results(dir: &Path) -> Result<MethodResults, OutputError> {
    Ok(MethodResults {
        info: read_run_info(dir)?,
        estimates: read_estimates_csv(&dir.join("estimates.csv"))?,
        common_bias: read_common_bias_csv(&dir.join("common_bias.csv"))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_stems_are_safe() {
        assert_eq!(vehicle_file_stem("veh0"), "veh0");
        assert_eq!(vehicle_file_stem("a/b:c"), "a_b_c");
        assert_eq!(vehicle_file_stem(".x"), "_.x");
        assert_eq!(vehicle_file_stem(""), "_");
    }
}
