#include "gazecast/predict/learned_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "gazecast/core/nested_scratch.hpp"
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

// How many requests of a batch keep their storage (input, result, decoding, window) for the thread's next
// batch. Each holds about 0.2 MB; a larger batch's other requests allocate theirs each time, so that a
// thread's memory does not stay at the largest batch it once had (the soak's RSS check: 8 kept gave
// +4.4 % after warm-up, 2 gave +3.6 and +4.0 %, 46871dd +3.2 %).
constexpr size_t kKeptRequests = 2;

// Windows handed back by Recycle, for the thread's next Tokenise calls.
constexpr size_t kMaxSpareWindows = kKeptRequests;
std::vector<CanonicalWindow>& SpareWindows() {
  thread_local std::vector<CanonicalWindow> spares;
  return spares;
}

bool Same(const RowsRef<float>& a, const RowsRef<float>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

}  // namespace

const NetworkOutput* NetworkMemory::Reuse(const NetworkInput& in) {
  if (!has_ || !Same(pose_.Output(), in.pose_features.Output()) ||
      !Same(gaze_.Output(), in.gaze_features.Output()) || !Same(objects_, in.object_features))
    return nullptr;
  ++reused_;
  return &output_;
}

int NetworkMemory::ReusePrefix(const Mat<float>& objects, const std::vector<int>& codes,
                               const RowsRef<float>& gaze, DecodeState<float>* state, Mat<float>* logits) {
  *state = std::move(spare_state_);
  const int kept = static_cast<int>(prefix_codes_.size());
  if (!has_prefix_ || kept > static_cast<int>(codes.size()) || kept > gaze.rows() ||
      !Same(prefix_objects_, objects) ||
      !std::equal(prefix_codes_.begin(), prefix_codes_.end(), codes.begin()) ||
      prefix_gaze_.Output() != gaze.topRows(kept))
    return -1;
  state->RestoreFrom(prefix_state_);
  *logits = prefix_logits_;
  prefix_tokens_reused_ += static_cast<uint64_t>(kept);
  return kept;
}

void NetworkMemory::KeepPrefix(const Mat<float>& objects, const std::vector<int>& codes,
                               const RowsRef<float>& gaze, const DecodeState<float>& state,
                               const Mat<float>& logits) {
  has_prefix_ = false;  // until the prefix is all of this one's (a copy may throw half way)
  prefix_objects_ = objects;
  prefix_codes_ = codes;
  prefix_gaze_.Assign(gaze.topRows(static_cast<Eigen::Index>(codes.size())));
  prefix_state_.RestoreFrom(state);
  prefix_logits_ = logits;
  has_prefix_ = true;
}

void NetworkMemory::Encode(const VqVae<float>& vqvae, const RowsRef<float>& pose_features,
                           std::vector<int>* codes) {
  if (!vqvae.arena().Frozen()) {  // Eigen computes no row alone
    *codes = vqvae.Encode(pose_features);
    return;
  }
  const int cols = static_cast<int>(pose_features.cols());
  const int rows = std::min(encoded_pose_.RowsOf(cols), static_cast<int>(pose_features.rows()));
  int unchanged = 0;
  while (unchanged < rows && encoded_pose_.values.row(unchanged) == pose_features.row(unchanged)) ++unchanged;
  encoded_pose_.rows = 0;  // until the trace is all of this input's (an exception may stop it half way)
  vqvae.EncodeFrom(pose_features, unchanged, &encoder_trace_, codes);
  encoded_pose_.Assign(pose_features);
  encoded_frames_reused_ += static_cast<uint64_t>(unchanged);
}

const NetworkOutput& NetworkMemory::Keep(NetworkInput* in, NetworkOutput&& out) {
  std::swap(pose_, in->pose_features);
  std::swap(gaze_, in->gaze_features);
  objects_.swap(in->object_features);
  spare_output_ = std::move(output_);
  output_ = std::move(out);
  has_ = true;
  ++computed_;
  return output_;
}

LearnedPredictor::LearnedPredictor(std::shared_ptr<const ForecastModel> model) : model_(std::move(model)) {
  if (!model_ || !model_->vqvae || !model_->generator)
    throw std::invalid_argument("learned predictor: no model");
}

std::string LearnedPredictor::Variant() const {
  return ToString(model_->generator_config.fusion);
}

NetworkInput LearnedPredictor::Tokenise(const PredictorInput& input) const {
  NetworkInput in;
  TokeniseInto(input, &in);
  return in;
}

void LearnedPredictor::TokeniseInto(const PredictorInput& input, NetworkInput* in) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("learned predictor needs at least " + std::to_string(MinInputFrames()) +
                                " input frames, got " + std::to_string(n));
  const ForecastModel& m = *model_;
  if (std::vector<CanonicalWindow>& spares = SpareWindows(); !spares.empty()) {
    in->window = std::move(spares.back());
    spares.pop_back();
  }
  MakeCanonicalWindowInto(input.frames, input.objects, &in->window);
  in->codes_in = std::min(n / kFramesPerCode, m.MaxInputCodes());
  in->begin = (n / kFramesPerCode - in->codes_in) * kFramesPerCode;
  PoseFeaturesInto(m.normalizer, in->window, in->begin, in->codes_in * kFramesPerCode, &in->pose_features);
  GazeFeaturesInto(m.normalizer, in->window, in->begin, in->codes_in, &in->gaze_features);
  ObjectFeaturesInto(m.normalizer, in->window, &in->object_features);
}

namespace {

int HorizonCodes(const ForecastModel& m) {
  return (m.max_horizon_frames + kFramesPerCode - 1) / kFramesPerCode;
}

// One forecast's networks under way: the encoder has run and the transformer has read the input.
struct Decoding {
  NetworkMemory* memory = nullptr;  // the device's, or null
  NetworkOutput out;
  DecodeState<float> state;
  Mat<float> logits;  // of the next token
  Mat<float> held;    // the gaze row every future token holds: the newest observed frame's
};

// Starts `d` anew; with a memory, its output is the memory's spare, whose code lists keep their capacity.
void StartDecoding(const ForecastModel& m, const NetworkInput& in, NetworkMemory* memory,
                   Decoding* decoding) {
  const ConstMatMap<float> gaze = in.gaze_features.Output();
  Decoding& d = *decoding;
  d.memory = memory;
  d.out = memory ? memory->TakeSpareOutput() : NetworkOutput{};
  d.out.codes.Clear();
  std::vector<int>& input_codes = d.out.codes.input_codes;
  if (memory) {
    input_codes.reserve(static_cast<size_t>(m.MaxInputCodes()));
    memory->Encode(*m.vqvae, in.pose_features.Output(), &input_codes);
  } else {
    input_codes = m.vqvae->Encode(in.pose_features.Output());
  }
  const Generator<float>& gen = *m.generator;
  const int read =
      memory ? memory->ReusePrefix(in.object_features, input_codes, gaze, &d.state, &d.logits) : -1;
  if (read < 0) {
    gen.BeginInto(in.object_features, input_codes, gaze, &d.state, &d.logits);
  } else if (read < in.codes_in) {
    thread_local std::vector<int> unread;  // the codes not yet read; held only in this call
    unread.assign(input_codes.begin() + read, input_codes.end());
    d.logits = gen.Extend(unread, gaze.bottomRows(in.codes_in - read), &d.state);
  }
  if (memory) memory->KeepPrefix(in.object_features, input_codes, gaze, d.state, d.logits);
  d.out.codes.predicted_codes.reserve(static_cast<size_t>(HorizonCodes(m)));
  d.held.resize(1, kGazeFeatureDims);
  for (int f = 0; f < kFramesPerCode; ++f)
    d.held.block<1, kGazeFrameDims>(0, kGazeFrameDims * f) =
        gaze.block<1, kGazeFrameDims>(in.codes_in - 1, kGazeFeatureDims - kGazeFrameDims);
}

// Takes the argmax of the logits as the next code, or End; true if a step must give the one after.
bool ChooseNext(const ForecastModel& m, Decoding* d) {
  CodeForecast& codes = d->out.codes;
  Eigen::Index best;
  d->logits.row(0).maxCoeff(&best);
  if (best == m.generator->end_token()) {
    codes.ended = true;
    codes.end_probability = Probability(d->logits, static_cast<int>(best));
    return false;
  }
  codes.predicted_codes.push_back(static_cast<int>(best));
  return static_cast<int>(codes.predicted_codes.size()) < HorizonCodes(m);
}

NetworkOutput FinishDecoding(const ForecastModel& m, Decoding* d) {
  thread_local std::vector<int> all;  // read only in this call; its capacity is kept for the next
  all = d->out.codes.input_codes;
  all.insert(all.end(), d->out.codes.predicted_codes.begin(), d->out.codes.predicted_codes.end());
  thread_local KeptRows<float> normalised;  // read only in this call
  m.vqvae->DecodeInto(all, &normalised);
  m.normalizer.DenormaliseInto(normalised.Output(), &d->out.decoded);
  if (d->memory) d->memory->Recycle(std::move(d->state));
  return std::move(d->out);
}

}  // namespace

NetworkOutput LearnedPredictor::RunNetworks(const NetworkInput& in, NetworkMemory* memory) const {
  thread_local Decoding d;  // read only in this call; its matrices keep their storage for the next
  StartDecoding(*model_, in, memory, &d);
  while (ChooseNext(*model_, &d))
    d.logits = model_->generator->Step(d.out.codes.predicted_codes.back(), d.held, &d.state);
  return FinishDecoding(*model_, &d);
}

namespace {

// RunNetworksEach's decodings, kept with their buffers for the thread's next call.
struct DecodingsOfOneCall {
  std::vector<Decoding> decodings;
  std::vector<size_t> open;  // the decodings a step must continue; the others are finished at once
};

}  // namespace

void LearnedPredictor::RunNetworksEach(const std::vector<const NetworkInput*>& ins,
                                       const std::vector<NetworkMemory*>& memories,
                                       FunctionRef<void(size_t, NetworkOutput)> done) const {
  const NestedScratch<DecodingsOfOneCall> call;
  std::vector<Decoding>& decodings = call->decodings;
  if (decodings.size() < ins.size()) decodings.resize(ins.size());
  for (size_t i = 0; i < ins.size(); ++i) StartDecoding(*model_, *ins[i], memories[i], &decodings[i]);
  std::vector<size_t>& open = call->open;
  open.clear();
  for (size_t i = 0; i < ins.size(); ++i) {
    if (ChooseNext(*model_, &decodings[i]))
      open.push_back(i);
    else
      done(i, FinishDecoding(*model_, &decodings[i]));
  }
  while (!open.empty()) {
    // A step's inputs, read only until its logits are; `done` may take steps of its own on this thread.
    thread_local std::vector<int> codes;
    thread_local std::vector<DecodeState<float>*> states;
    thread_local KeptRows<float> held;  // grows only, as the step's buffers, while decodings end one by one
    codes.clear();
    states.clear();
    Eigen::Map<Mat<float>> held_rows =
        Shaped(&held, static_cast<Eigen::Index>(open.size()), kGazeFeatureDims);
    for (size_t row = 0; row < open.size(); ++row) {
      Decoding& d = decodings[open[row]];
      codes.push_back(d.out.codes.predicted_codes.back());
      states.push_back(&d.state);
      held_rows.row(static_cast<Eigen::Index>(row)) = d.held;
    }
    const ConstMatMap<float> logits = model_->generator->StepEach(codes, held_rows, states);
    for (size_t row = 0; row < open.size(); ++row)
      decodings[open[row]].logits = logits.row(static_cast<Eigen::Index>(row));
    size_t still_open = 0;
    for (size_t i : open) {
      if (ChooseNext(*model_, &decodings[i]))
        open[still_open++] = i;
      else
        done(i, FinishDecoding(*model_, &decodings[i]));
    }
    open.resize(still_open);
  }
  if (decodings.size() > kKeptRequests) decodings.resize(kKeptRequests);
}

LearnedForecast LearnedPredictor::Run(const PredictorInput& input, ForecastMemory* memory) const {
  LearnedForecast out;
  RunInto(input, memory, &out);
  return out;
}

void LearnedPredictor::RunInto(const PredictorInput& input, ForecastMemory* memory,
                               LearnedForecast* out) const {
  thread_local NetworkInput in;  // its features keep their storage while their size does
  TokeniseInto(input, &in);
  auto* kept = dynamic_cast<NetworkMemory*>(memory);
  if (!kept) return Assemble(input, std::move(in), RunNetworks(in), out);
  const NetworkOutput* networks = kept->Reuse(in);
  if (!networks) networks = &kept->Keep(&in, RunNetworks(in, kept));
  Assemble(input, std::move(in), *networks, out);
}

namespace {

// RunEach's lists and results, kept with their storage for the thread's next call.
struct RunOfOneCall {
  std::vector<NetworkInput> ins;
  std::vector<NetworkMemory*> kept;
  std::vector<size_t> to_run;  // the requests whose networks run, in the order RunNetworksEach has them
  std::vector<const NetworkInput*> run_ins;
  std::vector<NetworkMemory*> run_memories;
  std::vector<char> delivered;  // of to_run
  std::vector<LearnedResult> results;
};

}  // namespace

void LearnedPredictor::RunEach(const std::vector<ForecastRequest>& requests, LearnedSink sink) const {
  const size_t n = requests.size();
  const NestedScratch<RunOfOneCall> call;
  std::vector<NetworkInput>& ins = call->ins;
  std::vector<LearnedResult>& results = call->results;
  if (ins.size() < n) ins.resize(n), results.resize(n);
  std::vector<NetworkMemory*>& kept = call->kept;
  kept.assign(n, nullptr);
  const auto fail = [&](size_t i, const char* error) {
    LearnedForecast& learned = results[i].learned;  // nothing of another request's
    ResetKeepingCapacity(&learned.forecast);
    learned.codes.Clear();
    learned.input_reconstruction_error = 0;
    results[i].error = error;
    sink(i, results[i]);
  };
  const auto deliver = [&](size_t i, const NetworkOutput& networks) {
    results[i].error.clear();
    try {
      Assemble(*requests[i].input, std::move(ins[i]), networks, &results[i].learned);
    } catch (const std::exception& e) {
      return fail(i, e.what());
    }
    sink(i, results[i]);
  };
  std::vector<size_t>& to_run = call->to_run;
  to_run.clear();
  for (size_t i = 0; i < n; ++i) {
    try {
      TokeniseInto(*requests[i].input, &ins[i]);
    } catch (const std::exception& e) {
      fail(i, e.what());
      continue;
    }
    kept[i] = dynamic_cast<NetworkMemory*>(requests[i].memory);
    if (const NetworkOutput* same = kept[i] ? kept[i]->Reuse(ins[i]) : nullptr)
      deliver(i, *same);
    else
      to_run.push_back(i);
  }
  std::vector<const NetworkInput*>& run_ins = call->run_ins;
  std::vector<NetworkMemory*>& run_memories = call->run_memories;
  run_ins.clear();
  run_memories.clear();
  for (size_t i : to_run) run_ins.push_back(&ins[i]), run_memories.push_back(kept[i]);
  std::vector<char>& delivered = call->delivered;
  delivered.assign(to_run.size(), 0);
  const auto computed = [&](size_t j, NetworkOutput networks) {
    delivered[j] = 1;
    const size_t i = to_run[j];
    deliver(i, kept[i] ? kept[i]->Keep(&ins[i], std::move(networks)) : networks);
  };
  try {
    RunNetworksEach(run_ins, run_memories, computed);
  } catch (const std::exception&) {  // one input's failure must not cost the others theirs
    for (size_t j = 0; j < to_run.size(); ++j) {
      if (delivered[j]) continue;
      std::optional<NetworkOutput> alone;
      try {
        alone = RunNetworks(*run_ins[j], run_memories[j]);
      } catch (const std::exception& e) {
        fail(to_run[j], e.what());
        continue;
      }
      computed(j, std::move(*alone));
    }
  }
  if (ins.size() > kKeptRequests) ins.resize(kKeptRequests), results.resize(kKeptRequests);
}

void LearnedPredictor::PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const {
  ForecastResult result;
  RunEach(requests, [&](size_t i, LearnedResult& r) {
    std::swap(result.forecast, r.learned.forecast);
    result.error.assign(r.error);
    sink(i, result);
  });
}

void LearnedPredictor::Assemble(const PredictorInput& input, NetworkInput&& in, const NetworkOutput& networks,
                                LearnedForecast* out) const {
  const ForecastModel& m = *model_;
  const int n = static_cast<int>(input.frames.size()), begin = in.begin, codes_in = in.codes_in;
  out->codes = networks.codes;
  const auto decoded = networks.decoded.Output();
  out->window = std::move(in.window);
  const CanonicalWindow& w = out->window;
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
  out->input_reconstruction_error = hands > 0 ? recon / hands : 0.0;

  Forecast& forecast = out->forecast;
  ResetKeepingCapacity(&forecast);
  forecast.moving_hand = MovingHand(input.frames);
  const int first = n - begin;  // the first decoded row after the newest input frame
  const int count = std::min(static_cast<int>(decoded.rows()) - first, m.max_horizon_frames);
  forecast.frames.reserve(static_cast<size_t>(std::max(1, count)));
  for (int k = 0; k < count; ++k)
    forecast.frames.push_back(w.frame.ToWorld(Pose(decoded.row(first + k).transpose())));
  if (forecast.frames.empty()) forecast.frames.push_back(input.frames.back().joints);  // End at once: here
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = static_cast<double>(forecast.frames.size()) / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
}

void LearnedPredictor::Recycle(CanonicalWindow&& window) {
  if (std::vector<CanonicalWindow>& spares = SpareWindows(); spares.size() < kMaxSpareWindows)
    spares.push_back(std::move(window));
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
