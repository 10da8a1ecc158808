//! Every model × language × stage compiles (naga; glslang, a counted skip where it is
//! missing), the exported function matches the CPU model on the GPU, and the GLSL stays short.

use super::*;
use crate::context::test_context;
use crate::direction_pairs::random_pairs;
use crate::evaluator::tests::{mismatches, parameter_sets};
use crate::evaluator::{EvalKernel, WORKGROUP_SIZE};
use crate::shaders::pack_slots;
use brdfx_core::ModelInfo;
use brdfx_core::models::REGISTRY;

/// Every option of every choice of a model, one set each (the code differs per option).
pub(crate) fn option_sets(info: &ModelInfo) -> Vec<ParamValues> {
    let mut sets = vec![info.defaults()];
    for spec in info.params {
        if let ParamKind::Choice { options } = spec.kind {
            for option in 0..options.len() {
                let mut set = info.defaults();
                set.set(spec.name, ParamValue::Choice(option)).unwrap();
                sets.push(set);
            }
        }
    }
    sets.retain(|set| info.instantiate(set).is_ok());
    sets
}

#[test]
fn every_model_and_language_exports_a_function_without_entry_point() {
    for info in REGISTRY {
        for lang in Lang::ALL {
            let code = model_function(info.id, &info.defaults(), false, lang)
                .unwrap_or_else(|e| panic!("{} {lang}: {e}", info.id));
            assert!(code.is_ascii());
            assert!(code.contains(&function_name(info.id)), "{code}");
            for banned in [
                "main",
                "#version",
                "@compute",
                "_e1",
                "local_",
                "ParamBlock",
            ] {
                assert!(
                    !code.contains(banned),
                    "{} {lang}: {banned}\n{code}",
                    info.id
                );
            }
        }
    }
}

#[test]
fn wgsl_and_glsl_modules_pass_naga_in_every_stage() {
    for info in REGISTRY {
        for values in option_sets(info) {
            for bake in [false, true] {
                for lang in [Lang::Wgsl, Lang::Glsl] {
                    for stage in Stage::ALL {
                        let options = ExportOptions {
                            lang,
                            bake,
                            module: Some(stage),
                            glsl_version: GlslVersion::Core450,
                        };
                        let code = shader_export(info.id, &values, &options).unwrap();
                        let what = format!("{} {lang} {stage:?} bake={bake}", info.id);
                        naga_check(&what, lang, stage, &code)
                            .unwrap_or_else(|e| panic!("{e}\n{code}"));
                    }
                }
            }
        }
    }
}

/// Compiles `files` (`(name with glslang's stage extension, source)`) in one
/// `glslangValidator` run and panics with its report on a failure. Where glslang-tools is not
/// installed the test skips, counted and reported at exit, or fails under
/// [`crate::context::REQUIRE_GPU_ENV`] ([`crate::skips::tool_available`]).
pub(crate) fn assert_glslang_compiles(files: &[(String, String)]) {
    if !crate::skips::tool_available("glslangValidator", "glslang-tools") {
        return;
    }
    let dir = std::env::temp_dir().join(format!(
        "brdfx-glslang-{}-{}",
        std::process::id(),
        files.first().map_or("none", |(name, _)| name.as_str())
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let paths: Vec<_> = files
        .iter()
        .map(|(name, source)| {
            let path = dir.join(name);
            std::fs::write(&path, source).unwrap();
            path
        })
        .collect();
    let out = std::process::Command::new("glslangValidator")
        .args(&paths)
        .output()
        .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

/// Khronos' reference compiler on every model (every option) × GLSL version × stage.
#[test]
fn glsl_compiles_with_glslang_in_every_version_and_stage() {
    let mut files = Vec::new();
    for info in REGISTRY {
        for (k, values) in option_sets(info).iter().enumerate() {
            for version in GlslVersion::ALL {
                for stage in Stage::ALL.into_iter().filter(|s| version.has(*s)) {
                    let options = ExportOptions {
                        lang: Lang::Glsl,
                        bake: k % 2 == 1,
                        module: Some(stage),
                        glsl_version: version,
                    };
                    let name = format!("{}-{k}-{version:?}.{}", info.id, stage.glslang_extension());
                    files.push((name, shader_export(info.id, values, &options).unwrap()));
                }
            }
        }
    }
    assert_glslang_compiles(&files);
}

/// The issue aimed at 60 lines; 5 go to `unit()` (`v * (1/|v|)`, glam's order), without which
/// lavapipe's `normalize` missed the CPU by up to 8e-4 relative at `n = 9000` near the mirror
/// direction.
#[test]
fn f416_glsl_fits_on_one_screen() {
    let info = lookup("f416").unwrap();
    for join in ["exact", "chebyshev"] {
        let mut values = info.defaults();
        values.set_text("join", join).unwrap();
        let glsl = model_function("f416", &values, false, Lang::Glsl).unwrap();
        let lines = glsl.lines().count();
        let limit = if join == "exact" { 65 } else { 90 };
        assert!(lines <= limit, "{join}: {lines} lines\n{glsl}");
    }
}

#[test]
fn modules_and_names() {
    assert_eq!("GLSL".parse::<Lang>(), Ok(Lang::Glsl));
    assert!("cuda".parse::<Lang>().is_err());
    let values = lookup("ggx").unwrap().defaults();
    assert!(model_function("nope", &values, false, Lang::Wgsl).is_err());
    let es_compute = ExportOptions {
        lang: Lang::Glsl,
        bake: false,
        module: Some(Stage::Compute),
        glsl_version: GlslVersion::Es300,
    };
    assert!(shader_export("ggx", &values, &es_compute).is_err());
    let hlsl = ExportOptions {
        lang: Lang::Hlsl,
        module: Some(Stage::Fragment),
        ..es_compute
    };
    let code = shader_export("ggx", &values, &hlsl).unwrap();
    assert!(
        code.contains("GgxParams p = { 0.2, 1.5, float3(0.0, 0.0, 0.0)"),
        "{code}"
    );
    assert!(code.contains("float4 brdfx_main() : SV_Target {"));
}

/// The exported WGSL function inside a compute kernel with the evaluator's bindings: the
/// parameters come from the uniform block (`ParamValues::to_floats`) into the model's struct,
/// the guards of `Brdf::f` (normalisation, horizon, non-finite and negative values) are the
/// harness's, as a caller's would be.
fn harness(model_id: &str, values: &ParamValues) -> String {
    let info = lookup(model_id).unwrap();
    let mut fields = Vec::new();
    let mut slot = 0usize;
    let read = |i: usize| format!("brdfx_params[{}][{}]", i / 4, i % 4);
    for spec in info.params {
        match spec.kind {
            ParamKind::Float { .. } => fields.push(read(slot)),
            ParamKind::Bool => fields.push(format!("{} != 0.0", read(slot))),
            ParamKind::Colour { .. } => fields.push(format!(
                "vec3<f32>({}, {}, {})",
                read(slot),
                read(slot + 1),
                read(slot + 2)
            )),
            ParamKind::Choice { .. } => {}
        }
        slot += spec.float_count();
    }
    format!(
        "{}\n\
         @group(0) @binding(0) var<uniform> brdfx_params: array<vec4<f32>, 16>;\n\
         @group(0) @binding(1) var<storage, read> brdfx_directions: array<vec4<f32>>;\n\
         @group(0) @binding(2) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\
         fn harness_finite(x: f32) -> bool {{\n\
         \x20   return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;\n\
         }}\n\
         fn harness_normalize(d: vec3<f32>) -> vec4<f32> {{\n\
         \x20   let rcp = 1.0 / sqrt(d.x * d.x + d.y * d.y + d.z * d.z);\n\
         \x20   if (harness_finite(rcp) && rcp > 0.0) {{\n\
         \x20       return vec4<f32>(d * rcp, 1.0);\n\
         \x20   }}\n\
         \x20   return vec4<f32>(0.0);\n\
         }}\n\
         @compute @workgroup_size({WORKGROUP_SIZE})\n\
         fn harness_main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {{\n\
         \x20   let i = gid.x + gid.y * groups.x * {WORKGROUP_SIZE}u;\n\
         \x20   if (i >= arrayLength(&brdfx_values)) {{\n\
         \x20       return;\n\
         \x20   }}\n\
         \x20   let l = harness_normalize(brdfx_directions[2u * i].xyz);\n\
         \x20   let v = harness_normalize(brdfx_directions[2u * i + 1u].xyz);\n\
         \x20   var value = vec3<f32>(0.0);\n\
         \x20   if (l.w != 0.0 && v.w != 0.0 && l.z > 0.0 && v.z > 0.0) {{\n\
         \x20       let p = {}({});\n\
         \x20       value = {}(l.xyz, v.xyz, vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), p);\n\
         \x20       if (!(harness_finite(value.x) && harness_finite(value.y) && harness_finite(value.z))) {{\n\
         \x20           value = vec3<f32>(0.0);\n\
         \x20       }}\n\
         \x20       value = max(value, vec3<f32>(0.0));\n\
         \x20   }}\n\
         \x20   brdfx_values[i] = vec4<f32>(value, 0.0);\n\
         }}\n",
        model_function(model_id, values, false, Lang::Wgsl).unwrap(),
        params_struct_name(model_id),
        fields.join(", "),
        function_name(model_id),
    )
}

fn check_parity(info: &ModelInfo) {
    let Some(ctx) = test_context() else {
        return;
    };
    let pairs = random_pairs(20_000, 0xe4 ^ info.id.len() as u64);
    for values in parameter_sets(info) {
        let source = harness(info.id, &values);
        crate::shaders::parse_wgsl(info.id, &source).unwrap_or_else(|e| panic!("{e}"));
        let kernel = EvalKernel::from_source(
            ctx,
            info.id,
            "harness_main",
            wgpu::ShaderSource::Wgsl(source.into()),
        )
        .unwrap();
        let block = pack_slots(&values.to_floats()).unwrap();
        let gpu = kernel
            .evaluate(ctx, bytemuck::cast_slice(&block), &pairs)
            .unwrap();
        let bad = mismatches(info, &values, &pairs, &gpu);
        assert!(
            bad.is_empty(),
            "{} with {:?}: {} mismatches, e.g.\n{}",
            info.id,
            values.values(),
            bad.len(),
            bad.iter()
                .rev()
                .take(6)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}

/// Parity of every third model, starting at `first`.
fn check_parity_of_every_third(first: usize) {
    for info in REGISTRY.iter().skip(first).step_by(3) {
        check_parity(info);
    }
}

/// Parity of the exported functions, split in three tests so that the harness can run them in
/// parallel.
#[test]
fn exported_functions_match_the_cpu_0() {
    check_parity_of_every_third(0);
}

#[test]
fn exported_functions_match_the_cpu_1() {
    check_parity_of_every_third(1);
}

#[test]
fn exported_functions_match_the_cpu_2() {
    check_parity_of_every_third(2);
}
