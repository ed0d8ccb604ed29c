#version 410 core
// The mouse stirs the gas: u += gain (brush motion) w(r), with the smooth bump
// w = (1 - (r/R)^2)^2 for r < R; the right button damps instead, u *= 1 - w. Domain units.
uniform sampler2D u_velocity;
uniform vec2 u_center;
uniform vec2 u_motion;   // brush motion since the last frame
uniform float u_radius;
uniform float u_gain;
uniform bool u_erase;
uniform float u_cells;
out vec4 value;  // .zw passed through: chapter 03 stirs its (u, v, rho, 0) state with it

void main() {
    vec4 texel = texelFetch(u_velocity, ivec2(gl_FragCoord.xy), 0);
    vec2 u = texel.xy;
    vec2 d = (gl_FragCoord.xy / u_cells - u_center) / u_radius;
    float s = max(0.0, 1.0 - dot(d, d));
    float w = s * s;
    value = vec4(u_erase ? u * (1.0 - w) : u + u_gain * w * u_motion, texel.zw);
}
