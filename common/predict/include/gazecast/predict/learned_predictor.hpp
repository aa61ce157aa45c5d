// The learned forecaster behind gazecast::Predictor, the paper's model: the input window is tokenised by
// the model's input pipeline (model/features.hpp: canonical frame, masks; codes from the window's first
// frame, at most MaxInputCodes of the newest), the transformer continues the code sequence by argmax with a
// key/value cache (future tokens hold the last observed gaze) until End or the horizon, and the decoder turns
// all codes back into frames, mapped back to the world; the forecast is the frames after the input.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gazecast/core/function_ref.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/model/scratch.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast {

struct CodeForecast {
  std::vector<int> input_codes, predicted_codes;
  bool ended = false;  // End was predicted before the horizon
  double end_probability = 0;

  // As a new one, the lists keeping their capacity.
  void Clear() {
    input_codes.clear();
    predicted_codes.clear();
    ended = false;
    end_probability = 0;
  }
};

// What the networks are fed for one forecast: the model's input pipeline applied to a PredictorInput.
struct NetworkInput {
  model::CanonicalWindow window;
  int begin = 0;     // the window row of the first encoded frame
  int codes_in = 0;  // input codes: the newest whole codes of the window, at most MaxInputCodes
  // Kept rows, whose storage stays as the window grows: use their Output().
  model::KeptRows<float> pose_features;  // codes_in × 4 rows from `begin`, the encoder's input
  model::KeptRows<float> gaze_features;  // one row per input code
  model::Mat<float> object_features;     // one row per object
};

// What the networks make of it: the codes and every decoded frame from the window's row `begin`
// (canonical coordinates).
struct NetworkOutput {
  CodeForecast codes;
  model::KeptRows<double> decoded;  // its `rows` rows of `values`
};

// One device's network results kept for its next forecast. An input that feeds the networks exactly what
// the previous one fed them (no new whole code observed since, the same canonical frame and objects) reuses
// their whole output. Otherwise, when the objects and the first codes and gaze rows are the ones of the
// previous input (a code was added), the transformer continues from its state after those tokens instead
// of reading them again, and the encoder reads only the frames after those the previous input shared with
// it. Either way the output is what running the networks afresh computes, to the bit.
class NetworkMemory : public ForecastMemory {
 public:
  // The kept output if `in` feeds the networks what the kept input did (counted as reused), else null.
  const NetworkOutput* Reuse(const NetworkInput& in);
  // Keeps `out`, and the features of `in`, which it takes: `in` holds others after. Counted as computed.
  const NetworkOutput& Keep(NetworkInput* in, NetworkOutput&& out);

  // How many leading tokens of (objects, codes, gaze) the kept transformer state has read, if they are the
  // leading tokens of this input (at most codes.size()), else -1. `state` takes the state Recycle kept,
  // for its buffers; if the tokens are this input's, it and `logits` become the kept state.
  int ReusePrefix(const model::Mat<float>& objects, const std::vector<int>& codes,
                  const model::RowsRef<float>& gaze, model::DecodeState<float>* state,
                  model::Mat<float>* logits);
  void KeepPrefix(const model::Mat<float>& objects, const std::vector<int>& codes,
                  const model::RowsRef<float>& gaze, const model::DecodeState<float>& state,
                  const model::Mat<float>& logits);
  // A finished decoding's state, whose buffers and caches ReusePrefix fills next time instead of new ones.
  void Recycle(model::DecodeState<float>&& state) { spare_state_ = std::move(state); }
  // The output Keep replaced, for the next decoding to fill: its code lists keep their capacity.
  NetworkOutput TakeSpareOutput() { return std::move(spare_output_); }

  // The codes of these encoder input rows (VqVae::Encode) into `codes`, with a frozen model from the
  // encoder's trace of the last rows encoded here: only the rows after their common leading ones are
  // encoded again.
  void Encode(const model::VqVae<float>& vqvae, const model::RowsRef<float>& pose_features,
              std::vector<int>* codes);

  uint64_t Reused() const { return reused_; }
  uint64_t Computed() const { return computed_; }
  uint64_t PrefixTokensReused() const { return prefix_tokens_reused_; }
  uint64_t EncodedFramesReused() const { return encoded_frames_reused_; }  // input rows not encoded again

 private:
  bool has_ = false;
  model::KeptRows<float> pose_, gaze_;
  model::Mat<float> objects_;
  NetworkOutput output_, spare_output_;
  bool has_prefix_ = false;
  model::Mat<float> prefix_objects_, prefix_logits_;
  model::KeptRows<float> prefix_gaze_;  // one row per prefix code
  std::vector<int> prefix_codes_;
  model::DecodeState<float> prefix_state_, spare_state_;
  model::KeptRows<float> encoded_pose_;
  model::EncoderTrace<float> encoder_trace_;
  uint64_t reused_ = 0, computed_ = 0, prefix_tokens_reused_ = 0, encoded_frames_reused_ = 0;
};

// Everything one learned forecast produces.
struct LearnedForecast {
  Forecast forecast;
  CodeForecast codes;
  model::CanonicalWindow window;  // the input as the networks saw it
  // Mean palm distance between the input frames and the model's decoding of them (m, tracked hands only):
  // how well the model's view reproduces what was seen; large for inputs unlike its training data.
  double input_reconstruction_error = 0;
};

// One of RunEach's results: the learned forecast, or why there is none (`error` empty: there is one).
struct LearnedResult {
  LearnedForecast learned;
  std::string error;
};

class LearnedPredictor : public Predictor {
 public:
  explicit LearnedPredictor(std::shared_ptr<const model::ForecastModel> model);

  Forecast Predict(const PredictorInput& input) const override { return Run(input).forecast; }
  Forecast PredictReusing(const PredictorInput& input, ForecastMemory* memory) const override {
    return Run(input, memory).forecast;
  }
  std::unique_ptr<ForecastMemory> NewMemory() const override { return std::make_unique<NetworkMemory>(); }
  void PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const override;
  std::string ModelId() const override { return model_->id; }
  std::string Variant() const override;
  int MinInputFrames() const override { return model::kFramesPerCode; }
  int MaxHorizonFrames() const override { return model_->max_horizon_frames; }
  const OnsetConfig* TrainedOnset() const override { return &model_->onset; }

  // Run is Tokenise, RunNetworks (encoder, transformer, decoder) unless `memory` (a NetworkMemory, or
  // null) holds their output for this input, then the forecast in world coordinates.
  NetworkInput Tokenise(const PredictorInput& input) const;
  // Tokenise into `in`, whose features keep their storage where their sizes stay.
  void TokeniseInto(const PredictorInput& input, NetworkInput* in) const;
  NetworkOutput RunNetworks(const NetworkInput& in, NetworkMemory* memory = nullptr) const;
  LearnedForecast Run(const PredictorInput& input, ForecastMemory* memory = nullptr) const;
  // Run into `out`, whose frames and codes keep their capacity.
  void RunInto(const PredictorInput& input, ForecastMemory* memory, LearnedForecast* out) const;
  // RunNetworks for several inputs, their transformer decoding steps taken together (Generator::StepEach);
  // `done(index, output)` as each decoding ends, the output RunNetworks gives, to the bit. The memories (or
  // nulls) must be distinct.
  void RunNetworksEach(const std::vector<const NetworkInput*>& ins,
                       const std::vector<NetworkMemory*>& memories,
                       FunctionRef<void(size_t, NetworkOutput)> done) const;
  // Run for each request through RunNetworksEach, each result to `sink` as soon as it is ready; an input Run
  // throws for gets the error instead. The result is RunEach's, the sink's to read or take from during its
  // call; what the sink leaves in it keeps its storage for the thread's next RunEach.
  using LearnedSink = FunctionRef<void(size_t index, LearnedResult& result)>;
  void RunEach(const std::vector<ForecastRequest>& requests, LearnedSink sink) const;
  // FLOPs of one forecast with `input_codes` observed and `predicted_codes` generated.
  double Flops(int input_codes, int predicted_codes) const;
  const model::ForecastModel& Model() const { return *model_; }
  // Hands a forecast's window back when it is no longer read: a later Tokenise of the thread makes its
  // window into it, keeping its storage (model::MakeCanonicalWindowInto).
  static void Recycle(model::CanonicalWindow&& window);

 private:
  // The forecast in world coordinates from what the networks made of the input, into `out`; takes the
  // input's window.
  void Assemble(const PredictorInput& input, NetworkInput&& in, const NetworkOutput& networks,
                LearnedForecast* out) const;

  std::shared_ptr<const model::ForecastModel> model_;
};

// Loads a model file into a predictor.
std::unique_ptr<LearnedPredictor> LoadLearnedPredictor(const std::string& path);

}  // namespace gazecast
