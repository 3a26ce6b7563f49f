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
    /// A value is impossible.
    #[error("{field} = {value}: {expected}")]
    Invalid {
        /// The dotted field name, e.g. `rbpf.alpha1`.
        field: &'static str,
        /// The value found.
        value: String,
        /// What is expected instead.
        expected: &'static str,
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

/// Motion model of the per-vehicle EKFs (paper eq. for R_t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionConfig {
    /// sigma_ax^2: acceleration variance along the heading (m^2/s^4). Paper 1; coopnav 10 so
    /// that braking traffic is tracked (DESIGN.md, measured).
    pub sigma_ax2_m2s4: f64,
    /// sigma_ay^2: acceleration variance across the heading (m^2/s^4). Paper 0.01.
    pub sigma_ay2_m2s4: f64,
    /// sigma_b^2: clock bias random walk (m^2/s^2). Paper 1.
    pub sigma_b2_m2s2: f64,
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
            sigma_ax2_m2s4: 10.0,
            sigma_ay2_m2s4: 0.01,
            sigma_b2_m2s2: 1.0,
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
    /// Elevation-dependent part of the pseudo-range error for the RBPF (coopnav option; 0 =
    /// off, the paper): the variance is sigma_z^2 + (s0 exp(-el / scale))^2, the usual
    /// exponential model of multipath and residual atmosphere at low elevation. s0 (m).
    pub elevation_sigma0_m: f64,
    /// Elevation scale of that model (deg).
    pub elevation_scale_deg: f64,
}

impl Default for MeasurementConfig {
    fn default() -> Self {
        MeasurementConfig {
            sigma_z2_m2: 1.0,
            elevation_mask_deg: 5.0,
            elevation_sigma0_m: 0.0,
            elevation_scale_deg: 15.0,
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
    /// Height (m, ellipsoidal) used where the map's lanes carry no z.
    pub ground_height_m: f64,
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
            ground_height_m: 260.0,
            lateral_sigma_m: 0.3,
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
    /// sigma_c^2: common-bias random walk (m^2/s^2). Paper 0.01.
    pub sigma_c2_m2s2: f64,
    /// Anchor of the common biases to the broadcast models' error budget (coopnav option;
    /// 0 = off, the paper's random walk): with a correlation time > 0 every common bias is a
    /// first-order Gauss-Markov process b' = phi b + w, phi = exp(-dt / tau),
    /// var(w) = `bias_prior_sigma_m`^2 (1 - phi^2) + sigma_c^2 dt^2, which reverts toward 0
    /// (the broadcast models are unbiased) and keeps the prior sd as the process's
    /// stationary spread. The prior enters through the dynamics, never as a per-epoch weight,
    /// so it is not counted again each epoch. Correlation time tau (s).
    pub bias_correlation_s: f64,
    /// Stationary standard deviation of a common bias under the Gauss-Markov anchor (m): the
    /// broadcast models' residual budget per satellite.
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
    /// weight removed there this epoch, so an offset the map cannot see is not inflated).
    /// Default `isotropic`, for a group whose streets let the map see the offset in every
    /// direction; `observed` is for groups that often share one straight street.
    pub roughening_mode: RougheningMode,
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
            sigma_c2_m2s2: 0.01,
            bias_correlation_s: 0.0,
            bias_prior_sigma_m: 3.0,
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
            roughening_mode: RougheningMode::Isotropic,
            init_window_s: 2.0,
            lock_window_s: 2.0,
            lock_max_rejected: 0.4,
            lock_min_lane_probability: 0.2,
        }
    }
}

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
            sigma_b2_m2s2: 1.0,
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
        c.map.lane_probability = LaneProbability::MonteCarlo;
        c.map.mc_samples = 100;
        c.map.use_direction = false;
        c.rbpf = RbpfConfig {
            particles: 200,
            sigma_c2_m2s2: 0.01,
            alpha1: 0.95,
            alpha2: 1.0,
            alpha3: 0.99,
            weight: WeightForm::Paper,
            resample: Resample::Always,
            init: BiasInit::Truth,
            truth_sigma_n2_m2: 0.25,
            bias_correlation_s: 0.0,
            roughening_factor: 0.0,
            lock_window_s: 0.0,
            ..self.rbpf.clone()
        };
        c
    }

    /// Parses TOML text (`origin` names it in errors) and validates it.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<EstimatorConfig, ConfigError> {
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

    /// Checks every value for possibility.
    pub fn validate(&self) -> Result<(), ConfigError> {
        fn pos(field: &'static str, v: f64) -> Result<(), ConfigError> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ConfigError::Invalid {
                    field,
                    value: v.to_string(),
                    expected: "a finite number > 0",
                })
            }
        }
        fn nonneg(field: &'static str, v: f64) -> Result<(), ConfigError> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(ConfigError::Invalid {
                    field,
                    value: v.to_string(),
                    expected: "a finite number >= 0",
                })
            }
        }
        fn count(field: &'static str, v: usize) -> Result<(), ConfigError> {
            if (1..=1_000_000).contains(&v) {
                Ok(())
            } else {
                Err(ConfigError::Invalid {
                    field,
                    value: v.to_string(),
                    expected: "an integer in 1..=1000000",
                })
            }
        }
        fn unit_open(field: &'static str, v: f64) -> Result<(), ConfigError> {
            if v > 0.0 && v < 1.0 {
                Ok(())
            } else {
                Err(ConfigError::Invalid {
                    field,
                    value: v.to_string(),
                    expected: "a probability strictly between 0 and 1",
                })
            }
        }
        pos("dt_s", self.dt_s)?;
        pos("motion.sigma_ax2_m2s4", self.motion.sigma_ax2_m2s4)?;
        pos("motion.sigma_ay2_m2s4", self.motion.sigma_ay2_m2s4)?;
        nonneg("motion.sigma_b2_m2s2", self.motion.sigma_b2_m2s2)?;
        nonneg("motion.sigma_d2_m2s4", self.motion.sigma_d2_m2s4)?;
        nonneg(
            "motion.min_heading_speed_mps",
            self.motion.min_heading_speed_mps,
        )?;
        pos(
            "motion.cruise_sigma_ax2_m2s4",
            self.motion.cruise_sigma_ax2_m2s4,
        )?;
        pos(
            "motion.cruise_sigma_ay2_m2s4",
            self.motion.cruise_sigma_ay2_m2s4,
        )?;
        nonneg("motion.mode_switch_per_s", self.motion.mode_switch_per_s)?;
        nonneg(
            "motion.turn_sigma_ay2_m2s4",
            self.motion.turn_sigma_ay2_m2s4,
        )?;
        nonneg("motion.turn_radius_m", self.motion.turn_radius_m)?;
        if !(self.motion.turn_min_deg >= 0.0 && self.motion.turn_min_deg < 180.0) {
            return Err(ConfigError::Invalid {
                field: "motion.turn_min_deg",
                value: self.motion.turn_min_deg.to_string(),
                expected: "an angle in [0, 180) degrees",
            });
        }
        pos("measurement.sigma_z2_m2", self.measurement.sigma_z2_m2)?;
        nonneg(
            "measurement.elevation_sigma0_m",
            self.measurement.elevation_sigma0_m,
        )?;
        pos(
            "measurement.elevation_scale_deg",
            self.measurement.elevation_scale_deg,
        )?;
        pos("map.lateral_sigma_m", self.map.lateral_sigma_m)?;
        if !(-90.0..90.0).contains(&self.measurement.elevation_mask_deg) {
            return Err(ConfigError::Invalid {
                field: "measurement.elevation_mask_deg",
                value: self.measurement.elevation_mask_deg.to_string(),
                expected: "an angle in [-90, 90) degrees",
            });
        }
        pos("init.sigma_vel_mps", self.init.sigma_vel_mps)?;
        pos(
            "init.sigma_clock_drift_mps",
            self.init.sigma_clock_drift_mps,
        )?;
        pos("init.min_sigma_pos_m", self.init.min_sigma_pos_m)?;
        count("map.mc_samples", self.map.mc_samples)?;
        if !(self.map.max_heading_diff_deg > 0.0 && self.map.max_heading_diff_deg <= 180.0) {
            return Err(ConfigError::Invalid {
                field: "map.max_heading_diff_deg",
                value: self.map.max_heading_diff_deg.to_string(),
                expected: "an angle in (0, 180] degrees",
            });
        }
        nonneg(
            "map.min_direction_speed_mps",
            self.map.min_direction_speed_mps,
        )?;
        unit_open("map.min_lane_probability", self.map.min_lane_probability)?;
        if !self.map.ground_height_m.is_finite() {
            return Err(ConfigError::Invalid {
                field: "map.ground_height_m",
                value: self.map.ground_height_m.to_string(),
                expected: "a finite height in metres",
            });
        }
        count("static.particles", self.static_cmm.particles)?;
        pos("static.spread_factor", self.static_cmm.spread_factor)?;
        nonneg("static.jitter_m", self.static_cmm.jitter_m)?;
        nonneg("static.d0_m", self.static_cmm.d0_m)?;
        pos("static.blur_m2", self.static_cmm.blur_m2)?;
        pos(
            "static.smoother_sigma_a2_m2s4",
            self.static_cmm.smoother_sigma_a2_m2s4,
        )?;
        count("rbpf.particles", self.rbpf.particles)?;
        nonneg("rbpf.sigma_c2_m2s2", self.rbpf.sigma_c2_m2s2)?;
        nonneg("rbpf.bias_correlation_s", self.rbpf.bias_correlation_s)?;
        pos("rbpf.bias_prior_sigma_m", self.rbpf.bias_prior_sigma_m)?;
        unit_open("rbpf.alpha1", self.rbpf.alpha1)?;
        if !(self.rbpf.alpha2 > self.rbpf.alpha1 && self.rbpf.alpha2 <= 1.0) {
            return Err(ConfigError::Invalid {
                field: "rbpf.alpha2",
                value: self.rbpf.alpha2.to_string(),
                expected: "a probability > rbpf.alpha1 and <= 1",
            });
        }
        unit_open("rbpf.alpha3", self.rbpf.alpha3)?;
        unit_open("rbpf.ess_threshold", self.rbpf.ess_threshold)?;
        pos("rbpf.truth_sigma_n2_m2", self.rbpf.truth_sigma_n2_m2)?;
        pos("rbpf.new_sat_sigma_m", self.rbpf.new_sat_sigma_m)?;
        pos("rbpf.init_spread_factor", self.rbpf.init_spread_factor)?;
        nonneg("rbpf.init_spread_m", self.rbpf.init_spread_m)?;
        nonneg("rbpf.roughening_factor", self.rbpf.roughening_factor)?;
        nonneg("rbpf.roughening_min_m", self.rbpf.roughening_min_m)?;
        nonneg("rbpf.init_window_s", self.rbpf.init_window_s)?;
        nonneg("rbpf.lock_window_s", self.rbpf.lock_window_s)?;
        unit_open("rbpf.lock_max_rejected", self.rbpf.lock_max_rejected)?;
        unit_open(
            "rbpf.lock_min_lane_probability",
            self.rbpf.lock_min_lane_probability,
        )?;
        self.groups.validate()?;
        Ok(())
    }
}

/// Local cooperative groups: `rbpf` and `rbpf_paper` run one independent particle filter per
/// group of nearby vehicles instead of one filter over every vehicle in view (one particle set
/// cannot cover the hypotheses of tens of vehicles: its weights degenerate). See
/// [`crate::estimate::group`] for how groups form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroupConfig {
    /// Largest number of vehicles in one group. The paper's groups are 4 vehicles; coopnav's
    /// default 12: a group then spans streets of both directions of a grid, so the map sees
    /// its common offset across and along (grid scenario, first 60 s, 3 estimator seeds, with
    /// the turn noise: 4 vehicles 3.0 m RMS, 8 2.7 m, 12 1.9 m, 16 2.0 m; over 300 s 1.9 m
    /// against 6.6 m for 4 without the turn noise). 0 turns grouping off: every vehicle in
    /// view is in one group (and `radius_m` is ignored).
    pub max_vehicles: usize,
    /// A newcomer joins a group only if its first single-receiver fix is within this distance
    /// of one of the group's vehicles (m); otherwise it starts a new group. 1000 m: a
    /// vehicle-to-vehicle radio range, and wide enough that the shipped intersection's four
    /// vehicles (566 m apart on their arms at the start) form one group.
    pub radius_m: f64,
    /// Lost-vehicle guard (m): a vehicle whose estimate is farther than this from its
    /// single-receiver fix is taken out of its group and placed again with a fresh filter; 0
    /// turns the guard off. 50 m: far beyond a fix's error on the shipped presets (the
    /// per-vehicle ekf measured 4 m RMS on the grid), so only a filter that lost its vehicle
    /// trips it.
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
    /// Checks every value for possibility.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if !(self.radius_m.is_finite() && self.radius_m > 0.0) {
            return Err(ConfigError::Invalid {
                field: "groups.radius_m",
                value: self.radius_m.to_string(),
                expected: "a finite distance > 0 m",
            });
        }
        if !(self.lost_after_m.is_finite() && self.lost_after_m >= 0.0) {
            return Err(ConfigError::Invalid {
                field: "groups.lost_after_m",
                value: self.lost_after_m.to_string(),
                expected: "a finite distance >= 0 m (0 = off)",
            });
        }
        Ok(())
    }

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
