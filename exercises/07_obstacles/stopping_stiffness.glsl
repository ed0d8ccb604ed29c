// Exercise 07.3: the stiffness that stops a falling drop on an obstacle. (This file stands in for
// shaders/07_obstacles/stopping_stiffness.glsl when you run ./course check.)
// exercises/07_obstacles/README.md says what to derive; ./course hint 07.3 helps, a little more
// each time you ask.

// [listing stopping-stiffness]
const float SPLAT_RADIUS = 3.0;      // l, in cells
const float CELL = 1.0 / 128.0;      // dx, domain units
const float REST_DENSITY = 1.0;      // rho0
const float GRAVITY = 9.81;          // domain/s^2

// A lone drop of chapter 05's liquid falls straight down at `speed` (domain/s) onto the flat top
// of an obstacle. Only two things act on it: gravity, and the push -k grad(rho_Obstacle) of the
// obstacle's density (book page 07), through chapter 05's u += dt (-k grad(rho + rho_Obstacle) + g).
//
// TODO: return the smallest stiffness k that stops the drop before it reaches the obstacle's
// surface (phi = 0). As shipped: the chapter's default k, whatever the speed.
float stiffnessToStop(float speed) {
    return 0.1;  // TODO
}
// [/listing]
