// The PIC share r that halves a particle's velocity noise in a given number of steps (exercise
// 05.3's answer; the chapter's own r is a parameter, 0.05 by default, book page 05).
// The blend keeps (1 - r) of the particle's difference from the grid's velocity each step,
// forces or not: the grid's gain is added to both alike. Halved in n steps: (1 - r)^n = 1/2.

// [listing pic-share]
// The share of PIC, per step, after which a particle's difference from the grid's velocity is
// half what it was `steps` steps before.
float picShareForHalfLife(float steps) {
    return 1.0 - exp2(-1.0 / steps);
}
// [/listing]
