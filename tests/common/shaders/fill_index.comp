#version 430 core
// Test kernel: every texel of a 2D or 3D image gets x + 100 y + 10000 z + u_offset.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 1) in;
layout(r32f, binding = 0) uniform writeonly image3D u_target;
uniform float u_offset;

void main() {
    ivec3 c = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(c, imageSize(u_target)))) return;
    imageStore(u_target, c, vec4(float(c.x) + 100.0 * float(c.y) + 10000.0 * float(c.z) + u_offset));
}
