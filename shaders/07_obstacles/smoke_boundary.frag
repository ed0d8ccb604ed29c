#version 410 core
// The smoke's obstacle boundary on chapter 03's state (u, v, rho, 0): inside, the obstacle's
// velocity and rho0 (the paper's re-injection of the density numerical diffusion loses); in
// the band, no flow through the surface relative to the obstacle; rho kept outside.
#include "07_obstacles/boundary.glsl"

uniform sampler2D u_state;
uniform float u_rho0;
out vec4 state;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 s = texelFetch(u_state, c, 0);
    state = vec4(boundaryCell(c, s.xy), insideObstacle(c) ? u_rho0 : s.z, s.w);
}
