// [listing emitter]
// How much of the cell centred at p (in cells) an emitter's disk covers: 1 inside, 0 outside,
// and across the one cell the rim passes through a linear ramp in the distance, so the covered
// area sums to pi R^2 within a fraction of a percent even for a disk a few cells wide (a cell
// counted in or out whole would make the amount emitted jump as the disk moves).
float emitterCoverage(vec2 p, vec2 centre, float radius) {
    return clamp(radius - length(p - centre) + 0.5, 0.0, 1.0);
}
// [/listing]
