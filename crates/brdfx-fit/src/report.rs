//! A fit written out: its values as a `--set` line (what `brdfx eval`, `render` and scenes take)
//! and the whole result as TOML.

use crate::fit::Fit;
use crate::metric::{Errors, Metric};
use crate::space::AtBound;
use brdfx_core::ParamValues;
use brdfx_core::params::{ParamKind, ParamValue};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

/// One value as `--set` reads it: floats and bools as text, colours `R,G,B`, choices by name.
fn value_text(kind: ParamKind, value: ParamValue) -> String {
    match (kind, value) {
        (ParamKind::Choice { options }, ParamValue::Choice(i)) => options[i].to_string(),
        (_, value) => value.to_string(),
    }
}

/// Every parameter as `NAME=VALUE`, space-separated: `n=120 diffuse=0.1,0.1,0.1 …`.
pub fn set_line(values: &ParamValues) -> String {
    values
        .specs()
        .iter()
        .zip(values.values())
        .map(|(spec, &value)| format!("{}={}", spec.name, value_text(spec.kind, value)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The same values as `--set NAME=VALUE` arguments.
pub fn set_arguments(values: &ParamValues) -> String {
    set_line(values)
        .split(' ')
        .map(|a| format!("--set {a}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A parameter value as the fit's TOML holds it: a float or a colour's channels as the `f64`
/// of the `f32`'s shortest decimal form (`0.1`, not `0.10000000149011612`; a scene reads back
/// the same `f32`), a choice by name.
#[derive(Serialize)]
#[serde(untagged)]
enum TomlValue {
    Number(f64),
    Bool(bool),
    Colour([f64; 3]),
    Name(&'static str),
}

/// The `f64` whose shortest decimal form is `x`'s.
fn decimal(x: f32) -> f64 {
    x.to_string().parse().unwrap_or(f64::from(x))
}

impl TomlValue {
    fn new(kind: ParamKind, value: ParamValue) -> Self {
        match (kind, value) {
            (ParamKind::Choice { options }, ParamValue::Choice(i)) => Self::Name(options[i]),
            (_, ParamValue::Float(x)) => Self::Number(decimal(x)),
            (_, ParamValue::Bool(b)) => Self::Bool(b),
            (_, ParamValue::Colour(rgb)) => Self::Colour(rgb.map(decimal)),
            (_, ParamValue::Choice(i)) => Self::Number(i as f64),
        }
    }
}

/// `[values]`: the parameters in their declared order.
struct Values<'a>(&'a ParamValues);

impl Serialize for Values<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let specs = self.0.specs();
        let mut map = serializer.serialize_map(Some(specs.len()))?;
        for (spec, &value) in specs.iter().zip(self.0.values()) {
            map.serialize_entry(spec.name, &TomlValue::new(spec.kind, value))?;
        }
        map.end()
    }
}

/// The coordinates at a bound as `NAME=lower|upper`, space-separated (`alpha=lower
/// diffuse.r=lower`); empty when none is.
pub fn bounds_line(at_bounds: &[AtBound]) -> String {
    at_bounds
        .iter()
        .map(|b| format!("{}={}", b.name, b.side.name()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// `[at_bounds]`: each coordinate at a bound, `NAME = "lower"` or `"upper"` (empty when none).
struct Bounds<'a>(&'a [AtBound]);

impl Serialize for Bounds<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for bound in self.0 {
            map.serialize_entry(&bound.name, bound.side.name())?;
        }
        map.end()
    }
}

/// `[errors]`: every metric's error, in [`Metric::ALL`]'s order.
struct ErrorTable<'a>(&'a Errors);

impl Serialize for ErrorTable<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(Metric::ALL.len()))?;
        for metric in Metric::ALL {
            map.serialize_entry(metric.name(), &self.0.get(metric))?;
        }
        map.end()
    }
}

/// `[optimiser]`: how the optimiser ran.
#[derive(Serialize)]
struct Optimiser<'a> {
    iterations: usize,
    evaluations: usize,
    starts: usize,
    best_start: usize,
    /// `(start, error)` of each start that ended in a worse minimum ([`Fit::other_minima`]).
    other_minima: Vec<(usize, f64)>,
    termination: &'a str,
    /// Rounded to milliseconds.
    seconds: f64,
}

/// The whole file, in this order.
#[derive(Serialize)]
struct FitFile<'a> {
    model: &'a str,
    data: &'a str,
    metric: &'a str,
    values: Values<'a>,
    at_bounds: Bounds<'a>,
    errors: ErrorTable<'a>,
    optimiser: Optimiser<'a>,
}

/// The fit as TOML (written by the `toml` crate): model, data, metric, `[values]` (as a scene's
/// material takes them), `[at_bounds]` (the fitted coordinates at a bound of their admissible
/// range, `alpha = "lower"`), `[errors]` under every metric on the report grid, and how the
/// optimiser ran. An error that is NaN or infinite (a model that does not fit the data at all)
/// is written as TOML's own `nan` or `inf`, so the file always parses back.
pub fn fit_toml(fit: &Fit, data: &str, errors: &Errors) -> String {
    let file = FitFile {
        model: fit.model.id,
        data,
        metric: fit.metric.name(),
        values: Values(&fit.values),
        at_bounds: Bounds(&fit.at_bounds),
        errors: ErrorTable(errors),
        optimiser: Optimiser {
            iterations: fit.iterations,
            evaluations: fit.evaluations,
            starts: fit.starts,
            best_start: fit.best_start,
            other_minima: fit.other_minima.clone(),
            termination: &fit.termination,
            seconds: (fit.seconds * 1e3).round() / 1e3,
        },
    };
    toml::to_string(&file).expect("strings, numbers and tables in this order always serialise")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::Side;
    use brdfx_core::models;

    fn fit(seconds: f64) -> Fit {
        let model = models::lookup("cook_torrance").unwrap();
        let mut values = model.defaults();
        values.set_text("diffuse", "0.1,0.2,0.3").unwrap();
        values.set_text("distribution", "gaussian").unwrap();
        Fit {
            model,
            metric: Metric::Ngan,
            values,
            error: 0.5,
            evaluations: 120,
            iterations: 9,
            starts: 3,
            best_start: 2,
            termination: "converged \"ftol\"\nline two".to_string(),
            seconds,
            at_bounds: vec![AtBound {
                name: "diffuse.r".to_string(),
                value: 0.0,
                side: Side::Lower,
                bound: 0.0,
                range: (0.0, 1.0),
            }],
            untied: None,
            other_minima: vec![(1, 0.75)],
        }
    }

    fn parse(text: &str) -> toml::Table {
        toml::from_str(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
    }

    #[test]
    fn the_toml_parses_back_to_the_fit() {
        let errors = Errors([0.125, 2.5e-7, 3.0, 0.0]);
        let text = fit_toml(&fit(1.23456), "C:\\data\\gold \"metallic\".binary", &errors);
        let table = parse(&text);
        assert_eq!(table["model"].as_str(), Some("cook_torrance"));
        assert_eq!(
            table["data"].as_str(),
            Some("C:\\data\\gold \"metallic\".binary")
        );
        assert_eq!(table["metric"].as_str(), Some("ngan"));
        let values = table["values"].as_table().unwrap();
        assert_eq!(values["distribution"].as_str(), Some("gaussian"));
        assert_eq!(values["roughness"].as_float(), Some(0.2));
        let diffuse: Vec<f64> = values["diffuse"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_float().unwrap())
            .collect();
        assert_eq!(diffuse, [0.1, 0.2, 0.3]);
        let names: Vec<&str> = values.keys().map(String::as_str).collect();
        assert_eq!(names.len(), fit(0.0).values.specs().len());
        for (metric, want) in Metric::ALL.into_iter().zip(errors.0) {
            assert_eq!(table["errors"][metric.name()].as_float(), Some(want));
        }
        let optimiser = table["optimiser"].as_table().unwrap();
        assert_eq!(optimiser["best_start"].as_integer(), Some(2));
        let minima = optimiser["other_minima"].as_array().unwrap();
        assert_eq!(minima[0][0].as_integer(), Some(1));
        assert_eq!(
            optimiser["termination"].as_str(),
            Some("converged \"ftol\"\nline two")
        );
        assert_eq!(optimiser["seconds"].as_float(), Some(1.235));
        // Sections in the order the file documents.
        let at = |s: &str| text.find(s).unwrap_or_else(|| panic!("{s} in\n{text}"));
        assert_eq!(table["at_bounds"]["diffuse.r"].as_str(), Some("lower"));
        assert_eq!(bounds_line(&fit(0.0).at_bounds), "diffuse.r=lower");
        assert!(at("model = ") < at("[values]") && at("[values]") < at("[at_bounds]"));
        assert!(at("[at_bounds]") < at("[errors]"));
        assert!(at("[errors]") < at("[optimiser]"));
        assert!(
            at("roughness = ") < at("distribution = ") && at("distribution = ") < at("diffuse = ")
        );
    }

    #[test]
    fn non_finite_errors_are_written_as_toml_nan_and_inf() {
        let errors = Errors([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.0]);
        let text = fit_toml(&fit(f64::NAN), "x.binary", &errors);
        let table = parse(&text);
        let error = |name: &str| table["errors"][name].as_float().unwrap();
        assert!(error("ngan").is_nan(), "{text}");
        assert_eq!(error("low-l2"), f64::INFINITY);
        assert_eq!(error("low-log"), f64::NEG_INFINITY);
        assert!(table["optimiser"]["seconds"].as_float().unwrap().is_nan());
    }
}
