// A learned model reads and writes frames at the rate of the data it was trained on. NativeRatePredictor
// serves it at any other rate: the input is resampled to the model's rate, ending at its newest frame, and
// the forecast back to the input's rate, so that a frame means the same time to the networks, the reach
// tracker's settings and the blend whatever the tracker's rate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gazecast/predict/predictor.hpp"

namespace gazecast {

// The input at `rate`: a frame at the newest frame's time and every 1/rate before it, back to the first.
// Each hand and the gaze is interpolated linearly between the two input frames around it where both have
// it, and taken from the nearer one where only one does.
void ResampleInputInto(const PredictorInput& input, double rate, PredictorInput* out);

// `forecast`, whose frames follow `newest` every 1/from, with frames every 1/to up to its end pose, which
// stays the last frame. Everything else is kept.
void ResampleForecastInto(const Pose& newest, const Forecast& forecast, double from, double to,
                          Forecast* out);

class NativeRatePredictor : public Predictor {
 public:
  NativeRatePredictor(std::unique_ptr<Predictor> inner, double native_rate);

  Forecast Predict(const PredictorInput& input) const override { return PredictReusing(input, nullptr); }
  Forecast PredictReusing(const PredictorInput& input, ForecastMemory* memory) const override;
  void PredictInto(const PredictorInput& input, ForecastMemory* memory, Forecast* out) const override;
  void PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const override;
  std::unique_ptr<ForecastMemory> NewMemory() const override { return inner_->NewMemory(); }
  std::string ModelId() const override { return inner_->ModelId(); }
  std::string Variant() const override { return inner_->Variant(); }
  int MinInputFrames() const override { return inner_->MinInputFrames(); }  // at the native rate
  int MinInputFramesAt(double frame_rate) const override;
  int MaxHorizonFrames() const override { return inner_->MaxHorizonFrames(); }
  const OnsetConfig* TrainedOnset() const override { return inner_->TrainedOnset(); }
  double NativeRate() const { return native_rate_; }

 private:
  std::unique_ptr<Predictor> inner_;
  double native_rate_;
};

}  // namespace gazecast
