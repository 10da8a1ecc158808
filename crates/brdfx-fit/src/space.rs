//! The free parameters of a fit as an unbounded vector, mapped into each parameter's declared
//! range (the [`ParamSpec`] of the model).
//!
//! Every float parameter and every channel of every colour parameter that is not fixed is one
//! coordinate (so colours are fitted per channel); bools and choices stay at their given values.
//! A coordinate `x` maps to `s = (1 + sin x)/2 ∈ [0, 1]` and then into `[min, max]`, linearly, or
//! logarithmically where `min > 0` and `max/min ≥ 100` (shininess, roughness): the bounded
//! transformation of MINUIT (F. James, "MINUIT Reference Manual", CERN 1994, §1.3), which keeps an
//! unconstrained optimiser inside the bounds.

use brdfx_core::params::{ParamKind, ParamSpec, ParamValue, ParamValues};
use brdfx_core::{ModelInfo, ParamError};

/// One free coordinate: which parameter (and channel), and its range.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Coordinate {
    spec: usize,
    channel: Option<usize>,
    min: f64,
    max: f64,
    logarithmic: bool,
}

impl Coordinate {
    fn value(&self, x: f64) -> f64 {
        let s = 0.5 * (1.0 + x.sin());
        let p = if self.logarithmic {
            (self.min.ln() + s * (self.max / self.min).ln()).exp()
        } else {
            self.min + s * (self.max - self.min)
        };
        p.clamp(self.min, self.max)
    }

    /// The coordinate of value `p`, kept 1 % of the range inside the bounds (at a bound the
    /// transformation's derivative vanishes and a start there could not move).
    fn coordinate(&self, p: f64) -> f64 {
        let s = if self.logarithmic {
            (p.max(self.min) / self.min).ln() / (self.max / self.min).ln()
        } else {
            (p - self.min) / (self.max - self.min)
        };
        (2.0 * s.clamp(0.01, 0.99) - 1.0).asin()
    }

    /// The coordinate at a fraction `s` of the (linear or logarithmic) range.
    fn at_fraction(&self, s: f64) -> f64 {
        (2.0 * s.clamp(0.01, 0.99) - 1.0).asin()
    }
}

/// The free parameters of one model, around a base set of values that holds the fixed ones.
#[derive(Clone, Debug)]
pub struct ParameterSpace {
    info: &'static ModelInfo,
    base: ParamValues,
    coordinates: Vec<Coordinate>,
}

impl ParameterSpace {
    /// Every float and colour parameter of `info` is free except those named in `fixed`, which
    /// keep their value in `base`.
    pub fn new(info: &'static ModelInfo, base: ParamValues, fixed: &[String]) -> Self {
        let mut coordinates = Vec::new();
        for (spec, p) in info.params.iter().enumerate() {
            if fixed.iter().any(|name| name == p.name) {
                continue;
            }
            match p.kind {
                ParamKind::Float { min, max } => coordinates.push(Coordinate {
                    spec,
                    channel: None,
                    min: min as f64,
                    max: max as f64,
                    logarithmic: min > 0.0 && max / min >= 100.0,
                }),
                ParamKind::Colour { max } => coordinates.extend((0..3).map(|channel| Coordinate {
                    spec,
                    channel: Some(channel),
                    min: 0.0,
                    max: max as f64,
                    logarithmic: false,
                })),
                ParamKind::Bool | ParamKind::Choice { .. } => {}
            }
        }
        Self {
            info,
            base,
            coordinates,
        }
    }

    pub fn info(&self) -> &'static ModelInfo {
        self.info
    }

    /// How many coordinates are free.
    pub fn len(&self) -> usize {
        self.coordinates.len()
    }

    pub fn is_empty(&self) -> bool {
        self.coordinates.is_empty()
    }

    /// The names of the free coordinates (`diffuse.g` for a channel).
    pub fn names(&self) -> Vec<String> {
        self.coordinates
            .iter()
            .map(|c| {
                let name = self.info.params[c.spec].name;
                match c.channel {
                    Some(k) => format!("{name}.{}", ["r", "g", "b"][k]),
                    None => name.to_string(),
                }
            })
            .collect()
    }

    /// The parameter values at coordinates `x` (one per free coordinate).
    pub fn values(&self, x: &[f64]) -> Result<ParamValues, ParamError> {
        let mut values = self.base.clone();
        for (c, &xi) in self.coordinates.iter().zip(x) {
            let spec: &ParamSpec = &self.info.params[c.spec];
            let p = c.value(xi) as f32;
            let value = match (c.channel, values.get(spec.name)) {
                (Some(k), Some(ParamValue::Colour(mut rgb))) => {
                    rgb[k] = p;
                    ParamValue::Colour(rgb)
                }
                _ => ParamValue::Float(p),
            };
            values.set(spec.name, value)?;
        }
        Ok(values)
    }

    /// The coordinates of `values` (nudged inside the bounds).
    pub fn coordinates(&self, values: &ParamValues) -> Vec<f64> {
        self.coordinates
            .iter()
            .map(|c| {
                let p = match (values.values()[c.spec], c.channel) {
                    (ParamValue::Colour(rgb), Some(k)) => rgb[k],
                    (ParamValue::Float(x), None) => x,
                    _ => 0.0,
                };
                c.coordinate(p as f64)
            })
            .collect()
    }

    /// Starting points: `init` first, then one per fraction with every float parameter at that
    /// fraction of its range and the colours as in `init`.
    pub fn starts(&self, init: &ParamValues, fractions: &[f64]) -> Vec<Vec<f64>> {
        let first = self.coordinates(init);
        let mut starts = vec![first.clone()];
        for &s in fractions {
            let start = self
                .coordinates
                .iter()
                .zip(&first)
                .map(|(c, &x)| {
                    if c.channel.is_none() {
                        c.at_fraction(s)
                    } else {
                        x
                    }
                })
                .collect();
            starts.push(start);
        }
        starts
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::lookup;

    #[test]
    fn coordinates_stay_inside_the_declared_ranges() {
        let info = lookup("ggx").unwrap();
        let space = ParameterSpace::new(info, info.defaults(), &["ior".to_string()]);
        assert_eq!(
            space.names(),
            [
                "alpha",
                "diffuse.r",
                "diffuse.g",
                "diffuse.b",
                "specular.r",
                "specular.g",
                "specular.b"
            ]
        );
        for x in [-1e6, -3.0, -1.0, 0.0, 0.5, 2.0, 1e6] {
            let values = space.values(&vec![x; space.len()]).unwrap();
            let alpha = values.float("alpha");
            assert!((0.01..=1.0).contains(&alpha), "{alpha}");
            assert_eq!(values.float("ior"), 1.5, "fixed");
        }
    }

    #[test]
    fn values_round_trip_through_coordinates() {
        let info = lookup("blinn").unwrap();
        let mut init = info.defaults();
        init.set_text("n", "250").unwrap();
        init.set_text("diffuse", "0.1,0.2,0.3").unwrap();
        let space = ParameterSpace::new(info, init.clone(), &[]);
        let back = space.values(&space.coordinates(&init)).unwrap();
        assert!((back.float("n") - 250.0).abs() < 0.01);
        assert!(
            (back.colour("diffuse") - init.colour("diffuse"))
                .abs()
                .max_element()
                < 1e-6
        );
        // n's range [1, 10000] is logarithmic: the middle is 100.
        let middle = space.values(&space.starts(&init, &[0.5])[1]).unwrap();
        assert!(
            (middle.float("n") - 100.0).abs() < 0.01,
            "{}",
            middle.float("n")
        );
    }
}
