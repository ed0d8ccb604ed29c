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
// Black body: the colours of a glowing body as it heats (chapter 03's fire), from Planck's law.
// planckRatio is a body's spectral radiance B(lambda, T) = 2hc^2 / lambda^5 / (exp(c2 / (lambda T)) - 1)
// at the wavelengths of the CIE 1931 RGB primaries (700, 546.1, 435.8 nm), each divided by a
// body's at `white` kelvin: a camera white-balanced for that body sees it white and cooler ones
// dimmer and redder. c2 = hc/k = 1.438777e-2 m K (CODATA). Written with exp(-x) so that a cold
// body underflows to 0 instead of overflowing.
vec3 planckRatio(float kelvin, float white) {
    const vec3 lambda = vec3(700.0e-9, 546.1e-9, 435.8e-9);
    const float c2 = 1.438777e-2;
    vec3 x = c2 / (lambda * max(kelvin, 1.0)), xWhite = c2 / (lambda * white);
    return (exp(xWhite) - 1.0) * exp(-x) / (1.0 - exp(-x));
}

// The hue of that light: planckRatio scaled so that its red channel is 1 (the largest below the
// white point). Green over red and blue over red rise with the temperature, so every channel
// rises with it for a brightness that does (black where even the red has underflowed).
vec3 planckChroma(float kelvin, float white) {
    vec3 r = planckRatio(kelvin, white);
    return r / max(r.r, 1e-30);
}

// The colormap (3): t in [0, 1] is a body from 800 K (the Draper point, where solids start to
// glow dull red) to 3000 K (the white point), its hue planckChroma and its brightness t exposed
// as a photograph is, 1 - exp(-4 t hue) per channel (so the red channel saturates first, then
// the green: red, orange, yellow, white), scaled so that t = 1 is exactly white. Each channel
// rises with t, so the map is monotone in brightness, and black at t = 0. The brightness is
// linear in t, not the radiance's own (which grows as exp(-c2 / (lambda T)) and would leave most
// of the map black): a diagnostic map must show every value.
vec3 blackbody(float t) {
    const float exposure = 4.0;
    float x = clamp(t, 0.0, 1.0);
    vec3 hue = planckChroma(mix(800.0, 3000.0, x), 3000.0);
    return (1.0 - exp(-exposure * x * hue)) / (1.0 - exp(-exposure));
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
