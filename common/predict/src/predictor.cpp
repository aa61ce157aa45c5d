#include "gazecast/predict/predictor.hpp"

#include <cmath>
#include <stdexcept>

#include "gazecast/core/nested_scratch.hpp"

namespace gazecast {

namespace {

// The result PredictEach hands its sink, kept for the thread's next one at the same depth.
struct ResultOfEachRequest {
  ForecastResult result;
};

}  // namespace

void Predictor::PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const {
  const NestedScratch<ResultOfEachRequest> call;
  ForecastResult& result = call->result;
  for (size_t i = 0; i < requests.size(); ++i) {
    result.error.clear();
    try {
      PredictInto(*requests[i].input, requests[i].memory, &result.forecast);
    } catch (const std::exception& e) {
      ResetKeepingCapacity(&result.forecast);  // no frames of the request before, nor half of this one's
      result.error = e.what();
    }
    sink(i, result);
  }
}

void ChooseTarget(const std::vector<SceneObject>& objects, Forecast* forecast, double scale) {
  forecast->target_object_id = -1;
  forecast->target_probability = 0.0;
  if (objects.empty()) return;
  const Eigen::Vector3d palm = PalmPosition(forecast->end_pose, forecast->moving_hand);
  double nearest = INFINITY;
  for (const auto& o : objects) {
    const double d = o.DistanceTo(palm);
    if (d < nearest) {
      nearest = d;
      forecast->target_object_id = o.id;
    }
  }
  double total = 0.0;
  for (const auto& o : objects) total += std::exp(-(o.DistanceTo(palm) - nearest) / scale);
  forecast->target_probability = 1.0 / total;
}

Side MovingHand(const std::vector<Frame>& frames) {
  double path[2] = {0.0, 0.0};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Frame* previous = nullptr;
    for (const auto& f : frames) {
      if (!f.Tracked(side)) continue;
      if (previous)
        path[static_cast<int>(side)] +=
            (PalmPosition(f.joints, side) - PalmPosition(previous->joints, side)).norm();
      previous = &f;
    }
  }
  return path[0] > path[1] ? Side::kLeft : Side::kRight;
}

}  // namespace gazecast
