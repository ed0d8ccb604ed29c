#version 410 core
// Fills the velocity texture with the prescribed flow at time u_time, in domain units per
// second (the formulas of chapters/01_advection/flows.h).
uniform int u_flow;          // 0 translation, 1 rotation, 2 vortex, 3 deformation
uniform float u_time;
uniform float u_period;      // T
uniform vec2 u_translation;
uniform float u_cells;       // cells across the unit square
out vec2 velocity;

const float PI = 3.14159265358979;

void main() {
    vec2 x = gl_FragCoord.xy / u_cells;  // the cell centre, in the domain
    if (u_flow == 0) {
        velocity = u_translation;
    } else if (u_flow == 1) {
        velocity = (2.0 * PI / u_period) * vec2(0.5 - x.y, x.x - 0.5);
    } else {
        // psi = sin^2(pi x) sin^2(pi y) / pi; u = (dpsi/dy, -dpsi/dx)
        vec2 s = sin(PI * x);
        velocity = vec2(s.x * s.x * sin(2.0 * PI * x.y), -sin(2.0 * PI * x.x) * s.y * s.y);
        if (u_flow == 3) velocity *= cos(PI * u_time / u_period);
    }
}
