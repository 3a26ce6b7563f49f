//! Estimators on an emulated SUMO scenario, entirely in memory: the emulator's logs go through
//! the RINEX writer and reader (so the epochs are exactly what a reader of the files would
//! get), every method runs over the group epochs, and the scoring module measures them against
//! the truth. Used by the `intersection_table` example, the integration tests and the benches.
use crate::estimate::input::group_epochs;
use crate::estimate::{
    build, Context, EstimateError, EstimatorConfig, GroupEpoch, VehicleEstimate,
};
use crate::frames::NetProjection;
use crate::gnss::emulator::{emulate, synthetic_nav_for, EmulatorConfig};
use crate::gnss::rinex::{parse_nav, parse_obs, write_nav, write_obs, ObsWriteOptions};
use crate::gnss::truth::Truth;
use crate::gnss::SatId;
use crate::map::RoadMap;
use crate::score::metrics::{score_run, Metrics, RunInput, ScoreParams};
use crate::trajectory::Trajectories;
use std::collections::BTreeMap;

/// Errors preparing an emulated scenario.
#[derive(Debug, thiserror::Error)]
pub enum EmulatedError {
    /// The preset name is unknown.
    #[error("unknown emulator preset {0:?}")]
    Preset(String),
    /// The emulator failed.
    #[error("emulating: {0}")]
    Emulate(String),
    /// The RINEX round trip failed.
    #[error("RINEX round trip of {what}: {message}")]
    Rinex {
        /// Which log.
        what: String,
        /// The reader's or writer's message.
        message: String,
    },
    /// The net has no usable projection.
    #[error("projection: {0}")]
    Projection(String),
    /// An estimator failed.
    #[error(transparent)]
    Estimate(#[from] EstimateError),
    /// Scoring failed.
    #[error("scoring: {0}")]
    Score(String),
}

/// One emulated run, ready for the estimators.
pub struct EmulatedScenario {
    /// The map.
    pub map: RoadMap,
    /// Its projection.
    pub proj: NetProjection,
    /// The group's epochs, as read back from the RINEX text.
    pub epochs: Vec<GroupEpoch>,
    /// The truth of the run.
    pub truth: Truth,
    /// True common bias per satellite at the first epoch (what `rbpf_paper` seeds from).
    pub initial_common_bias: BTreeMap<SatId, f64>,
    /// Ellipsoidal height of net z = 0 (m).
    pub ground_height_m: f64,
    /// The preset's name.
    pub preset: String,
    /// The emulator seed.
    pub seed: u64,
}

impl EmulatedScenario {
    /// Emulates `traj` on `map` with the emulator preset `preset` and `seed`, and round-trips
    /// every log through RINEX text. `max_duration_s` cuts the trace (None: all of it).
    pub fn new(
        map: &RoadMap,
        traj: &Trajectories,
        preset: &str,
        seed: u64,
        max_duration_s: Option<f64>,
    ) -> Result<EmulatedScenario, EmulatedError> {
        let cfg =
            EmulatorConfig::preset(preset).ok_or_else(|| EmulatedError::Preset(preset.into()))?;
        Self::with_emulator(map, traj, preset, &cfg, seed, max_duration_s)
    }

    /// [`EmulatedScenario::new`] with the emulator configuration `cfg` (e.g. a preset at
    /// another log rate), named `preset` in scores.
    pub fn with_emulator(
        map: &RoadMap,
        traj: &Trajectories,
        preset: &str,
        cfg: &EmulatorConfig,
        seed: u64,
        max_duration_s: Option<f64>,
    ) -> Result<EmulatedScenario, EmulatedError> {
        let cfg = cfg.clone();
        let proj = NetProjection::from_location(&map.location, None)
            .map_err(|e| EmulatedError::Projection(e.to_string()))?;
        let mut traj = traj.clone();
        if let Some(d) = max_duration_s {
            let t0 = traj
                .vehicles
                .iter()
                .flat_map(|v| v.samples.first().map(|s| s.time_s))
                .fold(f64::INFINITY, f64::min);
            for v in &mut traj.vehicles {
                v.samples.retain(|s| s.time_s < t0 + d);
            }
            traj.vehicles.retain(|v| !v.samples.is_empty());
        }
        let nav0 = synthetic_nav_for(&traj, &cfg);
        let run = emulate(&traj, map, &proj, &nav0, &cfg, seed)
            .map_err(|e| EmulatedError::Emulate(e.to_string()))?;
        // NAV and OBS through their text form.
        let mut buf = Vec::new();
        write_nav(&mut buf, &run.nav).map_err(|e| EmulatedError::Rinex {
            what: "NAV".into(),
            message: e.to_string(),
        })?;
        let nav = parse_nav(&buf[..], "nav.rnx").map_err(|e| EmulatedError::Rinex {
            what: "NAV".into(),
            message: e.to_string(),
        })?;
        let mut logs = Vec::with_capacity(run.logs.len());
        for (id, log) in &run.logs {
            let mut b = Vec::new();
            write_obs(&mut b, log, &ObsWriteOptions::default()).map_err(|e| {
                EmulatedError::Rinex {
                    what: id.clone(),
                    message: e.to_string(),
                }
            })?;
            logs.push(parse_obs(&b[..], id).map_err(|e| EmulatedError::Rinex {
                what: id.clone(),
                message: e.to_string(),
            })?);
        }
        let ground_height_m = cfg.antenna.ground_height_m;
        let centre = map_centre(map);
        let approx = proj.net_to_geodetic([centre[0], centre[1], 0.0]);
        let approx = crate::frames::Geodetic {
            height_m: ground_height_m,
            ..approx
        };
        let epochs = group_epochs(&logs, &nav, &approx);
        let mut initial_common_bias = BTreeMap::new();
        if let Some(first) = run.truth.common_bias.first() {
            let t0 = first.time;
            for c in run.truth.common_bias.iter().filter(|c| c.time == t0) {
                initial_common_bias.insert(c.sat, c.common_m);
            }
        }
        Ok(EmulatedScenario {
            map: map.clone(),
            proj,
            epochs,
            truth: run.truth,
            initial_common_bias,
            ground_height_m,
            preset: preset.to_string(),
            seed,
        })
    }

    /// The scenario with the pseudo-ranges of `systems` only (as `--systems` selects them).
    pub fn only(&self, systems: crate::gnss::Systems) -> EmulatedScenario {
        let mut epochs = self.epochs.clone();
        for v in epochs.iter_mut().flat_map(|e| e.vehicles.iter_mut()) {
            v.meas.retain(|m| systems.contains(m.sat.system));
        }
        let mut initial_common_bias = self.initial_common_bias.clone();
        initial_common_bias.retain(|s, _| systems.contains(s.system));
        EmulatedScenario {
            map: self.map.clone(),
            proj: self.proj.clone(),
            epochs,
            truth: self.truth.clone(),
            initial_common_bias,
            ground_height_m: self.ground_height_m,
            preset: self.preset.clone(),
            seed: self.seed,
        }
    }

    /// The estimator context of this scenario.
    pub fn context(&self) -> Context {
        Context::new(self.proj.clone(), &self.map, self.ground_height_m)
    }

    /// Runs `method` with `config` (its ground height set to the scenario's) over every epoch.
    pub fn run(
        &self,
        method: &str,
        config: &EstimatorConfig,
    ) -> Result<Vec<VehicleEstimate>, EstimateError> {
        let mut cfg = config.clone();
        cfg.map.ground_height_m = self.ground_height_m.into();
        let mut est = build(
            method.parse()?,
            self.context(),
            &cfg.validate()?,
            Some(self.initial_common_bias.clone()),
        )?;
        let mut out = Vec::new();
        for e in &self.epochs {
            est.step(e, &mut out)?;
        }
        Ok(out)
    }

    /// Scores estimates against the truth (warm-up `warmup_s`), over all vehicles.
    pub fn score(
        &self,
        method: &str,
        estimates: &[VehicleEstimate],
        warmup_s: f64,
    ) -> Result<Metrics, EmulatedError> {
        let input = RunInput {
            noise_model: &self.preset,
            method,
            run: "run",
            seed: Some(self.seed),
            estimates,
            common_bias: &[],
            truth: &self.truth,
            map: &self.map,
            run_time_s: None,
        };
        let params = ScoreParams {
            warmup_s,
            ..ScoreParams::default()
        };
        score_run(&input, &params)
            .map(|(row, _)| row.overall)
            .map_err(|e| EmulatedError::Score(e.to_string()))
    }
}

/// Centre of the map's lane bounding box (net m).
pub fn map_centre(map: &RoadMap) -> [f64; 2] {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for l in &map.lanes {
        for p in &l.shape {
            for i in 0..2 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
    }
    if lo[0].is_finite() {
        [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])]
    } else {
        [0.0, 0.0]
    }
}
