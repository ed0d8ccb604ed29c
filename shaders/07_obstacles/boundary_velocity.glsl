// [listing boundary-velocity]
// The Neumann condition at a moving wall: the fluid may slide along the obstacle but not pass
// through it, so its velocity relative to the obstacle has no normal component,
// (u - obstacleVelocity) . normal = 0. The tangential part of u is kept. normal is a unit vector.
// obstacles_cpu.h's boundaryVelocity is the twin.
vec2 boundaryVelocity(vec2 u, vec2 obstacleVelocity, vec2 normal) {
    float approach = dot(u - obstacleVelocity, normal);  // the normal part relative to the wall
    return u - approach * normal;
}
// [/listing]
