#version 410 core
// The liquid's picture: each pixel's ray stops at the first surface it meets, of the liquid (where
// the density crosses its iso-level) or of a solid (chapter 08's terrain and stone, drawn from
// their own signed distances: obstacle3d.glsl, its uniforms set by the host as for the obstacle
// passes). Samples at t0 + i h (i = 0..u_steps) find the first step that goes from outside to
// inside the union of the liquid and the solids; u_bisections halvings of that step place the
// surface, so whichever is nearer the eye hides the other: the picture's depth order. Inside a
// solid there, the hit is that solid's (the nearer shape's), shaded by its colour under a diffuse
// and an ambient light from its distance's gradient; otherwise the liquid's, shaded from the
// density's gradient: a diffuse term under the light, then Schlick's fresnel term blending towards
// an environment colour (a sky gradient) seen in the reflected direction. Out: a = 1 on a surface,
// 0 (and the background) for a ray that misses them. The CPU twin: castLiquid
// (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "08_going_3d/raycast.glsl"
#include "08_going_3d/obstacle3d.glsl"

uniform int u_steps;
uniform int u_bisections;
uniform float u_iso;           // the iso-level, in the field's units
uniform float u_ambient, u_fresnelF0;
uniform vec3 u_liquidColour, u_lightColour, u_background, u_horizon, u_zenith;
uniform vec3 u_terrainColour, u_stoneColour;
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

// [listing solids]
// The nearer of the solids at x: its signed distance (1e30 where the scene has none), its outward
// normal and its colour.
ObstacleSample3 nearestSolid(vec3 x, out vec3 colour) {
    ObstacleSample3 s = ObstacleSample3(1e30, vec3(0.0, 1.0, 0.0), vec3(0.0));
    colour = u_terrainColour;
    if (u_hasTerrain) s = terrainDistance(x);
    if (u_hasStone) {
        ObstacleSample3 b = stoneDistance(x);
        if (b.phi < s.phi) {
            s = b;
            colour = u_stoneColour;
        }
    }
    return s;
}

float solidDistance(vec3 x) {
    vec3 colour;
    return nearestSolid(x, colour).phi;
}

// A solid under a diffuse and an ambient light, from its distance's gradient.
vec3 shadeSolid(vec3 x) {
    vec3 colour;
    vec3 n = nearestSolid(x, colour).gradient;
    float diffuse = max(dot(n, u_towardsLight), 0.0);
    return colour * (u_ambient + diffuse * u_lightColour);
}
// [/listing]

// Inside the liquid or a solid.
bool inside(vec3 x) {
    return densityAt(x) >= u_iso || solidDistance(x) < 0.0;
}

void main() {
    vec3 o = u_eye, d = cameraRay(gl_FragCoord.xy);
    float t0, t1;
    if (enterCube(o, d, t0, t1)) {
        float h = (t1 - t0) / float(u_steps);
        bool hit = inside(o + t0 * d);  // inside at the entry: the wall is the surface
        float tHit = t0, tInside = t0;
        // [listing iso-crossing]
        for (int i = 1; i <= u_steps && !hit; ++i) {
            float t = t0 + float(i) * h;
            if (inside(o + t * d)) {
                float below = t - h, above = t;
                for (int b = 0; b < u_bisections; ++b) {
                    float middle = 0.5 * (below + above);
                    vec3 m = o + middle * d;
                    if (densityAt(m) >= u_iso || solidDistance(m) < 0.0) above = middle;
                    else below = middle;
                }
                tHit = 0.5 * (below + above);
                tInside = above;
                hit = true;
            }
        }
        // [/listing]
        if (hit) {
            // the surface is the solid's where the bracket's inner end is inside a solid
            bool solid = solidDistance(o + tInside * d) < 0.0;
            picture = vec4(solid ? shadeSolid(o + tHit * d) : shade(o + tHit * d, d), 1.0);
            return;
        }
    }
    picture = vec4(u_background, 0.0);
}
