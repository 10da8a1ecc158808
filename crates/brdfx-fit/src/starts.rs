//! A start derived from the data: the width, height and floor of the reference's specular
//! peak, turned into each model's width parameter, lobe scale and diffuse albedo.
//!
//! Over the reference's pairs, with `g` the mean of the channels and `θh` the half vector's
//! angle from the normal: the **floor** is each channel's lower quartile (the diffuse level, so
//! the Lambert start is `π ·` floor), the **height** each channel's maximum less its floor, and
//! the **width** `σ` the weighted second moment `σ² = ½ Σ w θh² / Σ w` with
//! `w = max(g − floor, 0) · sin θi sin θo Δ`: for a lobe `exp(−θh²/(2σ²))` the solid-angle
//! measure near the normal is `≈ θh dθh`, whose second moment is `2σ²`. A long tail (GGX)
//! makes `σ` larger than the core's width; it is a start, not an estimate.
//!
//! The width becomes, by the parameter's name: a cosine power of `N·H` (`n`, `nu`, `nv`),
//! `cos^n θh ≈ exp(−n θh²/2)`, so `n = 1/σ²` (`1/(4σ²)` for the mirror lobes of `phong` and
//! `lafortune`, whose angle is `2θh`); a slope (`alpha`, `alpha_x`, `alpha_y`, `roughness`),
//! `exp(−tan²θh/α²)`, so `α = √2 σ`.

use crate::grid::Reference;
use crate::space::ParameterSpace;
use brdfx_core::ModelInfo;

/// The reference's peak: floor and height per channel (sr⁻¹), width `σ` (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    pub floor: [f64; 3],
    pub height: [f64; 3],
    pub sigma: f64,
}

impl Peak {
    /// The peak of `reference`; `None` when it has no point above its floor.
    pub fn of(reference: &Reference) -> Option<Peak> {
        let values = reference.values();
        if values.is_empty() {
            return None;
        }
        let mut floor = [0.0; 3];
        let mut height = [0.0; 3];
        for k in 0..3 {
            let mut channel: Vec<f64> = values.iter().map(|g| f64::from(g[k])).collect();
            channel.sort_by(f64::total_cmp);
            floor[k] = channel[channel.len() / 4];
            height[k] = channel[channel.len() - 1] - floor[k];
        }
        let mean_floor = floor.iter().sum::<f64>() / 3.0;
        let (mut moment, mut total) = (0.0, 0.0);
        for (pair, g) in reference.pairs().iter().zip(values) {
            let excess = f64::from(g.x + g.y + g.z) / 3.0 - mean_floor;
            if excess <= 0.0 {
                continue;
            }
            let w = excess * f64::from(pair.sin_i * pair.sin_o * pair.cell);
            let theta_h = f64::from((pair.l + pair.v).normalize().z.clamp(-1.0, 1.0)).acos();
            moment += w * theta_h * theta_h;
            total += w;
        }
        (total > 0.0 && moment > 0.0).then(|| Peak {
            floor,
            height,
            sigma: (0.5 * moment / total).sqrt(),
        })
    }

    /// The value this peak suggests for coordinate `name` of `info` (see the module's doc);
    /// `None` for a coordinate it says nothing about.
    pub fn suggest(&self, info: &ModelInfo, name: &str) -> Option<f64> {
        let channel = |suffix: &str| match suffix {
            "r" => Some(0),
            "g" => Some(1),
            "b" => Some(2),
            _ => None,
        };
        let (base, suffix) = name
            .split_once('.')
            .map_or((name, None), |(b, s)| (b, Some(s)));
        let mean = |v: [f64; 3]| v.iter().sum::<f64>() / 3.0;
        let per_channel = |v: [f64; 3]| match suffix.and_then(channel) {
            Some(k) => v[k],
            None => mean(v),
        };
        let mirror = matches!(info.id, "phong" | "lafortune");
        let first = base.split('=').next().unwrap_or(base);
        match first {
            "n" | "nu" | "nv" if mirror => Some(1.0 / (4.0 * self.sigma * self.sigma)),
            "n" | "nu" | "nv" => Some(1.0 / (self.sigma * self.sigma)),
            "alpha" | "alpha_x" | "alpha_y" | "roughness" => {
                Some(std::f64::consts::SQRT_2 * self.sigma)
            }
            "diffuse" => Some(std::f64::consts::PI * per_channel(self.floor)),
            // Only an unnormalised lobe's scale is the peak's height.
            "specular" if unnormalised_scale(info) => Some(per_channel(self.height)),
            _ => None,
        }
    }

    /// A start at the values this peak suggests, the rest of the coordinates as in `x`.
    pub fn start(&self, space: &ParameterSpace, x: &[f64]) -> Vec<f64> {
        space.with_values(x, |name| self.suggest(space.info(), name))
    }
}

/// Whether `info`'s `specular` is the scale of a lobe of peak 1 (admissible beyond 1).
fn unnormalised_scale(info: &ModelInfo) -> bool {
    info.params
        .iter()
        .find(|p| p.name == "specular")
        .and_then(|p| p.admissible())
        .is_some_and(|(_, max)| max > 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use brdfx_core::models::lookup;

    fn peak_of(id: &str, assignments: &[&str]) -> Peak {
        let info = lookup(id).unwrap();
        let mut values = info.defaults();
        values.apply_assignments(assignments).unwrap();
        let model = info.instantiate(&values).unwrap();
        let grid = Grid::new(30, 180, 80.0).unwrap();
        Peak::of(&Reference::sample(model.as_ref(), &|_, _| true, &grid)).unwrap()
    }

    #[test]
    fn the_width_start_lands_near_the_truth() {
        // Blinn n = 2000 (σ = 1/√2000 = 0.022 rad): the suggestion within a factor of 2.
        let blinn = peak_of("blinn", &["n=2000", "diffuse=0.2", "specular=50"]);
        let info = lookup("blinn").unwrap();
        let n = blinn.suggest(info, "n").unwrap();
        assert!((1000.0..4000.0).contains(&n), "n {n}");
        let scale = blinn.suggest(info, "specular.g").unwrap();
        assert!((25.0..=50.0).contains(&scale), "scale {scale}");
        let diffuse = blinn.suggest(info, "diffuse.r").unwrap();
        assert!((0.18..0.25).contains(&diffuse), "diffuse {diffuse}");
        // A slope from Ward α = 0.05 data, and no scale for a normalised model.
        let ward = peak_of("ward", &["alpha=0.05", "diffuse=0.1"]);
        let info = lookup("ward").unwrap();
        let alpha = ward.suggest(info, "alpha").unwrap();
        assert!((0.025..0.1).contains(&alpha), "alpha {alpha}");
        assert_eq!(ward.suggest(info, "specular.r"), None);
    }
}
