#version 410 core
// The mouse brush: adds (or with u_sign = -1 removes) u_amount * w(r) around u_center, with
// the smooth bump w(r) = (1 - (r/R)^2)^2 for r < R. Values never go below zero.
uniform sampler2D u_field;
uniform vec2 u_center;   // in cells
uniform float u_radius;  // in cells
uniform float u_amount;
uniform float u_sign;
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float u = texelFetch(u_field, c, 0).r;
    vec2 d = (vec2(c) + 0.5 - u_center) / u_radius;
    float s = max(0.0, 1.0 - dot(d, d));
    value = max(0.0, u + u_sign * u_amount * s * s);
}
