# The book as tests (ctest -L book): it builds from this build's programs into a scratch folder,
# and it refuses to build when a page asks for something that does not exist. The book itself
# is built by ./course book (book/build.sh), not by the compile step.
find_program(PANDOC_EXECUTABLE pandoc)
if(NOT PANDOC_EXECUTABLE)
  message(FATAL_ERROR "pandoc not found: the book is part of the tests (tools/setup-debian.sh installs it)")
endif()

# The figures and tables come from the chapter programs and benchmarks of this build, which
# ./course test compiles before it runs ctest. (Building them from inside a test would relink
# programs that other tests are running at the same moment.)
add_test(NAME book.builds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/book-test)

# Fixture pages (book/tests/fixtures): one that has everything it asks for, and one per way a
# page can ask for something missing. Each failure must name what is missing.
set(run_fixture ${CMAKE_CURRENT_SOURCE_DIR}/tests/run-fixture.sh ${CMAKE_BINARY_DIR})
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures)
add_test(NAME book.fixture_with_everything_builds
  COMMAND ${run_fixture} ${fixtures}/good.md pass
    "Neighbours beyond the grid are the cell itself" "src=\"figures/99-small.png\""
    "diffusion_stencil.glsl</code>, lines" "<code>mass</code>")
add_test(NAME book.fails_on_missing_listing_region
  COMMAND ${run_fixture} ${fixtures}/missing-region.md fail
    "no region 'no-such-region' in shaders/00_hello_grid/diffusion_stencil.glsl")
add_test(NAME book.fails_on_missing_listing_file
  COMMAND ${run_fixture} ${fixtures}/missing-file.md fail
    "listing file 'shaders/00_hello_grid/no_such_file.glsl' not found")
add_test(NAME book.fails_on_missing_figure
  COMMAND ${run_fixture} ${fixtures}/missing-figure.md fail "image 'figures/99-never-made.png' does not exist")
add_test(NAME book.fails_on_missing_csv
  COMMAND ${run_fixture} ${fixtures}/missing-csv.md fail "table file 'bench/99.csv' was not produced")
add_test(NAME book.fails_on_failing_figure_command
  COMMAND ${run_fixture} ${fixtures}/failing-figure-command.md fail "the command for 'figures/99-bad.png' failed")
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

get_property(book_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${book_tests} PROPERTIES LABELS book TIMEOUT 120)
