// Reading 3D fields (gl/volume.h), as lib/sampling.glsl reads 2D ones. Cell (i, j, k) has its
// centre at (i + 0.5, j + 0.5, k + 0.5) in cells; texel order x fastest, then y, then z.

// The texel of cell `c`, cells outside the volume clamped to the nearest edge cell: a wall across
// which the field does not change (zero normal gradient).
vec4 fetchClamped3(sampler3D field, ivec3 c) {
    ivec3 last = textureSize(field, 0) - 1;
    return texelFetch(field, clamp(c, ivec3(0), last), 0);
}

// [listing trilinear]
// Trilinear interpolation from the eight cells around `p` (in cells), written out from texelFetch
// (exact in fp32, as sampleBilinear is in 2D): bilinear in the two z layers, then along z.
vec4 sampleTrilinear(sampler3D field, vec3 p) {
    vec3 q = p - 0.5;  // cell centres sit at integer q
    vec3 base = floor(q);
    vec3 f = q - base;
    ivec3 c = ivec3(base);
    vec4 a = mix(fetchClamped3(field, c), fetchClamped3(field, c + ivec3(1, 0, 0)), f.x);
    vec4 b = mix(fetchClamped3(field, c + ivec3(0, 1, 0)), fetchClamped3(field, c + ivec3(1, 1, 0)), f.x);
    vec4 d = mix(fetchClamped3(field, c + ivec3(0, 0, 1)), fetchClamped3(field, c + ivec3(1, 0, 1)), f.x);
    vec4 e = mix(fetchClamped3(field, c + ivec3(0, 1, 1)), fetchClamped3(field, c + ivec3(1, 1, 1)), f.x);
    return mix(mix(a, b, f.y), mix(d, e, f.y), f.z);
}
// [/listing]
