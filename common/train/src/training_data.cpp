#include "gazecast/train/training_data.hpp"

#include "gazecast/model/config.hpp"

namespace gazecast::train {

using namespace model;

std::vector<PreparedTrial> PrepareTrials(const std::vector<Trial>& trials) {
  std::vector<PreparedTrial> out;
  for (const auto& t : trials) {
    PreparedTrial p;
    p.subject = t.subject;
    p.motion = t.motion;
    p.frames = PrepareFrames(t.frames);
    p.objects = ObjectKeypoints(t.objects);
    p.onset = DetectedOnsetFrame(t);
    p.contact = t.contact_frame;
    out.push_back(std::move(p));
  }
  return out;
}

CodeSequenceFrames SequenceFrames(const PreparedTrial& trial, int start) {
  CodeSequenceFrames s;
  s.start = start;
  s.codes = (trial.contact - start) / kFramesPerCode + 1;
  s.poses = RowsHeld(trial.frames.poses, start, s.codes * kFramesPerCode);
  s.gaze = RowsHeld(trial.frames.gaze, start, s.codes * kFramesPerCode);
  return s;
}

}  // namespace gazecast::train
