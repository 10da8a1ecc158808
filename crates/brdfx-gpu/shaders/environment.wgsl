// Image-based lighting in the GPU renderer: the WGSL twin of brdfx_render::environment::map
// (lookup, density and importance sampling of the latitude-longitude map; conventions there:
// +Y up, u = 0.5 + atan2(x, -z) / 2pi, v = acos(y) / pi, top row first, nearest texel, the map
// turned about +Y) and of brdfx_render::ibl::estimate. Needs sampling.wgsl, and from the
// including module: `env_texels: array<vec4<f32>>` (rgb, row-major), `distribution_table`
// (sampling.wgsl's layout of the map's Distribution2D), and `environment: Environment`.

struct Environment {
    // x: width, y: height (texels; 0 when the scene has no environment); z: strategy
    // (1 brdf, 2 light, 3 mis); w: 1 if the environment is shadowed by the mesh.
    size: vec4<u32>,
    // x: sin, y: cos of the map's rotation about +Y.
    turn: vec4<f32>,
    // x: the sample index of this pass; y, z: the tile's first pixel; w: the image's width.
    pass_info: vec4<u32>,
    // x: the seed of the random numbers.
    keys: vec4<u32>,
};

const ENV_PI: f32 = 3.14159265;

fn env_to_world(m: vec3<f32>) -> vec3<f32> {
    let s = environment.turn.x;
    let c = environment.turn.y;
    return vec3<f32>(m.x * c + m.z * s, m.y, -m.x * s + m.z * c);
}

fn env_to_map(d: vec3<f32>) -> vec3<f32> {
    let s = environment.turn.x;
    let c = environment.turn.y;
    return vec3<f32>(d.x * c - d.z * s, d.y, d.x * s + d.z * c);
}

fn env_direction_to_uv(m: vec3<f32>) -> vec2<f32> {
    let phi = atan2(m.x, -m.z);
    let theta = acos(clamp(m.y, -1.0, 1.0));
    return vec2<f32>(0.5 + phi * (0.5 / ENV_PI), theta / ENV_PI);
}

fn env_uv_to_direction(uv: vec2<f32>) -> vec3<f32> {
    let phi = 2.0 * ENV_PI * (uv.x - 0.5);
    let theta = ENV_PI * uv.y;
    return vec3<f32>(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

// Radiance from unit world direction d (nearest texel).
fn env_radiance(d: vec3<f32>) -> vec3<f32> {
    let uv = env_direction_to_uv(env_to_map(d));
    let w = environment.size.x;
    let h = environment.size.y;
    let i = min(u32(max(uv.x, 0.0) * f32(w)), w - 1u);
    let j = min(u32(max(uv.y, 0.0) * f32(h)), h - 1u);
    return env_texels[j * w + i].xyz;
}

// Density per unit solid angle of env_sample at unit world direction d.
fn env_pdf(d: vec3<f32>) -> f32 {
    let m = env_to_map(d);
    let sin_theta = sqrt(m.x * m.x + m.z * m.z);
    if (sin_theta <= 0.0) {
        return 0.0;
    }
    let uv = clamp(env_direction_to_uv(m), vec2<f32>(0.0), vec2<f32>(0.99999988));
    let pdf = distribution_pdf(0u, environment.size.x, environment.size.y, uv)
        / (2.0 * ENV_PI * ENV_PI * sin_theta);
    if (pdf < 3.0e38) {
        return pdf;
    }
    return 0.0;
}

// One estimate of the environment light reflected towards v_local at a point with frame
// (t, b, n); shadow rays leave from `base` (on the triangle), moved by `offset` to the side of
// the geometric normal `ng` they go to, as the point lights' do. The BRDF strategy draws from
// the material's sampling plan (brdf_sampling.wgsl), as the CPU draws from the model's sampler.
fn env_visible(d: vec3<f32>, base: vec3<f32>, ng: vec3<f32>, offset: f32) -> bool {
    if (environment.size.w == 0u) {
        return true;
    }
    let side = select(-ng, ng, dot3(ng, d) >= 0.0);
    return !occluded(base + side * offset, d, FAR);
}

fn env_estimate(v_local: vec3<f32>, t: vec3<f32>, b: vec3<f32>, n: vec3<f32>, base: vec3<f32>, ng: vec3<f32>, offset: f32, pixel: u32) -> vec3<f32> {
    let strategy = environment.size.z;
    let seed = environment.keys.x;
    let sample = environment.pass_info.x;
    var sum = vec3<f32>(0.0);
    if (strategy != 2u) {
        let drawn = brdf_sample(v_local, uniform_pair(seed, pixel, sample, 0u));
        let l = drawn.xyz;
        var pdf = 0.0;
        if (drawn.w != 0.0) {
            pdf = brdf_pdf(v_local, l);
        }
        let d = t * l.x + b * l.y + n * l.z;
        if (pdf > 0.0) {
            let radiance = env_radiance(d);
            if (any(radiance != vec3<f32>(0.0)) && env_visible(d, base, ng, offset)) {
                var w = 1.0;
                if (strategy == 3u) {
                    w = power_heuristic(pdf, env_pdf(d));
                }
                let contribution = shade_brdf(l, v_local) * radiance * (l.z * w / pdf);
                if (all(contribution < vec3<f32>(3.0e38))) {
                    sum += contribution;
                }
            }
        }
    }
    if (strategy != 1u) {
        let s = distribution_sample(0u, environment.size.x, environment.size.y,
            uniform_pair(seed, pixel, sample, 1u));
        let d = try_normalize(env_to_world(env_uv_to_direction(s.xy)));
        if (d.w != 0.0) {
            let pdf = env_pdf(d.xyz);
            let radiance = env_radiance(d.xyz);
            let l = vec3<f32>(dot3(d.xyz, t), dot3(d.xyz, b), dot3(d.xyz, n));
            if (pdf > 0.0 && l.z > 0.0 && any(radiance != vec3<f32>(0.0))) {
                let f = shade_brdf(l, v_local);
                if (any(f != vec3<f32>(0.0)) && env_visible(d.xyz, base, ng, offset)) {
                    var w = 1.0;
                    if (strategy == 3u) {
                        w = power_heuristic(pdf, brdf_pdf(v_local, l));
                    }
                    let contribution = f * radiance * (l.z * w / pdf);
                    if (all(contribution < vec3<f32>(3.0e38))) {
                        sum += contribution;
                    }
                }
            }
        }
    }
    return sum;
}
