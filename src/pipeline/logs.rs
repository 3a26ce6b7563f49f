//! Reading the inputs: run directories (RINEX OBS per vehicle, NAV, truth, manifest), the
//! runs under a root, and the scenario a set of runs was emulated on.
use super::LaneCounts;
use super::{input_err, io_err, PipelineError};
use crate::estimate::input::GroupEpochStream;
use crate::frames::{Geodetic, GpsTime};
use crate::gnss::emulator::Manifest;
use crate::gnss::observation::DroppedPseudoranges;
use crate::gnss::rinex::{open_obs, read_nav, ObsReader, RinexError};
use crate::gnss::spp::CoverageCounter;
use crate::gnss::truth::TruthIndex;
use crate::gnss::{NavData, ObsEpoch, ObsHeader, ObsLog, System, Systems};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Whether `dir` looks like a run directory (`obs/` and `nav.rnx[.gz]`).
pub fn is_run_dir(dir: &Path) -> bool {
    dir.join("obs").is_dir() && nav_path(dir).is_some()
}

fn nav_path(dir: &Path) -> Option<PathBuf> {
    ["nav.rnx", "nav.rnx.gz"]
        .iter()
        .map(|n| dir.join(n))
        .find(|p| p.is_file())
}

/// Whether a file name in `obs/` is an observation file: `.obs`, `.rnx`, RINEX 2 `.YYo`,
/// optionally `.gz`; hidden files (temporary files of an interrupted writer) are not.
fn is_obs_name(name: &str) -> bool {
    if name.starts_with('.') {
        return false;
    }
    let n = name.to_ascii_lowercase();
    let n = n.strip_suffix(".gz").unwrap_or(&n);
    if n.ends_with(".obs") || n.ends_with(".rnx") {
        return true;
    }
    let b = n.as_bytes();
    b.len() > 4
        && b[b.len() - 4] == b'.'
        && b[b.len() - 3].is_ascii_digit()
        && b[b.len() - 2].is_ascii_digit()
        && b[b.len() - 1] == b'o'
}

/// One observation file of a run, as a first reading found it (its epochs are read again,
/// as a stream, by [`RunLogs::epochs`]).
#[derive(Debug, Clone)]
pub struct ObsFile {
    /// The file.
    pub path: PathBuf,
    /// Its header's MARKER NAME: the vehicle id.
    pub marker_name: String,
    /// Whether its header lists GPS observation codes.
    pub gps_obs_types: bool,
    /// Time of its first and its last epoch (`None`: no epoch).
    pub span: Option<(GpsTime, GpsTime)>,
    /// Its epochs.
    pub epochs: usize,
    /// Whether it has Galileo observations.
    pub galileo: bool,
    /// Its pseudo-ranges that no estimator uses.
    pub dropped: DroppedPseudoranges,
}

/// One stored run: what its files are and hold, checked by reading each once; the
/// observations and the truth stay on disk and are read as streams ([`RunLogs::epochs`],
/// [`TruthIndex`]), so that memory does not grow with the run's length.
#[derive(Debug, Clone)]
pub struct RunLogs {
    /// The run directory.
    pub dir: PathBuf,
    /// Run id: the directory's name.
    pub id: String,
    /// Observation files, in file-name order.
    pub obs: Vec<ObsFile>,
    /// Which observed satellites have a usable ephemeris (every file, every epoch).
    pub coverage: CoverageCounter,
    /// Navigation data.
    pub nav: NavData,
    /// Ground truth, when the run has a `truth/` directory: where each vehicle's samples are.
    pub truth: Option<TruthIndex>,
    /// The truth samples per lane (for [`LaneCounts::check_on_map`]).
    pub truth_lanes: LaneCounts,
    /// `manifest.json`, when the run is an emulate output.
    pub manifest: Option<Manifest>,
    /// The systems the estimators use: after [`RunLogs::load`] every system that both the
    /// observations and the navigation data carry (as `coopnav spp` chooses), GPS when they
    /// share none; [`RunLogs::select_systems`] sets them (`--systems`).
    pub systems: Systems,
    /// The systems asked for with [`RunLogs::select_systems`] (`None`: the default).
    pub systems_requested: Option<Systems>,
}

/// The systems the estimators use on a run by default: every system that both the
/// observations and the navigation data carry (GPS from the navigation data alone, as
/// `coopnav spp` chooses; Galileo when some observation file holds it too), GPS when they
/// share none.
fn default_systems(nav: Systems, obs_galileo: bool) -> Systems {
    let both = Systems {
        gps: nav.gps,
        galileo: nav.galileo && obs_galileo,
    };
    if both.gps || both.galileo {
        both
    } else {
        Systems::GPS
    }
}

/// The systems [`RunLogs::load`] chooses for the run in `dir` ([`RunLogs::systems`] before
/// `--systems`), read cheaply where that decides it: from the navigation file alone when it
/// has no Galileo ephemeris (a GPS-only run), else by loading the run.
pub fn run_default_systems(dir: &Path) -> Result<Systems, PipelineError> {
    let nav_file = nav_path(dir)
        .ok_or_else(|| input_err(dir, "no nav.rnx: expected the run's RINEX navigation file"))?;
    let nav = read_nav(&nav_file).map_err(|e| input_err(&nav_file, e.to_string()))?;
    if !nav.systems().galileo {
        return Ok(default_systems(nav.systems(), false));
    }
    Ok(RunLogs::load(dir)?.systems)
}

/// The id of a run directory: its name (`run` when it has none, e.g. `.`).
pub fn run_id(dir: &Path) -> String {
    dir.canonicalize()
        .ok()
        .as_deref()
        .unwrap_or(dir)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into())
}

impl RunLogs {
    /// Reads `dir/obs/*`, `dir/nav.rnx`, and `dir/truth/` and `dir/manifest.json` where present.
    /// A `dir` that is not a run directory is an error that says what a run directory holds,
    /// and names `coopnav batch` when `dir` holds run directories.
    pub fn load(dir: &Path) -> Result<RunLogs, PipelineError> {
        const WANT: &str = "expected a run directory holding obs/ (RINEX observation files) \
                            and nav.rnx, such as an emulate output";
        if !dir.exists() {
            return Err(input_err(dir, format!("no such directory: {WANT}")));
        }
        if !dir.is_dir() {
            return Err(input_err(
                dir,
                format!("is a file, not a directory: {WANT}"),
            ));
        }
        if !is_run_dir(dir) {
            let runs = find_runs(dir).map(|r| r.len()).unwrap_or(0);
            let more = if runs > 0 {
                format!(
                    "; it holds {runs} run director{}: use `coopnav batch --runs {}` for a \
                     folder of runs",
                    if runs == 1 { "y" } else { "ies" },
                    dir.display()
                )
            } else {
                String::new()
            };
            let missing = match (dir.join("obs").is_dir(), nav_path(dir).is_some()) {
                (false, false) => "has neither obs/ nor nav.rnx",
                (false, true) => "has no obs/ directory",
                _ => "has no nav.rnx",
            };
            return Err(input_err(dir, format!("{missing}: {WANT}{more}")));
        }
        let obs_dir = dir.join("obs");
        let rd = std::fs::read_dir(&obs_dir).map_err(|e| {
            input_err(
                &obs_dir,
                format!("{e}: expected a directory of RINEX observation files"),
            )
        })?;
        let mut files: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.is_file()
                    && p.file_name()
                        .is_some_and(|n| is_obs_name(&n.to_string_lossy()))
            })
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(input_err(
                &obs_dir,
                "no observation file (*.obs, *.rnx, *.YYo, optionally .gz)",
            ));
        }
        let nav_file = nav_path(dir).ok_or_else(|| {
            input_err(dir, "no nav.rnx: expected the run's RINEX navigation file")
        })?;
        let nav = read_nav(&nav_file).map_err(|e| input_err(&nav_file, e.to_string()))?;
        // Each file's coverage is added as soon as it is counted (the counts commute): a run
        // of thousands of vehicles holds one counter, not one per file.
        let coverage = std::sync::Mutex::new(CoverageCounter::default());
        let obs: Vec<ObsFile> = files
            .par_iter()
            .map(|p| {
                let (f, c) = scan_obs(p, &nav).map_err(|e| input_err(p, e.to_string()))?;
                coverage.lock().expect("no scan panics").merge(c);
                Ok(f)
            })
            .collect::<Result<_, PipelineError>>()?;
        let coverage = coverage.into_inner().expect("no scan panics");
        let truth_dir = dir.join("truth");
        let mut truth_lanes = LaneCounts::default();
        let truth = if truth_dir.is_dir() {
            let mut read = || -> Result<TruthIndex, crate::gnss::truth::TruthError> {
                let t = TruthIndex::build(&truth_dir, |s| truth_lanes.add(s))?;
                // The other truth files are checked too, as a whole reading did.
                t.common_bias_while(|_| true)?;
                crate::gnss::truth::check_multipath(&truth_dir)?;
                Ok(t)
            };
            Some(read().map_err(|e| input_err(&truth_dir, e.to_string()))?)
        } else {
            None
        };
        let mp = dir.join("manifest.json");
        let manifest = if mp.is_file() {
            let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
            Some(
                serde_json::from_slice::<Manifest>(&bytes)
                    .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?,
            )
        } else {
            None
        };
        let systems = default_systems(nav.systems(), obs.iter().any(|f| f.galileo));
        Ok(RunLogs {
            dir: dir.to_path_buf(),
            id: run_id(dir),
            systems,
            systems_requested: None,
            obs,
            coverage,
            nav,
            truth,
            truth_lanes,
            manifest,
        })
    }

    /// The estimators' systems from `--systems` (`None`: keep the default of
    /// [`RunLogs::load`]). A selection of which the run has no observation with navigation
    /// data is an error that says which system is missing.
    pub fn select_systems(&mut self, asked: Option<Systems>) -> Result<(), PipelineError> {
        let Some(asked) = asked else {
            return Ok(());
        };
        let has_obs = |s: System| match s {
            System::Gps => (self.obs.iter()).any(|f| f.gps_obs_types),
            System::Galileo => self.obs.iter().any(|f| f.galileo),
        };
        for s in asked.iter() {
            let missing = match (has_obs(s), self.nav.systems().contains(s)) {
                (false, _) => "observation files have",
                (true, false) => "navigation file has",
                (true, true) => continue,
            };
            return Err(input_err(
                &self.dir,
                format!(
                    "--systems {asked}: no {} ({}): none of its {missing} them",
                    s.name(),
                    s.letter()
                ),
            ));
        }
        self.systems = asked;
        self.systems_requested = Some(asked);
        Ok(())
    }

    /// The group's epochs, of [`RunLogs::systems`] only ([`ObsStream`]), read from the
    /// files as the merge reaches them: a file is opened at its first epoch and closed after
    /// its last, so that only the vehicles on the road hold a reader.
    pub fn epochs<'a>(&'a self, approx: &'a Geodetic) -> GroupEpochStream<'a, ObsStream> {
        let sources = (self.obs.iter())
            .map(|f| {
                let first = f.span.map(|s| s.0);
                (
                    f.marker_name.clone(),
                    first,
                    ObsStream::new(&f.path, self.systems),
                )
            })
            .collect();
        GroupEpochStream::new(sources, &self.nav, approx)
    }

    /// Every file's epochs ([`RunLogs::systems`] only) from the run's first epoch through `window_s` after it:
    /// what the ground height is taken from ([`crate::estimate::auto_ground_height_m`]).
    pub fn first_epochs(&self, window_s: f64) -> Result<Vec<ObsLog>, PipelineError> {
        let t0 = (self.obs.iter())
            .filter_map(|f| f.span.map(|s| s.0))
            .min_by(|a, b| a.diff_s(b).total_cmp(&0.0));
        let Some(t0) = t0 else {
            return Ok(Vec::new());
        };
        let mut out = Vec::new();
        for f in &self.obs {
            if !f.span.is_some_and(|s| s.0.diff_s(&t0) <= window_s) {
                continue;
            }
            let mut epochs = Vec::new();
            for e in ObsStream::new(&f.path, self.systems) {
                let e = e?;
                let beyond = e.time.diff_s(&t0) > window_s;
                epochs.push(e);
                if beyond {
                    break;
                }
            }
            out.push(ObsLog {
                // Of the header, the marker name (the epochs are what the height needs).
                header: ObsHeader {
                    marker_name: f.marker_name.clone(),
                    ..Default::default()
                },
                epochs,
                zero_pseudoranges: 0,
            });
        }
        Ok(out)
    }

    /// Vehicle epochs in all (each file's epochs).
    pub fn vehicle_epochs(&self) -> usize {
        self.obs.iter().map(|f| f.epochs).sum()
    }

    /// One warning per observation file with pseudo-ranges no estimator uses.
    pub fn dropped_pseudorange_warnings(&self) -> Vec<String> {
        (self.obs.iter())
            .filter_map(|f| f.dropped.warning(&f.path))
            .collect()
    }
}

/// Reads an observation file once: its header, span, epoch count and dropped pseudo-ranges,
/// and the coverage of its satellites by `nav`.
fn scan_obs(path: &Path, nav: &NavData) -> Result<(ObsFile, CoverageCounter), RinexError> {
    let mut r = open_obs(path)?;
    let mut f = ObsFile {
        path: path.to_path_buf(),
        marker_name: r.header().marker_name.clone(),
        gps_obs_types: !r.header().gps_obs_types.is_empty(),
        span: None,
        epochs: 0,
        galileo: false,
        dropped: DroppedPseudoranges::default(),
    };
    let mut cov = CoverageCounter::default();
    while let Some(e) = r.next_epoch()? {
        f.span = Some((f.span.map_or(e.time, |s| s.0), e.time));
        f.epochs += usize::from(e.flag <= 1);
        f.galileo |= e.sats.iter().any(|s| s.sat.system == System::Galileo);
        f.dropped.add_epoch(&e);
        cov.add(&e, nav);
    }
    f.dropped.zero = r.zero_pseudoranges();
    Ok((f, cov))
}

/// One observation file's epochs as the estimators take them, read as the merge asks for them:
/// opened at the first call, closed after the last epoch.
///
/// The observations of the systems not selected ([`RunLogs::systems`]) are dropped here, the
/// one place the pipeline selects systems: with GPS alone a mixed GPS + Galileo log gives
/// exactly the results of its GPS-only twin.
pub struct ObsStream {
    path: PathBuf,
    systems: Systems,
    /// Boxed: a run's streams all exist from its start, and only the open ones need a reader.
    reader: Option<Box<ObsReader<Box<dyn std::io::BufRead>>>>,
    done: bool,
}

impl ObsStream {
    fn new(path: &Path, systems: Systems) -> ObsStream {
        ObsStream {
            path: path.to_path_buf(),
            systems,
            reader: None,
            done: false,
        }
    }
}

impl Iterator for ObsStream {
    type Item = Result<ObsEpoch, PipelineError>;
    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let err = |e: RinexError| input_err(&self.path, e.to_string());
        if self.reader.is_none() {
            match open_obs(&self.path) {
                Ok(r) => self.reader = Some(Box::new(r)),
                Err(e) => {
                    self.done = true;
                    return Some(Err(err(e)));
                }
            }
        }
        let r = self.reader.as_mut().expect("opened above");
        match r.next_epoch() {
            Ok(Some(mut e)) => {
                e.sats.retain(|s| self.systems.contains(s.sat.system));
                Some(Ok(e))
            }
            Ok(None) => {
                self.done = true;
                self.reader = None;
                None
            }
            Err(e) => {
                self.done = true;
                self.reader = None;
                Some(Err(err(e)))
            }
        }
    }
}

/// Every run directory under `root`: `root` itself if it is one, else its subdirectories (to
/// three levels; a run directory is not searched further), sorted by path. Run ids (directory
/// names) must be unique.
pub fn find_runs(root: &Path) -> Result<Vec<PathBuf>, PipelineError> {
    fn walk(dir: &Path, depth: usize, out: &mut Vec<PathBuf>) -> Result<(), PipelineError> {
        if is_run_dir(dir) {
            out.push(dir.to_path_buf());
            return Ok(());
        }
        if depth == 0 {
            return Ok(());
        }
        let rd = std::fs::read_dir(dir).map_err(io_err(dir))?;
        let mut subdirs: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.is_dir()
                    && !p
                        .file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with('.'))
            })
            .collect();
        subdirs.sort();
        for d in subdirs {
            walk(&d, depth - 1, out)?;
        }
        Ok(())
    }
    if !root.is_dir() {
        return Err(input_err(root, "not a directory"));
    }
    let mut out = Vec::new();
    walk(root, 3, &mut out)?;
    out.sort();
    let mut seen: BTreeMap<String, &PathBuf> = BTreeMap::new();
    for d in &out {
        if let Some(prev) = seen.insert(run_id(d), d) {
            return Err(input_err(
                d,
                format!(
                    "run id {:?} is also the name of {}: run directory names must be unique",
                    run_id(d),
                    prev.display()
                ),
            ));
        }
    }
    Ok(out)
}

/// The scenario a set of runs was emulated from, as their `manifest.json` files say.
#[derive(Debug, Clone, PartialEq)]
pub struct RunsScenario {
    /// Scenario name.
    pub scenario: String,
    /// A manifest that names the network: its path.
    pub manifest: PathBuf,
    /// The network as that manifest records it (relative to its folder, or absolute).
    pub net_recorded: String,
}

impl RunsScenario {
    /// The network, resolved against the manifest's folder.
    pub fn net(&self) -> PathBuf {
        self.manifest
            .parent()
            .unwrap_or(Path::new("."))
            .join(&self.net_recorded)
    }
}

/// The one scenario of the runs under `logs` (see [`find_runs`]), from their manifests; `None`
/// when no run has one (a user's RINEX sets). Runs of different scenarios (another scenario
/// name or network file) are refused: one report over them would score every run against one
/// network and title it after one scenario.
pub fn runs_scenario(logs: &Path) -> Result<Option<RunsScenario>, PipelineError> {
    // (scenario, network file name) -> (runs, first manifest, recorded net path).
    let mut kinds: BTreeMap<(String, String), (usize, PathBuf, String)> = BTreeMap::new();
    for d in find_runs(logs)? {
        let mp = d.join("manifest.json");
        if !mp.is_file() {
            continue;
        }
        let bytes = std::fs::read(&mp).map_err(io_err(&mp))?;
        let m: Manifest = serde_json::from_slice(&bytes)
            .map_err(|e| input_err(&mp, format!("not a coopnav manifest: {e}")))?;
        let net_name = Path::new(&m.net_path)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let e = kinds
            .entry((m.scenario, net_name))
            .or_insert((0, mp, m.net_path));
        e.0 += 1;
    }
    if kinds.len() > 1 {
        let list: Vec<String> = kinds
            .iter()
            .map(|((sc, net), (n, mp, _))| {
                format!(
                    "{sc} (network {net}): {n} run{}, e.g. {}",
                    if *n == 1 { "" } else { "s" },
                    mp.parent().unwrap_or(Path::new(".")).display()
                )
            })
            .collect();
        return Err(input_err(
            logs,
            format!(
                "holds runs of {} scenarios, which one report cannot mix: {}; score each \
                 scenario's runs on their own (--logs and --results of that scenario only)",
                kinds.len(),
                list.join("; ")
            ),
        ));
    }
    Ok(kinds.into_iter().next().map(
        |((scenario, _), (_, manifest, net_recorded))| RunsScenario {
            scenario,
            manifest,
            net_recorded,
        },
    ))
}

/// The network to score the runs under `logs` on: `net` when given, else the one their
/// manifests name, resolved against the manifest's own folder. A recorded network that is not
/// there is an error naming the manifest, the path and the remedy (`--net`).
pub fn net_of_runs(logs: &Path, net: Option<&Path>) -> Result<PathBuf, PipelineError> {
    let sc = runs_scenario(logs)?;
    if let Some(n) = net {
        return Ok(n.to_path_buf());
    }
    let Some(sc) = sc else {
        return Err(input_err(
            logs,
            "no run here has a manifest.json naming its network: pass --net NET",
        ));
    };
    let p = sc.net();
    if !p.is_file() {
        return Err(input_err(
            &sc.manifest,
            format!(
                "names the network {:?}, relative to its own folder: {} does not exist (the \
                 runs were moved without it?); pass --net NET, the network the runs were \
                 emulated on",
                sc.net_recorded,
                p.display()
            ),
        ));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observation_file_names() {
        for ok in ["veh0.obs", "a.rnx", "site0010.24o", "x.obs.gz", "Y.OBS"] {
            assert!(is_obs_name(ok), "{ok}");
        }
        for no in [".veh0.obs.tmp-12", "nav.24n", "notes.txt", "veh.obs.tmp"] {
            assert!(!is_obs_name(no), "{no}");
        }
    }
}
