#version 410 core
// Test update (transform feedback): each particle moves by u_dt times its velocity, its
// velocity turns a quarter turn, and its first attribute (when there is one) is untouched.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform float u_dt;
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    newPosition = position + u_dt * velocity;
    newVelocity = vec2(-velocity.y, velocity.x);
}
