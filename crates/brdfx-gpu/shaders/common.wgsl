// brdfx shader library: shared definitions.
//
// Conventions (as in brdfx-core): local shading frame with the normal +Z, the tangent +X and the
// bitangent +Y; L (towards the light) and V (towards the viewer) point away from the surface;
// f(L, V) is linear RGB in 1/sr and excludes the cosine factor N.L.
//
// Parameter layout: a model's parameters are the flat f32 block of
// `ParamValues::to_floats()` in declaration order (float -> 1 slot, bool -> 1 slot holding 0 or 1,
// colour -> 3 slots, choice -> 1 slot holding the option index), packed four to a vec4:
// slot i lives in p[i / 4][i % 4]. 16 vec4s = 64 slots, more than any model needs.
// A model may follow its parameters with derived slots (`Brdf::shader_constants`, values found
// once per material, named after `derived` in its `// params:` line); its brdf_<id>_derive(p)
// fills them from the parameters for code that receives only those.

const PI: f32 = 3.14159265358979;
const FRAC_1_PI: f32 = 0.318309886183791;

alias ParamBlock = array<vec4<f32>, 16>;

// Slot `i` of the parameter block.
fn param(p: ParamBlock, i: u32) -> f32 {
    return p[i >> 2u][i & 3u];
}

// The block with slot `i` set to `x`.
fn with_param(p: ParamBlock, i: u32, x: f32) -> ParamBlock {
    var q = p;
    q[i >> 2u][i & 3u] = x;
    return q;
}

// Slots `i`, `i + 1`, `i + 2` of the parameter block (a colour).
fn param_rgb(p: ParamBlock, i: u32) -> vec3<f32> {
    return vec3<f32>(param(p, i), param(p, i + 1u), param(p, i + 2u));
}

// Slot `i` read as a choice index.
fn param_choice(p: ParamBlock, i: u32) -> u32 {
    return u32(max(param(p, i), 0.0) + 0.5);
}

// Whether x is neither infinite nor NaN, from its bits (immune to fast-math comparisons).
fn is_finite_f32(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

fn is_finite_vec3(v: vec3<f32>) -> bool {
    return is_finite_f32(v.x) && is_finite_f32(v.y) && is_finite_f32(v.z);
}

// The dot product, cross product, length and normalisation below are spelled out in glam's
// order of operations (brdfx-core's CPU vectors) rather than WGSL's built-ins, so that GPU and
// CPU round alike: some models amplify one ulp of N.H by the shininess n.
fn dot3(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

fn cross3(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y);
}

fn length3(v: vec3<f32>) -> f32 {
    return sqrt(dot3(v, v));
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length3(v));
}

// `v / |v|`, or the zero vector when `v` is zero or not finite (glam's `try_normalize`).
fn try_normalize(v: vec3<f32>) -> vec4<f32> {
    let rcp = 1.0 / length3(v);
    if (is_finite_f32(rcp) && rcp > 0.0) {
        return vec4<f32>(v * rcp, 1.0);
    }
    return vec4<f32>(0.0);
}

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// Mirror of d about the normal +Z.
fn mirror(d: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(-d.x, -d.y, d.z);
}

// The angle between two non-zero vectors, accurate near 0 and pi.
fn angle_between(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return atan2(length3(cross3(a, b)), dot3(a, b));
}

// (polar angle, azimuth in (-pi, pi]) of a unit vector, the polar angle by atan2 (accurate near
// the pole, where acos is not); azimuth 0 on the pole, as Rust's atan2(0, 0) gives (WGSL leaves
// atan2(0, 0) undefined; lavapipe gives 3 pi / 4).
fn polar_angles(d: vec3<f32>) -> vec2<f32> {
    var phi = 0.0;
    if (d.x != 0.0 || d.y != 0.0) {
        phi = atan2(d.y, d.x);
    }
    return vec2<f32>(atan2(sqrt(d.x * d.x + d.y * d.y), d.z), phi);
}

// d rotated by angle about +Z.
fn rotate_z(d: vec3<f32>, angle: f32) -> vec3<f32> {
    let s = sin(angle);
    let c = cos(angle);
    return vec3<f32>(c * d.x - s * d.y, s * d.x + c * d.y, d.z);
}

// The cosine N.H of the normalised half vector.
fn half_cosine(L: vec3<f32>, V: vec3<f32>) -> f32 {
    return unit(L + V).z;
}
