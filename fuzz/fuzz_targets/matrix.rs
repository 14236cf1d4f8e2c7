//! Fuzz target `matrix`: the checks are in `src/matrix.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::matrix::run(data));
