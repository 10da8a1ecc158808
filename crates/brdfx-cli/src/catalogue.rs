//! `brdfx models`: the registry as a table or JSON.

use crate::CliResult;
use crate::args::ModelsArgs;
use brdfx_core::models::REGISTRY;
use brdfx_core::{ParamKind, ParamSpec};
use serde_json::json;

fn kind_json(spec: &ParamSpec) -> serde_json::Value {
    match spec.kind {
        ParamKind::Float { min, max } => json!({"kind": "float", "min": min, "max": max}),
        ParamKind::Bool => json!({"kind": "bool"}),
        ParamKind::Colour { max } => json!({"kind": "colour", "max": max}),
        ParamKind::Choice { options } => json!({"kind": "choice", "options": options}),
    }
}

pub fn models(args: &ModelsArgs) -> CliResult {
    if args.json {
        let list: Vec<_> = REGISTRY
            .iter()
            .map(|m| {
                let params: Vec<_> = m
                    .params
                    .iter()
                    .map(|p| {
                        let mut v = kind_json(p);
                        v["name"] = json!(p.name);
                        v["description"] = json!(p.description);
                        v["default"] = json!(p.default.to_string());
                        v
                    })
                    .collect();
                json!({
                    "id": m.id, "name": m.name, "source": m.source,
                    "reciprocal": m.reciprocal, "energy_normalised": m.energy_normalised,
                    "anisotropic": m.anisotropic, "params": params,
                })
            })
            .collect();
        say!(
            "{}",
            serde_json::to_string_pretty(&list).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    for m in REGISTRY {
        let flags = [
            (m.reciprocal, "reciprocal"),
            (m.energy_normalised, "energy-normalised"),
            (m.anisotropic, "anisotropic"),
        ]
        .iter()
        .filter(|(on, _)| *on)
        .map(|(_, name)| *name)
        .collect::<Vec<_>>()
        .join(", ");
        say!("{:<18} {}  [{flags}]", m.id, m.name);
        say!("{:<18} {}", "", m.source);
        for p in m.params {
            let default = match (p.kind, p.default) {
                (ParamKind::Choice { options }, brdfx_core::ParamValue::Choice(i)) => {
                    options[i].to_string()
                }
                (_, d) => d.to_string(),
            };
            say!(
                "{:<18}   --set {}=…  {}; default {default}; {}",
                "",
                p.name,
                p.kind_name(),
                p.description
            );
        }
    }
    Ok(())
}
