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
use crate::frames::OrdTime;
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
    /// The satellite.
    pub prn: SatId,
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
        let mut acc = ErrorAcc::default();
        for &e in errors_m {
            acc.add(e);
        }
        acc.finish()
    }
}

/// [`ErrorStats`] accumulated one error at a time: the root mean square and the mean from
/// exact sums ([`ExactSum`]: the same to the last bit in any order), the median and the 95th
/// percentile from a [`Distribution`] (exact up to [`EXACT_VALUES`] errors, within
/// [`BIN_REL_WIDTH`] beyond), the maximum exact.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ErrorAcc {
    dist: Distribution,
    sum: ExactSum,
    squares: ExactSum,
}

impl ErrorAcc {
    /// Adds one error (m).
    pub fn add(&mut self, e: f64) {
        self.dist.add(e);
        self.sum.add(e);
        self.squares.add(e * e);
    }

    /// The statistics; None without errors.
    pub fn finish(&self) -> Option<ErrorStats> {
        let n = self.dist.len();
        if n == 0 {
            return None;
        }
        let nf = n as f64;
        Some(ErrorStats {
            rms_m: (self.squares.value() / nf).sqrt(),
            mean_m: self.sum.value() / nf,
            median_m: self.dist.quantile(0.5)?,
            p95_m: self.dist.quantile(0.95)?,
            max_m: self.dist.max()?,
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

/// A sum of floating-point numbers computed exactly and rounded once (Shewchuk's
/// non-overlapping partials, as Python's `math.fsum`): the same value in any order, so that a
/// run scored as a stream, in time order, gives the sums of a whole-run scoring.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExactSum {
    partials: Vec<f64>,
}

impl ExactSum {
    /// Adds a finite `x`.
    pub fn add(&mut self, mut x: f64) {
        let mut i = 0;
        for j in 0..self.partials.len() {
            let mut y = self.partials[j];
            if x.abs() < y.abs() {
                std::mem::swap(&mut x, &mut y);
            }
            let hi = x + y;
            let lo = y - (hi - x);
            if lo != 0.0 {
                self.partials[i] = lo;
                i += 1;
            }
            x = hi;
        }
        self.partials.truncate(i);
        self.partials.push(x);
    }

    /// The sum, correctly rounded.
    pub fn value(&self) -> f64 {
        let p = &self.partials;
        let Some(&top) = p.last() else {
            return 0.0;
        };
        let mut n = p.len() - 1;
        let (mut hi, mut lo) = (top, 0.0);
        while n > 0 {
            let x = hi;
            let y = p[n - 1];
            n -= 1;
            hi = x + y;
            lo = y - (hi - x);
            if lo != 0.0 {
                break;
            }
        }
        // Round half-even correctly when the rest of the partials push past the halfway point.
        if n > 0 && ((lo < 0.0 && p[n - 1] < 0.0) || (lo > 0.0 && p[n - 1] > 0.0)) {
            let y = lo * 2.0;
            let x = hi + y;
            if y == x - hi {
                hi = x;
            }
        }
        hi
    }
}

/// Values kept one by one by a [`Distribution`] before it bins them: up to this many, its
/// quantiles are the exact ones ([`percentile_sorted`]).
pub const EXACT_VALUES: usize = 1 << 16;

/// Relative width of a [`Distribution`]'s bins beyond [`EXACT_VALUES`] values: its quantiles
/// are then within this share of the exact ones (the bins are logarithmic, each value is
/// represented by its bin's geometric centre, clamped to the exact minimum and maximum).
pub const BIN_REL_WIDTH: f64 = 1e-3;

/// A distribution of values in bounded memory, for quantiles and CDF plots: exact up to
/// [`EXACT_VALUES`] values, then logarithmic bins of relative width [`BIN_REL_WIDTH`] (as
/// many as the values span: about 14,000 for errors from 1 mm to 1 km), whatever the count.
/// The minimum and maximum stay exact. Its state does not depend on the order of the values.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Distribution {
    /// The values, while at most [`EXACT_VALUES`].
    values: Vec<f64>,
    /// Counts per bin once binned: (sign, bin) in the order of the values.
    bins: BTreeMap<(i8, i64), u64>,
    binned: bool,
    n: usize,
    min: f64,
    max: f64,
}

impl Distribution {
    fn bin_of(x: f64) -> (i8, i64) {
        let k = |a: f64| (a.ln() / BIN_REL_WIDTH.ln_1p()).floor() as i64;
        if x > 0.0 {
            (1, k(x))
        } else if x < 0.0 {
            (-1, -k(-x))
        } else {
            (0, 0)
        }
    }

    fn bin_value(&self, b: (i8, i64)) -> f64 {
        let centre = |k: i64| ((k as f64 + 0.5) * BIN_REL_WIDTH.ln_1p()).exp();
        let v = match b {
            (1, k) => centre(k),
            (-1, k) => -centre(-k),
            _ => 0.0,
        };
        v.clamp(self.min, self.max)
    }

    /// Adds a finite value.
    pub fn add(&mut self, x: f64) {
        if self.n == 0 {
            (self.min, self.max) = (x, x);
        } else {
            self.min = self.min.min(x);
            self.max = self.max.max(x);
        }
        self.n += 1;
        if !self.binned && self.values.len() < EXACT_VALUES {
            self.values.push(x);
            return;
        }
        if !self.binned {
            self.binned = true;
            for v in std::mem::take(&mut self.values) {
                *self.bins.entry(Self::bin_of(v)).or_default() += 1;
            }
        }
        *self.bins.entry(Self::bin_of(x)).or_default() += 1;
    }

    /// Adds every value of `other`.
    pub fn merge(&mut self, other: &Distribution) {
        if other.n == 0 {
            return;
        }
        if !other.binned {
            for &v in &other.values {
                self.add(v);
            }
            return;
        }
        for &v in &self.values {
            *self.bins.entry(Self::bin_of(v)).or_default() += 1;
        }
        self.values = Vec::new();
        for (b, c) in &other.bins {
            *self.bins.entry(*b).or_default() += c;
        }
        if self.n == 0 {
            (self.min, self.max) = (other.min, other.max);
        } else {
            self.min = self.min.min(other.min);
            self.max = self.max.max(other.max);
        }
        self.n += other.n;
        self.binned = true;
    }

    /// Values added.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether no value was added.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The largest value.
    pub fn max(&self) -> Option<f64> {
        (self.n > 0).then_some(self.max)
    }

    /// The value of rank `r` (0-based, ascending) once binned.
    fn binned_rank(&self, r: usize) -> f64 {
        if r == 0 {
            return self.min;
        }
        if r + 1 >= self.n {
            return self.max;
        }
        let mut seen = 0u64;
        for (&b, &c) in &self.bins {
            seen += c;
            if seen > r as u64 {
                return self.bin_value(b);
            }
        }
        self.max
    }

    /// The `q` quantile as [`percentile_sorted`] defines it; None when empty.
    pub fn quantile(&self, q: f64) -> Option<f64> {
        if self.n == 0 {
            return None;
        }
        if !self.binned {
            let mut v = self.values.clone();
            v.sort_by(f64::total_cmp);
            return Some(percentile_sorted(&v, q));
        }
        let pos = q.clamp(0.0, 1.0) * (self.n - 1) as f64;
        let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
        let (a, b) = (self.binned_rank(lo), self.binned_rank(hi));
        Some(a + (b - a) * (pos - lo as f64))
    }

    /// The values in ascending order, or once binned `max_points` of them at evenly spaced
    /// ranks (each within [`BIN_REL_WIDTH`]): what a CDF is drawn from.
    pub fn sorted_sample(&self, max_points: usize) -> Vec<f64> {
        if !self.binned {
            let mut v = self.values.clone();
            v.sort_by(f64::total_cmp);
            return v;
        }
        let m = max_points.clamp(2, self.n);
        let mut out = Vec::with_capacity(m);
        let mut bins = self.bins.iter().peekable();
        let mut seen = 0u64;
        for i in 0..m {
            let r = ((i as f64) * (self.n - 1) as f64 / (m - 1) as f64).round() as usize;
            let v = if r == 0 {
                self.min
            } else if r + 1 >= self.n {
                self.max
            } else {
                loop {
                    let (&b, &c) = *bins.peek().expect("ranks below the count");
                    if seen + c > r as u64 {
                        break self.bin_value(b);
                    }
                    seen += c;
                    bins.next();
                }
            };
            out.push(v);
        }
        out
    }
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
        let mut acc = MetricsAcc::default();
        for e in epochs {
            acc.add(e);
        }
        acc.finish()
    }
}

/// [`Metrics`] accumulated one epoch at a time (warm-up epochs left out), in bounded memory:
/// the counts and shares exact, the root mean squares from exact sums, the percentiles and
/// the covariance median from [`Distribution`]s.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MetricsAcc {
    n: usize,
    horizontal: ErrorAcc,
    along: (ExactSum, usize),
    cross: (ExactSum, usize),
    lanes: usize,
    lanes_correct: usize,
    cov_det: Distribution,
    consistent: usize,
}

impl MetricsAcc {
    /// Adds one epoch (nothing when it is in the warm-up).
    pub fn add(&mut self, e: &EpochScore) {
        if e.warmup {
            return;
        }
        self.n += 1;
        self.horizontal.add(e.horizontal_m);
        if let Some(a) = e.along_m {
            self.along.0.add(a * a);
            self.along.1 += 1;
        }
        if let Some(c) = e.cross_m {
            self.cross.0.add(c * c);
            self.cross.1 += 1;
        }
        if let Some(c) = e.lane_correct {
            self.lanes += 1;
            self.lanes_correct += usize::from(c);
        }
        self.cov_det.add(e.cov_det_m4);
        self.consistent += usize::from(e.mahalanobis2.is_some_and(|m| m <= CHI2_2_95));
    }

    /// The metrics of the epochs added.
    pub fn finish(&self) -> Metrics {
        let rms = |(s, n): &(ExactSum, usize)| (*n > 0).then(|| (s.value() / *n as f64).sqrt());
        let n = self.n;
        Metrics {
            epochs: n,
            horizontal: self.horizontal.finish(),
            along_track_rms_m: rms(&self.along),
            cross_track_rms_m: rms(&self.cross),
            lane_id_accuracy: (self.lanes > 0)
                .then(|| self.lanes_correct as f64 / self.lanes as f64),
            lane_epochs: self.lanes,
            cov_det_median_m4: self.cov_det.quantile(0.5),
            consistency_95: (n > 0).then(|| self.consistent as f64 / n as f64),
        }
    }
}

/// Common-bias estimation error of one satellite over a run (after warm-up).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SatBiasError {
    /// The satellite (written as its PRN for GPS, its RINEX id otherwise).
    #[serde(with = "crate::gnss::prn_or_id")]
    pub prn: SatId,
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

/// What the plots take of one run: the time series of one vehicle (the lowest id among those
/// with a scored epoch), the common-bias errors, and the distribution of its horizontal
/// errors. Bounded whatever the run's length: a series longer than [`SERIES_POINTS`] (per
/// satellite: [`BIAS_SERIES_POINTS`]) keeps every second point, then every fourth, and so on.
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
    /// Scored epochs of one vehicle, in time order.
    pub epochs: Vec<EpochScore>,
    /// Common-bias errors, by satellite in time order.
    pub bias: Vec<BiasEpoch>,
    /// Horizontal errors of every vehicle's epochs after warm-up.
    pub horizontal_errors: Distribution,
}

/// Points of a run's vehicle time series kept before it is thinned ([`RunSeries`]).
pub const SERIES_POINTS: usize = 1 << 13;
/// Points of a run's common-bias series per satellite kept before it is thinned.
pub const BIAS_SERIES_POINTS: usize = 1 << 12;

/// A series that keeps at most `cap` points: when full, every second point goes and from then
/// on every second new point is skipped (then every fourth, ...).
#[derive(Debug, Clone, PartialEq)]
struct Thinned<T> {
    points: Vec<T>,
    stride: usize,
    seen: usize,
    cap: usize,
}

impl<T> Thinned<T> {
    fn new(cap: usize) -> Self {
        Thinned {
            points: Vec::new(),
            stride: 1,
            seen: 0,
            cap,
        }
    }

    fn push(&mut self, x: T) {
        if self.seen % self.stride == 0 {
            self.points.push(x);
            if self.points.len() > self.cap {
                let mut k = 0;
                self.points.retain(|_| {
                    k += 1;
                    k % 2 == 1
                });
                self.stride *= 2;
            }
        }
        self.seen += 1;
    }
}

/// The truth a run is scored against, read as the scoring goes: one vehicle's samples at a
/// time and the common biases in time order, so that a long run's truth need not be held.
pub trait TruthFeed: Sync {
    /// The samples of `vehicle` in time order.
    fn samples_of(
        &self,
        vehicle: &str,
    ) -> Box<dyn Iterator<Item = Result<TruthSample, ScoreError>> + '_>;
    /// The time of the latest sample of `vehicle` (`None`: it has none).
    fn last_time(&self, vehicle: &str) -> Option<GpsTime>;
    /// The true common biases in time order.
    fn common_bias(
        &self,
    ) -> Result<Box<dyn Iterator<Item = Result<TruthCommonBias, ScoreError>> + '_>, ScoreError>;
}

/// A [`Truth`] in memory as a [`TruthFeed`] (samples of a vehicle and common biases sorted
/// by time, ties in their order).
pub struct TruthInMemory<'a> {
    by_vehicle: HashMap<&'a str, Vec<&'a TruthSample>>,
    common_bias: Vec<&'a TruthCommonBias>,
}

impl<'a> TruthInMemory<'a> {
    /// Sorts `truth` for scoring.
    pub fn new(truth: &'a Truth) -> Self {
        let order = |a: &GpsTime, b: &GpsTime| a.diff_s(b).total_cmp(&0.0);
        let mut by_vehicle: HashMap<&str, Vec<&TruthSample>> = HashMap::new();
        for s in &truth.samples {
            by_vehicle.entry(&s.vehicle).or_default().push(s);
        }
        for v in by_vehicle.values_mut() {
            v.sort_by(|a, b| order(&a.time, &b.time));
        }
        let mut common_bias: Vec<&TruthCommonBias> = truth.common_bias.iter().collect();
        common_bias.sort_by(|a, b| order(&a.time, &b.time));
        TruthInMemory {
            by_vehicle,
            common_bias,
        }
    }
}

impl TruthFeed for TruthInMemory<'_> {
    fn samples_of(
        &self,
        vehicle: &str,
    ) -> Box<dyn Iterator<Item = Result<TruthSample, ScoreError>> + '_> {
        let v = self.by_vehicle.get(vehicle).map_or(&[][..], Vec::as_slice);
        Box::new(v.iter().map(|s| Ok((*s).clone())))
    }
    fn last_time(&self, vehicle: &str) -> Option<GpsTime> {
        self.by_vehicle.get(vehicle)?.last().map(|s| s.time)
    }
    fn common_bias(
        &self,
    ) -> Result<Box<dyn Iterator<Item = Result<TruthCommonBias, ScoreError>> + '_>, ScoreError>
    {
        Ok(Box::new(self.common_bias.iter().map(|c| Ok(**c))))
    }
}

/// A [`Truth`] in memory read as a feed without preparation (each call sorts what it gives:
/// for tests and small runs; [`TruthInMemory`] sorts once).
impl TruthFeed for Truth {
    fn samples_of(
        &self,
        vehicle: &str,
    ) -> Box<dyn Iterator<Item = Result<TruthSample, ScoreError>> + '_> {
        let mut v: Vec<&TruthSample> = self
            .samples
            .iter()
            .filter(|s| s.vehicle == vehicle)
            .collect();
        v.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
        Box::new(v.into_iter().map(|s| Ok(s.clone())))
    }
    fn last_time(&self, vehicle: &str) -> Option<GpsTime> {
        (self.samples.iter())
            .filter(|s| s.vehicle == vehicle)
            .map(|s| s.time)
            .max_by(|a, b| a.diff_s(b).total_cmp(&0.0))
    }
    fn common_bias(
        &self,
    ) -> Result<Box<dyn Iterator<Item = Result<TruthCommonBias, ScoreError>> + '_>, ScoreError>
    {
        let mut v: Vec<&TruthCommonBias> = self.common_bias.iter().collect();
        v.sort_by(|a, b| a.time.diff_s(&b.time).total_cmp(&0.0));
        Ok(Box::new(v.into_iter().map(|c| Ok(*c))))
    }
}

impl TruthFeed for crate::gnss::truth::TruthIndex {
    fn samples_of(
        &self,
        vehicle: &str,
    ) -> Box<dyn Iterator<Item = Result<TruthSample, ScoreError>> + '_> {
        let dir = self.dir().to_path_buf();
        Box::new(
            crate::gnss::truth::TruthIndex::samples_of(self, vehicle).map(move |r| {
                r.map_err(|e| ScoreError::File {
                    path: dir.clone(),
                    message: e.to_string(),
                })
            }),
        )
    }
    fn last_time(&self, vehicle: &str) -> Option<GpsTime> {
        crate::gnss::truth::TruthIndex::last_time(self, vehicle)
    }
    fn common_bias(
        &self,
    ) -> Result<Box<dyn Iterator<Item = Result<TruthCommonBias, ScoreError>> + '_>, ScoreError>
    {
        let dir = self.dir().to_path_buf();
        let err = move |e: crate::gnss::truth::TruthError| ScoreError::File {
            path: dir.clone(),
            message: e.to_string(),
        };
        let rows = crate::gnss::truth::TruthIndex::common_bias(self).map_err(err.clone())?;
        Ok(Box::new(rows.map(move |r| r.map_err(err.clone()))))
    }
}

/// Of time-ordered items, the one nearest to a time within a tolerance, for times that only
/// grow: the last item before the time and the first at or after it are held.
struct NearestCursor<'a, T> {
    items: Box<dyn Iterator<Item = Result<T, ScoreError>> + 'a>,
    before: Option<T>,
    next: Option<T>,
}

impl<'a, T> NearestCursor<'a, T> {
    fn new(
        mut items: Box<dyn Iterator<Item = Result<T, ScoreError>> + 'a>,
    ) -> Result<Self, ScoreError> {
        let next = items.next().transpose()?;
        Ok(NearestCursor {
            items,
            before: None,
            next,
        })
    }

    /// The item nearest to `t` within `tol_s` (ties: the earlier); `t` must not decrease.
    fn at(
        &mut self,
        t: &GpsTime,
        time_of: impl Fn(&T) -> GpsTime,
        tol_s: f64,
    ) -> Result<Option<&T>, ScoreError> {
        while self
            .next
            .as_ref()
            .is_some_and(|x| time_of(x).diff_s(t) < 0.0)
        {
            let n = self.items.next().transpose()?;
            self.before = std::mem::replace(&mut self.next, n);
        }
        let mut best: Option<(&T, f64)> = None;
        for x in [self.before.as_ref(), self.next.as_ref()]
            .into_iter()
            .flatten()
        {
            let d = time_of(x).diff_s(t).abs();
            if d <= tol_s && best.is_none_or(|(_, bd)| d < bd) {
                best = Some((x, d));
            }
        }
        Ok(best.map(|(x, _)| x))
    }
}

/// The true common bias of each satellite nearest to the times asked (which only grow), from
/// one time-ordered reading of the truth's common biases: per satellite the last value before
/// the time asked and those up to the tolerance after it.
struct BiasTruthCursor<'a> {
    rows: std::iter::Peekable<Box<dyn Iterator<Item = Result<TruthCommonBias, ScoreError>> + 'a>>,
    sats: HashMap<
        SatId,
        (
            Option<TruthCommonBias>,
            std::collections::VecDeque<TruthCommonBias>,
        ),
    >,
}

impl<'a> BiasTruthCursor<'a> {
    fn at(
        &mut self,
        sat: SatId,
        t: &GpsTime,
        tol_s: f64,
    ) -> Result<Option<TruthCommonBias>, ScoreError> {
        let settle = |(before, ahead): &mut (
            Option<TruthCommonBias>,
            std::collections::VecDeque<TruthCommonBias>,
        )| {
            while ahead.front().is_some_and(|x| x.time.diff_s(t) < 0.0) {
                *before = ahead.pop_front();
            }
        };
        loop {
            match self.rows.peek() {
                Some(Ok(r)) if r.time.diff_s(t) <= tol_s => {}
                Some(Err(_)) => return Err(self.rows.next().expect("peeked").expect_err("peeked")),
                _ => break,
            }
            let r = self.rows.next().expect("peeked")?;
            let e = self.sats.entry(r.sat).or_default();
            e.1.push_back(r);
            settle(e);
        }
        let Some(e) = self.sats.get_mut(&sat) else {
            return Ok(None);
        };
        settle(e);
        let mut best: Option<(TruthCommonBias, f64)> = None;
        for x in [e.0.as_ref(), e.1.front()].into_iter().flatten() {
            let d = x.time.diff_s(t).abs();
            if d <= tol_s && best.is_none_or(|(_, bd)| d < bd) {
                best = Some((*x, d));
            }
        }
        Ok(best.map(|(x, _)| x))
    }
}

/// Per satellite, the common-bias errors after warm-up, accumulated.
#[derive(Debug, Clone, Default)]
struct BiasAcc {
    n: usize,
    squares: ExactSum,
    sum: ExactSum,
    sigma: ExactSum,
    within_2sigma: usize,
}

/// A vehicle being scored.
struct VehicleState<'a> {
    first: GpsTime,
    /// Time of its last truth sample.
    truth_last: GpsTime,
    heading: Option<f64>,
    truth: NearestCursor<'a, TruthSample>,
    metrics: MetricsAcc,
}

/// One run scored as its estimates and common biases arrive in time order, holding only the
/// vehicles whose truth has not ended (a vehicle's metrics are final once the estimates are
/// past its last truth sample by more than the tolerance).
pub struct RunScorer<'a> {
    noise_model: String,
    method: String,
    run: String,
    seed: Option<u64>,
    run_time_s: Option<f64>,
    params: ScoreParams,
    truth: &'a dyn TruthFeed,
    index: LaneIndex,
    lanes: HashMap<String, usize>,
    t0: Option<GpsTime>,
    last: Option<GpsTime>,
    distinct: usize,
    open: HashMap<String, VehicleState<'a>>,
    /// (time of the last truth sample, vehicle) of the open vehicles.
    closing: std::collections::BinaryHeap<std::cmp::Reverse<(OrdTime, String)>>,
    per_vehicle: BTreeMap<String, Metrics>,
    overall: MetricsAcc,
    unmatched: usize,
    warmup_excluded: usize,
    series: Option<(String, Thinned<EpochScore>)>,
    errors: Distribution,
    bias_truth: Option<BiasTruthCursor<'a>>,
    bias_last: Option<GpsTime>,
    bias: BTreeMap<SatId, (BiasAcc, Thinned<BiasEpoch>)>,
}

impl<'a> RunScorer<'a> {
    /// A scorer of the run `input` names (its estimates and common biases are not read: they
    /// are given to [`RunScorer::estimate`] and [`RunScorer::common_bias`]) against `truth`;
    /// `t0` is the run's first estimate or common-bias time, the origin of the series' times.
    pub fn new(
        input: &RunInput<'_>,
        truth: &'a dyn TruthFeed,
        t0: Option<GpsTime>,
        params: &ScoreParams,
    ) -> Result<Self, ScoreError> {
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
        Ok(RunScorer {
            noise_model: input.noise_model.to_string(),
            method: input.method.to_string(),
            run: input.run.to_string(),
            seed: input.seed,
            run_time_s: input.run_time_s,
            params: *params,
            truth,
            index: LaneIndex::all_lanes(input.map),
            lanes: (input.map.lanes.iter().enumerate())
                .map(|(i, l)| (l.id.clone(), i))
                .collect(),
            t0,
            last: None,
            distinct: 0,
            open: HashMap::new(),
            closing: Default::default(),
            per_vehicle: BTreeMap::new(),
            overall: MetricsAcc::default(),
            unmatched: 0,
            warmup_excluded: 0,
            series: None,
            errors: Distribution::default(),
            bias_truth: None,
            bias_last: None,
            bias: BTreeMap::new(),
        })
    }

    /// Completes the vehicles whose truth ended more than the tolerance before `t`.
    fn close_before(&mut self, t: &GpsTime) {
        while let Some(std::cmp::Reverse((_, v))) = self.closing.peek() {
            let last = self.open[v].truth_last;
            if t.diff_s(&last) <= self.params.time_tolerance_s {
                break;
            }
            let std::cmp::Reverse((_, v)) = self.closing.pop().expect("peeked");
            if let Some(st) = self.open.remove(&v) {
                self.per_vehicle.insert(v, st.metrics.finish());
            }
        }
    }

    /// Scores the next estimate (estimates in time order).
    pub fn estimate(&mut self, e: &VehicleEstimate) -> Result<(), ScoreError> {
        check_finite(&self.run, e)?;
        if self.last.is_none_or(|l| l.total_s() != e.time.total_s()) {
            self.distinct += 1;
            self.last = Some(e.time);
            self.close_before(&e.time);
        }
        if !self.open.contains_key(&e.vehicle) {
            if self.per_vehicle.contains_key(&e.vehicle) {
                // Past its truth: no sample within the tolerance.
                self.unmatched += 1;
                return Ok(());
            }
            let tol = self.params.time_tolerance_s;
            match self.truth.last_time(&e.vehicle) {
                Some(last) if e.time.diff_s(&last) <= tol => {
                    let st = VehicleState {
                        first: e.time,
                        truth_last: last,
                        heading: None,
                        truth: NearestCursor::new(self.truth.samples_of(&e.vehicle))?,
                        metrics: MetricsAcc::default(),
                    };
                    self.open.insert(e.vehicle.clone(), st);
                    (self.closing).push(std::cmp::Reverse((
                        OrdTime(last.total_s()),
                        e.vehicle.clone(),
                    )));
                }
                _ => {
                    self.per_vehicle
                        .insert(e.vehicle.clone(), MetricsAcc::default().finish());
                    self.unmatched += 1;
                    return Ok(());
                }
            }
        }
        let st = self.open.get_mut(&e.vehicle).expect("opened above");
        let tol = self.params.time_tolerance_s;
        let Some(s) = st.truth.at(&e.time, |s| s.time, tol)? else {
            self.unmatched += 1;
            return Ok(());
        };
        let err = [e.pos_m[0] - s.pos_m[0], e.pos_m[1] - s.pos_m[1]];
        let speed = s.vel_mps[0].hypot(s.vel_mps[1]);
        let h = if speed.is_finite() && speed >= HEADING_MIN_SPEED_MPS {
            Some(s.vel_mps[1].atan2(s.vel_mps[0]))
        } else {
            s.lane
                .as_deref()
                .and_then(|id| self.lanes.get(id))
                .and_then(|&l| self.index.lane_heading_at(l, [s.pos_m[0], s.pos_m[1]]))
                .or(st.heading)
        };
        st.heading = h;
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
        let mahalanobis2 = (a > 0.0 && det > 0.0)
            .then(|| (d * err[0] * err[0] - (b + c) * err[0] * err[1] + a * err[1] * err[1]) / det);
        let warmup = e.time.diff_s(&st.first) < self.params.warmup_s;
        self.warmup_excluded += warmup as usize;
        let score = EpochScore {
            vehicle: e.vehicle.clone(),
            time: e.time,
            t_s: self.t0.map_or(0.0, |t0| e.time.diff_s(&t0)),
            est_xy_m: [e.pos_m[0], e.pos_m[1]],
            true_xy_m: [s.pos_m[0], s.pos_m[1]],
            horizontal_m: err[0].hypot(err[1]),
            along_m: along,
            cross_m: cross,
            lane_correct: s.lane.as_ref().map(|tl| e.lane.as_ref() == Some(tl)),
            cov_det_m4: det,
            mahalanobis2,
            warmup,
        };
        st.metrics.add(&score);
        self.overall.add(&score);
        if !score.warmup {
            self.errors.add(score.horizontal_m);
        }
        match &mut self.series {
            Some((v, s)) if *v == e.vehicle => s.push(score),
            Some((v, _)) if *v < e.vehicle => {}
            _ => {
                let mut s = Thinned::new(SERIES_POINTS);
                s.push(score);
                self.series = Some((e.vehicle.clone(), s));
            }
        }
        Ok(())
    }

    /// Scores the next common-bias estimate (in time order); non-finite ones are left out.
    pub fn common_bias(&mut self, b: &CommonBiasEstimate) -> Result<(), ScoreError> {
        if !(b.bias_m.is_finite() && b.sigma_m.is_finite()) {
            return Ok(());
        }
        if self.bias_last.is_some_and(|l| b.time.diff_s(&l) < 0.0) {
            return Err(ScoreError::File {
                path: self.run.clone().into(),
                message: format!(
                    "common-bias estimates out of time order at GPS week {} {} s",
                    b.time.week, b.time.tow_s
                ),
            });
        }
        self.bias_last = Some(b.time);
        if self.bias_truth.is_none() {
            self.bias_truth = Some(BiasTruthCursor {
                rows: self.truth.common_bias()?.peekable(),
                sats: HashMap::new(),
            });
        }
        let cursor = self.bias_truth.as_mut().expect("made above");
        let tol = self.params.time_tolerance_s;
        let Some(tb) = cursor.at(b.sat, &b.time, tol)? else {
            return Ok(());
        };
        let t_s = self.t0.map_or(0.0, |t0| b.time.diff_s(&t0));
        let epoch = BiasEpoch {
            prn: b.sat,
            t_s,
            error_m: b.bias_m - tb.common_m,
            sigma_m: b.sigma_m,
            warmup: t_s < self.params.warmup_s,
        };
        let (acc, series) = (self.bias)
            .entry(b.sat)
            .or_insert_with(|| (BiasAcc::default(), Thinned::new(BIAS_SERIES_POINTS)));
        if !epoch.warmup {
            acc.n += 1;
            acc.squares.add(epoch.error_m * epoch.error_m);
            acc.sum.add(epoch.error_m);
            acc.sigma.add(epoch.sigma_m);
            acc.within_2sigma += usize::from(epoch.error_m.abs() <= 2.0 * epoch.sigma_m);
        }
        series.push(epoch);
        Ok(())
    }

    /// The run's summary row and series.
    pub fn finish(mut self) -> (RunRow, RunSeries) {
        for (v, st) in std::mem::take(&mut self.open) {
            self.per_vehicle.insert(v, st.metrics.finish());
        }
        let mut sat_errors = Vec::new();
        let mut bias = Vec::new();
        for (prn, (acc, series)) in std::mem::take(&mut self.bias) {
            if acc.n > 0 {
                let n = acc.n as f64;
                sat_errors.push(SatBiasError {
                    prn,
                    epochs: acc.n,
                    rms_m: (acc.squares.value() / n).sqrt(),
                    mean_m: acc.sum.value() / n,
                    mean_sigma_m: acc.sigma.value() / n,
                    within_2sigma: acc.within_2sigma as f64 / n,
                });
            }
            bias.extend(series.points);
        }
        let epochs_per_s = self
            .run_time_s
            .filter(|t| *t > 0.0 && t.is_finite())
            .map(|t| self.distinct as f64 / t);
        let row = RunRow {
            noise_model: self.noise_model.clone(),
            method: self.method.clone(),
            run: self.run.clone(),
            seed: self.seed,
            vehicles: self.per_vehicle.len(),
            epochs: self.distinct,
            warmup_excluded: self.warmup_excluded,
            unmatched: self.unmatched,
            run_time_s: self.run_time_s.filter(|t| t.is_finite()),
            epochs_per_s,
            overall: self.overall.finish(),
            per_vehicle: self.per_vehicle,
            common_bias: sat_errors,
        };
        let series = RunSeries {
            noise_model: row.noise_model.clone(),
            method: row.method.clone(),
            run: row.run.clone(),
            seed: row.seed,
            epochs: self.series.map(|(_, s)| s.points).unwrap_or_default(),
            bias,
            horizontal_errors: self.errors,
        };
        (row, series)
    }
}

/// Scores one run from its estimates and common biases in time order (e.g. read from its
/// files as it goes) against `truth`.
pub fn score_stream<E, B>(
    input: &RunInput<'_>,
    mut estimates: std::iter::Peekable<E>,
    mut biases: std::iter::Peekable<B>,
    truth: &dyn TruthFeed,
    params: &ScoreParams,
) -> Result<(RunRow, RunSeries), ScoreError>
where
    E: Iterator<Item = Result<VehicleEstimate, ScoreError>>,
    B: Iterator<Item = Result<CommonBiasEstimate, ScoreError>>,
{
    let first_e = match estimates.peek() {
        Some(Ok(e)) => Some(e.time),
        _ => None,
    };
    let first_b = match biases.peek() {
        Some(Ok(b)) => Some(b.time),
        _ => None,
    };
    let t0 = [first_e, first_b]
        .into_iter()
        .flatten()
        .min_by(|a, b| a.diff_s(b).total_cmp(&0.0));
    let mut s = RunScorer::new(input, truth, t0, params)?;
    for e in estimates {
        s.estimate(&e?)?;
    }
    for b in biases {
        s.common_bias(&b?)?;
    }
    Ok(s.finish())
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

/// Scores one run in memory: its summary row and its series ([`score_stream`] on the
/// estimates and common biases sorted by time, ties in their order).
pub fn score_run(
    input: &RunInput<'_>,
    params: &ScoreParams,
) -> Result<(RunRow, RunSeries), ScoreError> {
    let order = |a: &GpsTime, b: &GpsTime| a.diff_s(b).total_cmp(&0.0);
    let mut est: Vec<&VehicleEstimate> = input.estimates.iter().collect();
    est.sort_by(|a, b| order(&a.time, &b.time));
    let mut bias: Vec<&CommonBiasEstimate> = input.common_bias.iter().collect();
    bias.sort_by(|a, b| order(&a.time, &b.time));
    let truth = TruthInMemory::new(input.truth);
    score_stream(
        input,
        est.into_iter().map(|e| Ok(e.clone())).peekable(),
        bias.into_iter().map(|b| Ok(*b)).peekable(),
        &truth,
        params,
    )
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
            receivers: vec![],
        };
        let est: Vec<_> = (0..100)
            .map(|k| CommonBiasEstimate {
                time: t(k),
                sat: SatId::gps(5),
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
        assert_eq!((s.prn, s.epochs), (SatId::gps(5), 50));
        assert!((s.mean_m - (-0.25)).abs() < 1e-12);
        assert!((s.rms_m - (0.5f64 * 0.25 + 0.5).sqrt()).abs() < 1e-12);
        assert!((s.within_2sigma - 0.5).abs() < 1e-12);
    }
}
