#version 410 core
// The scene's jets: inside each disk the velocity is held at the jet's (momentum flows in,
// mass does not: the box stays closed). Positions and radii in domain units.
const int MAX_JETS = 8;
uniform sampler2D u_velocity;
uniform int u_count;
uniform vec3 u_disk[MAX_JETS];   // x, y, radius
uniform vec2 u_speed[MAX_JETS];  // u, v
uniform float u_cells;
out vec2 value;

void main() {
    vec2 x = gl_FragCoord.xy / u_cells;
    value = texelFetch(u_velocity, ivec2(gl_FragCoord.xy), 0).xy;
    for (int n = 0; n < u_count; ++n)
        if (distance(x, u_disk[n].xy) <= u_disk[n].z) value = u_speed[n];
}
