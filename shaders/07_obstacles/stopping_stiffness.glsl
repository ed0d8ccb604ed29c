// The stiffness k at which rho_Obstacle stops a falling drop on an obstacle's surface (exercise
// 07.3's answer; nothing in the chapter calls it, book page 07). The obstacle's density ramp
// rho0 (l dx - phi) / (2 l dx) begins a splat radius outside; across it the push -k grad(rho_Obstacle)
// is k rho0 / (2 l dx) outward, against gravity. The drop's kinetic energy must be spent before
// the surface: (k rho0 / (2 l dx) - g) l dx = v^2 / 2.

// [listing stopping-stiffness]
const float SPLAT_RADIUS = 3.0;      // l, in cells
const float CELL = 1.0 / 128.0;      // dx, domain units
const float REST_DENSITY = 1.0;      // rho0
const float GRAVITY = 9.81;          // domain/s^2

// The smallest k at which a lone drop falling at `speed` (domain/s) into an obstacle's density
// ramp comes to rest no deeper than the obstacle's surface.
float stiffnessToStop(float speed) {
    return (speed * speed + 2.0 * GRAVITY * SPLAT_RADIUS * CELL) / REST_DENSITY;
}
// [/listing]
