//! Fuzz target `batch`: the checks are in `src/batch.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::batch::run(data));
