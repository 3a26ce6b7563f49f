//! coopnav: lane-level GNSS by cooperation between connected vehicles.
//!
//! The pipeline (see the README and `DESIGN.md`): SUMO networks and traces are imported
//! ([`sumo`], [`map`]), a GNSS emulator turns trajectories into RINEX pseudo-range logs
//! ([`gnss`]), estimators read those logs and the map ([`estimate`]), results are written as
//! MCAP files ([`output`]) and scored against ground truth ([`score`]).
//!
//! The library does no I/O in its maths: readers and writers live at the edges of each module
//! and every stochastic stage takes an explicit seed.
#![deny(missing_docs)]

pub mod estimate;
pub mod frames;
pub mod gnss;
pub mod map;
pub mod output;
pub mod pipeline;
pub mod score;
pub mod sumo;
#[cfg(any(test, feature = "testkit"))]
pub mod testkit;
pub mod trajectory;
pub mod util;
