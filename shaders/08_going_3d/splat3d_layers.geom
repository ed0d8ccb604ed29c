#version 410 core
// The layered pass's geometry stage: the triangle of instance `layer` into that layer
// (gl_Layer), the layer handed on to the fragment shader (g_layer), which reads the same cell.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
flat in int v_layer[];
flat out int g_layer;

void main() {
    for (int k = 0; k < 3; ++k) {
        gl_Layer = v_layer[0];
        g_layer = v_layer[0];
        gl_Position = gl_in[k].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
