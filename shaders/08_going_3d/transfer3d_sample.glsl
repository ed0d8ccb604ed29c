// A 3D field between cell centres: trilinear interpolation written out from eight texelFetch
// (exact in fp32, as lib/sampling.glsl's sampleBilinear in 2D), `p` a position in cells (cell
// (i, j, k)'s centre at (i, j, k) + 0.5). Cells beyond the grid read as the nearest edge cell,
// so that beyond the last centre the field is the edge cell's value.
vec4 fetchClamped3d(sampler3D field, ivec3 c) {
    return texelFetch(field, clamp(c, ivec3(0), textureSize(field, 0) - 1), 0);
}

vec4 sampleTrilinear(sampler3D field, vec3 p) {
    vec3 q = p - 0.5;  // cell centres sit at integer q
    vec3 base = floor(q);
    vec3 f = q - base;  // weights in [0, 1)
    ivec3 c = ivec3(base);
    vec4 lower = mix(mix(fetchClamped3d(field, c), fetchClamped3d(field, c + ivec3(1, 0, 0)), f.x),
                     mix(fetchClamped3d(field, c + ivec3(0, 1, 0)), fetchClamped3d(field, c + ivec3(1, 1, 0)), f.x), f.y);
    vec4 upper = mix(mix(fetchClamped3d(field, c + ivec3(0, 0, 1)), fetchClamped3d(field, c + ivec3(1, 0, 1)), f.x),
                     mix(fetchClamped3d(field, c + ivec3(0, 1, 1)), fetchClamped3d(field, c + ivec3(1, 1, 1)), f.x), f.y);
    return mix(lower, upper, f.z);
}
