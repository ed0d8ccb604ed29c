// Exercise 07.2: the boundary condition at a moving wall. (This file stands in for
// shaders/07_obstacles/boundary_velocity.glsl when you run with --learner or ./course check.)
// exercises/07_obstacles/README.md says what to do; ./course hint 07.2 helps, a little more each
// time you ask.
// [listing boundary-velocity]
// The velocity of the fluid at a cell beside an obstacle: the fluid may slide along the obstacle
// but not pass through it. u is the fluid's velocity, obstacleVelocity the obstacle's there
// (zero when it stands still), normal the unit normal of the obstacle's surface, pointing out
// of the obstacle into the fluid. Velocities in domain units per second.
vec2 boundaryVelocity(vec2 u, vec2 obstacleVelocity, vec2 normal) {
    // TODO: the velocity the wall allows. As shipped the fluid keeps its velocity: it flows into
    // the obstacle as if it were not there.
    return u;
}
// [/listing]
