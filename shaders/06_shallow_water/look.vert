#version 410 core
// The look's mesh: mesh.vert's grid of triangles (one vertex per cell centre, gl_VertexID says
// which), displaced by the smoothed surface s_s = h_s + h_ground (look_smooth.frag) drawn
// u_heightScale times taller. Each vertex carries its position, the smoothed surface's normal, the
// ground's normal (both meshNormal(), mesh_normal.glsl), the smoothed depth and the ground's height.
#include "06_shallow_water/mesh_normal.glsl"

uniform sampler2D u_smoothed;  // (s_s, h_s)
uniform sampler2D u_ground;    // h_ground
uniform mat4 u_viewProjection;
uniform float u_heightScale;
uniform float u_dx;
uniform int u_cells;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_groundNormal;
out float v_depth;
out float v_ground;

const ivec2 CORNERS[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1));

void main() {
    int square = gl_VertexID / 6;
    ivec2 cell = ivec2(square % (u_cells - 1), square / (u_cells - 1)) + CORNERS[gl_VertexID % 6];
    vec2 sh = texelFetch(u_smoothed, cell, 0).xy;
    vec2 xy = (vec2(cell) + 0.5) * u_dx - 0.5;  // the box centred on the origin
    v_position = vec3(xy, u_heightScale * sh.x);
    gl_Position = u_viewProjection * vec4(v_position, 1.0);
    v_normal = meshNormal(u_smoothed, cell, u_dx, u_heightScale);
    v_groundNormal = meshNormal(u_ground, cell, u_dx, u_heightScale);
    v_depth = sh.y;
    v_ground = texelFetch(u_ground, cell, 0).r;
}
