# What every program shares: CLI11 options and checks, the exit-code wrapper, stop signals; DDS options
# for the programs on the bus.
find_package(CLI11 REQUIRED)
gazecast_layer(cli
  SOURCES src/program.cpp src/stop_signals.cpp
  DEPENDS gazecast_core CLI11::CLI11)
add_library(gazecast_cli_dds src/dds_options.cpp)
target_link_libraries(gazecast_cli_dds PUBLIC gazecast_cli gazecast_dds)
