# The libraries the programs link, one target per layer, each with its own include folder. A layer links
# (and so may include) only the layers below it; tests/layering.cmake checks that no source reaches up:
#   core -> data -> model -> train, predict -> eval
#   core -> dds (wire conversion, participants), beside the model: integrators link it without the model
#   cli: what every program shares (CLI11 options, exit codes, stop signals)
function(gazecast_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(gazecast_${name} ${ARG_SOURCES})
  target_include_directories(gazecast_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gazecast_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

add_subdirectory(core)
add_subdirectory(data)
add_subdirectory(model)
add_subdirectory(train)
add_subdirectory(predict)
add_subdirectory(eval)
add_subdirectory(dds)
add_subdirectory(cli)
