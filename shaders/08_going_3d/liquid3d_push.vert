#version 410 core
// The mouse's force on the 3D liquid (transform feedback; twin brushPush3d): chapter 05's push
// seen along z, as the picture is. The particles within the brush's radius of it in x and y, at
// any depth, move with (1 - q)^2 of its motion (q = d^2 / R^2) and take that share of its velocity.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform vec2 u_brush;   // domain units
uniform vec2 u_motion;  // domain units since the last frame
uniform float u_brushRadius;
uniform float u_dt;
uniform float u_cells;
out vec3 newPosition;
out vec3 newVelocity;

void main() {
    vec2 d = position.xy - u_brush;
    float q = min(1.0, dot(d, d) / (u_brushRadius * u_brushRadius));
    float share = (1.0 - q) * (1.0 - q);
    float gap = WALL_GAP / u_cells;
    newPosition = clamp(position + share * vec3(u_motion, 0.0), vec3(gap), vec3(1.0 - gap));
    newVelocity = mix(velocity, vec3(u_motion / u_dt, 0.0), share);
}
