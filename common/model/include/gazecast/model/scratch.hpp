// Inference keeps its intermediates in buffers of the calling thread that grow to the largest size asked
// for and keep it. Each layer has its own (a function-local thread_local), so no call uses a buffer that a
// caller is using, and nothing in a buffer outlives the call that fills it, but what a function says it
// returns in one (Generator::StepEach's logits, until the thread's next StepEach). KeptRows is storage kept
// on purpose, by its owner, from one input to the next.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "gazecast/model/arena.hpp"

namespace gazecast::model {

// The buffer's values, at least `size` of them (grown if it held fewer; contents unspecified).
template <class S>
S* Grown(std::vector<S>& buffer, size_t size) {
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

// Rows kept from one input to the next (a layer's output, a decoding's frames): its first `rows` rows are the
// output; `values` may hold more rows, kept for a longer input, so that a growing input does not reallocate
// it each time.
template <class S>
struct KeptRows {
  Mat<S> values;
  int rows = 0;

  // `n` rows of `cols`, the rows held kept (unless `cols` changes); short of rows, it grows to n or twice
  // its rows, whichever is more.
  void Resize(int n, int cols) {
    if (values.cols() != cols)
      values.resize(std::max<Eigen::Index>(n, values.rows()), cols);
    else if (values.rows() < n)
      values.conservativeResize(std::max<Eigen::Index>(n, 2 * values.rows()), cols);
    rows = n;
  }
  // `m` as the rows held, the storage kept as Resize keeps it.
  template <class M>
  void Assign(const Eigen::MatrixBase<M>& m) {
    Resize(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
    values.topRows(rows) = m;
  }
  // The rows held for `cols`-wide output: none if it was of another width.
  int RowsOf(int cols) const { return values.cols() == cols ? rows : 0; }
  Eigen::Map<const Mat<S>> Output() const { return {values.data(), rows, values.cols()}; }
  Eigen::Map<Mat<S>> View() { return {values.data(), rows, values.cols()}; }
};

// An output of `rows` × `cols`, to be written through the view: a Mat is resized (reallocated when its size
// changes), KeptRows grow only. Buffers whose rows change from call to call (a batch's, a decoding's start)
// are KeptRows.
template <class S>
Eigen::Map<Mat<S>> Shaped(Mat<S>* m, Eigen::Index rows, Eigen::Index cols) {
  m->resize(rows, cols);
  return {m->data(), rows, cols};
}
template <class S>
Eigen::Map<Mat<S>> Shaped(KeptRows<S>* kept, Eigen::Index rows, Eigen::Index cols) {
  kept->Resize(static_cast<int>(rows), static_cast<int>(cols));
  return kept->View();
}

}  // namespace gazecast::model
