# The mutation catalogues (tests/*/mutants.toml, run by tools/mutants), checked without running
# a mutant: every `find` still occurs exactly once in its file and every label exists, so a
# catalogue cannot rot as the code it mutates moves on. Running the mutants takes minutes and
# is not part of the suite: ./course mutants.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)  # 3.11: tomllib reads the catalogues
set(mutants ${PROJECT_SOURCE_DIR}/tools/mutants)
add_test(NAME mutants.catalogues_apply COMMAND Python3::Interpreter ${mutants} --check)

# The check can fail: a catalogue whose text is not in the sources, or is there twice, is
# refused with exit code 2 and a message naming the file and the text.
foreach(case missing_text ambiguous_text)
  add_test(NAME mutants.refuses_${case}
           COMMAND Python3::Interpreter ${mutants} --check --catalogue ${CMAKE_CURRENT_SOURCE_DIR}/${case}.toml)
endforeach()
set_tests_properties(mutants.refuses_missing_text PROPERTIES
  PASS_REGULAR_EXPRESSION "diffusion_stencil.glsl: the text to replace occurs 0 times, not once")
set_tests_properties(mutants.refuses_ambiguous_text PROPERTIES
  PASS_REGULAR_EXPRESSION "sampling.glsl: the text to replace occurs ([2-9]|[1-9][0-9]+) times, not once")
set_tests_properties(mutants.catalogues_apply mutants.refuses_missing_text mutants.refuses_ambiguous_text
  PROPERTIES LABELS mutants)
