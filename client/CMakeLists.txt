# gazecast-player: trials as live sensor streams
add_executable(gazecast-player
  player/main.cpp
  player/schedule.cpp
  player/fault_injector.cpp
)
target_link_libraries(gazecast-player PRIVATE gazecast_dds)

# gazecast-robot: the assist decision
add_executable(gazecast-robot
  robot/main.cpp
  robot/assist_decision.cpp
)
target_link_libraries(gazecast-robot PRIVATE gazecast_dds)

# gazecast-logger: every topic to JSON lines
add_executable(gazecast-logger
  logger/main.cpp
  logger/recorder.cpp
)
target_link_libraries(gazecast-logger PRIVATE gazecast_dds)
