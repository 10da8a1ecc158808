//! The albedo plot's data: the directional albedo `ρ(θ) = ∫ f cos θ_L dω_L` (dimensionless)
//! at 31 incidence angles in the plane of the incident azimuth φi, estimated by the view's
//! strategy ([`brdfx_core::albedo::estimate_albedo`]).
//!
//! The estimate is built a slice at a time ([`ProgressiveAlbedo`]): a parameter change costs
//! one slice, and the curve sharpens over the next frames, as the lit views accumulate. The
//! finished curve is exactly `estimate_albedo`'s for the view's sample count and seed.

use crate::curves::linspace;
use crate::reflectance::Reflectance;
use crate::state::{Channel, GlobalControls, ViewSettings};
use brdfx_core::albedo::{AlbedoEstimate, AlbedoStrategy, AlbedoSums, estimate_count};
use brdfx_core::geometry::direction_from_spherical;
use glam::Vec3;

/// The incidence angles of the albedo plot, degrees.
pub fn albedo_angles() -> Vec<f64> {
    linspace(0.0, 90.0, 31).collect()
}

/// One point of the albedo plot: the angle (degrees), the estimate and its standard error
/// (in the plotted channel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlbedoPoint {
    pub theta_deg: f64,
    pub albedo: f64,
    pub standard_error: f64,
}

/// One BRDF's albedo curve, estimated a slice of estimates per angle at a time.
#[derive(Clone, Debug)]
pub struct ProgressiveAlbedo {
    /// Each angle (degrees) and its view direction.
    views: Vec<(f64, Vec3)>,
    sums: Vec<AlbedoSums>,
    /// A `.brdf` file's curve, estimated in one GPU batch (it has no sampler to slice).
    whole: Option<Vec<AlbedoEstimate>>,
    /// The estimates per angle when finished.
    target: usize,
    samples: usize,
    strategy: AlbedoStrategy,
    seed: u32,
}

impl ProgressiveAlbedo {
    /// An empty curve for the view's settings (incident azimuth, strategy, samples, seed).
    pub fn new(globals: &GlobalControls, settings: &ViewSettings) -> Self {
        let views: Vec<(f64, Vec3)> = albedo_angles()
            .into_iter()
            .map(|theta| {
                let v = direction_from_spherical(
                    (theta as f32).to_radians(),
                    globals.phi_i_deg.to_radians(),
                );
                (theta, v)
            })
            .collect();
        let samples = settings.albedo_samples as usize;
        let strategy = settings.albedo_strategy;
        Self {
            sums: vec![AlbedoSums::default(); views.len()],
            views,
            whole: None,
            target: estimate_count(samples, strategy),
            samples,
            strategy,
            seed: settings.albedo_seed,
        }
    }

    /// Adds up to `estimates` more estimates at every angle (a GPU `.brdf` curve is done in
    /// one call).
    pub fn advance(&mut self, reflectance: &Reflectance, estimates: usize) -> Result<(), String> {
        if self.is_finished() {
            return Ok(());
        }
        let Some(brdf) = reflectance.cpu() else {
            let whole = self
                .views
                .iter()
                .map(|&(_, v)| reflectance.albedo(v, self.samples, self.strategy, self.seed))
                .collect::<Result<_, _>>();
            match whole {
                Ok(whole) => self.whole = Some(whole),
                // A browser's read-back: the estimates are taken in a later frame.
                Err(e) if e == crate::gpu_values::ON_THEIR_WAY => {}
                Err(e) => return Err(e),
            }
            return Ok(());
        };
        for (sums, &(_, v)) in self.sums.iter_mut().zip(&self.views) {
            let start = sums.count;
            let end = self.target.min(start.saturating_add(estimates.max(1)));
            sums.add(brdf, v, self.strategy, self.seed, start..end);
        }
        Ok(())
    }

    /// Whether every angle has all its estimates.
    pub fn is_finished(&self) -> bool {
        self.whole.is_some() || self.sums.iter().all(|s| s.count >= self.target)
    }

    /// `(estimates so far, estimates when finished)` per angle.
    pub fn progress(&self) -> (usize, usize) {
        match &self.whole {
            Some(whole) => (whole.first().map_or(0, |e| e.count), self.target),
            None => (self.sums.first().map_or(0, |s| s.count), self.target),
        }
    }

    /// The curve so far, in `channel`.
    pub fn points(&self, channel: Channel) -> Vec<AlbedoPoint> {
        let estimates: Vec<AlbedoEstimate> = match &self.whole {
            Some(whole) => whole.clone(),
            None => self.sums.iter().map(AlbedoSums::estimate).collect(),
        };
        self.views
            .iter()
            .zip(estimates)
            .map(|(&(theta_deg, _), e)| AlbedoPoint {
                theta_deg,
                albedo: f64::from(channel.of(e.mean)),
                standard_error: f64::from(channel.of(e.standard_error)),
            })
            .collect()
    }
}

/// The finished albedo curve of `reflectance` (every estimate at once).
pub fn albedo_curve(
    reflectance: &Reflectance,
    globals: &GlobalControls,
    settings: &ViewSettings,
    channel: Channel,
) -> Result<Vec<AlbedoPoint>, String> {
    let mut curve = ProgressiveAlbedo::new(globals, settings);
    curve.advance(reflectance, usize::MAX)?;
    Ok(curve.points(channel))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    fn ggx() -> (Arc<dyn brdfx_core::Brdf>, Reflectance) {
        let info = brdfx_core::models::lookup("ggx").unwrap();
        let brdf: Arc<dyn brdfx_core::Brdf> = Arc::from(info.default_model());
        (brdf.clone(), Reflectance::Cpu(brdf))
    }

    #[test]
    fn albedo_curve_agrees_with_the_library_estimate() {
        let (brdf, reflectance) = ggx();
        let globals = GlobalControls::default();
        let settings = ViewSettings::default();
        let points = albedo_curve(&reflectance, &globals, &settings, Channel::Green).unwrap();
        assert_eq!(points.len(), albedo_angles().len());
        let at_30 = points
            .iter()
            .find(|p| (p.theta_deg - 30.0).abs() < 1e-9)
            .unwrap();
        let v = direction_from_spherical(30f32.to_radians(), 0.0);
        let reference = brdfx_core::albedo::estimate_albedo(
            brdf.as_ref(),
            v,
            1 << 16,
            AlbedoStrategy::Cosine,
            9,
        );
        let tolerance = 4.0 * (at_30.standard_error + f64::from(reference.standard_error.y));
        assert!((at_30.albedo - f64::from(reference.mean.y)).abs() <= tolerance);
    }

    #[test]
    fn slices_finish_as_one_estimate_and_a_slice_is_a_coarser_one() {
        let (brdf, reflectance) = ggx();
        let globals = GlobalControls::default();
        let settings = ViewSettings::default();
        let mut curve = ProgressiveAlbedo::new(&globals, &settings);
        curve.advance(&reflectance, 10).unwrap();
        assert_eq!(curve.progress(), (10, 512));
        assert!(!curve.is_finished());
        let coarse = curve.points(Channel::Red);
        let mut slices = 1;
        while !curve.is_finished() {
            curve.advance(&reflectance, 100).unwrap();
            slices += 1;
        }
        assert_eq!(slices, 7, "10 + 5 × 100 + 2 estimates");
        let fine = curve.points(Channel::Red);
        for ((&(_, v), c), f) in curve.views.iter().zip(&coarse).zip(&fine) {
            let whole = brdfx_core::albedo::estimate_albedo(
                brdf.as_ref(),
                v,
                settings.albedo_samples as usize,
                settings.albedo_strategy,
                settings.albedo_seed,
            );
            assert_eq!(f.albedo, f64::from(whole.mean.x));
            assert!(c.standard_error >= f.standard_error, "{c:?} {f:?}");
        }
    }
}
