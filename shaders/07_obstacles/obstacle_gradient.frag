#version 410 core
// grad phi by centred differences over two cells (one-sided in the domain's edge cells), the
// paper's way (obstacle_gradient = fd); phi and rho_obstacle are kept.
uniform sampler2D u_field;  // (phi, analytic grad, rho_obstacle)
uniform float u_dx;
out vec4 field;

float phiAt(ivec2 c) { return texelFetch(u_field, c, 0).r; }

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy), last = textureSize(u_field, 0) - 1;
    ivec2 lo = max(c - 1, ivec2(0)), hi = min(c + 1, last);  // one-sided at the edges
    vec2 grad = vec2((phiAt(ivec2(hi.x, c.y)) - phiAt(ivec2(lo.x, c.y))) / (float(hi.x - lo.x) * u_dx),
                     (phiAt(ivec2(c.x, hi.y)) - phiAt(ivec2(c.x, lo.y))) / (float(hi.y - lo.y) * u_dx));
    vec4 here = texelFetch(u_field, c, 0);
    field = vec4(here.r, grad, here.a);
}
