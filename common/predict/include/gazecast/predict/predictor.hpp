// What the prediction server asks of a forecasting model, learned or baseline.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gazecast/core/forecast.hpp"
#include "gazecast/core/function_ref.hpp"
#include "gazecast/core/reach_tracker.hpp"

namespace gazecast {

// What a predictor keeps of one device's forecasts for the next one of the same device. Created by
// Predictor::NewMemory, owned by the caller, used by one forecast at a time.
class ForecastMemory {
 public:
  virtual ~ForecastMemory() = default;
};

// One of several forecasts asked for at once: an input and its device's memory (or null).
struct ForecastRequest {
  const PredictorInput* input = nullptr;
  ForecastMemory* memory = nullptr;
};

// Its forecast, or why there is none (`error` empty: there is one).
struct ForecastResult {
  Forecast forecast;
  std::string error;
};

class Predictor {
 public:
  virtual ~Predictor() = default;
  // Needs at least MinInputFrames() frames; throws std::invalid_argument otherwise.
  virtual Forecast Predict(const PredictorInput& input) const = 0;
  // The forecast Predict(input) makes, reusing what `memory` (from NewMemory, or null) holds of the
  // device's previous forecast and keeping there what the next one may reuse.
  virtual Forecast PredictReusing(const PredictorInput& input, ForecastMemory* /*memory*/) const {
    return Predict(input);
  }
  // PredictReusing into `out`, whose frames a predictor may fill without reallocating them.
  virtual void PredictInto(const PredictorInput& input, ForecastMemory* memory, Forecast* out) const {
    *out = PredictReusing(input, memory);
  }
  virtual std::unique_ptr<ForecastMemory> NewMemory() const { return nullptr; }
  // PredictReusing for each request, each result what it alone would give (an input it throws for gets
  // the error), to `sink` once, as soon as it is ready; a predictor may share work between them. The
  // memories must be distinct. The result is the predictor's, the sink's to read or take from during its
  // call; what the sink leaves in it keeps its storage for the next.
  using ResultSink = FunctionRef<void(size_t index, ForecastResult& result)>;
  virtual void PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const;
  virtual std::string ModelId() const = 0;  // names the model, e.g. "constant-velocity" or a file's id
  virtual std::string Variant() const = 0;  // fusion variant ("linear", "conv", "sum", "none") or "baseline"
  virtual int MinInputFrames() const { return 2; }
  // The least input frames at `frame_rate` (NativeRatePredictor: fewer at the model's rate otherwise).
  virtual int MinInputFramesAt(double /*frame_rate*/) const { return MinInputFrames(); }
  virtual int MaxHorizonFrames() const = 0;
  // The reach tracker settings whose windows a learned predictor was trained on (none for the rules).
  virtual const OnsetConfig* TrainedOnset() const { return nullptr; }
};

// The object nearest the moving hand's end palm, with a probability from the distances (softmax of
// -distance / scale). Shared by every predictor so that they decide targets alike.
void ChooseTarget(const std::vector<SceneObject>& objects, Forecast* forecast, double scale = 0.05);

// The hand that moved more over the input frames (palm path length).
Side MovingHand(const std::vector<Frame>& frames);

}  // namespace gazecast
