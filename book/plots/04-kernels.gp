# Chapter 04's kernels against r / l, from their formulas (the same ones the page writes out):
# the paper's exponential [GV12, eq. 8] and the cubic B-spline [ML85], both 1 at the centre and
# 0 from r = l on. Nothing is read: the curves are the definitions the splat is tested against.
set xlabel 'r / l (distance over the support radius)'
set ylabel 'W(r, l)'
set xrange [0:1.15]
set yrange [-0.02:1.05]
set samples 400
set key bottom left
set arrow from 1, graph 0 to 1, graph 1 nohead dashtype 2 linecolor rgb '#9aa0a6'
set label 'r = l' at 1.01, 0.5 left textcolor rgb '#6b6f76'
exponential(s) = s < 1 ? (exp(1 - s) - 1) / (exp(1) - 1) : 0
cubic(s) = s < 0.5 ? 1 - 6 * s**2 + 6 * s**3 : (s < 1 ? 2 * (1 - s)**3 : 0)
plot exponential(x) title 'exponential (the paper): (e^{1 - r/l} - 1) / (e - 1)' with lines linewidth 2, \
     cubic(x) title 'cubic B-spline, q = 2r/l' with lines linewidth 2
