//! Per-epoch errors of one run against its ground truth, and the statistics made of them.
//!
//! Pure maths: estimates, common biases, truth and the map come in as values; nothing touches
//! a file.
//!
//! # Definitions
//!
//! - An estimate is matched to the truth sample of the same vehicle nearest in time, if it lies
//!   within [`ScoreParams::time_tolerance_s`]; unmatched estimates are counted, not scored.
//! - Warm-up: a vehicle's estimates less than [`ScoreParams::warmup_s`] after its own first
//!   estimate are excluded (and counted), so vehicles that join late get the same settling
//!   time; common-bias estimates are excluded for the first `warmup_s` of the run.
//! - Horizontal error: Euclidean distance in the net plane (m). Along- and cross-track errors
//!   are its components along and across the *true* direction of travel: the truth's velocity
//!   when faster than [`HEADING_MIN_SPEED_MPS`], else the direction of the true lane at the true
//!   position, else the vehicle's last known direction. Cross-track is positive to the left.
//! - Percentiles: linear interpolation between order statistics (numpy's default).
//! - Lane identification accuracy: share of epochs whose estimated lane equals the true lane,
//!   over the epochs where the truth has a lane (an estimate without a lane counts as wrong).
//! - Consistency: share of epochs whose truth lies inside the estimate's 95 % ellipse,
//!   `e^T P^-1 e <= chi2_2(0.95)` ([`CHI2_2_95`]); an estimate whose covariance is not positive
//!   definite counts as outside.
use crate::estimate::{CommonBiasEstimate, VehicleEstimate};
use crate::frames::GpsTime;
use crate::gnss::truth::{Truth, TruthCommonBias, TruthSample};
use crate::gnss::SatId;
use crate::map::{LaneIndex, RoadMap};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

/// The 0.95 quantile of the chi-square distribution with 2 degrees of freedom, `-2 ln 0.05`.
pub const CHI2_2_95: f64 = 5.991_464_547_107_979;

/// Speed (m/s) above which the true velocity gives the direction of travel for along- and
/// cross-track errors (below it, velocity noise in the trace would dominate the direction).
pub const HEADING_MIN_SPEED_MPS: f64 = 0.5;

/// Scoring parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ScoreParams {
    /// Warm-up interval excluded from the statistics (s). Default 5 s.
    pub warmup_s: f64,
    /// Largest time difference between an estimate and its truth sample (s). Default 0.01 s
    /// (a tenth of the paper's 0.1 s epoch).
    pub time_tolerance_s: f64,
}

impl Default for ScoreParams {
    fn default() -> Self {
        ScoreParams {
            warmup_s: 5.0,
            time_tolerance_s: 0.01,
        }
    }
}

/// Errors scoring a run.
#[derive(Debug, thiserror::Error)]
pub enum ScoreError {
    /// A parameter is out of range.
    #[error("invalid score parameter {name} = {value}: {expected}")]
    BadParam {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
    /// An estimate holds NaN or infinity.
    #[error("run {run}: estimate of vehicle {vehicle} at GPS week {week} tow {tow_s} s has a non-finite {what}")]
    NonFinite {
        /// Run id.
        run: String,
        /// Vehicle.
        vehicle: String,
        /// GPS week.
        week: i32,
        /// Seconds of week.
        tow_s: f64,
        /// Which value.
        what: &'static str,
    },
    /// Reports that cannot be merged.
    #[error("cannot merge reports: {0}")]
    Merge(String),
    /// A report file could not be read or written.
    #[error("{}: {message}", path.display())]
    File {
        /// The file.
        path: std::path::PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Everything about one scored epoch of one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct EpochScore {
    /// Vehicle id.
    pub vehicle: String,
    /// Epoch.
    pub time: GpsTime,
    /// Seconds since the run's first estimate.
    pub t_s: f64,
    /// Estimated horizontal position (net x, y; m).
    pub est_xy_m: [f64; 2],
    /// True horizontal position (net x, y; m).
    pub true_xy_m: [f64; 2],
    /// Horizontal error (m).
    pub horizontal_m: f64,
    /// Along-track error (m), if a direction of travel was known.
    pub along_m: Option<f64>,
    /// Cross-track error (m, positive left), if a direction of travel was known.
    pub cross_m: Option<f64>,
    /// Whether the estimated lane is the true lane (None when the truth has no lane).
    pub lane_correct: Option<bool>,
    /// Determinant of the horizontal covariance (m^4).
    pub cov_det_m4: f64,
    /// Squared Mahalanobis distance of the truth from the estimate (None when the covariance is
    /// not positive definite).
    pub mahalanobis2: Option<f64>,
    /// Inside the warm-up interval (excluded from statistics).
    pub warmup: bool,
}

/// One common-bias estimate compared with the truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BiasEpoch {
    /// Satellite PRN.
    pub prn: u8,
    /// Seconds since the run's first estimate.
    pub t_s: f64,
    /// Estimate minus truth (m).
    pub error_m: f64,
    /// The estimate's standard deviation (m).
    pub sigma_m: f64,
    /// Inside the warm-up interval.
    pub warmup: bool,
}

/// Statistics of the horizontal error (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorStats {
    /// Root mean square.
    pub rms_m: f64,
    /// Mean.
    pub mean_m: f64,
    /// Median.
    pub median_m: f64,
    /// 95th percentile.
    pub p95_m: f64,
    /// Maximum.
    pub max_m: f64,
}

impl ErrorStats {
    /// Statistics of non-negative errors; None for an empty slice.
    ///
    /// ```
    /// use coopnav::score::ErrorStats;
    /// let s = ErrorStats::of(&[3.0, 4.0]).unwrap();
    /// assert_eq!(s.rms_m, 12.5f64.sqrt());
    /// assert_eq!(s.median_m, 3.5);
    /// assert_eq!(s.max_m, 4.0);
    /// ```
    pub fn of(errors_m: &[f64]) -> Option<ErrorStats> {
        if errors_m.is_empty() {
            return None;
        }
        let mut v = errors_m.to_vec();
        v.sort_by(f64::total_cmp);
        let n = v.len() as f64;
        Some(ErrorStats {
            rms_m: (v.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
            mean_m: v.iter().sum::<f64>() / n,
            median_m: percentile_sorted(&v, 0.5),
            p95_m: percentile_sorted(&v, 0.95),
            max_m: v[v.len() - 1],
        })
    }
}

/// The `q` quantile (0..=1) of sorted values by linear interpolation between order statistics.
pub fn percentile_sorted(sorted: &[f64], q: f64) -> f64 {
    let pos = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let lo = pos.floor() as usize;
    let hi = pos.ceil() as usize;
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

fn rms(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut s, mut n) = (0.0, 0usize);
    for x in v {
        s += x * x;
        n += 1;
    }
    (n > 0).then(|| (s / n as f64).sqrt())
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    Some(percentile_sorted(&v, 0.5))
}

/// Metrics of a set of epochs (one vehicle, or all vehicles of a run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Scored epochs (vehicle-epochs after warm-up).
    pub epochs: usize,
    /// Horizontal error statistics (None without scored epochs).
    pub horizontal: Option<ErrorStats>,
    /// Along-track RMS (m).
    pub along_track_rms_m: Option<f64>,
    /// Cross-track RMS (m).
    pub cross_track_rms_m: Option<f64>,
    /// Lane identification accuracy (0..1).
    pub lane_id_accuracy: Option<f64>,
    /// Epochs where the truth had a lane.
    pub lane_epochs: usize,
    /// Median determinant of the horizontal covariance (m^4).
    pub cov_det_median_m4: Option<f64>,
    /// Share of epochs with the truth inside the 95 % ellipse.
    pub consistency_95: Option<f64>,
}

impl Metrics {
    /// Metrics of the non-warm-up epochs among `epochs`.
    pub fn of<'a>(epochs: impl IntoIterator<Item = &'a EpochScore>) -> Metrics {
        let scored: Vec<&EpochScore> = epochs.into_iter().filter(|e| !e.warmup).collect();
        let horiz: Vec<f64> = scored.iter().map(|e| e.horizontal_m).collect();
        let lanes: Vec<bool> = scored.iter().filter_map(|e| e.lane_correct).collect();
        let n = scored.len();
        Metrics {
            epochs: n,
            horizontal: ErrorStats::of(&horiz),
            along_track_rms_m: rms(scored.iter().filter_map(|e| e.along_m)),
            cross_track_rms_m: rms(scored.iter().filter_map(|e| e.cross_m)),
            lane_id_accuracy: (!lanes.is_empty())
                .then(|| lanes.iter().filter(|&&c| c).count() as f64 / lanes.len() as f64),
            lane_epochs: lanes.len(),
            cov_det_median_m4: median(scored.iter().map(|e| e.cov_det_m4).collect()),
            consistency_95: (n > 0).then(|| {
                scored
                    .iter()
                    .filter(|e| e.mahalanobis2.is_some_and(|m| m <= CHI2_2_95))
                    .count() as f64
                    / n as f64
            }),
        }
    }
}

/// Common-bias estimation error of one satellite over a run (after warm-up).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SatBiasError {
    /// Satellite PRN.
    pub prn: u8,
    /// Matched epochs.
    pub epochs: usize,
    /// RMS of estimate minus truth (m).
    pub rms_m: f64,
    /// Mean of estimate minus truth (m).
    pub mean_m: f64,
    /// Mean of the estimates' sigma (m).
    pub mean_sigma_m: f64,
    /// Share of epochs with |error| <= 2 sigma.
    pub within_2sigma: f64,
}

/// What one run of one method produced, with its truth.
#[derive(Debug, Clone, Copy)]
pub struct RunInput<'a> {
    /// Noise model (emulator preset), e.g. `paper-multipath-free`.
    pub noise_model: &'a str,
    /// Method, e.g. `rbpf`.
    pub method: &'a str,
    /// Run id, unique within (noise model, method), e.g. `seed-0003`.
    pub run: &'a str,
    /// The emulator seed of the run, if known.
    pub seed: Option<u64>,
    /// Every vehicle estimate of the run.
    pub estimates: &'a [VehicleEstimate],
    /// Common-bias estimates (empty for methods without them).
    pub common_bias: &'a [CommonBiasEstimate],
    /// Ground truth of the run.
    pub truth: &'a Truth,
    /// The road map (for lane directions).
    pub map: &'a RoadMap,
    /// Wall time the estimator took (s), if measured.
    pub run_time_s: Option<f64>,
}

/// The scored summary of one run: what report.json keeps per run, so that reports merge
/// exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRow {
    /// Noise model.
    pub noise_model: String,
    /// Method.
    pub method: String,
    /// Run id.
    pub run: String,
    /// Emulator seed.
    pub seed: Option<u64>,
    /// Vehicles with estimates.
    pub vehicles: usize,
    /// Distinct estimate epochs.
    pub epochs: usize,
    /// Vehicle estimates excluded as warm-up.
    pub warmup_excluded: usize,
    /// Vehicle estimates without a truth sample within the tolerance.
    pub unmatched: usize,
    /// Estimator wall time (s).
    pub run_time_s: Option<f64>,
    /// Distinct epochs per second of wall time.
    pub epochs_per_s: Option<f64>,
    /// Metrics over all vehicles.
    pub overall: Metrics,
    /// Metrics per vehicle.
    pub per_vehicle: BTreeMap<String, Metrics>,
    /// Common-bias error per satellite (empty for methods without common biases).
    pub common_bias: Vec<SatBiasError>,
}

/// The per-epoch series of one run (for plots).
#[derive(Debug, Clone, PartialEq)]
pub struct RunSeries {
    /// Noise model.
    pub noise_model: String,
    /// Method.
    pub method: String,
    /// Run id.
    pub run: String,
    /// Emulator seed.
    pub seed: Option<u64>,
    /// Scored epochs, grouped by vehicle in time order.
    pub epochs: Vec<EpochScore>,
    /// Common-bias errors, by satellite in time order.
    pub bias: Vec<BiasEpoch>,
}

/// Nearest-in-time lookup in a time-sorted slice.
fn nearest<'a, T>(
    items: &'a [T],
    t: &GpsTime,
    time_of: impl Fn(&T) -> GpsTime,
    tol_s: f64,
) -> Option<&'a T> {
    let i = items.partition_point(|x| time_of(x).diff_s(t) < 0.0);
    let mut best: Option<(&T, f64)> = None;
    for j in [i.wrapping_sub(1), i] {
        if let Some(x) = items.get(j) {
            let d = time_of(x).diff_s(t).abs();
            if d <= tol_s && best.is_none_or(|(_, bd)| d < bd) {
                best = Some((x, d));
            }
        }
    }
    best.map(|(x, _)| x)
}

fn check_finite(run: &str, e: &VehicleEstimate) -> Result<(), ScoreError> {
    let bad = |what| ScoreError::NonFinite {
        run: run.to_string(),
        vehicle: e.vehicle.clone(),
        week: e.time.week,
        tow_s: e.time.tow_s,
        what,
    };
    if !e.pos_m[..2].iter().all(|v| v.is_finite()) {
        return Err(bad("position"));
    }
    if !e.cov_xy_m2.iter().all(|v| v.is_finite()) {
        return Err(bad("covariance"));
    }
    Ok(())
}

/// Scores one run: its summary row and its per-epoch series.
pub fn score_run(
    input: &RunInput<'_>,
    params: &ScoreParams,
) -> Result<(RunRow, RunSeries), ScoreError> {
    if !(params.warmup_s >= 0.0 && params.warmup_s.is_finite()) {
        return Err(ScoreError::BadParam {
            name: "warmup_s",
            value: params.warmup_s,
            expected: "a finite number >= 0",
        });
    }
    if !(params.time_tolerance_s >= 0.0 && params.time_tolerance_s.is_finite()) {
        return Err(ScoreError::BadParam {
            name: "time_tolerance_s",
            value: params.time_tolerance_s,
            expected: "a finite number >= 0",
        });
    }
    for e in input.estimates {
        check_finite(input.run, e)?;
    }
    // Truth by vehicle, time-sorted.
    let mut truth_by_vehicle: HashMap<&str, Vec<&TruthSample>> = HashMap::new();
    for s in &input.truth.samples {
        truth_by_vehicle.entry(&s.vehicle).or_default().push(s);
    }
    for v in truth_by_vehicle.values_mut() {
        v.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
    }
    let index = LaneIndex::all_lanes(input.map);
    let lanes: HashMap<&str, usize> = (input.map.lanes.iter().enumerate())
        .map(|(i, l)| (l.id.as_str(), i))
        .collect();
    // Estimates by vehicle (sorted by id for a fixed order), each time-sorted.
    let mut by_vehicle: BTreeMap<&str, Vec<&VehicleEstimate>> = BTreeMap::new();
    for e in input.estimates {
        by_vehicle.entry(&e.vehicle).or_default().push(e);
    }
    for v in by_vehicle.values_mut() {
        v.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
    }
    let t0 = input
        .estimates
        .iter()
        .map(|e| e.time)
        .chain(input.common_bias.iter().map(|b| b.time))
        .min_by(|a, b| a.diff_s(b).total_cmp(&0.0));
    let mut distinct: Vec<f64> = input.estimates.iter().map(|e| e.time.total_s()).collect();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();

    let mut epochs = Vec::with_capacity(input.estimates.len());
    let (mut unmatched, mut warmup_excluded) = (0usize, 0usize);
    for (vehicle, ests) in &by_vehicle {
        let truth = truth_by_vehicle
            .get(vehicle)
            .map(Vec::as_slice)
            .unwrap_or(&[]);
        let first = ests[0].time;
        let mut heading: Option<f64> = None;
        for e in ests {
            let Some(s) = nearest(truth, &e.time, |s| s.time, params.time_tolerance_s) else {
                unmatched += 1;
                continue;
            };
            let err = [e.pos_m[0] - s.pos_m[0], e.pos_m[1] - s.pos_m[1]];
            let speed = s.vel_mps[0].hypot(s.vel_mps[1]);
            let h = if speed.is_finite() && speed >= HEADING_MIN_SPEED_MPS {
                Some(s.vel_mps[1].atan2(s.vel_mps[0]))
            } else {
                s.lane
                    .as_deref()
                    .and_then(|id| lanes.get(id))
                    .and_then(|&l| index.lane_heading_at(l, [s.pos_m[0], s.pos_m[1]]))
                    .or(heading)
            };
            heading = h;
            let (along, cross) = match h {
                Some(h) => {
                    let (sn, cs) = h.sin_cos();
                    (
                        Some(err[0] * cs + err[1] * sn),
                        Some(-err[0] * sn + err[1] * cs),
                    )
                }
                None => (None, None),
            };
            let [a, b, c, d] = e.cov_xy_m2;
            let (b, c) = (0.5 * (b + c), 0.5 * (b + c));
            let det = a * d - b * c;
            let mahalanobis2 = (a > 0.0 && det > 0.0).then(|| {
                (d * err[0] * err[0] - (b + c) * err[0] * err[1] + a * err[1] * err[1]) / det
            });
            let warmup = e.time.diff_s(&first) < params.warmup_s;
            warmup_excluded += warmup as usize;
            epochs.push(EpochScore {
                vehicle: vehicle.to_string(),
                time: e.time,
                t_s: t0.map_or(0.0, |t0| e.time.diff_s(&t0)),
                est_xy_m: [e.pos_m[0], e.pos_m[1]],
                true_xy_m: [s.pos_m[0], s.pos_m[1]],
                horizontal_m: err[0].hypot(err[1]),
                along_m: along,
                cross_m: cross,
                lane_correct: s.lane.as_ref().map(|tl| e.lane.as_ref() == Some(tl)),
                cov_det_m4: det,
                mahalanobis2,
                warmup,
            });
        }
    }

    // Common biases.
    let mut truth_bias: BTreeMap<SatId, Vec<&TruthCommonBias>> = BTreeMap::new();
    for b in &input.truth.common_bias {
        truth_bias.entry(b.sat).or_default().push(b);
    }
    for v in truth_bias.values_mut() {
        v.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
    }
    let mut est_bias: Vec<&CommonBiasEstimate> = input
        .common_bias
        .iter()
        .filter(|b| b.bias_m.is_finite() && b.sigma_m.is_finite())
        .collect();
    est_bias.sort_by(|a, b| {
        a.prn
            .cmp(&b.prn)
            .then(a.time.diff_s(&b.time).total_cmp(&0.0))
    });
    let mut bias = Vec::new();
    for b in est_bias {
        let Some(tb) = truth_bias
            .get(&SatId::gps(b.prn))
            .and_then(|v| nearest(v, &b.time, |x| x.time, params.time_tolerance_s))
        else {
            continue;
        };
        let t_s = t0.map_or(0.0, |t0| b.time.diff_s(&t0));
        bias.push(BiasEpoch {
            prn: b.prn,
            t_s,
            error_m: b.bias_m - tb.common_m,
            sigma_m: b.sigma_m,
            warmup: t_s < params.warmup_s,
        });
    }
    let mut sat_errors = Vec::new();
    let mut k = 0;
    while k < bias.len() {
        let prn = bias[k].prn;
        let mut end = k;
        while end < bias.len() && bias[end].prn == prn {
            end += 1;
        }
        let scored: Vec<&BiasEpoch> = bias[k..end].iter().filter(|b| !b.warmup).collect();
        if !scored.is_empty() {
            let n = scored.len() as f64;
            sat_errors.push(SatBiasError {
                prn,
                epochs: scored.len(),
                rms_m: (scored.iter().map(|b| b.error_m * b.error_m).sum::<f64>() / n).sqrt(),
                mean_m: scored.iter().map(|b| b.error_m).sum::<f64>() / n,
                mean_sigma_m: scored.iter().map(|b| b.sigma_m).sum::<f64>() / n,
                within_2sigma: scored
                    .iter()
                    .filter(|b| b.error_m.abs() <= 2.0 * b.sigma_m)
                    .count() as f64
                    / n,
            });
        }
        k = end;
    }

    let per_vehicle: BTreeMap<String, Metrics> = by_vehicle
        .keys()
        .map(|v| {
            (
                v.to_string(),
                Metrics::of(epochs.iter().filter(|e| e.vehicle == *v)),
            )
        })
        .collect();
    let epochs_per_s = input
        .run_time_s
        .filter(|t| *t > 0.0 && t.is_finite())
        .map(|t| distinct.len() as f64 / t);
    let row = RunRow {
        noise_model: input.noise_model.to_string(),
        method: input.method.to_string(),
        run: input.run.to_string(),
        seed: input.seed,
        vehicles: by_vehicle.len(),
        epochs: distinct.len(),
        warmup_excluded,
        unmatched,
        run_time_s: input.run_time_s.filter(|t| t.is_finite()),
        epochs_per_s,
        overall: Metrics::of(&epochs),
        per_vehicle,
        common_bias: sat_errors,
    };
    let series = RunSeries {
        noise_model: row.noise_model.clone(),
        method: row.method.clone(),
        run: row.run.clone(),
        seed: row.seed,
        epochs,
        bias,
    };
    Ok((row, series))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Diagnostics;

    fn straight_map() -> RoadMap {
        crate::testkit::one_lane_map(1000.0)
    }

    fn truth_sample(k: usize, speed: f64) -> TruthSample {
        TruthSample {
            vehicle: "v".into(),
            time: GpsTime::new(2312, 0.1 * k as f64),
            pos_m: [speed * 0.1 * k as f64, 0.0, 0.0],
            lat_lon_h: [0.0; 3],
            vel_mps: [speed, 0.0],
            lane: Some("e_0".into()),
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
        }
    }

    fn estimate_at(s: &TruthSample, dx: f64, dy: f64, var: f64, lane: &str) -> VehicleEstimate {
        VehicleEstimate {
            vehicle: s.vehicle.clone(),
            time: s.time,
            pos_m: [s.pos_m[0] + dx, s.pos_m[1] + dy, 0.0],
            vel_mps: s.vel_mps,
            clock_bias_m: 0.0,
            clock_drift_mps: 0.0,
            cov_xy_m2: [var, 0.0, 0.0, var],
            lane: Some(lane.into()),
            diag: Diagnostics::default(),
        }
    }

    #[test]
    fn known_errors_give_known_metrics() {
        let map = straight_map();
        let truth = Truth {
            samples: (0..200).map(|k| truth_sample(k, 10.0)).collect(),
            ..Default::default()
        };
        // Along-track error 3 m, cross-track 4 m (left): horizontal 5 m; the 1 m^2 covariance
        // puts the truth at Mahalanobis^2 25, outside the 95 % ellipse; on even epochs the
        // variance is 10 m^2 (Mahalanobis^2 2.5, inside).
        let est: Vec<_> = truth
            .samples
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let var = if k % 2 == 0 { 10.0 } else { 1.0 };
                estimate_at(s, 3.0, 4.0, var, if k % 4 == 0 { "x_0" } else { "e_0" })
            })
            .collect();
        let input = RunInput {
            noise_model: "nm",
            method: "m",
            run: "r0",
            seed: Some(1),
            estimates: &est,
            common_bias: &[],
            truth: &truth,
            map: &map,
            run_time_s: Some(2.0),
        };
        let (row, series) = score_run(&input, &ScoreParams::default()).unwrap();
        // 5 s warm-up at 10 Hz: the first 50 epochs.
        assert_eq!(row.warmup_excluded, 50);
        assert_eq!(row.overall.epochs, 150);
        let h = row.overall.horizontal.unwrap();
        assert!((h.rms_m - 5.0).abs() < 1e-9 && (h.p95_m - 5.0).abs() < 1e-9);
        assert!((row.overall.along_track_rms_m.unwrap() - 3.0).abs() < 1e-9);
        assert!((row.overall.cross_track_rms_m.unwrap() - 4.0).abs() < 1e-9);
        assert!((row.overall.lane_id_accuracy.unwrap() - 113.0 / 150.0).abs() < 1e-12);
        assert!((row.overall.consistency_95.unwrap() - 0.5).abs() < 1e-12);
        assert!((row.overall.cov_det_median_m4.unwrap() - 50.5).abs() < 1e-9);
        assert_eq!(row.epochs_per_s, Some(100.0));
        assert_eq!(series.epochs.len(), 200);
    }

    #[test]
    fn standing_vehicle_uses_lane_direction() {
        let map = straight_map();
        let truth = Truth {
            samples: (0..10).map(|k| truth_sample(k, 0.0)).collect(),
            ..Default::default()
        };
        let est: Vec<_> = truth
            .samples
            .iter()
            .map(|s| estimate_at(s, 0.0, -1.5, 1.0, "e_0"))
            .collect();
        let input = RunInput {
            noise_model: "nm",
            method: "m",
            run: "r0",
            seed: None,
            estimates: &est,
            common_bias: &[],
            truth: &truth,
            map: &map,
            run_time_s: None,
        };
        let p = ScoreParams {
            warmup_s: 0.0,
            ..Default::default()
        };
        let (row, series) = score_run(&input, &p).unwrap();
        assert_eq!(series.epochs[3].cross_m, Some(-1.5));
        assert!((row.overall.cross_track_rms_m.unwrap() - 1.5).abs() < 1e-12);
        assert_eq!(row.overall.along_track_rms_m, Some(0.0));
    }

    #[test]
    fn estimate_off_in_time_is_unmatched_and_nan_is_an_error() {
        let map = straight_map();
        let truth = Truth {
            samples: (0..10).map(|k| truth_sample(k, 10.0)).collect(),
            ..Default::default()
        };
        let mut e = estimate_at(&truth.samples[2], 0.0, 0.0, 1.0, "e_0");
        e.time = e.time.add_s(0.05);
        let est = vec![e.clone()];
        let mut input = RunInput {
            noise_model: "nm",
            method: "m",
            run: "r0",
            seed: None,
            estimates: &est,
            common_bias: &[],
            truth: &truth,
            map: &map,
            run_time_s: None,
        };
        let (row, _) = score_run(&input, &ScoreParams::default()).unwrap();
        assert_eq!((row.unmatched, row.overall.epochs), (1, 0));
        assert_eq!(row.overall.horizontal, None);
        e.pos_m[1] = f64::NAN;
        let bad = vec![e];
        input.estimates = &bad;
        assert!(matches!(
            score_run(&input, &ScoreParams::default()),
            Err(ScoreError::NonFinite { .. })
        ));
    }

    #[test]
    fn common_bias_errors_per_satellite() {
        let map = straight_map();
        let t = |k: usize| GpsTime::new(2312, 0.1 * k as f64);
        let truth = Truth {
            samples: vec![],
            common_bias: (0..100)
                .map(|k| TruthCommonBias {
                    time: t(k),
                    sat: SatId::gps(5),
                    common_m: 2.0,
                })
                .collect(),
            multipath: vec![],
        };
        let est: Vec<_> = (0..100)
            .map(|k| CommonBiasEstimate {
                time: t(k),
                prn: 5,
                bias_m: if k % 2 == 0 { 2.5 } else { 1.0 },
                sigma_m: 0.3,
            })
            .collect();
        let input = RunInput {
            noise_model: "nm",
            method: "rbpf",
            run: "r0",
            seed: None,
            estimates: &[],
            common_bias: &est,
            truth: &truth,
            map: &map,
            run_time_s: None,
        };
        let (row, _) = score_run(&input, &ScoreParams::default()).unwrap();
        let s = &row.common_bias[0];
        assert_eq!((s.prn, s.epochs), (5, 50));
        assert!((s.mean_m - (-0.25)).abs() < 1e-12);
        assert!((s.rms_m - (0.5f64 * 0.25 + 0.5).sqrt()).abs() < 1e-12);
        assert!((s.within_2sigma - 0.5).abs() < 1e-12);
    }
}
