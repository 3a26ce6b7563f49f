//! GNSS: GPS and Galileo broadcast orbits and clocks, atmosphere models, RINEX 3.04 / 2.11
//! observation and navigation files (read and write), single-receiver positioning, and the
//! emulator that turns SUMO trajectories into pseudo-range logs.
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
/// Galileo's gravitational constant mu (m^3/s^2), Galileo OS SIS ICD 5.1.1 (RTKLIB's
/// `MU_GAL`). Galileo's Earth rotation rate is the WGS-84 value [`OMEGA_E_DOT_RAD_S`].
pub const MU_GAL_M3_S2: f64 = 3.986_004_418e14;
/// GPS L1 carrier frequency (Hz); Galileo E1 is the same frequency.
pub const L1_HZ: f64 = 1_575.42e6;

/// A satellite navigation system coopnav handles. The order (GPS first) is the order of
/// satellites in sorted lists and the reference clock of a mixed fix.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, Default,
)]
pub enum System {
    /// GPS (RINEX letter `G`).
    #[default]
    Gps,
    /// Galileo (RINEX letter `E`).
    Galileo,
}

impl System {
    /// Every system, in [`System`] order.
    pub const ALL: [System; 2] = [System::Gps, System::Galileo];

    /// The RINEX system letter.
    pub fn letter(self) -> char {
        match self {
            System::Gps => 'G',
            System::Galileo => 'E',
        }
    }

    /// The system of a RINEX letter; `None` for a system coopnav does not handle.
    pub fn from_letter(c: char) -> Option<System> {
        match c {
            'G' => Some(System::Gps),
            'E' => Some(System::Galileo),
            _ => None,
        }
    }

    /// The gravitational constant its broadcast orbits are computed with (m^3/s^2).
    pub fn mu_m3_s2(self) -> f64 {
        match self {
            System::Gps => MU_M3_S2,
            System::Galileo => MU_GAL_M3_S2,
        }
    }

    /// The system's name as RINEX headers write it (`GPS`, `GALILEO`).
    pub fn name(self) -> &'static str {
        match self {
            System::Gps => "GPS",
            System::Galileo => "GALILEO",
        }
    }
}

/// A set of systems (`--systems G`, `E`, `GE`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Systems {
    /// GPS selected.
    pub gps: bool,
    /// Galileo selected.
    pub galileo: bool,
}

impl Systems {
    /// GPS only.
    pub const GPS: Systems = Systems {
        gps: true,
        galileo: false,
    };
    /// GPS and Galileo.
    pub const ALL: Systems = Systems {
        gps: true,
        galileo: true,
    };

    /// Whether `s` is selected.
    pub fn contains(self, s: System) -> bool {
        match s {
            System::Gps => self.gps,
            System::Galileo => self.galileo,
        }
    }

    /// The selected systems, in [`System`] order.
    pub fn iter(self) -> impl Iterator<Item = System> {
        System::ALL.into_iter().filter(move |s| self.contains(*s))
    }

    /// Parses `G`, `E`, `GE` (any order, case-insensitive; each letter at most once).
    pub fn parse(text: &str) -> Result<Systems, String> {
        let mut out = Systems {
            gps: false,
            galileo: false,
        };
        for c in text.trim().chars() {
            match System::from_letter(c.to_ascii_uppercase()) {
                Some(s) if !out.contains(s) => match s {
                    System::Gps => out.gps = true,
                    System::Galileo => out.galileo = true,
                },
                Some(_) => return Err(format!("system letter '{c}' given twice in '{text}'")),
                None => {
                    return Err(format!(
                        "unknown system letter '{c}' in '{text}' (expected G for GPS, E for \
                         Galileo: G, E or GE)"
                    ))
                }
            }
        }
        if !(out.gps || out.galileo) {
            return Err("no system given (expected G, E or GE)".into());
        }
        Ok(out)
    }
}

impl std::fmt::Display for Systems {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for s in self.iter() {
            write!(f, "{}", s.letter())?;
        }
        Ok(())
    }
}

/// A satellite: its system and its number in that system (RINEX `G05`, `E11`). The one
/// satellite identifier of the GNSS layer; sorted GPS first, then by number.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, Default,
)]
pub struct SatId {
    /// Navigation system.
    pub system: System,
    /// Satellite number in its system (GPS PRN, Galileo SVID), 1-99.
    pub prn: u8,
}

impl SatId {
    /// A GPS satellite.
    pub const fn gps(prn: u8) -> SatId {
        SatId {
            system: System::Gps,
            prn,
        }
    }

    /// A Galileo satellite.
    pub const fn galileo(prn: u8) -> SatId {
        SatId {
            system: System::Galileo,
            prn,
        }
    }

    /// Parses `G05`, `E11` (a system letter and 1-99).
    pub fn parse(text: &str) -> Option<SatId> {
        let t = text.trim();
        let mut chars = t.chars();
        let system = System::from_letter(chars.next()?)?;
        let prn: u8 = chars.as_str().trim().parse().ok()?;
        (1..=99).contains(&prn).then_some(SatId { system, prn })
    }
}

impl std::fmt::Display for SatId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}{:02}", self.system.letter(), self.prn)
    }
}

/// Serde of a satellite in the `prn` fields of coopnav's result files: a GPS satellite as its
/// PRN (the integer of the files the GPS-only estimators wrote), any other as its RINEX id
/// (`"E05"`), so that G05 and E05 differ. Use with `#[serde(with = "crate::gnss::prn_or_id")]`.
pub mod prn_or_id {
    use super::{SatId, System};
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes `sat` as its PRN (GPS) or RINEX id.
    pub fn serialize<S: Serializer>(sat: &SatId, s: S) -> Result<S::Ok, S::Error> {
        match sat.system {
            System::Gps => s.serialize_u8(sat.prn),
            _ => s.collect_str(sat),
        }
    }

    /// Reads a PRN (GPS) or a RINEX id.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<SatId, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Key {
            Prn(u8),
            Id(String),
        }
        match Key::deserialize(d)? {
            Key::Prn(p) if p > 0 => Ok(SatId::gps(p)),
            Key::Id(t) => SatId::parse(&t)
                .ok_or_else(|| serde::de::Error::custom(format!("{t:?} is not a satellite"))),
            Key::Prn(p) => Err(serde::de::Error::custom(format!(
                "PRN {p} is not a satellite"
            ))),
        }
    }
}

/// One broadcast ephemeris record, GPS LNAV (IS-GPS-200) or Galileo I/NAV or F/NAV (Galileo
/// OS SIS ICD): both are Keplerian elements with harmonic corrections and a clock polynomial,
/// in the RINEX 3.04 record's order. Field names are GPS's; where Galileo's record carries
/// something else in the same place, the field says so.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Ephemeris {
    /// Satellite (its system selects the constants and the group delay).
    pub sat: SatId,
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
    /// Codes on L2 (GPS); Galileo: data sources (bit 0 I/NAV E1-B, bit 1 F/NAV E5a, bit 8
    /// clock for E5a/E1, bit 9 clock for E5b/E1).
    pub codes_l2: f64,
    /// Week of toe (full week number, continuous with GPS weeks also for Galileo, as RINEX
    /// 3.04 writes the GAL week).
    pub week: i32,
    /// L2 P data flag.
    pub l2p_flag: f64,
    /// SV accuracy (m); Galileo: SISA (m).
    pub sv_accuracy_m: f64,
    /// SV health (0 = healthy).
    pub sv_health: f64,
    /// Group delay TGD (s); Galileo: BGD E5a/E1 (s).
    pub tgd_s: f64,
    /// Issue of data, clock (GPS); Galileo: BGD E5b/E1 (s).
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
    /// Clock offset including the relativistic term, minus the L1/E1 group delay (s).
    pub clock_s: f64,
    /// Clock drift (s/s).
    pub clock_drift: f64,
}

/// The contents of one or more navigation files that coopnav uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct NavData {
    /// GPS and Galileo ephemerides, any order.
    pub ephemerides: Vec<Ephemeris>,
    /// Klobuchar alpha coefficients (s, s/sc, s/sc^2, s/sc^3).
    pub iono_alpha: Option<[f64; 4]>,
    /// Klobuchar beta coefficients (s, s/sc, s/sc^2, s/sc^3).
    pub iono_beta: Option<[f64; 4]>,
    /// Galileo NeQuick effective ionisation coefficients ai0, ai1, ai2 (sfu, sfu/deg,
    /// sfu/deg^2) of the `IONOSPHERIC CORR` `GAL` record. Kept and written back; single-point
    /// positioning corrects Galileo with the GPS Klobuchar model as RTKLIB 2.4.3 does with
    /// `ionoopt = brdc` (it has no NeQuick).
    #[serde(default)]
    pub iono_gal: Option<[f64; 3]>,
    /// GPS - UTC leap seconds, when the header says.
    pub leap_seconds: Option<i32>,
}

impl NavData {
    /// The systems that have at least one ephemeris.
    pub fn systems(&self) -> Systems {
        Systems {
            gps: self.ephemerides.iter().any(|e| e.sat.system == System::Gps),
            galileo: (self.ephemerides.iter()).any(|e| e.sat.system == System::Galileo),
        }
    }

    /// Adds the contents of another navigation file (a GPS and a Galileo file of the same
    /// day): its ephemerides, and the header values this one does not have yet.
    pub fn merge(&mut self, other: NavData) {
        self.ephemerides.extend(other.ephemerides);
        self.iono_alpha = self.iono_alpha.or(other.iono_alpha);
        self.iono_beta = self.iono_beta.or(other.iono_beta);
        self.iono_gal = self.iono_gal.or(other.iono_gal);
        self.leap_seconds = self.leap_seconds.or(other.leap_seconds);
    }
}

/// One satellite's observations in an epoch (GPS L1 C/A or Galileo E1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SatObs {
    /// Satellite.
    pub sat: SatId,
    /// L1/E1 pseudo-range (m): RINEX 3 C1C (or the first L1 code RTKLIB would pick), RINEX 2
    /// C1.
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
    /// GPS and Galileo observations of this epoch, in the order written.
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
    /// The Galileo observation codes, in file order (RINEX 3; empty when none).
    #[serde(default)]
    pub galileo_obs_types: Vec<String>,
}

/// A receiver's observation log: header and epochs in time order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ObsLog {
    /// Header.
    pub header: ObsHeader,
    /// Epochs in increasing time.
    pub epochs: Vec<ObsEpoch>,
    /// L1/E1 pseudo-ranges the reader left out because they were exactly zero (RINEX's other
    /// way, besides a blank, to write a missing value), counted so that a warning can say how
    /// many ([`observation::DroppedPseudoranges`]); 0 for a log not read from a file.
    #[serde(default)]
    pub zero_pseudoranges: usize,
}

impl ObsLog {
    /// The systems with at least one observation.
    pub fn systems(&self) -> Systems {
        let has = |sys| (self.epochs.iter()).any(|e| e.sats.iter().any(|s| s.sat.system == sys));
        Systems {
            gps: has(System::Gps),
            galileo: has(System::Galileo),
        }
    }

    /// The log with the observations of `systems` only (epochs kept, also when empty; the
    /// header's observation types of the others cleared).
    pub fn only(&self, systems: Systems) -> ObsLog {
        let mut out = self.clone();
        for e in &mut out.epochs {
            e.sats.retain(|s| systems.contains(s.sat.system));
        }
        if !systems.galileo {
            out.header.galileo_obs_types.clear();
        }
        if !systems.gps {
            out.header.gps_obs_types.clear();
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn satellite_ids_print_parse_and_sort_gps_first() {
        assert_eq!(SatId::gps(5).to_string(), "G05");
        assert_eq!(SatId::galileo(11).to_string(), "E11");
        assert_eq!(SatId::parse("E11"), Some(SatId::galileo(11)));
        assert_eq!(SatId::parse("G 7"), Some(SatId::gps(7)));
        for bad in ["R05", "G00", "G100", "E", "", "5"] {
            assert_eq!(SatId::parse(bad), None, "{bad}");
        }
        let mut v = vec![SatId::galileo(1), SatId::gps(30), SatId::gps(2)];
        v.sort();
        assert_eq!(v, [SatId::gps(2), SatId::gps(30), SatId::galileo(1)]);
    }

    #[test]
    fn system_sets_parse_and_print() {
        assert_eq!(Systems::parse("G"), Ok(Systems::GPS));
        assert_eq!(Systems::parse("eg"), Ok(Systems::ALL));
        assert_eq!(Systems::ALL.to_string(), "GE");
        assert!(Systems::parse("GG").is_err());
        assert!(Systems::parse("GR")
            .unwrap_err()
            .contains("unknown system letter 'R'"));
        assert!(Systems::parse("").is_err());
    }

    #[test]
    fn a_log_keeps_the_systems_asked_for() {
        let o = |sat| SatObs {
            sat,
            pseudorange_m: 2.1e7,
            doppler_hz: None,
            snr_dbhz: None,
        };
        let log = ObsLog {
            header: ObsHeader {
                gps_obs_types: vec!["C1C".into()],
                galileo_obs_types: vec!["C1C".into()],
                ..Default::default()
            },
            epochs: vec![ObsEpoch {
                time: GpsTime::new(2312, 0.0),
                flag: 0,
                sats: vec![o(SatId::gps(1)), o(SatId::galileo(1))],
            }],
            zero_pseudoranges: 0,
        };
        assert_eq!(log.systems(), Systems::ALL);
        let g = log.only(Systems::GPS);
        assert_eq!(g.epochs[0].sats, [o(SatId::gps(1))]);
        assert!(g.header.galileo_obs_types.is_empty());
        assert_eq!(g.systems(), Systems::GPS);
    }
}
