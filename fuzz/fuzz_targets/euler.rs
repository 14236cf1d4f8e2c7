//! Fuzz target `euler`: the checks are in `src/euler.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::euler::run(data));
