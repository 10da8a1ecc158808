//! `cargo fuzz run brdf_eval`: [`brdfx_fuzz::targets::brdf_eval`] under libFuzzer.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(problem) = brdfx_fuzz::targets::brdf_eval(data) {
        panic!("{problem}");
    }
});
