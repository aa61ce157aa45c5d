# Out-of-tree consumers of an installed gazecast: they link the wire types through the CMake package, as a
# robot vendor's program would, and use the service's QoS profiles (share/gazecast/config) by name.
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<gazecast prefix> && cmake --build build/examples
#   gazecast-forecast-counter  counts (and prints) forecasts from rt/gazecast/forecast
#   gazecast-status-probe      exits 0 once a fresh rt/gazecast/status arrives (the containers' health check)
cmake_minimum_required(VERSION 3.22)
project(gazecast_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(gazecast_msgs 0.1 REQUIRED)

foreach(program forecast_counter status_probe)
  string(REPLACE "_" "-" name "gazecast-${program}")
  add_executable(${name} ${program}.cpp example_args.cpp)
  target_link_libraries(${name} PRIVATE gazecast_msgs::gazecast_msgs)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endforeach()
