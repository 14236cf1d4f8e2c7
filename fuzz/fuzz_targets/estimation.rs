//! Fuzz target `estimation`: the checks are in `src/estimation.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::estimation::run(data));
