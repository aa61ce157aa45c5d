# Every predictor behind one interface, the learned one included, and the factory that picks one by name.
gazecast_layer(predict
  SOURCES src/predictor.cpp src/constant_velocity.cpp src/min_jerk_reach.cpp src/reach_timing.cpp
          src/reach_fit.cpp src/reach_fit_baseline.cpp src/reach_fit_avx2.cpp src/reach_fit_avx512.cpp
          src/learned_predictor.cpp src/served_predictor.cpp src/predictor_factory.cpp
          src/frame_rate.cpp
  DEPENDS gazecast_model)
# Without FMA contraction this layer's own arithmetic does not change with the instruction sets a build
# enables (the layers below are compiled as the build says); the timed reach's fit (reach_fit.hpp) is the
# same to the bit in each vector variant only so.
target_compile_options(gazecast_predict PRIVATE -ffp-contract=off)
set_source_files_properties(src/reach_fit_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
set_source_files_properties(src/reach_fit_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
