# Chapter 07: how often the liquid's safety net fires. The stats of the small paddle and terrain
# runs (data/07-paddle.csv, data/07-terrain.csv): particles_pushed, the particles the "push out"
# pass moved back to the surface in each step, against time; and particles_inside, those inside an
# obstacle after the step (by the shapes' own distance: zero, the issue's requirement).
set xlabel "t (s)"
set ylabel "particles moved by the push-out in a step"
set key top right
set yrange [0:*]
plot data.'/07-paddle.csv' using (column('t')):(column('particles_pushed')) with lines linetype 1 title "paddle (a box on a path)", \
     data.'/07-terrain.csv' using (column('t')):(column('particles_pushed')) with lines linetype 2 title "liquid over terrain", \
     data.'/07-paddle.csv' using (column('t')):(column('particles_inside')) with lines linetype 7 dashtype 2 title "inside after the step (both)", \
     data.'/07-terrain.csv' using (column('t')):(column('particles_inside')) with lines linetype 7 dashtype 2 notitle
