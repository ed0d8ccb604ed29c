// The cell a fragment of a full-volume pass computes (gl/volume.h; lib/volume.geom sets the
// layer). Include it in the fragment shader of a volumeProgram. Positions are in cells, as in
// 2D: cell (i, j, k) has its centre at (i + 0.5, j + 0.5, k + 0.5).
flat in int v_layer;

// This fragment's cell (i, j, k): x and y from the pixel, z from the layer.
ivec3 volumeCell() {
    return ivec3(ivec2(gl_FragCoord.xy), v_layer);
}

// Its centre in cells. gl_FragCoord.xy is already a pixel's centre (i + 0.5, j + 0.5); the layer
// is an integer, so z takes the half cell here.
vec3 volumeCentre() {
    return vec3(gl_FragCoord.xy, float(v_layer) + 0.5);
}
