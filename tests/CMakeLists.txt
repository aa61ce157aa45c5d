find_package(GTest REQUIRED)
include(GoogleTest)

# gazecast_test(NAME SOURCES...): one GoogleTest binary, its tests registered with ctest.
function(gazecast_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gazecast_common GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAZECAST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GAZECAST_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

gazecast_test(test_trial_io test_trial_io.cpp)
gazecast_test(test_aria_csv test_aria_csv.cpp)
gazecast_test(test_aria_eye_gaze test_aria_eye_gaze.cpp)
gazecast_test(test_aria_hands test_aria_hands.cpp)
gazecast_test(test_aria_trajectory test_aria_trajectory.cpp)
gazecast_test(test_aria_import test_aria_import.cpp)
gazecast_test(test_synth test_synth.cpp)
gazecast_test(test_dataset_stats test_dataset_stats.cpp)
gazecast_test(test_cli test_cli.cpp)
add_dependencies(test_cli gazecast)
gazecast_test(test_msg_idl_agreement test_msg_idl_agreement.cpp)
gazecast_test(test_server_core test_server_core.cpp)
target_link_libraries(test_server_core PRIVATE gazecast_server_core)
gazecast_test(test_dds_service test_dds_service.cpp)
add_dependencies(test_dds_service gazecast-server gazecast-player gazecast-robot gazecast-logger)
set_tests_properties(${test_dds_service_TESTS} PROPERTIES RUN_SERIAL TRUE)

# Interop with a second DDS vendor (client/cyclone/): only when Cyclone DDS was found for the client.
if(TARGET gazecast-cyclone-listener)
  gazecast_test(test_interop_cyclone test_interop_cyclone.cpp)
  target_link_libraries(test_interop_cyclone PRIVATE gazecast_dds)
  target_compile_definitions(test_interop_cyclone PRIVATE GAZECAST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  add_dependencies(test_interop_cyclone gazecast-server gazecast-cyclone-listener gazecast-cyclone-hands)
endif()
