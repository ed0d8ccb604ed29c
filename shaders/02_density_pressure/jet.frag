#version 410 core
// The scene's jets, nozzles fed from a reservoir at rest density: inside each disk the
// velocity is held at the jet's and the density at rho0. Gas flows in where the box around is
// thinner than rho0 and back out where it is denser, so the box's mass stays bounded; without
// the held density the jet would empty the cells between itself and the wall. The pass runs
// twice, once on the velocity (u_density = false) and once on the density. Domain units.
const int MAX_JETS = 8;
uniform sampler2D u_field;       // the velocity, or the density
uniform bool u_density;
uniform float u_rho0;
uniform int u_count;
uniform vec3 u_disk[MAX_JETS];   // x, y, radius
uniform vec2 u_speed[MAX_JETS];  // u, v
uniform float u_cells;
out vec2 value;                  // the density pass writes .x into its one channel

void main() {
    vec2 x = gl_FragCoord.xy / u_cells;
    value = texelFetch(u_field, ivec2(gl_FragCoord.xy), 0).xy;
    for (int n = 0; n < u_count; ++n)
        if (distance(x, u_disk[n].xy) <= u_disk[n].z) value = u_density ? vec2(u_rho0, 0.0) : u_speed[n];
}
