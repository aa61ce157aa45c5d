find_package(GTest REQUIRED)
include(GoogleTest)

# gazecast_test(NAME SOURCES... [DDS] [TIMEOUT S] LINK LIBRARIES...): one GoogleTest binary linking the layers it tests,
# its tests registered with ctest. DDS tests hold the lock `dds_bus`, so that `ctest -j` never runs two at once:
# each uses a domain derived from its pid (UniqueDomain), and two of them on the same domain would receive
# each other's samples.
function(gazecast_test name)
  cmake_parse_arguments(ARG "DDS" "TIMEOUT" "LINK" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(properties TIMEOUT ${ARG_TIMEOUT})
  if(ARG_DDS)
    list(APPEND properties RESOURCE_LOCK dds_bus)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAZECAST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GAZECAST_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# No layer includes a header of a layer above it (common/CMakeLists.txt).
add_test(NAME LayersIncludeOnlyWhatIsBelowThem
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)

gazecast_test(test_core test_core.cpp LINK gazecast_core)
gazecast_test(test_trial_io test_trial_io.cpp LINK gazecast_data)
gazecast_test(test_aria_csv test_aria_csv.cpp LINK gazecast_data)
gazecast_test(test_aria_eye_gaze test_aria_eye_gaze.cpp LINK gazecast_data)
gazecast_test(test_aria_hands test_aria_hands.cpp LINK gazecast_data)
gazecast_test(test_aria_trajectory test_aria_trajectory.cpp LINK gazecast_data)
gazecast_test(test_aria_import test_aria_import.cpp LINK gazecast_data)
gazecast_test(test_synth test_synth.cpp LINK gazecast_data)
gazecast_test(test_dataset_stats test_dataset_stats.cpp LINK gazecast_data)
gazecast_test(test_cli test_cli.cpp TIMEOUT 600 LINK gazecast_core)
add_dependencies(test_cli gazecast)
gazecast_test(test_msg_idl_agreement test_msg_idl_agreement.cpp LINK gazecast_core)
gazecast_test(test_server_core test_server_core.cpp LINK gazecast_server_core gazecast_data)
gazecast_test(test_player_schedule test_player_schedule.cpp LINK gazecast_player_core)
gazecast_test(test_dds_service test_dds_service.cpp DDS LINK gazecast_core)
add_dependencies(test_dds_service gazecast-server gazecast-player gazecast-robot gazecast-logger gazecast-viz)
gazecast_test(test_security test_security.cpp DDS LINK gazecast_core)
target_compile_definitions(test_security PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_security gazecast-server gazecast-player gazecast-robot gazecast-logger)
gazecast_test(test_multi_server test_multi_server.cpp DDS LINK gazecast_server_core)
add_dependencies(test_multi_server gazecast-server gazecast-player)
gazecast_test(test_model_layers test_model_layers.cpp LINK gazecast_model)
gazecast_test(test_model_optimizer test_model_optimizer.cpp LINK gazecast_train)
gazecast_test(test_augment test_augment.cpp LINK gazecast_train gazecast_data)
gazecast_test(test_viz_render test_viz_render.cpp LINK gazecast_viz_core)
gazecast_test(test_model_vqvae test_model_vqvae.cpp LINK gazecast_model)
gazecast_test(test_model_generator test_model_generator.cpp LINK gazecast_model)
gazecast_test(test_model_file test_model_file.cpp LINK gazecast_model)
gazecast_test(test_model_training test_model_training.cpp LINK gazecast_train gazecast_predict gazecast_data)
gazecast_test(test_reach_timing test_reach_timing.cpp LINK gazecast_predict)
# Its scalar reference fit must round as the library's fit does: no FMA contraction in either.
set_source_files_properties(test_reach_timing.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
add_test(NAME ReachFitVariantsDefineOnlyThemselves
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:gazecast_predict>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/variant_symbols.cmake)

# Interop with a second DDS vendor (client/cyclone/): only when Cyclone DDS was found for the client.
if(TARGET gazecast-cyclone-listener)
  gazecast_test(test_interop_cyclone test_interop_cyclone.cpp DDS LINK gazecast_dds gazecast_data)
  target_compile_definitions(test_interop_cyclone PRIVATE GAZECAST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  add_dependencies(test_interop_cyclone gazecast-server gazecast-cyclone-listener gazecast-cyclone-hands)
endif()
gazecast_test(test_qos_profiles test_qos_profiles.cpp LINK gazecast_dds)
target_compile_definitions(test_qos_profiles PRIVATE GAZECAST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# Trains small models for every split: minutes under the sanitizers.
gazecast_test(test_eval_quick test_eval_quick.cpp TIMEOUT 900 LINK gazecast_eval)
gazecast_test(test_input_pipeline test_input_pipeline.cpp LINK gazecast_server_core gazecast_eval)
gazecast_test(test_reach_tracker test_reach_tracker.cpp LINK gazecast_eval)
gazecast_test(test_frame_rate test_frame_rate.cpp LINK gazecast_server_core gazecast_data)
target_compile_definitions(test_frame_rate PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_input_pipeline PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_eval_quick gazecast)
# Its own malloc counts every allocation (bench/allocation_count.cpp): a program of its own.
gazecast_test(test_allocations test_allocations.cpp
              LINK gazecast_allocation_count gazecast_predict gazecast_data gazecast_server_core)
target_compile_definitions(test_allocations PRIVATE GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Deployment (docs/deployment.md): the install moved to another folder runs and serves, an out-of-tree
# consumer builds against it (examples/), and the Debian packages declare and hold what they must.
# A sanitized gazecast_msgs needs the sanitizer runtime in the consumer as well.
set(example_flags "")
if(GAZECAST_SANITIZE)
  set(example_flags "-fsanitize=address,undefined")
endif()
foreach(name test_install test_package)
  gazecast_test(${name} ${name}.cpp DDS LINK gazecast_core)
  target_compile_definitions(${name} PRIVATE
    GAZECAST_CMAKE="${CMAKE_COMMAND}" GAZECAST_CPACK="${CMAKE_CPACK_COMMAND}"
    GAZECAST_BUILD_DIR="${CMAKE_BINARY_DIR}" GAZECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GAZECAST_EXAMPLE_FLAGS="${example_flags}")
  add_dependencies(${name} ${GAZECAST_PROGRAMS})
endforeach()
