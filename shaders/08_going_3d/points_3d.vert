#version 410 core
// The passive particles drawn over the picture: each a point where u_clip (the orbit camera's
// projection times its view, or for the z-slice view the unit square seen along z) puts it.
layout(location = 0) in vec3 position;  // domain units
uniform mat4 u_clip;

void main() {
    gl_Position = u_clip * vec4(position, 1.0);
    gl_PointSize = 2.0;
}
