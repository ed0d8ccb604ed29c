#version 410 core
// Buoyancy (Fedkiw, Stam & Jensen 2001): v += dt (beta T - alpha s), up is +y, so hot gas
// rises and soot weighs it down. T and s live on the finer smoke grid: each is read bilinearly
// at this velocity cell's centre, which for a smoke grid twice as fine is the mean of the four
// smoke cells that cover the velocity cell. Writes the whole texel back: in the one-pass
// solver the velocity is the state (u, v, rho, 0), whose .zw this pass must keep.
#include "lib/sampling.glsl"

uniform sampler2D u_velocity;
uniform sampler2D u_smoke;
uniform sampler2D u_temperature;
uniform float u_to_scalar;  // smoke cells per velocity cell
uniform float u_dt;
uniform float u_alpha;
uniform float u_beta;
out vec4 state;

void main() {
    vec4 s = texelFetch(u_velocity, ivec2(gl_FragCoord.xy), 0);
    vec2 p = gl_FragCoord.xy * u_to_scalar;  // this cell's centre, in smoke cells
    float smoke = sampleBilinear(u_smoke, p).r;
    float heat = sampleBilinear(u_temperature, p).r;
    // [listing buoyancy]
    s.y += u_dt * (u_beta * heat - u_alpha * smoke);
    // [/listing]
    state = s;
}
