// The learned forecaster behind gazecast::Predictor, the paper's model: the input window is tokenised by
// the model's input pipeline (model/features.hpp: canonical frame, masks; codes from the window's first
// frame, at most MaxInputCodes of the newest), the transformer continues the code sequence by argmax with a
// key/value cache (future tokens hold the last observed gaze) until End or the horizon, and the decoder turns
// all codes back into frames, mapped back to the world; the forecast is the frames after the input.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gazecast/model/features.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast {

struct CodeForecast {
  std::vector<int> input_codes, predicted_codes;
  bool ended = false;  // End was predicted before the horizon
  double end_probability = 0;
};

// What the networks are fed for one forecast: the model's input pipeline applied to a PredictorInput.
struct NetworkInput {
  model::CanonicalWindow window;
  int begin = 0;     // the window row of the first encoded frame
  int codes_in = 0;  // input codes: the newest whole codes of the window, at most MaxInputCodes
  model::Mat<float> pose_features;    // codes_in × 4 rows from `begin`, the encoder's input
  model::Mat<float> gaze_features;    // one row per input code
  model::Mat<float> object_features;  // one row per object
};

// What the networks make of it: the codes and every decoded frame from the window's row `begin`
// (canonical coordinates).
struct NetworkOutput {
  CodeForecast codes;
  Eigen::MatrixXd decoded;
};

// Everything one learned forecast produces.
struct LearnedForecast {
  Forecast forecast;
  CodeForecast codes;
  model::CanonicalWindow window;  // the input as the networks saw it
  // Mean palm distance between the input frames and the model's decoding of them (m, tracked hands only):
  // how well the model's view reproduces what was seen; large for inputs unlike its training data.
  double input_reconstruction_error = 0;
  Eigen::MatrixXd decoded;  // every decoded frame from the window's row `begin`, canonical coordinates
};

class LearnedPredictor : public Predictor {
 public:
  explicit LearnedPredictor(std::shared_ptr<const model::ForecastModel> model);

  Forecast Predict(const PredictorInput& input) const override { return Run(input).forecast; }
  std::string ModelId() const override { return model_->id; }
  std::string Variant() const override;
  int MinInputFrames() const override { return model::kFramesPerCode; }
  int MaxHorizonFrames() const override { return model_->max_horizon_frames; }
  const OnsetConfig* TrainedOnset() const override { return &model_->onset; }

  // Run is Tokenise, RunNetworks (encoder, transformer, decoder), then the forecast in world coordinates.
  NetworkInput Tokenise(const PredictorInput& input) const;
  NetworkOutput RunNetworks(const NetworkInput& in) const;
  LearnedForecast Run(const PredictorInput& input) const;
  // FLOPs of one forecast with `input_codes` observed and `predicted_codes` generated.
  double Flops(int input_codes, int predicted_codes) const;
  const model::ForecastModel& Model() const { return *model_; }

 private:
  std::shared_ptr<const model::ForecastModel> model_;
};

// Loads a model file into a predictor.
std::unique_ptr<LearnedPredictor> LoadLearnedPredictor(const std::string& path);

}  // namespace gazecast
