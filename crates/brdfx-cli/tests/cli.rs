//! The command line as a user meets it: exit codes, one-line errors, no panics.

use std::process::{Command, Output};

fn brdfx(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brdfx"))
        .args(args)
        .output()
        .expect("the brdfx binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Each command line fails with exit status 1 and a message containing its expected text,
/// never a panic.
fn assert_refused(cases: &[(&[&str], &str)]) {
    for (args, expected) in cases {
        let o = brdfx(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn eval_prints_the_lobe_value() {
    // At the mirror configuration N·H = 1, so the unnormalised lobe is exactly 1.
    let o = brdfx(&[
        "eval", "f416", "--set", "n=120", "--light", "30,0", "--view", "30,180",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    let values: Vec<f32> = text
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(values.len(), 3);
    assert!(values.iter().all(|v| (v - 1.0).abs() < 1e-5), "{text}");
}

#[test]
fn albedo_prints_csv_whose_lambert_values_match_the_reflectance() {
    let o = brdfx(&[
        "albedo",
        "lambert",
        "--set",
        "diffuse=0.2,0.4,0.8",
        "--theta",
        "0:80:40",
        "--strategy",
        "uniform",
        "--samples",
        "40000",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("theta_deg,albedo_r,albedo_g,albedo_b,stderr_r,stderr_g,stderr_b")
    );
    let rows: Vec<Vec<f32>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    for row in rows {
        for (channel, rho) in [0.2f32, 0.4, 0.8].into_iter().enumerate() {
            let (mean, error) = (row[1 + channel], row[4 + channel]);
            assert!(error > 0.0 && (mean - rho).abs() < 4.0 * error, "{row:?}");
        }
    }
}

#[test]
fn bad_input_gets_a_one_line_error() {
    let cases: &[(&[&str], &str)] = &[
        (&["eval", "nope"], "unknown model 'nope'"),
        (&["eval", "blinn", "--set", "n=0"], "parameter 'n'"),
        (&["eval", "blinn", "--set", "n=-3"], "parameter 'n'"),
        (&["eval", "blinn", "--set", "n=NaN"], "not a finite number"),
        (&["eval", "blinn", "--set", "n=1e9"], "outside"),
        (&["eval", "blinn", "--set", "q=1"], "has no parameter 'q'"),
        (&["eval", "blinn", "--set", "n"], "NAME=VALUE"),
        (&["eval", "blinn", "--light", "nan,0"], "finite"),
        (&["eval", "blinn", "--light", "10"], "THETA,PHI"),
        (
            &["eval", "fab", "--set", "a=16", "--set", "b=4"],
            "must exceed",
        ),
        (&["bench", "--n", "0"], "--n"),
        (&["albedo", "ggx", "--theta", "0:95:5"], "outside [0, 90]"),
        (&["albedo", "ggx", "--theta", "0:90:0"], "must be positive"),
        (&["albedo", "ggx", "--samples", "1"], "--samples"),
        (&["albedo", "ggx", "--phi", "1e9"], "outside [-360, 360]"),
        // Malformed command lines (clap's errors) exit with the same status as bad values.
        (&["eval", "blinn", "--no-such-flag"], "unexpected argument"),
        (&["no-such-command"], "unrecognized subcommand"),
    ];
    assert_refused(cases);
}

#[test]
fn help_and_version_succeed_on_standard_output() {
    for args in [&["--help"][..], &["--version"], &["eval", "--help"]] {
        let o = brdfx(args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        assert!(!o.stdout.is_empty() && o.stderr.is_empty(), "{args:?}");
    }
}

#[test]
fn below_the_horizon_is_zero_with_a_note() {
    let o = brdfx(&["eval", "ggx", "--light", "100,0"]);
    assert!(o.status.success());
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).trim(),
        "0.000000000 0.000000000 0.000000000"
    );
    assert!(stderr(&o).contains("horizon"));
}

#[test]
fn models_lists_every_model_and_json_parses() {
    let o = brdfx(&["models", "--json"]);
    assert!(o.status.success());
    let list: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ids: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["id"].as_str().unwrap())
        .collect();
    for id in [
        "f416",
        "blinn",
        "f16",
        "ward_aniso",
        "beard_maxwell",
        "oren_nayar",
    ] {
        assert!(ids.contains(&id), "{id}");
    }
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "paper",
        "models",
        "eval",
        "sample",
        "bench",
        "render",
        "converge",
        "shader",
        "export-brdf",
        "tabulate",
        "fit",
    ] {
        let o = brdfx(&[sub, "--help"]);
        assert!(o.status.success(), "{sub}");
        assert!(
            String::from_utf8_lossy(&o.stdout).contains("Usage"),
            "{sub}"
        );
    }
}

#[test]
fn paper_writes_the_fixed_file_names() {
    let dir = std::env::temp_dir().join(format!("brdfx-cli-paper-{}", std::process::id()));
    let o = brdfx(&["paper", "--no-timing", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for name in [
        "fig2.png",
        "fig5.csv",
        "fig6.csv",
        "fig7.csv",
        "fig8.svg",
        "report.md",
        "summary.json",
    ] {
        let meta = std::fs::metadata(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(meta.len() > 0, "{name} is empty");
    }
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    let x_star = summary["merge_x_star"].as_f64().unwrap();
    assert!((x_star - 0.330_07).abs() < 1e-4, "{x_star}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn shader_prints_code_in_each_language() {
    for (lang, marker) in [
        ("wgsl", "fn brdf_f416(L: vec3<f32>"),
        (
            "glsl",
            "vec3 brdf_f416(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, F416Params p)",
        ),
        ("hlsl", "float3 brdf_f416(float3 L"),
        ("msl", "float3 brdf_f416(float3 L"),
    ] {
        let o = brdfx(&["shader", "f416", "--lang", lang]);
        assert!(o.status.success(), "{lang}: {}", stderr(&o));
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(text.contains(marker), "{lang}: {text}");
        assert!(!text.contains("main"), "{lang}: no entry point");
    }
    let o = brdfx(&[
        "shader", "f416", "--lang", "glsl", "--set", "n=80", "--bake",
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success()
            && text.contains("vec3 brdf_f416(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {"),
        "{text}"
    );
    assert!(
        text.contains("80.0") && !text.contains("F416Params"),
        "{text}"
    );
    let o = brdfx(&[
        "shader",
        "ggx",
        "--lang",
        "glsl",
        "--stage",
        "vertex",
        "--glsl-version",
        "300es",
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.starts_with("#version 300 es"),
        "{text}"
    );
    assert!(text.contains("gl_Position = vec4(brdf_ggx("), "{text}");
    let o = brdfx(&["shader", "nope"]);
    assert!(!o.status.success() && stderr(&o).contains("unknown model"));
    let o = brdfx(&["shader", "f416", "--set", "join=nope"]);
    assert!(!o.status.success() && !stderr(&o).is_empty());
}

/// Whether GPU commands can run here; panics where CI demands a GPU and none exists.
fn gpu_available() -> bool {
    let available = brdfx_gpu::skips::adapter_available();
    if !available {
        brdfx_gpu::skips::record_skipped_gpu_test();
    }
    available
}

#[test]
fn exported_brdf_file_evaluates_like_the_builtin_model() {
    let path = std::env::temp_dir().join(format!("brdfx-cli-{}.brdf", std::process::id()));
    let o = brdfx(&[
        "export-brdf",
        "blinn",
        "--set",
        "n=50",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    if gpu_available() {
        let dirs = ["--light", "30,0", "--view", "20,180"];
        let file = brdfx(&[&["eval", path.to_str().unwrap(), "--json"][..], &dirs].concat());
        let builtin = brdfx(&[&["eval", "blinn", "--set", "n=50", "--json"][..], &dirs].concat());
        assert!(file.status.success(), "{}", stderr(&file));
        let f = |o: &Output| -> f64 {
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            v["f"][0].as_f64().unwrap()
        };
        assert!(
            (f(&file) - f(&builtin)).abs() < 1e-4 * f(&builtin),
            "{} vs {}",
            f(&file),
            f(&builtin)
        );
    }
    let bad = std::env::temp_dir().join(format!("brdfx-cli-bad-{}.brdf", std::process::id()));
    std::fs::write(
        &bad,
        "analytic\n::begin parameters\nfloat n 1 x\n::end parameters\n",
    )
    .unwrap();
    let o = brdfx(&["eval", bad.to_str().unwrap()]);
    let err = stderr(&o);
    assert!(
        !o.status.success() && err.contains(":3:") && !err.contains("panicked"),
        "{err}"
    );
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&bad).ok();
}

#[test]
fn render_writes_images_and_refuses_bad_sizes() {
    let dir = std::env::temp_dir().join(format!("brdfx-cli-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The scene of the README, written as a user would.
    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        r#"
[camera]
position = [0.0, 0.0, 5.0]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y_degrees = 30.0
width = 64
height = 48

[[light]]
kind = "point"
position = [2.0, 3.0, 4.0]
intensity = [10.0, 10.0, 10.0]

[object]
mesh = "sphere"

[material]
diffuse = [0.5, 0.5, 0.5]
specular_model = "f416"
specular = [1.0, 1.0, 1.0]
params = { n = 120.0 }
"#,
    )
    .unwrap();
    let png = dir.join("sphere.png");
    let o = brdfx(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let image = std::fs::read(&png).unwrap();
    assert_eq!(&image[1..4], b"PNG");
    let exr = dir.join("teapot.exr");
    let o = brdfx(&[
        "render",
        "--size",
        "40x30",
        "--model",
        "ggx",
        "-o",
        exr.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (args, expected) in [
        (&["render", "--size", "0x10"][..], "empty"),
        (&["render", "--size", "100000x100000"][..], "16384"),
        (&["render", "--size", "abc"][..], "size"),
        (&["render", "--spp", "0"][..], "samples_per_pixel"),
        (&["render", "--sampling", "both"][..], "brdf, light or mis"),
        (&["render", "--seed", "-1"][..], "--seed"),
        (&["converge", "--max-spp", "0"][..], "--max-spp"),
        (&["converge", "--size", "0"][..], "empty"),
        (&["render", "--model", "nope"][..], "unknown model"),
        (&["render", "--set", "n=-1"][..], "'n'"),
        (&["render", "/nonexistent/scene.toml"][..], "scene.toml"),
        (
            &["render", "--mesh", "/nonexistent/mesh.obj"][..],
            "mesh.obj",
        ),
    ] {
        let o = brdfx(args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(err.to_lowercase().contains(expected), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A successful GPU command on a headless machine prints no `error:` line (libwayland's
/// "XDG_RUNTIME_DIR is invalid or not set", reached through Mesa's device-selection layer).
#[test]
fn gpu_commands_on_a_headless_machine_print_no_error_line() {
    if !gpu_available() {
        return;
    }
    let o = Command::new(env!("CARGO_BIN_EXE_brdfx"))
        .args(["eval", "ggx", "--gpu"])
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(!err.lines().any(|l| l.contains("error:")), "{err}");
}

/// A scene file with `body` in a fresh folder, and the folder.
fn scene_file(name: &str, body: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = tempfile_dir(name);
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, body).unwrap();
    (dir, path)
}

/// Runs brdfx, expects failure with one line on stderr that contains `expected`.
fn refused(args: &[&str], expected: &str) {
    let o = brdfx(args);
    let err = stderr(&o);
    assert!(!o.status.success(), "{args:?} succeeded");
    assert!(err.contains(expected), "{args:?}: {err}");
    // One line of ours (clap adds its pointer to --help after its own errors).
    let lines = err
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with("For more information"))
        .count();
    assert_eq!(lines, 1, "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn hostile_scenes_are_refused_in_user_terms() {
    let cases = [
        (
            "power",
            "[[light]]\nintensity = [3e38, 3e38, 3e38]\n",
            "light[0].intensity",
        ),
        (
            "fov",
            "[camera]\nfov_y_degrees = 1e-30\n",
            "camera.fov_y_degrees",
        ),
        ("far", "[camera]\nposition = [1e30, 0.0, 0.0]\n", "beyond"),
        (
            "four",
            "[camera]\nposition = [0.0, 1.0, 5.0, 7.0]\n",
            "four.toml:2:",
        ),
        ("bom", "\u{feff}[camera]\nwidth = 0\n", "at least 1"),
    ];
    for (name, body, expected) in cases {
        let (dir, path) = scene_file(name, body);
        let out = dir.join("x.png");
        refused(
            &[
                "render",
                path.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ],
            expected,
        );
        assert!(!out.exists(), "{name}");
        std::fs::remove_dir_all(&dir).ok();
    }
    refused(&["render", "/dev/zero"], "a device, not a file");
    refused(&["eval", "blinn", "--light", "1e9,0"], "outside [0, 180]");
    refused(
        &["eval", "ggx", "--set", "diffuse=2"],
        "grey value 2 is outside",
    );
}

#[test]
fn outputs_are_checked_before_rendering_and_never_truncated() {
    let (dir, _) = scene_file("output", "");
    let missing = dir.join("not-yet");
    let jpg = missing.join("x.jpg");
    refused(&["render", "-o", jpg.to_str().unwrap()], ".png");
    assert!(
        !missing.exists(),
        "no folder is created for a refused output"
    );
    // An existing image survives a render that fails before writing.
    let png = dir.join("keep.png");
    std::fs::write(&png, b"old").unwrap();
    refused(
        &["render", "--spp", "0", "-o", png.to_str().unwrap()],
        "samples_per_pixel",
    );
    assert_eq!(std::fs::read(&png).unwrap(), b"old");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn meshes_of_any_scale_and_shape_render() {
    let (dir, _) = scene_file("meshes", "");
    let image = dir.join("picture.obj");
    std::fs::write(&image, b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR").unwrap();
    refused(
        &["render", "--mesh", image.to_str().unwrap()],
        "looks like a PNG image",
    );
    for (name, scale) in [("huge", "5e9"), ("tiny", "1e-12")] {
        let obj = dir.join(format!("{name}.obj"));
        std::fs::write(
            &obj,
            format!(
                "v 0 0 0\nv {scale} 0 0\nv {scale} {scale} 0\nv 0 {scale} 0\nf 1 2 3 4\nf 1 2\n"
            ),
        )
        .unwrap();
        let out = dir.join(format!("{name}.pfm"));
        let o = brdfx(&[
            "render",
            "--mesh",
            obj.to_str().unwrap(),
            "--size",
            "16x16",
            "-o",
            out.to_str().unwrap(),
        ]);
        let err = stderr(&o);
        assert!(o.status.success(), "{name}: {err}");
        assert!(
            err.contains("skipped 1 point(s), line(s) or face(s)"),
            "{name}: {err}"
        );
        assert!(out.exists(), "{name}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `brdfx sample`'s CSV rows, parsed.
fn sample_rows(args: &[&str]) -> Vec<Vec<f64>> {
    let o = brdfx(&[&["sample"][..], args].concat());
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("theta_deg,phi_deg,pdf,weight_r,weight_g,weight_b")
    );
    lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn sample_prints_csv_rows_that_agree_with_eval_pdf() {
    // Lambert: every draw is kept, pdf = cos θ/π, weight = the albedo.
    let rows = sample_rows(&["lambert", "--view", "30,0", "-n", "50", "--seed", "3"]);
    assert_eq!(rows.len(), 50);
    for row in &rows {
        assert_eq!(row.len(), 6);
        let want = row[0].to_radians().cos() / std::f64::consts::PI;
        assert!((row[2] - want).abs() < 1e-5, "{row:?}");
        assert!(row[3..].iter().all(|w| (w - 0.8).abs() < 1e-4), "{row:?}");
    }
    // Deterministic for a seed, different for another.
    let again = sample_rows(&["lambert", "--view", "30,0", "-n", "50", "--seed", "3"]);
    assert_eq!(rows, again);
    assert_ne!(
        rows,
        sample_rows(&["lambert", "--view", "30,0", "-n", "50", "--seed", "4"])
    );
    // f416: eval --pdf at a sampled direction gives the sampled pdf.
    let rows = sample_rows(&["f416", "--set", "n=60", "--view", "40,180", "-n", "5"]);
    assert!(!rows.is_empty());
    for row in rows {
        let light = format!("{},{}", row[0], row[1]);
        let o = brdfx(&[
            "eval", "f416", "--set", "n=60", "--view", "40,180", "--light", &light, "--pdf",
            "--json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let pdf = json["pdf"].as_f64().unwrap();
        assert!((pdf - row[2]).abs() <= 1e-3 * row[2], "{pdf} vs {row:?}");
    }
}

#[test]
fn sample_refuses_bad_input_in_one_line() {
    let cases: &[(&[&str], &str)] = &[
        (&["sample", "nope"], "unknown model"),
        (&["sample", "ggx", "--view", "95,0"], "below the horizon"),
        (&["sample", "ggx", "-n", "0"], "--samples"),
        (&["sample", "ggx", "-n", "1e3"], "--samples"),
        (&["sample", "ggx", "--set", "alpha=7"], "alpha"),
        (
            &["eval", "examples/glossy.brdf", "--pdf"],
            "--pdf needs a built-in model",
        ),
    ];
    assert_refused(cases);
}

#[test]
fn merl_files_are_written_evaluated_fitted_and_refused() {
    let dir = std::env::temp_dir().join(format!("brdfx-cli-merl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("blinn.binary");
    let path = file.to_str().unwrap();
    let o = brdfx(&[
        "tabulate",
        "blinn",
        "--set",
        "n=60",
        "--set",
        "diffuse=0.2",
        "-o",
        path,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::metadata(&file).unwrap().len(), 34_992_012);

    // At the mirror configuration the table holds 0.2/π + 1 (N·H = 1 at the θh bin centre
    // 0.0028°, where (N·H)^60 = 1 − 7e-8).
    let o = brdfx(&["eval", path, "--light", "30,0", "--view", "30,180"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    let expected = 0.2 / std::f32::consts::PI + 1.0;
    for value in text.split_whitespace() {
        let value: f32 = value.parse().unwrap();
        assert!((value - expected).abs() < 1e-4, "{text}");
    }

    let toml = dir.join("fit.toml");
    let o = brdfx(&[
        "fit",
        "blinn",
        path,
        "--grid",
        "12x24",
        "--starts",
        "1",
        "--set",
        "specular=1",
        "-o",
        toml.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("--set n=") && out.contains("error ngan"),
        "{out}"
    );
    let written = std::fs::read_to_string(&toml).unwrap();
    assert!(
        written.contains("model = \"blinn\"") && written.contains("[errors]"),
        "{written}"
    );

    // At the table's own bins (a coarse stride): the output names the points.
    let o = brdfx(&[
        "fit",
        "blinn",
        path,
        "--grid",
        "bins:15x45",
        "--starts",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("on the MERL bins (θd 1 in 15, φd 1 in 45)") && out.contains("--set n="),
        "{out}"
    );

    // A grey specular: one value in all three channels; a tie of a colour is refused.
    let o = brdfx(&[
        "fit", "blinn", path, "--grid", "8x16", "--starts", "1", "--grey", "specular",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let specular = out
        .split_whitespace()
        .find_map(|a| a.strip_prefix("specular="))
        .unwrap_or_else(|| panic!("{out}"));
    let channels: Vec<&str> = specular.split(',').collect();
    assert!(channels.iter().all(|c| *c == channels[0]), "{out}");
    refused(
        &["fit", "blinn", path, "--tie", "n=specular"],
        "'specular' is not a free float parameter",
    );

    // `fit --all` on a coarse grid, one start, into `out`.
    let fit_all = |inputs: &[&str], out: &std::path::Path| {
        let mut args = vec!["fit", "--all"];
        args.extend(inputs);
        args.extend([
            "--grid",
            "8x16",
            "--starts",
            "1",
            "--out",
            out.to_str().unwrap(),
        ]);
        brdfx(&args)
    };
    let all = dir.join("all");
    let o = fit_all(&[path], &all);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(all.join("fits.csv")).unwrap();
    assert!(csv.starts_with("material,model,rank,ngan"), "{csv}");
    assert!(
        csv.lines().next().unwrap().ends_with(",at_bounds,values"),
        "{csv}"
    );
    assert!(csv.lines().any(|l| l.starts_with("blinn,blinn,")), "{csv}");
    assert!(
        std::fs::read_to_string(all.join("fits.md"))
            .unwrap()
            .contains("| model | mean rank")
    );

    // A bad file among good ones is named and skipped; the table keeps the good ones, and the
    // exit status says the table is incomplete.
    let truncated = dir.join("truncated.binary");
    std::fs::write(&truncated, &std::fs::read(path).unwrap()[..1000]).unwrap();
    let partial = dir.join("partial");
    let o = fit_all(&[truncated.to_str().unwrap(), path], &partial);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("skipped") && err.contains("truncated.binary") && err.contains("1 of 2"),
        "{err}"
    );
    let csv = std::fs::read_to_string(partial.join("fits.csv")).unwrap();
    assert!(csv.lines().any(|l| l.starts_with("blinn,blinn,")), "{csv}");
    assert!(!csv.contains("truncated"), "{csv}");

    let image = dir.join("measured.png");
    let o = brdfx(&[
        "render",
        "--model",
        path,
        "--size",
        "32x32",
        "-o",
        image.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::metadata(&image).unwrap().len() > 0);

    let truncated = dir.join("short.binary");
    std::fs::write(&truncated, vec![0u8; 1000]).unwrap();
    let short = truncated.to_str().unwrap();
    refused(&["eval", short], "not a MERL file");
    refused(&["fit", "ggx", short], "not a MERL file");
    refused(
        &["tabulate", "ggx", "-o", dir.join("x.bin").to_str().unwrap()],
        "must end in .binary",
    );
    refused(
        &["fit", "ggx", path, "--metric", "l3"],
        "unknown metric 'l3'",
    );
    refused(&["fit", "ggx", path, "--grid", "0x5"], "θ cells");
    refused(&["fit", "ggx", path, "--grid", "bins:2x5"], "must be odd");
    refused(&["fit", "ggx"], "MODEL DATA.binary");
    refused(
        &[
            "render",
            "--model",
            path,
            "--set",
            "n=3",
            "-o",
            image.to_str().unwrap(),
        ],
        "no parameters",
    );
    if gpu_available() {
        let on_gpu = dir.join("measured-gpu.png");
        let o = brdfx(&[
            "render",
            "--model",
            path,
            "--gpu",
            "--size",
            "32x32",
            "-o",
            on_gpu.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(std::fs::metadata(&on_gpu).unwrap().len() > 0);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `-o FILE` in a folder that does not exist yet: every command makes the folder (one helper,
/// `output::create_parent`, for all of them) and writes the file.
#[test]
fn every_output_file_may_be_in_a_new_folder() {
    let dir = tempfile_dir("new-folders");
    let commands: [(&[&str], &str); 4] = [
        (
            &["albedo", "lambert", "--theta", "0:0:1", "--samples", "8"],
            "albedo.csv",
        ),
        (&["shader", "f416", "--lang", "glsl"], "f416.glsl"),
        (&["export-brdf", "ggx"], "ggx.brdf"),
        (&["render", "--size", "8x8", "--spp", "1"], "teapot.png"),
    ];
    for (k, (args, name)) in commands.iter().enumerate() {
        let output = dir.join(format!("new-{k}/deeper")).join(name);
        let o = brdfx(&[*args, &["-o", output.to_str().unwrap()][..]].concat());
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        assert!(
            std::fs::metadata(&output).unwrap().len() > 0,
            "{args:?} wrote nothing"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A fresh folder for one test, named after it and this process.
fn tempfile_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("brdfx-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `brdfx ARGS` with standard output into a pipe, reads its first line and closes the
/// pipe (as `brdfx ARGS | head -1` does); the program must then end by itself, within a
/// minute, with status 0 and no panic.
fn assert_quiet_on_a_closed_pipe(args: &[&str]) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_brdfx"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the brdfx binary runs");
    let mut first = String::new();
    let mut reader = std::io::BufReader::new(child.stdout.take().unwrap());
    reader.read_line(&mut first).unwrap();
    assert!(!first.is_empty(), "{args:?} printed nothing");
    drop(reader);
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > std::time::Duration::from_secs(60) {
            child.kill().ok();
            panic!("{args:?} went on for a minute after its pipe closed");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
    assert_eq!(status.code(), Some(0), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn explore_bench_ends_quietly_on_a_closed_pipe() {
    // The first line is the header; the pipe is closed before the plots' timings, whose
    // line then finds it closed (the window's frame timings never start).
    assert_quiet_on_a_closed_pipe(&["explore", "--bench"]);
}

#[test]
fn commands_that_print_a_lot_end_quietly_on_a_closed_pipe() {
    assert_quiet_on_a_closed_pipe(&["sample", "f416", "-n", "100000000"]);
    assert_quiet_on_a_closed_pipe(&[
        "albedo",
        "lambert",
        "--theta",
        "0:90:0.01",
        "--samples",
        "4",
    ]);
}
