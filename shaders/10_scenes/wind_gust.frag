#version 410 core
// The wind effect's first pass (chapters/10_scenes/wind.h): the wind's velocity at this cell's
// centre, along x, growing with height (a shear) and gusting in time.
uniform float u_cells;   // cells across the domain [0, 1]
uniform float u_speed;   // at mid-height, domain/s
uniform float u_gust;    // 0: steady; 1: between 0 and twice the speed
uniform float u_period;  // of the gusts, s
uniform float u_time;    // at the start of the step, s
out vec4 wind;

void main() {
    float y = gl_FragCoord.y / u_cells;
    float gusting = 1.0 + u_gust * sin(6.28318530718 * u_time / u_period);
    wind = vec4(u_speed * (0.5 + y) * gusting, 0.0, 0.0, 0.0);
}
