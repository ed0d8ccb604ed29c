#version 410 core
// What one emitter adds to a passive scalar of the 3D smoke (smoke, temperature) in a step:
// amount = rate dt times the ball's coverage of the cell, its rim a one-cell linear ramp in the
// distance (chapter 03's emitterCoverage in 3D), so a step adds about rate dt 4/3 pi R^3. It is
// drawn over the ball's box of cells only (gl::drawVolumeBox) and added to the scalar in place
// by blending (GL_ONE, GL_ONE): the cells outside the box are not touched, and the pass costs
// the ball's cells, not the volume's. Reads no texel.
#include "lib/volume.glsl"

uniform vec4 u_ball;      // centre x, y, z and radius, in cells
uniform float u_amount;   // rate dt
out float value;

void main() {
    value = u_amount * clamp(u_ball.w - length(volumeCentre() - u_ball.xyz) + 0.5, 0.0, 1.0);
}
