//! Fuzz target `rigid`: the checks are in `src/rigid.rs`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rot_fuzz::rigid::run(data));
