//! GNSS: GPS broadcast orbits and clocks, atmosphere models, RINEX 3.04 / 2.11 observation and
//! navigation files (read and write), single-receiver positioning, and the emulator that turns
//! SUMO trajectories into pseudo-range logs.
pub mod atmosphere;
pub mod emulator;
pub mod observation;
pub mod orbit;
pub mod rinex;
pub mod spp;
pub mod truth;

use crate::frames::GpsTime;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Speed of light in vacuum (m/s), IS-GPS-200 value.
pub const C_MPS: f64 = 299_792_458.0;
/// WGS-84 Earth rotation rate (rad/s), IS-GPS-200 value.
pub const OMEGA_E_DOT_RAD_S: f64 = 7.292_115_146_7e-5;
/// WGS-84 gravitational constant mu (m^3/s^2), IS-GPS-200 value.
pub const MU_M3_S2: f64 = 3.986_005e14;
/// GPS L1 carrier frequency (Hz).
pub const L1_HZ: f64 = 1_575.42e6;

/// One GPS broadcast ephemeris record (LNAV), field names as in IS-GPS-200 / RINEX.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct GpsEphemeris {
    /// Satellite PRN (1..=32 for GPS).
    pub prn: u8,
    /// Time of clock.
    pub toc: GpsTime,
    /// Clock bias af0 (s).
    pub af0_s: f64,
    /// Clock drift af1 (s/s).
    pub af1: f64,
    /// Clock drift rate af2 (s/s^2).
    pub af2: f64,
    /// Issue of data, ephemeris.
    pub iode: f64,
    /// Crs (m).
    pub crs_m: f64,
    /// Mean motion difference (rad/s).
    pub delta_n_rad_s: f64,
    /// Mean anomaly at reference time (rad).
    pub m0_rad: f64,
    /// Cuc (rad).
    pub cuc_rad: f64,
    /// Eccentricity.
    pub e: f64,
    /// Cus (rad).
    pub cus_rad: f64,
    /// Square root of the semi-major axis (m^0.5).
    pub sqrt_a: f64,
    /// Time of ephemeris (seconds of GPS week).
    pub toe_s: f64,
    /// Cic (rad).
    pub cic_rad: f64,
    /// Longitude of ascending node at weekly epoch (rad).
    pub omega0_rad: f64,
    /// Cis (rad).
    pub cis_rad: f64,
    /// Inclination at reference time (rad).
    pub i0_rad: f64,
    /// Crc (m).
    pub crc_m: f64,
    /// Argument of perigee (rad).
    pub omega_rad: f64,
    /// Rate of right ascension (rad/s).
    pub omega_dot_rad_s: f64,
    /// Rate of inclination (rad/s).
    pub idot_rad_s: f64,
    /// Codes on L2.
    pub codes_l2: f64,
    /// GPS week of toe (full week number).
    pub week: i32,
    /// L2 P data flag.
    pub l2p_flag: f64,
    /// SV accuracy (m).
    pub sv_accuracy_m: f64,
    /// SV health (0 = healthy).
    pub sv_health: f64,
    /// Group delay TGD (s).
    pub tgd_s: f64,
    /// Issue of data, clock.
    pub iodc: f64,
    /// Transmission time of message (seconds of week).
    pub transmission_time_s: f64,
    /// Fit interval (hours).
    pub fit_interval_h: f64,
}

/// Satellite state at a transmission time, in ECEF at that time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatState {
    /// Position (m, ECEF).
    pub pos_m: Vector3<f64>,
    /// Velocity (m/s, ECEF).
    pub vel_mps: Vector3<f64>,
    /// Clock offset including the relativistic term, minus TGD for L1 single-frequency (s).
    pub clock_s: f64,
    /// Clock drift (s/s).
    pub clock_drift: f64,
}

/// The contents of a navigation file that coopnav uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct NavData {
    /// GPS ephemerides, any order.
    pub ephemerides: Vec<GpsEphemeris>,
    /// Klobuchar alpha coefficients (s, s/sc, s/sc^2, s/sc^3).
    pub iono_alpha: Option<[f64; 4]>,
    /// Klobuchar beta coefficients (s, s/sc, s/sc^2, s/sc^3).
    pub iono_beta: Option<[f64; 4]>,
    /// GPS - UTC leap seconds, when the header says.
    pub leap_seconds: Option<i32>,
}

/// One satellite's observations in an epoch (GPS L1 C/A).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SatObs {
    /// Satellite PRN.
    pub prn: u8,
    /// C1C (RINEX 3) or C1 (RINEX 2) pseudo-range (m).
    pub pseudorange_m: f64,
    /// D1C Doppler (Hz), if recorded.
    pub doppler_hz: Option<f64>,
    /// S1C signal strength (dB-Hz), if recorded.
    pub snr_dbhz: Option<f64>,
}

/// One observation epoch of one receiver.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObsEpoch {
    /// Receiver time tag of the epoch (GPS time scale).
    pub time: GpsTime,
    /// RINEX epoch flag (0 = OK, 1 = power failure before this epoch).
    pub flag: u8,
    /// GPS observations of this epoch, in the order written.
    pub sats: Vec<SatObs>,
}

/// The header fields of an observation file that coopnav uses or writes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ObsHeader {
    /// RINEX version as written (e.g. 3.04, 2.10).
    pub version: f64,
    /// MARKER NAME.
    pub marker_name: String,
    /// MARKER TYPE (RINEX 3), e.g. GROUND_CRAFT.
    pub marker_type: String,
    /// APPROX POSITION XYZ (m, ECEF), if given and non-zero.
    pub approx_position_m: Option<[f64; 3]>,
    /// INTERVAL (s), if given.
    pub interval_s: Option<f64>,
    /// The GPS observation codes, in file order (e.g. C1C, D1C, S1C).
    pub gps_obs_types: Vec<String>,
}

/// A receiver's observation log: header and epochs in time order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ObsLog {
    /// Header.
    pub header: ObsHeader,
    /// Epochs in increasing time.
    pub epochs: Vec<ObsEpoch>,
    /// GPS L1 pseudo-ranges the reader left out because they were exactly zero (RINEX's other
    /// way, besides a blank, to write a missing value), counted so that a warning can say how
    /// many ([`observation::DroppedPseudoranges`]); 0 for a log not read from a file.
    #[serde(default)]
    pub zero_pseudoranges: usize,
}
