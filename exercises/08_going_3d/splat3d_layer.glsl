// Exercise 08.3: the layer index of a layered pass. (This file stands in for
// shaders/08_going_3d/splat3d_layer.glsl when you run with --learner or ./course check: the
// liquid's rasterizer splat, shaders/08_going_3d/splat3d.geom, asks it which layer each of a
// particle's squares goes to, and where that layer's cells are.)
// exercises/08_going_3d/README.md says what to do; ./course hint 08 helps, a little more each
// time you ask.
//
// Layer k of a 3D texture attached whole to a framebuffer is its z slice k. Positions are in
// cells, cell (i, j, k) centred at (i + 0.5, j + 0.5, k + 0.5). REACH = ceil(l) is a define: the
// geometry shader runs 2 REACH + 1 times a particle, invocations 0 to 2 REACH.

// [listing splat-layer]
// The layer invocation `invocation` of the particle at `centre` (in cells) draws its square into.
int splatLayer(vec3 centre, int invocation) {
    // TODO: one layer an invocation, together every layer the particle's support can reach.
    // As shipped: every invocation draws into the particle's own layer.
    return int(floor(centre.z));
}

// The z, in cells, of the cell centres on layer `layer`.
float layerCentreZ(int layer) {
    // TODO: where do the cells of z slice `layer` have their centres? As shipped: the layer's number.
    return float(layer);
}
// [/listing]
