//! Integration test modules, one per area.
pub mod common;
mod corpus;
mod emulate;
mod emulate_cli;
mod estimate;
mod gnss;
mod golden;
mod map;
mod output;
mod pipeline;
mod sumo;
