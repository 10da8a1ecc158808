//! Visible skips: a GPU test that finds no adapter (and is allowed to skip, see
//! [`crate::context::REQUIRE_GPU_ENV`]) passes, and cargo would hide why. Each such test calls
//! [`record_skipped_gpu_test`]; when the test binary exits, after its `test result:` line, one
//! line on standard error says how many of its GPU tests skipped and why.

use std::io::Write;
use std::sync::Once;
use std::sync::atomic::{AtomicUsize, Ordering};

static SKIPPED: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" {
    /// The C library's exit hook (C99 §7.20.4.2), part of every platform std links against.
    fn atexit(callback: extern "C" fn()) -> std::ffi::c_int;
}

extern "C" fn print_summary() {
    let count = SKIPPED.load(Ordering::SeqCst);
    // Written straight to the stream, not through the test harness's output capture.
    let _ = writeln!(
        std::io::stderr(),
        "brdfx: {count} GPU test(s) in this test binary SKIPPED: no GPU adapter found \
         (install Mesa's lavapipe, Debian package mesa-vulkan-drivers; set {}=1 to make this a failure)",
        crate::context::REQUIRE_GPU_ENV
    );
}

/// Counts one GPU test as skipped, and arranges the summary line at exit.
pub fn record_skipped_gpu_test() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // SAFETY: `print_summary` is a plain function that only reads an atomic and writes to
        // standard error; registering it has no other effect.
        unsafe {
            atexit(print_summary);
        }
    });
    SKIPPED.fetch_add(1, Ordering::SeqCst);
}

/// Whether a GPU adapter exists, for a test outside this crate that needs one; a missing
/// adapter panics where [`crate::context::REQUIRE_GPU_ENV`] demands one (as
/// [`crate::context::gpu_required`] reads it). The caller records its skips.
pub fn adapter_available() -> bool {
    let available = matches!(crate::GpuContext::new(), Ok(Some(_)));
    assert!(
        available || !crate::context::gpu_required(),
        "{} is set but no GPU adapter was found",
        crate::context::REQUIRE_GPU_ENV
    );
    available
}
