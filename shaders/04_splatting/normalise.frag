#version 410 core
// The normalise pass: the splat sums (weight, momentum u and v, density) become the grid the
// later passes read: (density, u, v, weight). WEIGHT_GUARD comes from splatting::kWeightGuard.
#include "04_splatting/normalise.glsl"

uniform sampler2D u_splat;
out vec4 grid;

void main() {
    vec4 sums = texelFetch(u_splat, ivec2(gl_FragCoord.xy), 0);
    grid = vec4(sums.w, normalisedVelocity(sums), sums.x);
}
