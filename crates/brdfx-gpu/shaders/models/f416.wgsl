// The paper's combined model: diffuse/pi + specular * f_416(N.H) (Romanyuk et al. 2023);
// `join` picks how merge(n) is found (0 exact, 1 Chebyshev pieces, 2 power-of-two pieces).
// x_merge depends on n and the rule only: an engine computes it once per material (brdfx-core
// `TwoPieceLobe::x_merge`) and calls lobe_f416 directly; here it is found per call so that the
// function needs nothing but the parameter block.
// params: n@0 join@1 diffuse@2 specular@5
fn brdf_f416_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let n = param(p, 0u);
    let x_merge = f416_x_merge(n, param_choice(p, 1u));
    let lobe = lobe_f416(half_cosine(L, V), n, x_merge);
    return lambert_term(param_rgb(p, 2u)) + param_rgb(p, 5u) * lobe;
}
