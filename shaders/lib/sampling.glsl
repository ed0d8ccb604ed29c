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
