# The exercise system: the manifest, every exercise's check (the reference passes, the shipped
# stub and trivial answers fail), and build/bin/exercises as a learner runs it.
sf_add_test(test_exercises LABELS exercises
  SOURCES manifest_test.cpp check_api_test.cpp exercise_suite.cpp ch00_exercises_test.cpp ch01_exercises_test.cpp ch02_exercises_test.cpp
          ch03_exercises_test.cpp ch04_exercises_test.cpp ch05_exercises_test.cpp ch06_exercises_test.cpp ch07_exercises_test.cpp
          ch08_exercises_test.cpp ch09_exercises_test.cpp ch10_exercises_test.cpp
          cli_test.cpp
  LIBS exercise_checks)
add_dependencies(test_exercises exercises)  # cli_test runs the program
