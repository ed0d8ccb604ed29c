// Exercise 03.3: how fast GCE11's centred transport blows a wave up. (This file stands in for
// shaders/03_one_pass_smoke/centred_growth.glsl when you run ./course check.)
// exercises/03_one_pass_smoke/README.md says what to derive; ./course hint 03.3 helps, a little
// more each time you ask.

// [listing centred-growth]
// The density carried by a uniform flow along x at Courant number courant = |u| dt / dx, with the
// continuity line of exercise 03.1 as GCE11 writes it (density_transport = centred: the centred
// difference of rho, one forward Euler step) and nothing else: no pressure, no clamp, no viscosity.
//
// TODO: return the number of steps in which the fastest-growing wave's amplitude doubles. As
// shipped: never (the transport stable), which the book says it is not.
float stepsToDouble(float courant) {
    return 1e9;  // TODO
}
// [/listing]
