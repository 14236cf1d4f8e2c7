//! Fuzz target `axis_angle`: the checks are in `src/axis_angle.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::axis_angle::run(data));
