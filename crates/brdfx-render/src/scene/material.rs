//! The scene's material: a model of the registry with its parameter values.

use super::SceneError;
use brdfx_core::{Brdf, ModelInfo, ParamValue, ParamValues};
use std::collections::BTreeMap;

/// The surface: a reflectance model from the registry with its parameter values.
#[derive(Clone, Debug)]
pub struct Material {
    model: &'static ModelInfo,
    values: ParamValues,
    /// The parameters set explicitly, by name, as text (kept across a change of model).
    explicit: BTreeMap<String, String>,
}

impl Material {
    /// The model at its defaults.
    pub fn new(model: &'static ModelInfo) -> Self {
        Self {
            model,
            values: model.defaults(),
            explicit: BTreeMap::new(),
        }
    }

    pub fn model(&self) -> &'static ModelInfo {
        self.model
    }

    /// The validated parameter values.
    pub fn values(&self) -> &ParamValues {
        &self.values
    }

    /// Sets a parameter from text (`"120"`, `"0.5,0.5,0.5"`, `"true"`, an option name).
    pub fn set_param(&mut self, name: &str, text: &str) -> Result<(), SceneError> {
        self.values
            .set_text(name, text)
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))?;
        self.explicit.insert(name.to_string(), text.to_string());
        Ok(())
    }

    /// Sets a colour parameter if the model declares it (`diffuse`, `specular`); ignored
    /// otherwise (e.g. `specular` on Lambert).
    pub fn set_colour_if_present(&mut self, name: &str, rgb: [f32; 3]) -> Result<(), SceneError> {
        if !self.values.has(name) {
            return Ok(());
        }
        self.values
            .set(name, ParamValue::Colour(rgb))
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))?;
        self.explicit.insert(
            name.to_string(),
            format!("{},{},{}", rgb[0], rgb[1], rgb[2]),
        );
        Ok(())
    }

    /// Switches to another model, keeping the explicitly set parameters the new model also
    /// has and accepts; the others are dropped (`n` means nothing to Lambert, and `n = 120`
    /// is out of Beard–Maxwell's range).
    pub fn set_model(&mut self, model: &'static ModelInfo) {
        let explicit = std::mem::take(&mut self.explicit);
        *self = Material::new(model);
        for (name, text) in explicit {
            if self.values.has(&name) {
                // A value the new model refuses is dropped, as documented.
                let _ = self.set_param(&name, &text);
            }
        }
    }

    /// Builds the model.
    pub fn build(&self) -> Result<Box<dyn Brdf>, SceneError> {
        self.model
            .instantiate(&self.values)
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))
    }
}

impl PartialEq for Material {
    /// Same model id and same values.
    fn eq(&self, other: &Self) -> bool {
        self.model.id == other.model.id && self.values == other.values
    }
}
