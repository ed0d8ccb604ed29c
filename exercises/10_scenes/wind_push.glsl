// Exercise 10.1: the wind's drag (exercises/10_scenes/README.md). The wind effect
// (chapters/10_scenes/wind.h) calls windPush once a cell a step, in its pass "wind: drag".
// Return the gas's velocity after a step dt of du/dt = drag (w - u), the wind w held over the
// step. It must hold for any drag dt, however large (a stiff drag, a long step).
// [listing wind-push]
vec2 windPush(vec2 u, vec2 w, float drag, float dt) {
    return u;  // TODO: the velocity after the step
}
// [/listing]
