# Chapter 05: accuracy against cost. For each run of the small dam break (data/05-dam-*.csv: 64^2
# with 8 and 4 particles a cell, and 32^2 with 8), the error is the mean of |Z - Z_MM| over
# Martin & Moyce's points with T <= 3 (before the far wall), Z the run's front averaged over its
# rows within 0.05 of each T; the cost is the median GPU ms of its steps (gpu_ms, step 0 left out).
a = 0.25
g = 9.81
T(t) = t * sqrt(2 * g / a)
experiment = '< awk -f book/plots/05-martin-moyce.awk book/reference/validation.md'
stats experiment using (column('T')) nooutput prefix 'mm'
points = int(mm_records)

runs = "r0.05 ppc4 res32"
names = "'64², 8 a cell' '64², 4 a cell' '32², 8 a cell'"
set print $accuracy
print "run,gpu_ms,error"
do for [k = 1:words(runs)] {
  file = data.'/05-dam-'.word(runs, k).'.csv'
  stats file every ::1 using (column('gpu_ms')) nooutput prefix 'cost'
  sum = 0
  n = 0
  do for [p = 0:points - 1] {
    stats experiment every ::p::p using (column('T')) nooutput prefix 'pointT'
    stats experiment every ::p::p using (column('Z')) nooutput prefix 'pointZ'
    if (pointT_min <= 3.0) {
      stats file using (abs(T(column('t')) - pointT_min) < 0.05 ? column('front_x') / a : NaN) nooutput prefix 'near'
      sum = sum + abs(near_mean - pointZ_min)
      n = n + 1
    }
  }
  print sprintf("%d,%g,%g", k, cost_median, sum / n)
}
unset print

set xlabel "median GPU ms per step"
set ylabel "mean |Z − Z_{MM}| for T ≤ 3"
set key off
set xrange [0:*]
set yrange [0:*]
set offsets 0, graph 0.3, graph 0.1, 0
plot $accuracy using (column('gpu_ms')):(column('error')) with points linetype 1 pointsize 1.4, \
     $accuracy using (column('gpu_ms')):(column('error')):(word(names, int(column('run')))) with labels left offset char 1.2, char 0
