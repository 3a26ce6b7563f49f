//! Integration tests: estimate.
