#version 410 core
// A pass over every cell of a 3D field on the OpenGL 4.1 path: lib/fullscreen.vert's one
// triangle covering the viewport, drawn once per layer (instance gl_InstanceID = the layer);
// splat3d_layers.geom sends each into its layer of the layered framebuffer.
flat out int v_layer;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_layer = gl_InstanceID;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
