// The elementwise and shape layers: ReLU, GELU (tanh form, as GPT-2), nearest-neighbour ×2 upsampling.
// Each keeps what its backward needs from the last forward. Apply of a temporary works in place (no
// allocation).
#pragma once

#include "gazecast/model/arena.hpp"

namespace gazecast::model {

template <class S>
class Relu {
 public:
  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy) const;
  Mat<S> Apply(const Mat<S>& x) const;
  Mat<S> Apply(Mat<S>&& x) const;
  void ApplyInPlace(S* x, int rows, int cols) const;  // Apply of the row-major rows × cols at x, there
  void ApplyInPlace(Eigen::Map<Mat<S>> x) const {
    ApplyInPlace(x.data(), static_cast<int>(x.rows()), static_cast<int>(x.cols()));
  }

 private:
  Mat<S> x_;
};

template <class S>
class Gelu {
 public:
  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy) const;
  Mat<S> Apply(const Mat<S>& x) const;
  Mat<S> Apply(Mat<S>&& x) const;
  void ApplyInPlace(S* x, int rows, int cols) const;  // Apply of the row-major rows × cols at x, there
  void ApplyInPlace(Eigen::Map<Mat<S>> x) const {
    ApplyInPlace(x.data(), static_cast<int>(x.rows()), static_cast<int>(x.cols()));
  }

 private:
  Mat<S> x_;
};

// Repeats every step twice along time: (T × C) → (2T × C).
template <class S>
class Upsample2 {
 public:
  Mat<S> Forward(const Mat<S>& x) const;
  Mat<S> Backward(const Mat<S>& dy) const;
  // Forward of the row-major rows × cols at x, into y's 2·rows × cols (not overlapping x).
  void ApplyInto(const S* x, int rows, int cols, S* y) const;
};

}  // namespace gazecast::model
