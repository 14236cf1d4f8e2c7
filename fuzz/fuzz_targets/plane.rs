//! Fuzz target `plane`: the checks are in `src/plane.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::plane::run(data));
