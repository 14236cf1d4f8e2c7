//! Fuzz target `quat`: the checks are in `src/quat.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::quat::run(data));
