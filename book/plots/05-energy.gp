# Chapter 05: the liquid's energy for four PIC shares r. From data/05-dam-r<r>.csv (the small dam
# break's stats, the same run but for r): E = particle_kinetic_energy + potential_energy, as a
# share of its value at step 0, against t.
set xlabel "t (s)"
set ylabel "E(t) / E(0)"
set key top left
set xrange [0:0.3]
set yrange [0:*]
runs = "0 0.05 0.5 1"
names = "'r = 0 (FLIP)' 'r = 0.05 (the paper)' 'r = 0.5' 'r = 1 (PIC)'"
do for [k = 1:4] {
  file = data.'/05-dam-r'.word(runs, k).'.csv'
  stats file every ::0::0 using (column('particle_kinetic_energy') + column('potential_energy')) nooutput prefix 'first'
  eval sprintf("e0_%d = first_min", k)
}
plot for [k = 1:4] data.'/05-dam-r'.word(runs, k).'.csv' \
     using (column('t')):((column('particle_kinetic_energy') + column('potential_energy')) / value(sprintf("e0_%d", k))) \
     with lines linetype k title word(names, k)
