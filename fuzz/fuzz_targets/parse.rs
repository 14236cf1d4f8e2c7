//! Fuzz target `parse`: the checks are in `src/parse.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::parse::run(data));
