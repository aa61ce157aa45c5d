// The forecast the server publishes: the learned model where it has earned trust, the simple rules where it
// has not. Six forecasts are made for every input (model/serving.hpp names them): constant velocity; the
// minimum-jerk reach to the gazed object's centre, timed by its distance; the reach to where a palm rests on
// that object (the fitted grasp offsets), timed by the motion observed (a rule too: no network in it); the
// reach to where the goal network puts the palm; a minimum-jerk reach of each hand from where it is, at its
// velocity, to where the learned forecast ends it, timed by the learned forecast; and the learned forecast
// itself. Every reach among them starts at the palm's velocity at the newest frame
// (StartVelocity::kFittedAtNewest), not at the baseline's 4-frame mean. They are blended frame by frame
// (each held at its end)
// with convex weights that move from near to far frames, fitted on validation trials for the forecast's
// cell: its input length, whether the learned forecast ends at the gazed object, whether its input is
// out of distribution (the VQ-VAE reconstructs it worse than the fitted threshold) and whether the grasp
// offsets know the gazed object's label.
// The named target is the object nearest the blended end palm; its probability is calibrated.
#pragma once

#include <array>
#include <memory>

#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/learned_predictor.hpp"
#include "gazecast/predict/min_jerk_reach.hpp"

namespace gazecast {

// The forecasts of one input and what decides their blend.
struct ServedParts {
  std::array<Forecast, model::kComponents> forecasts;
  model::GazeAgreement agreement = model::GazeAgreement::kNoGaze;
  int gazed_object_id = -1;
  bool out_of_distribution = false;
  bool gazed_label_known = false;         // the grasp offsets hold the gazed object's label
  double input_reconstruction_error = 0;  // m
  int input_frames = 0;
};

// Frame k of the blend is the sum of each forecast's frame k (a forecast past its end holds its last frame)
// weighted by the schedule's weights of frame k; it runs as long as the longest forecast with a far weight,
// its time to contact the mean of their lengths by those weights.
Forecast Blend(const ServedParts& parts, const model::BlendSchedule& schedule,
               const std::vector<SceneObject>& objects, double frame_rate);
// Blend into `out`, whose frames keep their capacity.
void BlendInto(const ServedParts& parts, const model::BlendSchedule& schedule,
               const std::vector<SceneObject>& objects, double frame_rate, Forecast* out);

class ServedPredictor : public Predictor {
 public:
  explicit ServedPredictor(std::shared_ptr<const model::ForecastModel> model);
  // With the timed reach's grasp offsets given, not the model's (for the serving fit, which fits them first).
  ServedPredictor(std::shared_ptr<const model::ForecastModel> model, const GraspOffsets& grasp);

  Forecast Predict(const PredictorInput& input) const override { return PredictReusing(input, nullptr); }
  Forecast PredictReusing(const PredictorInput& input, ForecastMemory* memory) const override;
  void PredictInto(const PredictorInput& input, ForecastMemory* memory, Forecast* out) const override;
  std::unique_ptr<ForecastMemory> NewMemory() const override { return learned_.NewMemory(); }
  // The learned forecasts' decoding steps taken together (LearnedPredictor::RunEach); a lone request is
  // PredictReusing's, which is that to the bit once the model is frozen.
  void PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const override;
  std::string ModelId() const override { return learned_.ModelId(); }
  std::string Variant() const override { return "served-" + learned_.Variant(); }
  int MinInputFrames() const override { return learned_.MinInputFrames(); }
  int MaxHorizonFrames() const override { return learned_.MaxHorizonFrames(); }
  const OnsetConfig* TrainedOnset() const override { return learned_.TrainedOnset(); }

  ServedParts Parts(const PredictorInput& input, ForecastMemory* memory = nullptr) const;
  Forecast TimedReach(const PredictorInput& input) const { return timed_reach_.Predict(input); }
  const GraspOffsets& Grasp() const { return timed_reach_.Grasp(); }
  const model::ForecastModel& Model() const { return learned_.Model(); }

 private:
  // Every field of `parts` made anew. The rule forecasts' frames keep their capacity; the learned forecast
  // is swapped in.
  void PartsInto(const PredictorInput& input, LearnedForecast&& learned, ServedParts* parts) const;
  // The blend, calibrated, into `out`.
  void ServeInto(const PredictorInput& input, const ServedParts& parts, Forecast* out) const;

  LearnedPredictor learned_;
  ConstantVelocityPredictor constant_velocity_;
  MinJerkReachPredictor gaze_reach_;
  MinJerkReachPredictor timed_reach_;  // timed by the motion observed
};

}  // namespace gazecast
