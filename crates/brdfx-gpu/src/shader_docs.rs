//! The generated folder `docs/shaders/`: every built-in model at its defaults as the function
//! `brdfx shader` prints, in every language (`<id>.wgsl`, `.glsl`, `.hlsl`, `.metal`), and as
//! a Disney `.brdf` file, with a `README.md` index. A test fails when the folder is stale;
//! regenerate it with `brdfx shader --all -o docs/shaders` or
//! `BRDFX_BLESS=1 cargo test -p brdfx-gpu shader_docs`.

use crate::brdf_export::export_brdf;
use crate::error::{GpuError, Result};
use crate::export::{Lang, model_function};
use brdfx_core::models::REGISTRY;
use std::path::Path;

/// Every file of the folder: `(file name, text)`.
pub fn files() -> Result<Vec<(String, String)>> {
    let mut files = Vec::new();
    let mut index = String::from(
        "# Generated shader code\n\n\
         Every brdfx model at its default parameters, as `brdfx shader MODEL --lang LANG` and\n\
         `brdfx export-brdf MODEL` print it: one self-contained function\n\
         `brdf_<id>(L, V, N, X, Y, p)` with a parameter struct, no entry point, for any shader\n\
         stage. Generated, do not edit: `brdfx shader --all -o docs/shaders` rewrites this folder\n\
         (a test fails when it is stale). Choices such as `f416`'s `join` are fixed at export\n\
         (`--set join=chebyshev`); the defaults are shown here.\n\n\
         | model | WGSL | GLSL (lines) | HLSL | MSL | Disney `.brdf` |\n\
         |---|---|---|---|---|---|\n",
    );
    for info in REGISTRY {
        let values = info.defaults();
        let mut glsl_lines = 0;
        for lang in Lang::ALL {
            let code = model_function(info.id, &values, false, lang)?;
            if lang == Lang::Glsl {
                glsl_lines = code.lines().count();
            }
            files.push((format!("{}.{}", info.id, lang.extension()), code));
        }
        files.push((format!("{}.brdf", info.id), export_brdf(info.id, &values)?));
        let id = info.id;
        index.push_str(&format!(
            "| `{id}` | [wgsl]({id}.wgsl) | [glsl]({id}.glsl) ({glsl_lines}) | [hlsl]({id}.hlsl) | [msl]({id}.metal) | [brdf]({id}.brdf) |\n"
        ));
    }
    files.push(("README.md".to_string(), index));
    Ok(files)
}

/// Writes [`files`] into `dir` (created if missing), each atomically
/// ([`brdfx_io::write_atomic`]); returns how many.
pub fn write(dir: &Path) -> Result<usize> {
    std::fs::create_dir_all(dir).map_err(|e| GpuError::Io {
        path: dir.display().to_string(),
        message: format!("cannot create the folder '{}': {e}", dir.display()),
    })?;
    let files = files()?;
    for (name, text) in &files {
        brdfx_io::write_atomic(&dir.join(name), text.as_bytes())?;
    }
    Ok(files.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed `docs/shaders/` equals the generator's output.
    #[test]
    fn shader_docs_are_up_to_date() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/shaders");
        if std::env::var("BRDFX_BLESS").is_ok_and(|v| v == "1") {
            write(&dir).unwrap();
        }
        let mut stale = Vec::new();
        for (name, text) in files().unwrap() {
            if std::fs::read_to_string(dir.join(&name)).ok().as_deref() != Some(text.as_str()) {
                stale.push(name);
            }
        }
        assert!(
            stale.is_empty(),
            "docs/shaders is stale ({}); regenerate with `brdfx shader --all -o docs/shaders` \
             or `BRDFX_BLESS=1 cargo test -p brdfx-gpu shader_docs`",
            stale.join(", ")
        );
    }
}
