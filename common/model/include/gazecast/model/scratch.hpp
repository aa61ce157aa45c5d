// Inference keeps its intermediates in buffers of the calling thread that grow to the largest size asked
// for and keep it. Each layer has its own (a function-local thread_local), so no call uses a buffer that a
// caller is using, and nothing in a buffer outlives the call that fills it.
#pragma once

#include <cstddef>
#include <vector>

namespace gazecast::model {

// The buffer's values, at least `size` of them (grown if it held fewer; contents unspecified).
template <class S>
S* Grown(std::vector<S>& buffer, size_t size) {
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

}  // namespace gazecast::model
