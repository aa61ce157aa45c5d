add_executable(gazecast
  gazecast/main.cpp
  gazecast/cmd_synth.cpp
  gazecast/cmd_stats.cpp
  gazecast/cmd_import_aria.cpp
)
target_link_libraries(gazecast PRIVATE gazecast_common)
