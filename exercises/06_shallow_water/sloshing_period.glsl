// Exercise 06.3: the period of a lake's slowest sloshing. (This file stands in for
// shaders/06_shallow_water/sloshing_period.glsl when you run ./course check.)
// exercises/06_shallow_water/README.md says what to derive; ./course hint 06.3 helps, a little
// more each time you ask.

// [listing sloshing-period]
const float BOX = 1.0;       // the box's width, domain units
const float GRAVITY = 9.81;  // the chapter's default gravity, domain/s^2

// Still water `depth` deep fills the box from wall to wall; tilt its surface a little and let go:
// it sloshes from one wall to the other and back. The slowest of its standing waves has one crest
// and one trough, at the walls.
//
// TODO: return the period of that slowest sloshing, in seconds. As shipped: one second, whatever
// the depth.
float sloshingPeriod(float depth) {
    return 1.0;  // TODO
}
// [/listing]
