# gazecast-player: trials as live sensor streams
add_library(gazecast_player_core
  player/schedule.cpp
  player/fault_injector.cpp
)
target_include_directories(gazecast_player_core PUBLIC player)
target_link_libraries(gazecast_player_core PUBLIC gazecast_dds gazecast_data)
add_executable(gazecast-player player/main.cpp)
target_link_libraries(gazecast-player PRIVATE gazecast_player_core gazecast_cli_dds)

# gazecast-robot: the assist decision
add_executable(gazecast-robot
  robot/main.cpp
  robot/assist_decision.cpp
)
target_link_libraries(gazecast-robot PRIVATE gazecast_cli_dds)

# gazecast-logger: every topic to JSON lines
add_executable(gazecast-logger
  logger/main.cpp
  logger/recorder.cpp
)
target_link_libraries(gazecast-logger PRIVATE gazecast_cli_dds)


# gazecast-viz: the paper's Figure 5 as PNG frames and a video
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(gazecast_viz_core
  viz/scene_state.cpp
  viz/top_view_renderer.cpp
  viz/video_file.cpp
  viz/device_output.cpp
)
target_include_directories(gazecast_viz_core PUBLIC viz ${OpenCV_INCLUDE_DIRS})
target_link_libraries(gazecast_viz_core PUBLIC gazecast_dds ${OpenCV_LIBS})
add_executable(gazecast-viz viz/main.cpp)
target_link_libraries(gazecast-viz PRIVATE gazecast_viz_core gazecast_cli_dds)

# Cyclone DDS interop (client/cyclone/): a C forecast listener and hands publisher built from the same idl/
# files, for the second-vendor test. Optional: skipped when Cyclone DDS (Debian cyclonedds-dev) is absent.
find_package(CycloneDDS CONFIG QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)
  add_subdirectory(cyclone)
else()
  message(STATUS "Cyclone DDS not found: skipping client/cyclone and its interop test (install cyclonedds-dev)")
endif()
