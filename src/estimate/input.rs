//! What an estimator receives per epoch: the group's pseudo-ranges with the satellite state
//! already computed from the navigation data, and the builder that makes it from RINEX logs.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use crate::frames::OrdTime;
use crate::frames::{ecef_to_geodetic, Geodetic, GpsTime, LocalFrame};
use crate::gnss::observation::{self, az_el_rad, enu_rows, Atmosphere};
use crate::gnss::{NavData, ObsEpoch, SatId, C_MPS, L1_HZ};
use nalgebra::Vector3;

/// One pseudo-range with the satellite's state and the broadcast corrections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The satellite (system and number: GPS G05 and Galileo E05 are two satellites).
    pub sat: SatId,
    /// Measured pseudo-range (m).
    pub pseudorange_m: f64,
    /// Satellite position at transmission time, in the ECEF frame of the transmission time
    /// (m). The range to a receiver is [`Measurement::range_m`]: the Earth's rotation during
    /// the signal's flight enters as the Sagnac term ([`observation::range_m`]).
    pub sat_pos_ecef_m: Vector3<f64>,
    /// Satellite clock offset (s), relativity and TGD included: add `c * sat_clock_s`.
    pub sat_clock_s: f64,
    /// Broadcast (Klobuchar) ionospheric delay (m), 0 when the NAV file has no coefficients.
    pub iono_m: f64,
    /// Modelled tropospheric delay (m).
    pub tropo_m: f64,
    /// Elevation of the satellite seen from the group (rad).
    pub elevation_rad: f64,
    /// Satellite velocity (m/s) in the ECEF frame of reception.
    pub sat_vel_ecef_mps: Vector3<f64>,
    /// Pseudo-range rate from the Doppler (m/s; GPS L1 and Galileo E1 share the carrier
    /// [`L1_HZ`]), satellite clock drift removed:
    /// `-lambda D + c dts/dt` = range rate + receiver clock drift + noise. `None` where the
    /// log has no Doppler.
    pub range_rate_mps: Option<f64>,
    /// C/N0 (dB-Hz, RINEX `S1C`) where the log records it; no estimator weighs it (it is
    /// reported in the diagnostics, [`crate::estimate::diagnostics`]).
    pub snr_dbhz: Option<f64>,
}

impl Measurement {
    /// The pseudo-range with the broadcast corrections applied: geometric range + receiver
    /// clock + common bias C^j + noise.
    pub fn corrected_m(&self) -> f64 {
        self.pseudorange_m + C_MPS * self.sat_clock_s - self.iono_m - self.tropo_m
    }

    /// Geometric range (m) from a receiver at `rx_ecef_m` to the satellite, Sagnac included.
    pub fn range_m(&self, rx_ecef_m: &Vector3<f64>) -> f64 {
        observation::range_m(&self.sat_pos_ecef_m, rx_ecef_m)
    }
}

/// One vehicle's pseudo-ranges at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleEpoch {
    /// Vehicle id (RINEX MARKER NAME).
    pub id: String,
    /// Its pseudo-ranges, any order, at most one per satellite.
    pub meas: Vec<Measurement>,
}

/// The whole group's pseudo-ranges at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupEpoch {
    /// Reception time.
    pub time: GpsTime,
    /// The vehicles that observed at this epoch.
    pub vehicles: Vec<VehicleEpoch>,
}

/// Builds one vehicle's measurements from a RINEX observation epoch and the navigation data,
/// with the shared observation model ([`observation`]).
///
/// `approx` is the receiver's approximate position (e.g. the map centre), used for the
/// elevation and the atmosphere models. Satellites without a valid ephemeris, with a zero
/// (missing) pseudo-range or below the horizon are left out.
pub fn vehicle_epoch(id: &str, obs: &ObsEpoch, nav: &NavData, approx: &Geodetic) -> VehicleEpoch {
    let rx = approx.to_ecef();
    let enu = enu_rows(approx);
    let atmosphere = Atmosphere::new(nav, true, true);
    let mut meas = Vec::with_capacity(obs.sats.len());
    for s in observation::epoch_satellites(obs, nav) {
        let (az, el) = az_el_rad(&enu, &(s.pos_ecef_m - rx).normalize());
        if el <= 0.0 {
            continue;
        }
        let (iono, tropo) = atmosphere.delays_m(approx, az, el, obs.time.tow_s);
        meas.push(Measurement {
            sat: s.eph.sat,
            pseudorange_m: s.pseudorange_m,
            sat_pos_ecef_m: s.pos_ecef_m,
            sat_clock_s: s.clock_s,
            iono_m: iono,
            tropo_m: tropo,
            elevation_rad: el,
            sat_vel_ecef_mps: receive_frame(&s.vel_ecef_mps, s.pseudorange_m / C_MPS),
            range_rate_mps: s
                .doppler_hz
                .map(|d| -d * C_MPS / L1_HZ + C_MPS * s.clock_drift),
            snr_dbhz: s.snr_dbhz,
        });
    }
    meas.sort_by_key(|m| m.sat);
    meas.dedup_by_key(|m| m.sat);
    VehicleEpoch {
        id: id.to_string(),
        meas,
    }
}

/// An ECEF-of-transmission vector in the ECEF frame of reception, `flight_s` later: rotated
/// by the Earth's turn during the flight (about 2 cm/s on a satellite's velocity, the size of a good
/// receiver's Doppler noise).
fn receive_frame(v: &Vector3<f64>, flight_s: f64) -> Vector3<f64> {
    let (sn, cs) = (crate::gnss::OMEGA_E_DOT_RAD_S * flight_s).sin_cos();
    Vector3::new(cs * v.x + sn * v.y, -sn * v.x + cs * v.y, v.z)
}

/// Elevation of an ECEF point seen from `from` (ECEF) (rad).
pub fn elevation_rad(from: &Vector3<f64>, sat: &Vector3<f64>) -> f64 {
    let g = ecef_to_geodetic(from);
    let enu = LocalFrame::new(g).ecef_to_enu(sat);
    (enu.z / enu.norm()).asin()
}

/// The group's epochs from every vehicle's observation log: epochs whose times agree within
/// 1 ms form one group epoch (vehicle ids are the logs' MARKER NAMEs), in time order; the
/// in-memory form of [`GroupEpochStream`] (each log's epochs in time order, as the RINEX
/// reader gives them).
pub fn group_epochs(
    logs: &[crate::gnss::ObsLog],
    nav: &NavData,
    approx: &Geodetic,
) -> Vec<GroupEpoch> {
    let sources = logs
        .iter()
        .map(|l| {
            let it = l.epochs.iter().cloned().map(Ok);
            (l.header.marker_name.clone(), None, it)
        })
        .collect();
    let mut stream = GroupEpochStream::new(sources, nav, approx);
    let mut out = Vec::new();
    while let Some(g) = stream
        .next_group()
        .unwrap_or_else(|e: std::convert::Infallible| match e {})
    {
        out.push(g);
    }
    out
}

/// Where one source of a [`GroupEpochStream`] stands.
struct Source<I> {
    /// Vehicle id (MARKER NAME).
    id: String,
    epochs: I,
    /// Its next epoch, already read (the one look-ahead of the source).
    next: Option<ObsEpoch>,
    /// Whether the source has given its last epoch.
    done: bool,
}

/// The group's epochs, merged from every vehicle's epochs as they are read: at most one epoch
/// ahead per vehicle that has started, so that memory does not grow with the run's length.
/// Gives exactly the group epochs of [`group_epochs`] on the same logs: epochs ordered by time
/// (ties: source order), those within 1 ms of a group's first one join it, a vehicle id at
/// most once per group, epoch flags above 1 left out.
///
/// A source may announce the time of its first epoch; it is then not read before the merge
/// reaches that time (e.g. a file opened only then, so that a long run with many vehicles
/// that come and go holds only those on the road).
pub struct GroupEpochStream<'a, I> {
    sources: Vec<Source<I>>,
    /// (time as total seconds, source) of each source's next epoch, or of its announced first.
    heap: std::collections::BinaryHeap<std::cmp::Reverse<(OrdTime, usize)>>,
    nav: &'a NavData,
    approx: &'a Geodetic,
    /// Sources that gave their last epoch since the last [`GroupEpochStream::take_finished`].
    finished: Vec<usize>,
}

impl<'a, E, I: Iterator<Item = Result<ObsEpoch, E>>> GroupEpochStream<'a, I> {
    /// Merges `sources`: (vehicle id, announced time of its first epoch, epochs in time order).
    /// A source without an announced time is read at once.
    pub fn new(
        sources: Vec<(String, Option<GpsTime>, I)>,
        nav: &'a NavData,
        approx: &'a Geodetic,
    ) -> Self {
        let mut s = GroupEpochStream {
            sources: Vec::with_capacity(sources.len()),
            heap: std::collections::BinaryHeap::with_capacity(sources.len()),
            nav,
            approx,
            finished: Vec::new(),
        };
        for (i, (id, first, epochs)) in sources.into_iter().enumerate() {
            s.sources.push(Source {
                id,
                epochs,
                next: None,
                done: false,
            });
            // A source read at once is read on the first call (errors are returned there).
            let t = first.map_or(f64::NEG_INFINITY, |t| t.total_s());
            s.heap.push(std::cmp::Reverse((OrdTime(t), i)));
        }
        s
    }

    /// Reads the next usable epoch of source `i` into its look-ahead.
    fn refill(&mut self, i: usize) -> Result<(), E> {
        let src = &mut self.sources[i];
        loop {
            match src.epochs.next().transpose()? {
                Some(e) if e.flag <= 1 => {
                    self.heap
                        .push(std::cmp::Reverse((OrdTime(e.time.total_s()), i)));
                    src.next = Some(e);
                    return Ok(());
                }
                Some(_) => continue,
                None => {
                    src.done = true;
                    self.finished.push(i);
                    return Ok(());
                }
            }
        }
    }

    /// The next epoch in merge order: (source, epoch), `None` when every source is done.
    fn pop(&mut self) -> Result<Option<(usize, ObsEpoch)>, E> {
        while let Some(std::cmp::Reverse((_, i))) = self.heap.pop() {
            match self.sources[i].next.take() {
                Some(e) => {
                    self.refill(i)?;
                    return Ok(Some((i, e)));
                }
                // Announced, not read yet: read it and take its place in the order.
                None if !self.sources[i].done => self.refill(i)?,
                None => {}
            }
        }
        Ok(None)
    }

    /// The time of the next epoch in merge order, reading announced sources whose time has
    /// come.
    fn peek_time(&mut self) -> Result<Option<GpsTime>, E> {
        while let Some(&std::cmp::Reverse((_, i))) = self.heap.peek() {
            if let Some(e) = &self.sources[i].next {
                return Ok(Some(e.time));
            }
            self.heap.pop();
            if !self.sources[i].done {
                self.refill(i)?;
            }
        }
        Ok(None)
    }

    /// The next group epoch, `None` at the end of every source.
    pub fn next_group(&mut self) -> Result<Option<GroupEpoch>, E> {
        let Some((i, e)) = self.pop()? else {
            return Ok(None);
        };
        let mut g = GroupEpoch {
            time: e.time,
            vehicles: vec![vehicle_epoch(
                &self.sources[i].id,
                &e,
                self.nav,
                self.approx,
            )],
        };
        while let Some(t) = self.peek_time()? {
            if t.diff_s(&g.time).abs() >= 1e-3 {
                break;
            }
            let Some((i, e)) = self.pop()? else { break };
            let ve = vehicle_epoch(&self.sources[i].id, &e, self.nav, self.approx);
            if !g.vehicles.iter().any(|v| v.id == ve.id) {
                g.vehicles.push(ve);
            }
        }
        Ok(Some(g))
    }

    /// The sources (by index in the list given to [`GroupEpochStream::new`]) that gave their
    /// last epoch since the last call: every epoch of theirs is in a group already returned or
    /// in the one [`GroupEpochStream::next_group`] returned last.
    pub fn take_finished(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.finished)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::DEFAULT_ORIGIN;
    use crate::gnss::observation::light_time_geometry;
    use crate::gnss::{ObsHeader, ObsLog, SatObs, System};

    #[test]
    fn builder_undoes_light_time_earth_rotation_and_satellite_clock() {
        let t_rx = GpsTime::new(2300, 30_000.0);
        let nav = crate::testkit::constellation(t_rx);
        let rx = DEFAULT_ORIGIN.to_ecef();
        let mut sats = Vec::new();
        let mut expect = Vec::new();
        for e in nav.ephemerides.iter().filter(|e| e.toe_s == 28_800.0) {
            let (s, rho, _) = light_time_geometry(e, &t_rx, &rx);
            if elevation_rad(&rx, &s.pos_m) <= 0.0 {
                continue;
            }
            sats.push(SatObs {
                sat: e.sat,
                pseudorange_m: rho - C_MPS * s.clock_s,
                doppler_hz: None,
                snr_dbhz: None,
            });
            expect.push((e.sat, rho));
        }
        assert!(sats.len() >= 4);
        let log = ObsLog {
            header: ObsHeader {
                marker_name: "car".into(),
                ..Default::default()
            },
            epochs: vec![ObsEpoch {
                time: t_rx,
                flag: 0,
                sats,
            }],
            zero_pseudoranges: 0,
        };
        let g = group_epochs(&[log.clone(), log], &nav, &DEFAULT_ORIGIN);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].vehicles.len(), 1, "same marker twice is one vehicle");
        for m in &g[0].vehicles[0].meas {
            let want = expect.iter().find(|(p, _)| *p == m.sat).unwrap().1;
            let got = m.corrected_m() + m.iono_m + m.tropo_m;
            assert!((got - m.range_m(&rx)).abs() < 1e-3, "{}", m.sat);
            assert!((got - want).abs() < 1e-3, "{}: {got} vs {want}", m.sat);
        }
    }

    /// GPS G05 and Galileo E05 in one epoch are two measurements, each with its own
    /// satellite's position and range (regression: the estimators keyed satellites by a bare
    /// PRN and dropped one of the two).
    #[test]
    fn gps_and_galileo_satellites_of_one_number_stay_apart() {
        use crate::gnss::emulator::constellation::synthetic_galileo;
        use crate::gnss::orbit::select_ephemeris;
        let t_rx = GpsTime::new(2300, 30_000.0);
        let mut nav = crate::testkit::constellation(t_rx);
        nav.ephemerides.extend(synthetic_galileo(&t_rx, &t_rx));
        let rx = DEFAULT_ORIGIN.to_ecef();
        let mut ids: Vec<SatId> = nav.ephemerides.iter().map(|e| e.sat).collect();
        ids.sort_unstable();
        ids.dedup();
        let mut sats = Vec::new();
        for id in ids {
            let Some(e) = select_ephemeris(&nav.ephemerides, id, &t_rx) else {
                continue;
            };
            let (s, rho, _) = light_time_geometry(e, &t_rx, &rx);
            if elevation_rad(&rx, &s.pos_m) > 0.0 {
                sats.push(SatObs {
                    sat: id,
                    pseudorange_m: rho - C_MPS * s.clock_s,
                    doppler_hz: None,
                    snr_dbhz: None,
                });
            }
        }
        let ep = ObsEpoch {
            time: t_rx,
            flag: 0,
            sats: sats.clone(),
        };
        let ve = vehicle_epoch("car", &ep, &nav, &DEFAULT_ORIGIN);
        assert_eq!(ve.meas.len(), sats.len(), "every satellite kept");
        let both: Vec<u8> = (ve.meas.iter())
            .filter(|m| m.sat.system == System::Gps)
            .map(|m| m.sat.prn)
            .filter(|&p| ve.meas.iter().any(|m| m.sat == SatId::galileo(p)))
            .collect();
        assert!(!both.is_empty(), "no G/E pair of one number in view");
        for p in both {
            let g = ve.meas.iter().find(|m| m.sat == SatId::gps(p)).unwrap();
            let e = ve.meas.iter().find(|m| m.sat == SatId::galileo(p)).unwrap();
            assert_ne!(g.sat_pos_ecef_m, e.sat_pos_ecef_m, "{p}");
            for m in [g, e] {
                let got = m.corrected_m() + m.iono_m + m.tropo_m;
                assert!((got - m.range_m(&rx)).abs() < 1e-3, "{}", m.sat);
            }
        }
    }

    /// Dopplers made as a receiver records them (true range rate of the moving receiver,
    /// its clock drift, the satellite's clock drift) give back the receiver's net velocity
    /// and drift through the builder and [`VehicleGeometry::velocity_fix`], and a faulty
    /// Doppler is left out.
    #[test]
    fn doppler_velocity_fix_recovers_the_receiver_velocity() {
        use crate::estimate::geom::{VehicleGeometry, DOPPLER_FALSE_ALARM};
        use crate::frames::{NetLocation, NetProjection};
        let t_rx = GpsTime::new(2300, 30_000.0);
        let nav = crate::testkit::constellation(t_rx);
        let loc = NetLocation {
            proj_parameter: "!".into(),
            ..Default::default()
        };
        let proj = NetProjection::from_location(&loc, None).unwrap();
        let xy = [120.0, -40.0];
        let (vx, vy, drift) = (13.0, -4.5, 2.5);
        let rx = proj.net_to_ecef([xy[0], xy[1], 0.0]);
        let v_rx = proj.ecef_jacobian_xy([xy[0], xy[1], 0.0]) * nalgebra::Vector2::new(vx, vy);
        let make = |fault_prn: Option<SatId>| {
            let mut sats = Vec::new();
            for e in nav.ephemerides.iter().filter(|e| e.toe_s == 28_800.0) {
                let (s, rho, _) = light_time_geometry(e, &t_rx, &rx);
                if elevation_rad(&rx, &s.pos_m) <= 0.0 {
                    continue;
                }
                let los = (s.pos_m - rx) / rho;
                let rate = (s.vel_mps - v_rx).dot(&los);
                let mut d = -(rate + drift - C_MPS * s.clock_drift) * L1_HZ / C_MPS;
                if Some(e.sat) == fault_prn {
                    d += 40.0;
                }
                sats.push(SatObs {
                    sat: e.sat,
                    pseudorange_m: rho - C_MPS * s.clock_s,
                    doppler_hz: Some(d),
                    snr_dbhz: None,
                });
            }
            let log = ObsLog {
                header: ObsHeader {
                    marker_name: "car".into(),
                    ..Default::default()
                },
                epochs: vec![ObsEpoch {
                    time: t_rx,
                    flag: 0,
                    sats,
                }],
                zero_pseudoranges: 0,
            };
            let origin = proj.net_to_geodetic([0.0, 0.0, 0.0]);
            let g = group_epochs(&[log], &nav, &origin);
            VehicleGeometry::new(&proj, xy, 0.0, &g[0].vehicles[0], 0.0)
        };
        let geom = make(None);
        assert!(geom.sats.len() >= 6, "{} satellites", geom.sats.len());
        let f = geom.velocity_fix(0.05, DOPPLER_FALSE_ALARM).unwrap();
        assert_eq!(f.used as usize, geom.sats.len());
        let want = [vx, vy, drift];
        for k in 0..3 {
            assert!(
                (f.mean[k] - want[k]).abs() < 2e-3,
                "{k}: {} vs {}",
                f.mean[k],
                want[k]
            );
        }
        let bad = geom.sats[2].sat;
        let g2 = make(Some(bad));
        let f = g2.velocity_fix(0.05, DOPPLER_FALSE_ALARM).unwrap();
        assert_eq!(
            f.used as usize,
            g2.sats.len() - 1,
            "the faulty Doppler is left out"
        );
        for k in 0..3 {
            assert!(
                (f.mean[k] - want[k]).abs() < 2e-3,
                "{k}: {} vs {}",
                f.mean[k],
                want[k]
            );
        }
        // Without Dopplers there is no fix.
        assert!(g2.velocity_fix(0.0, DOPPLER_FALSE_ALARM).is_none());
    }

    /// The group epochs as the whole-run builder made them before streaming: every epoch of
    /// every log sorted by (time, log), grouped within 1 ms, a vehicle id once per group.
    fn grouped_by_sorting(logs: &[ObsLog], nav: &NavData, approx: &Geodetic) -> Vec<GroupEpoch> {
        let mut all: Vec<(GpsTime, usize, &ObsEpoch)> = (logs.iter().enumerate())
            .flat_map(|(i, l)| {
                (l.epochs.iter())
                    .filter(|e| e.flag <= 1)
                    .map(move |e| (e.time, i, e))
            })
            .collect();
        all.sort_by(|a, b| a.0.total_s().total_cmp(&b.0.total_s()).then(a.1.cmp(&b.1)));
        let mut out: Vec<GroupEpoch> = Vec::new();
        for (t, i, e) in all {
            let ve = vehicle_epoch(&logs[i].header.marker_name, e, nav, approx);
            match out.last_mut() {
                Some(g) if t.diff_s(&g.time).abs() < 1e-3 => {
                    if !g.vehicles.iter().any(|v| v.id == ve.id) {
                        g.vehicles.push(ve);
                    }
                }
                _ => out.push(GroupEpoch {
                    time: t,
                    vehicles: vec![ve],
                }),
            }
        }
        out
    }

    #[test]
    fn streaming_merge_gives_the_groups_of_a_whole_run_sort() {
        let t0 = GpsTime::new(2300, 30_000.0);
        let nav = crate::testkit::constellation(t0);
        let rx = DEFAULT_ORIGIN.to_ecef();
        let sats: Vec<SatObs> = (nav.ephemerides.iter())
            .filter(|e| e.toe_s == 28_800.0)
            .filter_map(|e| {
                let (s, rho, _) = light_time_geometry(e, &t0, &rx);
                (elevation_rad(&rx, &s.pos_m) > 0.0).then_some(SatObs {
                    sat: e.sat,
                    pseudorange_m: rho,
                    doppler_hz: None,
                    snr_dbhz: None,
                })
            })
            .collect();
        // Vehicles that come and go, with epochs a fraction of a millisecond apart, one epoch
        // flagged as an event, and two files of one marker (one vehicle).
        let log = |name: &str, start: usize, n: usize, offset_s: f64| ObsLog {
            header: ObsHeader {
                marker_name: name.into(),
                ..Default::default()
            },
            epochs: (start..start + n)
                .map(|k| ObsEpoch {
                    time: t0.add_s(0.1 * k as f64 + offset_s),
                    flag: if k == start + 2 { 2 } else { 0 },
                    sats: sats.clone(),
                })
                .collect(),
            zero_pseudoranges: 0,
        };
        let logs = vec![
            log("a", 0, 30, 0.0),
            log("b", 5, 10, 0.0004),
            log("c", 12, 40, -0.0003),
            log("b", 14, 8, 0.0),
            log("d", 60, 5, 0.0),
        ];
        let want = grouped_by_sorting(&logs, &nav, &DEFAULT_ORIGIN);
        assert_eq!(group_epochs(&logs, &nav, &DEFAULT_ORIGIN), want);
        // Announced first times (files opened only then) give the same groups, and a source
        // is reported finished in the group that holds its last epoch.
        let sources = (logs.iter())
            .map(|l| {
                let first = l.epochs.iter().find(|e| e.flag <= 1).map(|e| e.time);
                let it = l.epochs.clone().into_iter().map(Ok);
                (l.header.marker_name.clone(), first, it)
            })
            .collect();
        let mut s = GroupEpochStream::new(sources, &nav, &DEFAULT_ORIGIN);
        let mut got = Vec::new();
        while let Some(g) = s
            .next_group()
            .unwrap_or_else(|e: std::convert::Infallible| match e {})
        {
            for i in s.take_finished() {
                let last = logs[i].epochs.last().unwrap().time;
                assert!(last.diff_s(&g.time) < 1e-3, "source {i} reported late");
                assert!(last.diff_s(&g.time) > -0.05, "source {i} reported early");
            }
            got.push(g);
        }
        assert_eq!(got, want);
        assert!(want.len() > 50, "{}", want.len());
        assert!(want.iter().any(|g| g.vehicles.len() == 3));
    }
}
