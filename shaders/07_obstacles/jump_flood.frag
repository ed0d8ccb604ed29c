#version 410 core
// One round of the jump flood (Rong & Tan 2006): a cell looks at itself and the 8 cells u_step
// away and keeps, of each kind, the nearest seed they know. Rounds of step n/2, n/4, ..., 1
// find the nearest seed almost everywhere in log2 n draws, where a brute force looks at all.
uniform sampler2D u_seeds;
uniform int u_step;
out vec4 seeds;

const float NONE = -1.0;

// Keeps `candidate` when it is a seed and nearer to c than `best` (squared, exact in integers).
void keepNearer(ivec2 c, vec2 candidate, inout vec2 best, inout int bestD2) {
    if (candidate.x == NONE) return;
    ivec2 d = ivec2(candidate) - c;
    int d2 = d.x * d.x + d.y * d.y;
    if (bestD2 < 0 || d2 < bestD2) { best = candidate; bestD2 = d2; }
}

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy), size = textureSize(u_seeds, 0);
    vec2 solid = vec2(NONE), fluid = vec2(NONE);
    int solidD2 = -1, fluidD2 = -1;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 o = c + u_step * ivec2(dx, dy);
            if (any(lessThan(o, ivec2(0))) || any(greaterThanEqual(o, size))) continue;
            vec4 s = texelFetch(u_seeds, o, 0);
            keepNearer(c, s.xy, solid, solidD2);
            keepNearer(c, s.zw, fluid, fluidD2);
        }
    seeds = vec4(solid, fluid);
}
