#version 410 core
// The look's display-only smoothing of the depth h: one axis of a separable Gaussian, sigma =
// radius / 2 cells, truncated at `radius` cells and normalised over what it keeps. Beyond a wall
// the last cell is repeated (clamp to the edge), so still water of uniform depth stays uniform up
// to the walls. Run twice, along x then along y; written as (h_s + h_ground, h_s) on the second
// (u_withGround), the surface pass's layout, so that meshNormal() reads it as it reads the
// solver's surface. The solver never reads these fields: the physics is what it was.
// shallow_water_cpu.h's displaySmoothing is the twin.
uniform sampler2D u_field;   // the depth in channel u_channel
uniform int u_channel;
uniform int u_axis;          // 0: along x, 1: along y
uniform int u_radius;        // cells; 0: a copy
uniform bool u_withGround;
uniform sampler2D u_ground;  // h_ground, read when u_withGround
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_field, 0) - 1;
    ivec2 along = u_axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
    float sigma = 0.5 * float(u_radius);
    float sum = 0.0, weights = 0.0;
    for (int k = -u_radius; k <= u_radius; ++k) {
        float w = u_radius == 0 ? 1.0 : exp(-float(k * k) / (2.0 * sigma * sigma));
        sum += w * texelFetch(u_field, clamp(c + k * along, ivec2(0), last), 0)[u_channel];
        weights += w;
    }
    float h = sum / weights;
    value = vec2(h + (u_withGround ? texelFetch(u_ground, c, 0).r : 0.0), h);
}
