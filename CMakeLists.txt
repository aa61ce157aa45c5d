cmake_minimum_required(VERSION 3.22)
project(gazecast VERSION 0.1.0 LANGUAGES CXX)

option(GAZECAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAZECAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAZECAST_FUZZ "Build the libFuzzer targets of fuzz/ (clang; scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GazecastBuildTree)  # build/share/gazecast: the programs' data, laid out as when installed

add_compile_options(-Wall -Wextra -Wpedantic)
if(GAZECAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GAZECAST_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(server)
add_subdirectory(client)
include(GazecastInstall)  # cmake --install; docs/deployment.md
include(GazecastPackage)  # cpack -G DEB

if(GAZECAST_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GAZECAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
