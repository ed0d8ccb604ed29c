#version 410 core
// A plain copy, one texel in, one out: the benchmarks' yardstick for memory bandwidth.
uniform sampler2D u_field;
out vec4 value;

void main() {
    value = texelFetch(u_field, ivec2(gl_FragCoord.xy), 0);
}
