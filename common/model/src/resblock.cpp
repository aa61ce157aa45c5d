#include "gazecast/model/resblock.hpp"

#include <algorithm>
#include <vector>

#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
ResBlock<S>::ResBlock(ParamArena<S>* arena, const std::string& name, int width, int dilation, Rng& rng,
                      bool causal) {
  const ConvShape shape = causal ? ConvShape{width, width, 3, 1, dilation, 2 * dilation, 0}
                                 : ConvShape{width, width, 3, 1, dilation, dilation};
  dilated_ = Conv1d<S>(arena, name + ".conv1", shape, rng);
  pointwise_ = Conv1d<S>(arena, name + ".conv2", {width, width, 1, 1, 1, 0}, rng);
}

template <class S>
Mat<S> ResBlock<S>::Forward(const Mat<S>& x) {
  return x + pointwise_.Forward(relu2_.Forward(dilated_.Forward(relu1_.Forward(x))));
}

template <class S>
Mat<S> ResBlock<S>::Backward(const Mat<S>& dy) {
  return dy + relu1_.Backward(dilated_.Backward(relu2_.Backward(pointwise_.Backward(dy))));
}

// Rows [first, t) of the branch over the t rows at x, added to x's rows there, into y ((t − first) rows; y
// may be x + first·width). Its intermediates are in the thread's buffers (scratch.hpp).
template <class S>
void ResBlock<S>::AddBranch(const S* x, int t, int first, S* y) const {
  const int width = dilated_.shape().in, rows = t - first;
  const size_t size = static_cast<size_t>(t) * width;
  thread_local std::vector<S> a_buffer, b_buffer;
  S* a = Grown(a_buffer, size);
  S* b = Grown(b_buffer, size);
  std::copy_n(x, size, a);
  relu1_.ApplyInPlace(a, t, width);
  dilated_.ApplyInto(a, t, first, b);
  relu2_.ApplyInPlace(b, rows, width);
  pointwise_.ApplyInto(b, rows, 0, a);
  // branch + x, as Apply always added them (x + branch is the same to the bit)
  MatMap<S>(y, rows, width) =
      ConstMatMap<S>(a, rows, width) + ConstMatMap<S>(x + static_cast<size_t>(first) * width, rows, width);
}

template <class S>
Mat<S> ResBlock<S>::Apply(const Mat<S>& x) const {
  Mat<S> y(x.rows(), x.cols());
  AddBranch(x.data(), static_cast<int>(x.rows()), 0, y.data());
  return y;
}

template <class S>
void ResBlock<S>::ApplyInPlace(S* x, int t) const {
  AddBranch(x, t, 0, x);
}

template <class S>
int ResBlock<S>::ApplyFrom(const S* x, int t, int changed, KeptRows<S>* y) const {
  const int width = dilated_.shape().in;
  const int first = std::min({dilated_.FirstOutputSeeing(changed), y->RowsOf(width), t});
  y->Resize(t, width);
  if (first < t) AddBranch(x, t, first, y->values.data() + static_cast<size_t>(first) * width);
  return first;
}

template <class S>
std::vector<ResBlock<S>> MakeResStack(ParamArena<S>* arena, const std::string& name, int width, int depth,
                                      int growth, Rng& rng, bool causal) {
  std::vector<ResBlock<S>> blocks;
  for (int i = depth - 1; i >= 0; --i) {
    int dilation = 1;
    for (int k = 0; k < i; ++k) dilation *= growth;
    blocks.emplace_back(arena, name + "." + std::to_string(depth - 1 - i), width, dilation, rng, causal);
  }
  return blocks;
}

template class ResBlock<float>;
template class ResBlock<double>;
template std::vector<ResBlock<float>> MakeResStack(ParamArena<float>*, const std::string&, int, int, int,
                                                   Rng&, bool);
template std::vector<ResBlock<double>> MakeResStack(ParamArena<double>*, const std::string&, int, int, int,
                                                    Rng&, bool);

}  // namespace gazecast::model
