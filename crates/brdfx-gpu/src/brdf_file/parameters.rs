//! The `parameters` block: one `float NAME MIN MAX DEFAULT`, `bool NAME 0|1` or
//! `color NAME R G B` per line. Extra tokens are ignored as in the Explorer, but a missing or
//! unreadable token is an error here (the Explorer does not diagnose it).

use brdfx_core::ParamError;

/// One parameter line of a `.brdf` file.
#[derive(Clone, Debug, PartialEq)]
pub enum BrdfParam {
    Float {
        name: String,
        min: f32,
        max: f32,
        default: f32,
    },
    Bool {
        name: String,
        default: bool,
    },
    Colour {
        name: String,
        default: [f32; 3],
    },
}

impl BrdfParam {
    pub fn name(&self) -> &str {
        match self {
            BrdfParam::Float { name, .. }
            | BrdfParam::Bool { name, .. }
            | BrdfParam::Colour { name, .. } => name,
        }
    }

    /// The Explorer's uniform group: floats, then bools, then colours.
    pub(super) fn group(&self) -> u8 {
        match self {
            BrdfParam::Float { .. } => 0,
            BrdfParam::Bool { .. } => 1,
            BrdfParam::Colour { .. } => 2,
        }
    }
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Parses one line of the `parameters` block.
pub(super) fn parse_parameter(line: &str) -> std::result::Result<BrdfParam, String> {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let kind = tokens[0];
    let name = tokens
        .get(1)
        .ok_or_else(|| format!("'{kind}' parameter without a name"))?
        .to_string();
    if !is_identifier(&name) {
        return Err(format!("parameter name '{name}' is not a GLSL identifier"));
    }
    let number = |i: usize, what: &str| -> std::result::Result<f32, String> {
        let token = tokens
            .get(i)
            .ok_or_else(|| format!("{kind} parameter '{name}' lacks its {what}"))?;
        token
            .parse::<f32>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{kind} parameter '{name}': {what} '{token}' is not a number"))
    };
    match kind {
        "float" => {
            let (min, max, default) = (
                number(2, "minimum")?,
                number(3, "maximum")?,
                number(4, "default")?,
            );
            if min > max {
                return Err(format!(
                    "float parameter '{name}': minimum {min} exceeds maximum {max}"
                ));
            }
            Ok(BrdfParam::Float {
                name,
                min,
                max,
                default,
            })
        }
        "bool" => match tokens.get(2) {
            Some(&"0") => Ok(BrdfParam::Bool {
                name,
                default: false,
            }),
            Some(&"1") => Ok(BrdfParam::Bool {
                name,
                default: true,
            }),
            Some(other) => Err(format!(
                "bool parameter '{name}': default must be 0 or 1, found '{other}'"
            )),
            None => Err(format!(
                "bool parameter '{name}' lacks its default (0 or 1)"
            )),
        },
        "color" => Ok(BrdfParam::Colour {
            default: [number(2, "red")?, number(3, "green")?, number(4, "blue")?],
            name,
        }),
        other => Err(format!(
            "unknown parameter type '{other}' (expected float, bool or color)"
        )),
    }
}

/// `error` about the parameter `name` (a declaration checked before it is interned has an
/// empty name).
pub(super) fn named(error: ParamError, name: &str) -> ParamError {
    match error {
        ParamError::OutOfRange { reason, .. } => ParamError::OutOfRange {
            name: name.to_string(),
            reason,
        },
        ParamError::WrongKind { expected, .. } => ParamError::WrongKind {
            name: name.to_string(),
            expected,
        },
        other => other,
    }
}
