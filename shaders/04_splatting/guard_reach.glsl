// How far from a lone particle a cell still passes the normalisation's weight guard (exercise
// 04.3's answer; nothing in the chapter calls it, book page 04). The paper's kernel,
// (e^(1 - r/l) - 1) / (e - 1), falls to the guard where e^(1 - r/l) = 1 + guard (e - 1).

// [listing guard-reach]
// The distance, as a share r / l of the splat radius, at which the paper's kernel falls to
// `guard` (0 < guard <= 1): a cell reached by one particle only gets a velocity within it.
float guardReach(float guard) {
    const float e = 2.718281828459045;
    return 1.0 - log(1.0 + guard * (e - 1.0));
}
// [/listing]
