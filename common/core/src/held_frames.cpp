#include "gazecast/core/held_frames.hpp"

#include <algorithm>
#include <stdexcept>

namespace gazecast {
namespace {

template <typename Known, typename Copy>
void Hold(std::vector<Frame>* frames, Known known, Copy copy) {
  auto first = std::find_if(frames->begin(), frames->end(), known);
  const Frame none;  // zeros
  const Frame* held = first == frames->end() ? &none : &*first;
  for (Frame& f : *frames) {
    if (known(f))
      held = &f;
    else
      copy(*held, &f);
  }
}

}  // namespace

void HoldLastTracked(std::vector<Frame>* frames) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int offset = static_cast<int>(side) * kHandDims;
    Hold(
        frames, [side](const Frame& f) { return f.Tracked(side); },
        [offset](const Frame& from, Frame* to) {
          to->joints.segment<kHandDims>(offset) = from.joints.segment<kHandDims>(offset);
        });
  }
  Hold(
      frames, [](const Frame& f) { return f.gaze_valid; },
      [](const Frame& from, Frame* to) { to->gaze = from.gaze; });
}

std::vector<Frame> HeldLastTracked(std::vector<Frame> frames) {
  HoldLastTracked(&frames);
  return frames;
}

void HoldLastTrackedInto(const std::vector<Frame>& frames, std::vector<Frame>* held) {
  if (held == &frames) throw std::invalid_argument("HoldLastTrackedInto: held is the frames themselves");
  held->assign(frames.begin(), frames.end());
  HoldLastTracked(held);
}

}  // namespace gazecast
