#version 410 core
// Test quads: each particle (position in [0, 1]^2 on a 16 x 16 target) an instance of a square
// 3 pixels wide around it, corners from gl_VertexID; its attribute `weight` (location 2) to add.
layout(location = 0) in vec2 position;
layout(location = 2) in float weight;
out float v_weight;

void main() {
    vec2 corner = vec2(gl_VertexID % 2 == 0 ? -1.5 : 1.5, gl_VertexID < 2 ? -1.5 : 1.5) / 16.0;
    v_weight = weight;
    gl_Position = vec4((position + corner) * 2.0 - 1.0, 0.0, 1.0);
}
