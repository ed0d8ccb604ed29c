# The common look of the book's plots, loaded before every book/plots/NN-name.gp by book/build.sh:
#
#   gnuplot -e "bench='OUT/bench'; data='OUT/data'; measured='OUT/measured'; out='OUT/figures/NN-name.svg'" \
#           book/plots/style.gp book/plots/NN-name.gp
#
# A plot script therefore never sets the terminal or the output. It reads a chapter's benchmark
# as bench.'/NN.csv', a figure's data file as data.'/name.csv' and a checked-in measurement (one
# too long for the book build, book/measured/) as measured.'/name.csv', and names columns by their
# header: using (column('step_ms')):(column('l1_error')). The CSVs' leading '#' lines (what made
# them) are comments to gnuplot; the first other line is the header. That holds for every file
# and datablock: a script that builds its own ($points, with `set print $points`) prints a header
# line first. Rows are kept or dropped with a filter: (strcol('config') eq 'cg' ? column('x') : NaN).

if (!exists("out")) { print "style.gp: run by book/build.sh, which sets bench, data and out"; exit status 2 }

# SVG at the width of the page's text column (46em of 17px), in the sans-serif of the captions
# and tables (book/style/book.css), on the page's own background.
set terminal svg size 720,440 font "DejaVu Sans,13" linewidth 1.2 background "#fdfdfb"
set output out
set encoding utf8

set datafile separator ','
set datafile columnheaders
set datafile missing '-'   # the benchmarks write '-' where a row has no value

# Quiet frame, light grid, the text colour of the page.
set border 3 linecolor rgb "#555555"
set tics nomirror textcolor rgb "#1d1d1f"
set grid xtics ytics linecolor rgb "#dddddd" linewidth 0.8 dashtype solid
set key top right noopaque textcolor rgb "#1d1d1f" samplen 2 spacing 1.2
set xlabel textcolor rgb "#1d1d1f"
set ylabel textcolor rgb "#1d1d1f"
set title textcolor rgb "#1d1d1f"

# One palette for every plot: the link blue of the book first, then colours that stay apart
# for readers with a red-green colour deficiency (Okabe and Ito's set).
set linetype 1 linecolor rgb "#1f5f9e" linewidth 2 pointtype 7 pointsize 1.2
set linetype 2 linecolor rgb "#d55e00" linewidth 2 pointtype 5 pointsize 1.2
set linetype 3 linecolor rgb "#009e73" linewidth 2 pointtype 9 pointsize 1.3
set linetype 4 linecolor rgb "#cc79a7" linewidth 2 pointtype 11 pointsize 1.3
set linetype 5 linecolor rgb "#e69f00" linewidth 2 pointtype 13 pointsize 1.3
set linetype 6 linecolor rgb "#56b4e9" linewidth 2 pointtype 15 pointsize 1.2
set linetype 7 linecolor rgb "#555555" linewidth 2 pointtype 4 pointsize 1.2
set linetype cycle 7
