// What both ray marches share (raycast_smoke.frag, raycast_liquid.frag): the camera's ray through
// a pixel, the ray's entry and exit of the unit cube, and the density along it: one channel of
// the chapter's trilinear sample (sample_volume.glsl). Positions along rays are in domain units (the cube [0, 1]^3); a sample converts to
// cells, x n, cell (i, j, k)'s centre at (i + 0.5, j + 0.5, k + 0.5) as in lib/sampling.glsl.
// The CPU twin of every function here is in chapters/08_going_3d/ray_caster_cpu.cpp.
#include "08_going_3d/sample_volume.glsl"

uniform vec3 u_eye;       // the camera's eye, domain units
uniform vec3 u_forward;   // unit, towards the cube's centre
uniform vec3 u_right;     // the camera's right, scaled by tan(fov / 2) * aspect
uniform vec3 u_up;        // its up, scaled by tan(fov / 2)
uniform vec2 u_pictureSize;
uniform sampler3D u_volume;
uniform int u_channel;    // the channel of u_volume that holds the density

// Below this transmittance a march stops: less than an 8-bit picture's last step shows.
const float kOpaque = 1.0 / 256.0;

// The ray from the eye through `pixel` (gl_FragCoord.xy: a pixel's centre is at i + 0.5).
vec3 cameraRay(vec2 pixel) {
    vec2 s = 2.0 * pixel / u_pictureSize - 1.0;
    return normalize(u_forward + s.x * u_right + s.y * u_up);
}

// [listing slab]
// The ray o + t d enters the cube at t0 and leaves it at t1: on each axis it is between the
// axis's two planes for t between (0 - o) / d and (1 - o) / d (in either order), and inside the
// cube where all three intervals overlap. t0 is clamped to 0 for an eye inside the cube.
bool enterCube(vec3 o, vec3 d, out float t0, out float t1) {
    vec3 away = vec3(d.x < 0.0 ? -1e-8 : 1e-8, d.y < 0.0 ? -1e-8 : 1e-8, d.z < 0.0 ? -1e-8 : 1e-8);
    vec3 inv = 1.0 / mix(d, away, lessThan(abs(d), vec3(1e-8)));  // a ray parallel to a face
    vec3 ta = (vec3(0.0) - o) * inv, tb = (vec3(1.0) - o) * inv;
    vec3 near = min(ta, tb), far = max(ta, tb);
    t0 = max(max(near.x, near.y), max(near.z, 0.0));
    t1 = min(min(far.x, far.y), far.z);
    return t1 > t0;
}
// [/listing]

// The density at x (domain units): channel u_channel of the volume's sample there.
float densityAt(vec3 x) {
    return sampleVolume(u_volume, x * vec3(textureSize(u_volume, 0)))[u_channel];
}
