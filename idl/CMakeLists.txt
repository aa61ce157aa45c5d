# The wire contract: IDL generated to C++ at build time with fastddsgen -typeros2, into gazecast_msgs.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(GAZECAST_IDL_TYPES
  builtin_interfaces/msg/Time
  std_msgs/msg/Header
  gazecast_msgs/msg/Gaze
  gazecast_msgs/msg/Hands
  gazecast_msgs/msg/SceneObject
  gazecast_msgs/msg/Objects
  gazecast_msgs/msg/HandPose
  gazecast_msgs/msg/Forecast
  gazecast_msgs/msg/DeviceStatus
  gazecast_msgs/msg/RejectionCount
  gazecast_msgs/msg/Status
  gazecast_msgs/msg/Assist
  CACHE INTERNAL "IDL types, package/msg/Name")

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(idl_files)
set(generated)
foreach(type ${GAZECAST_IDL_TYPES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl)
  list(APPEND generated ${gen_dir}/${type}.cxx ${gen_dir}/${type}PubSubTypes.cxx)
endforeach()

add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DGEN_DIR=${gen_dir}
          "-DTYPES=${GAZECAST_IDL_TYPES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake
  COMMENT "fastddsgen -typeros2: gazecast_msgs"
  VERBATIM)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
add_library(gazecast_msgs STATIC ${generated})
target_include_directories(gazecast_msgs SYSTEM PUBLIC ${gen_dir})
target_link_libraries(gazecast_msgs PUBLIC fastrtps fastcdr)
# Generated code is fastddsgen's, not ours: its warnings are not ours to fix.
target_compile_options(gazecast_msgs PRIVATE -w)
set_target_properties(gazecast_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
