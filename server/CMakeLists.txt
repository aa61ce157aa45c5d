# The session logic, testable without a process of its own.
add_library(gazecast_server_core
  src/server_config.cpp
  src/rejection.cpp
  src/sample_checks.cpp
  src/device_session.cpp
  src/forecast_workers.cpp
  src/peer_directory.cpp
  src/prediction_server.cpp
)
target_include_directories(gazecast_server_core PUBLIC src)
target_link_libraries(gazecast_server_core PUBLIC gazecast_dds gazecast_predict)

add_executable(gazecast-server src/main.cpp)
target_link_libraries(gazecast-server PRIVATE gazecast_server_core gazecast_cli_dds)
