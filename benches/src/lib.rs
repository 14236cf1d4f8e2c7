//! Nothing: the benches are in `benches/rot.rs`; see `benches/README.md`.
