// What a boundary pass does to one cell's velocity (obstacles_cpu.h's smokeBoundary and
// liquidBoundary): inside (phi < 0) it is the obstacle's; in the band of fluid cells within a
// cell of the surface (0 <= phi < dx) its normal part relative to the obstacle goes
// (boundaryVelocity, exercise 07.2); elsewhere it is kept.
#include "07_obstacles/boundary_velocity.glsl"

uniform sampler2D u_obstacle;          // (phi, grad phi, rho_obstacle)
uniform sampler2D u_obstacleVelocity;  // read only with MOVES
uniform float u_dx;

vec2 obstacleVelocityAt(ivec2 c) {
#if MOVES
    return texelFetch(u_obstacleVelocity, c, 0).xy;
#else
    return vec2(0.0);
#endif
}

bool insideObstacle(ivec2 c) { return texelFetch(u_obstacle, c, 0).r < 0.0; }

vec2 boundaryCell(ivec2 c, vec2 u) {
    vec4 o = texelFetch(u_obstacle, c, 0);
    if (o.r < 0.0) return obstacleVelocityAt(c);
    float g = length(o.gb);
    if (o.r < u_dx && g > 0.0) return boundaryVelocity(u, obstacleVelocityAt(c), o.gb / g);
    return u;
}
