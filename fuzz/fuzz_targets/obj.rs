//! `cargo fuzz run obj`: [`brdfx_fuzz::targets::obj`] under libFuzzer.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(problem) = brdfx_fuzz::targets::obj(data) {
        panic!("{problem}");
    }
});
