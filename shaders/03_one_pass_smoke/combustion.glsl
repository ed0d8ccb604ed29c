// [listing burn]
// Fire: where the gas is at least at the ignition temperature, fuel burns at a rate: over a
// step a fraction 1 - exp(-rate dt) of it (the exact decay of dF/dt = -rate F, so a large dt
// never burns more fuel than there is). Each unit burned becomes heat_per_fuel of temperature
// and soot_per_fuel of smoke.
float burned(float fuel, float temperature, float fraction, float ignition) {
    return temperature >= ignition ? fuel * fraction : 0.0;
}
// [/listing]
