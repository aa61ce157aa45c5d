# Benchmarks: programs that print numbers, run by hand (README), not by ctest.
add_executable(bench_latency bench_latency.cpp)
target_include_directories(bench_latency PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_latency PRIVATE GAZECAST_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
target_link_libraries(bench_latency PRIVATE gazecast_player_core gazecast_cli)
add_dependencies(bench_latency gazecast-server)

# Counts every heap allocation of the program that links it (bench_model, tests/test_allocations.cpp).
add_library(gazecast_allocation_count OBJECT allocation_count.cpp)
target_include_directories(gazecast_allocation_count PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The model's speed (docs/model.md): Google Benchmark, built when it is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_model bench_model.cpp)
  target_link_libraries(bench_model PRIVATE gazecast_allocation_count gazecast_eval gazecast_data
                                            benchmark::benchmark)
  target_compile_definitions(bench_model PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The same benchmark on glibc's own malloc, for a heap profiler to hook (bench/allocation_sites.sh).
  add_library(gazecast_allocation_uncounted OBJECT allocation_count.cpp)
  target_include_directories(gazecast_allocation_uncounted PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(gazecast_allocation_uncounted PRIVATE GAZECAST_ALLOCATIONS_UNCOUNTED)
  add_executable(bench_model_uncounted bench_model.cpp)
  target_link_libraries(bench_model_uncounted PRIVATE gazecast_allocation_uncounted gazecast_eval
                                                      gazecast_data benchmark::benchmark)
  target_compile_definitions(bench_model_uncounted PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# How long the machine itself pauses a running thread (the floor under latency tails).
add_executable(bench_pauses bench_pauses.cpp)
target_link_libraries(bench_pauses PRIVATE gazecast_cli nlohmann_json::nlohmann_json)

# The PyTorch peer's C++ side (bench/pytorch_peer.py runs it).
add_executable(bench_peer_case peer_case.cpp)
target_link_libraries(bench_peer_case PRIVATE gazecast_predict gazecast_data gazecast_cli)
