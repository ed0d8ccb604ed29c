# Chapter 09: the small dam break's front against Martin & Moyce (1952) for the three liquids of
# the page, from data/09-<solver>.csv (the stats of each step: t and front_x, chapter 05's front)
# and the experiment's table in book/reference/validation.md (chapter 05's awk reads it):
# Z = front_x / a against T = t sqrt(2 g / a), a = 0.25, g = 9.81, the scene's.
a = 0.25
g = 9.81
T(t) = t * sqrt(2 * g / a)
experiment = '< awk -f book/plots/05-martin-moyce.awk book/reference/validation.md'

set xlabel "T = t √(2g/a)"
set ylabel "Z = x_{front} / a"
set key top left
set xrange [0:2.7]
set yrange [0:3.6]
plot data.'/09-wcsph.csv' using (T(column('t'))):(column('front_x') / a) with lines linetype 1 title "WCSPH, config = wcsph", \
     data.'/09-fluidcs11.csv' using (T(column('t'))):(column('front_x') / a) with lines linetype 3 title "WCSPH, config = fluidcs11", \
     data.'/09-flip.csv' using (T(column('t'))):(column('front_x') / a) with lines linetype 4 title "chapter 05's PIC/FLIP", \
     experiment using (column('T')):(column('Z')) with points linetype 2 pointsize 1.1 title "Martin and Moyce (1952), a = 2.25 in"
