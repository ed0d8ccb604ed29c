#version 410 core
in float v_weight;
out vec4 color;

void main() {
    color = vec4(v_weight, 1.0, 0.0, 0.0);
}
