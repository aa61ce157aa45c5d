#include "gazecast/predict/learned_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/model/model_file.hpp"

namespace gazecast {

using namespace model;

namespace {

// Softmax probability of the chosen index, for reporting.
double Probability(const Mat<float>& logits, int index) {
  const float top = logits.maxCoeff();
  return 1.0 / (logits.array() - top).exp().sum() * std::exp(logits(0, index) - top);
}

}  // namespace

LearnedPredictor::LearnedPredictor(std::shared_ptr<const ForecastModel> model) : model_(std::move(model)) {
  if (!model_ || !model_->vqvae || !model_->generator)
    throw std::invalid_argument("learned predictor: no model");
}

std::string LearnedPredictor::Variant() const {
  return ToString(model_->generator_config.fusion);
}

CodeForecast LearnedPredictor::PredictCodes(const PredictorInput& input) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("learned predictor needs at least " + std::to_string(MinInputFrames()) +
                                " input frames, got " + std::to_string(n));
  const ForecastModel& m = *model_;
  const int codes_in = std::min(n / kFramesPerCode, m.MaxInputCodes());
  const int used = codes_in * kFramesPerCode;
  const FrameArrays arrays = PrepareFrames(input.frames);
  const Mat<float> poses = m.normalizer.Poses(arrays.poses.bottomRows(used));
  const Eigen::MatrixXf gaze = GazeFeatures(m.normalizer.Points(arrays.gaze.bottomRows(used)));
  const Mat<float> objects = m.normalizer.Points(ObjectKeypoints(input.objects));

  CodeForecast out;
  out.input_codes = m.vqvae->Encode(poses);
  const Generator<float>& gen = *m.generator;
  Mat<float> logits;
  DecodeState<float> state = gen.Begin(objects, &logits);
  for (int t = 0; t < codes_in; ++t) logits = gen.Step(out.input_codes[t], gaze.row(t), &state);
  Mat<float> held(1, kGazeFeatureDims);
  for (int f = 0; f < kFramesPerCode; ++f)
    held.block<1, 3>(0, 3 * f) = gaze.block<1, 3>(codes_in - 1, kGazeFeatureDims - 3);
  const int horizon_codes = (m.max_horizon_frames + kFramesPerCode - 1) / kFramesPerCode;
  for (int k = 0; k < horizon_codes; ++k) {
    Eigen::Index best;
    logits.row(0).maxCoeff(&best);
    if (best == gen.end_token()) {
      out.ended = true;
      out.end_probability = Probability(logits, static_cast<int>(best));
      break;
    }
    out.predicted_codes.push_back(static_cast<int>(best));
    if (k + 1 < horizon_codes) logits = gen.Step(static_cast<int>(best), held, &state);
  }
  return out;
}

Forecast LearnedPredictor::Predict(const PredictorInput& input) const {
  const CodeForecast codes = PredictCodes(input);
  const ForecastModel& m = *model_;
  std::vector<int> all = codes.input_codes;
  all.insert(all.end(), codes.predicted_codes.begin(), codes.predicted_codes.end());
  const Eigen::MatrixXd frames = m.normalizer.Denormalise(m.vqvae->Decode(all));
  const int first = static_cast<int>(codes.input_codes.size()) * kFramesPerCode;
  const int count = std::min(static_cast<int>(frames.rows()) - first, m.max_horizon_frames);

  Forecast forecast;
  forecast.moving_hand = MovingHand(input.frames);
  for (int k = 0; k < count; ++k) forecast.frames.push_back(frames.row(first + k).transpose());
  if (forecast.frames.empty()) forecast.frames.push_back(input.frames.back().joints);  // End at once: here
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = static_cast<double>(forecast.frames.size()) / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
  return forecast;
}

double LearnedPredictor::Flops(int input_codes, int predicted_codes) const {
  const ForecastModel& m = *model_;
  double flops = m.vqvae->EncodeFlops(input_codes * kFramesPerCode) +
                 m.vqvae->DecodeFlops(input_codes + predicted_codes);
  for (int p = 0; p <= input_codes + predicted_codes; ++p) flops += m.generator->TokenFlops(p);
  return flops;
}

std::unique_ptr<LearnedPredictor> LoadLearnedPredictor(const std::string& path) {
  return std::make_unique<LearnedPredictor>(std::shared_ptr<const ForecastModel>(LoadModel(path)));
}

}  // namespace gazecast
