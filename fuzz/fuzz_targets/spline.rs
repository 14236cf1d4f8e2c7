//! Fuzz target `spline`: the checks are in `src/spline.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::spline::run(data));
