# Eclipse Cyclone DDS interop programs (C), built from the same idl/ files as the Fast DDS side.
# Included from client/CMakeLists.txt once find_package(CycloneDDS CONFIG) succeeded.
#
# 1. ros2_idl.cmake rewrites each idl/<pkg>/msg/<Name>.idl the way rosidl maps a ROS 2 message to DDS
#    (module dds_ { struct Name_ }), so that idlc names the types gazecast_msgs::msg::dds_::Forecast_ etc.,
#    exactly what `fastddsgen -typeros2` registers on the Fast DDS side.
# 2. idlc compiles the rewritten files to C (final extensibility, classic-CDR-compatible layout).

set(ros2_idl_dir ${CMAKE_CURRENT_BINARY_DIR}/ros2_idl)
set(ros2_idl_files)
foreach(type ${GAZECAST_IDL_TYPES})
  set(source_idl ${PROJECT_SOURCE_DIR}/idl/${type}.idl)
  set(ros2_idl ${ros2_idl_dir}/${type}.idl)
  add_custom_command(
    OUTPUT ${ros2_idl}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${source_idl} -DOUTPUT=${ros2_idl} -P ${CMAKE_CURRENT_SOURCE_DIR}/ros2_idl.cmake
    DEPENDS ${source_idl} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_idl.cmake
    COMMENT "ROS 2 DDS mapping of ${type}.idl for Cyclone DDS"
    VERBATIM)
  list(APPEND ros2_idl_files ${ros2_idl})
endforeach()

# idlc copies the operations of nested types into each topic descriptor, so every output depends on every
# rewritten file (Header.idl changes Forecast.c too); idlc_generate() has no DEPENDS, the generic form has.
idlc_generate_generic(
  TARGET gazecast_cyclone_idl
  FILES ${ros2_idl_files}
  BASE_DIR ${ros2_idl_dir}
  INCLUDES ${ros2_idl_dir}
  DEFAULT_EXTENSIBILITY final
  DEPENDS ${ros2_idl_files})

# The generated sources, compiled once. PRIVATE: an INTERFACE_SOURCES library linked PUBLIC would compile
# them again into every program.
add_library(gazecast_cyclone_msgs STATIC)
target_link_libraries(gazecast_cyclone_msgs PRIVATE gazecast_cyclone_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(gazecast_cyclone_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
# Generated code is idlc's, not ours: its warnings are not ours to fix.
target_compile_options(gazecast_cyclone_msgs PRIVATE -w)

add_library(gazecast_cyclone_common STATIC cyclone_common.c)
target_include_directories(gazecast_cyclone_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazecast_cyclone_common PUBLIC CycloneDDS::ddsc m)
target_compile_definitions(gazecast_cyclone_common
  PUBLIC _POSIX_C_SOURCE=200809L
  PRIVATE GAZECAST_DEFAULT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

foreach(target gazecast_cyclone_msgs gazecast_cyclone_common)
  set_target_properties(${target} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endforeach()

# gazecast-cyclone-listener: the server's forecasts as a ROS 2 node or another vendor's robot sees them.
add_executable(gazecast-cyclone-listener forecast_listener.c)
# gazecast-cyclone-hands: hand frames from Cyclone DDS into the Fast DDS side (the reverse direction).
add_executable(gazecast-cyclone-hands hands_publisher.c)
foreach(program gazecast-cyclone-listener gazecast-cyclone-hands)
  target_link_libraries(${program} PRIVATE gazecast_cyclone_common gazecast_cyclone_msgs)
  set_target_properties(${program} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endforeach()
