//! Model parameters: their declarations (name, kind, range, default) and validated values.
//!
//! One declaration serves every front end: the CLI's `--set name=value`, scene files, the GPU
//! uniform layout and the Disney `.brdf` export all read [`ParamSpec`].
//!
//! A float or colour parameter has two ranges, both in its one declaration: the **slider
//! range** in [`ParamKind`] (what the explorer's sliders, the `.brdf` export and the parameter
//! sweeps show: the values a person usually wants) and the **admissible range**
//! ([`ParamSpec::admissible`], set with [`ParamSpec::admitting`]; the slider range where not
//! set): every value for which the model is defined and finite, which is what
//! [`ParamSpec::validate`] accepts and what a fit (`brdfx-fit`) explores. Measured materials
//! need the second: an unnormalised lobe's peak `specular` reaches 10–10⁴ sr⁻¹ and a GGX `α`
//! 10⁻³, far outside any useful slider.

use std::fmt;

/// What kind of value a parameter holds, with its slider range (see the module's doc for the
/// admissible range, which may be wider).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamKind {
    /// A real number; sliders show the closed range `[min, max]`.
    Float { min: f32, max: f32 },
    /// A flag.
    Bool,
    /// Linear RGB; sliders show each channel in `[0, max]`.
    Colour { max: f32 },
    /// One of a fixed list of named options; stored as its index.
    Choice { options: &'static [&'static str] },
}

/// A parameter's value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamValue {
    Float(f32),
    Bool(bool),
    Colour([f32; 3]),
    Choice(usize),
}

/// The declaration of one parameter of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Stable identifier, a valid GLSL/WGSL identifier, used by `--set NAME=…` and files.
    pub name: &'static str,
    /// One line for help texts and tooltips, with the unit where there is one.
    pub description: &'static str,
    pub kind: ParamKind,
    pub default: ParamValue,
    /// The admissible range `[min, max]` of a float, or of each channel of a colour, where it
    /// is wider than the slider range in [`Self::kind`]; `None`: the slider range.
    pub admits: Option<(f32, f32)>,
}

impl ParamSpec {
    pub const fn float(
        name: &'static str,
        description: &'static str,
        min: f32,
        max: f32,
        default: f32,
    ) -> Self {
        Self {
            name,
            description,
            kind: ParamKind::Float { min, max },
            default: ParamValue::Float(default),
            admits: None,
        }
    }

    /// The same declaration with the admissible range `[min, max]` (each channel, for a
    /// colour), which must contain the slider range.
    pub const fn admitting(self, min: f32, max: f32) -> Self {
        Self {
            admits: Some((min, max)),
            ..self
        }
    }

    /// The admissible range of a float, or of each channel of a colour (see the module's doc);
    /// `None` for bools and choices.
    pub fn admissible(&self) -> Option<(f32, f32)> {
        match self.kind {
            ParamKind::Float { min, max } => Some(self.admits.unwrap_or((min, max))),
            ParamKind::Colour { max } => Some(self.admits.unwrap_or((0.0, max))),
            ParamKind::Bool | ParamKind::Choice { .. } => None,
        }
    }

    pub const fn colour(name: &'static str, description: &'static str, default: [f32; 3]) -> Self {
        Self {
            name,
            description,
            kind: ParamKind::Colour { max: 1.0 },
            default: ParamValue::Colour(default),
            admits: None,
        }
    }

    pub const fn boolean(name: &'static str, description: &'static str, default: bool) -> Self {
        Self {
            name,
            description,
            kind: ParamKind::Bool,
            default: ParamValue::Bool(default),
            admits: None,
        }
    }

    pub const fn choice(
        name: &'static str,
        description: &'static str,
        options: &'static [&'static str],
        default: usize,
    ) -> Self {
        Self {
            name,
            description,
            kind: ParamKind::Choice { options },
            default: ParamValue::Choice(default),
            admits: None,
        }
    }

    /// Checks that `value` has this parameter's kind and lies in its admissible range.
    pub fn validate(&self, value: ParamValue) -> Result<ParamValue, ParamError> {
        let bad = |reason: String| ParamError::OutOfRange {
            name: self.name.to_string(),
            reason,
        };
        let (min, max) = self.admissible().unwrap_or((0.0, 0.0));
        match (self.kind, value) {
            (ParamKind::Float { .. }, ParamValue::Float(x)) => {
                if !x.is_finite() {
                    Err(bad(format!("{x} is not a finite number")))
                } else if x < min || x > max {
                    Err(bad(format!("{x} is outside [{min}, {max}]")))
                } else {
                    Ok(value)
                }
            }
            (ParamKind::Colour { .. }, ParamValue::Colour(rgb)) => {
                let outside = |c: f32| !c.is_finite() || c < min || c > max;
                if rgb.iter().all(|&c| c == rgb[0]) && outside(rgb[0]) {
                    Err(bad(format!(
                        "grey value {} is outside [{min}, {max}] (a colour is R,G,B or one grey value, each in [{min}, {max}])",
                        rgb[0]
                    )))
                } else if let Some(k) = (0..3).find(|&k| outside(rgb[k])) {
                    let channel = ["red", "green", "blue"][k];
                    Err(bad(format!(
                        "the {channel} channel, {}, is outside [{min}, {max}]",
                        rgb[k]
                    )))
                } else {
                    Ok(value)
                }
            }
            (ParamKind::Bool, ParamValue::Bool(_)) => Ok(value),
            (ParamKind::Choice { options }, ParamValue::Choice(i)) if i < options.len() => {
                Ok(value)
            }
            _ => Err(ParamError::WrongKind {
                name: self.name.to_string(),
                expected: self.kind_name(),
            }),
        }
    }

    /// Parses a textual value (`"120"`, `"true"`, `"0.5,0.5,0.5"`, an option name) and validates it.
    pub fn parse(&self, text: &str) -> Result<ParamValue, ParamError> {
        let text = text.trim();
        let parse_float = |s: &str| {
            s.trim().parse::<f32>().map_err(|_| ParamError::Unparsable {
                name: self.name.to_string(),
                text: text.to_string(),
                expected: self.kind_name(),
            })
        };
        let value = match self.kind {
            ParamKind::Float { .. } => ParamValue::Float(parse_float(text)?),
            ParamKind::Bool => match text {
                "1" | "true" | "yes" | "on" => ParamValue::Bool(true),
                "0" | "false" | "no" | "off" => ParamValue::Bool(false),
                _ => {
                    return Err(ParamError::Unparsable {
                        name: self.name.to_string(),
                        text: text.to_string(),
                        expected: self.kind_name(),
                    });
                }
            },
            ParamKind::Colour { .. } => {
                let parts: Vec<&str> = text.split(',').collect();
                match parts.as_slice() {
                    [grey] => ParamValue::Colour([parse_float(grey)?; 3]),
                    [r, g, b] => {
                        ParamValue::Colour([parse_float(r)?, parse_float(g)?, parse_float(b)?])
                    }
                    _ => {
                        return Err(ParamError::Unparsable {
                            name: self.name.to_string(),
                            text: text.to_string(),
                            expected: self.kind_name(),
                        });
                    }
                }
            }
            ParamKind::Choice { options } => {
                let index = options
                    .iter()
                    .position(|o| o.eq_ignore_ascii_case(text))
                    .ok_or_else(|| ParamError::Unparsable {
                        name: self.name.to_string(),
                        text: text.to_string(),
                        expected: self.kind_name(),
                    })?;
                ParamValue::Choice(index)
            }
        };
        self.validate(value)
    }

    /// A human description of the kind and admissible range, e.g. `float in [1, 10000]`.
    pub fn kind_name(&self) -> String {
        let (min, max) = self.admissible().unwrap_or((0.0, 0.0));
        match self.kind {
            ParamKind::Float { .. } => format!("float in [{min}, {max}]"),
            ParamKind::Bool => "bool (true/false)".to_string(),
            ParamKind::Colour { .. } => format!("colour R,G,B each in [{min}, {max}]"),
            ParamKind::Choice { options } => format!("one of {}", options.join("|")),
        }
    }

    /// Number of `f32` slots this parameter takes in a flat parameter block (GPU uniforms).
    pub fn float_count(&self) -> usize {
        match self.kind {
            ParamKind::Colour { .. } => 3,
            _ => 1,
        }
    }
}

impl ParamValue {
    /// The value as `f32` slots: floats as is, bools as 0/1, choices as their index.
    pub fn to_floats(self) -> Vec<f32> {
        match self {
            ParamValue::Float(x) => vec![x],
            ParamValue::Bool(b) => vec![if b { 1.0 } else { 0.0 }],
            ParamValue::Colour(c) => c.to_vec(),
            ParamValue::Choice(i) => vec![i as f32],
        }
    }
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamValue::Float(x) => write!(f, "{x}"),
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Colour([r, g, b]) => write!(f, "{r},{g},{b}"),
            ParamValue::Choice(i) => write!(f, "#{i}"),
        }
    }
}

/// Why a parameter value was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    Unknown {
        model: String,
        name: String,
        known: Vec<String>,
    },
    Unparsable {
        name: String,
        text: String,
        expected: String,
    },
    OutOfRange {
        name: String,
        reason: String,
    },
    WrongKind {
        name: String,
        expected: String,
    },
    /// An assignment without `=` (see [`ParamValues::apply_assignments`]).
    NotAnAssignment(String),
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::Unknown { model, name, known } => write!(
                f,
                "model '{model}' has no parameter '{name}' (it has: {})",
                known.join(", ")
            ),
            ParamError::Unparsable {
                name,
                text,
                expected,
            } => write!(f, "parameter '{name}': cannot read '{text}' as {expected}"),
            ParamError::OutOfRange { name, reason } => write!(f, "parameter '{name}': {reason}"),
            ParamError::WrongKind { name, expected } => {
                write!(f, "parameter '{name}' takes a {expected}")
            }
            ParamError::NotAnAssignment(text) => {
                write!(f, "--set expects NAME=VALUE, got '{text}'")
            }
        }
    }
}

impl std::error::Error for ParamError {}

/// Splits a `NAME=VALUE` assignment (as `--set` and scene overrides take it) into the trimmed
/// name and value; `None` when there is no `=`.
pub fn split_assignment(text: &str) -> Option<(&str, &str)> {
    text.split_once('=')
        .map(|(name, value)| (name.trim(), value.trim()))
}

/// A full, validated set of values for one model's parameters, in declaration order.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamValues {
    model: &'static str,
    specs: &'static [ParamSpec],
    values: Vec<ParamValue>,
}

impl ParamValues {
    /// Every parameter at its default.
    pub fn defaults(model: &'static str, specs: &'static [ParamSpec]) -> Self {
        Self {
            model,
            specs,
            values: specs.iter().map(|s| s.default).collect(),
        }
    }

    /// The id of the model these values are for.
    pub fn model_id(&self) -> &'static str {
        self.model
    }

    pub fn specs(&self) -> &'static [ParamSpec] {
        self.specs
    }

    pub fn values(&self) -> &[ParamValue] {
        &self.values
    }

    fn index_of(&self, name: &str) -> Result<usize, ParamError> {
        self.specs
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| ParamError::Unknown {
                model: self.model.to_string(),
                name: name.to_string(),
                known: self.specs.iter().map(|s| s.name.to_string()).collect(),
            })
    }

    /// Whether the model declares a parameter called `name`.
    pub fn has(&self, name: &str) -> bool {
        self.specs.iter().any(|s| s.name == name)
    }

    /// Sets a parameter after validating it.
    pub fn set(&mut self, name: &str, value: ParamValue) -> Result<(), ParamError> {
        let i = self.index_of(name)?;
        self.values[i] = self.specs[i].validate(value)?;
        Ok(())
    }

    /// Sets a parameter from text (see [`ParamSpec::parse`]).
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        let i = self.index_of(name)?;
        self.values[i] = self.specs[i].parse(text)?;
        Ok(())
    }

    /// Applies `NAME=VALUE` assignments in order, as `--set` takes them (values as text, see
    /// [`ParamSpec::parse`]), stopping at the first error. Every front end that takes
    /// parameters by name (the CLI, the Python package) goes through here, so all of them
    /// refuse the same values with the same message.
    pub fn apply_assignments<S: AsRef<str>>(
        &mut self,
        assignments: &[S],
    ) -> Result<(), ParamError> {
        for assignment in assignments {
            let assignment = assignment.as_ref();
            let (name, text) = split_assignment(assignment)
                .ok_or_else(|| ParamError::NotAnAssignment(assignment.to_string()))?;
            self.set_text(name, text)?;
        }
        Ok(())
    }

    pub fn get(&self, name: &str) -> Option<ParamValue> {
        self.index_of(name).ok().map(|i| self.values[i])
    }

    /// The float parameter `name`. Panics if the model does not declare it as a float: that is
    /// a programming error in the model, not bad user input (values are validated on `set`).
    pub fn float(&self, name: &str) -> f32 {
        match self.get(name) {
            Some(ParamValue::Float(x)) => x,
            other => panic!(
                "model {} has no float parameter {name}: {other:?}",
                self.model
            ),
        }
    }

    /// The colour parameter `name` (see [`Self::float`] on misuse).
    pub fn colour(&self, name: &str) -> glam::Vec3 {
        match self.get(name) {
            Some(ParamValue::Colour(c)) => glam::Vec3::from_array(c),
            other => panic!(
                "model {} has no colour parameter {name}: {other:?}",
                self.model
            ),
        }
    }

    /// The bool parameter `name` (see [`Self::float`] on misuse).
    pub fn boolean(&self, name: &str) -> bool {
        match self.get(name) {
            Some(ParamValue::Bool(b)) => b,
            other => panic!(
                "model {} has no bool parameter {name}: {other:?}",
                self.model
            ),
        }
    }

    /// The choice parameter `name` as an option index (see [`Self::float`] on misuse).
    pub fn choice(&self, name: &str) -> usize {
        match self.get(name) {
            Some(ParamValue::Choice(i)) => i,
            other => panic!(
                "model {} has no choice parameter {name}: {other:?}",
                self.model
            ),
        }
    }

    /// All values flattened to `f32` slots in declaration order (the GPU parameter block).
    pub fn to_floats(&self) -> Vec<f32> {
        self.values.iter().flat_map(|v| v.to_floats()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPECS: &[ParamSpec] = &[
        ParamSpec::float("n", "shininess", 1.0, 10000.0, 120.0),
        ParamSpec::colour("diffuse", "albedo", [0.0; 3]),
        ParamSpec::boolean("flag", "a flag", false),
        ParamSpec::choice("join", "join rule", &["exact", "chebyshev"], 0),
    ];

    #[test]
    fn parses_and_validates() {
        let mut p = ParamValues::defaults("m", SPECS);
        p.set_text("n", "42").unwrap();
        assert_eq!(p.float("n"), 42.0);
        p.set_text("diffuse", "0.1,0.2,0.3").unwrap();
        assert_eq!(p.colour("diffuse"), glam::Vec3::new(0.1, 0.2, 0.3));
        p.set_text("diffuse", "0.5").unwrap();
        assert_eq!(p.colour("diffuse"), glam::Vec3::splat(0.5));
        p.set_text("flag", "true").unwrap();
        assert!(p.boolean("flag"));
        p.set_text("join", "Chebyshev").unwrap();
        assert_eq!(p.choice("join"), 1);
        assert_eq!(p.to_floats(), vec![42.0, 0.5, 0.5, 0.5, 1.0, 1.0]);
    }

    #[test]
    fn splits_assignments() {
        assert_eq!(split_assignment(" n = 120 "), Some(("n", "120")));
        assert_eq!(
            split_assignment("diffuse=0.1,0.2,0.3"),
            Some(("diffuse", "0.1,0.2,0.3"))
        );
        assert_eq!(split_assignment("n"), None);
    }

    #[test]
    fn applies_assignments_in_order() {
        let mut p = ParamValues::defaults("m", SPECS);
        p.apply_assignments(&["n=7", " join = chebyshev"]).unwrap();
        assert_eq!((p.float("n"), p.choice("join")), (7.0, 1));
        let err = p.apply_assignments(&["n=8", "n", "n=9"]).unwrap_err();
        assert_eq!(err.to_string(), "--set expects NAME=VALUE, got 'n'");
        assert_eq!(p.float("n"), 8.0, "assignments before the error are kept");
        let err = p.apply_assignments(&["n=0"]).unwrap_err().to_string();
        assert_eq!(err, "parameter 'n': 0 is outside [1, 10000]");
    }

    #[test]
    fn refuses_bad_values() {
        let mut p = ParamValues::defaults("m", SPECS);
        for bad in ["0", "-1", "NaN", "inf", "1e9", "abc", ""] {
            let err = p.set_text("n", bad).unwrap_err();
            assert!(err.to_string().contains("'n'"), "{err}");
        }
        assert!(p.set_text("diffuse", "1,2").is_err());
        assert!(p.set_text("diffuse", "-0.1").is_err());
        assert!(p.set_text("join", "fastest").is_err());
        let unknown = p.set_text("m", "1").unwrap_err().to_string();
        assert!(unknown.contains("has no parameter 'm'") && unknown.contains("n, diffuse"));
        assert_eq!(p.float("n"), 120.0, "a refused value leaves the old one");
    }

    #[test]
    fn admits_a_wider_range_than_the_slider() {
        const WIDE: ParamSpec =
            ParamSpec::float("alpha", "roughness", 0.01, 1.0, 0.2).admitting(1e-4, 2.0);
        const SCALE: ParamSpec =
            ParamSpec::colour("specular", "scale", [1.0; 3]).admitting(0.0, 1e6);
        assert_eq!(
            WIDE.kind,
            ParamKind::Float {
                min: 0.01,
                max: 1.0
            },
            "the slider range"
        );
        assert_eq!(WIDE.admissible(), Some((1e-4, 2.0)));
        assert_eq!(
            SPECS[0].admissible(),
            Some((1.0, 10000.0)),
            "none given: the slider's"
        );
        assert_eq!(SPECS[2].admissible(), None);
        assert!(WIDE.validate(ParamValue::Float(0.004)).is_ok());
        assert!(WIDE.validate(ParamValue::Float(1e-5)).is_err());
        assert!(SCALE.validate(ParamValue::Colour([500.0; 3])).is_ok());
        let err = SCALE.parse("2e6").unwrap_err().to_string();
        assert!(err.contains("outside [0, 1000000]"), "{err}");
    }

    #[test]
    fn colour_errors_say_which_value() {
        let mut p = ParamValues::defaults("m", SPECS);
        let grey = p.set_text("diffuse", "2").unwrap_err().to_string();
        assert!(grey.contains("grey value 2 is outside [0, 1]"), "{grey}");
        let green = p.set_text("diffuse", "0.5,2,0.5").unwrap_err().to_string();
        assert!(
            green.contains("the green channel, 2, is outside [0, 1]"),
            "{green}"
        );
        assert!(!green.contains("channel 2"), "{green}");
    }
}
