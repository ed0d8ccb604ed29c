#version 410 core
// The 3D rasterizer splat, stage 2 (the paper's splat made layered): the geometry shader runs
// LAYERS = 2 REACH + 1 times a particle (instanced, gl_InvocationID), REACH = ceil(l) (both
// defines, from Splatter3d). splat3d_layer.glsl says which layer invocation m takes (from REACH
// below the particle's own to REACH above it: every layer whose cell centres can lie within l of
// the particle) and where that layer's cell centres are. On that layer the support is a disk of
// radius sqrt(l^2 - dz^2) about the particle; the invocation emits a square of half side that
// radius + 1/2 (every cell centre of the disk, half a cell to spare) into the layer (gl_Layer)
// of the layered framebuffer. Layers outside the grid, or that the support misses, get nothing;
// the rasterizer clips the square to the grid's x and y.
layout(points, invocations = LAYERS) in;
layout(triangle_strip, max_vertices = 4) out;
uniform float u_cells;
uniform float u_radius;  // l, in cells
in vec3 v_centre[];
in vec3 v_velocity[];
flat out vec3 g_centre;
flat out vec3 g_velocity;
flat out float g_layerZ;  // the z of this layer's cell centres, in cells

#include "08_going_3d/splat3d_layer.glsl"

void main() {
    int layer = splatLayer(v_centre[0], gl_InvocationID);
    if (layer < 0 || layer >= int(u_cells)) return;
    float z = layerCentreZ(layer);
    float dz = z - v_centre[0].z;
    float slice = u_radius * u_radius - dz * dz;  // the disk's radius, squared
    if (slice <= 0.0) return;
    float half_side = sqrt(slice) + 0.5;
    for (int k = 0; k < 4; ++k) {
        vec2 corner = v_centre[0].xy + half_side * vec2(k % 2 == 0 ? -1.0 : 1.0, k < 2 ? -1.0 : 1.0);
        g_centre = v_centre[0];
        g_velocity = v_velocity[0];
        g_layerZ = z;
        gl_Layer = layer;
        gl_Position = vec4(corner / u_cells * 2.0 - 1.0, 0.0, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}
