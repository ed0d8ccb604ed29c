#version 410 core
// The mouse (transform feedback): particles within the brush radius move along with the brush,
// fully at its centre and less towards its edge, (1 - (d/R)^2)^2, and take its velocity.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform vec2 u_brush;   // domain units
uniform vec2 u_motion;  // domain units since the last frame
uniform float u_brushRadius;
uniform float u_dt;
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    float q = min(1.0, dot(position - u_brush, position - u_brush) / (u_brushRadius * u_brushRadius));
    float share = (1.0 - q) * (1.0 - q);
    newPosition = position + share * u_motion;
    newVelocity = mix(velocity, u_motion / u_dt, share);
}
