#version 410 core
// The full-volume pass's vertices (gl/volume.h): lib/fullscreen.vert's one triangle covering the
// viewport, drawn once per layer of the target (instanced); the instance number is the layer,
// which lib/volume.geom sends the triangle to. gl::drawVolumeBox draws a run of layers only, from
// u_firstLayer (0, the uniform's default, for the whole volume).
uniform int u_firstLayer;
out vec2 v_uvVertex;
flat out int v_layerVertex;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uvVertex = corner;
    v_layerVertex = u_firstLayer + gl_InstanceID;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
