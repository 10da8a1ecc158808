//! The minimum Rust the project states (the workspace's `rust-version`, and the README) is the
//! real one: the highest `rust-version` that any locked dependency declares. Only one
//! toolchain can be installed on the project's machines, so this reads the lock file's crates
//! instead of building with the older compiler.

use std::process::Command;

/// `(major, minor)` of a `rust-version` such as `1.87` or `1.88.0`.
fn major_minor(version: &str) -> (u32, u32) {
    let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
    (parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

/// The host's target triple, from `rustc -vV`.
fn host_triple() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let output = Command::new(rustc)
        .arg("-vV")
        .output()
        .expect("rustc -vV runs");
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|line| line.strip_prefix("host: "))
        .expect("rustc -vV names the host")
        .to_string()
}

/// Reads the crates built for this host only: a fresh machine has downloaded no others (such
/// as Android-only dependencies), and `--offline` cannot fetch them.
#[test]
fn stated_minimum_rust_is_the_locked_dependencies_highest() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let host = host_triple();
    let output = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--locked", "--offline"])
        .args(["--filter-platform", &host])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        output.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metadata: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let packages = metadata["packages"].as_array().unwrap();
    let ours = env!("CARGO_PKG_RUST_VERSION");
    assert!(!ours.is_empty(), "the workspace states no rust-version");
    let (needed, by) = packages
        .iter()
        .filter(|p| p["source"].is_string())
        .filter_map(|p| {
            let v = p["rust_version"].as_str()?;
            Some((major_minor(v), format!("{} {}", p["name"], p["version"])))
        })
        .max()
        .expect("some dependency states a rust-version");
    assert_eq!(
        major_minor(ours),
        needed,
        "Cargo.toml says rust-version {ours}, but {by} needs {}.{}",
        needed.0,
        needed.1
    );
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
    let stated = format!("Rust {}.{}", needed.0, needed.1);
    assert!(
        readme.contains(&stated),
        "README.md should state '{stated}'"
    );
}
