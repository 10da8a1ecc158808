use super::*;
use crate::context::test_context;
use crate::direction_pairs::random_pairs;
use crate::evaluator::tests::mismatches;
use brdfx_core::models::lookup;

fn testdata(name: &str) -> String {
    format!("{}/testdata/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn load(name: &str) -> Result<BrdfFile> {
    BrdfFile::load(testdata(name))
}

fn file_error(name: &str) -> BrdfFileError {
    match load(name) {
        Err(GpuError::BrdfFile(e)) => e,
        Err(other) => panic!("{name}: not a file error: {other}"),
        Ok(file) => match file.compile() {
            Err(e) => e,
            Ok(_) => panic!("{name} should fail"),
        },
    }
}

#[test]
fn reads_the_lambert_and_blinn_phong_files() {
    let lambert = load("lambert.brdf").unwrap();
    assert_eq!(
        lambert.params,
        vec![BrdfParam::Colour {
            name: "albedo".into(),
            default: [0.8, 0.6, 0.4]
        }]
    );
    assert!(lambert.warnings.is_empty() && lambert.is_func.is_none());
    let blinn = load("blinn_phong.brdf").unwrap();
    let names: Vec<&str> = blinn.params.iter().map(|p| p.name()).collect();
    assert_eq!(names, ["n", "normalised", "diffuse", "specular"]);
    assert_eq!(blinn.warnings.len(), 1, "{:?}", blinn.warnings);
    assert!(blinn.warnings[0].contains("unknown section 'notes'"));
    assert!(blinn.is_func.as_deref().unwrap().contains("sampleBRDF"));
    assert!(
        !blinn.shader.contains("preprocessor-looking"),
        "# lines are dropped"
    );
    assert_eq!(
        blinn.shader_lines[0], 19,
        "the first kept shader line is file line 19"
    );
    assert!(blinn.compile().is_ok());
    let mut values = blinn.defaults();
    values.set_text("normalised", "true").unwrap();
    values.set_text("diffuse", "2.5").unwrap();
    assert!(
        values.set_text("n", "20000").is_err(),
        "the file's range applies"
    );
}

#[test]
fn each_error_kind_names_the_file_the_line_and_the_reason() {
    let header = file_error("error_header.brdf");
    assert_eq!((header.kind, header.line), (BrdfErrorKind::Header, Some(1)));
    assert!(
        header.to_string().contains("error_header.brdf:1:"),
        "{header}"
    );

    let parameter = file_error("error_parameter.brdf");
    assert_eq!(
        (parameter.kind, parameter.line),
        (BrdfErrorKind::Parameter, Some(5))
    );
    assert!(
        parameter.message.contains("'oops' is not a number"),
        "{parameter}"
    );

    let glsl = file_error("error_glsl.brdf");
    assert_eq!(
        (glsl.kind, glsl.line),
        (BrdfErrorKind::Glsl, Some(12)),
        "{glsl}"
    );
    assert!(glsl.message.contains("undefined_variable"), "{glsl}");
    assert!(glsl.to_string().contains("error_glsl.brdf:12:"), "{glsl}");

    let nested = file_error("error_nested.brdf");
    assert_eq!(
        (nested.kind, nested.line),
        (BrdfErrorKind::Section, Some(4))
    );
    assert!(nested.message.contains("cannot nest"), "{nested}");

    let end = file_error("error_mismatched_end.brdf");
    assert_eq!((end.kind, end.line), (BrdfErrorKind::Section, Some(4)));
    assert!(end.message.contains("does not close"), "{end}");
}

#[test]
fn odd_input_gives_errors_not_panics() {
    for text in [
        "",
        "analytic",
        "analytic\n::begin shader\n",
        "analytic\n::end shader\n",
        "analytic\n::begin parameters\nfloat\n::end parameters\n",
        "analytic\n::begin parameters\nbool b true\n::end parameters\n",
        "analytic\n::begin parameters\nfloat 9x 0 1 0\n::end parameters\n",
        "analytic\n::begin parameters\nfloat x 2 1 0\n::end parameters\n",
        "analytic\n::begin parameters\ncolor c 1 1\n::end parameters\n",
        "analytic\n::begin parameters\nint i 1\n::end parameters\n",
        "analytic\n::begin parameters\nfloat x 0 1 0\nfloat x 0 1 0\n::end parameters\n",
        "analytic\n::begin shader\nvec3 brdf() { return vec3(0.0); }\n::end shader\n",
    ] {
        let result = BrdfFile::parse("odd.brdf", text).and_then(|file| file.compile().map(|_| ()));
        let err = result.expect_err(text);
        assert!(err.to_string().starts_with("odd.brdf"), "{err}");
    }
}

#[test]
fn files_run_on_the_gpu_like_built_in_models() {
    let Some(ctx) = test_context() else {
        return;
    };
    let pairs = random_pairs(20_000, 7);
    let lambert = load("lambert.brdf").unwrap();
    let values = lambert.evaluate(ctx, &lambert.defaults(), &pairs).unwrap();
    for (&(l, v), value) in pairs.iter().zip(values) {
        let want = if l.z > 0.0 && v.z > 0.0 && l.length() > 0.0 && v.length() > 0.0 {
            Vec3::new(0.8, 0.6, 0.4) / std::f32::consts::PI
        } else {
            Vec3::ZERO
        };
        assert!(
            (value - want).abs().max_element() < 1e-6,
            "{l} {v}: {value}"
        );
    }
    // blinn_phong.brdf with its normalisation off is brdfx's `blinn` model.
    let file = load("blinn_phong.brdf").unwrap();
    let gpu = file.evaluate(ctx, &file.defaults(), &pairs).unwrap();
    let blinn = lookup("blinn").unwrap();
    let mut values = blinn.defaults();
    values.set_text("diffuse", "0.1,0.2,0.3").unwrap();
    values.set_text("specular", "1").unwrap();
    let bad = mismatches(blinn, &values, &pairs, &gpu);
    assert!(bad.is_empty(), "{bad:?}");
    // The bool reaches the shader: normalised = 1 scales the lobe by (n + 8)/(8π).
    let mut on = file.defaults();
    on.set_text("normalised", "1").unwrap();
    let mirror = [(Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8))];
    let scaled = file.evaluate(ctx, &on, &mirror).unwrap()[0];
    let want = Vec3::new(0.1, 0.2, 0.3) / std::f32::consts::PI
        + Vec3::splat(128.0 / (8.0 * std::f32::consts::PI));
    assert!(
        ((scaled - want) / want).abs().max_element() < 1e-5,
        "{scaled} vs {want}"
    );
}

/// A file with `params` as its parameter lines and `body` as the body of `BRDF`.
fn brdf_text(params: &str, body: &str) -> String {
    format!(
        "analytic\n::begin parameters\n{params}::end parameters\n::begin shader\n\
         vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{{\n{body}\n}}\n::end shader\n"
    )
}

/// The error of a text that must be refused before or by naga, and the time it took.
fn refused(text: &str) -> (BrdfFileError, std::time::Duration) {
    let start = std::time::Instant::now();
    let err = BrdfFile::parse("hostile.brdf", text)
        .and_then(|file| file.compile().map(|_| ()))
        .expect_err("should be refused");
    (err, start.elapsed())
}

#[test]
fn files_that_read_no_parameter_or_leave_one_unused_run() {
    let constant = brdf_text("", "    return vec3(0.25);");
    let unused = brdf_text(
        "float unused 0 1 0.5\ncolor albedo 0.5 0.5 0.5\n",
        "    return vec3(0.25);",
    );
    let Some(ctx) = test_context() else {
        return;
    };
    let pairs = [(Vec3::new(0.3, 0.0, 0.9), Vec3::new(-0.2, 0.1, 0.9))];
    for text in [constant, unused] {
        let file = BrdfFile::parse("constant.brdf", &text).unwrap();
        let values = file
            .evaluate(ctx, &file.defaults(), &pairs)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(values, [Vec3::splat(0.25)]);
        let mut scene = brdfx_render::Scene::default_teapot();
        scene.set_size(32, 32).unwrap();
        let material = crate::RenderMaterial::File(&file, &file.defaults());
        let frame =
            crate::render_gpu_with(ctx, &scene, &material).unwrap_or_else(|e| panic!("{e}"));
        assert!(frame.pixels.iter().any(|p| p[0] > 0.0));
    }
}

#[test]
fn hostile_files_are_refused_quickly_on_one_line() {
    // 10 000 nested parentheses: refused before naga (whose front end recursed off the stack).
    let deep = format!(
        "    return vec3({}0.5{});",
        "(".repeat(10_000),
        ")".repeat(10_000)
    );
    let (err, took) = refused(&brdf_text("", &deep));
    assert!(err.message.contains("nest more than"), "{err}");
    assert_eq!(err.line, Some(7), "{err}");
    // 100 000 parameters: the uniform block is full long before, at the line that overflows.
    let many: String = (0..100_000)
        .map(|i| format!("float p{i} 0 1 0.5\n"))
        .collect();
    let (err, took_many) = refused(&brdf_text(&many, "    return vec3(p0);"));
    assert!(err.message.contains("uniform block"), "{err}");
    assert_eq!(err.line, Some(3 + 16_384), "{err}");
    // A duplicate after 16 000 parameters (the check is a hash set).
    let mut dup: String = (0..16_000)
        .map(|i| format!("float p{i} 0 1 0.5\n"))
        .collect();
    dup.push_str("float p7 0 1 0.5\n");
    let (err, took_dup) = refused(&brdf_text(&dup, "    return vec3(p0);"));
    assert!(
        err.message
            .contains("'p7' is declared twice (first at line 10)"),
        "{err}"
    );
    for (what, t) in [
        ("nesting", took),
        ("parameters", took_many),
        ("duplicate", took_dup),
    ] {
        assert!(t.as_secs_f64() < 5.0, "{what}: {t:?}");
    }
    assert!(!err.to_string().contains('\n'), "{err}");
}

/// 50 000 lines in one function (138 s in naga, which is quadratic per function) are refused
/// at once with the function's line; the same lines in 500 functions compile in linear time.
#[test]
fn long_shaders_are_bounded_per_function_and_compile_in_linear_time() {
    let line = |i: usize| format!("    x = x * 0.999 + {i}.0 * 1e-9;\n");
    let body: String = (0..50_000).map(line).collect();
    let text = brdf_text(
        "",
        &format!("    float x = 0.0;\n{body}    return vec3(x);"),
    );
    let (err, took) = refused(&text);
    assert_eq!(err.line, Some(6), "{err}");
    assert!(
        err.message.contains("split it into smaller functions"),
        "{err}"
    );
    assert!(took.as_secs_f64() < 5.0, "{took:?}");

    let mut functions = String::new();
    for f in 0..500 {
        let body: String = (0..100).map(|i| line(100 * f + i)).collect();
        functions.push_str(&format!(
            "float step{f}(float x)\n{{\n{body}    return x;\n}}\n"
        ));
    }
    let calls: String = (0..500).map(|f| format!("    x = step{f}(x);\n")).collect();
    let text = format!(
        "analytic\n::begin shader\n{functions}vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{{\n    float x = 0.0;\n{calls}    return vec3(x);\n}}\n::end shader\n"
    );
    let start = std::time::Instant::now();
    let file = BrdfFile::parse("long.brdf", &text).unwrap();
    file.compile().unwrap_or_else(|e| panic!("{e}"));
    let took = start.elapsed();
    eprintln!("51 000 shader lines in 501 functions parsed and compiled in {took:?}");
    assert!(took.as_secs_f64() < 20.0, "{took:?}");
}

#[cfg(unix)]
#[test]
fn a_device_is_refused_before_it_is_read() {
    let start = std::time::Instant::now();
    let err = BrdfFile::load("/dev/zero").expect_err("/dev/zero is no .brdf file");
    let message = err.to_string();
    assert!(message.contains("a device, not a file"), "{message}");
    assert!(!message.contains('\n') && start.elapsed().as_secs_f64() < 1.0);
}

#[test]
fn loading_a_directory_gives_one_line() {
    let dir = std::env::temp_dir();
    let err = BrdfFile::load(&dir).expect_err("a directory is no .brdf file");
    assert!(matches!(err, GpuError::Io { .. }), "{err:?}");
    let message = err.to_string();
    assert_eq!(
        message,
        format!(
            "cannot read .brdf file '{}': it is a directory, not a file",
            dir.display()
        )
    );
}

#[test]
fn a_file_over_the_cap_or_binary_is_refused_on_one_line() {
    let dir = std::env::temp_dir().join(format!("brdfx-gpu-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let large = dir.join("large.brdf");
    std::fs::File::create(&large)
        .and_then(|f| f.set_len(MAX_FILE_BYTES + 1))
        .unwrap();
    let binary = dir.join("binary.brdf");
    std::fs::write(&binary, b"analytic\n\0\x89PNG").unwrap();
    for (path, expected) in [
        (&large, "larger than 16 MiB"),
        (&binary, "line 2 is not UTF-8 text"),
    ] {
        let message = BrdfFile::load(path).expect_err("refused").to_string();
        assert!(
            message.contains(expected) && !message.contains('\n'),
            "{message}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn messages_name_the_users_problem_with_the_line() {
    let bom = format!("\u{feff}{}", brdf_text("", "    return vec3(0.1);"));
    assert!(BrdfFile::parse("bom.brdf", &bom).is_ok());

    let (err, _) = refused(&brdf_text("float k 0 1 5\n", "    return vec3(k);"));
    assert_eq!(
        (err.kind, err.line),
        (BrdfErrorKind::Parameter, Some(3)),
        "{err}"
    );
    assert!(err.message.contains("5 is outside [0, 1]"), "{err}");
    let (err, _) = refused(&brdf_text("color c 0.5 -1 0.5\n", "    return c;"));
    assert_eq!(err.line, Some(3), "{err}");

    let float = "analytic\n::begin shader\nfloat BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n    return 1.0;\n}\n::end shader\n";
    let (err, _) = refused(float);
    assert_eq!(
        (err.kind, err.line),
        (BrdfErrorKind::Glsl, Some(3)),
        "{err}"
    );
    assert!(err.message.contains("BRDF returns 'float'"), "{err}");

    let (err, _) = refused(&brdf_text(
        "",
        "    float d = dFdx(L.x);\n    return vec3(d);",
    ));
    assert_eq!(err.line, Some(7), "{err}");
    assert!(err.message.contains("'dFdx'"), "{err}");

    let (err, _) =
        refused("analytic\n::begin shader\nvec3 helper() { return vec3(0.0); }\n::end shader\n");
    assert!(err.message.contains("defines no vec3 BRDF("), "{err}");

    // A comment does not count, nor does a user variable of that name.
    let commented = brdf_text(
        "",
        "    // dFdx(L.x) would need a fragment shader\n    return vec3(0.1);",
    );
    assert!(
        BrdfFile::parse("ok.brdf", &commented)
            .unwrap()
            .compile()
            .is_ok()
    );
}

#[test]
fn unbounded_loops_are_reported() {
    for (body, line) in [
        ("    while (true) {}\n    return vec3(0.0);", 7),
        ("    for (;;) {}\n    return vec3(0.0);", 7),
        (
            "    float x = 0.0;\n    do { x += 1.0; } while (1);\n    return vec3(x);",
            8,
        ),
    ] {
        let file = BrdfFile::parse("loop.brdf", &brdf_text("", body)).unwrap();
        assert_eq!(file.warnings.len(), 1, "{body}: {:?}", file.warnings);
        let at = format!("loop.brdf:{line}:");
        assert!(file.warnings[0].starts_with(&at), "{:?}", file.warnings);
    }
    for body in [
        "    float x = 0.0;\n    for (int i = 0; i < 4; i++) { x += 1.0; }\n    return vec3(x);",
        "    float x = 0.0;\n    while (true) { x += 1.0; if (x > 3.0) { break; } }\n    return vec3(x);",
        "    float x = 0.0;\n    do { x += 1.0; } while (x < 3.0);\n    return vec3(x);",
    ] {
        let file = BrdfFile::parse("loop.brdf", &brdf_text("", body)).unwrap();
        assert!(file.warnings.is_empty(), "{body}: {:?}", file.warnings);
    }
}

#[test]
fn parsing_a_file_again_allocates_no_new_declarations() {
    let text = brdf_text(
        "float reparsed_k 0 1 0.5\ncolor reparsed_albedo 0.5 0.5 0.5\n",
        "    return reparsed_albedo * reparsed_k;",
    );
    let first = BrdfFile::parse("reparsed.brdf", &text).unwrap();
    let again = BrdfFile::parse("reparsed.brdf", &text).unwrap();
    assert!(std::ptr::eq(first.param_specs(), again.param_specs()));
    assert!(std::ptr::eq(first.id(), again.id()));
    assert_eq!(first.param_specs()[1].name, "reparsed_albedo");
}

#[test]
fn a_refused_file_interns_nothing() {
    let default_out_of_range = brdf_text(
        "float refused_k_range 0 1 5\n",
        "    return vec3(refused_k_range);",
    );
    let err = BrdfFile::parse("refused_stem_only.brdf", &default_out_of_range).unwrap_err();
    assert!(err.message.contains("parameter 'refused_k_range'"), "{err}");
    assert!(!crate::brdf_declarations::is_interned("refused_k_range"));
    let no_brdf_function = "analytic\n::begin parameters\nfloat refused_k_shader 0 1 0.5\n\
                            ::end parameters\n::begin shader\nfloat f() { return 1.0; }\n\
                            ::end shader\n";
    assert!(BrdfFile::parse("refused_stem_only.brdf", no_brdf_function).is_err());
    assert!(!crate::brdf_declarations::is_interned("refused_k_shader"));
    assert!(!crate::brdf_declarations::is_interned("refused_stem_only"));
}
