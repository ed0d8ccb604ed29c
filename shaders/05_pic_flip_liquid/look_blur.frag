#version 410 core
// The look's display-only smoothing (display = look; the physics never reads it): a Gaussian of
// sigma u_sigma cells along one axis, truncated at three sigma, in two passes (x, then y). From
// the splat's grid (rho, u, v, weight) the x pass keeps rho and rho |u| (so that the speed the
// tint and the foam read is the liquid's, weighted by its density); the y pass blurs those two.
// Near a wall the splat lacks the share of the kernel the wall cuts away (rho_walls / rho0 of a
// uniform fill, wall_density's field), and beside an obstacle the share it cuts (rho_obstacle /
// rho0, chapter 07's extra density): the x pass divides them back in, so that liquid at rest
// against a wall or an obstacle is as dense, and as flat to the light, as far from it (air stays
// 0). Cells beyond the domain's edge repeat the edge cell.
uniform sampler2D u_source;  // x: the splat's grid; y: the x pass's (rho, rho |u|)
uniform int u_fromGrid;      // 1 for the x pass
uniform sampler2D u_walls;   // rho_walls (x pass, with u_hasWalls)
uniform int u_hasWalls;
uniform sampler2D u_extra;   // the extra density's field (x pass, with u_hasExtra), channel u_extraChannel
uniform int u_hasExtra, u_extraChannel;
uniform float u_rho0;
uniform vec2 u_axis;         // (1, 0) or (0, 1)
uniform float u_sigma;       // cells; 0 copies
out vec4 smoothed;

const int MAX_TAPS = 24;  // three sigma at the largest look_blur, 8 cells

vec2 densityAndMomentum(ivec2 c) {
    ivec2 last = textureSize(u_source, 0) - 1;
    c = clamp(c, ivec2(0), last);
    vec4 t = texelFetch(u_source, c, 0);
    if (u_fromGrid == 0) return t.rg;
    float cut = u_hasWalls == 1 ? texelFetch(u_walls, c, 0).r / u_rho0 : 0.0;  // the share the walls cut away
    if (u_hasExtra == 1) cut += texelFetch(u_extra, c, 0)[u_extraChannel] / u_rho0;  // and the obstacles
    float rho = t.r / max(1.0 - cut, 0.25);
    return vec2(rho, rho * length(t.gb));
}

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy), axis = ivec2(u_axis);
    int taps = min(int(ceil(3.0 * u_sigma)), MAX_TAPS);
    vec2 sum = densityAndMomentum(c);
    float total = 1.0;
    for (int k = 1; k <= taps; ++k) {
        float w = exp(-0.5 * float(k * k) / (u_sigma * u_sigma));
        sum += w * (densityAndMomentum(c + k * axis) + densityAndMomentum(c - k * axis));
        total += 2.0 * w;
    }
    smoothed = vec4(sum / total, 0.0, 0.0);
}
