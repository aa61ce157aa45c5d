# The build tree gets the install layout, so that a program finds its data by one rule wherever it runs
# (gazecast/core/data_paths.hpp: <exe>/../share/gazecast): programs in build/bin, and build/share/gazecast/
# made here at configure time, with links to the sources (an edit in config/ or models/ is live at once)
# and the generated QoS variants. Nothing is copied and no source path is compiled into a program.
include(GazecastQosVariant)

set(GAZECAST_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/share/gazecast)
file(MAKE_DIRECTORY ${GAZECAST_BUILD_DATA_DIR}/config)

# The shipped config files (config/*.xml, *.json) and the models folder, linked.
file(GLOB GAZECAST_CONFIG_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.xml
     ${PROJECT_SOURCE_DIR}/config/*.json)
foreach(file ${GAZECAST_CONFIG_FILES})
  get_filename_component(name ${file} NAME)
  file(CREATE_LINK ${file} ${GAZECAST_BUILD_DATA_DIR}/config/${name} COPY_ON_ERROR SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/models ${GAZECAST_BUILD_DATA_DIR}/models COPY_ON_ERROR SYMBOLIC)

# QoS for networks other than loopback: config/participants/<name>.xml -> gazecast_qos_<name>.xml
# (docs/deployment.md).
set(GAZECAST_QOS_VARIANTS)
file(GLOB participants CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/participants/*.xml)
foreach(participant ${participants})
  get_filename_component(name ${participant} NAME_WE)
  set(output ${GAZECAST_BUILD_DATA_DIR}/config/gazecast_qos_${name}.xml)
  gazecast_qos_variant(BASE ${PROJECT_SOURCE_DIR}/config/gazecast_qos.xml PARTICIPANT ${participant}
                       OUTPUT ${output})
  list(APPEND GAZECAST_QOS_VARIANTS ${output})
endforeach()
