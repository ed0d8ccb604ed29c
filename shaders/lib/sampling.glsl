// Reading fields. Cell (i, j) has its centre at ((i + 0.5) dx, (j + 0.5) dx); positions below
// are measured in cells, so cell (i, j)'s centre is at (i + 0.5, j + 0.5).

// The texel of cell `c`, with cells outside the grid clamped to the nearest edge cell: a wall
// across which the field does not change (zero normal gradient).
// [listing fetch-clamped]
vec4 fetchClamped(sampler2D field, ivec2 c) {
    ivec2 last = textureSize(field, 0) - 1;
    return texelFetch(field, clamp(c, ivec2(0), last), 0);
}
// [/listing]

// [listing bilinear]
// Bilinear interpolation written out from four texelFetch, exact in fp32 on every GPU (the
// hardware filter uses about 8-bit weights on real GPUs). `p` is a position in cells.
vec4 sampleBilinear(sampler2D field, vec2 p) {
    vec2 q = p - 0.5;              // cell centres sit at integer q
    vec2 base = floor(q);
    vec2 f = q - base;             // weights in [0, 1)
    ivec2 c = ivec2(base);
    vec4 a = fetchClamped(field, c);
    vec4 b = fetchClamped(field, c + ivec2(1, 0));
    vec4 d = fetchClamped(field, c + ivec2(0, 1));
    vec4 e = fetchClamped(field, c + ivec2(1, 1));
    return mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
}
// [/listing]

// The same through the texture unit's filter (the field must use Filter::Linear).
vec4 sampleHardware(sampler2D field, vec2 p) {
    return texture(field, p / vec2(textureSize(field, 0)));
}

// The smallest and largest of the four cells sampleBilinear(field, p) blends: the range a
// limiter keeps an interpolated value in, so that it makes no new maximum or minimum.
void cellRange(sampler2D field, vec2 p, out vec4 lo, out vec4 hi) {
    ivec2 c = ivec2(floor(p - 0.5));
    vec4 a = fetchClamped(field, c);
    vec4 b = fetchClamped(field, c + ivec2(1, 0));
    vec4 d = fetchClamped(field, c + ivec2(0, 1));
    vec4 e = fetchClamped(field, c + ivec2(1, 1));
    lo = min(min(a, b), min(d, e));
    hi = max(max(a, b), max(d, e));
}

// [listing catmull-rom]
// The four weights of a Catmull-Rom cubic at fraction f between the two middle samples: it passes
// through the samples, takes the slope of the centred difference at each, and reproduces a
// quadratic exactly (Catmull & Rom 1974). The weights sum to 1 and two of them are negative, so it
// can overshoot: a limiter clamps it to cellRange.
vec4 catmullRomWeights(float f) {
    float f2 = f * f, f3 = f2 * f;
    return 0.5 * vec4(-f + 2.0 * f2 - f3, 2.0 - 5.0 * f2 + 3.0 * f3, f + 4.0 * f2 - 3.0 * f3, f3 - f2);
}

// The cubic through the 4 x 4 cells around p, one row at a time (x), then the rows (y): 16
// texelFetch to sampleBilinear's 4. `p` is a position in cells, cells beyond the grid clamped.
vec4 sampleCatmullRom(sampler2D field, vec2 p) {
    vec2 base = floor(p - 0.5);  // the cell centre below and left of p, as in sampleBilinear
    vec2 f = p - 0.5 - base;
    ivec2 c = ivec2(base);
    vec4 wx = catmullRomWeights(f.x), wy = catmullRomWeights(f.y);
    vec4 sum = vec4(0.0);
    for (int j = 0; j < 4; ++j) {
        vec4 row = wx.x * fetchClamped(field, c + ivec2(-1, j - 1)) + wx.y * fetchClamped(field, c + ivec2(0, j - 1))
                 + wx.z * fetchClamped(field, c + ivec2(1, j - 1)) + wx.w * fetchClamped(field, c + ivec2(2, j - 1));
        sum += wy[j] * row;
    }
    return sum;
}
// [/listing]
