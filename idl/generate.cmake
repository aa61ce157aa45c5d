# Runs fastddsgen once per IDL file, each into gen/<package>/msg/ so that the generated includes
# ("std_msgs/msg/Header.h" across packages, "HandPose.h" within one) resolve against gen/.
# fastddsgen fails unless the output folder exists, and regenerates included files next to each
# includer, so the runs go one after another in this one script.
foreach(type ${TYPES})
  get_filename_component(sub ${type} DIRECTORY)
  file(MAKE_DIRECTORY ${GEN_DIR}/${sub})
  execute_process(
    COMMAND ${FASTDDSGEN} -typeros2 -replace -cs -I ${IDL_DIR} -d ${GEN_DIR}/${sub} ${IDL_DIR}/${type}.idl
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "fastddsgen failed on ${type}.idl:\n${output}")
  endif()
endforeach()
