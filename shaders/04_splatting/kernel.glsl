// [listing kernel]
// The paper's splatting kernel (Guay & Vennier 2012, eq. 8), r and l in cells:
//   W(r, l) = (e^(1 - r/l) - 1) / (e - 1)  for r < l,  0 at and beyond r = l.
// 1 at the particle's centre, falling to 0 at the edge of its disk.
float exponentialW(float r, float l) {
    if (r >= l) return 0.0;
    const float e = 2.718281828459045;
    return (exp(1.0 - r / l) - 1.0) / (e - 1.0);
}
// [/listing]
