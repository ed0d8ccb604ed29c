#version 430 core
// The SPH particles' point: a square, or with u_round a disc (the surface and speed displays,
// whose points are the kernel's reach across and overlap into one liquid).
in vec3 v_colour;
uniform int u_round;
out vec4 color;

void main() {
    if (u_round != 0 && dot(gl_PointCoord - 0.5, gl_PointCoord - 0.5) > 0.25) discard;
    color = vec4(v_colour, 1.0);
}
