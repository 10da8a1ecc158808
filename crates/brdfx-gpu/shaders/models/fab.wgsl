// The combined lobe f_ab: f_a in the epicentre, f_b beyond, joined where f_b - f_a = 1/128
// (brdfx's generalisation of f_416). `a` and `b` are member indices 0..5 (a = 2..64).
// params: n@0 a@1 b@2 diffuse@3 specular@6
fn brdf_fab_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let n = param(p, 0u);
    let near = min(param_choice(p, 1u), 5u);
    let far = min(param_choice(p, 2u), 5u);
    let x_merge = x_merge_exact(JOIN_X_PAIRS[near * 6u + far], n);
    let lobe = lobe_two_piece(near, far, half_cosine(L, V), n, x_merge);
    return lambert_term(param_rgb(p, 3u)) + param_rgb(p, 6u) * lobe;
}
