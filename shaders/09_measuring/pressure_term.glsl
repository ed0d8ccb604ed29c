// [listing pressure-term]
// The pressure part of the pair (i, j)'s force, Monaghan's symmetric form: particle i takes
// -m (P_i / rho_i^2 + P_j / rho_j^2) grad W_ij, and j the same with grad W_ji = -grad W_ij,
// so the pair's pushes are equal and opposite and the liquid's momentum is kept.
float pressureTerm(float pressureI, float rhoI, float pressureJ, float rhoJ) {
    return pressureI / (rhoI * rhoI) + pressureJ / (rhoJ * rhoJ);
}
// [/listing]
