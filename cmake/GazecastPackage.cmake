# cpack -G DEB (in the build folder): gazecast_<version>_<arch>.deb (the runtime component) and
# gazecast-dev_<version>_<arch>.deb (the dev component), installing under /usr. The runtime package's
# dependencies are what dpkg-shlibdeps reads off the programs (libfastrtps2.9, libfastcdr1, the OpenCV
# libraries, libstdc++6, ...); the dev package needs the Fast DDS headers and CMake packages it links.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gazecast)
set(CPACK_PACKAGE_VENDOR "gazecast")
set(CPACK_PACKAGE_CONTACT "gazecast maintainers <gazecast@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Gaze-guided 3D hand-motion forecasting as a DDS service")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME gazecast)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# fast-discovery-server, for networks without multicast (config/participants/discovery.xml)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS fastdds-tools)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME gazecast-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libfastrtps-dev (>= 2.9), libfastcdr-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS gazecast)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "gazecast programs, their configuration and the shipped model")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "gazecast_msgs: the wire types as a static library with headers and a CMake package; the IDL; the ROS 2 message package")
include(CPack)
