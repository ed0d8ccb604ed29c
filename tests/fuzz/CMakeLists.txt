# Parameter fuzzing (tools/fuzz-params): a bounded, seeded run for the test suite, two parameter
# sets a chapter drawn from the declared ranges, 30 steps each on its small scenes (chapter 08's
# 3D runs 10: its default). A longer hunt: ./course fuzz [NN] --minutes M.
add_test(NAME fuzz.params COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz-params ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --runs 2 --seed 1)
set_tests_properties(fuzz.params PROPERTIES LABELS "fuzz" TIMEOUT 300)

# The scene reader and the --set parser under libFuzzer (scene_fuzz.cpp): clang++ builds it with
# -fsanitize=fuzzer,address,undefined from the few sources it needs (no GL, toml++ compiled in
# header-only so that its parser is instrumented too), whatever compiler builds the rest. Where
# no clang++ with libFuzzer is found, fuzz.scenes says so and is skipped (tools/setup-debian.sh
# installs clang and libclang-rt-dev). A bounded run here; ./course fuzz scenes --minutes M.
find_program(SF_FUZZ_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
set(SF_FUZZ_SCENES "")
if(SF_FUZZ_CLANGXX)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.cpp)
  file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${SF_FUZZ_CLANGXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe
                  RESULT_VARIABLE probe_status OUTPUT_QUIET ERROR_QUIET)
  if(probe_status EQUAL 0)
    set(SF_FUZZ_SCENES ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_scenes)
  else()
    message(STATUS "fuzz.scenes: ${SF_FUZZ_CLANGXX} cannot link -fsanitize=fuzzer (libclang-rt-dev missing?): skipped")
  endif()
else()
  message(STATUS "fuzz.scenes: no clang++ found: skipped")
endif()

if(SF_FUZZ_SCENES)
  # toml++ 3.3.0 asserts a precondition of its parse_key that a malformed table header breaks
  # ("[[~a]]", "[[[1]]]"; mended upstream, marzer/tomlplusplus pull request 301). Debian's library,
  # which the course links, is built by GCC with NDEBUG: the check is left out there and the parse
  # error follows (bad_input's scene-table-header-malformed). The fuzzer compiles the parser the
  # same way: its TOML_ASSERT does nothing, as under NDEBUG, but without NDEBUG's other meaning in
  # clang (TOML_ASSERT_ASSUME would become __builtin_assume: undefined behaviour when false).
  set(app ${PROJECT_SOURCE_DIR}/common/app)
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/scene_fuzz.cpp ${app}/scene.cpp ${app}/params.cpp ${app}/text.cpp ${PROJECT_SOURCE_DIR}/common/gl/paths.cpp)
  add_custom_command(
    OUTPUT ${SF_FUZZ_SCENES}
    COMMAND ${SF_FUZZ_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            "-DTOML_ASSERT(expr)=static_assert(true)" -I${PROJECT_SOURCE_DIR}/common -DSF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${sources} -o ${SF_FUZZ_SCENES}
    DEPENDS ${sources} ${app}/scene.h ${app}/params.h ${app}/errors.h ${app}/text.h
    COMMENT "Building the scene fuzzer (clang++, libFuzzer)" VERBATIM)
  add_custom_target(fuzz_scenes ALL DEPENDS ${SF_FUZZ_SCENES})
else()
  add_custom_target(fuzz_scenes COMMAND ${CMAKE_COMMAND} -E echo "fuzz_scenes: not built: no clang++ with libFuzzer")
endif()
add_test(NAME fuzz.scenes COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz-scenes --fuzzer "${SF_FUZZ_SCENES}" --seconds 30 --fresh
         --work ${CMAKE_CURRENT_BINARY_DIR}/scenes)
set_tests_properties(fuzz.scenes PROPERTIES LABELS "fuzz" TIMEOUT 120 SKIP_RETURN_CODE 77)
