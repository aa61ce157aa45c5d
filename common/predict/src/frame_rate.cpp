#include "gazecast/predict/frame_rate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazecast {

namespace {

constexpr double kSnap = 1e-6;  // of a frame: a sample this close to an input frame is that frame

// The hands and gaze of `frames` at the fractional frame index x (t is left to the caller).
void InterpolateInto(const std::vector<Frame>& frames, double x, Frame* out) {
  const int last = static_cast<int>(frames.size()) - 1;
  const int i = std::clamp(static_cast<int>(std::floor(x + kSnap)), 0, last);
  const double a = x - i < kSnap ? 0.0 : x - i;
  const Frame& before = frames[i];
  const Frame& after = frames[std::min(i + 1, last)];
  const Frame& nearer = a <= 0.5 ? before : after;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    auto joints = out->joints.segment<kHandDims>(s * kHandDims);
    if (a > 0 && before.tracked[s] && after.tracked[s]) {
      joints = (1 - a) * before.joints.segment<kHandDims>(s * kHandDims) +
               a * after.joints.segment<kHandDims>(s * kHandDims);
      out->tracked[s] = true;
    } else {
      joints = nearer.joints.segment<kHandDims>(s * kHandDims);
      out->tracked[s] = nearer.tracked[s];
    }
  }
  if (a > 0 && before.gaze_valid && after.gaze_valid) {
    out->gaze = (1 - a) * before.gaze + a * after.gaze;
    out->gaze_valid = true;
  } else {
    out->gaze = nearer.gaze;
    out->gaze_valid = nearer.gaze_valid;
  }
}

// How many frames at `to` n frames at `from` resample to: the newest and every 1/to before it, back to the
// first.
int ResampledCount(int n, double from, double to) {
  return static_cast<int>(std::floor((n - 1) * to / from + kSnap)) + 1;
}

}  // namespace

void ResampleInputInto(const PredictorInput& input, double rate, PredictorInput* out) {
  if (input.frames.empty()) throw std::invalid_argument("no input frames to resample");
  if (!(rate > 0 && input.frame_rate > 0)) throw std::invalid_argument("frame rates must be positive");
  const int n = static_cast<int>(input.frames.size());
  const double step = input.frame_rate / rate;  // input frames per output frame
  const int count = ResampledCount(n, input.frame_rate, rate);
  const double newest_t = input.frames.back().t;
  out->frame_rate = rate;
  out->objects = input.objects;
  out->frames.resize(count);
  for (int j = 0; j < count; ++j) {
    const double back = (count - 1 - j) * step;
    Frame& f = out->frames[j];
    InterpolateInto(input.frames, (n - 1) - back, &f);
    f.t = newest_t - (count - 1 - j) / rate;
  }
}

void ResampleForecastInto(const Pose& newest, const Forecast& forecast, double from, double to,
                          Forecast* out) {
  std::vector<Pose> frames = std::move(out->frames);
  *out = forecast;
  const int n = static_cast<int>(forecast.frames.size());
  frames.clear();
  const double end = n / from;  // s after the newest input frame
  const int count = std::max(1, static_cast<int>(std::ceil(end * to - kSnap)));
  for (int k = 1; k <= count; ++k) {
    const double x = std::min(k / to, end) * from;  // forecast frames after the newest, 0 being it
    const int i = std::min(static_cast<int>(std::floor(x + kSnap)), n);
    const double a = std::max(0.0, x - i);
    const Pose& before = i == 0 ? newest : forecast.frames[i - 1];
    frames.push_back(i == n || a < kSnap ? before : Pose((1 - a) * before + a * forecast.frames[i]));
  }
  out->frames = std::move(frames);
  if (n > 0) out->frames.back() = forecast.end_pose;
}

NativeRatePredictor::NativeRatePredictor(std::unique_ptr<Predictor> inner, double native_rate)
    : inner_(std::move(inner)), native_rate_(native_rate) {
  if (!(native_rate > 0)) throw std::invalid_argument("a model's frame rate must be positive");
}

int NativeRatePredictor::MinInputFramesAt(double frame_rate) const {
  const int native = inner_->MinInputFrames();
  if (SameFrameRate(frame_rate, native_rate_)) return native;
  int n = std::max(1, static_cast<int>(std::floor((native - 1) * frame_rate / native_rate_)));
  while (ResampledCount(n, frame_rate, native_rate_) < native) ++n;
  return n;
}

Forecast NativeRatePredictor::PredictReusing(const PredictorInput& input, ForecastMemory* memory) const {
  Forecast out;
  PredictInto(input, memory, &out);
  return out;
}

void NativeRatePredictor::PredictInto(const PredictorInput& input, ForecastMemory* memory,
                                      Forecast* out) const {
  if (SameFrameRate(input.frame_rate, native_rate_)) return inner_->PredictInto(input, memory, out);
  PredictorInput native;
  ResampleInputInto(input, native_rate_, &native);
  const Forecast forecast = inner_->PredictReusing(native, memory);
  ResampleForecastInto(input.frames.back().joints, forecast, native_rate_, input.frame_rate, out);
}

void NativeRatePredictor::PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const {
  const auto off_rate = [&](const ForecastRequest& r) {
    return !SameFrameRate(r.input->frame_rate, native_rate_);
  };
  if (std::none_of(requests.begin(), requests.end(), off_rate)) return inner_->PredictEach(requests, sink);
  std::vector<PredictorInput> native(requests.size());
  std::vector<ForecastRequest> adapted = requests;
  for (size_t i = 0; i < requests.size(); ++i) {
    if (!off_rate(requests[i]) || requests[i].input->frames.empty()) continue;
    ResampleInputInto(*requests[i].input, native_rate_, &native[i]);
    adapted[i].input = &native[i];
  }
  Forecast back;
  inner_->PredictEach(adapted, [&](size_t i, ForecastResult& result) {
    const PredictorInput& input = *requests[i].input;
    if (adapted[i].input != requests[i].input && result.error.empty()) {
      ResampleForecastInto(input.frames.back().joints, result.forecast, native_rate_, input.frame_rate,
                           &back);
      std::swap(result.forecast, back);
    }
    sink(i, result);
  });
}

}  // namespace gazecast
