# Chapter 07: the von Karman street as the probe saw it. measured/07-street.csv (checked in, made by
# the full benchmark's cylinder row: book/measured/README.md): the velocity across the cylinder's
# path three diameters behind it, against time, over one turn of the default scene; grey during
# the start-up, coloured where the Strouhal number is read (measured = 1).
set xlabel "t (s)"
set ylabel "velocity across the path, 3 d behind (domain/s)"
set key top left
file = measured.'/07-street.csv'
startup(v) = column('measured') == 0 ? v : NaN
window(v) = column('measured') == 1 ? v : NaN
plot file using (column('t')):(startup(column('transverse_velocity'))) with lines linetype rgb "#aaaaaa" title "start-up (15 diameters of travel)", \
     file using (column('t')):(window(column('transverse_velocity'))) with lines linetype 1 title "where St is read"
