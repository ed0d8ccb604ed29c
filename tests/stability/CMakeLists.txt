# The stability suite. First, a run that blows up says so (common/app/session.h, Session::watch):
# one known unstable setting of each chapter that has one, run headless; it must name the step and
# the fields, write what was asked, and exit 3 (or, with --allow-nonfinite, run on and exit 0).
# Chapters 01, 04 and 05 have no setting within their parameters' ranges that goes non-finite:
# semi-Lagrangian transport is unconditionally stable, chapter 04's particles follow a prescribed
# flow, and chapter 05's liquid is held by its pressure clamp and its particles' clamp to the box
# (chapter 08's 3D liquid too: its blow-up is its smoke's).
# Then the stability atlas (cases.toml, run by run_case.py), below.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_nonfinite.sh)
set(scenes ${PROJECT_SOURCE_DIR}/chapters)
function(sf_blowup name label mode program)
  add_test(NAME stability.${name} COMMAND ${expect} ${mode} $<TARGET_FILE:${program}> --headless ${ARGN})
  set_tests_properties(stability.${name} PROPERTIES LABELS "stability;${label}" TIMEOUT 180)
endfunction()
# alpha = D dt / dx^2 = 1 with the substeps off: the checkerboard grows 7x a step.
sf_blowup(ch00_unprotected_diffusion ch00 stop ch00_hello_grid --set resolution=32 --set substeps=off --set dt=0.1 --set diffusivity=0.01 --steps 200)
# The same blow-up on the run's last step (the noise at D dt/dx^2 = 5/2 first goes non-finite at
# step 31): the watch, which spaces its looks out on a loaded machine, must look at the last one.
sf_blowup(ch00_nonfinite_on_the_last_step_is_said ch00 stop ch00_hello_grid --scene ${scenes}/00_hello_grid/scenes/noise.toml --set resolution=64 --set substeps=off --set diffusivity=0.01 --set dt=0.06104 --steps 31)
# The pulse at a manual dt of 3 dx/c: the explicit pressure's sound beyond its limit.
sf_blowup(ch02_pulse_beyond_the_acoustic_limit ch02 stop ch02_density_pressure --scene ${scenes}/02_density_pressure/scenes/pulse.toml --set timestep=manual --set dt=0.0234 --steps 60)
sf_blowup(ch02_allow_nonfinite_runs_on ch02 run-on ch02_density_pressure --scene ${scenes}/02_density_pressure/scenes/pulse.toml --set timestep=manual --set dt=0.0234 --steps 20 --allow-nonfinite)
sf_blowup(ch02_allow_nonfinite_with_stats_says_it_once ch02 run-on ch02_density_pressure --scene ${scenes}/02_density_pressure/scenes/pulse.toml --set timestep=manual --set dt=0.0234 --steps 20 --allow-nonfinite --stats {out}/stats.csv)
# The one pass at a manual dt far beyond its viscous and damping limits.
sf_blowup(ch03_one_pass_beyond_its_limits ch03 stop ch03_one_pass_smoke --set resolution=64 --set smoke_resolution=64 --set timestep=manual --set dt=0.5 --steps 150)
# The Eulerian shallow water at a manual dt of several times its wave's limit.
sf_blowup(ch06_eulerian_beyond_the_wave_limit ch06 stop ch06_shallow_water --scene ${scenes}/06_shallow_water/scenes/dam_break_dry.toml --set solver=eulerian --set resolution=64 --set timestep=manual --set dt=0.05 --steps 100)
# The smoke past the cylinder at a manual dt far beyond the one pass's limits.
sf_blowup(ch07_smoke_past_cylinder_beyond_its_limits ch07 stop ch07_obstacles --scene ${scenes}/07_obstacles/scenes/smoke_past_cylinder_small.toml --set timestep=manual --set dt=0.5 --steps 150)
# The 3D plume at a manual dt of 0.2 s, far beyond the one pass's damping limit (its picture the
# z slice: a ray cast of the paper's size is slow on a machine without a GPU).
sf_blowup(ch08_smoke_beyond_its_limits ch08 stop ch08_going_3d --scene ${scenes}/08_going_3d/scenes/smoke_small.toml --set resolution=16 --set view=slice --set timestep=manual --set dt=0.2 --steps 150)

# The stability atlas (cases.toml, run by run_case.py): one test per case, labels `stability`
# and the case's chapter; the list is read from the table when CMake configures (and again
# whenever the table changes). The wrapper build/bin/stability_atlas runs the table on this
# build's programs: the book's page reference/stability.md is made from its --csv and --picture.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(atlas ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.toml ${atlas})
execute_process(COMMAND ${Python3_EXECUTABLE} ${atlas} --list OUTPUT_VARIABLE atlas_cases RESULT_VARIABLE atlas_status
                ERROR_VARIABLE atlas_error)
if(NOT atlas_status EQUAL 0)
  message(FATAL_ERROR "tests/stability/cases.toml: ${atlas_error}")
endif()
string(REPLACE "\n" ";" atlas_cases "${atlas_cases}")
foreach(line IN LISTS atlas_cases)
  if(line STREQUAL "")
    continue()
  endif()
  string(REPLACE " " ";" fields "${line}")
  list(GET fields 0 id)
  list(GET fields 1 program)
  string(SUBSTRING "${id}" 0 4 label)
  # The program itself is on the command line (not only the folder), so a tool that builds a
  # test's programs by the names in its command (tools/mutants) builds it.
  add_test(NAME stability.atlas.${id} COMMAND ${Python3_EXECUTABLE} ${atlas} --program $<TARGET_FILE:${program}> ${id})
  set_tests_properties(stability.atlas.${id} PROPERTIES LABELS "stability;${label}" TIMEOUT 120)
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/stability_atlas
     "#!/bin/sh\n# The stability atlas on the programs beside this script (tests/stability/run_case.py).\n"
     "exec '${Python3_EXECUTABLE}' '${atlas}' --bin \"$(dirname \"$0\")\" \"$@\"\n")
file(COPY ${CMAKE_CURRENT_BINARY_DIR}/stability_atlas DESTINATION ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# A case whose bound is wrong must fail: a copy of the table with one bound made impossible.
add_test(NAME stability.atlas_a_broken_bound_fails
  COMMAND bash -c "sed 's/^bounds = { density = \\[0, 0\\] }$/bounds = { density = [1, 1] }/' '${CMAKE_CURRENT_SOURCE_DIR}/cases.toml' > '${CMAKE_CURRENT_BINARY_DIR}/broken.toml' && ! cmp -s '${CMAKE_CURRENT_SOURCE_DIR}/cases.toml' '${CMAKE_CURRENT_BINARY_DIR}/broken.toml' && ! '${Python3_EXECUTABLE}' '${atlas}' --cases '${CMAKE_CURRENT_BINARY_DIR}/broken.toml' --program $<TARGET_FILE:ch00_hello_grid> ch00_empty_scene")
set_tests_properties(stability.atlas_a_broken_bound_fails PROPERTIES LABELS "stability;ch00" TIMEOUT 60)
# Chapter 08's count of particles inside the terrain and the stone, made by run_case.py from the
# scene, against points placed by hand.
add_test(NAME stability.atlas_counts_3d_particles_inside COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/inside_3d_test.py)
set_tests_properties(stability.atlas_counts_3d_particles_inside PROPERTIES LABELS "stability;ch08" TIMEOUT 60)
