// Colormaps for scalar fields, t in [0, 1].
//
// viridis: nine samples of matplotlib's viridis (van der Walt and Smith, CC0), joined
// linearly; perceptually uniform, readable in grey and by colour-blind readers.
vec3 viridis(float t) {
    const vec3 stops[9] = vec3[9](
        vec3(0.267, 0.005, 0.329), vec3(0.283, 0.141, 0.458), vec3(0.254, 0.265, 0.530),
        vec3(0.207, 0.372, 0.553), vec3(0.164, 0.471, 0.558), vec3(0.128, 0.567, 0.551),
        vec3(0.135, 0.659, 0.518), vec3(0.478, 0.821, 0.318), vec3(0.993, 0.906, 0.144));
    float x = clamp(t, 0.0, 1.0) * 8.0;
    int k = min(int(x), 7);
    return mix(stops[k], stops[k + 1], x - float(k));
}

// Blue - white - red for signed quantities (t = 0.5 is zero).
vec3 diverging(float t) {
    vec3 blue = vec3(0.230, 0.299, 0.754), white = vec3(0.865), red = vec3(0.706, 0.016, 0.150);
    float x = clamp(t, 0.0, 1.0);
    return x < 0.5 ? mix(blue, white, x * 2.0) : mix(white, red, x * 2.0 - 1.0);
}

// 0 viridis, 1 grey, 2 diverging: the order of the `colormap` parameter's choices.
vec3 colormap(int which, float t) {
    if (which == 1) return vec3(clamp(t, 0.0, 1.0));
    if (which == 2) return diverging(t);
    return viridis(t);
}
