#version 430 core
// Test storage: the write side's position is the read side's times u_scale, plus the index.
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer ReadPosition { float readPosition[]; };
layout(std430, binding = 2) writeonly buffer WritePosition { float writePosition[]; };
uniform int u_count;
uniform float u_scale;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count) return;
    writePosition[2 * i] = u_scale * readPosition[2 * i] + float(i);
    writePosition[2 * i + 1] = u_scale * readPosition[2 * i + 1];
}
