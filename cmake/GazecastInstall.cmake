# cmake --install <build> --prefix P: the programs in P/bin, their data in P/share/gazecast (the layout
# gazecast/core/data_paths.hpp resolves from the executable, so P can be moved), the message library and its
# CMake package (idl/CMakeLists.txt). Two components, which CPack makes two Debian packages of:
#   runtime  programs, config/, the QoS variants, the shipped model
#   dev      libgazecast_msgs.a, include/gazecast_msgs, lib/cmake/gazecast_msgs, share/gazecast/{idl,ros2}
# bin/ and share/ are fixed, not GNUInstallDirs: the programs find their data as ../share/gazecast.
set(GAZECAST_PROGRAMS gazecast-server gazecast-player gazecast-robot gazecast-logger gazecast-viz gazecast)
install(TARGETS ${GAZECAST_PROGRAMS} RUNTIME DESTINATION bin COMPONENT runtime)
install(FILES ${GAZECAST_CONFIG_FILES} ${GAZECAST_QOS_VARIANTS} DESTINATION share/gazecast/config
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/models/gazecast-default.safetensors DESTINATION share/gazecast/models
        COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/ros2/gazecast_msgs DESTINATION share/gazecast/ros2 COMPONENT dev)

# Everything the install needs and nothing more (no tests, benchmarks or interop programs): the image build
# (docker/Dockerfile) builds this target.
add_custom_target(gazecast_installed)
add_dependencies(gazecast_installed ${GAZECAST_PROGRAMS} gazecast_msgs)
