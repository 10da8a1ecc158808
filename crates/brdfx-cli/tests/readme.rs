//! The README cannot go stale: every `brdfx …` line of its `sh` code blocks runs, as written,
//! against the binary built for these tests, in a scratch folder holding a copy of
//! `examples/` (so that outputs such as `out/teapot.png` land there). Lines that need a GPU
//! ([`needs_gpu`]) run where an adapter exists and are reported as skipped elsewhere, as the
//! GPU tests are. `cargo …` lines are the build and test commands themselves and are not re-run.

use std::path::{Path, PathBuf};
use std::process::Command;

const REPO: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// The `brdfx` command lines of the README's `sh` blocks, without the leading `brdfx`, with
/// their line numbers.
fn readme_commands(readme: &str) -> Vec<(usize, String)> {
    let mut in_sh = false;
    let mut commands = Vec::new();
    for (i, line) in readme.lines().enumerate() {
        let trimmed = line.trim();
        if let Some(info) = trimmed.strip_prefix("```") {
            in_sh = !in_sh && info.trim() == "sh";
            continue;
        }
        if in_sh && let Some(rest) = trimmed.strip_prefix("brdfx ") {
            let command = rest.split(" #").next().unwrap_or(rest).trim();
            commands.push((i + 1, command.to_string()));
        }
    }
    commands
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

fn scratch_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("brdfx-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    copy_dir(&Path::new(REPO).join("examples"), &dir.join("examples"));
    dir
}

/// Whether a command runs on the GPU: `--gpu`, a `.brdf` file evaluated or rendered (its
/// GLSL runs only there), or the explorer (its screenshots are drawn by egui's wgpu
/// renderer); writing a `.brdf` file (`export-brdf`) does not.
fn needs_gpu(args: &[&str]) -> bool {
    let runs_models = matches!(args.first(), Some(&"eval") | Some(&"render"));
    args.contains(&"--gpu")
        || args.first() == Some(&"explore")
        || (runs_models && args.iter().any(|a| a.ends_with(".brdf")))
}

#[test]
fn every_readme_command_runs_as_written() {
    let readme = std::fs::read_to_string(Path::new(REPO).join("README.md")).unwrap();
    let commands = readme_commands(&readme);
    assert!(commands.len() >= 10, "too few commands found: {commands:?}");
    let dir = scratch_dir();
    let gpu = brdfx_gpu::skips::adapter_available();
    for (line, command) in &commands {
        let args: Vec<&str> = command.split_whitespace().collect();
        if needs_gpu(&args) && !gpu {
            brdfx_gpu::skips::record_skipped_gpu_test();
            continue;
        }
        let output = Command::new(env!("CARGO_BIN_EXE_brdfx"))
            .args(&args)
            .current_dir(&dir)
            .output()
            .expect("the brdfx binary runs");
        assert!(
            output.status.success(),
            "README.md:{line}: `brdfx {command}` failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        assert!(
            !output.stdout.is_empty() || args.iter().any(|a| *a == "-o" || *a == "--out"),
            "README.md:{line}: `brdfx {command}` printed nothing and wrote no file"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gpu_commands_are_recognised() {
    assert!(needs_gpu(&["eval", "ggx", "--gpu"]));
    assert!(needs_gpu(&["eval", "examples/glossy.brdf"]));
    assert!(needs_gpu(&["render", "--model", "x.brdf", "-o", "a.png"]));
    assert!(!needs_gpu(&["export-brdf", "ggx", "-o", "out/ggx.brdf"]));
    assert!(!needs_gpu(&["eval", "f416"]));
    assert!(needs_gpu(&[
        "explore",
        "--screenshot",
        "polar",
        "-o",
        "p.png"
    ]));
}

#[test]
fn readme_blocks_are_found() {
    let text =
        "a\n```sh\nbrdfx eval f416   # a comment\ncargo test\n```\n```text\nbrdfx nope\n```\n";
    assert_eq!(readme_commands(text), vec![(3, "eval f416".to_string())]);
}

/// The Debian packages `.ci/run` installs (the words of its `apt-get install` command).
fn ci_packages(script: &str) -> Vec<String> {
    let Some(start) = script.find("apt-get install") else {
        return Vec::new();
    };
    let command = &script[start + "apt-get install".len()..];
    let end = command.find(">/dev/null").unwrap_or(command.len());
    command[..end]
        .split_whitespace()
        .filter(|w| !w.starts_with('-') && *w != "\\")
        .map(str::to_string)
        .collect()
}

#[test]
fn readme_names_every_package_ci_installs() {
    let script = std::fs::read_to_string(Path::new(REPO).join(".ci/run")).unwrap();
    let readme = std::fs::read_to_string(Path::new(REPO).join("README.md")).unwrap();
    let packages = ci_packages(&script);
    assert!(!packages.is_empty(), ".ci/run installs no package?");
    for package in packages {
        assert!(
            readme.contains(&package),
            "README.md does not mention the package {package} that .ci/run installs"
        );
    }
    assert_eq!(
        ci_packages("apt-get install -y -qq \\\n    a b-c >/dev/null\n"),
        ["a", "b-c"]
    );
}
