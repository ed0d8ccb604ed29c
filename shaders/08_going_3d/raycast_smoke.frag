#version 410 core
// The smoke's picture: emission and absorption along each pixel's ray, front to back, with one
// light. u_steps samples at the midpoints of equal steps across the ray's chord through the cube;
// each emits the smoke's colour lit by the light that reaches it (the light volume, computed once
// a picture by raycast_light.frag and read here trilinearly: one sample, not a march to the light)
// and absorbs what lies behind it, composited front to back (raycast_composite.glsl); the march
// ends when the transmittance falls below kOpaque. Out: rgb the picture over the background, a
// the smoke's opacity 1 - T. The CPU twin: castSmoke (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "08_going_3d/raycast.glsl"
#include "08_going_3d/raycast_composite.glsl"

uniform int u_steps;
uniform bool u_shadows;        // false (light_steps 0): every sample fully lit, no light volume
uniform sampler3D u_light;     // T_light at the cell centres (the light volume), channel r
uniform float u_sigma;         // absorption per unit density per domain unit
uniform float u_ambient;
uniform vec3 u_smokeColour, u_lightColour, u_background;
out vec4 picture;

// The share of the light that reaches x (domain units): the light volume's trilinear sample there.
float lightTransmittance(vec3 x) {
    return u_shadows ? sampleVolume(u_light, x * vec3(textureSize(u_light, 0))).r : 1.0;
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
