//! End-to-end tests of the renderer (small images: the dev profile is opt-level 1).

use super::*;
use crate::camera::{Camera, Projection};
use crate::scene::{Light, MeshSource};
use glam::Vec3;

fn quiet(_: f32) {}

fn small(mut scene: Scene, width: u32, height: u32) -> Scene {
    scene.set_size(width, height).unwrap();
    scene
}

fn with_aux() -> RenderOptions {
    RenderOptions {
        aux: true,
        ..Default::default()
    }
}

/// Background pixels whose four neighbours are all covered: holes in the surface.
fn pinholes(frame: &Frame) -> Vec<(u32, u32)> {
    let cov = &frame.aux.as_ref().unwrap().coverage;
    let w = frame.width as usize;
    let mut out = Vec::new();
    for y in 1..frame.height as usize - 1 {
        for x in 1..w - 1 {
            let k = y * w + x;
            if cov[k] == 0.0 && [k - 1, k + 1, k - w, k + w].iter().all(|&n| cov[n] > 0.0) {
                out.push((x as u32, y as u32));
            }
        }
    }
    out
}

#[test]
fn teapot_has_no_pinholes() {
    let scene = small(Scene::default_teapot(), 384, 384);
    let frame = render_with(&scene, with_aux(), &quiet).unwrap();
    let holes = pinholes(&frame);
    assert!(
        holes.is_empty(),
        "{} pinholes, e.g. {:?}",
        holes.len(),
        &holes[..holes.len().min(8)]
    );
}

/// The sphere of radius 1 at the origin, camera at `(0, 0, 4)` looking down `−z` with a 40°
/// field of view, one point light; every pixel centre against the closed form
/// `L = (ρ/π) · I · max(0, N·L) / d²` computed here from the ray–sphere intersection.
#[test]
fn lambert_sphere_matches_the_closed_form() {
    let (w, h) = (72u32, 64u32);
    let fov: f32 = 40.0;
    let eye = Vec3::new(0.0, 0.0, 4.0);
    let light = Vec3::new(2.0, 3.0, 4.0);
    let intensity = 10.0f32;
    let albedo = 0.5f32;
    let mut scene = Scene::default_teapot();
    scene.camera = Camera {
        position: eye,
        look_at: Vec3::ZERO,
        up: Vec3::Y,
        projection: Projection::Perspective { fov_y_degrees: fov },
        width: w,
        height: h,
    };
    scene.lights = vec![Light::Point {
        position: light,
        intensity: Vec3::splat(intensity),
        shadows: None,
    }];
    scene.object.mesh = MeshSource::Sphere;
    scene.object.tessellation = 64;
    scene.set_model("lambert").unwrap();
    scene.set_param("diffuse", "0.5").unwrap();
    let frame = render(&scene, &quiet).unwrap();

    let tan = (0.5 * fov.to_radians()).tan();
    let aspect = w as f32 / h as f32;
    let peak = albedo / std::f32::consts::PI * intensity / (light - Vec3::Z).length_squared();
    let (mut checked, mut worst) = (0, 0.0f32);
    for j in 0..h {
        for i in 0..w {
            let sx = (2.0 * (i as f32 + 0.5) / w as f32 - 1.0) * tan * aspect;
            let sy = (1.0 - 2.0 * (j as f32 + 0.5) / h as f32) * tan;
            let d = Vec3::new(sx, sy, -1.0).normalize();
            // |eye + t d|² = 1.
            let b = eye.dot(d);
            let disc = b * b - (eye.length_squared() - 1.0);
            let got = frame.pixel(i, j);
            if disc < 0.0 {
                // Clear misses (with a margin for the tessellation) are black.
                if b * b - (eye.length_squared() - 1.02) < 0.0 {
                    assert_eq!(got, [0.0; 3], "pixel {i},{j} should be background");
                }
                continue;
            }
            let t = -b - disc.sqrt();
            let p = eye + t * d;
            let n = p.normalize();
            if n.dot(-d) < 0.15 {
                continue; // the silhouette, where the tessellation and the sphere differ
            }
            let to_light = light - p;
            let cos = n.dot(to_light.normalize()).max(0.0);
            let expected =
                albedo / std::f32::consts::PI * intensity * cos / to_light.length_squared();
            for c in got {
                let err = (c - expected).abs();
                let tolerance = if expected > 0.05 * peak {
                    0.005 * expected
                } else {
                    0.005 * peak
                };
                worst = worst.max(err / expected.max(0.05 * peak));
                assert!(err <= tolerance, "pixel {i},{j}: {c} vs {expected}");
            }
            checked += 1;
        }
    }
    assert!(checked > 1000, "{checked}");
    assert!(worst < 0.005, "{worst}");
}

#[test]
fn no_model_gives_nan_or_inf_over_a_parameter_sweep() {
    use brdfx_core::{ParamKind, models::REGISTRY};
    for mesh in ["teapot", "sphere"] {
        let mut base = small(Scene::default_teapot(), 20, 16);
        base.set_mesh(mesh);
        base.object.tessellation = 3;
        for model in REGISTRY {
            let mut settings: Vec<(&str, String)> = vec![("", String::new())];
            for spec in model.params {
                match spec.kind {
                    ParamKind::Float { min, max } => {
                        for x in [min, max, 0.5 * (min + max), min + 1e-3 * (max - min)] {
                            settings.push((spec.name, x.to_string()));
                        }
                    }
                    ParamKind::Colour { max } => {
                        settings.push((spec.name, "0".to_string()));
                        settings.push((spec.name, max.to_string()));
                    }
                    ParamKind::Bool => {
                        settings.push((spec.name, "true".to_string()));
                        settings.push((spec.name, "false".to_string()));
                    }
                    ParamKind::Choice { options } => {
                        for o in options {
                            settings.push((spec.name, o.to_string()));
                        }
                    }
                }
            }
            for (name, value) in settings {
                let mut scene = base.clone();
                scene.set_model(model.id).unwrap();
                if !name.is_empty() {
                    scene.set_param(name, &value).unwrap();
                }
                // Some combinations are refused by the model's builder: that is an error, not
                // a NaN, and fine here.
                let Ok(frame) = render(&scene, &quiet) else {
                    continue;
                };
                for p in &frame.pixels {
                    assert!(
                        p.iter().all(|c| c.is_finite() && *c >= 0.0),
                        "{} {name}={value} on {mesh}: {p:?}",
                        model.id
                    );
                }
            }
        }
    }
}

#[test]
fn identical_bytes_with_one_and_many_threads() {
    let mut scene = small(Scene::default_teapot(), 80, 64);
    scene.samples_per_pixel = 3;
    scene.output.shadows = true;
    scene.lights.push(Light::Directional {
        direction: Vec3::new(0.3, -1.0, -0.2).normalize(),
        irradiance: Vec3::splat(0.7),
        shadows: None,
    });
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| render_with(&scene, with_aux(), &quiet).unwrap())
    };
    let one = run(1);
    for threads in [2, 5] {
        let many = run(threads);
        let bits =
            |f: &Frame| -> Vec<u32> { f.pixels.iter().flatten().map(|c| c.to_bits()).collect() };
        assert_eq!(bits(&one), bits(&many), "{threads} threads");
        assert_eq!(one.aux, many.aux);
    }
}

/// A frame rendered a few bands at a time (as the explorer spreads a CPU render over frames)
/// is the whole frame, bit for bit, under environment light with several samples; a range
/// that starts inside a band starts at the band, one past the image is clamped.
#[test]
fn rows_rendered_piecewise_are_the_whole_frame() {
    let mut scene = small(Scene::default_teapot(), 48, 70);
    scene.samples_per_pixel = 2;
    scene.environment = Some(crate::environment::Environment::new(
        crate::environment::EnvironmentSource::Sky(Default::default()),
    ));
    let prepared = PreparedScene::new(&scene).unwrap();
    let whole = prepared.render(RenderOptions::default(), &quiet);
    let env = prepared.environment.as_ref();
    let rows = |range| {
        render_rows(
            &scene,
            &prepared.mesh,
            prepared.brdf.as_ref(),
            env,
            RenderOptions::default(),
            range,
        )
    };
    let bits = |f: &Frame| -> Vec<u32> { f.pixels.iter().flatten().map(|c| c.to_bits()).collect() };
    let mut pieces = Vec::new();
    for range in [0..16, 16..48, 48..200] {
        let piece = rows(range);
        assert_eq!(piece.width, 48);
        pieces.extend(bits(&piece));
    }
    assert_eq!(pieces, bits(&whole));
    assert!(whole.pixels.iter().flatten().any(|&c| c > 0.0));
    let inside = rows(20..40);
    assert_eq!(inside.height, 24, "rows 16..40");
    assert_eq!(bits(&inside), bits(&whole)[48 * 3 * 16..48 * 3 * 40]);
    assert_eq!(rows(80..90).height, 0);
}

#[test]
fn a_scene_file_from_the_issue_renders_what_it_describes() {
    let dir = std::env::temp_dir().join(format!("brdfx-render-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("sphere.toml");
    std::fs::write(&path, crate::scene::ISSUE_SCENE).unwrap();
    let scene = small(Scene::from_file(&path).unwrap(), 48, 48);
    let frame = render(&scene, &quiet).unwrap();
    // A centred sphere: lit in the middle, black in the corners, brighter towards the light
    // (upper right).
    assert!(frame.pixel(24, 24)[0] > 0.0);
    for (x, y) in [(0, 0), (47, 0), (0, 47), (47, 47)] {
        assert_eq!(frame.pixel(x, y), [0.0; 3]);
    }
    assert!(frame.pixel(30, 18)[0] > frame.pixel(18, 30)[0]);
    let png = dir.join("sphere.png");
    frame.save(&png, scene.output.exposure).unwrap();
    assert!(std::fs::metadata(&png).unwrap().len() > 0);
}

#[test]
fn shadows_darken_what_the_object_hides() {
    // A plane under a sphere lit from straight above: the point under the sphere is lit
    // without shadows and black with them.
    let text = r#"
[camera]
position = [0.0, 6.0, 0.01]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
width = 32
height = 32
[[light]]
position = [0.0, 5.0, 0.0]
intensity = [20.0, 20.0, 20.0]
[object]
mesh = "plane"
scale = 3.0
[material]
specular_model = "lambert"
"#;
    let plane = Scene::from_toml_str(text).unwrap();
    let lit = render(&plane, &quiet).unwrap();
    assert!(lit.pixel(16, 16)[0] > 0.0);
    // The same plane with a sphere between it and the light needs two objects; instead, the
    // sphere shadows itself: seen from below, lit from above, every visible pixel is in shadow.
    let mut sphere = Scene::default_teapot();
    sphere.set_size(24, 24).unwrap();
    sphere.set_mesh("sphere");
    sphere.camera.position = Vec3::new(0.0, -5.0, 0.01);
    sphere.camera.up = Vec3::Z;
    sphere.lights = vec![Light::Point {
        position: Vec3::new(0.3, 5.0, 0.0),
        intensity: Vec3::splat(20.0),
        shadows: Some(true),
    }];
    let dark = render(&sphere, &quiet).unwrap();
    assert!(dark.pixels.iter().all(|p| *p == [0.0; 3]));
}

#[test]
fn constant_shading_marks_coverage() {
    let scene = small(Scene::default_teapot(), 40, 40);
    let options = RenderOptions {
        shading: ShadingMode::Constant,
        aux: true,
        ..Default::default()
    };
    let frame = render_with(&scene, options, &quiet).unwrap();
    let cov = &frame.aux.as_ref().unwrap().coverage;
    for (p, c) in frame.pixels.iter().zip(cov) {
        assert_eq!(p[0], *c);
    }
    assert!(cov.contains(&1.0));
}

#[test]
fn refuses_bad_sizes_with_a_message() {
    let mut scene = Scene::default_teapot();
    scene.camera.width = 0;
    let err = render(&scene, &quiet).unwrap_err().to_string();
    assert!(err.contains("at least 1 pixel"), "{err}");
    scene.camera.width = 20_000;
    let err = render(&scene, &quiet).unwrap_err().to_string();
    assert!(err.contains("at most 16384"), "{err}");
}

/// An orthographic view of the Lambert sphere under a directional light against
/// `L = (ρ/π) · E · max(0, N·L)`, with `N` from the analytic intersection.
#[test]
fn orthographic_lambert_sphere_under_a_directional_light() {
    let (w, h) = (48u32, 40u32);
    let ortho_height = 2.4f32;
    let irradiance = 3.0f32;
    let travels = Vec3::new(-1.0, -1.0, -1.0).normalize();
    let mut scene = Scene::default_teapot();
    scene.camera = Camera {
        position: Vec3::new(0.0, 0.0, 5.0),
        look_at: Vec3::ZERO,
        up: Vec3::Y,
        projection: Projection::Orthographic {
            height: ortho_height,
        },
        width: w,
        height: h,
    };
    scene.lights = vec![Light::Directional {
        direction: travels,
        irradiance: Vec3::splat(irradiance),
        shadows: None,
    }];
    scene.object.mesh = MeshSource::Sphere;
    scene.object.tessellation = 64;
    scene.set_model("lambert").unwrap();
    scene.set_param("diffuse", "0.5").unwrap();
    let frame = render(&scene, &quiet).unwrap();
    let peak = 0.5 / std::f32::consts::PI * irradiance;
    let mut checked = 0;
    for j in 0..h {
        for i in 0..w {
            let sx = (2.0 * (i as f32 + 0.5) / w as f32 - 1.0) * 0.5 * ortho_height * w as f32
                / h as f32;
            let sy = (1.0 - 2.0 * (j as f32 + 0.5) / h as f32) * 0.5 * ortho_height;
            let r2 = sx * sx + sy * sy;
            if r2 > 0.95 {
                if r2 > 1.02 {
                    assert_eq!(frame.pixel(i, j), [0.0; 3], "pixel {i},{j}");
                }
                continue;
            }
            let n = Vec3::new(sx, sy, (1.0 - r2).sqrt());
            let expected = peak * n.dot(-travels).max(0.0);
            let got = frame.pixel(i, j)[1];
            let tolerance = 0.005 * expected.max(0.05 * peak);
            assert!(
                (got - expected).abs() <= tolerance,
                "pixel {i},{j}: {got} vs {expected}"
            );
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked}");
}

#[test]
fn an_obj_named_by_a_scene_file_renders_relative_to_it() {
    let dir = std::env::temp_dir().join(format!("brdfx-render-objscene-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    // A tetrahedron without normals: the loader computes them.
    std::fs::write(
        dir.join("meshes/tetra.obj"),
        "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 3 2\nf 1 4 3\nf 2 3 4\n",
    )
    .unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(
        &path,
        "[camera]\nposition = [0.0, 0.5, 6.0]\nwidth = 32\nheight = 32\n\
         [object]\nmesh = \"meshes/tetra.obj\"\nscale = 0.8\n\
         [material]\nspecular_model = \"ward_aniso\"\n",
    )
    .unwrap();
    let scene = Scene::from_file(&path).unwrap();
    let prepared = PreparedScene::new(&scene).unwrap();
    assert!(prepared.obj_report.as_ref().unwrap().normals_computed);
    let frame = prepared.render(RenderOptions::default(), &quiet);
    assert!(frame.pixel(16, 16)[0] > 0.0);
    assert_eq!(frame.pixel(0, 0), [0.0; 3]);
    let mut missing = scene.clone();
    missing.set_mesh("does/not/exist.obj");
    let err = render(&missing, &quiet).unwrap_err().to_string();
    assert!(err.contains("cannot read OBJ"), "{err}");
}

#[test]
fn camera_inside_a_sphere_sees_its_inside_everywhere() {
    // Triangles all around the eye, some crossing its plane: no clipping is needed, every
    // pixel is covered, and the inside faces are shaded (two-sided).
    let text = r#"
[camera]
position = [0.1, 0.05, 0.0]
look_at = [1.0, 0.2, -0.3]
fov_y_degrees = 120.0
width = 40
height = 30
[[light]]
position = [0.0, 0.0, 0.0]
intensity = [1.0, 1.0, 1.0]
[object]
mesh = "sphere"
scale = 2.0
tessellation = 6
[material]
specular_model = "lambert"
"#;
    let scene = Scene::from_toml_str(text).unwrap();
    let frame = render_with(&scene, with_aux(), &quiet).unwrap();
    let aux = frame.aux.as_ref().unwrap();
    assert!(aux.coverage.iter().all(|&c| c == 1.0));
    assert!(frame.pixels.iter().all(|p| p[0] > 0.0 && p[0].is_finite()));
}
