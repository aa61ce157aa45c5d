// What a forecast is made from and what it says: the in-memory forms that predictors produce and the
// wire conversion (dds/convert.hpp) publishes.
#pragma once

#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

struct PredictorInput {
  std::vector<Frame> frames;  // observed since motion onset, oldest first, evenly spaced at frame_rate
  double frame_rate = 30.0;
  std::vector<SceneObject> objects;
};

struct Forecast {
  std::vector<Pose> frames;  // the predicted frames after the last input frame, up to contact or the horizon
  Pose end_pose = Pose::Zero();
  int target_object_id = -1;  // -1 when there are no objects
  double target_probability = 0.0;
  double time_to_contact = 0.0;  // s from the last input frame to the end pose
  Side moving_hand = Side::kRight;
  bool out_of_distribution = false;  // the input is unlike what the model was trained on
};

// Makes `f` a default Forecast with no frames, keeping the capacity of its frames for a forecast made into
// it.
inline void ResetKeepingCapacity(Forecast* f) {
  std::vector<Pose> frames = std::move(f->frames);
  frames.clear();
  *f = Forecast{};
  f->frames = std::move(frames);
}

}  // namespace gazecast
