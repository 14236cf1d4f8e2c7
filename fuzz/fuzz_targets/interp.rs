//! Fuzz target `interp`: the checks are in `src/interp.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::interp::run(data));
