// [listing kernel]
// The paper's splatting kernel (Guay & Vennier 2012, eq. 8), r and l in cells:
//   W(r, l) = (e^(1 - r/l) - 1) / (e - 1)  for r < l,  0 at and beyond r = l.
// 1 at the particle's centre, falling to 0 at the edge of its disk. Beyond r = l the shifted
// exponential is negative, so max(., 0) is the cut: one formula and no branch, which a GPU (and
// a CPU renderer, eight lanes at once) runs without taking both sides.
float exponentialW(float r, float l) {
    const float e = 2.718281828459045;
    return max(exp(1.0 - r / l) - 1.0, 0.0) / (e - 1.0);
}
// [/listing]
