#version 410 core
// The obstacle field at the cell centres (obstacles_cpu.h's obstacleField): (phi, grad phi,
// rho_obstacle), the gradient the shapes' own (analytic); with MOVES the obstacle's velocity
// goes to a second target. obstacle_gradient.frag replaces the gradient by differences.
#include "07_obstacles/obstacles.glsl"

uniform float u_dx;
uniform float u_rho0;
uniform float u_radiusCells;  // l, the liquid's splat radius in cells
layout(location = 0) out vec4 field;
#if MOVES
layout(location = 1) out vec2 velocity;
#endif

// rho0 (l dx - phi) / (2 l dx) where positive: half of rho0 at the surface, all of it l cells in.
float obstacleDensity(float phi) {
    float l = u_radiusCells * u_dx;
    return max(0.0, u_rho0 * (l - phi) / (2.0 * l));
}

void main() {
    vec2 p = gl_FragCoord.xy * u_dx;  // gl_FragCoord is at the cell centre, (i + 0.5, j + 0.5)
    ObstacleSample o = sampleObstacles(p);
    field = vec4(o.phi, o.gradient, obstacleDensity(o.phi));
#if MOVES
    velocity = o.velocity;
#endif
}
