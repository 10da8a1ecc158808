// The combined lobe f_ab: f_a in the epicentre, f_b beyond, joined where f_b - f_a = 1/128
// (brdfx's generalisation of f_416). `a` and `b` are member indices 0..5 (a = 2..64).
// params: n@0 a@1 b@2 diffuse@3 specular@6 derived x_merge@9
// x_merge depends on n, a and b only, so it is a derived slot: brdfx-core
// `TwoPieceLobe::x_merge`, found once per material, or brdf_fab_derive where only the
// declared parameters are given.
fn brdf_fab_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let lobe = lobe_two_piece(fab_member(p, 1u), fab_member(p, 2u), half_cosine(L, V), param(p, 0u), param(p, 9u));
    return lambert_term(param_rgb(p, 3u)) + param_rgb(p, 6u) * lobe;
}

// The member index in slot `i` (a or b), clamped to the family.
fn fab_member(p: ParamBlock, i: u32) -> u32 {
    return min(param_choice(p, i), 5u);
}

// The block with x_merge filled in from n, a and b (the exact join).
fn brdf_fab_derive(p: ParamBlock) -> ParamBlock {
    let x_star = JOIN_X_PAIRS[fab_member(p, 1u) * 6u + fab_member(p, 2u)];
    return with_param(p, 9u, x_merge_exact(x_star, param(p, 0u)));
}
