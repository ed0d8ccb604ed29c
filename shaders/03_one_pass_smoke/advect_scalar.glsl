// [listing departure]
// A passive scalar on the smoke grid, finer than the velocity's (512^2 smoke over a 256^2
// flow): chapter 01's backtrace, taken on the velocity grid from the same point of the domain.
// p and the result are in smoke cells and h = dt / dx_smoke; u_to_velocity = velocity cells per
// smoke cell (0.5 for 256 over 512) takes a position, and h, to the velocity grid and back.
#include "01_advection/advect.glsl"

uniform float u_to_velocity;

vec2 departure(sampler2D velocity, vec2 p, float h) {
    vec2 q = p * u_to_velocity;  // on the velocity grid, not a cell centre of it in general
    return backtrace(velocity, q, sampleField(velocity, q).xy, h * u_to_velocity) / u_to_velocity;
}
// [/listing]
