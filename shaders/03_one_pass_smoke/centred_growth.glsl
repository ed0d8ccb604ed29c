// How fast GCE11's centred transport blows a wave up (exercise 03.3's answer;
// the chapter's default transport is the semi-Lagrangian fetch, book page 03).
// Forward Euler on the centred difference of u . grad(rho) multiplies a wave of wavenumber k by
// G = 1 - i C sin(k dx), C = |u| dt / dx: |G| = sqrt(1 + C^2 sin^2(k dx)), worst for the wave of
// period four cells (sin = 1). Its amplitude doubles when (1 + C^2)^(n/2) = 2.

// [listing centred-growth]
// The number of steps in which the centred transport doubles the worst wave's amplitude, for a
// uniform flow at Courant number `courant`.
float stepsToDouble(float courant) {
    return 2.0 * log(2.0) / log(1.0 + courant * courant);
}
// [/listing]
