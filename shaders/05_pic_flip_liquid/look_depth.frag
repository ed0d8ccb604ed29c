#version 410 core
// The look's depth (display = look): in each cell, how far up the smoothed density stays at or
// above the threshold, in cells, found by marching up one cell at a time to at most u_depthCells
// (the last step interpolated where the density crosses the threshold); with the smoothed
// density and the liquid's speed (rho |u| over rho) for the shading pass.
uniform sampler2D u_smoothed;  // (rho, rho |u|) after the blur
uniform float u_threshold;     // the density that is liquid (surface_threshold)
uniform int u_depthCells;      // look_depth
out vec4 surface;              // (rho, speed in domain/s, depth in cells, 0)

const int MAX_DEPTH = 64;

float rhoAt(ivec2 c) {
    ivec2 size = textureSize(u_smoothed, 0);
    return c.y >= size.y ? 0.0 : texelFetch(u_smoothed, clamp(c, ivec2(0), size - 1), 0).r;  // air above the box
}

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec2 here = texelFetch(u_smoothed, c, 0).rg;
    float depth = float(u_depthCells);
    float below = here.r;
    for (int k = 1; k <= MAX_DEPTH; ++k) {
        if (k > u_depthCells) break;
        float above = rhoAt(c + ivec2(0, k));
        if (above < u_threshold) {
            depth = float(k - 1) + clamp((below - u_threshold) / max(below - above, 1e-6), 0.0, 1.0);
            break;
        }
        below = above;
    }
    if (here.r < u_threshold) depth = 0.0;
    surface = vec4(here.r, here.g / max(here.r, 1e-6), depth, 0.0);
}
