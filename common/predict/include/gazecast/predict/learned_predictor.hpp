// The learned forecaster behind gazecast::Predictor: the input frames are tokenised by the VQ-VAE (their
// newest 4·⌊n/4⌋, at most MaxInputCodes codes), the transformer continues the code sequence by argmax with
// a key/value cache (future tokens hold the last observed gaze) until End or the horizon, and the decoder
// turns all codes, observed and predicted, back into frames; the forecast is the frames after the input.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gazecast/model/forecast_model.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast {

struct CodeForecast {
  std::vector<int> input_codes, predicted_codes;
  bool ended = false;  // End was predicted before the horizon
  double end_probability = 0;
};

class LearnedPredictor : public Predictor {
 public:
  explicit LearnedPredictor(std::shared_ptr<const model::ForecastModel> model);

  Forecast Predict(const PredictorInput& input) const override;
  std::string ModelId() const override { return model_->id; }
  std::string Variant() const override;
  int MinInputFrames() const override { return model::kFramesPerCode; }
  int MaxHorizonFrames() const override { return model_->max_horizon_frames; }

  // The code-level forecast behind Predict, for evaluation and benchmarks.
  CodeForecast PredictCodes(const PredictorInput& input) const;
  // FLOPs of one forecast with `input_codes` observed and `predicted_codes` generated.
  double Flops(int input_codes, int predicted_codes) const;

 private:
  std::shared_ptr<const model::ForecastModel> model_;
};

// Loads a model file into a predictor.
std::unique_ptr<LearnedPredictor> LoadLearnedPredictor(const std::string& path);

}  // namespace gazecast
