#version 410 core
// A passive particle's point: a faint white added to the picture, so that where many lie along
// the line of sight it shows brighter.
uniform float u_intensity;
out vec4 color;

void main() {
    color = vec4(vec3(u_intensity), 1.0);
}
