// Which layer of the layered framebuffer each of a particle's squares goes to, in the 3D
// rasterizer splat (splat3d.geom), and where that layer's cells are. Layer k of a 3D texture
// attached whole is its z slice k: cells (i, j, k), centred at (i + 0.5, j + 0.5, k + 0.5) in
// cells. REACH = ceil(l), a define from Splatter3d: the geometry shader runs LAYERS = 2 REACH + 1
// times a particle, invocations 0 to 2 REACH. Exercise 08.3 is this file (exercises/08_going_3d/).

// [listing splat-layer]
// The layer invocation `invocation` of the particle at `centre` (in cells) draws its square into:
// the invocations run from REACH layers below the particle's own layer to REACH above it, so that
// every layer whose cell centres can lie within l of the particle gets one.
int splatLayer(vec3 centre, int invocation) {
    return int(floor(centre.z)) - REACH + invocation;
}

// The z, in cells, of the cell centres on layer `layer`: where each fragment of that layer
// measures its cell's 3D distance to the particle from.
float layerCentreZ(int layer) {
    return float(layer) + 0.5;
}
// [/listing]
