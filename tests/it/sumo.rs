//! Integration tests: sumo.
