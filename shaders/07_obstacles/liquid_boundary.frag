#version 410 core
// The liquid's obstacle boundary on u^{n+1} (RG), after chapter 02's walls: inside, the
// obstacle's velocity; in the band, no flow through the surface relative to the obstacle.
#include "07_obstacles/boundary.glsl"

uniform sampler2D u_velocity;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    value = boundaryCell(c, texelFetch(u_velocity, c, 0).xy);
}
