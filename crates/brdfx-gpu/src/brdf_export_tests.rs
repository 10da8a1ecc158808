use super::*;
use crate::brdf_file::{BrdfFile, BrdfParam};
use crate::context::test_context;
use crate::direction_pairs::random_pairs;
use crate::evaluator::tests::mismatches;
use crate::export::tests::{assert_glslang_compiles, option_sets};
use brdfx_core::models::REGISTRY;

#[test]
fn exported_files_read_back_and_evaluate_as_the_built_in_model() {
    let ctx = test_context();
    let pairs = random_pairs(20_000, 11);
    for info in REGISTRY {
        let mut values = info.defaults();
        for spec in info.params {
            if let ParamKind::Colour { .. } = spec.kind {
                values.set_text(spec.name, "0.25,0.5,0.75").unwrap();
            }
        }
        let text = export_brdf(info.id, &values).unwrap();
        let file =
            BrdfFile::parse(&format!("{}.brdf", info.id), &text).unwrap_or_else(|e| panic!("{e}"));
        assert!(file.warnings.is_empty());
        assert!(
            !text
                .lines()
                .skip(1)
                .any(|l| l.trim_start().starts_with('#') && l.contains("version")),
            "no preprocessor lines in the shader"
        );
        let names: Vec<&str> = file.params.iter().map(|p| p.name()).collect();
        let want: Vec<&str> = info
            .params
            .iter()
            .filter(|s| !matches!(s.kind, ParamKind::Choice { .. }))
            .map(|s| s.name)
            .collect();
        assert_eq!(names, want, "choices are fixed, never parameters");
        file.compile()
            .unwrap_or_else(|e| panic!("{e}\n{}", file.wrapped_glsl()));
        let Some(ctx) = ctx else {
            continue;
        };
        let gpu = file.evaluate(ctx, &file.defaults(), &pairs).unwrap();
        let bad = mismatches(info, &values, &pairs, &gpu);
        assert!(bad.is_empty(), "{}: {bad:?}", info.id);
    }
}

#[test]
fn export_keeps_non_default_values_fixes_choices_and_refuses_bad_ones() {
    let info = lookup("f416").unwrap();
    let mut values = info.defaults();
    values.set_text("n", "50").unwrap();
    values.set_text("join", "chebyshev").unwrap();
    let text = export_brdf("f416", &values).unwrap();
    assert!(text.contains("float n 1.0 10000.0 50.0\n"), "{text}");
    assert!(!text.contains("float join"), "{text}");
    assert!(
        text.contains("# Fixed at export: join = chebyshev"),
        "{text}"
    );
    assert!(
        text.contains("f416_x_merge_chebyshev(p.n)"),
        "the chosen rule's code"
    );
    assert!(text.contains("return brdf_f416(L, V, N, X, Y, F416Params(n, diffuse, specular));"));
    assert!(text.contains("# The paper's combined model: diffuse/pi + specular * f_416(N.H)"));
    let fab = lookup("fab").unwrap();
    let mut bad = fab.defaults();
    bad.set_text("a", "64").unwrap();
    assert!(export_brdf("fab", &bad).is_err());
    assert!(export_brdf("nope", &values).is_err());
}

/// The Explorer's wrapping (`docs/brdf-file-format.md`, "How brdfx runs a file") of a file: `#version 410`, uniforms grouped
/// floats, bools, colours, the shader block, and a `main` for `stage` calling `BRDF`.
fn explorer_like_glsl(file: &BrdfFile, stage: &str) -> String {
    let mut uniforms = String::new();
    for group in 0..3 {
        for p in &file.params {
            let (g, kind) = match p {
                BrdfParam::Float { .. } => (0, "float"),
                BrdfParam::Bool { .. } => (1, "bool"),
                BrdfParam::Colour { .. } => (2, "vec3"),
            };
            if g == group {
                uniforms.push_str(&format!("uniform {kind} {};\n", p.name()));
            }
        }
    }
    let call = "BRDF(normalize(vec3(1.0, 0.0, 1.0)), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0))";
    let main = if stage == "frag" {
        format!("out vec4 colour;\nvoid main() {{ colour = vec4({call}, 1.0); }}\n")
    } else {
        format!("void main() {{ gl_Position = vec4({call}, 1.0); }}\n")
    };
    format!("#version 410\n{uniforms}{}\n{main}", file.shader)
}

/// Disney's tool itself needs OpenGL; the closest check here is Khronos' reference compiler on
/// the Explorer's GLSL 4.10 wrapping, in both stages the Explorer splices BRDFs into, for
/// every model and every option of its choices.
#[test]
fn exported_files_compile_as_glsl_410_with_glslang() {
    let mut files = Vec::new();
    for info in REGISTRY {
        for (k, values) in option_sets(info).iter().enumerate() {
            let text = export_brdf(info.id, values).unwrap();
            let file = BrdfFile::parse(&format!("{}.brdf", info.id), &text).unwrap();
            for stage in ["vert", "frag"] {
                let name = format!("{}-{k}.{stage}", info.id);
                files.push((name, explorer_like_glsl(&file, stage)));
            }
        }
    }
    assert_glslang_compiles(&files);
}
