add_executable(gazecast
  gazecast/main.cpp
  gazecast/cmd_synth.cpp
  gazecast/cmd_stats.cpp
  gazecast/cmd_import_aria.cpp
  gazecast/cmd_train.cpp
  gazecast/cmd_info.cpp
  gazecast/model_data.cpp
)
target_link_libraries(gazecast PRIVATE gazecast_common)
