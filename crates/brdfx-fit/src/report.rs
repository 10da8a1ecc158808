//! A fit written out: its values as a `--set` line (what `brdfx eval`, `render` and scenes take)
//! and the whole result as TOML.

use crate::fit::Fit;
use crate::metric::{Errors, Metric};
use brdfx_core::ParamValues;
use brdfx_core::params::{ParamKind, ParamValue};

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

/// A TOML string literal.
fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

/// The fit as TOML: model, data, metric, `[values]` (as a scene's material takes them),
/// `[errors]` under every metric on the report grid, and how the optimiser ran.
pub fn fit_toml(fit: &Fit, data: &str, errors: &Errors) -> String {
    let mut out = String::new();
    out.push_str(&format!("model = {}\n", quoted(fit.model.id)));
    out.push_str(&format!("data = {}\n", quoted(data)));
    out.push_str(&format!(
        "metric = {}\n\n[values]\n",
        quoted(fit.metric.name())
    ));
    for (spec, &value) in fit.values.specs().iter().zip(fit.values.values()) {
        let text = match (spec.kind, value) {
            (_, ParamValue::Colour([r, g, b])) => format!("[{r}, {g}, {b}]"),
            (ParamKind::Choice { .. }, _) => quoted(&value_text(spec.kind, value)),
            _ => value.to_string(),
        };
        out.push_str(&format!("{} = {text}\n", spec.name));
    }
    out.push_str("\n[errors]\n");
    for metric in Metric::ALL {
        out.push_str(&format!(
            "{} = {:e}\n",
            quoted(metric.name()),
            errors.get(metric)
        ));
    }
    out.push_str(&format!(
        "\n[optimiser]\niterations = {}\nevaluations = {}\nstarts = {}\nbest_start = {}\ntermination = {}\nseconds = {:.3}\n",
        fit.iterations,
        fit.evaluations,
        fit.starts,
        fit.best_start,
        quoted(&fit.termination),
        fit.seconds
    ));
    out
}
