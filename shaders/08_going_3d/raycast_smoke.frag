#version 410 core
// The smoke's picture: emission and absorption along each pixel's ray, front to back, with one
// light. u_steps samples at the midpoints of equal steps across the ray's chord through the cube;
// each emits the smoke's colour lit by the light that reaches it (a light march of u_lightSteps
// steps to the cube's exit, no precomputed volume) and absorbs what lies behind it, composited
// front to back (raycast_composite.glsl); the march ends when the transmittance falls below
// kOpaque. Out: rgb the picture over the background, a the smoke's opacity 1 - T. The CPU twin:
// castSmoke (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "08_going_3d/raycast.glsl"
#include "08_going_3d/raycast_composite.glsl"

uniform int u_steps;
uniform int u_lightSteps;      // 0: no shadows
uniform float u_sigma;         // absorption per unit density per domain unit
uniform float u_ambient;
uniform vec3 u_smokeColour, u_lightColour, u_background;
uniform vec3 u_towardsLight;   // unit
out vec4 picture;

// The share of the light that reaches x through the smoke between x and the cube's exit.
float lightTransmittance(vec3 x) {
    if (u_lightSteps == 0) return 1.0;
    float t0, t1;
    enterCube(x, u_towardsLight, t0, t1);
    float h = (t1 - t0) / float(u_lightSteps), depth = 0.0;
    for (int j = 0; j < u_lightSteps; ++j) depth += max(densityAt(x + (t0 + (float(j) + 0.5) * h) * u_towardsLight), 0.0);
    return exp(-u_sigma * depth * h);
}

void main() {
    vec3 o = u_eye, d = cameraRay(gl_FragCoord.xy);
    vec3 colour = vec3(0.0);
    float transmittance = 1.0;
    float t0, t1;
    if (enterCube(o, d, t0, t1)) {
        float h = (t1 - t0) / float(u_steps);
        // [listing front-to-back]
        for (int i = 0; i < u_steps; ++i) {
            vec3 x = o + (t0 + (float(i) + 0.5) * h) * d;
            float rho = max(densityAt(x), 0.0);
            if (rho <= 0.0) continue;
            float alpha = 1.0 - exp(-u_sigma * rho * h);
            vec3 emitted = u_smokeColour * (u_ambient + u_lightColour * lightTransmittance(x));
            if (!compositeSample(colour, transmittance, alpha, emitted)) break;
        }
        // [/listing]
    }
    picture = vec4(colour + transmittance * u_background, 1.0 - transmittance);
}
