#version 410 core
// The passive particles drawn over the placeholder picture: seen along z (the picture is a z
// slice), each a point at (x, y), its depth ignored.
layout(location = 0) in vec3 position;

void main() {
    gl_Position = vec4(position.xy * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 2.0;
}
