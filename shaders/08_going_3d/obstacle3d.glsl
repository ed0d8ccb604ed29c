// The 3D liquid's obstacles as signed distances (obstacles_3d_cpu.h has the conventions and the
// CPU twin, sampleObstacles3): a terrain y = h(x, z) of Gaussian bumps and a spherical stone,
// their union; positions in domain units. The host sets the uniforms (ObstacleField3d::bind):
// the stone's centre and velocity at the step's time, computed on the CPU from its path and drag.
const int MAX_BUMPS = 8;  // obstacles_3d_cpu.h's kMaxBumps3

uniform bool u_hasTerrain;
uniform float u_terrainBase;
uniform int u_bumpCount;
uniform vec4 u_bumps[MAX_BUMPS];  // x, z, height, width
uniform bool u_hasStone;
uniform vec4 u_stone;             // centre x, y, z and radius
uniform vec3 u_stoneVelocity;     // domain/s

struct ObstacleSample3 {
    float phi;
    vec3 gradient;
    vec3 velocity;
};

ObstacleSample3 terrainDistance(vec3 p) {
    float h = u_terrainBase, hx = 0.0, hz = 0.0;
    for (int b = 0; b < u_bumpCount; ++b) {
        float dx = p.x - u_bumps[b].x, dz = p.z - u_bumps[b].y, w2 = u_bumps[b].w * u_bumps[b].w;
        float e = u_bumps[b].z * exp(-(dx * dx + dz * dz) / w2);
        h += e;
        hx += -2.0 * dx / w2 * e;
        hz += -2.0 * dz / w2 * e;
    }
    float norm = sqrt(1.0 + hx * hx + hz * hz);
    return ObstacleSample3((p.y - h) / norm, vec3(-hx, 1.0, -hz) / norm, vec3(0.0));
}

ObstacleSample3 stoneDistance(vec3 p) {
    vec3 d = p - u_stone.xyz;
    float r = length(d);
    return ObstacleSample3(r - u_stone.w, r > 0.0 ? d / r : vec3(0.0, 1.0, 0.0), u_stoneVelocity);
}

ObstacleSample3 sampleObstacles3(vec3 p) {
    ObstacleSample3 s = ObstacleSample3(1e30, vec3(0.0, 1.0, 0.0), vec3(0.0));
    if (u_hasTerrain) s = terrainDistance(p);
    if (u_hasStone) {
        ObstacleSample3 b = stoneDistance(p);
        if (b.phi < s.phi) s = b;
    }
    return s;
}
