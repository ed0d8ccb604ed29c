// [listing normalise]
// The velocity of a cell from its splat sums (the paper's §4): sums.x is the total weight
// sum W, sums.yz the momentum sum W u. The velocity is their quotient where the weight is at
// least WEIGHT_GUARD (a few particles near enough to say), and no velocity at all below it:
// never a division by zero or by a weight so small that one far particle decides alone.
vec2 normalisedVelocity(vec4 sums) {
    if (sums.x < WEIGHT_GUARD) return vec2(0.0);
    return sums.yz / sums.x;
}
// [/listing]
