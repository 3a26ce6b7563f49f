//! `coopnav plot`: the GNSS diagnostics plots of one method's results
//! ([`crate::score::plots::diagnostics`]), per vehicle, with the truth's LOS/NLOS when the
//! run directory is given.
use super::{input_err, PipelineError};
use crate::output::diagnostics::{read_vehicle_diagnostics, vehicles_with_diagnostics};
use crate::output::{read_run_info, vehicle_file_stem};
use crate::score::plots::diagnostics::{nlos_key, render_vehicle_diagnostics, NlosSet};
use rayon::prelude::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Draws the diagnostics plots of `vehicles` (all vehicles with diagnostics when empty) of the
/// results directory `results` into `out`; with `logs` (the run directory, or its `truth/`),
/// the skyplot and residuals mark the truth's NLOS pseudo-ranges. Returns the files written,
/// in vehicle order.
pub fn plot_diagnostics(
    results: &Path,
    logs: Option<&Path>,
    vehicles: &[String],
    out: &Path,
) -> Result<Vec<PathBuf>, PipelineError> {
    let info = read_run_info(results)?;
    let have = vehicles_with_diagnostics(results)?;
    if have.is_empty() {
        return Err(input_err(
            results,
            "no VEHICLE.dop.csv here: run `coopnav run` with `--outputs ...,diagnostics` first",
        ));
    }
    let stems: Vec<String> = if vehicles.is_empty() {
        have
    } else {
        let mut s = Vec::new();
        for v in vehicles {
            let stem = vehicle_file_stem(v);
            if !have.contains(&stem) {
                return Err(input_err(
                    results,
                    format!(
                        "vehicle {v:?} has no diagnostics here ({} vehicles have)",
                        have.len()
                    ),
                ));
            }
            s.push(stem);
        }
        s
    };
    let nlos: Option<HashMap<String, NlosSet>> = match logs {
        None => None,
        Some(dir) => {
            let mut by: HashMap<String, NlosSet> =
                stems.iter().map(|s| (s.clone(), NlosSet::new())).collect();
            crate::gnss::truth::for_each_multipath(dir, |m| {
                if m.nlos_delay_m.is_some() {
                    if let Some(set) = by.get_mut(&vehicle_file_stem(&m.vehicle)) {
                        set.insert(nlos_key(&m.time, m.sat));
                    }
                }
            })
            .map_err(|e| input_err(dir, e.to_string()))?;
            Some(by)
        }
    };
    let label = format!("{} on {}", info.method, info.run);
    let files: Vec<Result<Vec<PathBuf>, PipelineError>> = stems
        .par_iter()
        .map(|stem| {
            let epochs = read_vehicle_diagnostics(results, stem)?;
            let set = nlos.as_ref().and_then(|m| m.get(stem));
            Ok(render_vehicle_diagnostics(out, stem, &label, &epochs, set)?)
        })
        .collect();
    let mut all = Vec::new();
    for f in files {
        all.extend(f?);
    }
    Ok(all)
}
