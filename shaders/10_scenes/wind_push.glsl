// windPush: the gas's velocity u after a step dt of the drag toward the wind w, du/dt = drag (w - u),
// held w over the step. Exercise 10.1 (exercises/10_scenes/wind_push.glsl): its stub stands in
// for this file.
// [listing wind-push]
vec2 windPush(vec2 u, vec2 w, float drag, float dt) {
    return w + (u - w) * exp(-drag * dt);
}
// [/listing]
