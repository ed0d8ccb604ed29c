#version 410 core
// The look's surface on the grid (display = look), from the smoothed density: in each cell the
// density, its gradient by centred differences (per cell; one-sided at the domain's edges, where
// the clamped fetch repeats the edge cell), and the depth below the surface: how far up the
// density stays at or above the threshold, in cells, found by marching up one cell at a time to
// at most u_depthCells (the last step interpolated where the density crosses the threshold).
// The shading pass reads it between cell centres by the texture unit's bilinear filter: the
// gradient is made once a cell here, not four times a pixel there.
uniform sampler2D u_smoothed;  // (rho, rho |u|) after the blur
uniform float u_threshold;     // the density that is liquid (surface_threshold)
uniform int u_depthCells;      // look_depth
out vec4 surface;              // (rho, d rho/dx, d rho/dy per cell, depth in cells)

const int MAX_DEPTH = 64;

float rhoAt(ivec2 c) {
    ivec2 size = textureSize(u_smoothed, 0);
    return c.y >= size.y ? 0.0 : texelFetch(u_smoothed, clamp(c, ivec2(0), size - 1), 0).r;  // air above the box
}

float clampedRho(ivec2 c) { return texelFetch(u_smoothed, clamp(c, ivec2(0), textureSize(u_smoothed, 0) - 1), 0).r; }

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float rho = texelFetch(u_smoothed, c, 0).r;
    vec2 grad = 0.5 * vec2(clampedRho(c + ivec2(1, 0)) - clampedRho(c - ivec2(1, 0)), clampedRho(c + ivec2(0, 1)) - clampedRho(c - ivec2(0, 1)));
    float depth = float(u_depthCells);
    float below = rho;
    for (int k = 1; k <= MAX_DEPTH; ++k) {
        if (k > u_depthCells) break;
        float above = rhoAt(c + ivec2(0, k));
        if (above < u_threshold) {
            depth = float(k - 1) + clamp((below - u_threshold) / max(below - above, 1e-6), 0.0, 1.0);
            break;
        }
        below = above;
    }
    if (rho < u_threshold) depth = 0.0;
    surface = vec4(rho, grad, depth);
}
