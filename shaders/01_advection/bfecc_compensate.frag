#version 410 core
// BFECC (Kim et al. 2005), second pass: phi_tilde = phi_n + (phi_n - phi_back) / 2, the start
// of the step with half of the round trip's error taken out in advance.
uniform sampler2D u_field;     // phi_n
uniform sampler2D u_backward;  // phi_back
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float phi = texelFetch(u_field, c, 0).r;
    value = phi + 0.5 * (phi - texelFetch(u_backward, c, 0).r);
}
