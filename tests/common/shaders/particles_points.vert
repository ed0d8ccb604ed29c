#version 410 core
// Test drawing: particle positions in [0, 1]^2 as one-pixel points; each adds its attribute
// `weight` (location 2) to the pixel it lands on.
layout(location = 0) in vec2 position;
layout(location = 2) in float weight;
out float v_weight;

void main() {
    v_weight = weight;
    gl_PointSize = 1.0;
    gl_Position = vec4(position * 2.0 - 1.0, 0.0, 1.0);
}
