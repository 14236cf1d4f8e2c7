//! Fuzz target `frames`: the checks are in `src/frames.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::frames::run(data));
