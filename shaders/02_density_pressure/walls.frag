#version 410 core
// The walls of the box: no velocity into a wall in the edge cells (GCE11's rule); the
// tangential component is left alone (free slip).
uniform sampler2D u_velocity;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy), last = textureSize(u_velocity, 0) - 1;
    vec2 u = texelFetch(u_velocity, c, 0).xy;
    if (c.x == 0 || c.x == last.x) u.x = 0.0;
    if (c.y == 0 || c.y == last.y) u.y = 0.0;
    value = u;
}
