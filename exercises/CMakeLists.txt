# The exercise system: the check API and manifest (sf_exercises), every chapter's checks
# (exercise_checks), the program build/bin/exercises (./course list: every chapter) and one
# runner a chapter, build/bin/exercises_NN (./course check NN, hint NN).

add_library(sf_exercises STATIC check.cpp)
target_include_directories(sf_exercises PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_exercises PUBLIC sf_app)

# exercises/NN_name/checks.cpp, each linked with its chapter's library chNN. An OBJECT library:
# a check only registers itself from a static initialiser, which a static library would let
# the linker drop, since nothing refers to it by name.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*/checks.cpp)
add_library(exercise_checks OBJECT ${check_sources})
target_link_libraries(exercise_checks PUBLIC sf_exercises)
foreach(source IN LISTS check_sources)
  get_filename_component(folder ${source} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  string(SUBSTRING ${folder} 0 2 nn)
  if(NOT TARGET ch${nn})
    message(FATAL_ERROR "exercises/${folder}/checks.cpp needs the chapter library ch${nn}")
  endif()
  target_link_libraries(exercise_checks PUBLIC ch${nn})
endforeach()

add_executable(exercises main.cpp)
target_link_libraries(exercises PRIVATE exercise_checks)

# One runner a chapter, build/bin/exercises_NN: main.cpp with that chapter's checks alone, linked
# with its chapter's library (and so the chapters it builds on), so that ./course check NN and
# hint NN build what chapter NN needs and nothing of the chapters after it.
foreach(source IN LISTS check_sources)
  get_filename_component(folder ${source} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  string(SUBSTRING ${folder} 0 2 nn)
  add_executable(exercises_${nn} main.cpp ${source})
  target_link_libraries(exercises_${nn} PRIVATE sf_exercises ch${nn})
endforeach()
