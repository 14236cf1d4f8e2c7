//! Fuzz target `cli`: the checks are in `src/cli.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::cli::run(data));
