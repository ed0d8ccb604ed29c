// Exercise 07.1: the box's signed distance and its gradient. (This file stands in for
// shaders/07_obstacles/box_sdf.glsl when you run with --learner or ./course check.)
// exercises/07_obstacles/README.md says what to do; ./course hint 07.1 helps, a little more each
// time you ask.
// [listing box-sdf]
// The signed distance from p to the boundary of a box of half sizes halfSize centred at the origin,
// axes aligned, and its gradient: returns (phi, d phi/dx, d phi/dy). phi < 0 inside, > 0
// outside, and |phi| the distance to the box's outline. The gradient is a unit vector pointing
// away from the box: outside, from the nearest point of the box towards p; inside, the outward
// normal of the nearest face.
vec3 boxDistance(vec2 p, vec2 halfSize) {
    // TODO: the distance and its gradient. As shipped every point is a whole domain away from
    // the box, with no gradient: the box is nowhere, and the fluid flows through it.
    return vec3(1.0, 0.0, 0.0);
}
// [/listing]
