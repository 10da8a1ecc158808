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
