#include "gazecast/predict/constant_velocity.hpp"

#include <algorithm>
#include <stdexcept>

namespace gazecast {

Forecast ConstantVelocityPredictor::Predict(const PredictorInput& input) const {
  Forecast forecast;
  PredictInto(input, &forecast);
  return forecast;
}

void ConstantVelocityPredictor::PredictInto(const PredictorInput& input, Forecast* out) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames()) throw std::invalid_argument("constant velocity needs at least 2 input frames");
  const int window = std::min(window_, n - 1);
  const Pose& last = input.frames.back().joints;
  const Pose velocity = (last - input.frames[n - 1 - window].joints) / window;  // per frame

  ResetKeepingCapacity(out);
  Forecast& forecast = *out;
  forecast.moving_hand = MovingHand(input.frames);
  // The forecast ends where the moving palm passes closest to an object: the contact it is heading for.
  int end = horizon_;
  if (!input.objects.empty()) {
    double closest = INFINITY;
    for (int k = 1; k <= horizon_; ++k) {
      const Eigen::Vector3d palm = PalmPosition(last + k * velocity, forecast.moving_hand);
      double d = INFINITY;
      for (const auto& o : input.objects) d = std::min(d, o.DistanceTo(palm));
      if (d < closest) closest = d, end = k;
    }
  }
  forecast.frames.reserve(static_cast<size_t>(std::max(0, end)));
  for (int k = 1; k <= end; ++k) forecast.frames.push_back(last + k * velocity);
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = end / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
}

}  // namespace gazecast
