#version 410 core
// FXAA, after Timothy Lottes's "FXAA" (NVIDIA white paper, 2009) and its 3.11 quality shader;
// this is the course's own code, with one-pixel search steps. For each pixel of u_colour:
//  1. luma of the pixel and its four neighbours; where their range is below max(kContrastMin,
//     kContrast * the largest), the pixel is not on an edge and is returned unchanged;
//  2. the edge's orientation from second differences of the 3 x 3 lumas, and its side: the
//     neighbour across it (above or below, left or right) with the larger luma step;
//  3. a walk along the edge, kSearch one-pixel steps each way at most, sampling halfway to that
//     neighbour, until the luma leaves the edge's (a step of a quarter of the edge's own);
//  4. the pixel's distance to the nearer end gives how far the edge's true line lies into it:
//     offset = 0.5 - nearer / (both ends' sum), kept only when that end turns the right way, and
//     at least the sub-pixel blend (how far the pixel stands out from its 3 x 3 average);
//  5. the output: u_colour sampled bilinearly `offset` pixels across the edge.
// It draws into the bound framebuffer: each fragment takes the picture's pixel under it
// (u_viewport maps the viewport onto the picture; the same size gives pixel for pixel).
// The CPU twin: fxaaPixel (chapters/08_going_3d/ray_caster_cpu.cpp), with the same constants.
#include "lib/sampling.glsl"

uniform sampler2D u_colour;
uniform vec4 u_viewport;  // x, y, width, height of the viewport drawn into
out vec4 picture;

const float kContrast = 0.125, kContrastMin = 0.0312, kSubpix = 0.75;
const int kSearch = 12;

// `precise` (here and below) keeps the compiler from fusing or reordering the arithmetic, so that
// the branches compare the values the CPU twin computes: a near tie (a corner at 45 degrees makes
// the orientation's two sums almost equal) goes the same way on both.
float lumaOf(vec4 c) {
    precise float l = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
    return l;
}
float lumaAt(ivec2 c) { return lumaOf(fetchClamped(u_colour, c)); }
float lumaAt(vec2 p) { return lumaOf(sampleBilinear(u_colour, p)); }

void main() {
    vec2 size = vec2(textureSize(u_colour, 0));
    ivec2 c = ivec2(floor((gl_FragCoord.xy - u_viewport.xy) * size / u_viewport.zw));
    vec4 colour = fetchClamped(u_colour, c);
    float m = lumaOf(colour);
    float n = lumaAt(c + ivec2(0, 1)), s = lumaAt(c + ivec2(0, -1));
    float e = lumaAt(c + ivec2(1, 0)), w = lumaAt(c + ivec2(-1, 0));
    float hi = max(max(max(n, s), max(e, w)), m), lo = min(min(min(n, s), min(e, w)), m);
    float range = hi - lo;
    if (range < max(kContrastMin, kContrast * hi)) {
        picture = colour;
        return;
    }
    float ne = lumaAt(c + ivec2(1, 1)), nw = lumaAt(c + ivec2(-1, 1));
    float se = lumaAt(c + ivec2(1, -1)), sw = lumaAt(c + ivec2(-1, -1));

    precise float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
    float subpix = clamp(abs(average - m) / range, 0.0, 1.0);
    subpix = (3.0 - 2.0 * subpix) * subpix * subpix;
    subpix = subpix * subpix * kSubpix;

    // A horizontal edge: luma changes more along y than along x.
    precise float acrossY = 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w);
    precise float acrossX = 2.0 * abs(e + w - 2.0 * m) + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
    bool horizontal = acrossY >= acrossX;
    vec2 across = horizontal ? vec2(0.0, 1.0) : vec2(1.0, 0.0);
    vec2 along = horizontal ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    float below = horizontal ? s : w, above = horizontal ? n : e;
    float other = above, edgeStep = abs(above - m);
    if (abs(below - m) >= edgeStep) {
        across = -across, other = below, edgeStep = abs(below - m);
    }
    precise float edgeLuma = 0.5 * (m + other), enough = 0.25 * edgeStep;

    vec2 centre = vec2(c) + 0.5, onEdge = centre + 0.5 * across;
    float deltaNeg = 0.0, deltaPos = 0.0;
    int distNeg = kSearch, distPos = kSearch;
    bool doneNeg = false, donePos = false;
    for (int i = 1; i <= kSearch && !(doneNeg && donePos); ++i) {
        if (!doneNeg) {
            deltaNeg = lumaAt(onEdge - float(i) * along) - edgeLuma;
            if (abs(deltaNeg) >= enough) doneNeg = true, distNeg = i;
        }
        if (!donePos) {
            deltaPos = lumaAt(onEdge + float(i) * along) - edgeLuma;
            if (abs(deltaPos) >= enough) donePos = true, distPos = i;
        }
    }
    float nearer = float(min(distNeg, distPos));
    float nearerDelta = distNeg < distPos ? deltaNeg : deltaPos;
    bool turnsRight = (nearerDelta < 0.0) != (m - edgeLuma < 0.0);
    float offset = turnsRight ? 0.5 - nearer / float(distNeg + distPos) : 0.0;
    offset = max(offset, subpix);
    picture = sampleBilinear(u_colour, centre + offset * across);
}
