// The period of the slowest sloshing of a lake in the chapter's box (exercise 06.3's answer;
// nothing in the chapter calls it, book page 06). Between two walls the slowest standing wave
// has a crest at one wall and a trough at the other: half a wavelength across the box, so its
// wavelength is twice the box, and it runs at c = sqrt(g h) like every long wave.

// [listing sloshing-period]
const float BOX = 1.0;       // the box's width, domain units
const float GRAVITY = 9.81;  // the chapter's default gravity, domain/s^2

// The period, in seconds, of the slowest sloshing of still water `depth` deep across the box.
float sloshingPeriod(float depth) {
    return 2.0 * BOX / sqrt(GRAVITY * depth);
}
// [/listing]
