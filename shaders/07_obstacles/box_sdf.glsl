// [listing box-sdf]
// The signed distance from p to the boundary of a box of half sizes halfSize centred at the origin,
// axes aligned, and its gradient: returns (phi, d phi/dx, d phi/dy). phi < 0 inside. Outside, the
// distance to the nearest point of the box (a face, or a corner beyond both faces) and the unit
// vector from that point to p; inside, minus the distance to the nearest face and that face's
// outward normal. obstacles_cpu.h's boxDistance is the twin.
vec3 boxDistance(vec2 p, vec2 halfSize) {
    vec2 q = abs(p) - halfSize;  // per axis: how far beyond the face (> 0) or inside it (< 0)
    vec2 s = vec2(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0);  // back to p's quadrant
    if (q.x > 0.0 || q.y > 0.0) {  // outside: only the axes beyond their face count
        vec2 beyond = max(q, 0.0);
        float phi = length(beyond);
        return vec3(phi, s * beyond / phi);
    }
    // inside: the nearest face is the one q is largest (least negative) for
    return q.x > q.y ? vec3(q.x, s.x, 0.0) : vec3(q.y, 0.0, s.y);
}
// [/listing]
