# The build tree gets the install layout, so that a program finds its data by one rule wherever it runs
# (gazecast/core/data_paths.hpp: <exe>/../share/gazecast): programs in build/bin, and build/share/gazecast/
# made here at configure time, with links to the sources (an edit in config/ or models/ is live at once).
# Nothing is copied and no source path is compiled into a program.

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
