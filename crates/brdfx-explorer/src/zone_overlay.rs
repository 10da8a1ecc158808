//! The zones of `f_416` and `f_ab` on the lit views: where each shading point's half angle θH
//! (between the normal and the half vector of the light and view directions) lies inside
//! the epicentre (`θH < merge(n)`), in the attenuation ring (`merge ≤ θH < lim(n)`), or past
//! the cut (`θH ≥ lim`, where the lobe is zero) — the same boundaries the plots mark.
//!
//! What the map is made from ([`HalfAngleMap`]) is rendered by the CPU renderer with the lit
//! view's own scene, once per scene and not per BRDF value: each light alone, white, on a
//! stand-in BRDF ([`HalfAngleProbe`]) whose reflected red over green is `cos θH + 2`, so
//! normals, interpolation, lights and shadows are the renderer's, and the green is the
//! renderer's geometric factor of that light (`cos θL`, shadowing, fall-off). A change of the
//! boundaries (a drag of `n`) then classifies the pixels again without rendering
//! ([`HalfAngleMap::zones`]): each light adds its colour's channel of its zone
//! (red the epicentre, green the ring, blue the cut) times its factor, and the largest channel
//! names the pixel's zone, as a render with a BRDF reflecting each zone in one primary colour
//! would. Pixels that no light reaches, and the background, belong to no zone. Environment
//! light has no single half vector: the map needs a point or directional light.

use brdfx_core::Brdf;
use brdfx_render::{Light, Mesh, RenderOptions, Scene, render_mesh};
use glam::Vec3;

/// The zone of a shading point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    Epicentre,
    Attenuation,
    Cut,
}

/// A stand-in BRDF whose value names the zone of the half vector: `(1, 0, 0)` sr⁻¹ in the
/// epicentre, `(0, 1, 0)` in the attenuation ring, `(0, 0, 1)` past the cut.
#[derive(Clone, Copy, Debug)]
pub struct ZoneClassifier {
    /// `cos merge(n)`.
    merge_cos: f32,
    /// `cos lim(n)`, where the lobe has a cut inside the hemisphere.
    lim_cos: Option<f32>,
}

impl ZoneClassifier {
    /// The classifier for boundaries at `merge_deg` and `lim_deg` (degrees of θH).
    pub fn new(merge_deg: f64, lim_deg: Option<f64>) -> Self {
        Self {
            merge_cos: merge_deg.to_radians().cos() as f32,
            lim_cos: lim_deg.map(|l| l.to_radians().cos() as f32),
        }
    }

    /// The zone of a half vector with `cos θH = c`.
    pub fn zone(&self, c: f32) -> Zone {
        if c >= self.merge_cos {
            Zone::Epicentre
        } else if self.lim_cos.is_none_or(|lim| c >= lim) {
            Zone::Attenuation
        } else {
            Zone::Cut
        }
    }
}

impl Zone {
    /// The colour channel that names the zone in a render: red the epicentre, green the ring,
    /// blue the cut.
    pub fn channel(self) -> usize {
        match self {
            Zone::Epicentre => 0,
            Zone::Attenuation => 1,
            Zone::Cut => 2,
        }
    }

    /// The zone a pixel's channels name: that of the largest (the first of equal ones);
    /// `None` where all are zero or one is NaN.
    pub fn of_channels([r, g, b]: [f32; 3]) -> Option<Zone> {
        let peak = r.max(g).max(b);
        if peak.is_nan() || peak <= 0.0 {
            None
        } else if r == peak {
            Some(Zone::Epicentre)
        } else if g == peak {
            Some(Zone::Attenuation)
        } else {
            Some(Zone::Cut)
        }
    }
}

/// A stand-in BRDF reflecting `(cos θH + 2, 1, 0)` sr⁻¹ (zero where `L = −V`): rendered under
/// one white light, a pixel's red over its green is `cos θH + 2` and its green the light's
/// geometric factor.
#[derive(Clone, Copy, Debug)]
pub struct HalfAngleProbe;

impl Brdf for HalfAngleProbe {
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        (l + v)
            .try_normalize()
            .map_or(Vec3::ZERO, |h| Vec3::new(h.z + 2.0, 1.0, 0.0))
    }
}

/// Each light's `cos θH` and geometric factor at every pixel of a scene (see the module's
/// documentation).
pub struct HalfAngleMap {
    pixels: usize,
    /// Per light: its colour (intensity or irradiance, linear RGB) and, per pixel (row-major),
    /// `[cos θH, factor]` (factor 0 where the light does not reach the pixel).
    lights: Vec<(Vec3, Vec<[f32; 2]>)>,
}

impl HalfAngleMap {
    /// The map of `scene` rendered with `mesh` (one render per light, one sample a pixel), or
    /// why there is none.
    pub fn new(scene: &Scene, mesh: &Mesh) -> Result<Self, String> {
        if scene.environment.is_some() || scene.lights.is_empty() {
            return Err("the zones need a point or directional light".to_string());
        }
        let lights = scene
            .lights
            .iter()
            .map(|light| {
                let (alone, colour) = white(light);
                let mut scene = scene.clone();
                scene.samples_per_pixel = 1;
                scene.lights = vec![alone];
                let frame = render_mesh(
                    &scene,
                    mesh,
                    &HalfAngleProbe,
                    None,
                    RenderOptions::default(),
                    &|_| {},
                );
                let pixels = frame
                    .pixels
                    .iter()
                    .map(|&[r, g, _]| {
                        if g > 0.0 && g.is_finite() && r.is_finite() {
                            [r / g - 2.0, g]
                        } else {
                            [0.0, 0.0]
                        }
                    })
                    .collect();
                (colour, pixels)
            })
            .collect();
        Ok(Self {
            pixels: (scene.camera.width * scene.camera.height) as usize,
            lights,
        })
    }

    /// The zone of every pixel (row-major) for the boundaries of `classifier`.
    pub fn zones(&self, classifier: &ZoneClassifier) -> Vec<Option<Zone>> {
        (0..self.pixels)
            .map(|k| {
                let mut channels = [0.0f32; 3];
                for (colour, pixels) in &self.lights {
                    let [cos_h, factor] = pixels[k];
                    if factor > 0.0 {
                        let channel = classifier.zone(cos_h).channel();
                        channels[channel] += colour[channel] * factor;
                    }
                }
                Zone::of_channels(channels)
            })
            .collect()
    }
}

/// `light` with a white colour of unit strength, and its own colour.
fn white(light: &Light) -> (Light, Vec3) {
    match *light {
        Light::Point {
            position,
            intensity,
            shadows,
        } => (
            Light::Point {
                position,
                intensity: Vec3::ONE,
                shadows,
            },
            intensity,
        ),
        Light::Directional {
            direction,
            irradiance,
            shadows,
        } => (
            Light::Directional {
                direction,
                irradiance: Vec3::ONE,
                shadows,
            },
            irradiance,
        ),
    }
}

/// The overlay drawn over a lit image: the epicentre tinted with `colour`, the attenuation
/// ring more lightly, nothing past the cut, and every pixel on a boundary between zones in
/// `colour` itself.
pub fn overlay_image(
    zones: &[Option<Zone>],
    width: usize,
    height: usize,
    colour: [u8; 3],
) -> egui::ColorImage {
    let [r, g, b] = colour;
    let at = |x: usize, y: usize| zones[y * width + x];
    let pixels = (0..width * height)
        .map(|k| {
            let (x, y) = (k % width, k / width);
            let here = zones[k];
            let neighbours = [
                (x > 0).then(|| at(x - 1, y)),
                (x + 1 < width).then(|| at(x + 1, y)),
                (y > 0).then(|| at(x, y - 1)),
                (y + 1 < height).then(|| at(x, y + 1)),
            ];
            let boundary = here.is_some()
                && neighbours
                    .iter()
                    .flatten()
                    .any(|n| n.is_some() && *n != here);
            let alpha = match here {
                _ if boundary => 255,
                Some(Zone::Epicentre) => 110,
                Some(Zone::Attenuation) => 45,
                Some(Zone::Cut) | None => 0,
            };
            egui::Color32::from_rgba_unmultiplied(r, g, b, alpha)
        })
        .collect();
    egui::ColorImage::new([width, height], pixels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_classifier_splits_the_half_angle_at_merge_and_lim() {
        let c = ZoneClassifier::new(10.0, Some(30.0));
        assert_eq!(c.zone(9.9f32.to_radians().cos()), Zone::Epicentre);
        assert_eq!(c.zone(10.1f32.to_radians().cos()), Zone::Attenuation);
        assert_eq!(c.zone(29.9f32.to_radians().cos()), Zone::Attenuation);
        assert_eq!(c.zone(30.1f32.to_radians().cos()), Zone::Cut);
        assert_eq!(ZoneClassifier::new(10.0, None).zone(0.0), Zone::Attenuation);
        assert_eq!(HalfAngleProbe.eval_local(Vec3::X, -Vec3::X), Vec3::ZERO);
    }

    /// A BRDF reflecting each zone in one primary colour: the direct way to the zones, one
    /// render of the scene with all its lights (a pixel's largest channel names its zone).
    #[derive(Debug)]
    struct PrimaryPerZone(ZoneClassifier);

    impl Brdf for PrimaryPerZone {
        fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
            let Some(h) = (l + v).try_normalize() else {
                return Vec3::ZERO;
            };
            let mut primary = Vec3::ZERO;
            primary[self.0.zone(h.z).channel()] = 1.0;
            primary
        }
    }

    /// Under two lights of different colours (one point, one directional, shadows on), the
    /// map's zones are those of a render with a BRDF that reflects each zone in one primary
    /// colour, for two sets of boundaries from the same map, but at a few pixels on a
    /// boundary (where `cos θH` recovered from the render's ratio differs by rounding).
    #[test]
    fn the_maps_zones_are_those_of_a_primary_colour_render() {
        let mut scene = crate::views::lit_sphere::sphere_scene(30.0, 20.0, 96);
        scene.lights.push(Light::Point {
            position: Vec3::new(-2.0, 1.5, 3.0),
            intensity: Vec3::new(4.0, 9.0, 2.0),
            shadows: Some(true),
        });
        let (mesh, _) = scene.object.build_mesh().unwrap();
        let map = HalfAngleMap::new(&scene, &mesh).unwrap();
        for classifier in [
            ZoneClassifier::new(12.0, Some(35.0)),
            ZoneClassifier::new(25.0, None),
        ] {
            let mut direct = scene.clone();
            direct.samples_per_pixel = 1;
            let frame = render_mesh(
                &direct,
                &mesh,
                &PrimaryPerZone(classifier),
                None,
                RenderOptions::default(),
                &|_| {},
            );
            let want: Vec<Option<Zone>> =
                frame.pixels.iter().map(|&p| Zone::of_channels(p)).collect();
            let got = map.zones(&classifier);
            let zoned = want.iter().filter(|z| z.is_some()).count();
            let differ = got.iter().zip(&want).filter(|(a, b)| a != b).count();
            assert!(zoned > 2000, "{zoned} pixels in zones");
            assert!(differ <= zoned / 500, "{differ} of {zoned} pixels differ");
        }
    }

    #[test]
    fn the_lit_spheres_zones_are_rings_of_the_analytic_half_angle() {
        // Light from the camera (θ = 0): the half vector is the view axis, so a pixel's θH is
        // the angle of the sphere's normal from it, asin(r) at radius r of the unit sphere
        // (orthographic camera, 2.2 units high).
        let size = 128;
        let scene = crate::views::lit_sphere::sphere_scene(0.0, 0.0, size);
        let (mesh, _) = scene.object.build_mesh().unwrap();
        let (merge, lim) = (20.0, 45.0);
        let zones = HalfAngleMap::new(&scene, &mesh)
            .unwrap()
            .zones(&ZoneClassifier::new(merge, Some(lim)));
        let (mut checked, mut wrong) = (0, 0);
        for (k, zone) in zones.iter().enumerate() {
            let pixel = |i: usize| (i as f64 + 0.5) / f64::from(size) * 2.2 - 1.1;
            let (x, y) = (pixel(k % size as usize), pixel(k / size as usize));
            let r = (x * x + y * y).sqrt();
            if r > 0.97 {
                continue;
            }
            let theta_h = r.asin().to_degrees();
            if (theta_h - merge).abs() < 1.5 || (theta_h - lim).abs() < 1.5 {
                continue;
            }
            let expected = if theta_h < merge {
                Zone::Epicentre
            } else if theta_h < lim {
                Zone::Attenuation
            } else {
                Zone::Cut
            };
            checked += 1;
            wrong += usize::from(*zone != Some(expected));
        }
        assert!(checked > 8_000, "{checked}");
        assert!(
            wrong * 1000 <= checked,
            "{wrong} of {checked} pixels in the wrong zone"
        );
        let outside = zones[0];
        assert_eq!(outside, None, "the background belongs to no zone");
    }

    #[test]
    fn environment_light_has_no_zone_map() {
        let mut scene = crate::views::lit_sphere::sphere_scene(0.0, 0.0, 8);
        scene.environment = Some(brdfx_render::Environment::new(
            brdfx_render::EnvironmentSource::Sky(brdfx_render::Sky::default()),
        ));
        let (mesh, _) = scene.object.build_mesh().unwrap();
        assert!(HalfAngleMap::new(&scene, &mesh).is_err());
    }

    #[test]
    fn boundaries_are_opaque_and_the_cut_is_clear() {
        let zones = [
            Some(Zone::Epicentre),
            Some(Zone::Epicentre),
            Some(Zone::Attenuation),
        ]
        .into_iter()
        .chain([None, Some(Zone::Cut), Some(Zone::Cut)])
        .collect::<Vec<_>>();
        let image = overlay_image(&zones, 3, 2, [10, 20, 30]);
        let alpha: Vec<u8> = image.pixels.iter().map(|p| p.a()).collect();
        assert_eq!(alpha[0], 110, "epicentre inside");
        assert_eq!(alpha[1], 255, "epicentre beside the ring and the cut");
        assert_eq!(alpha[3], 0, "no zone");
        assert_eq!(alpha[5], 255, "the cut beside the ring");
    }
}
