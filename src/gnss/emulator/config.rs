//! The emulator's configuration: every error component, its default and the source of that
//! default, and the named presets of issue 3 (`paper-multipath-free`, `paper-multipath`,
//! `realistic`).
//!
//! All structs deserialize from TOML/JSON with every field optional (missing fields take the
//! default of the `realistic` preset) and unknown fields rejected, so a user's `--config` file
//! states only what it changes.
use crate::frames::GpsTime;
use crate::map::buildings::{BlockModel, PolygonHeights};
use serde::{Deserialize, Serialize};

/// The names of the built-in presets, in the order `coopnav emulate --help` lists them.
pub const PRESET_NAMES: [&str; 4] = [
    "paper-multipath-free",
    "paper-multipath",
    "realistic",
    "urban",
];

/// Default start: 2024-05-03 18:00:00 GPS time (GPS week 2312, 496 800 s of week), a Friday
/// around local noon at the default origin (Ann Arbor, 83.7 W), so the Klobuchar delay is near
/// its daily peak. The default broadcast ionosphere coefficients are those of that day.
pub fn default_start() -> GpsTime {
    GpsTime::from_calendar(2024, 5, 3, 18, 0, 0.0)
}

/// Complete configuration of one emulation. `Default` is the `realistic` preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EmulatorConfig {
    /// GPS time of SUMO time 0 (default [`default_start`]).
    pub start: GpsTime,
    /// Observation rate (Hz). Default 10 Hz, the paper's dt = 0.1 s.
    pub rate_hz: f64,
    /// Elevation mask (deg) applied at each receiver. Default 10 deg, a common tracking
    /// threshold of consumer receivers.
    pub elevation_mask_deg: f64,
    /// Keep only the N highest satellites, chosen at the group's centre at the first epoch and
    /// kept while they stay above the mask (a setting satellite is replaced by the highest one
    /// not in the set). `None` (default) keeps every satellite above the mask; the paper uses 6.
    pub max_satellites: Option<usize>,
    /// Linear interpolation between FCD samples is done only across gaps up to this (s); a
    /// longer gap (teleport, vehicle leaving and re-entering) has no epochs. Default 2 s.
    pub max_interpolation_gap_s: f64,
    /// The antenna and height of the vehicles.
    pub antenna: AntennaConfig,
    /// Lateral wander added to SUMO's lane-centre trajectory.
    pub wander: WanderConfig,
    /// Receiver clock (bias and drift).
    pub receiver_clock: ClockConfig,
    /// Residual common to the group per satellite (satellite clock and orbit error).
    pub satellite_residual: CommonResidual,
    /// Ionosphere truth relative to the broadcast (Klobuchar) model.
    pub ionosphere: IonosphereConfig,
    /// Troposphere truth relative to Saastamoinen.
    pub troposphere: TroposphereConfig,
    /// White receiver noise on the pseudo-range.
    pub noise: NoiseConfig,
    /// Multipath.
    pub multipath: MultipathConfig,
    /// Doppler and C/N0 outputs.
    pub extra_observables: ExtraObservables,
    /// Also emit Galileo E1 (C1C, with the Doppler and C/N0 the GPS part has) from the
    /// synthetic Galileo-like constellation (Walker 24/3/1 at 56 deg, 29 600 km; see
    /// [`super::constellation::synthetic_galileo`]), or from a given NAV file's Galileo
    /// records: mixed RINEX OBS and NAV files. Default false (GPS only); written to the
    /// manifest only when set, so GPS-only runs' files are unchanged.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub galileo: bool,
    /// Urban canyons: buildings that block the direct signals and reflect some of them in as
    /// NLOS ([`UrbanConfig`]). `None` (default): open sky; written to the manifest only when
    /// set.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub urban: Option<UrbanConfig>,
}

/// Urban canyons (see [`crate::map::buildings`] for the geometry): the buildings come from a
/// SUMO polygon file (`emulate --buildings`, heights by [`UrbanConfig::poly`]) or else from
/// the city-block model [`UrbanConfig::blocks`] generated from the network. Per satellite and
/// epoch each receiver tests the direct path against them:
///
/// - clear: the pseudo-range as in open sky, C/N0 as [`ExtraObservables`] says;
/// - blocked, with a facade reflection within [`UrbanConfig::max_reflection_m`]: received
///   as NLOS, the pseudo-range longer by the reflection's extra path, C/N0
///   [`UrbanConfig::nlos_loss_db`] lower;
/// - blocked otherwise, or NLOS with a mean C/N0 below
///   [`UrbanConfig::tracking_threshold_dbhz`]: lost (no observation).
///
/// Every random draw of the open-sky model is made as without buildings, so a pseudo-range
/// that is received equals the open-sky one plus its NLOS delay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UrbanConfig {
    /// Height of the antenna above the road for the line-of-sight geometry (m); the
    /// positions keep `antenna.antenna_height_m`. Default 1.5 m, a car roof.
    pub antenna_height_m: f64,
    /// Farthest facade (plan distance from the antenna to its plane, m) whose reflection is
    /// received; 0 makes every blocked signal lost. Default 50 m: across any street.
    pub max_reflection_m: f64,
    /// C/N0 lost by a reflected signal (dB). Default 10 dB: a reflection off concrete or
    /// glass costs several to 15 dB (our choice within that span).
    pub nlos_loss_db: f64,
    /// Lowest mean C/N0 (dB-Hz) a receiver tracks; a reflected signal below it is lost.
    /// Default 25 dB-Hz: with the 30 + 20 sin(el) model and a 10 dB loss, reflections below
    /// 14.5 deg elevation are lost.
    pub tracking_threshold_dbhz: f64,
    /// The city-block model used when no building file is given.
    pub blocks: BlockModel,
    /// Heights of the buildings of a polygon file.
    pub poly: PolygonHeights,
}

impl Default for UrbanConfig {
    fn default() -> Self {
        UrbanConfig {
            antenna_height_m: 1.5,
            max_reflection_m: 50.0,
            nlos_loss_db: 10.0,
            tracking_threshold_dbhz: 25.0,
            blocks: BlockModel::default(),
            poly: PolygonHeights::default(),
        }
    }
}

/// Where the antenna is and how high the ground is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AntennaConfig {
    /// Vehicle length (m). SUMO's x, y is the centre of the FRONT BUMPER; the antenna is put at
    /// the vehicle's centre, `antenna_back_m` behind the bumper along the heading. FCD output
    /// does not carry the vType length, so it is configured here; default 5 m, SUMO's default
    /// passenger-car length.
    pub vehicle_length_m: f64,
    /// Distance from the front bumper back to the antenna (m); `None` (default) means half the
    /// vehicle length (the vehicle centre).
    pub antenna_back_m: Option<f64>,
    /// Antenna height above the road surface (m). Default 0: the estimators' height model is
    /// the map's, so the truth height is the road's.
    pub antenna_height_m: f64,
    /// Ellipsoidal height (m) of net z = 0: the antenna's height is this plus the lane's z
    /// (interpolated along the lane where the network has elevation), else plus the trace's z,
    /// else plus 0. Default 260 m, the height of [`crate::frames::DEFAULT_ORIGIN`].
    pub ground_height_m: f64,
}

/// Lateral wander: a smooth zero-mean random offset perpendicular to the heading (positive to
/// the left), modelled as a critically damped second-order Gauss-Markov process (so that the
/// true velocity stays smooth) started from its stationary distribution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WanderConfig {
    /// Stationary standard deviation of the offset (m); 0 turns wander off. Default 0.3 m, the
    /// order of the lateral position spread of human drivers within a lane reported in
    /// naturalistic driving studies (about 0.2-0.4 m).
    pub sigma_m: f64,
    /// Time constant 1/omega of the process (s). Default 10 s (a slow drift across the lane).
    pub tau_s: f64,
}

/// Receiver clock: bias b (m) and drift d (m/s) as the standard two-state model
/// `b' = d + w_b`, `d' = w_d`, with white-noise spectral densities from the oscillator's Allan
/// variance coefficients: `q_b = c^2 h0 / 2`, `q_d = 2 pi^2 c^2 h_-2`.
///
/// # References
/// Brown and Hwang, *Introduction to Random Signals and Applied Kalman Filtering*, 4th ed.,
/// section 9.3 and Table 9.1: TCXO h0 = 2e-19 s, h-2 = 2e-20 1/s, giving the defaults
/// q_b = 0.009 m^2/s and q_d = 0.0355 m^2/s^3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClockConfig {
    /// White frequency noise density q_b (m^2/s).
    pub q_bias_m2_s: f64,
    /// Random-walk frequency noise density q_d (m^2/s^3).
    pub q_drift_m2_s3: f64,
    /// Standard deviation of the initial bias (m). Default 100 m (a receiver that steers its
    /// clock to GPS time within a microsecond).
    pub initial_bias_sigma_m: f64,
    /// Standard deviation of the initial drift (m/s). Default 1 m/s (3 ppb, a warmed-up,
    /// frequency-steered TCXO).
    pub initial_drift_sigma_mps: f64,
    /// Standard deviation of each receiver's inter-system bias (m): a constant added to its
    /// Galileo pseudo-ranges (Galileo's receiver clock minus GPS's: the receiver's
    /// system-dependent hardware delays), drawn once per vehicle from its own seeded stream.
    /// `None` (default): [`DEFAULT_GALILEO_ISB_SIGMA_M`]; the paper presets have 0 (their
    /// receivers are GPS-only). Used, and written to the manifest, only when Galileo is
    /// emitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub galileo_isb_sigma_m: Option<f64>,
}

/// Default spread of the receivers' inter-system biases (m): 3 m (10 ns), the size of
/// low-cost receivers' GPS-Galileo biases (nanoseconds to tens of nanoseconds).
pub const DEFAULT_GALILEO_ISB_SIGMA_M: f64 = 3.0;

impl ClockConfig {
    /// The inter-system bias spread in use (m): [`ClockConfig::galileo_isb_sigma_m`] or its
    /// default.
    pub fn isb_sigma_m(&self) -> f64 {
        self.galileo_isb_sigma_m
            .unwrap_or(DEFAULT_GALILEO_ISB_SIGMA_M)
    }
}

/// A slowly varying error per satellite, common to all receivers of the group.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "kebab-case", deny_unknown_fields)]
pub enum CommonResidual {
    /// None.
    None,
    /// The paper's model (its equation for the common bias prediction):
    /// `C_t = C_{t-1} + w_t dt`, `w_t ~ N(0, sigma_c^2)`, so an increment has variance
    /// `sigma_c^2 dt^2` (1 cm standard deviation per 0.1 s epoch with sigma_c^2 = 0.01).
    PaperRandomWalk {
        /// sigma_c^2 (m^2/s^2). The paper's Table 1: 0.01.
        sigma_c2_m2_s2: f64,
        /// Standard deviation of the initial value per satellite (m). The paper does not
        /// state it; its GPSoft common biases were metres of ionosphere and troposphere.
        initial_sigma_m: f64,
    },
    /// A first-order Gauss-Markov process started from its stationary distribution.
    GaussMarkov {
        /// Stationary standard deviation (m).
        sigma_m: f64,
        /// Correlation time (s).
        tau_s: f64,
    },
}

/// Ionosphere: the true slant delay is `(1 + s) * K + F(el) * r_sat(t)`, where K is the
/// broadcast Klobuchar delay at the receiver, s a scale error drawn once per run, F the
/// Klobuchar obliquity factor and r_sat a zenith residual per satellite (Gauss-Markov).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IonosphereConfig {
    /// Broadcast alpha coefficients written to the NAV header (s, s/sc, s/sc^2, s/sc^3).
    /// Default: the GPS broadcast of 2024-05-03 (IONOSPHERIC CORR GPSA of NYA100NOR day 124).
    pub alpha: [f64; 4],
    /// Broadcast beta coefficients (s, s/sc, s/sc^2, s/sc^3). Default as `alpha` (GPSB).
    pub beta: [f64; 4],
    /// Standard deviation of the scale error s. Default 0.25: Klobuchar removes about 50-75 %
    /// of the delay (IS-GPS-200 design goal 50 % RMS).
    pub scale_error_sigma: f64,
    /// Stationary standard deviation of the zenith residual per satellite (m). Default 0.3 m.
    pub residual_sigma_m: f64,
    /// Correlation time of the residual (s). Default 1800 s (ionospheric structures change
    /// over tens of minutes).
    pub residual_tau_s: f64,
}

/// Troposphere: the true slant delay is `T_saas(el) + r(t) / sin(el)`, where T_saas is the
/// Saastamoinen delay with a standard atmosphere (what the estimators apply) and r a zenith
/// residual common to the group (Gauss-Markov).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TroposphereConfig {
    /// Stationary standard deviation of the zenith residual (m). Default 0.05 m, the typical
    /// zenith error of a standard-atmosphere Saastamoinen model (mostly the wet delay).
    pub zenith_residual_sigma_m: f64,
    /// Correlation time (s). Default 3600 s.
    pub zenith_residual_tau_s: f64,
}

/// White receiver noise: `sigma(el) = sigma_z_m` or `sigma_z_m / sin(el)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NoiseConfig {
    /// Standard deviation at zenith (m). Default 0.5 m (code noise of a consumer L1 receiver
    /// at good C/N0; the paper's sigma_z^2 = 1 m^2 is its preset).
    pub sigma_z_m: f64,
    /// Scale the standard deviation by 1/sin(el). Default true.
    pub elevation_dependent: bool,
}

/// Multipath on each pseudo-range, independent between receivers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "kebab-case", deny_unknown_fields)]
pub enum MultipathConfig {
    /// None.
    None,
    /// The paper's: a bias of `bias_m` on each pseudo-range with probability `probability`,
    /// independently each epoch.
    Bernoulli {
        /// Probability per pseudo-range and epoch. Paper: 0.25.
        probability: f64,
        /// Bias (m). Paper: 4 m (a reflected path is longer, so positive).
        bias_m: f64,
    },
    /// Time-correlated, elevation-dependent: `m = sigma(el) * u`, `u` a unit-variance
    /// first-order Gauss-Markov process per receiver and satellite, and
    /// `sigma(el) = sigma0_m * exp(-el / el0)`.
    ElevationGaussMarkov {
        /// Standard deviation at the horizon (m).
        sigma0_m: f64,
        /// Elevation scale el0 (deg).
        elevation_scale_deg: f64,
        /// Correlation time (s).
        tau_s: f64,
    },
}

/// Doppler (D1C) and signal strength (S1C).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExtraObservables {
    /// Write D1C: the true range rate plus clock drifts, plus white noise of this standard
    /// deviation (Hz); `None` omits D1C. Default 0.1 Hz.
    pub doppler_sigma_hz: Option<f64>,
    /// Write S1C: the mean C/N0 [`cn0_mean_dbhz`] (`30 + 20 sin(el)` dB-Hz, less
    /// [`UrbanConfig::nlos_loss_db`] for a reflected signal) plus white noise of
    /// `snr_sigma_dbhz`. Default true.
    pub snr: bool,
    /// Standard deviation of the C/N0 noise (dB-Hz), independent per observation. Default 0
    /// (S1C is the mean); the `urban` preset's is 2 dB-Hz (fading in streets). Written to
    /// the manifest only when not 0.
    #[serde(skip_serializing_if = "is_zero")]
    pub snr_sigma_dbhz: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// C/N0 of a line-of-sight signal at the horizon (dB-Hz).
pub const CN0_HORIZON_DBHZ: f64 = 30.0;
/// C/N0 gained from the horizon to the zenith (dB-Hz): the antenna gain pattern and the
/// shorter path through the atmosphere.
pub const CN0_ZENITH_GAIN_DB: f64 = 20.0;

/// The mean C/N0 (dB-Hz) of a signal at elevation `el_rad`: `30 + 20 sin(el)`, less `loss_db`
/// (a reflection's).
pub fn cn0_mean_dbhz(el_rad: f64, loss_db: f64) -> f64 {
    CN0_HORIZON_DBHZ + CN0_ZENITH_GAIN_DB * el_rad.sin() - loss_db
}

impl Default for EmulatorConfig {
    fn default() -> Self {
        EmulatorConfig {
            start: default_start(),
            rate_hz: 10.0,
            elevation_mask_deg: 10.0,
            max_satellites: None,
            max_interpolation_gap_s: 2.0,
            antenna: AntennaConfig::default(),
            wander: WanderConfig::default(),
            receiver_clock: ClockConfig::default(),
            satellite_residual: CommonResidual::default(),
            ionosphere: IonosphereConfig::default(),
            troposphere: TroposphereConfig::default(),
            noise: NoiseConfig::default(),
            multipath: MultipathConfig::default(),
            extra_observables: ExtraObservables::default(),
            galileo: false,
            urban: None,
        }
    }
}

impl Default for AntennaConfig {
    fn default() -> Self {
        AntennaConfig {
            vehicle_length_m: 5.0,
            antenna_back_m: None,
            antenna_height_m: 0.0,
            ground_height_m: crate::frames::DEFAULT_ORIGIN.height_m,
        }
    }
}

impl Default for WanderConfig {
    fn default() -> Self {
        WanderConfig {
            sigma_m: 0.3,
            tau_s: 10.0,
        }
    }
}

impl Default for ClockConfig {
    fn default() -> Self {
        let c2 = super::super::C_MPS * super::super::C_MPS;
        ClockConfig {
            q_bias_m2_s: c2 * 2e-19 / 2.0,
            q_drift_m2_s3: 2.0 * std::f64::consts::PI.powi(2) * c2 * 2e-20,
            initial_bias_sigma_m: 100.0,
            initial_drift_sigma_mps: 1.0,
            galileo_isb_sigma_m: None,
        }
    }
}

impl Default for CommonResidual {
    /// SIS URE: GPS signal-in-space range error of about 0.6 m RMS (FAA William J. Hughes
    /// Technical Center, GPS SPS Performance Analysis Reports, 2020s; the SPS Performance
    /// Standard 2020 bounds it at 2 m 95 %), correlated over the half hour between clock
    /// and orbit updates.
    fn default() -> Self {
        CommonResidual::GaussMarkov {
            sigma_m: 0.6,
            tau_s: 1800.0,
        }
    }
}

impl Default for IonosphereConfig {
    fn default() -> Self {
        IonosphereConfig {
            alpha: [1.9558e-08, 2.2352e-08, -1.1921e-07, -1.1921e-07],
            beta: [1.2083e+05, 9.8304e+04, -1.9661e+05, -6.5536e+04],
            scale_error_sigma: 0.25,
            residual_sigma_m: 0.3,
            residual_tau_s: 1800.0,
        }
    }
}

impl Default for TroposphereConfig {
    fn default() -> Self {
        TroposphereConfig {
            zenith_residual_sigma_m: 0.05,
            zenith_residual_tau_s: 3600.0,
        }
    }
}

impl Default for NoiseConfig {
    fn default() -> Self {
        NoiseConfig {
            sigma_z_m: 0.5,
            elevation_dependent: true,
        }
    }
}

impl Default for MultipathConfig {
    /// Automotive multipath: about 1.5 m standard deviation at 10 deg, 0.4 m at 30 deg,
    /// decorrelating within seconds for a moving vehicle. The exponential elevation shape is
    /// the usual one of simulation studies; the magnitudes are our choice for open roads.
    fn default() -> Self {
        MultipathConfig::ElevationGaussMarkov {
            sigma0_m: 3.0,
            elevation_scale_deg: 15.0,
            tau_s: 2.0,
        }
    }
}

impl Default for ExtraObservables {
    fn default() -> Self {
        ExtraObservables {
            doppler_sigma_hz: Some(0.1),
            snr: true,
            snr_sigma_dbhz: 0.0,
        }
    }
}

impl EmulatorConfig {
    /// The `realistic` preset (the default): Klobuchar residual, tropo residual, SIS URE
    /// 0.6 m, TCXO clock, elevation-dependent time-correlated multipath, lateral wander, all
    /// satellites above the 10 deg mask.
    pub fn realistic() -> Self {
        EmulatorConfig::default()
    }

    /// The paper's first noise model: per satellite a slowly varying common bias (random walk,
    /// sigma_c^2 = 0.01 m^2/s^2, initial value N(0, 3^2 m^2)), white noise sigma_z^2 = 1 m^2
    /// (not elevation-dependent), the 6 highest satellites, no wander, no multipath, ionosphere
    /// and troposphere exactly the broadcast models (so the estimators remove them); the
    /// receiver clock is the TCXO default.
    pub fn paper_multipath_free() -> Self {
        EmulatorConfig {
            max_satellites: Some(6),
            wander: WanderConfig {
                sigma_m: 0.0,
                ..WanderConfig::default()
            },
            satellite_residual: CommonResidual::PaperRandomWalk {
                sigma_c2_m2_s2: 0.01,
                initial_sigma_m: 3.0,
            },
            ionosphere: IonosphereConfig {
                scale_error_sigma: 0.0,
                residual_sigma_m: 0.0,
                ..IonosphereConfig::default()
            },
            troposphere: TroposphereConfig {
                zenith_residual_sigma_m: 0.0,
                ..TroposphereConfig::default()
            },
            noise: NoiseConfig {
                sigma_z_m: 1.0,
                elevation_dependent: false,
            },
            multipath: MultipathConfig::None,
            receiver_clock: ClockConfig {
                galileo_isb_sigma_m: Some(0.0),
                ..ClockConfig::default()
            },
            ..EmulatorConfig::default()
        }
    }

    /// The paper's second noise model: [`EmulatorConfig::paper_multipath_free`] plus a 4 m
    /// bias on each pseudo-range with probability 0.25, independently each epoch.
    pub fn paper_multipath() -> Self {
        EmulatorConfig {
            multipath: MultipathConfig::Bernoulli {
                probability: 0.25,
                bias_m: 4.0,
            },
            ..EmulatorConfig::paper_multipath_free()
        }
    }

    /// The `urban` preset: [`EmulatorConfig::realistic`] in urban canyons (the buildings of a
    /// polygon file, else the city-block model; [`UrbanConfig::default`]) with C/N0 noise of
    /// 2 dB-Hz.
    pub fn urban() -> Self {
        let realistic = EmulatorConfig::realistic();
        EmulatorConfig {
            urban: Some(UrbanConfig::default()),
            extra_observables: ExtraObservables {
                snr_sigma_dbhz: 2.0,
                ..realistic.extra_observables.clone()
            },
            ..realistic
        }
    }

    /// A preset by name (see [`PRESET_NAMES`]).
    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "paper-multipath-free" => Some(Self::paper_multipath_free()),
            "paper-multipath" => Some(Self::paper_multipath()),
            "realistic" => Some(Self::realistic()),
            "urban" => Some(Self::urban()),
            _ => None,
        }
    }

    /// Checks that every number is usable; returns what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        let pos = |v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{what} must be a positive number, got {v}"))
            }
        };
        let nonneg = |v: f64, what: &str| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{what} must be a non-negative number, got {v}"))
            }
        };
        pos(self.rate_hz, "rate_hz")?;
        if !(self.start.tow_s.is_finite() && (0.0..604_800.0).contains(&self.start.tow_s)) {
            return Err(format!(
                "start.tow_s must be in [0, 604800), got {}",
                self.start.tow_s
            ));
        }
        if !(self.elevation_mask_deg.is_finite() && (0.0..90.0).contains(&self.elevation_mask_deg))
        {
            return Err(format!(
                "elevation_mask_deg must be in [0, 90), got {}",
                self.elevation_mask_deg
            ));
        }
        if self.max_satellites == Some(0) {
            return Err("max_satellites must be at least 1 (or absent for all)".into());
        }
        pos(self.max_interpolation_gap_s, "max_interpolation_gap_s")?;
        pos(self.antenna.vehicle_length_m, "antenna.vehicle_length_m")?;
        if let Some(b) = self.antenna.antenna_back_m {
            nonneg(b, "antenna.antenna_back_m")?;
        }
        if !self.antenna.antenna_height_m.is_finite() || !self.antenna.ground_height_m.is_finite() {
            return Err("antenna heights must be finite".into());
        }
        nonneg(self.wander.sigma_m, "wander.sigma_m")?;
        pos(self.wander.tau_s, "wander.tau_s")?;
        nonneg(
            self.receiver_clock.q_bias_m2_s,
            "receiver_clock.q_bias_m2_s",
        )?;
        nonneg(
            self.receiver_clock.q_drift_m2_s3,
            "receiver_clock.q_drift_m2_s3",
        )?;
        nonneg(
            self.receiver_clock.initial_bias_sigma_m,
            "receiver_clock.initial_bias_sigma_m",
        )?;
        nonneg(
            self.receiver_clock.initial_drift_sigma_mps,
            "receiver_clock.initial_drift_sigma_mps",
        )?;
        nonneg(
            self.receiver_clock.isb_sigma_m(),
            "receiver_clock.galileo_isb_sigma_m",
        )?;
        match &self.satellite_residual {
            CommonResidual::None => {}
            CommonResidual::PaperRandomWalk {
                sigma_c2_m2_s2,
                initial_sigma_m,
            } => {
                nonneg(*sigma_c2_m2_s2, "satellite_residual.sigma_c2_m2_s2")?;
                nonneg(*initial_sigma_m, "satellite_residual.initial_sigma_m")?;
            }
            CommonResidual::GaussMarkov { sigma_m, tau_s } => {
                nonneg(*sigma_m, "satellite_residual.sigma_m")?;
                pos(*tau_s, "satellite_residual.tau_s")?;
            }
        }
        let io = &self.ionosphere;
        if io
            .alpha
            .iter()
            .chain(io.beta.iter())
            .any(|v| !v.is_finite())
        {
            return Err("ionosphere.alpha/beta must be finite".into());
        }
        nonneg(io.scale_error_sigma, "ionosphere.scale_error_sigma")?;
        nonneg(io.residual_sigma_m, "ionosphere.residual_sigma_m")?;
        pos(io.residual_tau_s, "ionosphere.residual_tau_s")?;
        nonneg(
            self.troposphere.zenith_residual_sigma_m,
            "troposphere.zenith_residual_sigma_m",
        )?;
        pos(
            self.troposphere.zenith_residual_tau_s,
            "troposphere.zenith_residual_tau_s",
        )?;
        nonneg(self.noise.sigma_z_m, "noise.sigma_z_m")?;
        match &self.multipath {
            MultipathConfig::None => {}
            MultipathConfig::Bernoulli {
                probability,
                bias_m,
            } => {
                if !(probability.is_finite() && (0.0..=1.0).contains(probability)) {
                    return Err(format!(
                        "multipath.probability must be in [0, 1], got {probability}"
                    ));
                }
                if !bias_m.is_finite() {
                    return Err("multipath.bias_m must be finite".into());
                }
            }
            MultipathConfig::ElevationGaussMarkov {
                sigma0_m,
                elevation_scale_deg,
                tau_s,
            } => {
                nonneg(*sigma0_m, "multipath.sigma0_m")?;
                pos(*elevation_scale_deg, "multipath.elevation_scale_deg")?;
                pos(*tau_s, "multipath.tau_s")?;
            }
        }
        if let Some(s) = self.extra_observables.doppler_sigma_hz {
            nonneg(s, "extra_observables.doppler_sigma_hz")?;
        }
        nonneg(
            self.extra_observables.snr_sigma_dbhz,
            "extra_observables.snr_sigma_dbhz",
        )?;
        if let Some(u) = &self.urban {
            nonneg(u.antenna_height_m, "urban.antenna_height_m")?;
            nonneg(u.max_reflection_m, "urban.max_reflection_m")?;
            nonneg(u.nlos_loss_db, "urban.nlos_loss_db")?;
            if !u.tracking_threshold_dbhz.is_finite() {
                return Err("urban.tracking_threshold_dbhz must be finite".into());
            }
            u.blocks
                .validate()
                .map_err(|e| format!("urban.blocks.{e}"))?;
            u.poly.validate().map_err(|e| format!("urban.poly.{e}"))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_by_name_and_defaults() {
        for n in PRESET_NAMES {
            let c = EmulatorConfig::preset(n).unwrap();
            c.validate().unwrap();
        }
        assert!(EmulatorConfig::preset("paper").is_none());
        let c = ClockConfig::default();
        assert!(
            (c.q_bias_m2_s - 0.008_987_55).abs() < 1e-6,
            "{}",
            c.q_bias_m2_s
        );
        assert!(
            (c.q_drift_m2_s3 - 0.035_478).abs() < 1e-5,
            "{}",
            c.q_drift_m2_s3
        );
        assert_eq!(default_start().week, 2312);
        assert_eq!(default_start().tow_s, 496_800.0);
    }

    #[test]
    fn partial_toml_overrides_only_what_it_names() {
        let c: EmulatorConfig = toml::from_str(
            "rate_hz = 1.0\n[multipath]\nmodel = \"bernoulli\"\nprobability = 0.1\nbias_m = 2.0\n",
        )
        .unwrap();
        assert_eq!(c.rate_hz, 1.0);
        assert_eq!(
            c.multipath,
            MultipathConfig::Bernoulli {
                probability: 0.1,
                bias_m: 2.0
            }
        );
        assert_eq!(c.noise, NoiseConfig::default());
        assert!(toml::from_str::<EmulatorConfig>("rate = 1.0").is_err());
        let json = serde_json::to_string(&EmulatorConfig::paper_multipath()).unwrap();
        let back: EmulatorConfig = serde_json::from_str(&json).unwrap();
        assert_eq!(back, EmulatorConfig::paper_multipath());
    }
}
