// The scene's obstacles as signed distance functions, read from uniforms that obstacle_field.cpp
// sets (bindShapes): every pass that needs the shapes includes this file, so the field, the
// boundary and the push-out see the same distances. obstacles_cpu.h's shapeDistance and
// sampleObstacles are the twins. Positions in domain units; phi < 0 inside; the gradient points
// into the fluid. MAX_SHAPES, MAX_BALLS, MAX_HEIGHTS are obstacles_cpu.h's kMax... (defines).
#include "07_obstacles/box_sdf.glsl"
#include "lib/sampling.glsl"

#define KIND_CIRCLE 0
#define KIND_BOX 1
#define KIND_CAPSULE 2
#define KIND_METABALLS 3
#define KIND_TERRAIN 4
#define KIND_MASK 5
#define OPERATION_SUBTRACT 1

uniform int u_shapeCount;
uniform int u_kind[MAX_SHAPES];
uniform int u_operation[MAX_SHAPES];  // 0 union, 1 subtract
uniform vec4 u_place[MAX_SHAPES];     // the reference point at time t (terrain: how far it moved) and (cos, sin) of the angle
uniform vec2 u_shapeVelocity[MAX_SHAPES];
// circle (r); box (half width, half height); capsule (length, r); metaballs (threshold, first
// ball, balls); terrain (first height, heights)
uniform vec4 u_size[MAX_SHAPES];
uniform vec3 u_balls[MAX_BALLS];      // (dx, dy, r) about the shape's reference point
uniform float u_heights[MAX_HEIGHTS];
uniform sampler2D u_maskDistance;     // the mask's phi at the cell centres (the jump flood's)

// (phi, d phi/dx, d phi/dy) of each kind, in the shape's own frame.
vec3 circleDistance(vec2 p, float r) {
    float d = length(p);
    if (d == 0.0) return vec3(-r, 0.0, 1.0);  // the centre: any direction is the nearest
    return vec3(d - r, p / d);
}

vec3 capsuleDistance(vec2 p, float len, float r) {
    return circleDistance(p - vec2(clamp(p.x, -0.5 * len, 0.5 * len), 0.0), r);  // from the segment's nearest point
}

// [listing metaballs]
// f = sum r^2 / |p - c|^2 is the blend; phi = (T - f) / |grad f| its distance estimate. Guards:
// |p - c|^2 at least 1e-12 (a ball's own centre), |grad f| at least 1e-6 (a saddle).
vec3 metaballDistance(vec2 p, float threshold, int first, int count) {
    float f = 0.0;
    vec2 gradF = vec2(0.0);
    for (int k = first; k < first + count; ++k) {
        vec2 d = p - u_balls[k].xy;
        float d2 = max(dot(d, d), 1e-12);
        float w = u_balls[k].z * u_balls[k].z / d2;
        f += w;
        gradF -= 2.0 * w * d / d2;
    }
    float g = max(length(gradF), 1e-6);
    return vec3((threshold - f) / g, -gradF / g);  // f falls outwards: the outward normal is -grad f
}
// [/listing]

// The polyline through (k / (m - 1), h_k); the solid is below it. The sign from the line's
// height over p.x (clamped into [0, 1]), the gradient from the nearest point.
vec3 terrainDistance(vec2 p, int first, int count) {
    int segments = count - 1;
    float best = 1e30;
    vec2 away = vec2(0.0, 1.0);
    for (int k = 0; k < segments; ++k) {
        vec2 a = vec2(float(k) / float(segments), u_heights[first + k]);
        vec2 ab = vec2(float(k + 1) / float(segments), u_heights[first + k + 1]) - a, ap = p - a;
        vec2 d = ap - clamp(dot(ap, ab) / dot(ab, ab), 0.0, 1.0) * ab;  // from the nearest point to p
        float dist = length(d);
        if (dist < best) {
            best = dist;
            away = dist > 0.0 ? d / dist : vec2(-ab.y, ab.x) / length(ab);
        }
    }
    float x = clamp(p.x, 0.0, 1.0) * float(segments);
    int k = min(int(x), segments - 1);
    float height = u_heights[first + k] + (x - float(k)) * (u_heights[first + k + 1] - u_heights[first + k]);
    bool below = p.y < height;
    if (below && best > 0.0) away = -away;  // inside: the outward normal points to the line
    return vec3(below ? -best : best, away);
}

// The mask: its phi between the cell centres bilinearly, the gradient by centred differences a
// cell either side.
float maskPhi(vec2 p) {
    return sampleBilinear(u_maskDistance, p * vec2(textureSize(u_maskDistance, 0))).r;
}
vec3 maskDistance(vec2 p) {
    float h = 1.0 / float(textureSize(u_maskDistance, 0).x);
    vec2 g = vec2(maskPhi(p + vec2(h, 0.0)) - maskPhi(p - vec2(h, 0.0)), maskPhi(p + vec2(0.0, h)) - maskPhi(p - vec2(0.0, h)));
    return vec3(maskPhi(p), g / (2.0 * h));
}

// Shape i at p: its position and rotation applied, the gradient turned back into the domain.
vec3 shapeDistance(int i, vec2 p) {
    int kind = u_kind[i];
    if (kind == KIND_TERRAIN) return terrainDistance(p - u_place[i].xy, int(u_size[i].x), int(u_size[i].y));
    if (kind == KIND_MASK) return maskDistance(p);
    vec2 c = u_place[i].zw;  // (cos, sin)
    vec2 d = p - u_place[i].xy;
    vec2 local = vec2(c.x * d.x + c.y * d.y, -c.y * d.x + c.x * d.y);
    vec4 size = u_size[i];
    vec3 s;
    if (kind == KIND_CIRCLE) s = circleDistance(local, size.x);
    else if (kind == KIND_BOX) s = boxDistance(local, size.xy);
    else if (kind == KIND_CAPSULE) s = capsuleDistance(local, size.x, size.y);
    else s = metaballDistance(local, size.x, int(size.y), int(size.z));
    return vec3(s.x, c.x * s.y - c.y * s.z, c.y * s.y + c.x * s.z);
}

// [listing obstacle-algebra]
// All the obstacles at p, in the scene's order: union min(phi, phi_s), subtraction
// max(phi, -phi_s); the gradient and velocity are those of the shape whose phi was taken.
struct ObstacleSample {
    float phi;
    vec2 gradient;
    vec2 velocity;
};

ObstacleSample sampleObstacles(vec2 p) {
    ObstacleSample o = ObstacleSample(1e30, vec2(0.0), vec2(0.0));
    for (int i = 0; i < u_shapeCount; ++i) {
        vec3 s = shapeDistance(i, p);
        if (u_operation[i] == OPERATION_SUBTRACT) {
            if (-s.x > o.phi) o = ObstacleSample(-s.x, -s.yz, u_shapeVelocity[i]);
        } else if (s.x < o.phi) {
            o = ObstacleSample(s.x, s.yz, u_shapeVelocity[i]);
        }
    }
    return o;
}
// [/listing]
