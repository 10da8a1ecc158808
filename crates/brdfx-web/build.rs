//! Links the page's module with a 32 MiB stack. A page has no threads, so naga's GLSL front
//! end, which recurses once per nesting level of a `.brdf` shader (at most 64, see
//! `brdfx_gpu::brdf_file::MAX_NESTING`) and runs on a 256 MiB thread on the desktop, runs on
//! the page's own stack; Rust's wasm32 default of 1 MiB is too small for it.

/// The stack of the wasm module, in bytes.
const WEB_STACK_BYTES: u32 = 32 << 20;

fn main() {
    if std::env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32") {
        println!("cargo:rustc-link-arg=-zstack-size={WEB_STACK_BYTES}");
    }
}
