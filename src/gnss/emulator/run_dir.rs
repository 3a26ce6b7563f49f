//! An emulated run on disk:
//!
//! ```text
//! DIR/obs/VEHICLE.obs   one RINEX 3.04 observation file per vehicle
//! DIR/nav.rnx           the RINEX 3 navigation file the logs were made with
//! DIR/truth/*.csv       ground truth (see crate::gnss::truth)
//! DIR/manifest.json     scenario, inputs, seed, complete configuration, coopnav version
//! ```
//!
//! Every file is written atomically (temporary file + rename); `manifest.json` last, so a run
//! directory with a manifest is complete. The RINEX encoders are passed in, so this module
//! knows only the layout.
use super::{EmulatedRun, Manifest};
use crate::gnss::truth::{write_truth, TruthError};
use crate::gnss::{NavData, ObsLog};
use crate::util::AtomicFile;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Encoder of one observation log (e.g. RINEX 3.04).
pub type ObsEncoder<'a> = &'a (dyn Fn(&mut dyn Write, &ObsLog) -> io::Result<()> + Sync);
/// Encoder of the navigation data (e.g. RINEX 3 NAV).
pub type NavEncoder<'a> = &'a dyn Fn(&mut dyn Write, &NavData) -> io::Result<()>;

/// Errors writing a run directory.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// A file could not be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// The truth could not be written.
    #[error(transparent)]
    Truth(#[from] TruthError),
}

/// A file name for a vehicle id: characters other than ASCII letters, digits, `.`, `-` and
/// `_` become `_`; a name that collides with an earlier one gets `-2`, `-3`, ...
pub fn obs_file_names(ids: &[&str]) -> Vec<String> {
    let mut used = std::collections::HashSet::new();
    ids.iter()
        .map(|id| {
            let base: String = id
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            let base = if base.is_empty() || base.starts_with('.') {
                format!("_{base}")
            } else {
                base
            };
            let mut name = format!("{base}.obs");
            let mut n = 2;
            while !used.insert(name.to_ascii_lowercase()) {
                name = format!("{base}-{n}.obs");
                n += 1;
            }
            name
        })
        .collect()
}

fn atomic(
    path: &Path,
    f: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), RunDirError> {
    let io = |source| RunDirError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = AtomicFile::create(path).map_err(io)?;
    f(&mut file).map_err(io)?;
    file.commit().map_err(io)
}

/// Writes `run` into `dir` with the given encoders and `manifest` (whose `obs_files` is
/// filled in here). Observation files of an earlier run in `dir/obs` that this run does not
/// have are removed, so the directory describes this run only.
pub fn write_run_dir(
    dir: &Path,
    run: &EmulatedRun,
    manifest: &Manifest,
    obs: ObsEncoder,
    nav: NavEncoder,
) -> Result<Manifest, RunDirError> {
    let io_at = |p: &Path| {
        let p = p.to_path_buf();
        move |source| RunDirError::Io { path: p, source }
    };
    let obs_dir = dir.join("obs");
    std::fs::create_dir_all(&obs_dir).map_err(io_at(&obs_dir))?;
    let ids: Vec<&str> = run.logs.iter().map(|(id, _)| id.as_str()).collect();
    let names = obs_file_names(&ids);
    run.logs
        .par_iter()
        .zip(names.par_iter())
        .try_for_each(|((_, log), name)| atomic(&obs_dir.join(name), |w| obs(w, log)))?;
    let keep: std::collections::HashSet<&str> = names.iter().map(|s| s.as_str()).collect();
    for entry in std::fs::read_dir(&obs_dir).map_err(io_at(&obs_dir))? {
        let entry = entry.map_err(io_at(&obs_dir))?;
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if name.ends_with(".obs") && !keep.contains(name.as_ref()) {
            std::fs::remove_file(entry.path()).map_err(io_at(&entry.path()))?;
        }
    }
    atomic(&dir.join("nav.rnx"), |w| nav(w, &run.nav))?;
    write_truth(&dir.join("truth"), &run.truth)?;
    let mut m = manifest.clone();
    m.obs_files = ids
        .iter()
        .zip(&names)
        .map(|(id, n)| (id.to_string(), format!("obs/{n}")))
        .collect::<BTreeMap<_, _>>();
    let json = serde_json::to_vec_pretty(&m).map_err(|e| RunDirError::Io {
        path: dir.join("manifest.json"),
        source: io::Error::other(e),
    })?;
    atomic(&dir.join("manifest.json"), |w| {
        w.write_all(&json)?;
        w.write_all(b"\n")
    })?;
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_are_safe_and_unique() {
        let n = obs_file_names(&["veh0", "a/b", "a_b", "A_B", "", "..x"]);
        assert_eq!(
            n,
            [
                "veh0.obs",
                "a_b.obs",
                "a_b-2.obs",
                "A_B-3.obs",
                "_.obs",
                "_..x.obs"
            ]
        );
    }

    #[test]
    fn same_run_gives_same_bytes_and_stale_logs_are_removed() {
        use crate::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};
        let (traj, map) = crate::gnss::emulator::tests::straight_road(3, 2, None);
        let proj = crate::frames::NetProjection::from_location(&map.location, None).unwrap();
        let cfg = EmulatorConfig::realistic();
        let nav = synthetic_nav_for(&traj, &cfg);
        let run = emulate(&traj, &map, &proj, &nav, &cfg, 9).unwrap();
        // Stand-in encoders (the CLI passes the RINEX writers): JSON of the values.
        let obs =
            |w: &mut dyn Write, l: &ObsLog| serde_json::to_writer(w, l).map_err(io::Error::other);
        let navf =
            |w: &mut dyn Write, n: &NavData| serde_json::to_writer(w, n).map_err(io::Error::other);
        let manifest = Manifest {
            scenario: "t".into(),
            net_path: "n".into(),
            fcd_path: "f".into(),
            nav_path: None,
            buildings_path: None,
            preset: "realistic".into(),
            config_path: None,
            seed: 9,
            config: cfg.clone(),
            coopnav_version: "0".into(),
            vehicles: 3,
            vehicle_epochs: 63,
            obs_files: BTreeMap::new(),
        };
        let read_all = |d: &Path| {
            let mut v = Vec::new();
            for f in [
                "obs/veh0.obs",
                "obs/veh2.obs",
                "nav.rnx",
                "truth/vehicles.csv",
                "truth/common_bias.csv",
                "truth/multipath.csv",
                "manifest.json",
            ] {
                v.push(std::fs::read(d.join(f)).unwrap());
            }
            v
        };
        let a = tempfile::tempdir().unwrap();
        let b = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(b.path().join("obs")).unwrap();
        std::fs::write(b.path().join("obs/old.obs"), "stale").unwrap();
        let m = write_run_dir(a.path(), &run, &manifest, &obs, &navf).unwrap();
        assert_eq!(m.obs_files["veh1"], "obs/veh1.obs");
        let run2 = emulate(&traj, &map, &proj, &nav, &cfg, 9).unwrap();
        write_run_dir(b.path(), &run2, &manifest, &obs, &navf).unwrap();
        assert_eq!(read_all(a.path()), read_all(b.path()));
        assert!(!b.path().join("obs/old.obs").exists());
        let truth = crate::gnss::truth::read_truth(a.path()).unwrap();
        assert_eq!(truth.samples.len(), run.truth.samples.len());
        assert_eq!(truth.common_bias.len(), run.truth.common_bias.len());
    }
}
