# libFuzzer targets (docs/fuzzing.md), built by scripts/fuzz.sh with clang and GAZECAST_FUZZ=ON; every other
# target of that build carries -fsanitize=fuzzer-no-link,address,undefined (the top CMakeLists.txt).
function(gazecast_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

gazecast_fuzzer(fuzz_trial_json gazecast_core)
gazecast_fuzzer(fuzz_server_config gazecast_server_core)
gazecast_fuzzer(fuzz_model_file gazecast_model)
gazecast_fuzzer(fuzz_aria_csv gazecast_data)
gazecast_fuzzer(fuzz_server_session gazecast_server_core)
