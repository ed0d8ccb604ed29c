// [listing maccormack]
// MacCormack's correction (Selle et al. 2007). phi_hat is the forward semi-Lagrangian step of
// phi_n and phi_back the backward step of phi_hat: if advection were exact, phi_back would be
// phi_n again, so (phi_n - phi_back) is twice the error of one step, to first order. Half of it
// is added back to phi_hat.
// Near a sharp edge the correction can overshoot; the limiter clamps the result to [lo, hi],
// the range of the phi_n cells the forward step interpolated at the departure point, so no new
// maximum or minimum appears.
vec4 maccormack(vec4 phiN, vec4 phiHat, vec4 phiBack, vec4 lo, vec4 hi, bool limit) {
    vec4 corrected = phiHat + 0.5 * (phiN - phiBack);
    return limit ? clamp(corrected, lo, hi) : corrected;
}
// [/listing]
