#include "gazecast/predict/learned_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/model/features.hpp"
#include "gazecast/model/model_file.hpp"

namespace gazecast {

using namespace model;

namespace {

// Softmax probability of the chosen index, for reporting.
double Probability(const Mat<float>& logits, int index) {
  const float top = logits.maxCoeff();
  return 1.0 / (logits.array() - top).exp().sum() * std::exp(logits(0, index) - top);
}

bool Same(const Mat<float>& a, const Mat<float>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

}  // namespace

const NetworkOutput* NetworkMemory::Reuse(const NetworkInput& in) {
  if (!has_ || !Same(pose_, in.pose_features) || !Same(gaze_, in.gaze_features) ||
      !Same(objects_, in.object_features))
    return nullptr;
  ++reused_;
  return &output_;
}

int NetworkMemory::ReusePrefix(const Mat<float>& objects, const std::vector<int>& codes,
                               const Mat<float>& gaze, DecodeState<float>* state, Mat<float>* logits) {
  const int kept = static_cast<int>(prefix_codes_.size());
  if (!has_prefix_ || kept > static_cast<int>(codes.size()) || kept > gaze.rows() ||
      !Same(prefix_objects_, objects) ||
      !std::equal(prefix_codes_.begin(), prefix_codes_.end(), codes.begin()) ||
      prefix_gaze_ != gaze.topRows(kept))
    return -1;
  *state = prefix_state_;
  *logits = prefix_logits_;
  prefix_tokens_reused_ += static_cast<uint64_t>(kept);
  return kept;
}

void NetworkMemory::KeepPrefix(const Mat<float>& objects, const std::vector<int>& codes,
                               const Mat<float>& gaze, const DecodeState<float>& state,
                               const Mat<float>& logits) {
  prefix_objects_ = objects;
  prefix_codes_ = codes;
  prefix_gaze_ = gaze.topRows(static_cast<Eigen::Index>(codes.size()));
  prefix_state_ = state;
  prefix_logits_ = logits;
  has_prefix_ = true;
}

void NetworkMemory::Keep(const NetworkInput& in, const NetworkOutput& out) {
  pose_ = in.pose_features;
  gaze_ = in.gaze_features;
  objects_ = in.object_features;
  output_ = out;
  has_ = true;
  ++computed_;
}

LearnedPredictor::LearnedPredictor(std::shared_ptr<const ForecastModel> model) : model_(std::move(model)) {
  if (!model_ || !model_->vqvae || !model_->generator)
    throw std::invalid_argument("learned predictor: no model");
}

std::string LearnedPredictor::Variant() const {
  return ToString(model_->generator_config.fusion);
}

NetworkInput LearnedPredictor::Tokenise(const PredictorInput& input) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("learned predictor needs at least " + std::to_string(MinInputFrames()) +
                                " input frames, got " + std::to_string(n));
  const ForecastModel& m = *model_;
  NetworkInput in;
  in.window = MakeCanonicalWindow(input.frames, input.objects);
  in.codes_in = std::min(n / kFramesPerCode, m.MaxInputCodes());
  in.begin = (n / kFramesPerCode - in.codes_in) * kFramesPerCode;
  in.pose_features = PoseFeatures(m.normalizer, in.window, in.begin, in.codes_in * kFramesPerCode);
  in.gaze_features = GazeFeatures(m.normalizer, in.window, in.begin, in.codes_in);
  in.object_features = ObjectFeatures(m.normalizer, in.window);
  return in;
}

NetworkOutput LearnedPredictor::RunNetworks(const NetworkInput& in, NetworkMemory* memory) const {
  const ForecastModel& m = *model_;
  const Mat<float>& gaze = in.gaze_features;
  NetworkOutput out;
  CodeForecast& codes = out.codes;
  codes.input_codes = m.vqvae->Encode(in.pose_features);
  const Generator<float>& gen = *m.generator;
  Mat<float> logits;
  DecodeState<float> state;
  const int read =
      memory ? memory->ReusePrefix(in.object_features, codes.input_codes, gaze, &state, &logits) : -1;
  if (read < 0) {
    state = gen.Begin(in.object_features, &logits);
    logits = gen.Extend(codes.input_codes, gaze, &state);
  } else if (read < in.codes_in) {
    logits = gen.Extend(std::vector<int>(codes.input_codes.begin() + read, codes.input_codes.end()),
                        gaze.bottomRows(in.codes_in - read), &state);
  }
  if (memory) memory->KeepPrefix(in.object_features, codes.input_codes, gaze, state, logits);
  Mat<float> held(1, kGazeFeatureDims);
  for (int f = 0; f < kFramesPerCode; ++f)
    held.block<1, kGazeFrameDims>(0, kGazeFrameDims * f) =
        gaze.block<1, kGazeFrameDims>(in.codes_in - 1, kGazeFeatureDims - kGazeFrameDims);
  const int horizon_codes = (m.max_horizon_frames + kFramesPerCode - 1) / kFramesPerCode;
  for (int k = 0; k < horizon_codes; ++k) {
    Eigen::Index best;
    logits.row(0).maxCoeff(&best);
    if (best == gen.end_token()) {
      codes.ended = true;
      codes.end_probability = Probability(logits, static_cast<int>(best));
      break;
    }
    codes.predicted_codes.push_back(static_cast<int>(best));
    if (k + 1 < horizon_codes) logits = gen.Step(static_cast<int>(best), held, &state);
  }
  std::vector<int> all = codes.input_codes;
  all.insert(all.end(), codes.predicted_codes.begin(), codes.predicted_codes.end());
  out.decoded = m.normalizer.Denormalise(m.vqvae->Decode(all));
  return out;
}

LearnedForecast LearnedPredictor::Run(const PredictorInput& input, ForecastMemory* memory) const {
  const ForecastModel& m = *model_;
  NetworkInput in = Tokenise(input);
  const int n = static_cast<int>(input.frames.size()), begin = in.begin, codes_in = in.codes_in;
  LearnedForecast out;
  auto* kept = dynamic_cast<NetworkMemory*>(memory);
  if (const NetworkOutput* same = kept ? kept->Reuse(in) : nullptr) {
    out.codes = same->codes;
    out.decoded = same->decoded;
  } else {
    NetworkOutput networks = RunNetworks(in, kept);
    if (kept) kept->Keep(in, networks);
    out.codes = std::move(networks.codes);
    out.decoded = std::move(networks.decoded);
  }
  const Eigen::MatrixXd& decoded = out.decoded;
  out.window = std::move(in.window);
  const CanonicalWindow& w = out.window;
  double recon = 0;
  int hands = 0;
  for (int r = 0; r < codes_in * kFramesPerCode; ++r)
    for (Side side : {Side::kLeft, Side::kRight})
      if (w.tracked(begin + r, static_cast<int>(side)) > 0) {
        recon += (PalmPosition(decoded.row(r).transpose(), side) -
                  PalmPosition(w.poses.row(begin + r).transpose(), side))
                     .norm();
        ++hands;
      }
  out.input_reconstruction_error = hands > 0 ? recon / hands : 0.0;

  Forecast& forecast = out.forecast;
  forecast.moving_hand = MovingHand(input.frames);
  const int first = n - begin;  // the first decoded row after the newest input frame
  const int count = std::min(static_cast<int>(decoded.rows()) - first, m.max_horizon_frames);
  for (int k = 0; k < count; ++k)
    forecast.frames.push_back(w.frame.ToWorld(Pose(decoded.row(first + k).transpose())));
  if (forecast.frames.empty()) forecast.frames.push_back(input.frames.back().joints);  // End at once: here
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = static_cast<double>(forecast.frames.size()) / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
  return out;
}

double LearnedPredictor::Flops(int input_codes, int predicted_codes) const {
  const ForecastModel& m = *model_;
  double flops = m.vqvae->EncodeFlops(input_codes * kFramesPerCode) +
                 m.vqvae->DecodeFlops(input_codes + predicted_codes);
  for (int p = 0; p <= input_codes + predicted_codes; ++p) flops += m.generator->TokenFlops(p);
  return flops;
}

std::unique_ptr<LearnedPredictor> LoadLearnedPredictor(const std::string& path) {
  return std::make_unique<LearnedPredictor>(
      std::shared_ptr<const ForecastModel>(LoadModelForInference(path)));
}

}  // namespace gazecast
