//! Every estimator parameter, loadable from TOML (`deny_unknown_fields`), with the paper's
//! Table 1 values as documented defaults wherever coopnav does not deliberately go further.
//!
//! Paper symbols (Shen, Zhao, Sun, Table 1) are named in each field's doc comment.
use serde::{Deserialize, Serialize};

/// Errors loading or validating a configuration.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The TOML text could not be parsed into the configuration.
    #[error("configuration {origin}: {message}")]
    Parse {
        /// Where the text came from (a path or `<string>`).
        origin: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// A configuration file could not be read as text.
    #[error("configuration {origin}: {message}")]
    Read {
        /// The file.
        origin: String,
        /// What went wrong (the operating system's error, or where the text is not UTF-8).
        message: String,
    },
    /// A value of a named configuration file is impossible.
    #[error("configuration {origin}: {inner}")]
    InFile {
        /// Where the text came from.
        origin: String,
        /// What is wrong.
        inner: Box<ConfigError>,
    },
    /// A key of an older version, renamed: the new key's name and how to convert the value.
    #[error("configuration {origin}: line {line}: {} is now {} ({})", key.old, key.new, key.how)]
    Renamed {
        /// Where the text came from.
        origin: String,
        /// The line of the old key (1-based).
        line: usize,
        /// The renamed key.
        key: &'static RenamedKey,
    },
    /// A value is impossible.
    #[error("{field} = {value}: {expected}")]
    Invalid {
        /// The dotted field name, e.g. `rbpf.alpha1`.
        field: &'static str,
        /// The value found.
        value: String,
        /// What is expected instead.
        expected: String,
    },
}

/// How the probability that a vehicle's position Gaussian lies on a lane is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LaneProbability {
    /// Exact for straight segments: a 1-D normal CDF across the segment integrated along it.
    Exact,
    /// The paper's Monte Carlo with `map.mc_samples` samples.
    MonteCarlo,
    /// Not the share on the lane but how well the Gaussian sits on a lane's centre line when
    /// drivers keep within `map.lateral_sigma_m` of it (coopnav option): the expectation of
    /// `exp(-n^2 / (2 sigma^2))` over the position, n the distance across the centre line.
    CentreLine,
}

/// Form of the particle weight from the pseudo-ranges.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WeightForm {
    /// Joint predictive likelihood of the accepted pseudo-ranges (sequential scalar updates).
    Exact,
    /// The paper's product of independent scalar terms from the prior (normaliser fixed to
    /// 1/sqrt(2 pi P)).
    Paper,
}

/// How the RBPF's common biases are initialised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BiasInit {
    /// The paper: true common biases plus N(0, `rbpf.truth_sigma_n2_m2`). Needs the truth.
    Truth,
    /// coopnav: residual-space part from the group's mean single-receiver residuals, the
    /// horizontal part from a static map-matching search (no truth).
    Map,
}

/// Shape of the RBPF's roughening of the common offset after resampling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RougheningMode {
    /// The same standard deviation in every direction: factor x the set's spread.
    Isotropic,
    /// Along each principal direction of the weighted spread, at most the spread the map
    /// weight removed in that direction this epoch.
    Observed,
}

/// Motion model of the per-vehicle EKFs (paper eq. for R_t). The acceleration variances
/// (`*_m2s4`) are the paper's, for an acceleration held over its 0.1 s epoch; over another
/// interval dt they are scaled by 0.1 s / dt ([`crate::estimate::ekf::process_noise`]), so a
/// log at 1 Hz diffuses the velocity as much per second as one at 10 Hz.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionConfig {
    /// sigma_ax^2: acceleration variance along the heading (m^2/s^4). Paper 1; coopnav's
    /// default is larger so that braking and accelerating traffic (several m/s^2) stays inside
    /// the prediction. Chosen on the tuning scenarios (intersection, grid):
    /// `coopnav reproduce --scenario intersection,grid --config FILE` measures a value.
    pub sigma_ax2_m2s4: f64,
    /// sigma_ay^2: acceleration variance across the heading (m^2/s^4). Paper 0.01; coopnav's
    /// default 1, so that a curve's centripetal acceleration (v^2 / r: 2.3 m/s^2 on a 400 m
    /// curve at 30 m/s) and a lane change stay inside the prediction. With 0.01 the EKF cannot
    /// turn with the road: it lags across the lane on every curve and its gate then rejects
    /// the pseudo-ranges that would pull it back.
    pub sigma_ay2_m2s4: f64,
    /// Clock bias random walk: the variance the receiver clock bias gains per second
    /// (m^2/s), whatever the epoch interval. The paper's per-epoch sigma_b^2 dt^2 (sigma_b^2 =
    /// 1 m^2/s^2 at its dt = 0.1 s) is 0.1 m^2/s; the same here (it replaces `sigma_b2_m2s2`).
    pub clock_random_walk_m2_per_s: f64,
    /// sigma_d^2: clock drift random walk (m^2/s^4). Paper 1.
    pub sigma_d2_m2s4: f64,
    /// Below this speed the heading is unknown and the process noise is isotropic with the
    /// along-track variance (m/s).
    pub min_heading_speed_mps: f64,
    /// Two motion modes per vehicle in every RBPF particle (coopnav default; the paper has one
    /// mode; `ekf` and the smoother always use the single mode):
    /// *cruise* with the `cruise_*` variances and *manoeuvre* with `sigma_ax2_m2s4` /
    /// `sigma_ay2_m2s4`. Each particle's vehicle switches mode at random (`mode_switch_per_s`)
    /// and the particle weights pick the mode the pseudo-ranges support, so a vehicle driving
    /// steadily is smoothed with the small variance and a braking one is still tracked.
    pub modes: bool,
    /// sigma_ax^2 of the cruise mode (m^2/s^4).
    pub cruise_sigma_ax2_m2s4: f64,
    /// sigma_ay^2 of the cruise mode (m^2/s^4).
    pub cruise_sigma_ay2_m2s4: f64,
    /// Rate of switching between the modes (1/s); the probability over a step dt is
    /// 1 - exp(-rate dt).
    pub mode_switch_per_s: f64,
    /// Across-track acceleration variance where the lane geometry turns (m^2/s^4; RBPF only,
    /// coopnav option; 0 = off): a vehicle whose predicted position (the particles' mean) is
    /// within `turn_radius_m` of a junction-internal lane that turns by more than
    /// `turn_min_deg` gets at least this sigma_ay^2 in every mode, so a 90 degree turn
    /// (centripetal acceleration v^2 / r, about 2-4 m/s^2 at urban speeds) is followed while
    /// straight driving keeps the small across-track variance.
    pub turn_sigma_ay2_m2s4: f64,
    /// Distance from a turning junction-internal lane within which `turn_sigma_ay2_m2s4`
    /// applies (m).
    pub turn_radius_m: f64,
    /// Smallest heading change between a junction-internal lane's first and last piece for it
    /// to count as a turn (deg).
    pub turn_min_deg: f64,
    /// With `modes`, apply `turn_sigma_ay2_m2s4` in the manoeuvre mode only (the particle
    /// weights then pick whether a vehicle near a turn is turning); otherwise in both modes.
    pub turn_manoeuvre_only: bool,
}

impl Default for MotionConfig {
    fn default() -> Self {
        MotionConfig {
            sigma_ax2_m2s4: 30.0,
            sigma_ay2_m2s4: 1.0,
            clock_random_walk_m2_per_s: PAPER_DT_S * 1.0,
            sigma_d2_m2s4: 1.0,
            min_heading_speed_mps: 0.5,
            modes: true,
            cruise_sigma_ax2_m2s4: 0.1,
            cruise_sigma_ay2_m2s4: 0.01,
            mode_switch_per_s: 0.2,
            turn_sigma_ay2_m2s4: 4.0,
            turn_radius_m: 5.0,
            turn_min_deg: 30.0,
            turn_manoeuvre_only: true,
        }
    }
}

/// Pseudo-range measurement model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasurementConfig {
    /// sigma_z^2: pseudo-range white-noise variance (m^2). Paper 1.
    pub sigma_z2_m2: f64,
    /// Satellites below this elevation are not used (deg).
    pub elevation_mask_deg: f64,
    /// Elevation-dependent part of the pseudo-range error for the RBPF (coopnav; 0 = off, the
    /// paper): the variance is sigma_z^2 + (s0 exp(-el / scale))^2, the usual exponential
    /// model of multipath and residual atmosphere at low elevation. s0 (m). Default 10 (a
    /// satellite at 15 deg has sigma 3.8 m, one at 60 deg 1.0 m), chosen on the tuning
    /// scenarios: real receivers' low satellites are worse, and a filter that trusts them as
    /// much as the zenith loses lock on them.
    pub elevation_sigma0_m: f64,
    /// Elevation scale of that model (deg).
    pub elevation_scale_deg: f64,
    /// Doppler (pseudo-range rate) noise standard deviation (m/s) of the `ekf` and `rbpf`
    /// velocity update from each vehicle's Doppler velocity fix
    /// ([`crate::estimate::geom::VelocityFix`]); 0 = Dopplers not used (the paper's filters
    /// read pseudo-ranges only). Logs without `D1C` run as with 0. Default 0.3 m/s (1.6 Hz),
    /// chosen on the tuning scenarios among 0.1, 0.3 and 1: a low-cost receiver's Doppler in
    /// a street, not a laboratory's; observed velocity is what the pseudo-ranges cannot give a
    /// vehicle that brakes and accelerates.
    pub doppler_sigma_mps: f64,
}

impl Default for MeasurementConfig {
    fn default() -> Self {
        MeasurementConfig {
            sigma_z2_m2: 1.0,
            elevation_mask_deg: 5.0,
            elevation_sigma0_m: 10.0,
            elevation_scale_deg: 15.0,
            doppler_sigma_mps: 0.3,
        }
    }
}

/// Initial uncertainty of a vehicle's EKF around its first single-receiver fix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InitConfig {
    /// Initial velocity standard deviation per axis (m/s).
    pub sigma_vel_mps: f64,
    /// Initial clock drift standard deviation (m/s).
    pub sigma_clock_drift_mps: f64,
    /// Floor on the initial position standard deviation per axis (m).
    pub min_sigma_pos_m: f64,
}

impl Default for InitConfig {
    fn default() -> Self {
        InitConfig {
            sigma_vel_mps: 10.0,
            sigma_clock_drift_mps: 10.0,
            min_sigma_pos_m: 1.0,
        }
    }
}

/// Map use: lane probability, direction of travel, heights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MapConfig {
    /// How the map weight is computed. coopnav default `centre_line`; `exact` is the paper's
    /// on-lane probability without sampling noise; paper `monte_carlo`.
    pub lane_probability: LaneProbability,
    /// N_m: Monte Carlo samples per vehicle and particle. Paper 100.
    pub mc_samples: usize,
    /// Use the lane's direction of travel against the vehicle's velocity (coopnav; paper off).
    pub use_direction: bool,
    /// A lane counts only when its direction is within this angle of the velocity (deg).
    pub max_heading_diff_deg: f64,
    /// Below this estimated speed the direction is not used (m/s).
    pub min_direction_speed_mps: f64,
    /// Floor of the on-lane probability, so that a vehicle briefly off every lane (parking,
    /// a map gap) cannot zero a whole particle set.
    pub min_lane_probability: f64,
    /// Height (m, ellipsoidal) used where the map's lanes carry no z: `"auto"` (default) takes
    /// the median height of the receivers' own single-point fixes over the run's first
    /// seconds ([`crate::estimate::auto_ground_height_m`]); a number fixes it.
    pub ground_height_m: GroundHeight,
    /// Lateral standard deviation of a vehicle about its lane's centre line for
    /// `lane_probability = "centre_line"` (m). 0.3 m: the lateral spread of human drivers in
    /// naturalistic driving studies (about 0.2-0.4 m), the emulator's lateral wander.
    pub lateral_sigma_m: f64,
}

impl Default for MapConfig {
    fn default() -> Self {
        MapConfig {
            lane_probability: LaneProbability::CentreLine,
            mc_samples: 100,
            use_direction: true,
            max_heading_diff_deg: 60.0,
            min_direction_speed_mps: 1.0,
            min_lane_probability: 1e-6,
            ground_height_m: GroundHeight::Auto,
            lateral_sigma_m: 0.3,
        }
    }
}

/// The ground height where the map's lanes carry no z (`map.ground_height_m`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GroundHeight {
    /// From the receivers' own single-point heights (`"auto"` in TOML).
    Auto,
    /// This ellipsoidal height (m).
    Metres(f64),
}

impl From<f64> for GroundHeight {
    fn from(h_m: f64) -> GroundHeight {
        GroundHeight::Metres(h_m)
    }
}

impl GroundHeight {
    /// The configured height, or `auto()` for `Auto`.
    pub fn metres_or_else(self, auto: impl FnOnce() -> f64) -> f64 {
        match self {
            GroundHeight::Metres(h) => h,
            GroundHeight::Auto => auto(),
        }
    }
}

impl Serialize for GroundHeight {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            GroundHeight::Auto => s.serialize_str("auto"),
            GroundHeight::Metres(h) => s.serialize_f64(*h),
        }
    }
}

impl<'de> Deserialize<'de> for GroundHeight {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<GroundHeight, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Metres(f64),
            Name(String),
        }
        let expected = "\"auto\" or an ellipsoidal height in metres";
        match Raw::deserialize(d)
            .map_err(|_| serde::de::Error::custom(format!("ground_height_m: {expected}")))?
        {
            Raw::Metres(h) => Ok(GroundHeight::Metres(h)),
            Raw::Name(n) if n == "auto" => Ok(GroundHeight::Auto),
            Raw::Name(n) => Err(serde::de::Error::custom(format!(
                "ground_height_m = {n:?}: {expected}"
            ))),
        }
    }
}

/// Rohani et al.'s static cooperative map matching (and its smoothed variant).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StaticConfig {
    /// Offsets drawn per epoch. Authors' code: 200.
    pub particles: usize,
    /// Offsets drawn from N(0, spread_factor (H^T H)^-1). Authors' code: 9.
    pub spread_factor: f64,
    /// Extra isotropic jitter standard deviation of the offsets (m). Authors' code: 0.2.
    pub jitter_m: f64,
    /// d0 of the blurred map weight exp(-(d - d0)^2 / (2 (trace P + blur))) (m).
    pub d0_m: f64,
    /// The `+ 0.01` of the blurred map weight (m^2).
    pub blur_m2: f64,
    /// Acceleration variance of the smoother's constant-velocity KF in position space
    /// (m^2/s^4), per axis (`smoothed_static`).
    pub smoother_sigma_a2_m2s4: f64,
}

impl Default for StaticConfig {
    fn default() -> Self {
        StaticConfig {
            particles: 200,
            spread_factor: 9.0,
            jitter_m: 0.2,
            d0_m: 0.0,
            blur_m2: 0.01,
            smoother_sigma_a2_m2s4: 1.0,
        }
    }
}

/// Resampling policy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Resample {
    /// Every epoch (the paper).
    Always,
    /// When the effective sample size falls below `rbpf.ess_threshold` times the particles.
    Ess,
}

/// The Rao-Blackwellized particle filter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RbpfConfig {
    /// Number of particles. Paper 200.
    pub particles: usize,
    /// Common-bias random walk: the variance a common bias gains per second (m^2/s), whatever
    /// the epoch interval. The paper's per-epoch sigma_c^2 dt^2 (sigma_c^2 = 0.01 m^2/s^2 at
    /// its dt = 0.1 s, eq. 2) is 0.001 m^2/s; the same here (it replaces `sigma_c2_m2s2`).
    pub bias_random_walk_m2_per_s: f64,
    /// Anchor of the common biases to the broadcast models' error budget (coopnav, default
    /// 600 s; 0 = off, the paper's random walk): with a correlation time > 0 every common bias
    /// is a first-order Gauss-Markov process b' = phi b + w, phi = exp(-dt / tau),
    /// var(w) = `bias_prior_sigma_m`^2 (1 - phi^2) + q dt, which reverts toward 0
    /// (the broadcast models are unbiased) and keeps the prior sd as the process's
    /// stationary spread. The prior enters through the dynamics, never as a per-epoch weight,
    /// so it is not counted again each epoch. Why: with the paper's slow random walk a group
    /// seeded at a wrong common offset keeps it for minutes; the anchor's faster diffusion
    /// (2 sigma_p^2 / tau per second) lets the map weights move it back, and unlike a random
    /// walk of that rate its spread stays at sigma_p however long the run. The cost is the
    /// same diffusion along directions no lane constrains (a group on one straight road).
    /// Correlation time tau (s).
    pub bias_correlation_s: f64,
    /// Stationary standard deviation of a common bias under the Gauss-Markov anchor (m): the
    /// broadcast models' residual budget per satellite (ionosphere after Klobuchar, clock and
    /// orbit), a few metres.
    pub bias_prior_sigma_m: f64,
    /// alpha_1: below F^-1(alpha_1) a pseudo-range is accepted with certainty. Paper 0.95.
    pub alpha1: f64,
    /// alpha_2: above F^-1(alpha_2) rejected with certainty; 1 means never certain. Paper 1.
    pub alpha2: f64,
    /// alpha_3: a rejected pseudo-range weighs exp(-F^-1(alpha_3)/2)/sqrt(2 pi P). Paper 0.99.
    pub alpha3: f64,
    /// Weight form. coopnav `exact`; paper `paper`.
    pub weight: WeightForm,
    /// Resampling policy. coopnav `ess`; paper `always`.
    pub resample: Resample,
    /// ESS threshold as a fraction of the particle count (with `resample = "ess"`).
    pub ess_threshold: f64,
    /// Initialisation of the common biases. coopnav `map`; paper `truth`.
    pub init: BiasInit,
    /// sigma_n^2 of the truth-seeded initialisation (m^2). Paper 0.25.
    pub truth_sigma_n2_m2: f64,
    /// Standard deviation of a new satellite's common bias in every particle (m): the
    /// broadcast models' residual scale.
    pub new_sat_sigma_m: f64,
    /// Map initialisation: offsets drawn from N(0, init_spread_factor (H^T H)^-1 sigma_z^2)
    /// around the first group fix.
    pub init_spread_factor: f64,
    /// Map initialisation: extra isotropic spread of the drawn common offsets (m).
    pub init_spread_m: f64,
    /// Roughening after resampling: joint move of a particle's common offset and all its
    /// vehicles, standard deviation = factor x the particles' spread of the common offset
    /// (coopnav; 0 = off, the paper), so that the map keeps exploring the offset after
    /// resampling collapsed the set.
    pub roughening_factor: f64,
    /// Smallest roughening standard deviation (m) while roughening is on.
    pub roughening_min_m: f64,
    /// Shape of the roughening: `isotropic` (factor x the set's common-offset spread in every
    /// direction) or `observed` (per principal direction, no more than the spread the map
    /// weight removed there this epoch beyond what weights remove by chance, so an offset the
    /// map cannot see is not inflated).
    /// Default `observed`: isotropic roughening inflates the common offset epoch after epoch
    /// along any direction the map cannot see (a group on one straight street or motorway),
    /// and the whole group's estimate drifts along the road.
    pub roughening_mode: RougheningMode,
    /// Where the lanes under a group's vehicles all run within 10 degrees of one direction
    /// (a group on one road), the map weight cannot see the common offset along it; resampling
    /// by weights blind to that direction still moves the set's mean along it at random, epoch
    /// after epoch, and the group's estimate drifts along the road. With this on, the
    /// resampled set is translated back along that direction (vehicles and biases together)
    /// to the mean it had before (coopnav; paper: off).
    pub resample_hold_mean: bool,
    /// Map initialisation: the group's epochs of the last `init_window_s` seconds (the current
    /// one included) feed the robust per-satellite residual mean and the map search of the
    /// common offset, so that one epoch's noise and multipath do not set the biases. 0 = the
    /// current epoch only.
    pub init_window_s: f64,
    /// Loss of lock (coopnav; 0 = off, the paper): over this window (s) the particle set's
    /// mean weighted share of rejected pseudo-ranges and its mixture's on-lane probability are
    /// judged; when either leaves its bound the group is re-seeded from the map search.
    pub lock_window_s: f64,
    /// Loss of lock: the window's mean weighted share of rejected pseudo-ranges above which
    /// the filter is judged to hold wrong biases.
    pub lock_max_rejected: f64,
    /// Loss of lock: the window's geometric-mean on-lane probability per vehicle of the
    /// particle mixture below which the filter is judged to have lost the map.
    pub lock_min_lane_probability: f64,
}

impl Default for RbpfConfig {
    fn default() -> Self {
        RbpfConfig {
            particles: 200,
            bias_random_walk_m2_per_s: PAPER_DT_S * 0.01,
            bias_correlation_s: 600.0,
            bias_prior_sigma_m: 4.0,
            alpha1: 0.95,
            alpha2: 1.0,
            alpha3: 0.99,
            weight: WeightForm::Exact,
            resample: Resample::Ess,
            ess_threshold: 0.5,
            init: BiasInit::Map,
            truth_sigma_n2_m2: 0.25,
            new_sat_sigma_m: 1.0,
            init_spread_factor: 9.0,
            init_spread_m: 1.0,
            roughening_factor: 1.0,
            roughening_min_m: 0.01,
            roughening_mode: RougheningMode::Observed,
            resample_hold_mean: true,
            init_window_s: 2.0,
            lock_window_s: 2.0,
            lock_max_rejected: 0.4,
            lock_min_lane_probability: 0.2,
        }
    }
}

/// The paper's epoch interval (Table 1, s): its per-epoch random walks sigma^2 dt^2 are the
/// per-second variances sigma^2 x this.
pub const PAPER_DT_S: f64 = 0.1;

/// A renamed key: an old key in a TOML is refused by name with the new one ([`RENAMED`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RenamedKey {
    /// The old dotted key.
    pub old: &'static str,
    /// The new dotted key.
    pub new: &'static str,
    /// What the new key means and how the old value converts.
    pub how: &'static str,
}

/// Every renamed key.
pub const RENAMED: &[RenamedKey] = &[
    RenamedKey {
        old: "motion.sigma_b2_m2s2",
        new: "motion.clock_random_walk_m2_per_s",
        how: "the variance the clock bias gains per second, m^2/s; the old per-epoch \
              sigma_b^2 dt^2 at dt = 0.1 s is sigma_b^2 x 0.1",
    },
    RenamedKey {
        old: "rbpf.sigma_c2_m2s2",
        new: "rbpf.bias_random_walk_m2_per_s",
        how: "the variance a common bias gains per second, m^2/s; the old per-epoch \
              sigma_c^2 dt^2 at dt = 0.1 s is sigma_c^2 x 0.1",
    },
];

/// The first renamed key of `text` and its line, if any.
fn renamed_key(text: &str) -> Option<(usize, &'static RenamedKey)> {
    let mut section = String::new();
    for (i, line) in text.lines().enumerate() {
        let Some((dotted, _)) = dotted_entry(&mut section, line) else {
            continue;
        };
        if let Some(r) = RENAMED.iter().find(|r| r.old == dotted) {
            return Some((i + 1, r));
        }
    }
    None
}

/// One line of flat TOML (top-level keys and `[section]` tables): a `[section]` header sets
/// `section` and gives `None`; a `key = value` line gives the dotted key and the value's text.
fn dotted_entry<'a>(section: &mut String, line: &'a str) -> Option<(String, &'a str)> {
    let t = line.trim();
    if let Some(name) = t.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
        *section = name.trim().to_string();
        return None;
    }
    if t.starts_with('#') {
        return None;
    }
    let (key, value) = t.split_once('=')?;
    let key = key.trim().trim_matches('"');
    let dotted = if section.is_empty() {
        key.to_string()
    } else {
        format!("{section}.{key}")
    };
    Some((dotted, value.trim()))
}

/// What each non-numeric key chooses (shown by `config --print`; the numeric keys' meanings
/// are in [`RANGES`]).
pub const CHOICES: &[(&str, &str)] = &[
    (
        "motion.modes",
        "two motion modes (cruise, manoeuvre) per vehicle in every RBPF particle",
    ),
    (
        "motion.turn_manoeuvre_only",
        "turn noise in the manoeuvre mode only (with modes)",
    ),
    (
        "map.lane_probability",
        "map weight: \"exact\", \"centre_line\" or \"monte_carlo\"",
    ),
    (
        "map.use_direction",
        "a lane counts only near the vehicle's direction of travel",
    ),
    (
        "rbpf.weight",
        "pseudo-range weight: \"exact\" joint likelihood or the \"paper\"'s product",
    ),
    (
        "rbpf.resample",
        "\"always\" or \"ess\" (below rbpf.ess_threshold)",
    ),
    (
        "rbpf.init",
        "common-bias seeding: \"map\" search or \"truth\" (needs the truth)",
    ),
    (
        "rbpf.roughening_mode",
        "\"isotropic\" or \"observed\" (per direction the map sees)",
    ),
];

/// All estimator parameters. `[sections]` in TOML match the fields.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EstimatorConfig {
    /// Seed of every random draw (particles, gating, Monte Carlo).
    pub seed: u64,
    /// Epoch interval assumed when two epochs are not consecutive (s). Paper dt = 0.1.
    pub dt_s: f64,
    /// Motion model.
    pub motion: MotionConfig,
    /// Measurement model.
    pub measurement: MeasurementConfig,
    /// EKF initialisation.
    pub init: InitConfig,
    /// Map use.
    pub map: MapConfig,
    /// Static and smoothed static map matching.
    #[serde(rename = "static")]
    pub static_cmm: StaticConfig,
    /// The RBPF.
    pub rbpf: RbpfConfig,
    /// Local cooperative groups of the RBPF.
    pub groups: GroupConfig,
}

impl Default for EstimatorConfig {
    fn default() -> Self {
        EstimatorConfig {
            seed: 1,
            dt_s: 0.1,
            motion: MotionConfig::default(),
            measurement: MeasurementConfig::default(),
            init: InitConfig::default(),
            map: MapConfig::default(),
            static_cmm: StaticConfig::default(),
            rbpf: RbpfConfig::default(),
            groups: GroupConfig::default(),
        }
    }
}

impl EstimatorConfig {
    /// The paper's configuration (Table 1; Monte Carlo map weight with N_m = 100; the paper's
    /// weight form; resampling every epoch; truth-seeded biases; no lane direction; no
    /// roughening; no turn noise; groups of 4). Keeps `seed`, heights and
    /// the static-method settings.
    pub fn paper_preset(&self) -> EstimatorConfig {
        let mut c = self.clone();
        c.dt_s = 0.1;
        c.motion = MotionConfig {
            sigma_ax2_m2s4: 1.0,
            sigma_ay2_m2s4: 0.01,
            clock_random_walk_m2_per_s: PAPER_DT_S * 1.0,
            sigma_d2_m2s4: 1.0,
            modes: false,
            turn_sigma_ay2_m2s4: 0.0,
            ..self.motion.clone()
        };
        // The paper's group size, and no lost-vehicle guard (the paper has none).
        c.groups.max_vehicles = 4;
        c.groups.lost_after_m = 0.0;
        c.measurement.sigma_z2_m2 = 1.0;
        c.measurement.elevation_sigma0_m = 0.0;
        c.measurement.doppler_sigma_mps = 0.0;
        c.map.lane_probability = LaneProbability::MonteCarlo;
        c.map.mc_samples = 100;
        c.map.use_direction = false;
        c.rbpf = RbpfConfig {
            particles: 200,
            bias_random_walk_m2_per_s: PAPER_DT_S * 0.01,
            alpha1: 0.95,
            alpha2: 1.0,
            alpha3: 0.99,
            weight: WeightForm::Paper,
            resample: Resample::Always,
            init: BiasInit::Truth,
            truth_sigma_n2_m2: 0.25,
            bias_correlation_s: 0.0,
            roughening_factor: 0.0,
            resample_hold_mean: false,
            lock_window_s: 0.0,
            ..self.rbpf.clone()
        };
        c
    }

    /// Parses TOML text (`origin` names it in errors) and validates it.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<EstimatorConfig, ConfigError> {
        if let Some((line, key)) = renamed_key(text) {
            return Err(ConfigError::Renamed {
                origin: origin.to_string(),
                line,
                key,
            });
        }
        let c: EstimatorConfig = toml::from_str(text).map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string().trim().replace('\n', " "),
        })?;
        c.validate().map_err(|e| ConfigError::InFile {
            origin: origin.to_string(),
            inner: Box::new(e),
        })?;
        Ok(c)
    }

    /// Reads a TOML configuration file and validates it; every error names the file (and the
    /// line where there is one).
    pub fn from_file(path: &std::path::Path) -> Result<EstimatorConfig, ConfigError> {
        let origin = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| ConfigError::Read {
            origin: origin.clone(),
            message: format!("cannot read it: {e}"),
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count();
            ConfigError::Read {
                origin: origin.clone(),
                message: format!("line {line}: not UTF-8 text (byte {at} of the file)"),
            }
        })?;
        Self::from_toml_str(&text, &origin)
    }

    /// The configuration as TOML text (what `coopnav config --print` shows).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Every numeric key with its value, by dotted name (counts as `f64`, exactly): what
    /// [`RANGES`] bounds and `config --print` annotates.
    pub fn numeric_values(&self) -> Vec<(&'static str, f64)> {
        let (m, me, i, mp, s, r, g) = (
            &self.motion,
            &self.measurement,
            &self.init,
            &self.map,
            &self.static_cmm,
            &self.rbpf,
            &self.groups,
        );
        let mut v = vec![
            ("dt_s", self.dt_s),
            ("motion.sigma_ax2_m2s4", m.sigma_ax2_m2s4),
            ("motion.sigma_ay2_m2s4", m.sigma_ay2_m2s4),
            (
                "motion.clock_random_walk_m2_per_s",
                m.clock_random_walk_m2_per_s,
            ),
            ("motion.sigma_d2_m2s4", m.sigma_d2_m2s4),
            ("motion.min_heading_speed_mps", m.min_heading_speed_mps),
            ("motion.cruise_sigma_ax2_m2s4", m.cruise_sigma_ax2_m2s4),
            ("motion.cruise_sigma_ay2_m2s4", m.cruise_sigma_ay2_m2s4),
            ("motion.mode_switch_per_s", m.mode_switch_per_s),
            ("motion.turn_sigma_ay2_m2s4", m.turn_sigma_ay2_m2s4),
            ("motion.turn_radius_m", m.turn_radius_m),
            ("motion.turn_min_deg", m.turn_min_deg),
            ("measurement.sigma_z2_m2", me.sigma_z2_m2),
            ("measurement.elevation_mask_deg", me.elevation_mask_deg),
            ("measurement.elevation_sigma0_m", me.elevation_sigma0_m),
            ("measurement.elevation_scale_deg", me.elevation_scale_deg),
            ("measurement.doppler_sigma_mps", me.doppler_sigma_mps),
            ("init.sigma_vel_mps", i.sigma_vel_mps),
            ("init.sigma_clock_drift_mps", i.sigma_clock_drift_mps),
            ("init.min_sigma_pos_m", i.min_sigma_pos_m),
            ("map.mc_samples", mp.mc_samples as f64),
            ("map.max_heading_diff_deg", mp.max_heading_diff_deg),
            ("map.min_direction_speed_mps", mp.min_direction_speed_mps),
            ("map.min_lane_probability", mp.min_lane_probability),
            ("map.lateral_sigma_m", mp.lateral_sigma_m),
            ("static.particles", s.particles as f64),
            ("static.spread_factor", s.spread_factor),
            ("static.jitter_m", s.jitter_m),
            ("static.d0_m", s.d0_m),
            ("static.blur_m2", s.blur_m2),
            ("static.smoother_sigma_a2_m2s4", s.smoother_sigma_a2_m2s4),
            ("rbpf.particles", r.particles as f64),
            (
                "rbpf.bias_random_walk_m2_per_s",
                r.bias_random_walk_m2_per_s,
            ),
            ("rbpf.bias_correlation_s", r.bias_correlation_s),
            ("rbpf.bias_prior_sigma_m", r.bias_prior_sigma_m),
            ("rbpf.alpha1", r.alpha1),
            ("rbpf.alpha2", r.alpha2),
            ("rbpf.alpha3", r.alpha3),
            ("rbpf.ess_threshold", r.ess_threshold),
            ("rbpf.truth_sigma_n2_m2", r.truth_sigma_n2_m2),
            ("rbpf.new_sat_sigma_m", r.new_sat_sigma_m),
            ("rbpf.init_spread_factor", r.init_spread_factor),
            ("rbpf.init_spread_m", r.init_spread_m),
            ("rbpf.roughening_factor", r.roughening_factor),
            ("rbpf.roughening_min_m", r.roughening_min_m),
            ("rbpf.init_window_s", r.init_window_s),
            ("rbpf.lock_window_s", r.lock_window_s),
            ("rbpf.lock_max_rejected", r.lock_max_rejected),
            (
                "rbpf.lock_min_lane_probability",
                r.lock_min_lane_probability,
            ),
            ("groups.max_vehicles", g.max_vehicles as f64),
            ("groups.radius_m", g.radius_m),
            ("groups.lost_after_m", g.lost_after_m),
        ];
        // `map.ground_height_m` is numeric when it is not "auto".
        if let GroundHeight::Metres(h) = mp.ground_height_m {
            v.push(("map.ground_height_m", h));
        }
        v
    }

    /// The configuration as TOML with a comment after every key (what `coopnav config --print`
    /// shows; comments do not change what the text parses to): a numeric key's range and
    /// meaning, a choice's meaning ([`CHOICES`]), and `paper: VALUE` where the value differs
    /// from this configuration's [`EstimatorConfig::paper_preset`] (the one place the paper's
    /// values live; keys the preset keeps from the configuration never differ).
    pub fn to_annotated_toml_string(&self) -> String {
        let mut section = String::new();
        let paper: std::collections::BTreeMap<String, String> = (self.paper_preset())
            .to_toml_string()
            .lines()
            .filter_map(|l| dotted_entry(&mut section, l))
            .map(|(k, v)| (k, v.to_string()))
            .collect();
        section.clear();
        let mut out = String::new();
        for line in self.to_toml_string().lines() {
            out += line;
            if let Some((dotted, value)) = dotted_entry(&mut section, line) {
                let mut note = if let Some(r) = range_of(&dotted) {
                    format!("{}: {}", r.interval(), r.meaning)
                } else if let Some((_, meaning)) = CHOICES.iter().find(|(k, _)| *k == dotted) {
                    meaning.to_string()
                } else if dotted == "seed" {
                    "any integer in [0, 2^64 - 1]".to_string()
                } else {
                    String::new()
                };
                if let Some(p) = paper.get(&dotted).filter(|p| p.as_str() != value) {
                    if !note.is_empty() {
                        note += "; ";
                    }
                    note += &format!("paper: {p}");
                }
                if !note.is_empty() {
                    out += "  # ";
                    out += &note;
                }
            }
            out.push('\n');
        }
        out
    }

    /// Checks every value against its key's range ([`RANGES`]) and the keys against each other;
    /// the checked configuration is the only way to a [`ValidConfig`].
    pub fn validate(&self) -> Result<ValidConfig, ConfigError> {
        for (key, v) in self.numeric_values() {
            let r = range_of(key).expect("every numeric key has a range");
            if !r.contains(v) {
                return Err(ConfigError::Invalid {
                    field: r.key,
                    value: short(v),
                    expected: format!("outside its range {} ({})", r.interval(), r.meaning),
                });
            }
        }
        if self.rbpf.alpha2 <= self.rbpf.alpha1 {
            return Err(ConfigError::Invalid {
                field: "rbpf.alpha2",
                value: self.rbpf.alpha2.to_string(),
                expected: "a probability > rbpf.alpha1 and <= 1".into(),
            });
        }
        Ok(ValidConfig(self.clone()))
    }
}

/// An [`EstimatorConfig`] that passed [`EstimatorConfig::validate`]: what the estimators are
/// built from ([`crate::estimate::build`], the grouped and single RBPF), so that a
/// configuration is checked once where it enters and never again inside.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidConfig(EstimatorConfig);

impl std::ops::Deref for ValidConfig {
    type Target = EstimatorConfig;
    fn deref(&self) -> &EstimatorConfig {
        &self.0
    }
}

impl ValidConfig {
    /// The paper's preset of this configuration ([`EstimatorConfig::paper_preset`]): valid,
    /// since the preset sets only keys to the paper's in-range values and keeps the rest.
    pub fn paper_preset(&self) -> ValidConfig {
        let p = self.0.paper_preset();
        debug_assert!(p.validate().is_ok());
        ValidConfig(p)
    }

    /// The same configuration with another seed (every seed is valid).
    pub fn with_seed(&self, seed: u64) -> ValidConfig {
        let mut c = self.0.clone();
        c.seed = seed;
        ValidConfig(c)
    }

    /// The configuration itself.
    pub fn into_inner(self) -> EstimatorConfig {
        self.0
    }
}

/// The physically meaningful range of one numeric configuration key (both ends included).
/// A value outside it is refused by name before anything runs: inside it every method runs to
/// completion with finite output (`tests/it/corpus.rs` draws each end and just beyond).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyRange {
    /// Dotted key, e.g. `rbpf.particles`.
    pub key: &'static str,
    /// Smallest value allowed.
    pub min: f64,
    /// Largest value allowed.
    pub max: f64,
    /// Whether the key is an integer (a count).
    pub integer: bool,
    /// What the ends mean physically (shown by `config --print`).
    pub meaning: &'static str,
}

impl KeyRange {
    /// Whether `v` lies in the range (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        v >= self.min && v <= self.max
    }

    /// The range as text, e.g. `[1e-6, 1e4]`.
    pub fn interval(&self) -> String {
        format!("[{}, {}]", short(self.min), short(self.max))
    }
}

/// A number as briefly as it reads unambiguously (`1e-6`, `0.5`, `10000`).
fn short(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e5) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

const fn kr(key: &'static str, min: f64, max: f64, meaning: &'static str) -> KeyRange {
    KeyRange {
        key,
        min,
        max,
        integer: false,
        meaning,
    }
}

const fn count(key: &'static str, min: f64, max: f64, meaning: &'static str) -> KeyRange {
    KeyRange {
        key,
        min,
        max,
        integer: true,
        meaning,
    }
}

/// The range of every numeric key. Variances of accelerations end at 1e4 m^2/s^4 (a standard
/// deviation of 100 m/s^2, ten times what tyres can transmit); speeds at 100 m/s (360 km/h);
/// heights between the Dead Sea shore and above the highest road (-500 to 9,000 m); distances
/// of the map search at tens of metres (lanes are 3-4 m wide); particle and sample counts at
/// 10,000 (fifty times the paper's 200, the largest a run finishes with in minutes).
pub const RANGES: &[KeyRange] = &[
    kr("dt_s", 1e-3, 10.0, "s; receivers log at 1 ms to 10 s"),
    kr(
        "motion.sigma_ax2_m2s4",
        1e-6,
        1e4,
        "m^2/s^4; sd 1 mm/s^2 to 100 m/s^2",
    ),
    kr(
        "motion.sigma_ay2_m2s4",
        1e-6,
        1e4,
        "m^2/s^4; sd 1 mm/s^2 to 100 m/s^2",
    ),
    kr(
        "motion.clock_random_walk_m2_per_s",
        0.0,
        1e4,
        "m^2/s; clock bias random walk up to 100 m per sqrt(s)",
    ),
    kr(
        "motion.sigma_d2_m2s4",
        0.0,
        1e4,
        "m^2/s^4; clock drift random walk up to 100 m/s per sqrt(s)",
    ),
    kr(
        "motion.min_heading_speed_mps",
        0.0,
        100.0,
        "m/s; road speeds",
    ),
    kr(
        "motion.cruise_sigma_ax2_m2s4",
        1e-6,
        1e4,
        "m^2/s^4; sd 1 mm/s^2 to 100 m/s^2",
    ),
    kr(
        "motion.cruise_sigma_ay2_m2s4",
        1e-6,
        1e4,
        "m^2/s^4; sd 1 mm/s^2 to 100 m/s^2",
    ),
    kr(
        "motion.mode_switch_per_s",
        0.0,
        100.0,
        "1/s; 0 = never, 100 = every 10 ms",
    ),
    kr(
        "motion.turn_sigma_ay2_m2s4",
        0.0,
        1e4,
        "m^2/s^4; 0 = off, sd up to 100 m/s^2",
    ),
    kr("motion.turn_radius_m", 0.0, 1e3, "m; a junction's reach"),
    kr(
        "motion.turn_min_deg",
        0.0,
        179.0,
        "deg; heading change of a turn",
    ),
    kr(
        "measurement.sigma_z2_m2",
        1e-4,
        1e4,
        "m^2; pseudo-range noise sd 1 cm to 100 m",
    ),
    kr(
        "measurement.elevation_mask_deg",
        -10.0,
        30.0,
        "deg; receivers use 5-15, above 30 too few satellites remain",
    ),
    kr(
        "measurement.elevation_sigma0_m",
        0.0,
        100.0,
        "m; 0 = off, multipath up to 100 m",
    ),
    kr(
        "measurement.doppler_sigma_mps",
        0.0,
        100.0,
        "m/s; 0 = off, receivers' Doppler noise is 0.01-1 m/s",
    ),
    kr(
        "measurement.elevation_scale_deg",
        0.1,
        90.0,
        "deg; elevation scale of the multipath model",
    ),
    kr("init.sigma_vel_mps", 1e-3, 100.0, "m/s; road speeds"),
    kr(
        "init.sigma_clock_drift_mps",
        1e-3,
        1e3,
        "m/s; a TCXO drifts up to about 1e-6 s/s = 300 m/s",
    ),
    kr("init.min_sigma_pos_m", 1e-3, 1e3, "m; 1 mm to a kilometre"),
    count(
        "map.mc_samples",
        1.0,
        1e4,
        "samples per vehicle and particle",
    ),
    kr(
        "map.max_heading_diff_deg",
        1.0,
        180.0,
        "deg; 180 = any direction",
    ),
    kr(
        "map.min_direction_speed_mps",
        0.0,
        100.0,
        "m/s; road speeds",
    ),
    kr(
        "map.min_lane_probability",
        1e-12,
        0.5,
        "probability floor; above 1/2 the map says nothing",
    ),
    kr(
        "map.ground_height_m",
        -500.0,
        9000.0,
        "m or \"auto\" (the receivers' median height); Dead Sea shore to above the highest road",
    ),
    kr(
        "map.lateral_sigma_m",
        0.01,
        10.0,
        "m; drivers keep within a lane (3-4 m)",
    ),
    count(
        "static.particles",
        1.0,
        1e4,
        "offsets per epoch; authors' code 200",
    ),
    kr(
        "static.spread_factor",
        1e-3,
        1e3,
        "factor on (H^T H)^-1; authors' code 9",
    ),
    kr("static.jitter_m", 0.0, 100.0, "m; authors' code 0.2"),
    kr("static.d0_m", 0.0, 10.0, "m; within a few lane widths"),
    kr("static.blur_m2", 1e-6, 100.0, "m^2; authors' code 0.01"),
    kr(
        "static.smoother_sigma_a2_m2s4",
        1e-6,
        1e4,
        "m^2/s^4; sd 1 mm/s^2 to 100 m/s^2",
    ),
    count("rbpf.particles", 1.0, 1e4, "particles"),
    kr(
        "rbpf.bias_random_walk_m2_per_s",
        0.0,
        100.0,
        "m^2/s; common-bias random walk up to 10 m per sqrt(s)",
    ),
    kr(
        "rbpf.bias_correlation_s",
        0.0,
        1e6,
        "s; 0 = off, up to 11 days",
    ),
    kr(
        "rbpf.bias_prior_sigma_m",
        0.01,
        100.0,
        "m; broadcast model errors",
    ),
    kr(
        "rbpf.alpha1",
        0.5,
        0.9999,
        "probability; below the median no gate is meaningful",
    ),
    kr(
        "rbpf.alpha2",
        0.5,
        1.0,
        "probability > alpha1; 1 = never certain",
    ),
    kr("rbpf.alpha3", 0.5, 0.9999, "probability"),
    kr(
        "rbpf.ess_threshold",
        0.01,
        0.99,
        "fraction of the particles",
    ),
    kr("rbpf.truth_sigma_n2_m2", 1e-6, 100.0, "m^2; paper 0.25"),
    kr(
        "rbpf.new_sat_sigma_m",
        0.01,
        100.0,
        "m; broadcast model errors",
    ),
    kr(
        "rbpf.init_spread_factor",
        1e-3,
        1e3,
        "factor on (H^T H)^-1 sigma_z^2",
    ),
    kr("rbpf.init_spread_m", 0.0, 100.0, "m"),
    kr(
        "rbpf.roughening_factor",
        0.0,
        10.0,
        "factor on the common offset's spread; 0 = off",
    ),
    kr("rbpf.roughening_min_m", 0.0, 10.0, "m"),
    kr("rbpf.init_window_s", 0.0, 60.0, "s; 0 = this epoch only"),
    kr("rbpf.lock_window_s", 0.0, 600.0, "s; 0 = off"),
    kr(
        "rbpf.lock_max_rejected",
        0.01,
        0.99,
        "share of pseudo-ranges",
    ),
    kr("rbpf.lock_min_lane_probability", 1e-6, 0.99, "probability"),
    count(
        "groups.max_vehicles",
        0.0,
        1e4,
        "vehicles; 0 = one group of all",
    ),
    kr("groups.radius_m", 1.0, 1e5, "m; radio range"),
    kr("groups.lost_after_m", 0.0, 1e5, "m; 0 = off"),
];

/// The range of a dotted key, if it is numeric.
pub fn range_of(key: &str) -> Option<&'static KeyRange> {
    RANGES.iter().find(|r| r.key == key)
}

/// Local cooperative groups: `rbpf` and `rbpf_paper` run one independent particle filter per
/// group of nearby vehicles instead of one filter over every vehicle in view (one particle set
/// cannot cover the hypotheses of tens of vehicles: its weights degenerate). See
/// [`crate::estimate::group`] for how groups form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroupConfig {
    /// Largest number of vehicles in one group. The paper's groups are 4 vehicles; coopnav's
    /// default is larger so that a group spans streets of both directions of a grid and the
    /// map sees its common offset across and along, while the particle set still covers the
    /// group's hypotheses (its weights degenerate as the group grows). Chosen on the tuning
    /// scenarios (intersection, grid): `coopnav reproduce --scenario grid --config FILE` with
    /// `[groups] max_vehicles = N` measures a value. 0 turns grouping off: every vehicle in
    /// view is in one group (and `radius_m` is ignored).
    pub max_vehicles: usize,
    /// A newcomer joins a group only if its first single-receiver fix is within this distance
    /// of one of the group's vehicles (m); otherwise it starts a new group. 1000 m: a
    /// vehicle-to-vehicle radio range, and wide enough that the shipped intersection's four
    /// vehicles (566 m apart on their arms at the start) form one group.
    pub radius_m: f64,
    /// Lost-vehicle guard (m): a vehicle whose estimate is farther than this from its
    /// single-receiver fix is taken out of its group and placed again with a fresh filter; 0
    /// turns the guard off. The default lies an order of magnitude beyond a single-receiver
    /// fix's error under the shipped presets (`coopnav reproduce` reports the `spp` and `ekf`
    /// errors), so only a filter that lost its vehicle trips it.
    pub lost_after_m: f64,
}

impl Default for GroupConfig {
    fn default() -> Self {
        GroupConfig {
            max_vehicles: 12,
            radius_m: 1000.0,
            lost_after_m: 50.0,
        }
    }
}

impl GroupConfig {
    /// The cap on a group's vehicles: `max_vehicles`, or unlimited for 0.
    pub fn cap(&self) -> usize {
        if self.max_vehicles == 0 {
            usize::MAX
        } else {
            self.max_vehicles
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    #[test]
    fn defaults_round_trip_through_toml() {
        let c = EstimatorConfig::default();
        let text = c.to_toml_string();
        let back = EstimatorConfig::from_toml_str(&text, "<string>").unwrap();
        assert_eq!(back, c);
        let p = c.paper_preset();
        assert_eq!(p.rbpf.weight, WeightForm::Paper);
        assert_eq!(p.motion.sigma_ax2_m2s4, 1.0);
        assert_eq!(p.map.lane_probability, LaneProbability::MonteCarlo);
    }

    #[test]
    fn a_renamed_key_is_refused_naming_the_new_key_and_its_line() {
        let e =
            EstimatorConfig::from_toml_str("seed = 3\n[motion]\nsigma_b2_m2s2 = 1.0\n", "x.toml")
                .unwrap_err()
                .to_string();
        assert!(
            e.contains("x.toml")
                && e.contains("line 3")
                && e.contains("motion.clock_random_walk_m2_per_s"),
            "{e}"
        );
        let e = EstimatorConfig::from_toml_str("[rbpf]\nsigma_c2_m2s2 = 0.01\n", "y.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("rbpf.bias_random_walk_m2_per_s"), "{e}");
        // The paper's per-epoch values at its 10 Hz are the per-second defaults.
        let p = EstimatorConfig::default().paper_preset();
        assert_eq!(
            p.motion.clock_random_walk_m2_per_s * PAPER_DT_S,
            1.0 * 0.1 * 0.1
        );
        assert_eq!(
            p.rbpf.bias_random_walk_m2_per_s * PAPER_DT_S,
            0.01 * 0.1 * 0.1
        );
    }

    #[test]
    fn ground_height_is_auto_or_a_number() {
        let c = EstimatorConfig::from_toml_str("[map]\nground_height_m = 300\n", "x").unwrap();
        assert_eq!(c.map.ground_height_m, GroundHeight::Metres(300.0));
        let c = EstimatorConfig::from_toml_str("[map]\nground_height_m = \"auto\"\n", "x").unwrap();
        assert_eq!(c.map.ground_height_m, GroundHeight::Auto);
        let back = EstimatorConfig::from_toml_str(&c.to_toml_string(), "x").unwrap();
        assert_eq!(back, c);
        let e = EstimatorConfig::from_toml_str("[map]\nground_height_m = \"high\"\n", "x")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ground_height_m") && e.contains("auto"), "{e}");
        let e = EstimatorConfig::from_toml_str("[map]\nground_height_m = 1e5\n", "x")
            .unwrap_err()
            .to_string();
        assert!(e.contains("map.ground_height_m"), "{e}");
    }

    #[test]
    fn unknown_field_is_an_error_naming_it() {
        let e = EstimatorConfig::from_toml_str("[rbpf]\nparticle = 3\n", "x.toml").unwrap_err();
        let m = e.to_string();
        assert!(m.contains("x.toml") && m.contains("particle"), "{m}");
    }

    #[test]
    fn impossible_values_are_rejected() {
        let e = EstimatorConfig::from_toml_str("[rbpf]\nalpha1 = 1.5\n", "x").unwrap_err();
        assert!(e.to_string().contains("rbpf.alpha1"), "{e}");
        let e = EstimatorConfig::from_toml_str("[rbpf]\nalpha2 = 0.5\n", "x").unwrap_err();
        assert!(e.to_string().contains("rbpf.alpha2"), "{e}");
        let e =
            EstimatorConfig::from_toml_str("[measurement]\nsigma_z2_m2 = -1\n", "x").unwrap_err();
        assert!(e.to_string().contains("sigma_z2_m2"), "{e}");
        assert!(EstimatorConfig::from_toml_str("seed = 7\n[map]\nmc_samples = 50\n", "x").is_ok());
    }

    #[test]
    fn new_options_are_checked() {
        for removed in [
            "[motion]\nadaptive = true\n",
            "[motion]\nadaptive_max_scale = 20\n",
            "[rbpf]\nroughening_mode = \"shrink\"\n",
            "[rbpf]\nroughening_mode = \"moments\"\n",
        ] {
            assert!(
                EstimatorConfig::from_toml_str(removed, "x").is_err(),
                "{removed}"
            );
        }
        let e = EstimatorConfig::from_toml_str("[motion]\nturn_min_deg = 180\n", "x").unwrap_err();
        assert!(e.to_string().contains("motion.turn_min_deg"), "{e}");
        let e = EstimatorConfig::from_toml_str("[motion]\nturn_sigma_ay2_m2s4 = -1\n", "x")
            .unwrap_err();
        assert!(e.to_string().contains("turn_sigma_ay2_m2s4"), "{e}");
        let e =
            EstimatorConfig::from_toml_str("[rbpf]\nbias_prior_sigma_m = 0\n", "x").unwrap_err();
        assert!(e.to_string().contains("rbpf.bias_prior_sigma_m"), "{e}");
        let e = EstimatorConfig::from_toml_str("[measurement]\nelevation_scale_deg = 0\n", "x")
            .unwrap_err();
        assert!(e.to_string().contains("elevation_scale_deg"), "{e}");
        let text = EstimatorConfig::default().to_toml_string();
        for k in [
            "turn_sigma_ay2_m2s4",
            "turn_manoeuvre_only",
            "bias_correlation_s",
            "elevation_sigma0_m",
        ] {
            assert!(
                text.contains(k),
                "{k} missing from the printed configuration"
            );
        }
    }

    /// Every numeric key of the TOML form has a range and a value in `numeric_values`, so a
    /// new key cannot be added without bounds; the defaults and the paper preset lie inside.
    #[test]
    fn every_numeric_key_has_a_range() {
        let c = EstimatorConfig::default();
        let table: toml::Table = toml::from_str(&c.to_toml_string()).unwrap();
        let mut keys = Vec::new();
        for (k, v) in &table {
            match v {
                toml::Value::Table(t) => {
                    for (k2, v2) in t {
                        if v2.is_integer() || v2.is_float() {
                            keys.push(format!("{k}.{k2}"));
                        }
                    }
                }
                v if (v.is_integer() || v.is_float()) && k != "seed" => keys.push(k.clone()),
                _ => {}
            }
        }
        let values: Vec<&str> = c.numeric_values().iter().map(|(k, _)| *k).collect();
        for k in &keys {
            assert!(range_of(k).is_some(), "{k} has no range");
            assert!(values.contains(&k.as_str()), "{k} is not in numeric_values");
        }
        // The default ground height is "auto", a number only when configured.
        assert_eq!(c.map.ground_height_m, GroundHeight::Auto);
        assert_eq!(keys.len() + 1, RANGES.len());
        assert_eq!(values.len() + 1, RANGES.len());
        let mut fixed = c.clone();
        fixed.map.ground_height_m = 260.0.into();
        assert_eq!(fixed.numeric_values().len(), RANGES.len());
        c.validate().unwrap();
        c.paper_preset().validate().unwrap();
        let e = EstimatorConfig::from_toml_str("[static]\njitter_m = 1e308\n", "x").unwrap_err();
        assert!(
            e.to_string()
                .contains("static.jitter_m = 1e308: outside its range [0, 100]"),
            "{e}"
        );
    }

    /// The dotted keys of TOML text with their values.
    fn flat(text: &str) -> BTreeMap<String, toml::Value> {
        let table: toml::Table = toml::from_str(text).unwrap();
        let mut out = BTreeMap::new();
        for (k, v) in table {
            match v {
                toml::Value::Table(t) => {
                    for (k2, v2) in t {
                        out.insert(format!("{k}.{k2}"), v2);
                    }
                }
                v => {
                    out.insert(k, v);
                }
            }
        }
        out
    }

    /// `config --print` annotates exactly the keys whose value differs from the paper preset,
    /// with the preset's value, and every key has a comment; `--paper` (the preset itself)
    /// annotates none; both texts load back unchanged.
    #[test]
    fn annotated_toml_shows_the_paper_value_exactly_where_it_differs() {
        let c = EstimatorConfig::default();
        let (ours, paper) = (
            flat(&c.to_toml_string()),
            flat(&c.paper_preset().to_toml_string()),
        );
        let text = c.to_annotated_toml_string();
        let mut section = String::new();
        let mut differing = 0;
        for line in text.lines() {
            let Some((key, _)) = dotted_entry(&mut section, line) else {
                continue;
            };
            assert!(line.contains("  # "), "{key} has no comment: {line}");
            let differs = ours[&key] != paper[&key];
            assert_eq!(line.contains("paper: "), differs, "{key}: {line}");
            if differs {
                differing += 1;
                let shown = line.split("paper: ").nth(1).unwrap();
                let shown: toml::Table = toml::from_str(&format!("v = {shown}")).unwrap();
                assert_eq!(shown["v"], paper[&key], "{key}: {line}");
            }
        }
        assert_eq!(
            differing,
            ours.iter().filter(|(k, v)| paper[*k] != **v).count()
        );
        assert!(differing > 0);
        assert!(text.contains("lane_probability = \"centre_line\"  # "));
        assert_eq!(EstimatorConfig::from_toml_str(&text, "printed").unwrap(), c);
        let p = c.paper_preset();
        let text = p.to_annotated_toml_string();
        assert!(!text.contains("paper: "), "{text}");
        assert_eq!(EstimatorConfig::from_toml_str(&text, "printed").unwrap(), p);
        // A key the preset keeps from the configuration is never annotated.
        let mut own = c.clone();
        own.static_cmm.particles = 321;
        let line = own.to_annotated_toml_string();
        let line = line
            .lines()
            .find(|l| l.starts_with("particles = 321"))
            .unwrap();
        assert!(!line.contains("paper: "), "{line}");
    }

    #[test]
    fn groups_section_parses_and_is_checked() {
        let c = EstimatorConfig::from_toml_str("[groups]\nmax_vehicles = 8\nradius_m = 300\n", "x")
            .unwrap();
        assert_eq!(c.groups.max_vehicles, 8);
        assert_eq!(c.groups.cap(), 8);
        let c = EstimatorConfig::from_toml_str("[groups]\nmax_vehicles = 0\n", "x").unwrap();
        assert_eq!(c.groups.cap(), usize::MAX);
        let e = EstimatorConfig::from_toml_str("[groups]\nradius_m = 0\n", "x").unwrap_err();
        assert!(e.to_string().contains("groups.radius_m"), "{e}");
        let e = EstimatorConfig::from_toml_str("[groups]\nsize = 4\n", "x").unwrap_err();
        assert!(e.to_string().contains("size"), "{e}");
        assert!(EstimatorConfig::default()
            .to_toml_string()
            .contains("[groups]"));
    }
}
