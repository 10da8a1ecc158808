// The GPU renderer's vertex and fragment shaders (see brdfx_gpu::renderer): the CPU renderer's
// shading (brdfx_render::shade) per pixel, with shadow rays through the CPU's BVH. Needs, from
// the including module: shade_brdf(L, V), the sampling and environment code, BVH_STACK_SIZE.
struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: the pinhole's position; w: 1 for a pinhole, 0 for an orthographic camera.
    eye: vec4<f32>,
    // xyz: unit direction towards an orthographic camera.
    towards_camera: vec4<f32>,
    // x: lights in this pass's light buffer; y: BVH nodes (0 when no light casts shadows);
    // z: 1 if the shading frame's tangent follows the mesh (anisotropic models), else 0.
    counts: vec4<u32>,
    // x: how far off the surface shadow rays start (brdfx_render::shade::shadow_offset).
    shadow: vec4<f32>,
};

struct GpuLight {
    // xyz: a point light's position or a directional light's unit direction towards it;
    // w: 0 for a point light, 1 for a directional one.
    where_: vec4<f32>,
    // xyz: radiant intensity (W/sr) or irradiance (W/m^2); w: 1 if it casts shadows, else 0.
    power: vec4<f32>,
};

// brdfx_render::bvh::BvhNode.
struct BvhNode {
    min: vec3<f32>,
    start_or_right: u32,
    max: vec3<f32>,
    count: u32,
};

// The largest f32: the shadow ray's length towards a directional light (infinite on the CPU;
// no decision differs for a finite ray this long). Written below f32::MAX's shortest decimal
// form (3.40282347e38, which exceeds it): browsers' WGSL compilers refuse a literal beyond
// the largest f32 instead of rounding it; this one rounds to f32::MAX.
const FAR: f32 = 3.4028234e38;

@group(0) @binding(0) var<uniform> globals: Globals;
@group(0) @binding(2) var<storage, read> lights: array<GpuLight>;
// The vertex buffer of the mesh chunk being drawn: 12 floats a vertex (position, normal,
// tangent, face normal), three vertices a triangle.
@group(0) @binding(3) var<storage, read> mesh: array<f32>;
@group(0) @binding(4) var<storage, read> bvh_nodes: array<BvhNode>;
// Three a triangle: a, b - a, c - a.
@group(0) @binding(5) var<storage, read> bvh_triangles: array<vec4<f32>>;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) face_normal: vec3<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) @interpolate(flat) face_normal: vec3<f32>,
    @location(4) @interpolate(flat) triangle: u32,
    // The weights (u, v) of the triangle's second and third corners.
    @location(5) barycentric: vec2<f32>,
};

@vertex
fn vs_main(v: VertexIn, @builtin(vertex_index) index: u32) -> VertexOut {
    var out: VertexOut;
    out.clip = globals.view_proj * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.tangent = v.tangent;
    out.face_normal = v.face_normal;
    out.triangle = index / 3u;
    let corner = index % 3u;
    out.barycentric = vec2<f32>(select(0.0, 1.0, corner == 1u), select(0.0, 1.0, corner == 2u));
    return out;
}

fn mesh_vec3(at: u32) -> vec3<f32> {
    return vec3<f32>(mesh[at], mesh[at + 1u], mesh[at + 2u]);
}

// brdfx-render's `Shader::shadow_origin`: p lifted onto the smooth surface (Hanika 2021),
// kept only on the side ng faces; `weights` are the corners' (1 - u - v, u, v).
fn shadow_origin(triangle: u32, weights: vec3<f32>, p: vec3<f32>, ng: vec3<f32>) -> vec3<f32> {
    var lifted = vec3<f32>(0.0);
    for (var j = 0u; j < 3u; j++) {
        let at = 12u * (3u * triangle + j);
        let q = mesh_vec3(at);
        let n = mesh_vec3(at + 3u);
        lifted = lifted + weights[j] * (p - n * dot3(p - q, n));
    }
    if (dot3(lifted - p, ng) > 0.0) {
        return lifted;
    }
    return p;
}

// brdfx-render's `slab_hit`.
fn slab_hit(node: BvhNode, origin: vec3<f32>, inv: vec3<f32>, t_max: f32) -> bool {
    let t0 = (node.min - origin) * inv;
    let t1 = (node.max - origin) * inv;
    let lo = min(t0, t1);
    let hi = max(t0, t1);
    let near = max(max(lo.x, max(lo.y, lo.z)), 0.0);
    let far = min(min(hi.x, min(hi.y, hi.z)), t_max);
    return near <= far;
}

// brdfx-render's `segment_hits_triangle` (Moller-Trumbore), t in (0, t_max).
fn segment_hits_triangle(index: u32, origin: vec3<f32>, direction: vec3<f32>, t_max: f32) -> bool {
    let a = bvh_triangles[3u * index].xyz;
    let e1 = bvh_triangles[3u * index + 1u].xyz;
    let e2 = bvh_triangles[3u * index + 2u].xyz;
    let p = cross3(direction, e2);
    let det = dot3(e1, p);
    if (abs(det) < 1e-20) {
        return false;
    }
    let inv = 1.0 / det;
    let tvec = origin - a;
    let u = dot3(tvec, p) * inv;
    if (!(u >= 0.0 && u <= 1.0)) {
        return false;
    }
    let q = cross3(tvec, e1);
    let v = dot3(direction, q) * inv;
    if (v < 0.0 || u + v > 1.0) {
        return false;
    }
    let t = dot3(e2, q) * inv;
    return t > 0.0 && t < t_max;
}

// brdfx-render's `Bvh::occluded`: whether any triangle meets origin + t direction, t in
// (0, t_max).
fn occluded(origin: vec3<f32>, direction: vec3<f32>, t_max: f32) -> bool {
    if (globals.counts.y == 0u) {
        return false;
    }
    let inv = 1.0 / direction;
    var stack: array<u32, BVH_STACK_SIZE>;
    stack[0] = 0u;
    var top = 1u;
    while (top > 0u) {
        top -= 1u;
        let index = stack[top];
        let node = bvh_nodes[index];
        if (!slab_hit(node, origin, inv, t_max)) {
            continue;
        }
        if (node.count > 0u) {
            for (var k = node.start_or_right; k < node.start_or_right + node.count; k++) {
                if (segment_hits_triangle(k, origin, direction, t_max)) {
                    return true;
                }
            }
        } else if (top + 2u <= BVH_STACK_SIZE) {
            stack[top] = node.start_or_right;
            stack[top + 1u] = index + 1u;
            top += 2u;
        }
    }
    return false;
}

// brdfx-render's `orthogonal_tangent(n, X)`: X projected off n, else the least aligned axis.
fn orthogonal_tangent(n: vec3<f32>) -> vec3<f32> {
    let preferred = vec3<f32>(1.0, 0.0, 0.0);
    let t = try_normalize(preferred - n * dot3(n, preferred));
    if (t.w != 0.0) {
        return t.xyz;
    }
    let a = abs(n);
    var axis = vec3<f32>(0.0, 0.0, 1.0);
    if (a.x <= a.y && a.x <= a.z) {
        axis = vec3<f32>(1.0, 0.0, 0.0);
    } else if (a.y <= a.z) {
        axis = vec3<f32>(0.0, 1.0, 0.0);
    }
    let u = try_normalize(axis - n * dot3(n, axis));
    if (u.w != 0.0) {
        return u.xyz;
    }
    return vec3<f32>(1.0, 0.0, 0.0);
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let p = in.world;
    let normal = try_normalize(in.normal);
    var n = normal.xyz;
    var view = globals.towards_camera.xyz;
    if (globals.eye.w != 0.0) {
        view = try_normalize(globals.eye.xyz - p).xyz;
    }
    var ng = in.face_normal;
    if (normal.w == 0.0) {
        n = ng;
    }
    if (dot3(ng, n) < 0.0) {
        ng = -ng;
    }
    if (dot3(ng, view) < 0.0) {
        n = -n;
        ng = -ng;
    }
    var t = vec3<f32>(0.0);
    var b = vec3<f32>(0.0);
    if (globals.counts.z != 0u) {
        let projected = try_normalize(in.tangent - n * dot3(n, in.tangent));
        t = projected.xyz;
        if (projected.w == 0.0) {
            t = orthogonal_tangent(n);
        }
        b = cross3(n, t);
    } else {
        // The CPU renderer's frame for isotropic models (brdf_sampling.wgsl).
        let frame = orthonormal_pair(n);
        t = frame[0];
        b = frame[1];
    }
    let v_local = vec3<f32>(dot3(view, t), dot3(view, b), dot3(view, n));
    var radiance = vec3<f32>(0.0);
    let offset = globals.shadow.x;
    let weights = vec3<f32>(1.0 - in.barycentric.x - in.barycentric.y, in.barycentric);
    for (var k = 0u; k < globals.counts.x; k++) {
        let light = lights[k];
        var towards = light.where_.xyz;
        var irradiance = light.power.xyz;
        var distance = FAR;
        if (light.where_.w == 0.0) {
            let d = light.where_.xyz - p;
            let d2 = dot3(d, d);
            if (d2 <= 0.0) {
                continue;
            }
            distance = sqrt(d2);
            let inv_dist = 1.0 / distance;
            towards = d * inv_dist;
            irradiance = light.power.xyz * (inv_dist * inv_dist);
        }
        let cos_l = dot3(n, towards);
        if (cos_l <= 0.0 || v_local.z <= 0.0) {
            continue;
        }
        if (light.power.w != 0.0) {
            let side = select(-ng, ng, dot3(ng, towards) >= 0.0);
            let origin = shadow_origin(in.triangle, weights, p, ng) + side * offset;
            if (occluded(origin, towards, distance - 2.0 * offset)) {
                continue;
            }
        }
        let l_local = vec3<f32>(dot3(towards, t), dot3(towards, b), dot3(towards, n));
        let f = shade_brdf(l_local, v_local);
        radiance += f * irradiance * cos_l;
    }
    if (environment.size.z != 0u && v_local.z > 0.0) {
        let info = environment.pass_info;
        let pixel = (u32(in.clip.y) + info.z) * info.w + u32(in.clip.x) + info.y;
        let base = shadow_origin(in.triangle, weights, p, ng);
        radiance += env_estimate(v_local, t, b, n, base, ng, offset, pixel);
    }
    return vec4<f32>(radiance, 1.0);
}
