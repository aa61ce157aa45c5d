// The constant velocity baseline: each joint keeps the mean velocity of the last few input frames until
// the horizon, or until the moving hand's palm would stop short of every object.
#pragma once

#include "gazecast/predict/predictor.hpp"

namespace gazecast {

class ConstantVelocityPredictor : public Predictor {
 public:
  explicit ConstantVelocityPredictor(int horizon_frames = 45, int velocity_window = 4)
      : horizon_(horizon_frames), window_(velocity_window) {}

  Forecast Predict(const PredictorInput& input) const override;
  using Predictor::PredictInto;  // with a memory, which this predictor does not keep
  void PredictInto(const PredictorInput& input, Forecast* out) const;  // out's frames' capacity is kept
  std::string ModelId() const override { return "constant-velocity"; }
  std::string Variant() const override { return "baseline"; }
  int MaxHorizonFrames() const override { return horizon_; }

 private:
  int horizon_;
  int window_;
};

}  // namespace gazecast
