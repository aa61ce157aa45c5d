add_executable(gazecast
  gazecast/main.cpp
  gazecast/cmd_synth.cpp
  gazecast/cmd_stats.cpp
  gazecast/cmd_import_aria.cpp
  gazecast/cmd_train.cpp
  gazecast/cmd_info.cpp
  gazecast/model_data.cpp
  gazecast/cmd_eval.cpp
  gazecast/cmd_evaluate.cpp
  gazecast/training_options.cpp
  gazecast/eval_plot.cpp
)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_include_directories(gazecast PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(gazecast PRIVATE gazecast_cli gazecast_eval gazecast_data opencv_core opencv_imgproc
                                       opencv_imgcodecs)
