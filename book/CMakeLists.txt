# The book as tests (ctest -L book): it builds from this build's programs into a scratch folder,
# and it refuses to build when a page asks for something that does not exist. The book itself
# is built by ./course book (book/build.sh), not by the compile step.
find_program(PANDOC_EXECUTABLE pandoc)
if(NOT PANDOC_EXECUTABLE)
  message(FATAL_ERROR "pandoc not found: the book is part of the tests (tools/setup-debian.sh installs it)")
endif()
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(FATAL_ERROR "gnuplot not found: the book draws its plots with it (tools/setup-debian.sh installs gnuplot-nox)")
endif()

# The figures and tables come from the chapter programs and benchmarks of this build, which
# ./course test compiles before it runs ctest. (Building them from inside a test would relink
# programs that other tests are running at the same moment.)
add_test(NAME book.builds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/book-test)
set_tests_properties(book.builds PROPERTIES FIXTURES_SETUP book_built)

# The built book in a real browser (headless Chromium): every page visited, no broken link or
# anchor, no image that fails to load, no console error, the formulas laid out as MathML, and a
# screenshot of a chapter page that is not blank (left in the build folder to look at).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(browser_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser_check.py)
add_test(NAME book.browser
  COMMAND ${browser_check} ${CMAKE_BINARY_DIR}/book-test --screenshot 01-advection.html ${CMAKE_BINARY_DIR}/book-screenshot.png)
set_tests_properties(book.browser PROPERTIES FIXTURES_REQUIRED book_built)
# ...and the same check on hand-made pages with one fault of each kind: it must find them all.
add_test(NAME book.browser_check_finds_faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect-faults.sh
    "no-such-page.html does not exist" "image figures/never-made.png did not load"
    "image garbage.png did not load or decode" "console error: fixture console error"
    "no id 'no-such-id' in good.html" "formulas are not displayed as MathML"
    "the fraction 'xy' is not laid out as MathML" "is blank: one colour" "3 pages, 10 faults"
    -- ${browser_check} ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser-fixture
       --screenshot blank.html ${CMAKE_CURRENT_BINARY_DIR}/blank-screenshot.png)

# The gallery (book/gallery.md, its table book/gallery.toml): a picture of every chapter, 00 to 10,
# each at least 512 pixels wide (its PNG header's width) and not blank; and the same check on a
# hand-made page with one fault of each kind (book/tests/gallery-fixture), which it must find.
set(gallery_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/gallery_check.py)
add_test(NAME book.gallery COMMAND ${gallery_check} ${CMAKE_BINARY_DIR}/book-test)
set_tests_properties(book.gallery PROPERTIES FIXTURES_REQUIRED book_built)
add_test(NAME book.gallery_check_finds_faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect-faults.sh
    "chapter 01: figures/gallery-01.png is 256 pixels wide, below 512" "chapter 02: figures/gallery-02.png looks blank"
    "chapter 03: gallery.html shows no figures/gallery-03.png" "4 chapters, 3 faults"
    -- ${gallery_check} ${CMAKE_CURRENT_SOURCE_DIR}/tests/gallery-fixture --chapters 00-03)

# The checked-in diagrams are what book/diagrams/make_diagrams.py draws (run it and commit both).
add_test(NAME book.diagrams_are_current
  COMMAND bash -c "out=$(mktemp -d) && trap 'rm -rf $out' EXIT && ${Python3_EXECUTABLE} '${CMAKE_CURRENT_SOURCE_DIR}/diagrams/make_diagrams.py' $out && diff -r --exclude=make_diagrams.py --exclude=__pycache__ $out '${CMAKE_CURRENT_SOURCE_DIR}/diagrams'")

# Fixture pages (book/tests/fixtures): one that has everything it asks for, and one per way a
# page can ask for something missing. Each failure must name what is missing.
set(run_fixture ${CMAKE_CURRENT_SOURCE_DIR}/tests/run-fixture.sh ${CMAKE_BINARY_DIR})
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures)
add_test(NAME book.fixture_with_everything_builds
  COMMAND ${run_fixture} ${fixtures}/good.md pass
    "Neighbours beyond the grid are the cell itself" "src=\"figures/99-small.png\""
    "diffusion_stencil.glsl</code>, lines" "<code>mass</code>" "src=\"figures/99-mass.svg\""
    # the plot's real command (not its figure line), and a long command wrapped before an option
    "book/plots/style.gp book/tests/fixtures/plots/99-stats-mass.gp" "!build/bin/figures/"
    "display_max=2 <span class=\"dt\">\\</span>" "    <span class=\"at\">--set</span> colormap=gray"
    # a figure in the prose from the run's data, not its reference
    "mass is 0." ", read from the run" "!{csv:"
    # a program's output shown under the command that printed it, from the page's figure line
    "$ build/bin/ch00_hello_grid --headless --set resolution=16 --describe" "passes, in the order each step runs them"
    # its messages (stderr) shown the same way, one line picked out of them
    "$ build/bin/ch00_hello_grid --headless --set resolution=16 --steps 2" "00_hello_grid: nothing written" "!2 steps, t =")
add_test(NAME book.fails_on_output_lines_beyond_the_file
  COMMAND ${run_fixture} ${fixtures}/output-lines-beyond-the-file.md fail
    "output block: lines=\"3-4\" is not a range of data/99-messages.txt's 2 lines")
add_test(NAME book.fails_on_missing_listing_region
  COMMAND ${run_fixture} ${fixtures}/missing-region.md fail
    "no region 'no-such-region' in shaders/00_hello_grid/diffusion_stencil.glsl")
add_test(NAME book.fails_on_missing_listing_file
  COMMAND ${run_fixture} ${fixtures}/missing-file.md fail
    "listing file 'shaders/00_hello_grid/no_such_file.glsl' not found")
add_test(NAME book.fails_on_missing_figure
  COMMAND ${run_fixture} ${fixtures}/missing-figure.md fail "image 'figures/99-never-made.png' does not exist")
add_test(NAME book.fails_on_a_prose_figure_without_its_row
  COMMAND ${run_fixture} ${fixtures}/figure-missing-row.md fail "figure {csv:data/99-stats.csv:step=99:mass}: data/99-stats.csv has no row whose step is 99")
add_test(NAME book.fails_on_a_prose_figure_without_its_column
  COMMAND ${run_fixture} ${fixtures}/figure-missing-column.md fail "figure {csv:data/99-stats.csv:step=2:weight}: data/99-stats.csv has no column 'weight'")
add_test(NAME book.fails_on_missing_csv
  COMMAND ${run_fixture} ${fixtures}/missing-csv.md fail "table file 'bench/99.csv' was not produced")
add_test(NAME book.fails_on_output_without_its_figure_line
  COMMAND ${run_fixture} ${fixtures}/output-without-figure-line.md fail
    "output block: no line of the page's ```{.figures} block prints 'data/99-never-printed.txt'")
add_test(NAME book.fails_on_broken_link
  COMMAND ${run_fixture} ${fixtures}/broken-link.md fail "link to 'reference/no-such-note.md'")
add_test(NAME book.fails_on_failing_figure_command
  COMMAND ${run_fixture} ${fixtures}/failing-figure-command.md fail "the command for 'figures/99-bad.png' failed")
# Plot lines (`plot: SVG: SCRIPT`, drawn by gnuplot after the figures and benchmarks): each way a
# plot can go wrong stops the build with the page and line of the plot line. The scripts are in
# book/tests/fixtures/plots/; the line numbers are those of the plot lines in the fixture pages.
add_test(NAME book.fails_on_failing_plot_script
  COMMAND ${run_fixture} ${fixtures}/plot-script-fails.md fail
    "99-fixture.md, line 7: the plot script book/tests/fixtures/plots/99-syntax-error.gp for 'figures/99-plot.svg' failed")
add_test(NAME book.fails_on_plot_reading_missing_csv
  COMMAND ${run_fixture} ${fixtures}/plot-reads-missing-csv.md fail
    "99-fixture.md, line 6: the plot script book/tests/fixtures/plots/99-missing-csv.gp for 'figures/99-plot.svg' failed")
add_test(NAME book.fails_on_plot_naming_missing_column
  COMMAND ${run_fixture} ${fixtures}/plot-missing-column.md fail
    "99-fixture.md, line 7: the plot script book/tests/fixtures/plots/99-missing-column.gp for 'figures/99-plot.svg' read something that is not there: \"book/tests/fixtures/plots/99-missing-column.gp\" line 3: warning: no column with header \"no_such_column\"")
add_test(NAME book.fails_on_plot_drawing_nothing
  COMMAND ${run_fixture} ${fixtures}/plot-draws-nothing.md fail
    "99-fixture.md, line 7: the plot script book/tests/fixtures/plots/99-draws-nothing.gp ran but drew no SVG into figures/99-plot.svg")
add_test(NAME book.fails_on_missing_plot_script
  COMMAND ${run_fixture} ${fixtures}/plot-missing-script.md fail
    "99-fixture.md, line 6: plot 'figures/99-plot.svg' needs the script book/plots/99-no-such-script.gp, which does not exist")
add_test(NAME book.fails_on_malformed_plot_line
  COMMAND ${run_fixture} ${fixtures}/plot-bad-line.md fail
    "99-fixture.md, line 6: plot line 'plot: figures/99-plot.png: book/tests/fixtures/plots/99-stats-mass.gp' is not 'plot: figures/NN-name.svg: book/plots/NN-name.gp'")
# Exercises (book/filters/book.lua, top): a region an exercise covers is shown as the stub with
# the reference in a collapsed <details>; shown openly, or pasted into the page, it stops the build.
add_test(NAME book.fixture_exercise_listings_show_stub_and_solution
  COMMAND ${run_fixture} ${fixtures}/exercise-listings.md pass
    "exercises/01_advection/maccormack.glsl</code>, lines" ": no correction yet, the plain semi-Lagrangian step"
    "<details class=\"solution\">" "<summary>Solution (exercise 01.2)</summary>"
    "shaders/01_advection/maccormack.glsl</code>, lines" "<summary>Solution: sampleBilinear</summary>"
    "Bilinear interpolation written out from four texelFetch")
add_test(NAME book.fails_on_exercise_answer_listed_openly
  COMMAND ${run_fixture} ${fixtures}/answer-listing-shown-openly.md fail
    "99-fixture.md: the listing of shaders/lib/sampling.glsl region 'bilinear' holds the answer of exercise 01.1")
add_test(NAME book.fails_on_exercise_answer_pasted_into_page
  COMMAND ${run_fixture} ${fixtures}/answer-pasted-into-page.md fail
    "a code block shows the answer of exercise 00.1 (the diffusion stencil) openly: `return u + alpha * (east + west + north + south - 4.0 * u);` is from shaders/00_hello_grid/diffusion_stencil.glsl")
# The box "what this chapter adds" (```{.adds}): chapter 05's, from this build's lists and
# programs, holds what 05 declares and none of what 04 and 02 already had (radius, rho0); a page
# whose chapter the build does not have stops the build, naming the page.
add_test(NAME book.fixture_adds_box_renders
  COMMAND ${run_fixture} ${fixtures}/adds.md pass
    "<div class=\"adds\">" "What chapter 05 adds" "<code>ch02 ch04</code>" "<code>pic_flip.cpp</code>"
    "<dt>Passes (default scene)</dt>" ">gravity</code>" "<dt>Parameters changed</dt>"
    "!>radius</code>" "!>rho0</code>")
add_test(NAME book.fails_on_missing_adds_data
  COMMAND ${run_fixture} ${fixtures}/adds-missing-data.md fail
    "99-fixture.md: no data for the box of what chapter 99 adds: the build has no chapters/99_*/adds.txt")

get_property(book_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${book_tests} PROPERTIES LABELS book TIMEOUT 120)
# The whole book runs every figure command and benchmark (chapters 00, 01, 02 and 04): 91 s in a
# fresh clone on two cores, and a shared machine under load has taken four minutes. With chapters
# 05 and 06 it took 9.5 minutes (5.5 minutes of CPU) on two cores shared by five builds, a load of
# ten. The limit is a guard against a hang only.
set_tests_properties(book.builds PROPERTIES TIMEOUT 1200)
