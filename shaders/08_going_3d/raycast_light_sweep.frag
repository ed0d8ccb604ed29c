#version 410 core
// "light volume (smoke)" by the sweep (light_volume = sweep, the default): one layer of the light
// volume a draw, in order from the layer nearest the light, each carrying the transmittance of the
// layer before it. The layers are cut across the light's dominant axis (the axis along which it
// travels furthest): the light volume's axes are the density's permuted so that this axis is its
// z (u_axes: the density's axis along each of the light volume's x, y, z), so that each layer is
// one layer of the light volume's texture. From a cell's centre x the light reaches the next
// layer's plane after toNext = 1 / (n_c |l_c|) (domain units), at y = x + toNext l, where the
// layer before (u_previous, its transmittance T carried in a 2D field) is read bilinearly; the
// density between x and y, sampled at their midpoint, takes its share off:
//   T(x) = T_previous(y) exp(-sigma rho(x + toNext l / 2) toNext).
// Where the light does not cross the layer before between its cell centres (the first layer; a
// ray that leaves the cube first, through a side face; or one that crosses it in the half cell
// beside a wall, where a blend would stretch the edge cell's light to the wall) it comes from
// outside the cube: T = 1 at the exit, one midpoint step over the chord t1 to it,
//   T(x) = exp(-sigma rho(x + t1 l / 2) t1),
// which at the outermost centres is what the blend there gives (the edge cell's own chord). Cost: 13 texels a cell (the
// midpoint's trilinear 8, the bilinear 4 and the cell's own density), where the march
// (raycast_light.frag) reads 8 a step of light_steps; what it changes is where the density is
// sampled (at one cell's spacing along the light, finer than the march's light_steps) and the
// bilinear blend of T in each layer. Out: (T, the density at the cell) into the light volume, so
// that the view march reads both in one trilinear sample; T again into the carried layer. Its CPU
// twin: lightSweep (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "lib/sampling.glsl"
#include "08_going_3d/raycast.glsl"

uniform ivec3 u_axes;          // the density's axis along the light volume's x, y and z
uniform int u_layer;           // the layer drawn: its index along the density's axis u_axes.z
uniform sampler2D u_previous;  // T of the layer before, nearer the light (unread for the first)
uniform float u_sigma;         // absorption per unit density per domain unit
uniform vec3 u_towardsLight;   // unit
layout(location = 0) out vec2 lit;
layout(location = 1) out float carried;

void main() {
    ivec3 n = textureSize(u_volume, 0);
    ivec3 cell;
    cell[u_axes.x] = int(gl_FragCoord.x), cell[u_axes.y] = int(gl_FragCoord.y), cell[u_axes.z] = u_layer;
    vec3 x = (vec3(cell) + 0.5) / vec3(n);
    float t0, t1;
    enterCube(x, u_towardsLight, t0, t1);
    // [listing light-sweep]
    float toNext = 1.0 / (float(n[u_axes.z]) * abs(u_towardsLight[u_axes.z]));
    vec3 y = x + toNext * u_towardsLight;
    vec2 across = vec2(y[u_axes.x] * float(n[u_axes.x]), y[u_axes.y] * float(n[u_axes.y]));  // in the layer's cells
    vec2 last = vec2(float(n[u_axes.x]), float(n[u_axes.y])) - 0.5;
    float T = 1.0, segment = t1;  // from outside the cube, straight to its exit
    if (t1 > toNext && all(greaterThanEqual(across, vec2(0.5))) && all(lessThanEqual(across, last))) {
        segment = toNext;  // from the layer before, between its cell centres
        T = sampleBilinear(u_previous, across).r;
    }
    T *= exp(-u_sigma * max(densityAt(x + 0.5 * segment * u_towardsLight), 0.0) * segment);
    // [/listing]
    lit = vec2(T, texelFetch(u_volume, cell, 0)[u_channel]);
    carried = T;
}
