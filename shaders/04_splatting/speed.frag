#version 410 core
// For the velocity display: the speed |u| of each cell of the grid (density, u, v, weight).
uniform sampler2D u_grid;
out float speed;

void main() {
    speed = length(texelFetch(u_grid, ivec2(gl_FragCoord.xy), 0).yz);
}
