#version 410 core
// The full-volume pass's geometry stage (gl/volume.h): each instance's triangle goes to the
// layer of the layered framebuffer its instance number names (gl_Layer), and the fragments are
// told that layer (v_layer), since a 4.1 fragment shader cannot read gl_Layer itself.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec2 v_uvVertex[];
flat in int v_layerVertex[];
out vec2 v_uv;
flat out int v_layer;

void main() {
    for (int corner = 0; corner < 3; ++corner) {
        gl_Layer = v_layerVertex[corner];
        v_layer = v_layerVertex[corner];
        v_uv = v_uvVertex[corner];
        gl_Position = gl_in[corner].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
