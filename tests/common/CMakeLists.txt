sf_add_test(test_common LABELS common
  SOURCES shader_test.cpp field_test.cpp limits_test.cpp params_test.cpp files_test.cpp picture_test.cpp diagnostics_test.cpp bench_test.cpp context_test.cpp compute_test.cpp
          io_contract_test.cpp display_test.cpp describe_test.cpp particles_test.cpp effects_test.cpp handle_test.cpp realtime_test.cpp)
