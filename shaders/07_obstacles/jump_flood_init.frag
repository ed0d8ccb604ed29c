#version 410 core
// The jump flood's seeds (obstacles_cpu.h's jumpFloodDistance): every cell is a seed of its own
// kind. Each texel holds the nearest solid seed found so far (xy) and the nearest fluid one (zw),
// as cell indices; NONE where none is known yet.
uniform sampler2D u_mask;  // 1 solid, 0 fluid, at the cell centres
out vec4 seeds;

const float NONE = -1.0;

void main() {
    vec2 c = floor(gl_FragCoord.xy);
    bool solid = texelFetch(u_mask, ivec2(c), 0).r > 0.5;
    seeds = solid ? vec4(c, NONE, NONE) : vec4(NONE, NONE, c);
}
