//! `cargo fuzz run scene_toml`: [`brdfx_fuzz::targets::scene_toml`] under libFuzzer.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(problem) = brdfx_fuzz::targets::scene_toml(data) {
        panic!("{problem}");
    }
});
