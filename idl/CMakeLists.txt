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
add_library(gazecast_msgs::gazecast_msgs ALIAS gazecast_msgs)
# Installed as include/gazecast_msgs/<package>/msg/*.h, so that the generated std_msgs/ and
# builtin_interfaces/ headers cannot shadow another package's (the layout of ROS 2's own include folders).
target_include_directories(gazecast_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_dir}>
                                                       $<INSTALL_INTERFACE:include/gazecast_msgs>)
target_link_libraries(gazecast_msgs PUBLIC fastrtps fastcdr)
# Generated code is fastddsgen's, not ours: its warnings are not ours to fix.
target_compile_options(gazecast_msgs PRIVATE -w)
set_target_properties(gazecast_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The installed package: the library, its generated headers, the IDL it came from, and a CMake package
# (find_package(gazecast_msgs), target gazecast_msgs::gazecast_msgs; examples/ uses it).
include(CMakePackageConfigHelpers)
set(cmake_dir lib/cmake/gazecast_msgs)
install(TARGETS gazecast_msgs EXPORT gazecast_msgsTargets ARCHIVE DESTINATION lib COMPONENT dev)
install(DIRECTORY ${gen_dir}/ DESTINATION include/gazecast_msgs COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION share/gazecast/idl COMPONENT dev
        FILES_MATCHING PATTERN "*.idl")
install(EXPORT gazecast_msgsTargets NAMESPACE gazecast_msgs:: DESTINATION ${cmake_dir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gazecast_msgsConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/gazecast_msgsConfig.cmake INSTALL_DESTINATION ${cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gazecast_msgsConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gazecast_msgsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gazecast_msgsConfigVersion.cmake
        DESTINATION ${cmake_dir} COMPONENT dev)
