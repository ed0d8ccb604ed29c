# The book as tests (ctest -L book): it builds from this build's programs into a scratch folder,
# and it refuses to build when a page asks for something that does not exist. The book itself
# is built by ./course book (book/build.sh), not by the compile step.
find_program(PANDOC_EXECUTABLE pandoc)
if(NOT PANDOC_EXECUTABLE)
  message(STATUS "pandoc not found: the book tests are left out (tools/setup-debian.sh installs it)")
  return()
endif()

# The programs the figures and tables come from: every chapter program and benchmark.
set(book_programs "")
get_property(chapter_dirs DIRECTORY ${PROJECT_SOURCE_DIR}/chapters PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS chapter_dirs)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    if(target MATCHES "^(ch|bench)[0-9][0-9]_")
      list(APPEND book_programs ${target})
    endif()
  endforeach()
endforeach()

# A test cannot depend on a target, so the first one builds them (a no-op after ./course build)
# and the others require it as a fixture: `ctest -L book` alone never runs stale programs.
add_test(NAME book.programs_built COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${book_programs})
set_tests_properties(book.programs_built PROPERTIES FIXTURES_SETUP book_programs LABELS book)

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

get_property(book_tests DIRECTORY PROPERTY TESTS)
list(REMOVE_ITEM book_tests book.programs_built)
set_tests_properties(${book_tests} PROPERTIES LABELS book FIXTURES_REQUIRED book_programs TIMEOUT 120)
