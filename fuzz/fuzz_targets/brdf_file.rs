//! `cargo fuzz run brdf_file`: [`brdfx_fuzz::targets::brdf_file`] under libFuzzer.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(problem) = brdfx_fuzz::targets::brdf_file(data) {
        panic!("{problem}");
    }
});
