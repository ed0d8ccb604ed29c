#version 430 core
// Summation density: rho_i = sum_j m W(|x_i - x_j|, h) over the particles of the 3 x 3 cells
// around particle i's (itself included).
layout(local_size_x = 64) in;
#include "09_measuring/sph.glsl"

uniform float u_mass;
uniform float u_h;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count) return;
    vec2 xi = positionOf(i);
    ivec2 c = cellOf(xi);
    float rho = 0.0;
    for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
            ivec2 n = c + ivec2(di, dj);
            if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, ivec2(u_across)))) continue;
            int cell = n.y * u_across + n.x;
            for (int s = start[cell]; s < start[cell + 1]; ++s) {
                vec2 d = xi - positionOf(sorted[s]);
                rho += u_mass * kernelW(sqrt(d.x * d.x + d.y * d.y), u_h);
            }
        }
    density[i] = rho;
}
