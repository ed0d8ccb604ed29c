#version 410 core
// The liquid's picture: each pixel's ray stops at the first crossing of the density's iso-level.
// Samples at t0 + i h (i = 0..u_steps) find the first step that goes from below the level to
// above it; u_bisections halvings of that step place the surface, shaded from the density's
// gradient: a diffuse term under the light, then Schlick's fresnel term blending towards an
// environment colour (a sky gradient) seen in the reflected direction. Out: a = 1 on the surface,
// 0 (and the background) for a ray that misses it. The CPU twin: castLiquid
// (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "08_going_3d/raycast.glsl"

uniform int u_steps;
uniform int u_bisections;
uniform float u_iso;           // the iso-level, in the field's units
uniform float u_ambient, u_fresnelF0;
uniform vec3 u_liquidColour, u_lightColour, u_background, u_horizon, u_zenith;
uniform vec3 u_towardsLight;   // unit
out vec4 picture;

// The outward normal at x: density grows into the liquid, so the normal is -grad rho, from
// centred differences one cell apart (the ray's own direction where the gradient vanishes).
vec3 surfaceNormal(vec3 x, vec3 d) {
    vec3 p = x * vec3(textureSize(u_volume, 0));
    vec3 g = vec3(sampleVolume(u_volume, p + vec3(1.0, 0.0, 0.0))[u_channel] - sampleVolume(u_volume, p - vec3(1.0, 0.0, 0.0))[u_channel],
                  sampleVolume(u_volume, p + vec3(0.0, 1.0, 0.0))[u_channel] - sampleVolume(u_volume, p - vec3(0.0, 1.0, 0.0))[u_channel],
                  sampleVolume(u_volume, p + vec3(0.0, 0.0, 1.0))[u_channel] - sampleVolume(u_volume, p - vec3(0.0, 0.0, 1.0))[u_channel]);
    return dot(g, g) > 1e-20 ? -normalize(g) : -d;
}

vec3 shade(vec3 x, vec3 d) {
    vec3 n = surfaceNormal(x, d);
    float diffuse = max(dot(n, u_towardsLight), 0.0);
    vec3 base = u_liquidColour * (u_ambient + diffuse * u_lightColour);
    float facing = clamp(dot(n, -d), 0.0, 1.0);
    float fresnel = u_fresnelF0 + (1.0 - u_fresnelF0) * pow(1.0 - facing, 5.0);
    vec3 r = reflect(d, n);
    vec3 environment = mix(u_horizon, u_zenith, clamp(r.y, 0.0, 1.0));
    return mix(base, environment, fresnel);
}

void main() {
    vec3 o = u_eye, d = cameraRay(gl_FragCoord.xy);
    float t0, t1;
    if (enterCube(o, d, t0, t1)) {
        float h = (t1 - t0) / float(u_steps);
        bool hit = densityAt(o + t0 * d) >= u_iso;  // inside at the entry: the wall is the surface
        float tHit = t0;
        // [listing iso-crossing]
        for (int i = 1; i <= u_steps && !hit; ++i) {
            float t = t0 + float(i) * h;
            if (densityAt(o + t * d) >= u_iso) {
                float below = t - h, above = t;
                for (int b = 0; b < u_bisections; ++b) {
                    float middle = 0.5 * (below + above);
                    if (densityAt(o + middle * d) >= u_iso) above = middle;
                    else below = middle;
                }
                tHit = 0.5 * (below + above);
                hit = true;
            }
        }
        // [/listing]
        if (hit) {
            picture = vec4(shade(o + tHit * d, d), 1.0);
            return;
        }
    }
    picture = vec4(u_background, 0.0);
}
