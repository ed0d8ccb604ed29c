// Exercise 05.3: the PIC share that halves the particles' noise in a given number of steps.
// (This file stands in for shaders/05_pic_flip_liquid/pic_share.glsl when you run
// ./course check.) exercises/05_pic_flip_liquid/README.md says what to derive; ./course hint
// 05.3 helps, a little more each time you ask.

// [listing pic-share]
// A particle's velocity differs from the grid's at it: the noise FLIP keeps. Each step the blend
// of exercise 05.1, with a share r of PIC, damps some of that difference.
//
// TODO: return the r for which the difference is halved in `steps` steps (steps >= 1). As shipped
// the paper's r = 0.05, whatever you are asked.
float picShareForHalfLife(float steps) {
    return 0.05;  // TODO
}
// [/listing]
