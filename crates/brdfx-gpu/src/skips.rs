//! Visible skips: a test that finds no GPU adapter, or an external tool it needs missing (e.g.
//! `glslangValidator`), passes when it is allowed to skip, and cargo would hide why. Each such
//! test records its skip ([`record_skipped_gpu_test`], [`tool_available`]); when the test
//! binary exits, after its `test result:` line, one line per cause on standard error says how
//! many of its tests skipped and why. Where [`crate::context::REQUIRE_GPU_ENV`] is set (CI sets
//! it, having installed lavapipe and the tools), neither skips: the test fails instead.

use std::collections::BTreeMap;
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once, PoisonError};

static SKIPPED_GPU: AtomicUsize = AtomicUsize::new(0);

/// Skips for a missing tool: its name → (the package that installs it, tests skipped).
static SKIPPED_TOOL: Mutex<BTreeMap<&'static str, (&'static str, usize)>> =
    Mutex::new(BTreeMap::new());

unsafe extern "C" {
    /// The C library's exit hook (C99 §7.20.4.2), part of every platform std links against.
    fn atexit(callback: extern "C" fn()) -> std::ffi::c_int;
}

extern "C" fn print_summary() {
    let require = crate::context::REQUIRE_GPU_ENV;
    // Written straight to the stream, not through the test harness's output capture.
    let mut err = std::io::stderr();
    let gpu = SKIPPED_GPU.load(Ordering::SeqCst);
    if gpu > 0 {
        let _ = writeln!(
            err,
            "brdfx: {gpu} GPU test(s) in this test binary SKIPPED: no GPU adapter found \
             (install Mesa's lavapipe, Debian package mesa-vulkan-drivers; set {require}=1 to make this a failure)"
        );
    }
    let tools = SKIPPED_TOOL.lock().unwrap_or_else(PoisonError::into_inner);
    for (tool, (package, count)) in tools.iter() {
        let _ = writeln!(
            err,
            "brdfx: {count} test(s) in this test binary SKIPPED: {tool} is not installed \
             (Debian package {package}; set {require}=1 to make this a failure)"
        );
    }
}

/// Arranges the summary line(s) at exit, once per process.
fn print_summary_at_exit() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // SAFETY: `print_summary` is a plain function that only reads an atomic and a mutex
        // and writes to standard error; registering it has no other effect.
        unsafe {
            atexit(print_summary);
        }
    });
}

/// Counts one GPU test as skipped, and arranges the summary line at exit.
pub fn record_skipped_gpu_test() {
    print_summary_at_exit();
    SKIPPED_GPU.fetch_add(1, Ordering::SeqCst);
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

/// Whether the command-line tool `tool` runs (`tool --version` succeeds).
fn tool_runs(tool: &str) -> bool {
    std::process::Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Whether the tool `tool` (installed by the Debian package `package`) is there, for a test
/// that needs it. A missing tool panics where [`crate::context::REQUIRE_GPU_ENV`] is set, and
/// is otherwise counted as a skip of the calling test (reported at exit).
pub fn tool_available(tool: &'static str, package: &'static str) -> bool {
    if tool_runs(tool) {
        return true;
    }
    assert!(
        !crate::context::gpu_required(),
        "{} is set but {tool} is not installed (Debian package {package})",
        crate::context::REQUIRE_GPU_ENV
    );
    print_summary_at_exit();
    SKIPPED_TOOL
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .entry(tool)
        .or_insert((package, 0))
        .1 += 1;
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_tool_does_not_run() {
        assert!(!tool_runs("brdfx-no-such-tool"));
    }
}
