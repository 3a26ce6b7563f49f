//! Integration tests: emulate.
