// The server's ingest path fed arbitrary samples in arbitrary order: hands, gaze and objects with any
// values (NaN, infinities, huge, out-of-range confidences and key point counts, long ids) and any time
// sequence (backwards, jumps, repeats), through the sample checks, the stamp checks and the device sessions
// as prediction_server.cpp runs them, and every forecast that falls due computed with constant velocity.
// A rejection is fine; a crash, undefined behaviour or a non-finite forecast is a finding.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>

#include "device_session.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/predict/constant_velocity.hpp"
#include "sample_checks.hpp"

namespace {

using namespace gazecast;
using namespace gazecast::server;

// A double from the input: mostly in the workspace, sometimes any bit pattern.
double AnyDouble(FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange(0, 7) == 0) {
    const auto bits = in.ConsumeIntegral<uint64_t>();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  return in.ConsumeFloatingPointInRange(-1.5, 1.5);
}

float AnyConfidence(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeProbability<float>() : in.ConsumeFloatingPoint<float>();
}

std::string AnyDevice(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0:
      return "glasses-01";
    case 1:
      return "glasses-02";
    case 2:
      return "";
    default:
      return in.ConsumeRandomLengthString(100);
  }
}

struct Clock {
  double t = 1.7e9;
  builtin_interfaces::msg::Time Next(FuzzedDataProvider& in) {
    builtin_interfaces::msg::Time stamp;
    if (in.ConsumeIntegralInRange(0, 15) == 0) {  // any stamp at all
      stamp.sec(in.ConsumeIntegral<int32_t>());
      stamp.nanosec(in.ConsumeIntegral<uint32_t>());
      return stamp;
    }
    t += in.ConsumeIntegralInRange(-40, 300) / 1000.0;  // mostly 30 Hz-like steps, some back, some jumps
    stamp.sec(static_cast<int32_t>(std::floor(t)));
    stamp.nanosec(static_cast<uint32_t>((t - std::floor(t)) * 1e9));
    return stamp;
  }
};

template <class Message>
void FillHeader(Message* m, FuzzedDataProvider& in, Clock* clock) {
  m->header().stamp(clock->Next(in));
  m->header().frame_id(in.ConsumeIntegralInRange(0, 7) == 0 ? in.ConsumeRandomLengthString(80) : "world");
  m->device_id(AnyDevice(in));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  ServerConfig config;
  config.max_devices = 4;
  static const ConstantVelocityPredictor predictor;
  std::map<std::string, std::unique_ptr<DeviceSession>> sessions;
  auto session_for = [&](const std::string& device) -> DeviceSession* {
    if (auto it = sessions.find(device); it != sessions.end()) return it->second.get();
    if (static_cast<int>(sessions.size()) >= config.max_devices) return nullptr;
    return (sessions[device] = std::make_unique<DeviceSession>(device, config)).get();
  };
  Clock clock;
  uint32_t frame_index = 0;
  while (in.remaining_bytes() > 0) {
    const int kind = in.ConsumeIntegralInRange(0, 3);
    if (kind == 0) {
      gazecast_msgs::msg::Hands m;
      FillHeader(&m, in, &clock);
      m.frame_index(frame_index++);
      const double base = AnyDouble(in), step = in.ConsumeFloatingPointInRange(-0.01, 0.01);
      for (size_t i = 0; i < 63; ++i) m.left()[i] = base + step * static_cast<double>(i);
      for (size_t i = 0; i < 63; ++i) m.right()[i] = -base + step * static_cast<double>(i);
      if (in.ConsumeBool()) m.right()[in.ConsumeIntegralInRange<size_t>(0, 62)] = AnyDouble(in);
      m.left_tracked(in.ConsumeBool());
      m.right_tracked(in.ConsumeBool());
      m.left_confidence(AnyConfidence(in));
      m.right_confidence(AnyConfidence(in));
      if (CheckHands(m, config)) continue;
      DeviceSession* session = session_for(m.device_id());
      if (!session) continue;
      const Frame frame = dds::FromHandsMessage(m);
      if (session->CheckHandsStamp(frame.t) == StampCheck::kBackwards) continue;
      if (session->AddHands(frame, frame.t)) {
        const Forecast f = predictor.Predict(session->BuildInput());
        for (const Pose& pose : f.frames)
          if (!pose.allFinite()) __builtin_trap();
        if (!f.end_pose.allFinite()) __builtin_trap();
      }
    } else if (kind == 1) {
      gazecast_msgs::msg::Gaze m;
      FillHeader(&m, in, &clock);
      for (size_t i = 0; i < 3; ++i) m.fixation()[i] = AnyDouble(in);
      m.valid(in.ConsumeBool());
      m.confidence(AnyConfidence(in));
      if (CheckGaze(m, config)) continue;
      DeviceSession* session = session_for(m.device_id());
      if (!session) continue;
      const double t = dds::FromStamp(m.header().stamp());
      if (session->CheckGazeStamp(t) == StampCheck::kBackwards) continue;
      session->AddGaze({t, Eigen::Vector3d(m.fixation()[0], m.fixation()[1], m.fixation()[2]), m.valid()});
    } else if (kind == 2) {
      gazecast_msgs::msg::Objects m;
      FillHeader(&m, in, &clock);
      const int count = in.ConsumeIntegralInRange(0, 5);
      for (int k = 0; k < count; ++k) {
        gazecast_msgs::msg::SceneObject o;
        o.id(in.ConsumeIntegralInRange(-2, 6));
        o.label(in.ConsumeRandomLengthString(80));
        o.keypoint_count(in.ConsumeIntegralInRange<uint8_t>(0, 6));
        for (size_t i = 0; i < 12; ++i) o.keypoints()[i] = AnyDouble(in);
        m.objects().push_back(o);
      }
      if (CheckObjects(m, config)) continue;
      if (DeviceSession* session = session_for(m.device_id()))
        session->SetObjects(dds::FromObjectsMessage(m));
    } else {
      for (auto& [id, session] : sessions) session->CheckStale(clock.t);
    }
  }
  return 0;
}
