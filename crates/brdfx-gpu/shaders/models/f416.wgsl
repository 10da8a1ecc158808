// The paper's combined model: diffuse/pi + specular * f_416(N.H) (Romanyuk et al. 2023).
// params: n@0 join@1 diffuse@2 specular@5 derived x_merge@8
// `join` picks how merge(n) is found: exact x*, the paper's chebyshev pieces or their pow2 form.
// x_merge depends on n and the rule only, so it is a derived slot: brdfx-core
// `TwoPieceLobe::x_merge`, found once per material, or brdf_f416_derive where only the
// declared parameters are given.
fn brdf_f416_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let lobe = lobe_f416(half_cosine(L, V), param(p, 0u), param(p, 8u));
    return lambert_term(param_rgb(p, 2u)) + param_rgb(p, 5u) * lobe;
}

// The block with x_merge filled in from n and the join rule.
fn brdf_f416_derive(p: ParamBlock) -> ParamBlock {
    return with_param(p, 8u, f416_x_merge(param(p, 0u), param_choice(p, 1u)));
}
