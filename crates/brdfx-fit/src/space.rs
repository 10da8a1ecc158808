//! The free parameters of a fit as an unbounded vector, mapped into each parameter's
//! admissible range ([`ParamSpec::admissible`], not the sliders' range), with ties.
//!
//! Every float parameter and every channel of every colour parameter that is not fixed is one
//! coordinate (so colours are fitted per channel), except where tied: a [`Tie`] `a=b` makes one
//! coordinate set both floats, and a grey colour (`--grey specular`) one coordinate set its three
//! channels. Bools and choices stay at their given values.
//!
//! A coordinate `x` maps to `s = (1 + sin x)/2 ∈ [0, 1]` (the bounded transformation of MINUIT,
//! F. James, "MINUIT Reference Manual", CERN 1994, §1.3, which keeps an unconstrained optimiser
//! inside the bounds) and then into `[min, max]` by its [`Scale`]: linearly; logarithmically
//! where `min > 0` and `max/min ≥ 100` (shininess, roughness); or, where `min = 0` and
//! `max ≥ 100` (an unnormalised lobe's scale, admissible up to 10⁶ sr⁻¹), as
//! `ε ((1 + max/ε)^s − 1)` with `ε = 10⁻⁹ max`, logarithmic above `ε` and reaching 0 exactly.

use brdfx_core::params::{ParamKind, ParamSpec, ParamValue, ParamValues};
use brdfx_core::{ModelInfo, ParamError};

/// A fitted value this close to a bound, as a fraction `s` of its mapped range (linear or
/// logarithmic), is reported as at the bound: 0.1 %, e.g. within 1 % of `α = 10⁻⁴` on GGX's
/// four decades.
pub const AT_BOUND_FRACTION: f64 = 1e-3;

/// How a coordinate's fraction `s ∈ [0, 1]` maps into `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    Linear,
    Logarithmic,
    /// `ε ((1 + (max − min)/ε)^s − 1) + min` with `ε = 10⁻⁹ (max − min)`.
    OffsetLogarithmic,
}

impl Scale {
    fn of(min: f64, max: f64) -> Self {
        if min > 0.0 && max / min >= 100.0 {
            Scale::Logarithmic
        } else if min == 0.0 && max >= 100.0 {
            Scale::OffsetLogarithmic
        } else {
            Scale::Linear
        }
    }
}

/// `ε` of [`Scale::OffsetLogarithmic`], as a fraction of the range.
const OFFSET_FRACTION: f64 = 1e-9;

/// One parameter slot: a float, or one channel of a colour.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slot {
    spec: usize,
    channel: Option<usize>,
}

/// One free coordinate: the slots it sets (several when tied), and its range.
#[derive(Clone, Debug, PartialEq)]
struct Coordinate {
    slots: Vec<Slot>,
    name: String,
    min: f64,
    max: f64,
    scale: Scale,
}

impl Coordinate {
    /// `s ∈ [0, 1]` of coordinate `x`.
    fn fraction(x: f64) -> f64 {
        0.5 * (1.0 + x.sin())
    }

    fn value(&self, x: f64) -> f64 {
        let s = Self::fraction(x);
        let (min, max) = (self.min, self.max);
        let p = match self.scale {
            Scale::Linear => min + s * (max - min),
            Scale::Logarithmic => (min.ln() + s * (max / min).ln()).exp(),
            Scale::OffsetLogarithmic => {
                let eps = OFFSET_FRACTION * (max - min);
                min + eps * (s * ((max - min) / eps).ln_1p()).exp_m1()
            }
        };
        p.clamp(min, max)
    }

    /// The fraction `s` of value `p`.
    fn fraction_of(&self, p: f64) -> f64 {
        let (min, max) = (self.min, self.max);
        match self.scale {
            Scale::Linear => (p - min) / (max - min),
            Scale::Logarithmic => (p.max(min) / min).ln() / (max / min).ln(),
            Scale::OffsetLogarithmic => {
                let eps = OFFSET_FRACTION * (max - min);
                ((p - min).max(0.0) / eps).ln_1p() / ((max - min) / eps).ln_1p()
            }
        }
    }

    /// The coordinate of value `p`, kept 1 % of the range inside the bounds (at a bound the
    /// transformation's derivative vanishes and a start there could not move).
    fn coordinate(&self, p: f64) -> f64 {
        Self::at_fraction(self.fraction_of(p))
    }

    /// The coordinate at a fraction `s` of the (mapped) range.
    fn at_fraction(s: f64) -> f64 {
        (2.0 * s.clamp(0.01, 0.99) - 1.0).asin()
    }
}

/// Two float parameters fitted as one (`nu=nv`): the second takes the first's value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tie(pub String, pub String);

impl Tie {
    /// `A=B` as `--tie` takes it.
    pub fn parse(text: &str) -> Result<Self, String> {
        match brdfx_core::params::split_assignment(text) {
            Some((a, b)) if !a.is_empty() && !b.is_empty() && a != b => {
                Ok(Tie(a.to_string(), b.to_string()))
            }
            _ => Err(format!(
                "--tie expects two parameter names, A=B (e.g. nu=nv), got '{text}'"
            )),
        }
    }
}

/// The ties that make an anisotropic model isotropic (`nu=nv`, `alpha_x=alpha_y`), for
/// isotropic data; empty for a model without such a pair.
pub fn isotropic_ties(info: &ModelInfo) -> Vec<Tie> {
    const PAIRS: [(&str, &str); 2] = [("nu", "nv"), ("alpha_x", "alpha_y")];
    let has = |name: &str| info.params.iter().any(|p| p.name == name);
    PAIRS
        .iter()
        .filter(|(a, b)| has(a) && has(b))
        .map(|(a, b)| Tie(a.to_string(), b.to_string()))
        .collect()
}

/// Which bound a fitted value lies at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Lower,
    Upper,
}

impl Side {
    /// `lower` or `upper`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Lower => "lower",
            Side::Upper => "upper",
        }
    }
}

/// A fitted coordinate at (within [`AT_BOUND_FRACTION`] of) one of its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct AtBound {
    /// The coordinate's name (`alpha`, `specular.r`, `nu=nv`, `specular` when grey).
    pub name: String,
    pub value: f64,
    pub side: Side,
    /// The bound and the admissible range.
    pub bound: f64,
    pub range: (f64, f64),
}

impl std::fmt::Display for AtBound {
    /// `alpha = 0.0001 at the lower bound of [0.0001, 1]`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} at the {} bound of [{}, {}]",
            self.name,
            self.value as f32,
            self.side.name(),
            self.range.0 as f32,
            self.range.1 as f32
        )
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
    /// keep their value in `base`; each tie makes its two floats one coordinate (in the range
    /// both admit) and each name in `grey` makes that colour's three channels one. Errors on a
    /// name the model does not have, a tie of parameters that are not free floats, or a grey
    /// parameter that is not a free colour.
    pub fn new(
        info: &'static ModelInfo,
        base: ParamValues,
        fixed: &[String],
        ties: &[Tie],
        grey: &[String],
    ) -> Result<Self, String> {
        let index = |name: &str| {
            info.params
                .iter()
                .position(|p| p.name == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = info.params.iter().map(|p| p.name).collect();
                    format!(
                        "model '{}' has no parameter '{name}' (it has: {})",
                        info.id,
                        known.join(", ")
                    )
                })
        };
        let is_fixed = |name: &str| fixed.iter().any(|f| f == name);
        for name in fixed.iter().chain(grey) {
            index(name)?;
        }
        // The second of each tie follows the first; a chain `a=b`, `b=c` follows its root.
        let mut follows: Vec<Option<usize>> = vec![None; info.params.len()];
        for Tie(a, b) in ties {
            let (i, j) = (index(a)?, index(b)?);
            for (k, name) in [(i, a), (j, b)] {
                if !matches!(info.params[k].kind, ParamKind::Float { .. }) || is_fixed(name) {
                    return Err(format!(
                        "--tie {a}={b}: '{name}' is not a free float parameter of '{}'",
                        info.id
                    ));
                }
            }
            let root = |mut k: usize| {
                while let Some(r) = follows[k] {
                    k = r;
                }
                k
            };
            let (ri, rj) = (root(i), root(j));
            if ri != rj {
                follows[rj] = Some(ri);
            }
        }
        for name in grey {
            let spec = &info.params[index(name)?];
            if !matches!(spec.kind, ParamKind::Colour { .. }) || is_fixed(name) {
                return Err(format!(
                    "--grey {name}: not a free colour parameter of '{}'",
                    info.id
                ));
            }
        }
        let range = |p: &ParamSpec| {
            let (min, max) = p.admissible().expect("floats and colours have a range");
            (f64::from(min), f64::from(max))
        };
        let coordinate = |slots: Vec<Slot>, name: String, (min, max): (f64, f64)| Coordinate {
            slots,
            name,
            min,
            max,
            scale: Scale::of(min, max),
        };
        let mut coordinates = Vec::new();
        for (spec, p) in info.params.iter().enumerate() {
            if is_fixed(p.name) || follows[spec].is_some() {
                continue;
            }
            match p.kind {
                ParamKind::Float { .. } => {
                    let members: Vec<usize> = (0..info.params.len())
                        .filter(|&k| {
                            let mut r = k;
                            while let Some(next) = follows[r] {
                                r = next;
                            }
                            r == spec
                        })
                        .collect();
                    let (mut min, mut max) = range(p);
                    for &k in &members {
                        let (lo, hi) = range(&info.params[k]);
                        (min, max) = (min.max(lo), max.min(hi));
                    }
                    let name = members
                        .iter()
                        .map(|&k| info.params[k].name)
                        .collect::<Vec<_>>()
                        .join("=");
                    let slots = members
                        .iter()
                        .map(|&k| Slot {
                            spec: k,
                            channel: None,
                        })
                        .collect();
                    coordinates.push(coordinate(slots, name, (min, max)));
                }
                ParamKind::Colour { .. } if grey.iter().any(|g| g == p.name) => {
                    let slots = (0..3)
                        .map(|k| Slot {
                            spec,
                            channel: Some(k),
                        })
                        .collect();
                    coordinates.push(coordinate(slots, p.name.to_string(), range(p)));
                }
                ParamKind::Colour { .. } => coordinates.extend((0..3).map(|k| {
                    let slot = Slot {
                        spec,
                        channel: Some(k),
                    };
                    let name = format!("{}.{}", p.name, ["r", "g", "b"][k]);
                    coordinate(vec![slot], name, range(p))
                })),
                ParamKind::Bool | ParamKind::Choice { .. } => {}
            }
        }
        Ok(Self {
            info,
            base,
            coordinates,
        })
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

    /// The names of the free coordinates (`diffuse.g` for a channel, `nu=nv` for a tie,
    /// `specular` for a grey colour).
    pub fn names(&self) -> Vec<String> {
        self.coordinates.iter().map(|c| c.name.clone()).collect()
    }

    /// The parameter values at coordinates `x` (one per free coordinate).
    pub fn values(&self, x: &[f64]) -> Result<ParamValues, ParamError> {
        let mut values = self.base.clone();
        for (c, &xi) in self.coordinates.iter().zip(x) {
            let p = c.value(xi) as f32;
            for slot in &c.slots {
                let spec: &ParamSpec = &self.info.params[slot.spec];
                let value = match (slot.channel, values.get(spec.name)) {
                    (Some(k), Some(ParamValue::Colour(mut rgb))) => {
                        rgb[k] = p;
                        ParamValue::Colour(rgb)
                    }
                    _ => ParamValue::Float(p),
                };
                values.set(spec.name, value)?;
            }
        }
        Ok(values)
    }

    /// The value a coordinate takes from `values`: its first slot's, or for a tie or a grey
    /// colour the geometric mean of its slots' (positive) values, the arithmetic mean where one
    /// is zero.
    fn slot_value(&self, c: &Coordinate, values: &ParamValues) -> f64 {
        let of = |slot: &Slot| match (values.values()[slot.spec], slot.channel) {
            (ParamValue::Colour(rgb), Some(k)) => f64::from(rgb[k]),
            (ParamValue::Float(x), None) => f64::from(x),
            _ => 0.0,
        };
        let all: Vec<f64> = c.slots.iter().map(of).collect();
        let n = all.len() as f64;
        if all.iter().all(|&v| v > 0.0) {
            (all.iter().map(|v| v.ln()).sum::<f64>() / n).exp()
        } else {
            all.iter().sum::<f64>() / n
        }
    }

    /// The coordinates of `values` (nudged inside the bounds).
    pub fn coordinates(&self, values: &ParamValues) -> Vec<f64> {
        self.coordinates
            .iter()
            .map(|c| c.coordinate(self.slot_value(c, values)))
            .collect()
    }

    /// Starting points: `init` first, then one per fraction with every float parameter at that
    /// fraction of its range and the colours as in `init`.
    pub fn starts(&self, init: &ParamValues, fractions: &[f64]) -> Vec<Vec<f64>> {
        let first = self.coordinates(init);
        let mut starts = vec![first.clone()];
        for &s in fractions {
            starts.push(self.with_floats(&first, s));
        }
        starts
    }

    /// `x` with every float coordinate at fraction `s` of its range, the colours as in `x`.
    fn with_floats(&self, x: &[f64], s: f64) -> Vec<f64> {
        self.coordinates
            .iter()
            .zip(x)
            .map(|(c, &xi)| {
                if c.slots[0].channel.is_none() {
                    Coordinate::at_fraction(s)
                } else {
                    xi
                }
            })
            .collect()
    }

    /// `x` with each coordinate at the value `value(name)` gives it (where `Some`; nudged inside
    /// the bounds), the rest as in `x`.
    pub fn with_values(&self, x: &[f64], value: impl Fn(&str) -> Option<f64>) -> Vec<f64> {
        self.coordinates
            .iter()
            .zip(x)
            .map(|(c, &xi)| value(&c.name).map_or(xi, |p| c.coordinate(p)))
            .collect()
    }

    /// The coordinates of `x` that lie at a bound (see [`AT_BOUND_FRACTION`]).
    pub fn at_bounds(&self, x: &[f64]) -> Vec<AtBound> {
        self.coordinates
            .iter()
            .zip(x)
            .filter_map(|(c, &xi)| {
                let s = Coordinate::fraction(xi);
                let side = if s <= AT_BOUND_FRACTION {
                    Side::Lower
                } else if s >= 1.0 - AT_BOUND_FRACTION {
                    Side::Upper
                } else {
                    return None;
                };
                Some(AtBound {
                    name: c.name.clone(),
                    value: c.value(xi),
                    side,
                    bound: if side == Side::Lower { c.min } else { c.max },
                    range: (c.min, c.max),
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::lookup;

    fn space(id: &str, fixed: &[&str], ties: &[Tie], grey: &[&str]) -> ParameterSpace {
        let info = lookup(id).unwrap();
        let strings = |names: &[&str]| names.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        ParameterSpace::new(info, info.defaults(), &strings(fixed), ties, &strings(grey)).unwrap()
    }

    #[test]
    fn coordinates_stay_inside_the_admissible_ranges() {
        let space = space("ggx", &["ior"], &[], &[]);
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
            assert!((1e-4..=1.0).contains(&alpha), "{alpha}");
            assert_eq!(values.float("ior"), 1.5, "fixed");
        }
    }

    #[test]
    fn the_fit_reaches_beyond_the_sliders() {
        // GGX's slider stops at α = 0.01, the admissible range at 10⁻⁴; f416's scale at 1 on
        // the slider, 10⁶ admissible.
        let ggx = space("ggx", &[], &[], &[]);
        let lowest = ggx.values(&[-std::f64::consts::FRAC_PI_2; 7]).unwrap();
        assert!((lowest.float("alpha") - 1e-4).abs() < 1e-9);
        let f416 = space("f416", &[], &[], &[]);
        let top = f416.values(&[std::f64::consts::FRAC_PI_2; 7]).unwrap();
        assert_eq!(top.float("n"), 1e6);
        assert_eq!(top.colour("specular").x, 1e6);
        let bottom = f416.values(&[-std::f64::consts::FRAC_PI_2; 7]).unwrap();
        assert_eq!(
            bottom.colour("specular").x,
            0.0,
            "the offset scale reaches 0"
        );
    }

    #[test]
    fn values_round_trip_through_coordinates() {
        let info = lookup("blinn").unwrap();
        let mut init = info.defaults();
        init.set_text("n", "250").unwrap();
        init.set_text("diffuse", "0.1,0.2,0.3").unwrap();
        init.set_text("specular", "0.5,70,3000").unwrap();
        let space = ParameterSpace::new(info, init.clone(), &[], &[], &[]).unwrap();
        let back = space.values(&space.coordinates(&init)).unwrap();
        assert!((back.float("n") - 250.0).abs() < 0.01);
        let relative = (back.colour("specular") / init.colour("specular") - 1.0).abs();
        assert!(relative.max_element() < 1e-5, "{relative}");
        assert!(
            (back.colour("diffuse") - init.colour("diffuse"))
                .abs()
                .max_element()
                < 1e-6
        );
        // n's admissible range [1, 10⁶] is logarithmic: the middle is 1000.
        let middle = space.values(&space.starts(&init, &[0.5])[1]).unwrap();
        assert!(
            (middle.float("n") - 1000.0).abs() < 0.1,
            "{}",
            middle.float("n")
        );
    }

    #[test]
    fn ties_and_grey_colours_are_one_coordinate() {
        let tie = Tie::parse("nu=nv").unwrap();
        let space = space("ashikhmin_shirley", &[], &[tie], &["specular"]);
        assert_eq!(
            space.names(),
            ["nu=nv", "diffuse.r", "diffuse.g", "diffuse.b", "specular"]
        );
        let values = space.values(&[0.3, 0.0, 0.1, 0.2, -0.4]).unwrap();
        assert_eq!(values.float("nu"), values.float("nv"));
        let rs = values.colour("specular");
        assert!(rs.x == rs.y && rs.y == rs.z);
        // The start of a tie from anisotropic values: their geometric mean.
        let info = lookup("ashikhmin_shirley").unwrap();
        let start = space.values(&space.coordinates(&info.defaults())).unwrap();
        assert!((start.float("nu") - (100.0f32 * 500.0).sqrt()).abs() < 0.5);
    }

    #[test]
    fn refuses_ties_that_are_not_free_floats() {
        let info = lookup("ashikhmin_shirley").unwrap();
        let new = |fixed: &[&str], ties: &[Tie], grey: &[&str]| {
            let strings = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
            ParameterSpace::new(info, info.defaults(), &strings(fixed), ties, &strings(grey))
                .unwrap_err()
        };
        let tie = |a: &str, b: &str| Tie(a.to_string(), b.to_string());
        assert!(new(&[], &[tie("nu", "nw")], &[]).contains("has no parameter 'nw'"));
        assert!(new(&[], &[tie("nu", "diffuse")], &[]).contains("not a free float"));
        assert!(new(&["nv"], &[tie("nu", "nv")], &[]).contains("not a free float"));
        assert!(new(&[], &[], &["nu"]).contains("not a free colour"));
        assert!(Tie::parse("nu").is_err() && Tie::parse("nu=nu").is_err());
        assert_eq!(
            isotropic_ties(lookup("ward_aniso").unwrap()),
            [tie("alpha_x", "alpha_y")]
        );
        assert!(isotropic_ties(lookup("ggx").unwrap()).is_empty());
    }

    #[test]
    fn reports_values_at_a_bound() {
        let space = space("ggx", &["ior"], &[], &[]);
        let mut x = space.coordinates(&lookup("ggx").unwrap().defaults());
        assert!(space.at_bounds(&x).is_empty(), "the defaults are inside");
        x[0] = -std::f64::consts::FRAC_PI_2;
        x[1] = -std::f64::consts::FRAC_PI_2 + 1e-3;
        let at = space.at_bounds(&x);
        assert_eq!(at.len(), 2);
        assert_eq!((at[0].name.as_str(), at[0].side), ("alpha", Side::Lower));
        assert_eq!(
            at[0].to_string(),
            "alpha = 0.0001 at the lower bound of [0.0001, 1]"
        );
        assert_eq!((at[1].name.as_str(), at[1].bound), ("diffuse.r", 0.0));
    }
}
