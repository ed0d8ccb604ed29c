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

// [listing blackbody]
// Black body: the colours of a glowing body as it heats, black - dark red - orange - yellow -
// white (chapter 03's fire). Hand-picked stops whose luminance (0.2126 R + 0.7152 G + 0.0722 B)
// rises from 0 to 1 at every stop, so the map is monotone in brightness and black at t = 0.
vec3 blackbody(float t) {
    const vec3 stops[7] = vec3[7](
        vec3(0.0, 0.0, 0.0), vec3(0.45, 0.02, 0.0), vec3(0.80, 0.14, 0.0), vec3(0.98, 0.45, 0.02),
        vec3(1.0, 0.75, 0.20), vec3(1.0, 0.95, 0.60), vec3(1.0, 1.0, 1.0));
    float x = clamp(t, 0.0, 1.0) * 6.0;
    int k = min(int(x), 5);
    return mix(stops[k], stops[k + 1], x - float(k));
}
// [/listing]

// 0 viridis, 1 grey, 2 diverging, 3 black body: the order of the `colormap` parameter's
// choices (a chapter that offers fewer stops its choices early).
vec3 colormap(int which, float t) {
    if (which == 1) return vec3(clamp(t, 0.0, 1.0));
    if (which == 2) return diverging(t);
    if (which == 3) return blackbody(t);
    return viridis(t);
}
