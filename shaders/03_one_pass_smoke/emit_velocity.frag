#version 410 core
// The emitters that push: inside the disk of each emitter whose (u, v) is not zero, the
// velocity is held at (u, v). The other channels pass through (the one pass's state keeps its
// density in .z), so the same pass serves the state texture and chapter 02's velocity. Domain units.
const int MAX_EMITTERS = 8;  // one_pass_smoke.h's kMaxEmitters
uniform sampler2D u_field;
uniform int u_count;
uniform vec3 u_disk[MAX_EMITTERS];   // x, y, radius
uniform vec2 u_speed[MAX_EMITTERS];  // u, v
uniform float u_cells;
out vec4 value;

void main() {
    vec2 x = gl_FragCoord.xy / u_cells;
    value = texelFetch(u_field, ivec2(gl_FragCoord.xy), 0);
    for (int n = 0; n < u_count; ++n)
        if (u_speed[n] != vec2(0.0) && distance(x, u_disk[n].xy) <= u_disk[n].z) value.xy = u_speed[n];
}
