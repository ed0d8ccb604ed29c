#version 430 core
// The forces: Monaghan's symmetric pressure term and artificial viscosity over the neighbours,
// gravity and the walls' push, into acceleration[]:
//   a_i = - sum_j m (P_i / rho_i^2 + P_j / rho_j^2 + Pi_ij) grad W_ij - g y + walls,
// P = B ((rho / rho0)^gamma - 1) clamped at 0, Pi_ij = -alpha c0 mu_ij / rho_ij (approaching
// pairs), mu_ij = h v_ij . x_ij / (|x_ij|^2 + 0.01 h^2). The pair's term is the same for i and j
// with the sign turned: the momentum one gains the other loses.
layout(local_size_x = 64) in;
#include "09_measuring/sph.glsl"
#include "09_measuring/pressure_term.glsl"

uniform float u_mass;
uniform float u_h;
uniform float u_rho0;
uniform float u_B;       // rho0 c0^2 / gamma
uniform int u_gamma;
uniform float u_c0;
uniform float u_alpha;
uniform float u_gravity;
uniform int u_walls;
uniform float u_wallPush;   // m/s^2 at the wall
uniform float u_wallRange;  // dp / 2

float pressureOf(float rho) {
    float ratio = rho / u_rho0, power = 1.0;
    for (int e = 0; e < u_gamma; ++e) power *= ratio;
    return max(u_B * (power - 1.0), 0.0);
}

float push(float d) { return d < u_wallRange ? u_wallPush * (1.0 - max(d, 0.0) / u_wallRange) : 0.0; }

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count) return;
    vec2 xi = positionOf(i), vi = velocityOf(i);
    float rhoI = density[i];
    float pI = pressureOf(rhoI);
    ivec2 c = cellOf(xi);
    vec2 a = vec2(0.0);
    for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
            ivec2 n = c + ivec2(di, dj);
            if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, ivec2(u_across)))) continue;
            int cell = n.y * u_across + n.x;
            for (int s = start[cell]; s < start[cell + 1]; ++s) {
                int j = sorted[s];
                vec2 rij = xi - positionOf(j);
                float r = sqrt(rij.x * rij.x + rij.y * rij.y);
                if (j == i || r >= 2.0 * u_h || r <= 0.0) continue;
                float rhoJ = density[j];
                float pJ = pressureOf(rhoJ);
                vec2 vij = vi - velocityOf(j);
                float ur = vij.x * rij.x + vij.y * rij.y;
                float viscous = 0.0;
                if (ur < 0.0) {
                    float mu = u_h * ur / (r * r + 0.01 * u_h * u_h);
                    viscous = -u_alpha * u_c0 * mu / (0.5 * (rhoI + rhoJ));
                }
                float f = u_mass * (pressureTerm(pI, rhoI, pJ, rhoJ) + viscous) * kernelDW(r, u_h) / r;
                a -= f * rij;
            }
        }
    a.y -= u_gravity;
    if (u_walls != 0) a += vec2(push(xi.x) - push(1.0 - xi.x), push(xi.y) - push(1.0 - xi.y));
    acceleration[2 * i] = a.x;
    acceleration[2 * i + 1] = a.y;
}
