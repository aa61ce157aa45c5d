# Every predictor behind one interface, the learned one included, and the factory that picks one by name.
gazecast_layer(predict
  SOURCES src/predictor.cpp src/constant_velocity.cpp src/min_jerk_reach.cpp src/reach_timing.cpp src/learned_predictor.cpp src/served_predictor.cpp
          src/predictor_factory.cpp
  DEPENDS gazecast_model)
# The timed reach's fit is the same to the bit on every CPU and compiler only without FMA contraction.
set_source_files_properties(src/reach_timing.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
