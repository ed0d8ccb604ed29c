#version 410 core
// The smoke's picture: emission and absorption along each pixel's ray, front to back, with one
// light. u_steps samples at the midpoints of equal steps across the ray's chord through the cube;
// each emits the smoke's colour lit by the light that reaches it (the light volume, computed once
// a picture by raycast_light_sweep.frag or raycast_light.frag and read here trilinearly: one
// sample, not a march to the light; it holds the density beside the light, so that with shadows
// one trilinear sample of it gives both; SHADOWS, a define, builds that program)
// and absorbs what lies behind it, composited front to back (raycast_composite.glsl); the march
// ends when the transmittance falls below kOpaque. Out: rgb the picture over the background, a
// the smoke's opacity 1 - T. The CPU twin: castSmoke (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "08_going_3d/raycast.glsl"
#include "08_going_3d/raycast_composite.glsl"

uniform int u_steps;
#ifdef SHADOWS
uniform sampler3D u_light;     // (T_light, density) at the cell centres (the light volume)
uniform ivec3 u_lightAxes;     // the density's axis along the light volume's x, y and z
#endif
uniform float u_sigma;         // absorption per unit density per domain unit
uniform float u_ambient;
uniform vec3 u_smokeColour, u_lightColour, u_background;
out vec4 picture;

// The density at x (domain units) and the share of the light that reaches it: the light volume's
// trilinear sample there (its axes the density's permuted by u_lightAxes), or, without shadows,
// the density's sample and full light.
vec2 densityAndLight(vec3 x) {
#ifdef SHADOWS
    vec3 p = x * vec3(textureSize(u_volume, 0));
    return sampleVolume(u_light, vec3(p[u_lightAxes.x], p[u_lightAxes.y], p[u_lightAxes.z])).gr;
#else
    return vec2(densityAt(x), 1.0);
#endif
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
            vec2 here = densityAndLight(x);
            float rho = max(here.x, 0.0);
            if (rho <= 0.0) continue;
            float alpha = 1.0 - exp(-u_sigma * rho * h);
            vec3 emitted = u_smokeColour * (u_ambient + u_lightColour * here.y);
            if (!compositeSample(colour, transmittance, alpha, emitted)) break;
        }
        // [/listing]
    }
    picture = vec4(colour + transmittance * u_background, 1.0 - transmittance);
}
