// Exercise 09.2: the symmetric pressure force. (This file stands in for
// shaders/09_measuring/pressure_term.glsl when you run with --learner or ./course check.)
// exercises/09_measuring/README.md says what to do; ./course hint 09 helps, a little more each
// time you ask.
// [listing pressure-term]
// The pressure part of the pair (i, j)'s force: forces.comp gives particle i the acceleration
// -m pressureTerm(...) grad W_ij for each neighbour j, with P the pressures and rho the
// densities of the two particles. It must push the pair apart as hard in both directions.
float pressureTerm(float pressureI, float rhoI, float pressureJ, float rhoJ) {
    // TODO: the pair's pressure term. As shipped it is 0: nothing pushes, and the liquid falls
    // through itself onto the floor.
    return 0.0;
}
// [/listing]
