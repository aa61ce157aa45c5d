# Every predictor behind one interface, the learned one included, and the factory that picks one by name.
gazecast_layer(predict
  SOURCES src/predictor.cpp src/constant_velocity.cpp src/min_jerk_reach.cpp src/reach_timing.cpp src/reach_fit.cpp src/reach_fit_avx2.cpp
          src/reach_fit_avx512.cpp
          src/learned_predictor.cpp src/served_predictor.cpp
          src/predictor_factory.cpp
  DEPENDS gazecast_model)
# The timed reach's fit is the same to the bit on every CPU, compiler and vector width only without FMA
# contraction; its variants for wider vectors are picked at run time (reach_fit.hpp).
set_source_files_properties(src/reach_fit.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_source_files_properties(src/reach_fit_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
set_source_files_properties(src/reach_fit_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off")
