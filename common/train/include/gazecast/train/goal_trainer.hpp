// Training of the goal network (model/goal_net.hpp) on augmented training trials: each sample is a window
// from near the detected onset (as the generator's sequences start) of 4 or more frames ending before
// contact, with its gazed object and the hand that reaches for it; it is kept when that object is the
// hand's target, so that the network learns where a palm ends at the object it goes for. The target is the
// hand's palm at contact and the time until then; the loss smooth-L1.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/train/trainer.hpp"

namespace gazecast::train {

// Creates the model's goal network if it has none. Returns the stage's metrics; `held_out` may be empty.
nlohmann::json TrainGoalNet(model::ForecastModel* model, const std::vector<PreparedTrial>& train,
                            const std::vector<PreparedTrial>& held_out, const TrainOptions& options);

}  // namespace gazecast::train
